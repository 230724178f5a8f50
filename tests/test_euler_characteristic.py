"""euler_characteristic: chi = V - E + F = 2 - 2g - b on known surfaces."""

import numpy as np
import pytest

import curvlib
from curvlib import shapes


def _chi(V, F):
    return curvlib.euler_characteristic(V, F)


def test_single_triangle_and_tetrahedron(tetrahedron):
    assert _chi(np.eye(3), [[0, 1, 2]]) == 1
    assert _chi(*tetrahedron) == 2


@pytest.mark.parametrize("level", range(4))
def test_sphere(level):
    s = shapes.icosphere(level)
    assert _chi(s.V, s.F) == 2


@pytest.mark.parametrize("n_major, n_minor", [(3, 3), (12, 5), (64, None)])
def test_torus(n_major, n_minor):
    t = shapes.torus(n_major=n_major, n_minor=n_minor)
    assert _chi(t.V, t.F) == 0


@pytest.mark.parametrize("genus", range(4))
def test_holed_plate(genus):
    V, F = shapes.holed_plate(genus, subdivisions=1, smoothing=0)
    assert _chi(V, F) == 2 - 2 * genus


def test_disks_and_annulus(cube_corner, flat_fan, annulus):
    cap = shapes.spherical_cap(3)
    assert _chi(cap.V, cap.F) == 1
    assert _chi(*cube_corner) == 1
    assert _chi(*flat_fan) == 1
    assert _chi(*annulus) == 0


@pytest.mark.parametrize("genus", [0, 1, 2])
def test_chi_is_2_minus_2g_minus_b(genus):
    # cut b triangles that share no vertex out of a closed surface of genus g: each opens
    # its own boundary curve (sharing a vertex would pinch two curves together)
    V, F = shapes.holed_plate(genus, subdivisions=1, smoothing=0)
    used, cut = set(), []
    for f in range(0, len(F), 7):
        if not used & set(F[f].tolist()):
            cut.append(f)
            used |= set(F[f].tolist())
    for b in (1, 2, 3):
        keep = np.ones(len(F), bool)
        keep[cut[:b]] = False
        Fb = F[keep]
        assert len(curvlib.boundary_loops(Fb)) == b
        assert _chi(V, Fb) == 2 - 2 * genus - b


def test_unreferenced_vertices_do_not_count(tetrahedron):
    V, F = tetrahedron
    assert _chi(np.vstack([V, [[9.0, 9, 9]] * 3]), F) == 2


def test_disconnected_pieces_add_up(tetrahedron):
    V, F = tetrahedron
    assert _chi(np.vstack([V, V + 5]), np.vstack([F, F + 4])) == 4
    V, F = shapes.voxel_surface(np.array([1, 0, 1], bool).reshape(3, 1, 1))  # two separate cubes
    assert _chi(V, F) == 4
