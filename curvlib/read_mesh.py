"""Read triangle meshes from OBJ, PLY, OFF and STL files (numpy only)."""

import pathlib

import numpy as np

from ._polygons import fan_triangulate
from .check_mesh import MeshError, _some, check_mesh

__all__ = ["read_mesh", "MESH_FORMATS"]

#: File extensions :func:`read_mesh` and :func:`write_mesh` know.
MESH_FORMATS = ("obj", "ply", "off", "stl")

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
    "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}


def read_mesh(path, *, point_data=False):
    """Read a triangle mesh from an OBJ, PLY, OFF or STL file.

    The format is chosen by the extension (case-insensitive). Polygons are
    fan-triangulated (``[a, b, c, d] -> [a, b, c], [a, c, d]``), which keeps
    their orientation. Only numpy is needed.

    - OBJ: ``v`` and ``f`` lines (indices 1-based, negative = relative, the
      ``v/vt/vn`` forms accepted); everything else (normals, texture
      coordinates, groups, materials, lines) is ignored.
    - PLY: ``ascii``, ``binary_little_endian`` and ``binary_big_endian``;
      a ``vertex`` element with x, y, z (other vertex properties are returned
      as point data), a ``face`` element whose first property is the index
      list (``vertex_indices`` or ``vertex_index``); other elements are
      skipped if they have no list properties.
    - OFF: the header ``OFF`` (also ``COFF``/``NOFF`` variants: colours and
      normals after the coordinates are ignored), counts, vertices, faces.
    - STL: ASCII and binary (recognised by its size, even if the header
      starts with "solid"). STL stores every triangle with its own three
      corners; corners with bitwise-identical coordinates are merged into one
      vertex (``-0.0`` equals ``0.0``), in order of first appearance. Facets
      whose corners coincide after merging (zero area, no third vertex) are
      dropped.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    point_data : bool, optional
        Also return the per-vertex properties of a PLY file (an empty dict
        for the other formats).

    Returns
    -------
    V : (n, 3) float64 ndarray
    F : (m, 3) int64 ndarray
        Validated by :func:`check_mesh`.
    data : dict of str to (n,) float ndarray
        Only if `point_data` is true.

    Raises
    ------
    MeshError
        Naming the file, and the line (text formats) or what is missing
        (binary formats), for an unknown extension, an empty or truncated
        file, a malformed header or line, a polygon with fewer than three
        corners, an index out of range, or a mesh without faces.
    FileNotFoundError
        If there is no such file.

    See Also
    --------
    write_mesh, as_mesh

    Examples
    --------
    >>> import pathlib, tempfile, curvlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "square.obj"
    >>> _ = path.write_text("v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3 4\\n")
    >>> V, F = curvlib.read_mesh(path)
    >>> F.tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    path = pathlib.Path(path)
    ext = path.suffix.lower().lstrip(".")
    if ext not in MESH_FORMATS:
        raise MeshError(f"{path}: unknown mesh format {path.suffix!r}; read_mesh knows .{', .'.join(MESH_FORMATS)}")
    raw = path.read_bytes()
    if not raw.strip():
        raise MeshError(f"{path}: the file is empty")
    data = {}
    if ext == "obj":
        V, F = _read_obj(path, raw)
    elif ext == "off":
        V, F = _read_off(path, raw)
    elif ext == "stl":
        V, F = _read_stl(path, raw)
    else:
        V, F, data = _read_ply(path, raw)
    if len(F) == 0:
        raise MeshError(f"{path}: the file has no faces")
    try:
        V, F = check_mesh(V, F)
    except MeshError as err:
        raise MeshError(f"{path}: {err}") from None
    return (V, F, data) if point_data else (V, F)


def _text_lines(path, raw):
    try:
        return raw.decode("utf-8").splitlines()
    except UnicodeDecodeError:
        raise MeshError(f"{path}: not a text file (cannot decode it as UTF-8)") from None


def _floats(path, rows, lineno, what, ncols=3):
    """Parse rows of tokens (first `ncols` of each) as floats; name the first bad line."""
    short = [k for k, r in enumerate(rows) if len(r) < ncols]
    if short:
        k = short[0]
        raise MeshError(f"{path}, line {lineno[k]}: a {what} needs {ncols} coordinates; got {' '.join(rows[k]) or 'none'}")
    try:
        return np.array([r[:ncols] for r in rows], dtype=np.float64).reshape(-1, ncols)
    except ValueError:
        for k, r in enumerate(rows):
            try:
                [float(x) for x in r[:ncols]]
            except ValueError:
                raise MeshError(f"{path}, line {lineno[k]}: cannot read the {what} coordinates {' '.join(r[:ncols])!r}") from None
        raise


def _polygons(path, polys, lineno, n):
    """Fan-triangulate integer polygons (lists of already 0-based ints), checking sizes."""
    counts = np.array([len(p) for p in polys], dtype=np.int64)
    small = np.flatnonzero(counts < 3)
    if small.size:
        k = int(small[0])
        raise MeshError(f"{path}, line {lineno[k]}: a face needs at least 3 vertices; got {counts[k]}")
    flat = np.fromiter((i for p in polys for i in p), dtype=np.int64, count=int(counts.sum()))
    bad = (flat < 0) | (flat >= n)
    if bad.any():
        k = int(np.searchsorted(np.cumsum(counts), np.flatnonzero(bad)[0], side="right"))
        raise MeshError(f"{path}, line {lineno[k]}: face refers to a vertex that does not exist (the file has {n} vertices)")
    T, _ = fan_triangulate(flat, counts)
    return T


def _read_obj(path, raw):
    lines = _text_lines(path, raw)
    toks = [ln.split() for ln in lines]
    vrows, vline, frows, fline = [], [], [], []
    for k, t in enumerate(toks):  # one pass over the lines of the file (tokenising text)
        if t and t[0] == "v":
            vrows.append(t[1:])
            vline.append(k + 1)
        elif t and t[0] == "f":
            frows.append(t[1:])
            fline.append(k + 1)
    V = _floats(path, vrows, vline, "vertex") if vrows else np.zeros((0, 3))
    n = len(V)
    # negative indices are relative to the vertices defined so far
    vline_arr = np.array(vline, dtype=np.int64)
    polys = []
    for k, r in enumerate(frows):
        try:
            idx = [int(x.split("/")[0]) for x in r]
        except ValueError:
            raise MeshError(f"{path}, line {fline[k]}: cannot read the face indices {' '.join(r)!r}") from None
        if any(i == 0 for i in idx):
            raise MeshError(f"{path}, line {fline[k]}: OBJ indices start at 1; got 0")
        if any(i < 0 for i in idx):
            seen = int(np.searchsorted(vline_arr, fline[k]))
            idx = [i + seen if i < 0 else i - 1 for i in idx]
        else:
            idx = [i - 1 for i in idx]
        polys.append(idx)
    if not polys:
        return V, np.zeros((0, 3), dtype=np.int64)
    return V, _polygons(path, polys, fline, n)


def _read_off(path, raw):
    lines = _text_lines(path, raw)
    body = [(k + 1, ln.split("#")[0].split()) for k, ln in enumerate(lines)]
    body = [(k, t) for k, t in body if t]
    if not body or not body[0][1][0].upper().endswith("OFF"):
        raise MeshError(f"{path}, line {body[0][0] if body else 1}: an OFF file must start with 'OFF'")
    k0, head = body[0]
    rest = body[1:]
    counts = head[1:]
    if not counts:
        if not rest:
            raise MeshError(f"{path}: truncated after the 'OFF' header (no vertex and face counts)")
        (k0, counts), rest = rest[0], rest[1:]
    try:
        nv, nf = int(counts[0]), int(counts[1])
    except (ValueError, IndexError):
        raise MeshError(f"{path}, line {k0}: expected the counts 'vertices faces edges'; got {' '.join(counts)!r}") from None
    if len(rest) < nv + nf:
        raise MeshError(f"{path}: truncated: the header announces {nv} vertices and {nf} faces, "
                        f"but only {len(rest)} data lines follow")
    vpart, fpart = rest[:nv], rest[nv:nv + nf]
    V = _floats(path, [t for _, t in vpart], [k for k, _ in vpart], "vertex")
    polys, flines = [], []
    for k, t in fpart:
        try:
            c = int(t[0])
            idx = [int(x) for x in t[1:1 + c]]
        except ValueError:
            raise MeshError(f"{path}, line {k}: cannot read the face {' '.join(t)!r}") from None
        if len(idx) != c:
            raise MeshError(f"{path}, line {k}: the face announces {c} vertices but lists {len(idx)}")
        polys.append(idx)
        flines.append(k)
    if not polys:
        return V, np.zeros((0, 3), dtype=np.int64)
    return V, _polygons(path, polys, flines, nv)


def _merge_corners(P):
    """Merge bitwise-identical corners (-0.0 == 0.0), vertices in order of first appearance."""
    P = P.reshape(-1, 3) + 0.0
    _, first, inv = np.unique(P, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    F = rank[inv.ravel()].reshape(-1, 3)
    F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 2] != F[:, 0])]
    return P[first[order]], F.astype(np.int64)


def _read_stl(path, raw):
    if len(raw) >= 84:
        m = int(np.frombuffer(raw, dtype="<u4", count=1, offset=80)[0])
        if len(raw) == 84 + 50 * m:
            rec = np.frombuffer(raw, dtype=np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")]), count=m, offset=84)
            P = rec["p"].astype(np.float64)
            if not np.isfinite(P).all():
                raise MeshError(f"{path}: binary STL with non-finite coordinates in facets {_some(np.flatnonzero(~np.isfinite(P).all(axis=(1, 2))))}")
            return _merge_corners(P)
    if not raw.lstrip()[:5].lower() == b"solid":
        if len(raw) >= 84:
            m = int(np.frombuffer(raw, dtype="<u4", count=1, offset=80)[0])
            raise MeshError(f"{path}: binary STL of the wrong size: the header announces {m} facets "
                            f"({84 + 50 * m} bytes) but the file has {len(raw)} bytes (truncated?)")
        raise MeshError(f"{path}: neither an ASCII STL (starts with 'solid') nor a binary STL (at least 84 bytes)")
    lines = _text_lines(path, raw)
    toks = [(k + 1, ln.split()) for k, ln in enumerate(lines)]
    vert = [(k, t[1:]) for k, t in toks if t and t[0].lower() == "vertex"]
    nfacet = sum(1 for _, t in toks if t and t[0].lower() == "facet")
    if len(vert) != 3 * nfacet or len(vert) % 3:
        raise MeshError(f"{path}: ASCII STL with {nfacet} facets but {len(vert)} vertex lines (expected 3 per facet; truncated?)")
    P = _floats(path, [t for _, t in vert], [k for k, _ in vert], "vertex")
    return _merge_corners(P)


def _read_ply(path, raw):
    end = raw.find(b"end_header")
    if not raw.startswith(b"ply") or end < 0:
        raise MeshError(f"{path}: not a PLY file ({'no end_header line' if raw.startswith(b'ply') else 'it does not start with ply'})")
    nl = raw.find(b"\n", end)
    body = raw[nl + 1:] if nl >= 0 else b""
    header = raw[:end].decode("ascii", errors="replace").splitlines()
    fmt, elements = None, []
    for k, line in enumerate(header, start=1):  # the header: a few lines
        t = line.split()
        if not t or t[0] in ("ply", "comment", "obj_info"):
            continue
        if t[0] == "format":
            fmt = t[1] if len(t) > 1 else ""
        elif t[0] == "element" and len(t) == 3 and t[2].isdigit():
            elements.append([t[1], int(t[2]), []])
        elif t[0] == "property" and elements:
            if len(t) == 5 and t[1] == "list" and t[2] in _PLY_TYPES and t[3] in _PLY_TYPES:
                elements[-1][2].append((t[4], _PLY_TYPES[t[2]], _PLY_TYPES[t[3]]))
            elif len(t) == 3 and t[1] in _PLY_TYPES:
                elements[-1][2].append((t[2], _PLY_TYPES[t[1]], None))
            else:
                raise MeshError(f"{path}, line {k}: malformed PLY property {line.strip()!r}")
        else:
            raise MeshError(f"{path}, line {k}: malformed PLY header line {line.strip()!r}")
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise MeshError(f"{path}: unsupported PLY format {fmt!r} (ascii, binary_little_endian, binary_big_endian)")
    names = [e[0] for e in elements]
    if "vertex" not in names or "face" not in names:
        raise MeshError(f"{path}: a PLY mesh needs 'vertex' and 'face' elements; the header has {names}")
    if fmt == "ascii":
        return _read_ply_ascii(path, body, elements, len(header) + 1)
    return _read_ply_binary(path, body, elements, "<" if fmt == "binary_little_endian" else ">")


def _vertex_arrays(path, props, columns):
    pnames = [p[0] for p in props]
    missing = [c for c in "xyz" if c not in pnames]
    if missing:
        raise MeshError(f"{path}: the PLY vertex element has no {', '.join(missing)} propert{'y' if len(missing) == 1 else 'ies'}")
    V = np.stack([np.asarray(columns[c], dtype=np.float64) for c in "xyz"], axis=1)
    data = {p: np.asarray(columns[p], dtype=np.float64) for p in pnames if p not in "xyz"}
    return V, data


def _read_ply_ascii(path, body, elements, first_line):
    lines = body.decode("utf-8", errors="replace").splitlines()
    pos, V, F, data = 0, None, None, {}
    for name, count, props in elements:
        chunk = lines[pos:pos + count]
        if len(chunk) < count:
            raise MeshError(f"{path}: truncated: the header announces {count} {name} lines, only {len(chunk)} follow")
        rows = [ln.split() for ln in chunk]
        lineno = list(range(first_line + pos + 1, first_line + pos + 1 + count))
        if name == "vertex":
            if any(p[2] is not None for p in props):
                raise MeshError(f"{path}: list properties in the PLY vertex element are not supported")
            M = _floats(path, rows, lineno, "vertex", ncols=len(props))
            V, data = _vertex_arrays(path, props, {p[0]: M[:, j] for j, p in enumerate(props)})
        elif name == "face":
            if props[0][2] is None:
                raise MeshError(f"{path}: the first property of the PLY face element must be the vertex index list")
            polys = []
            for k, r in enumerate(rows):
                try:
                    c = int(r[0])
                    idx = [int(x) for x in r[1:1 + c]]
                except (ValueError, IndexError):
                    raise MeshError(f"{path}, line {lineno[k]}: cannot read the face {' '.join(r)!r}") from None
                if len(idx) != c:
                    raise MeshError(f"{path}, line {lineno[k]}: the face announces {c} vertices but lists {len(idx)}")
                polys.append(idx)
            F = (polys, lineno)
        pos += count
    n = len(V)
    polys, lineno = F
    return V, (_polygons(path, polys, lineno, n) if polys else np.zeros((0, 3), dtype=np.int64)), data


def _read_ply_binary(path, body, elements, bo):
    off, V, F, data = 0, None, None, {}
    for name, count, props in elements:
        lists = [p for p in props if p[2] is not None]
        if not lists:
            dt = np.dtype([(p[0], bo + p[1]) for p in props])
            if len(body) < off + dt.itemsize * count:
                raise MeshError(f"{path}: truncated in the {name} element: {count} records of {dt.itemsize} bytes "
                                f"need {dt.itemsize * count} bytes, {max(len(body) - off, 0)} remain")
            rec = np.frombuffer(body, dtype=dt, count=count, offset=off)
            off += dt.itemsize * count
            if name == "vertex":
                V, data = _vertex_arrays(path, props, {p[0]: rec[p[0]] for p in props})
            continue
        if name != "face" or props[0][2] is None or len(props) != 1:
            raise MeshError(f"{path}: the PLY element {name!r} has list properties curvlib cannot read "
                            "(only a face element with just the index list)")
        _, ct, it = props[0]
        cdt, idt = np.dtype(bo + ct), np.dtype(bo + it)
        if count == 0:
            F = np.zeros((0, 3), dtype=np.int64)
            continue
        if len(body) < off + cdt.itemsize:
            raise MeshError(f"{path}: truncated: the face element is missing")
        k = int(np.frombuffer(body, dtype=cdt, count=1, offset=off)[0])
        dt = np.dtype([("c", cdt), ("i", idt, (k,))])
        fits = len(body) >= off + dt.itemsize * count
        rec = np.frombuffer(body, dtype=dt, count=count, offset=off) if fits else None
        if rec is not None and (rec["c"] == k).all():  # the usual case: all polygons of one size
            flat, counts = rec["i"].ravel(), np.full(count, k)
            off += dt.itemsize * count
        else:  # mixed polygon sizes: records are variable-length, walk them (sequential by nature)
            flat, counts = [], np.zeros(count, dtype=np.int64)
            for f in range(count):
                if len(body) < off + cdt.itemsize:
                    raise MeshError(f"{path}: truncated in the face element at face {f} of {count}")
                c = int(np.frombuffer(body, dtype=cdt, count=1, offset=off)[0])
                off += cdt.itemsize
                if len(body) < off + c * idt.itemsize:
                    raise MeshError(f"{path}: truncated in the face element at face {f} of {count}")
                flat.append(np.frombuffer(body, dtype=idt, count=c, offset=off))
                off += c * idt.itemsize
                counts[f] = c
            flat = np.concatenate(flat)
        counts = np.asarray(counts, dtype=np.int64)
        small = np.flatnonzero(counts < 3)
        if small.size:
            raise MeshError(f"{path}: faces {_some(small)} have fewer than 3 vertices")
        F = (flat.astype(np.int64), counts)
    if V is None:
        raise MeshError(f"{path}: no vertex element")
    flat, counts = F if isinstance(F, tuple) else (np.zeros(0, np.int64), np.zeros(0, np.int64))
    bad = (flat < 0) | (flat >= len(V))
    if bad.any():
        f = int(np.searchsorted(np.cumsum(counts), np.flatnonzero(bad)[0], side="right"))
        raise MeshError(f"{path}: face {f} refers to a vertex that does not exist (the file has {len(V)} vertices)")
    T, _ = fan_triangulate(flat, counts) if len(counts) else (np.zeros((0, 3), np.int64), None)
    return V, T, data
