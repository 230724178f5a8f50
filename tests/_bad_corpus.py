"""The bad-input corpus for the tests: a thin re-export of :mod:`curvlib._bad_input_corpus`.

The cases live in the library (private module) so that the book's
reliability page can run the same corpus; the tests import them from here.
"""

from curvlib._bad_input_corpus import (EXPECTED_ERRORS, array_cases, check_result, file_cases, run,  # noqa: F401
                                       targets, unsupported_vertices)
