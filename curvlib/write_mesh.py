"""Write triangle meshes to PLY (with per-vertex data), OBJ, OFF or STL (numpy only)."""

import pathlib

import numpy as np

from .check_mesh import MeshError, check_mesh
from .read_mesh import MESH_FORMATS

__all__ = ["write_mesh"]


def write_mesh(path, V, F, point_data=None, *, binary=True):
    """Write a triangle mesh; the format follows the extension (.ply, .obj, .off, .stl).

    Coordinates are written exactly: binary PLY, and OBJ/OFF/ASCII PLY with
    the shortest decimal that rounds back to the same float64 (Python's
    ``repr``), read back bit-for-bit with :func:`read_mesh`; STL
    stores float32 (as the format requires; ASCII STL prints those float32
    values exactly) and one copy of each corner per triangle.

    Parameters
    ----------
    path : str or os.PathLike
        The file to create or overwrite.
    V : (n, 3) float array
    F : (m, 3) int array
        Validated with :func:`check_mesh`.
    point_data : dict of str to (n,) array, optional
        Per-vertex scalars (curvatures, say), stored as float64 vertex
        properties of a PLY file; only PLY can store them.
    binary : bool, optional
        PLY and STL: binary little endian (default) or ASCII.

    Raises
    ------
    MeshError
        For an unknown extension, `point_data` with a format other than PLY,
        or an array in `point_data` that is not one value per vertex, or a
        name that is not a valid PLY property name.

    See Also
    --------
    read_mesh

    Examples
    --------
    >>> import pathlib, tempfile, numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(1)
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "sphere.ply"
    >>> curvlib.write_mesh(path, s.V, s.F, point_data={"H": curvlib.mean_curvature(s.V, s.F)})
    >>> V, F, data = curvlib.read_mesh(path, point_data=True)
    >>> bool((V == s.V).all() and (F == s.F).all()), sorted(data)
    (True, ['H'])
    """
    path = pathlib.Path(path)
    ext = path.suffix.lower().lstrip(".")
    if ext not in MESH_FORMATS:
        raise MeshError(f"{path}: unknown mesh format {path.suffix!r}; write_mesh knows .{', .'.join(MESH_FORMATS)}")
    V, F = check_mesh(V, F)
    point_data = {} if point_data is None else dict(point_data)
    if point_data and ext != "ply":
        raise MeshError(f"{path}: only PLY files can store point_data ({', '.join(point_data)}); use a .ply path")
    cols = []
    for name, arr in point_data.items():
        arr = np.asarray(arr, dtype=np.float64)
        if arr.shape != (len(V),):
            raise MeshError(f"point_data[{name!r}] must have shape ({len(V)},), one value per vertex; got {arr.shape}")
        if not name.isidentifier() or name in ("x", "y", "z"):
            raise MeshError(f"point_data name {name!r} is not usable as a PLY property (an identifier other than x, y, z)")
        cols.append((name, arr))
    if ext == "ply":
        _write_ply(path, V, F, cols, binary)
    elif ext == "obj":
        _write_text(path, "", "v", V, "f", F + 1)
    elif ext == "off":
        _write_text(path, f"OFF\n{len(V)} {len(F)} 0\n", "", V, "3", F)
    else:
        _write_stl(path, V, F, binary)


def _rows(prefix, A):
    """One text line per row: Python's shortest round-trip repr for floats (exact), plain integers."""
    p = f"{prefix} " if prefix else ""
    line = (p + " ".join(["{}" if A.dtype.kind in "iu" else "{!r}"] * A.shape[1])).format
    return "\n".join(map(line, *A.T.tolist())) + "\n"


def _write_text(path, header, vprefix, V, fprefix, F):
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write(header)
        fh.write(_rows(vprefix, V))
        fh.write(_rows(fprefix, F))


def _write_ply(path, V, F, cols, binary):
    names = ["x", "y", "z"] + [c[0] for c in cols]
    header = ["ply", f"format {'binary_little_endian' if binary else 'ascii'} 1.0", "comment written by curvlib",
              f"element vertex {len(V)}", *[f"property double {n}" for n in names],
              f"element face {len(F)}", "property list uchar int vertex_indices", "end_header", ""]
    data = np.column_stack([V] + [c[1] for c in cols])
    with open(path, "wb") as fh:
        fh.write("\n".join(header).encode("ascii"))
        if binary:
            fh.write(data.astype("<f8").tobytes())
            rec = np.zeros(len(F), dtype=np.dtype([("c", "u1"), ("i", "<i4", (3,))]))
            rec["c"], rec["i"] = 3, F
            fh.write(rec.tobytes())
        else:
            fh.write(_rows("", data).encode("ascii"))
            fh.write(_rows("3", F).encode("ascii"))


def _write_stl(path, V, F, binary):
    P = V[F]
    n = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.divide(n, norm, out=np.zeros_like(n), where=norm > 0)
    if binary:
        rec = np.zeros(len(F), dtype=np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")]))
        rec["n"], rec["p"] = n, P
        with open(path, "wb") as fh:
            fh.write(b"binary STL written by curvlib".ljust(80, b" "))
            fh.write(np.uint32(len(F)).astype("<u4").tobytes())
            fh.write(rec.tobytes())
        return
    # the float32 values (as binary STL would store them), printed exactly
    facet = np.concatenate([n[:, None, :], P], axis=1).reshape(-1, 12).astype(np.float32).astype(np.float64).tolist()
    body = "".join(
        "facet normal %.9g %.9g %.9g\n outer loop\n  vertex %.17g %.17g %.17g\n  vertex %.17g %.17g %.17g\n"
        "  vertex %.17g %.17g %.17g\n endloop\nendfacet\n" % tuple(r) for r in facet)
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write("solid curvlib\n" + body + "endsolid curvlib\n")
