"""Numerical tolerances used across curvlib, in one place.

Every threshold here is *relative* (scale-free): a mesh scaled by 1e-8 or 1e8
is treated exactly like the unscaled one.
"""

#: A face whose doubled area ``|a x b|`` is at most ``DEGENERATE * max(|a|^2, |b|^2)``
#: is treated as degenerate (zero area) by the area and cotangent formulas.
DEGENERATE = 1e-14

#: A weighted vertex normal whose length is at most ``NORMAL_CANCEL`` times the sum of
#: the lengths of its weighted face normals has cancelled out (a vertex whose faces
#: point in opposite directions): it is undefined, returned as 0 / NaN.
NORMAL_CANCEL = 1e-14

#: A face's 3x3 normal equations of Rusinkiewicz's fit (``A = M^T M``, M the 6 x 3 edge
#: system) are solved only where ``|det A| > FACE_FORM_CONDITION * tr'^3`` (``tr'`` = the
#: middle diagonal entry ``|u|^2 + |v|^2``, which bounds A's eigenvalues): slivers too thin
#: for a well-conditioned fit are skipped like degenerate faces. Scale-free (both sides are
#: length^6).
FACE_FORM_CONDITION = 1e-14

#: Meshes must fit in ``[-COORDINATE_LIMIT, COORDINATE_LIMIT]^3`` and, unless all
#: vertices coincide, span more than ``1 / COORDINATE_LIMIT``: products of up to
#: four lengths (areas squared, cotangent numerators) then stay inside float64
#: (no overflow to inf, no underflow to 0). Measured: an icosphere scaled by
#: 1e60 or 1e-60 already breaks some estimators; 1e50 and 1e-50 do not.
COORDINATE_LIMIT = 1e50


def degenerate(cross_norm, max_l2):
    """Boolean mask of degenerate faces: ``|a x b| <= DEGENERATE * max |e_i|^2`` (the one test).

    `cross_norm` is twice the face area, `max_l2` the largest squared edge
    length of the face (arrays of the same shape). Scale-free, so a mesh
    scaled by 1e-8 or 1e8 gives the same mask; a face with a zero-length
    edge is always degenerate.
    """
    return cross_norm <= DEGENERATE * max_l2
