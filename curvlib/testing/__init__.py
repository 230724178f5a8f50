"""Tools for testing curvature code, curvlib's own and yours (like :mod:`numpy.testing`).

Imported on demand (``import curvlib`` does not load it):

- :mod:`curvlib.testing.reference` -- plain, per-vertex reference implementations
  of every fast kernel of curvlib, written to be read next to the chapter; the test
  suite compares every kernel against them (about 1e-12) for every block size and
  thread split.
- :mod:`curvlib.testing.meshes` -- the awkward meshes those comparisons run on.
- :mod:`curvlib.testing.bad_input` -- the corpus of malformed meshes and files
  that every public function must answer with a clear error (the reliability page).
"""
