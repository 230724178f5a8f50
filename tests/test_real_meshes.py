"""Real modelled meshes shipped inside pyvista (no downloads): every method and the command line.

pyvista's package folder holds airplane.ply (open, with holes, one
non-manifold edge), ant.ply (many closed parts), nut.ply (a closed genus-1
solid with sharp edges) and sphere.ply. On each: every method of
:data:`curvlib.METHODS` gives one finite value per vertex at interior
vertices (NaN only where documented), Gauss--Bonnet with its boundary term
holds exactly (with the non-manifold correction), and the CLI writes a PLY
with the arrays.
"""

import subprocess
import sys

import numpy as np
import pytest

import curvlib

examples = pytest.importorskip("pyvista.examples")

FILES = {"airplane": examples.planefile, "ant": examples.antfile, "nut": examples.nutfile,
         "sphere": examples.spherefile}


def _mesh(name):
    return curvlib.read_mesh(FILES[name])


def _corrected_undefined(V, F):
    """Vertices where corrected_curvature documents NaN: summed corrected area mu0 <= 0."""
    from curvlib._neighbourhoods import face_star
    from curvlib.testing.reference.tensor import corrected_measures

    U = curvlib.vertex_normals(V, F, weighting="max")
    mu0 = corrected_measures(V, F, U)[0]
    return face_star(F, len(V), 1) @ mu0 <= 0


@pytest.mark.parametrize("name", sorted(FILES))
@pytest.mark.parametrize("method", curvlib.METHODS)
def test_every_method_finite_inside(name, method):
    V, F = _mesh(name)
    c = curvlib.curvature(V, F, method=method)
    assert all(len(x) == len(V) for x in c)
    inner = ~curvlib.boundary_vertices(F, len(V))
    allowed = _corrected_undefined(V, F) if method == "corrected" else np.zeros(len(V), bool)
    for x in (c.K, c.H, c.kmin, c.kmax):
        assert np.isfinite(x[inner & ~allowed]).all()
        assert np.isnan(x[allowed]).all()
    assert (c.kmin[inner & ~allowed] <= c.kmax[inner & ~allowed]).all()


@pytest.mark.parametrize("name", sorted(FILES))
def test_gauss_bonnet_with_boundary(name):
    V, F = _mesh(name)
    chi = curvlib.euler_characteristic(V, F)
    total = curvlib.angle_defect(V, F).sum() + curvlib.boundary_geodesic_curvature(V, F).sum()
    count = curvlib.edges(F).count
    # the identity counts pi per edge-face incidence beyond 2: a non-manifold edge of c faces adds (c - 2) pi
    excess = int((count[count > 2] - 2).sum())
    # ~7000 angles each exact to ~1e-16 relative: 1e-9 leaves a wide margin (measured <= 1e-12)
    assert abs(total - (2 * np.pi * chi - np.pi * excess)) < 1e-9


def test_what_the_meshes_are():
    V, F = _mesh("airplane")
    count = curvlib.edges(F).count
    assert (count > 2).sum() == 1 and (count == 1).sum() > 0           # one non-manifold edge, holes
    for name in ("ant", "nut", "sphere"):
        V, F = _mesh(name)
        assert (curvlib.edges(F).count == 2).all()                     # closed, edge-manifold
    assert curvlib.euler_characteristic(*_mesh("nut")) == 0            # a torus-like solid
    assert curvlib.euler_characteristic(*_mesh("sphere")) == 2


@pytest.mark.parametrize("name, method", [("nut", "rusinkiewicz"), ("airplane", "cotan"), ("ant", "corrected")])
def test_command_line_writes_the_arrays(tmp_path, name, method):
    out = tmp_path / f"{name}.ply"
    p = subprocess.run([sys.executable, "-m", "curvlib", FILES[name], "--method", method, "-o", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "Gauss-Bonnet" in p.stdout
    V0, _ = _mesh(name)
    V, F, data = curvlib.read_mesh(out, point_data=True)
    assert len(V) == len(V0)
    for key in ("K", "H", "kmin", "kmax", "dmin_x", "dmax_z"):
        assert len(data[key]) == len(V)
    c = curvlib.curvature(V0, _mesh(name)[1], method=method)
    ok = np.isfinite(c.H)
    assert np.allclose(data["H"][ok], c.H[ok], rtol=1e-5, atol=1e-6 * np.abs(c.H[ok]).max())  # float32 in the file?
