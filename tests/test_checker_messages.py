"""What a student sees when a curvlib.exercises checker fails (issue 16).

A function that returns None is told so (not "must have shape ..."), and in
IPython / Jupyter a failed check shows its diagnosis only: none of the
checker's frames, whose source lines would show the oracle's formulas.
"""

import contextlib
import io

import numpy as np
import pytest

import curvlib
import curvlib.exercises

CHECKERS = [curvlib.exercises.check_angle_defect, curvlib.exercises.check_mean_curvature,
            curvlib.exercises.check_taubin_tensor, curvlib.exercises.check_face_second_fundamental_form,
            curvlib.exercises.check_implicit_flow_step]


@pytest.mark.parametrize("check", CHECKERS, ids=lambda c: c.__name__)
def test_a_function_returning_none_is_told_so(check):
    def forgot_return(V, F, *args):
        V.sum()

    with pytest.raises(AssertionError) as info:
        check(forgot_return)
    message = str(info.value)
    assert "your function returned None" in message
    assert "shape" not in message and "pair" not in message


def _ipython_output(code):
    """What IPython prints for one cell (stdout), as a Jupyter front end shows it."""
    from IPython.core.interactiveshell import InteractiveShell

    shell = InteractiveShell.instance()
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        shell.run_cell(code, store_history=False)
    return out.getvalue()


def test_jupyter_shows_the_diagnosis_only():
    # a wrong answer: the failure comes from deep in the checker, whose lines name the oracle
    output = _ipython_output("import numpy as np, curvlib.exercises\n"
                             "curvlib.exercises.check_angle_defect(lambda V, F: np.full(len(V), 3.0))\n")
    assert "check_angle_defect: wrong angle defect" in output
    assert "Traceback" not in output and "check_angle_defect.py" not in output and "_checking.py" not in output
    assert "lambda: " not in output and "bincount" not in output.split("Likely cause")[0]
    # the message and at most its "Likely cause" line; before the fix IPython printed ~29 lines of frames
    assert len([line for line in output.splitlines() if line.strip()]) <= 3, output


def test_jupyter_shows_the_students_own_frames_then_the_diagnosis():
    output = _ipython_output("import curvlib.exercises\n"
                             "def broken_defect(V, F):\n"
                             "    angles = V[F].sum(axis=1)\n"
                             "    return angles[:, 0] + undefined_name\n"
                             "curvlib.exercises.check_angle_defect(broken_defect)\n")
    assert "in broken_defect" in output and "undefined_name" in output     # where the student's code failed
    assert "your function raised NameError" in output
    assert "_checking.py" not in output and "check_angle_defect.py" not in output
    assert output.index("in broken_defect") < output.index("your function raised")


def test_the_verdict_is_still_an_assertion_error_outside_ipython():
    with pytest.raises(AssertionError, match="wrong angle defect") as info:
        curvlib.exercises.check_angle_defect(lambda V, F: np.full(len(V), 3.0))
    assert info.value.__traceback__ is not None       # a plain Python traceback, for scripts and pytest
