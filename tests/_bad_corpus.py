"""The bad-input corpus for the tests: a thin re-export of :mod:`curvlib.testing.bad_input`.

The cases live in curvlib's testing kit so that the book's reliability page
can run the same corpus; the tests import them from here.
"""

from curvlib.testing.bad_input import (EXPECTED_ERRORS, array_cases, check_result, file_cases, run,  # noqa: F401
                                       targets, unsupported_vertices)
