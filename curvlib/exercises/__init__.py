"""Programming exercises of §5.9: stubs and checkers.

Not imported by ``import curvlib``; use ``import curvlib.exercises``. Each
exercise has a stub in :mod:`curvlib.exercises.stubs` (the final signature
and docstring) and a checker that returns None for a correct implementation
and otherwise raises an AssertionError saying on which mesh and vertex the
result is wrong, what was expected, and the likely cause. The oracle is
curvlib itself; the curvlib functions that would solve an exercise are
switched off while the student's function runs, so calling them fails the
check with a message that says so.

>>> import curvlib.exercises
>>> try:
...     curvlib.exercises.check_angle_defect(curvlib.exercises.stubs.angle_defect)
... except AssertionError as err:
...     print(err)
check_angle_defect: not implemented yet (the stub raises NotImplementedError); write the body of the function and check again
"""

from . import stubs
from .check_angle_defect import check_angle_defect
from .check_mean_curvature import check_mean_curvature
from .check_taubin_tensor import check_taubin_tensor
from .check_face_second_fundamental_form import check_face_second_fundamental_form
from .check_implicit_flow_step import check_implicit_flow_step

__all__ = ["stubs", "check_angle_defect", "check_mean_curvature", "check_taubin_tensor",
           "check_face_second_fundamental_form", "check_implicit_flow_step"]
