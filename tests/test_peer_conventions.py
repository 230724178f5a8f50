"""The PyMeshLab row of book/conventions.md ("Converting from other software"), measured.

PyMeshLab is a peer of the benchmark (benchmarks/requirements.txt), not a dependency of curvlib: every
test here is skipped when it is not installed. The mesh is a torus (R = 1, r = 0.4) with outward faces,
whose exact principal curvatures are kmax = 1/r = 2.5 everywhere and kmin = cos v / (R + r cos v) in
[-1.67, 0.71], so kmax - kmin >= 1.79 at every vertex: a value cannot be mistaken for the other one.
"""

import numpy as np
import pytest

import curvlib

pymeshlab = pytest.importorskip("pymeshlab")


@pytest.fixture(scope="module")
def torus():
    return curvlib.shapes.torus(1.0, 0.4, 64, 32)


def _principal(V, F, method, **params):
    """PyMeshLab's arrays named "Min Curvature" and "Max Curvature" (vertex order kept: autoclean=False)."""
    out = []
    for name in ("Min Curvature", "Max Curvature"):
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(V, F))
        ms.compute_curvature_principal_directions_per_vertex(method=method, curvcolormethod=name, autoclean=False,
                                                             **params)
        x = ms.current_mesh().vertex_scalar_array().copy()
        assert len(x) == len(V)
        out.append(x)
    return out


def _discrete(V, F, name):
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(V, F))
    ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=name)
    return ms.current_mesh().vertex_scalar_array().copy()


def test_quadric_fitting_min_is_the_larger_value_curvlibs_kmax(torus):
    V, F = torus.V, torus.F
    pmin, pmax = _principal(V, F, "Quadric Fitting")
    # the names are swapped at every vertex: "Min" exceeds "Max" by at least the smallest exact gap, about
    # (measured: 1.88 > 1.79)
    assert (pmin - pmax).min() > 1.0
    # same sign as curvlib: "Min" is the exact kmax (2.5), up to the fit's discretisation error (measured max
    # 0.097), and nowhere near kmin
    assert np.abs(pmin - torus.kmax).max() < 0.15
    assert np.abs(pmax - torus.kmin).max() < 0.05          # measured 0.030
    assert np.abs(pmin - torus.kmin).min() > 1.0
    # the same 2-ring quadric fit as curvlib's: equal to 1.5e-4 (measured; PyMeshLab stores floats)
    c = curvlib.quadric_curvature(V, F)
    assert np.abs(pmin - c.kmax).max() < 1e-3
    assert np.abs(pmax - c.kmin).max() < 1e-3


def test_quadric_fitting_follows_the_face_orientation(torus):
    V, F = torus.V, torus.F[:, ::-1]      # inward faces: every value negated, so "Min" is now -kmin
    pmin, pmax = _principal(V, F, "Quadric Fitting")
    c = curvlib.quadric_curvature(V, F)   # curvlib flips the same way: kmax = -kmin(outward)
    assert np.abs(pmin - c.kmax).max() < 1e-3
    assert np.abs(pmax - c.kmin).max() < 1e-3
    assert np.abs(pmin + torus.kmin).max() < 0.05          # measured 0.030
    assert (pmin - pmax).min() > 1.0


def test_scale_dependent_quadric_fitting_swaps_the_names_too(torus):
    V, F = torus.V, torus.F
    # at 5% of the bounding-box diagonal (a ball of 0.20, about two edge lengths): its default 10% (0.40, the
    # tube's radius) biases the values far more
    pmin, pmax = _principal(V, F, "Scale Dependent Quadric Fitting", scale=pymeshlab.PercentageValue(5))
    assert (pmin - pmax).min() > 1.0                        # measured 1.89
    assert np.abs(pmin - torus.kmax).max() < 0.2           # measured 0.125: its fit's bias at this radius
    assert np.abs(pmax - torus.kmin).max() < 0.15          # measured 0.085
    assert np.abs(pmin - torus.kmin).min() > 1.0           # measured 1.88


def test_discrete_curvature_is_curvlibs_mixed_area_k_and_h(torus):
    V, F = torus.V, torus.F
    K, H = _discrete(V, F, "Gaussian Curvature"), _discrete(V, F, "Mean Curvature")
    Kc, Hc = curvlib.gaussian_curvature(V, F), curvlib.mean_curvature(V, F)
    # pointwise with the mixed (Meyer) area and the same sign: equal to PyMeshLab's float precision
    # (measured relative max differences 1.2e-5 for K, 9.3e-6 for H)
    assert np.abs(K - Kc).max() < 1e-4 * np.abs(Kc).max()
    assert np.abs(H - Hc).max() < 1e-4 * np.abs(Hc).max()
    Hf = _discrete(V, F[:, ::-1], "Mean Curvature")          # and H follows the face orientation
    assert np.abs(Hf + Hc).max() < 1e-4 * np.abs(Hc).max()
