"""Read triangle meshes from OBJ, PLY, OFF, STL (numpy only), VTK (.vtk, .vtp) and glTF/GLB files."""

import pathlib
import re
import struct
import warnings
from typing import NamedTuple

import numpy as np

from ._warnings import MeshWarning
from ._polygons import drop_repeated_corners, triangulate_polygons
from .check_mesh import MeshError, check_mesh
from ._validate import check_vertices, some

__all__ = ["read_mesh", "MESH_FORMATS", "ReadInfo"]

#: File extensions :func:`read_mesh` and :func:`write_mesh` know.
MESH_FORMATS = ("obj", "ply", "off", "stl")
#: Extensions :func:`read_mesh` also reads (through VTK and trimesh, imported only then).
READ_ONLY_FORMATS = ("vtk", "vtp", "gltf", "glb")

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
    "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}


class ReadInfo(NamedTuple):
    """What :func:`read_mesh` did to the file's mesh (``return_info=True``)."""

    #: Vertices and faces (polygons) stored in the file (for STL, vertices are the 3 corners of every facet).
    file_vertices: int
    file_faces: int
    #: Vertices welded into another one with exactly the same coordinates (0 with ``merge=False``).
    merged_vertices: int
    #: Faces dropped because they list a vertex twice (in the file, or after welding).
    dropped_faces: int
    #: (file_vertices,) int64: the index in V of every vertex of the file.
    vertex_map: np.ndarray


def read_mesh(path, *, point_data=False, merge=True, return_info=False):
    """Read a triangle mesh from an OBJ, PLY, OFF, STL, VTK (.vtk, .vtp) or glTF (.gltf, .glb) file.

    The format is chosen by the extension (case-insensitive). OBJ, PLY, OFF
    and STL need only numpy: the text formats are parsed by whole blocks of
    lines (a million faces in about a second), binary PLY and STL directly
    from the bytes. VTK files are parsed by VTK's own readers and glTF by
    trimesh, imported only when such a file is read.

    - OBJ: ``v`` and ``f`` lines (indices 1-based, negative = relative, the
      ``v/vt/vn`` forms accepted), ``#`` comments anywhere on a line, ``\\``
      continuation lines, any byte encoding (only the ASCII numbers and
      keywords are read); everything else (normals, texture coordinates,
      groups, materials, smoothing groups, lines) is ignored.
    - PLY: ``ascii``, ``binary_little_endian`` and ``binary_big_endian``;
      a ``vertex`` element with x, y, z (other scalar vertex properties are
      returned as point data), a ``face`` element with the index list
      (``vertex_indices`` or ``vertex_index``, or else its first list
      property); any other properties, before or after the index list
      (colours, quality, flags, texture coordinate lists) and any other
      elements are read past and ignored.
    - OFF: the header ``OFF`` (also ``COFF``/``NOFF`` variants: colours and
      normals after the coordinates, colours after a face, are ignored),
      counts, vertices, faces; ``#`` comments.
    - STL: ASCII and binary (recognised by its size, even if the header
      starts with "solid"; a binary file may carry up to two bytes of
      padding after its last facet). STL stores every triangle with its own
      three corners: they are welded by default; ``merge=False`` keeps the
      three corners of every facet, as libigl's ``read_triangle_mesh`` does.
    - VTK: legacy ``.vtk`` (ASCII or binary, ``POLYDATA`` or an
      ``UNSTRUCTURED_GRID`` of surface cells) and XML ``.vtp`` (any encoding
      and compression VTK reads), as PyVista saves them. Polygons, quads,
      pixels and triangle strips become triangles (a strip's triangles
      alternate so that each keeps the strip's orientation; the ones that
      repeat a point, which strips use to turn, are not faces and are left
      out silently); vertex and line cells are ignored; volume cells are a
      MeshError. One-component point arrays are the point data.
    - glTF 2.0: ``.glb`` and ``.gltf`` (with embedded or separate buffers),
      every triangle mesh of the scene placed by its node transforms.

    Rules common to every format:

    - Welding: with ``merge=True`` (default) vertices with exactly equal
      coordinates (``-0.0`` equals ``0.0``) become one, in order of first
      occurrence, as trimesh does on load; files written by tools that split
      vertices at texture seams or per face then give a connected surface.
      With point data, a welded vertex keeps the values of its first copy.
      ``merge=False`` keeps every vertex of the file.
    - Faces that list a vertex twice (``f 1 1 2``, common after decimation,
      or created by welding) are **dropped with a** :class:`MeshWarning`
      naming how many and the first (a repeated corner next to itself in a
      polygon is removed instead, so ``[a, b, b, c]`` becomes the triangle
      ``[a, b, c]``). Arrays passed to curvlib functions are not cleaned:
      :func:`check_mesh` rejects such a face with its index, and
      :func:`clean_mesh` drops it.
    - Polygons are triangulated keeping their orientation: convex ones as a
      fan from the first corner (``[a, b, c, d] -> [a, b, c], [a, c, d]``),
      non-convex ones so that every triangle's normal agrees with the
      polygon's (see :func:`curvlib._polygons.triangulate_polygons`).

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    point_data : bool, optional
        Also return the per-vertex properties of a PLY file, or the
        one-component point arrays of a VTK file (an empty dict for the
        other formats).
    merge : bool, optional
        Weld exactly coincident vertices (default True).
    return_info : bool, optional
        Also return a :class:`ReadInfo` (how many vertices were welded and
        faces dropped, and where each file vertex went).

    Returns
    -------
    V : (n, 3) float64 ndarray
    F : (m, 3) int64 ndarray
        Validated by :func:`check_mesh`.
    data : dict of str to (n,) float ndarray
        Only if `point_data` is true.
    info : ReadInfo
        Only if `return_info` is true (always last).

    Raises
    ------
    MeshError
        Naming the file, and the line (text formats) or what is missing
        (binary formats), for an unknown extension, an empty or truncated
        file, a malformed header or line, a polygon with fewer than three
        corners, an index out of range, or a mesh without faces. For VTK
        and glTF files, the reader's own complaint (VTK's messages are
        captured, not printed), or a count too large for the file.
    FileNotFoundError
        If there is no such file.

    Warns
    -----
    MeshWarning
        When faces that repeat a vertex are dropped.

    See Also
    --------
    write_mesh, as_mesh, merge_vertices, clean_mesh

    Notes
    -----
    Why curvlib parses these formats itself rather than through trimesh,
    PyVista or meshio: measured on one machine in one run
    (``benchmarks/io_benchmark.py``, results in ``benchmarks/io_results.md``),
    these block parsers read every format faster than trimesh does, and
    binary PLY faster than libigl; VTK (PyVista) is faster on OBJ text but
    is a large optional dependency, does not read OFF, and returns an OBJ
    whose face refers to a vertex that does not exist as a mesh with a cell
    pointing past its points, without a word, where curvlib names the file
    and the line. Variable-length binary PLY records (polygons of mixed sizes)
    are the one place where a loop over records remains: nothing locates
    record k without reading every count before it.

    VTK and glTF are read through the libraries that own them, measured in
    the same benchmark: VTK's legacy and XML readers are the reference
    implementation of formats with many encodings (base64, zlib, appended
    data, two versions of the cell layout), and VTK parses a binary
    ``.vtk`` in a few hundredths of a second at 900k faces; most of
    read_mesh's time on these files is its welding and validation, which
    VTK does not do (the benchmark has rows with ``merge=False``). VTK's
    glTF reader was faster than trimesh on the benchmark's GLB, but trimesh
    parses glTF in Python and numpy, so a malformed file ends in an
    exception, turned into a MeshError, and never in compiled code; that
    weighed more. VTK is guarded: counts larger than the file are rejected
    before VTK allocates for them; what its legacy reader trusts and would
    crash the process on (a malformed version line, cell lists of files
    before version 5 whose counts run past their end, cell types such as
    polyhedra) is checked first, which costs nothing for version-5 polydata
    and a fraction of the read for older files; and its messages (it
    reports a malformed file on stderr, often returning part of the data)
    are captured and raised as the MeshError.

    Examples
    --------
    >>> import pathlib, tempfile, curvlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "square.obj"
    >>> _ = path.write_text("v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3 4  # a quad\\n")
    >>> V, F = curvlib.read_mesh(path)
    >>> F.tolist()
    [[0, 1, 2], [0, 2, 3]]

    Two triangles stored with their own corners are welded on reading:

    >>> _ = path.write_text("v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3\\nf 4 5 6\\n")
    >>> V, F, info = curvlib.read_mesh(path, return_info=True)
    >>> len(V), F.tolist(), info.merged_vertices
    (4, [[0, 1, 2], [0, 2, 3]], 2)
    """
    path = pathlib.Path(path)
    ext = path.suffix.lower().lstrip(".")
    if ext not in MESH_FORMATS + READ_ONLY_FORMATS:
        raise MeshError(f"{path}: unknown mesh format {path.suffix!r}; read_mesh knows "
                        f".{', .'.join(MESH_FORMATS + READ_ONLY_FORMATS)}")
    raw = path.read_bytes()
    if not raw or raw.isspace():   # (isspace stops at the first other byte; strip would copy the file)
        raise MeshError(f"{path}: the file is empty")
    data = {}
    if ext == "obj":
        V, flat, counts, lines = _read_obj(path, raw)
    elif ext == "off":
        V, flat, counts, lines = _read_off(path, raw)
    elif ext == "stl":
        V, flat, counts, lines = _read_stl(path, raw)
    elif ext in ("vtk", "vtp"):
        V, flat, counts, lines, data = _read_vtk(path, raw, ext)
    elif ext in ("gltf", "glb"):
        V, flat, counts, lines = _read_gltf(path)
    else:
        V, flat, counts, lines, data = _read_ply(path, raw)
    V, F, data, info = _finish(path, V, flat, counts, lines, data, merge, stl=ext == "stl")
    out = (V, F, data) if point_data else (V, F)
    return out + (info,) if return_info else out


def _where(k, lines):
    return f"face {k}" + (f", line {int(lines[k])}" if lines is not None else "")


def _finish(path, V, flat, counts, lines, data, merge, stl=False):
    """Shared by every format: check sizes and indices, weld, drop repeated corners, triangulate, validate."""
    from ._welding import exact_groups, renumber

    nfile, mfile = len(V), len(counts)
    if mfile == 0:
        raise MeshError(f"{path}: the file has no faces")
    loc = (lambda k: f"{path}, line {int(lines[k])}") if lines is not None else (lambda k: f"{path}, face {k}")
    small = np.flatnonzero(counts < 3)
    if small.size:
        k = int(small[0])
        raise MeshError(f"{loc(k)}: a face needs at least 3 vertices; got {int(counts[k])}")
    if len(flat):
        bad = (flat < 0) | (flat >= nfile)
        if bad.any():
            k = int(np.searchsorted(np.cumsum(counts), np.flatnonzero(bad)[0], side="right"))
            raise MeshError(f"{loc(k)}: face refers to a vertex that does not exist (the file has {nfile} vertices)")
    corners32 = V.dtype == np.float32   # binary STL's corners (finite): welded on their float32 bits first
    if not corners32:
        try:
            V = check_vertices(V)
        except MeshError as err:
            raise MeshError(f"{path}: {err}") from None
    vmap = np.arange(nfile)
    merged, file_flat = 0, flat
    if merge and nfile:
        vmap, keep = renumber(exact_groups(V)[0])
        merged = nfile - len(keep)
        if merged:
            V = V[keep]
            data = {k: v[keep] for k, v in data.items()}
            flat = vmap[flat]
    if corners32:   # only the distinct corners are converted to float64 and checked
        try:
            V = check_vertices(V.astype(np.float64))
        except MeshError as err:
            raise MeshError(f"{path}: {err}") from None
    flat2, counts2, kept, shortened = drop_repeated_corners(flat, counts)
    dropped = mfile - len(kept)
    if dropped or shortened.any():
        lost = np.ones(mfile, bool)
        lost[kept] = False
        parts = []
        if dropped:
            k = int(np.flatnonzero(lost)[0])
            faces = "faces that list" if dropped > 1 else "face that lists"
            msg = f"dropped {dropped} {faces} a vertex twice (the first: {_where(k, lines)})"
            if stl:
                msg = (f"dropped {dropped} facet{'s' if dropped > 1 else ''} with two corners at the same point "
                       f"(the first: facet {k})")
            elif merged:
                before = mfile - len(drop_repeated_corners(file_flat, counts)[2])
                if before < dropped:
                    msg += (f"; {dropped - before} of them only after welding exactly coincident vertices "
                            "(merge=False keeps those apart)")
            parts.append(msg)
        if shortened.any():
            k = int(kept[np.flatnonzero(shortened)[0]])
            parts.append(f"removed a repeated corner from {int(shortened.sum())} polygon(s) (the first: {_where(k, lines)})")
        warnings.warn(f"{path}: " + "; ".join(parts), MeshWarning, stacklevel=3)
    if len(counts2) == 0:
        raise MeshError(f"{path}: the file has no faces left after dropping {dropped} that repeat a vertex")
    T, _ = triangulate_polygons(V, flat2, counts2)
    try:
        V, F = check_mesh(V, T)
    except MeshError as err:
        raise MeshError(f"{path}: {err}") from None
    return V, F, data, ReadInfo(nfile, mfile, merged, dropped, vmap)


# ---------------------------------------------------------------------------------------------
# text parsing by blocks

_SPACE = np.zeros(256, bool)
_SPACE[[9, 10, 11, 12, 13, 32]] = True


def _tokens_per_line(block, nlines):
    """Whitespace-separated tokens on each of the `nlines` lines of a b"\\n"-joined block (vectorised on bytes).

    Bytes up to 32 (space, tab, CR, LF, other controls) separate tokens:
    no number or keyword contains one.
    """
    if nlines == 0:
        return np.zeros(0, np.int64)
    buf = np.frombuffer(block, np.uint8)
    sp = buf <= 32
    start = ~sp
    start[1:] &= sp[:-1]
    heads = np.zeros(nlines, np.int64)
    nl = np.flatnonzero(buf == 10)[:nlines - 1] + 1
    heads[1:1 + len(nl)] = nl
    heads[1 + len(nl):] = len(buf)
    if not len(buf):
        return np.zeros(nlines, np.int64)
    # byte sums (a line of 256 tokens or more has at least 511 bytes: those few are counted again exactly)
    out = np.add.reduceat(start.view(np.uint8), np.minimum(heads, len(buf) - 1)).astype(np.int64)
    out[heads >= len(buf)] = 0
    long = np.flatnonzero(np.diff(heads, append=len(buf)) >= 511)
    for k in long.tolist():
        out[k] = len(block[heads[k]:heads[k + 1] if k + 1 < nlines else len(buf)].split(b"\n", 1)[0].split())
    return out


def _numbers(block, dtype=np.float64):
    """All numbers of a whitespace-separated byte block, or None if a token is not one (integers: 5x faster)."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            return np.fromstring(block, dtype=dtype, sep=" ")
    except (ValueError, DeprecationWarning):
        return None


def _line_table(raw):
    """(starts, ends) byte offsets of every line of `raw` (ends exclude the newline)."""
    buf = np.frombuffer(raw, np.uint8)
    nl = np.flatnonzero(buf == 10)
    starts = np.r_[0, nl + 1]
    ends = np.r_[nl, len(raw)]
    if starts[-1] == len(raw):   # a final newline: no empty last line
        starts, ends = starts[:-1], ends[:-1]
    return buf, starts, ends


def _gather_lines(raw, starts, ends, rows):
    """The lines `rows` (sorted indices of a :func:`_line_table`) joined by newlines.

    Consecutive lines are copied as one slice of `raw` (a file holds its
    vertices, then its faces, in a few long runs).
    """
    if len(rows) == 0:
        return b""
    brk = np.flatnonzero(np.diff(rows) != 1) + 1
    a = rows[np.r_[0, brk]]
    b = rows[np.r_[brk - 1, len(rows) - 1]]
    if len(a) > 1000:   # many short runs (interleaved lines): line by line
        return b"\n".join(raw[s:e] for s, e in zip(starts[rows].tolist(), ends[rows].tolist())) + b"\n"
    return b"".join(raw[s:e] + b"\n" for s, e in zip(starts[a].tolist(), ends[b].tolist()))


def _bad_line(path, rows, lineno, what, ncols):
    """The message for the first row (list of byte tokens) that is not `ncols` numbers."""
    for k, r in enumerate(rows):
        if len(r) < ncols:
            got = b" ".join(r).decode("ascii", "replace") or "none"
            return MeshError(f"{path}, line {lineno[k]}: a {what} needs {ncols} coordinates; got {got}")
        try:
            [float(x) for x in r[:ncols]]
        except ValueError:
            got = b" ".join(r[:ncols]).decode("ascii", "replace")
            return MeshError(f"{path}, line {lineno[k]}: cannot read the {what} coordinates {got!r}")
    return None


def _uncomment(raw):
    """`raw` with continuation lines joined and ``#`` comments blanked (the line count changes only with ``\\``)."""
    if b"\\" in raw:
        raw = re.sub(rb"\\[ \t]*\r?\n", b" ", raw)
    if b"#" in raw:
        raw = re.sub(rb"#[^\n]*", b"", raw)
    return raw


def _read_obj(path, raw):
    if b"\\\n" in raw or b"\\\r\n" in raw or re.search(rb"\\[ \t]+\r?\n", raw):
        # continuation lines: join them, keeping the line numbers of the others for messages
        raw = re.sub(rb"\\[ \t]*(\r?\n)", b" ", raw)
    if b"#" in raw:
        raw = re.sub(rb"#[^\n]*", b"", raw)
    buf, starts, ends = _line_table(raw)
    if len(raw) and (raw[:1] in b" \t" or b"\n " in raw or b"\n\t" in raw):
        lines = [ln.lstrip() for ln in raw.split(b"\n")]   # indented keywords (rare): rebuild the text
        raw = b"\n".join(lines)
        buf, starts, ends = _line_table(raw)
    safe = np.minimum(starts + 1, max(len(buf) - 1, 0))
    c0, c1 = buf[starts], np.where(starts + 1 < ends + 1, buf[safe], 10)
    blank1 = _SPACE[c1] & (starts + 1 <= ends)
    vi = np.flatnonzero((c0 == ord("v")) & blank1)
    fi = np.flatnonzero((c0 == ord("f")) & blank1)
    vline, fline = vi + 1, fi + 1
    V = _coordinate_block(path, _gather_lines(raw, starts, ends, vi), vline, "vertex", b"v")
    if not len(fi):
        return V, np.zeros(0, np.int64), np.zeros(0, np.int64), fline
    block = _gather_lines(raw, starts, ends, fi).replace(b"f", b" ")
    ntok = _tokens_per_line(block, len(fi))
    if b"/" in block:  # v/vt/vn corners: keep the vertex index
        block = re.sub(rb"/\S*", b"", block)
    vals = _numbers(block, np.int64)
    if vals is None or len(vals) != ntok.sum():
        flines = [raw[s:e] for s, e in zip(starts[fi].tolist(), ends[fi].tolist())]
        for k, ln in enumerate(flines):  # slow path: name the first bad line
            try:
                [int(x.split(b"/")[0]) for x in ln.split()[1:]]
            except ValueError:
                got = b" ".join(ln.split()[1:]).decode("ascii", "replace")
                raise MeshError(f"{path}, line {fline[k]}: cannot read the face indices {got!r}") from None
        raise MeshError(f"{path}: cannot read the face indices")
    flat = vals
    zero = flat == 0
    if zero.any():
        k = int(np.searchsorted(np.cumsum(ntok), np.flatnonzero(zero)[0], side="right"))
        raise MeshError(f"{path}, line {fline[k]}: OBJ indices start at 1; got 0")
    neg = flat < 0
    if neg.any():  # negative indices are relative to the vertices defined so far
        seen = np.searchsorted(vline, fline)
        flat = np.where(neg, flat + np.repeat(seen, ntok), flat - 1)
    else:
        flat = flat - 1
    return V, flat, ntok, fline


def _coordinate_block(path, block, lineno, what, keyword=b"", ncols=3, ntok=None):
    """(n, ncols) float64 from a block of n lines, each an optional keyword then at least ncols numbers."""
    n = len(lineno)
    if n == 0:
        return np.zeros((0, ncols))
    if keyword:
        block = block.replace(keyword, b" " * len(keyword))
    if ntok is None:
        ntok = _tokens_per_line(block, n)
    vals = _numbers(block) if ntok.min() >= ncols else None
    if vals is not None and len(vals) == ntok.sum():
        if (ntok == ncols).all():
            return vals.reshape(n, ncols)
        start = np.cumsum(ntok) - ntok
        return vals[start[:, None] + np.arange(ncols)]
    rows = [ln.split() for ln in block.split(b"\n")[:n]]   # slow path, only to name the first bad line
    err = _bad_line(path, rows, lineno, what, ncols)
    if err is None:  # every line's first ncols tokens are numbers: the extra tokens were not
        return np.array([[float(x) for x in r[:ncols]] for r in rows]).reshape(n, ncols)
    raise err


def _read_off(path, raw):
    raw = _uncomment(raw)
    buf, starts, ends = _line_table(raw)
    ntok_all = _tokens_per_line(raw if raw.endswith(b"\n") else raw + b"\n", len(starts))
    rest = np.flatnonzero(ntok_all > 0)   # the non-blank lines
    line = lambda k: raw[starts[k]:ends[k]]  # noqa: E731
    if not len(rest) or not line(rest[0]).split()[0].upper().endswith(b"OFF"):
        raise MeshError(f"{path}, line {rest[0] + 1 if len(rest) else 1}: an OFF file must start with 'OFF'")
    k0 = int(rest[0])
    counts = line(k0).split()[1:]
    rest = rest[1:]
    if not counts:
        if not len(rest):
            raise MeshError(f"{path}: truncated after the 'OFF' header (no vertex and face counts)")
        k0 = int(rest[0])
        counts = line(k0).split()
        rest = rest[1:]
    try:
        nv, nf = int(counts[0]), int(counts[1])
        if nv < 0 or nf < 0:
            raise ValueError
    except (ValueError, IndexError):
        got = b" ".join(counts).decode("ascii", "replace")
        raise MeshError(f"{path}, line {k0 + 1}: expected the counts 'vertices faces edges'; got {got!r}") from None
    if len(rest) < nv + nf:
        raise MeshError(f"{path}: truncated: the header announces {nv} vertices and {nf} faces, "
                        f"but only {len(rest)} data lines follow")
    vk, fk = rest[:nv], rest[nv:nv + nf]
    V = _coordinate_block(path, _gather_lines(raw, starts, ends, vk), vk + 1, "vertex", ntok=ntok_all[vk])
    if nf == 0:
        return V, np.zeros(0, np.int64), np.zeros(0, np.int64), fk + 1
    block = _gather_lines(raw, starts, ends, fk)
    ntok = ntok_all[fk]
    vals = _numbers(block, np.int64)          # integers parse 5x faster; float colours after a face: retry
    if vals is None:
        vals = _numbers(block)
    if vals is not None and len(vals) == ntok.sum():
        start = np.cumsum(ntok) - ntok
        c = vals[start]
        okc = (c == np.round(c)) & (c >= 0) & (c <= ntok - 1)
        if okc.all():
            c = c.astype(np.int64)
            rows = np.repeat(start + 1, c) + (np.arange(c.sum()) - np.repeat(np.cumsum(c) - c, c))
            idx = vals[rows]
            if (idx == np.round(idx)).all() and (np.abs(idx) < 2**62).all():
                return V, idx.astype(np.int64), c, fk + 1
    for k in fk.tolist():  # slow path: name the first bad line
        t = line(k).split()
        try:
            c = int(t[0])
            idx = [int(x) for x in t[1:1 + c]]
        except ValueError:
            raise MeshError(f"{path}, line {k + 1}: cannot read the face {line(k).strip().decode('ascii', 'replace')!r}") from None
        if len(idx) != c:
            raise MeshError(f"{path}, line {k + 1}: the face announces {c} vertices but lists {len(idx)}")
        if any(abs(i) >= 2**62 for i in idx):
            raise MeshError(f"{path}, line {k + 1}: face refers to a vertex that does not exist (the file has {nv} vertices)")
    raise MeshError(f"{path}: cannot read the faces")  # pragma: no cover - the loop names the line


_STL_REC = np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")])


def _read_stl(path, raw):
    text = raw.lstrip()[:5].lower() == b"solid"
    if text:
        try:
            raw.decode("ascii")
        except UnicodeDecodeError:
            text = False
    if len(raw) >= 84:
        m = int(np.frombuffer(raw, dtype="<u4", count=1, offset=80)[0])
        size = 84 + 50 * m
        if m == 0 and not text and len(raw) > 84 and (len(raw) - 84) % 50 <= 2:
            m = (len(raw) - 84) // 50   # some writers leave the facet count at 0: the size tells it
            size = 84 + 50 * m
        if size <= len(raw) <= size + 2:   # up to two bytes of padding after the last facet
            rec = np.frombuffer(raw, dtype=_STL_REC, count=m, offset=84)
            P = np.ascontiguousarray(rec["p"]).reshape(-1, 3)   # float32, welded as such (see _finish)
            if m and not (np.isfinite(P.min()) and np.isfinite(P.max())):   # NaN propagates through min and max
                good = np.isfinite(P).all(axis=1)
                raise MeshError(f"{path}: binary STL with non-finite coordinates in facets {some(np.unique(np.flatnonzero(~good) // 3))}")
            if m == 0:
                raise MeshError(f"{path}: binary STL with 0 facets: the file has no faces")
            return P, np.arange(3 * m), np.full(m, 3), None
    if not text:
        if len(raw) >= 84:
            m = int(np.frombuffer(raw, dtype="<u4", count=1, offset=80)[0])
            solid = " (its header starts with 'solid', but it is not ASCII text)" if raw.lstrip()[:5].lower() == b"solid" else ""
            raise MeshError(f"{path}: binary STL of the wrong size{solid}: the header announces {m} facets "
                            f"({84 + 50 * m} bytes) but the file has {len(raw)} bytes (truncated?)")
        raise MeshError(f"{path}: neither an ASCII STL (starts with 'solid') nor a binary STL (at least 84 bytes)")
    raw = raw.lower()
    buf, starts, ends = _line_table(raw)
    nonsp = np.flatnonzero(~_SPACE[buf])
    at = np.searchsorted(nonsp, starts)
    first = np.where(at < len(nonsp), nonsp[np.minimum(at, len(nonsp) - 1)], len(buf))
    c0 = np.where(first < ends, buf[np.minimum(first, len(buf) - 1)], 0)
    vk = np.flatnonzero(c0 == ord("v"))    # "vertex x y z" (the only keyword starting with v)
    nfacet = int((c0 == ord("f")).sum())   # "facet normal ..." ("endfacet" starts with e)
    if len(vk) != 3 * nfacet or len(vk) % 3:
        raise MeshError(f"{path}: ASCII STL with {nfacet} facets but {len(vk)} vertex lines (expected 3 per facet; truncated?)")
    if nfacet == 0:
        raise MeshError(f"{path}: ASCII STL with 0 facets: the file has no faces")
    P = _coordinate_block(path, _gather_lines(raw, starts, ends, vk), vk + 1, "vertex", b"vertex")
    return P, np.arange(len(P)), np.full(nfacet, 3), None


# ---------------------------------------------------------------------------------------------
# PLY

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
    for name, _, props in elements:
        if name == "face" and not any(p[2] is not None for p in props):
            raise MeshError(f"{path}: the PLY face element has no vertex index list (a 'property list' line)")
        if name == "vertex":
            missing = [c for c in "xyz" if c not in [p[0] for p in props if p[2] is None]]
            if missing:
                raise MeshError(f"{path}: the PLY vertex element has no {', '.join(missing)} "
                                f"propert{'y' if len(missing) == 1 else 'ies'}")
    if fmt == "ascii":
        cols, lines = _read_ply_ascii(path, body, elements, len(header) + 1)
    else:
        cols, lines = _read_ply_binary(path, body, elements, "<" if fmt == "binary_little_endian" else ">"), None
    vprops = next(e[2] for e in elements if e[0] == "vertex")
    vcols = cols["vertex"]
    with np.errstate(invalid="ignore"):   # a signalling NaN in float32 data: NaN, reported by the validation
        V = np.stack([np.asarray(vcols[c], dtype=np.float64) for c in "xyz"], axis=1)
        data = {p[0]: np.asarray(vcols[p[0]], dtype=np.float64) for p in vprops if p[2] is None and p[0] not in "xyz"}
    flat, counts = cols["face"]
    return V, flat, counts, lines, data


def _index_list(props):
    """Position of the face index list among the face properties."""
    lists = [k for k, p in enumerate(props) if p[2] is not None]
    named = [k for k in lists if props[k][0] in ("vertex_indices", "vertex_index")]
    return (named or lists)[0]


def _read_ply_ascii(path, body, elements, first_line):
    """{'vertex': {name: column}, 'face': (flat, counts)} from the ASCII body, element by element."""
    lines = body.splitlines()
    pos, out, face_lines = 0, {}, None
    for name, count, props in elements:
        chunk = lines[pos:pos + count]
        if len(chunk) < count:
            raise MeshError(f"{path}: truncated: the header announces {count} {name} lines, only {len(chunk)} follow")
        lineno = np.arange(first_line + pos + 1, first_line + pos + 1 + count)
        pos += count
        if name not in ("vertex", "face"):
            continue
        block = b"\n".join(chunk)
        ntok = _tokens_per_line(block, count)
        vals = (_numbers(block, np.int64) if name == "face" else None) if count else np.zeros(0)
        if vals is None or len(vals) != ntok.sum():   # integers parse 5x faster; floats (colours, quality) retried
            vals = _numbers(block)
        if vals is None or len(vals) != ntok.sum():
            for k, ln in enumerate(chunk):  # slow path: name the first bad line
                try:
                    [float(x) for x in ln.split()]
                except ValueError:
                    raise MeshError(f"{path}, line {lineno[k]}: cannot read the {name} "
                                    f"{ln.strip().decode('ascii', 'replace')!r}") from None
            raise MeshError(f"{path}: cannot read the {name} element")  # pragma: no cover
        start = np.cumsum(ntok) - ntok
        at = np.zeros(count, np.int64)   # the next token of every record
        cols, target = {}, _index_list(props) if name == "face" else None
        for j, (pname, _ctype, itype) in enumerate(props):
            short = np.flatnonzero(at >= ntok)
            if short.size:
                k = int(short[0])
                raise MeshError(f"{path}, line {lineno[k]}: the {name} has too few values "
                                f"({ntok[k]}) for its properties in the header")
            v = vals[start + at]
            if itype is None:
                cols[pname] = v
                at += 1
                continue
            bad = (v != np.round(v)) | (v < 0) | (at + 1 + v > ntok)
            if bad.any():
                k = int(np.flatnonzero(bad)[0])
                raise MeshError(f"{path}, line {lineno[k]}: the {name} announces {v[k]:g} vertices but lists "
                                f"{int(ntok[k] - at[k] - 1)}" if name == "face" and j == target else
                                f"{path}, line {lineno[k]}: bad list length {v[k]:g} in property {pname!r}")
            c = v.astype(np.int64)
            if j == target:
                rows = np.repeat(start + at + 1, c) + (np.arange(c.sum()) - np.repeat(np.cumsum(c) - c, c))
                idx = vals[rows]
                bad = ~((idx == np.round(idx)) & (np.abs(idx) < 2**62))
                if bad.any():
                    k = int(np.searchsorted(np.cumsum(c), np.flatnonzero(bad)[0], side="right"))
                    raise MeshError(f"{path}, line {lineno[k]}: cannot read the face indices")
                cols[pname] = (idx.astype(np.int64), c)
            at += 1 + c
        if name == "face":
            out["face"] = cols[props[target][0]]
            face_lines = lineno
        else:
            out["vertex"] = cols
    return out, face_lines


def _read_ply_binary(path, body, elements, bo):
    """{'vertex': {name: column}, 'face': (flat, counts)} from a binary body, element by element."""
    off, out = 0, {}
    for name, count, props in elements:
        target = _index_list(props) if name == "face" else None
        if not any(p[2] is not None for p in props):   # fixed-size records: one structured view
            dt = np.dtype([(f"p{j}", bo + p[1]) for j, p in enumerate(props)])
            if len(body) < off + dt.itemsize * count:
                raise MeshError(f"{path}: truncated in the {name} element: {count} records of {dt.itemsize} bytes "
                                f"need {dt.itemsize * count} bytes, {max(len(body) - off, 0)} remain")
            rec = np.frombuffer(body, dtype=dt, count=count, offset=off)
            off += dt.itemsize * count
            if name == "vertex":
                out["vertex"] = {p[0]: rec[f"p{j}"] for j, p in enumerate(props)}
            continue
        cols, off = _ply_list_records(path, body, off, name, count, props, bo)
        if name == "vertex":
            out["vertex"] = {p[0]: cols[j] for j, p in enumerate(props) if p[2] is None}
        elif name == "face":
            out["face"] = cols[target]
    return out


_CODES = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I", "f4": "f", "f8": "d"}


def _ply_list_records(path, body, off, name, count, props, bo):
    """Read `count` records with list properties: ({j: column or (flat, counts)}, new offset).

    If every record has the layout of the first (the same list lengths: all
    triangles, say), one structured view reads them all. Otherwise records
    are variable-length and are walked one by one to find where each
    property is (a loop over records: with polygons of mixed sizes nothing
    locates record k without reading every count before it); the values are
    then gathered at once.
    """
    sizes = [(np.dtype(bo + p[1]), np.dtype(bo + p[2]) if p[2] else None) for p in props]
    if count == 0:
        return {j: (np.zeros(0, np.int64), np.zeros(0, np.int64)) if idt is not None else np.zeros(0)
                for j, (_, idt) in enumerate(sizes)}, off
    n = len(body)

    def truncated(f):
        what = "face" if name == "face" else "record"
        return MeshError(f"{path}: truncated in the {name} element at {what} {f} of {count}")

    if count * sum(cdt.itemsize for cdt, _ in sizes) > n - off:   # even with empty lists the records do not fit
        raise MeshError(f"{path}: truncated in the {name} element: {count} records need at least "
                        f"{count * sum(cdt.itemsize for cdt, _ in sizes)} bytes, {max(n - off, 0)} remain")
    # the first record's list lengths
    fields, o = [], off
    for j, (cdt, idt) in enumerate(sizes):
        if n < o + cdt.itemsize:
            raise truncated(0)
        if idt is None:
            fields.append((f"p{j}", cdt))
            o += cdt.itemsize
            continue
        c = int(np.frombuffer(body, dtype=cdt, count=1, offset=o)[0])
        if c < 0 or o + cdt.itemsize + c * idt.itemsize > n:
            raise truncated(0)
        fields += [(f"c{j}", cdt), (f"p{j}", idt, (c,))]
        o += cdt.itemsize + c * idt.itemsize
    item = o - off
    if item * count <= n - off:
        rec = np.frombuffer(body, dtype=np.dtype(fields), count=count, offset=off)
        if all((rec[f"c{j}"] == rec[f"c{j}"][0]).all() for j, (_, idt) in enumerate(sizes) if idt is not None):
            cols = {}
            for j, (_, idt) in enumerate(sizes):
                if idt is None:
                    cols[j] = rec[f"p{j}"]
                else:
                    k = int(rec[f"c{j}"][0])
                    cols[j] = (rec[f"p{j}"].reshape(count, -1)[:, :k].ravel().astype(np.int64), np.full(count, k, np.int64))
            return cols, off + item * count
    # variable-length records: walk them, noting where every property starts
    unpack = [struct.Struct(bo + _CODES[cdt.str[1:]]).unpack_from for cdt, _ in sizes]
    csz = [cdt.itemsize for cdt, _ in sizes]
    isz = [idt.itemsize if idt is not None else 0 for _, idt in sizes]
    islist = [idt is not None for _, idt in sizes]
    at = [np.empty(count, np.int64) for _ in sizes]
    lens = [np.empty(count, np.int64) if islist[j] else None for j in range(len(sizes))]
    for f in range(count):
        for j in range(len(sizes)):
            if off + csz[j] > n:
                raise truncated(f)
            if islist[j]:
                c = unpack[j](body, off)[0]
                at[j][f], lens[j][f] = off + csz[j], c
                off += csz[j] + c * isz[j]
                if c < 0 or off > n:
                    raise truncated(f)
            else:
                at[j][f] = off
                off += csz[j]
    buf = np.frombuffer(body, np.uint8)
    cols = {}
    for j, (cdt, idt) in enumerate(sizes):
        dt, ln = (cdt, None) if idt is None else (idt, lens[j])
        pos = at[j] if ln is None else np.repeat(at[j], ln) + (np.arange(int(ln.sum())) - np.repeat(np.cumsum(ln) - ln, ln)) * dt.itemsize
        vals = np.frombuffer(buf[pos[:, None] + np.arange(dt.itemsize)].tobytes(), dtype=dt)
        cols[j] = vals if ln is None else (vals.astype(np.int64), ln)
    return cols, off


# ---------------------------------------------------------------------------------------------
# VTK (.vtk legacy, .vtp XML) through VTK's own readers; glTF/GLB through trimesh

#: VTK cell types read as polygons (their points in cyclic order), strips, and cells that are not
#: faces (vertices and lines: ignored, as OBJ ``l`` lines are).
_VTK_POLYGONS = (5, 7, 9)          # triangle, polygon, quad
_VTK_PIXEL, _VTK_STRIP = 8, 6      # pixel: corners (0, 1, 3, 2) in cyclic order
_VTK_NOT_FACES = (1, 2, 3, 4)      # vertex, poly-vertex, line, poly-line
_VTK_CELL_TYPES = _VTK_POLYGONS + (_VTK_PIXEL, _VTK_STRIP) + _VTK_NOT_FACES


def _vtk_counts_fit(path, raw, ext):
    """Reject counts that cannot fit in the file before VTK allocates for them.

    Every count in a legacy header line (``POINTS n``, ``POLYGONS n size``,
    ``POINT_DATA n``...) or an XML ``NumberOf...="n"`` attribute is at most
    the number of bytes in the file (for XML, times 1100: zlib compresses a
    zero-filled array at most about 1030 : 1).
    """
    if ext == "vtk":   # keyword lines: found from the first byte of every line (binary blocks hold few newlines)
        keys = (b"POINTS", b"POLYGONS", b"TRIANGLE_STRIPS", b"VERTICES", b"LINES", b"CELLS", b"CELL_TYPES",
                b"POINT_DATA", b"CELL_DATA", b"OFFSETS", b"CONNECTIVITY")
        buf = np.frombuffer(raw, np.uint8)
        heads = np.r_[0, np.flatnonzero(buf[:-1] == 10) + 1]
        starts = heads[np.isin(buf[heads], np.frombuffer(b"PTVLCO", np.uint8))].tolist()
        limit = len(raw)
    else:              # every NumberOf...="n" attribute
        starts, i = [], raw.find(b"NumberOf")
        while i >= 0:
            starts.append(i)
            i = raw.find(b"NumberOf", i + 1)
        limit = 1100 * len(raw)
    for i in starts:
        line = raw[i:i + 200].split(b"\n", 1)[0]
        if ext == "vtk":                     # POLYGONS 1681 5040: the numbers after the keyword
            if not line.startswith(keys):
                continue
            nums = re.findall(rb"\d+", line)[:2]
        else:                                # NumberOfPoints="842": the quoted value
            nums = re.findall(rb'^\w+="(\d+)"', line)
            line = line.split(b" ", 1)[0]
        big = [int(x) for x in nums if len(x) > 15 or int(x) > limit]
        if big:
            raise MeshError(f"{path}: {line.decode('ascii', 'replace').strip()!r} announces {big[0]} values, "
                            f"more than a file of {len(raw)} bytes can hold (truncated or corrupt?)")


#: Cell-list keywords of a legacy file, and the keyword of its cell types.
_VTK_CELL_LISTS = (b"polygons", b"triangle_strips", b"vertices", b"lines", b"cells")
#: Data type names of the legacy format: a line ``name 1 42 double`` declares an array, not a cell list.
_VTK_TYPE_NAMES = frozenset(b"bit unsigned_char char signed_char unsigned_short short unsigned_int int unsigned_long "
                            b"long unsigned_long_long long_long vtktypeint64 vtktypeuint64 vtkidtype float double "
                            b"string utf8_string variant".split())
#: After a keyword: the rest of its word, one or two counts, the rest of the line.
_VTK_ONE_COUNT = re.compile(rb"\S*\s+([-+]?\d+)()([^\n]*)")
_VTK_TWO_COUNTS = re.compile(rb"\S*\s+([-+]?\d+)\s+([-+]?\d+)([^\n]*)")


def _vtk_keywords(raw, low, begin, word, counts):
    """(numbers, binary start, text start) of every word after `begin` that VTK would read as keyword `word`.

    VTK reads a legacy file word by word and takes any whitespace-separated
    word that *starts* with a keyword, in any case, as that keyword
    (``POLYGONS\\xce...`` is ``polygons``); its numbers may follow on the
    next lines. A line ``name n size type`` declares a data array, not a
    keyword, and is left out. The data of a binary file start after the rest
    of the line, those of an ASCII file right after the numbers. `low` is
    ``raw.lower()``.
    """
    i = low.find(word, begin)
    while i >= 0:
        if raw[i - 1:i].isspace():
            m = counts.match(raw, i + len(word))
            if m and m.group(3).strip().lower() not in _VTK_TYPE_NAMES:
                yield [int(x) for x in m.group(1, 2) if x], m.end(3) + 1, m.start(3)
        i = low.find(word, i + 1)


def _vtk_legacy_layout(path, raw):
    """Check what VTK's legacy reader trusts: the version line, the cell lists before version 5, the cell types.

    Files of version 5 and later store cells as offsets and connectivity,
    which the reader's output lets curvlib check (:func:`_cell_array`).
    Older files store each cell list as ``count, id, id, ..., count, id...``
    and VTK copies ``count`` ids for every cell without checking that they
    are there: a count that runs past the end of its list makes it read
    outside its buffer and crash the process (segmentation fault). A
    version line VTK cannot parse also sends it down that path, with a
    version-5 file's arrays read as counts; a cell type VTK builds
    specially (a polyhedron, 42) without the data it needs crashes it too.
    So the version line must be well formed, every cell list of an older
    file (``POLYGONS n size``, ``CELLS n size``, ...) must hold exactly `n`
    cells in its `size` values, and every ``CELL_TYPES`` value of an
    unstructured grid must be one read_mesh reads, all before VTK sees the
    file. Lists VTK cannot read (too short, not integers) are left to VTK,
    which reports them. The title line, which may hold any text, is not
    searched.
    """
    first = raw[:256].split(b"\n", 1)[0]
    m = re.fullmatch(rb"# vtk DataFile Version (\d{1,4})\.(\d{1,4})[ \t\r]*", first)
    if not m:
        raise MeshError(f"{path}: the first line is not '# vtk DataFile Version <major>.<minor>': "
                        f"{first[:60].decode('ascii', 'replace')!r}")
    old = int(m.group(1)) < 5
    head = raw[:2048].split(b"\n", 4)
    mode = head[2].split(maxsplit=1)[:1] if len(head) > 2 else []   # VTK: the first word after the title
    if not mode or not mode[0].lower().startswith((b"ascii", b"binary")):
        raise MeshError(f"{path}: the third line must say ASCII or BINARY; it reads "
                        f"{(head[2] if len(head) > 2 else b'')[:40].decode('ascii', 'replace')!r}")
    binary = mode[0].lower().startswith(b"binary")
    dataset = head[3].lower().split() if len(head) > 3 else []
    kind = dataset[1] if len(dataset) == 2 and dataset[0] == b"dataset" else b"?"
    lists = () if not old else {b"polydata": _VTK_CELL_LISTS[:4], b"unstructured_grid": (b"cells",)}.get(
        kind, _VTK_CELL_LISTS)
    types = kind in (b"unstructured_grid", b"?")
    if not (lists or types) or len(head) < 4:
        return
    begin = sum(len(line) + 1 for line in head[:3])   # the fourth line: after the title and the mode
    low = raw.lower()

    def values(where, nums, start, text_start):
        """The last count's values (int32 big-endian in a binary file), or None if VTK cannot read them."""
        if min(nums) < 0 or max(nums) > len(raw):
            raise MeshError(f"{path}: {where}: a count that a file of {len(raw)} bytes cannot hold (corrupt?)")
        n = nums[-1]
        if binary:   # VTK skips the rest of the line, then reads n big-endian int32
            block = raw[start:start + 4 * n]
            return np.frombuffer(block, ">i4") if len(block) == 4 * n else None
        tokens = raw[text_start:].split(maxsplit=n)[:n]
        a = _numbers(b" ".join(tokens), np.int64) if len(tokens) == n else None
        return a if a is not None and len(a) == n else None

    for key in lists:
        for nums, start, text_start in _vtk_keywords(raw, low, begin, key, _VTK_TWO_COUNTS):
            where = f"{key.decode().upper()} {nums[0]} {nums[1]}"
            a = values(where, nums, start, text_start)
            if a is not None and not _legacy_cells_fit(a, nums[0]):
                raise MeshError(f"{path}: {where}: the point counts of the cells do not add up to {nums[0]} "
                                f"cells in {nums[1]} values (truncated or corrupt?)")
    for nums, start, text_start in _vtk_keywords(raw, low, begin, b"cell_types", _VTK_ONE_COUNT) if types else ():
        typ = values(f"CELL_TYPES {nums[0]}", nums, start, text_start)
        bad = np.zeros(0, np.int64) if typ is None else np.flatnonzero(~np.isin(typ, _VTK_CELL_TYPES))
        if len(bad):
            raise MeshError(f"{path}: cell {int(bad[0])} has VTK cell type {int(typ[bad[0]])}, not a surface cell "
                            "(volume or higher-order cells: extract the surface first, e.g. with pyvista's "
                            "extract_surface)")


def _legacy_cells_fit(a, n):
    """Whether the legacy cell list `a` (count, ids, count, ids, ...) is exactly `n` cells, none past its end.

    Lists whose cells all have the same number of points (triangles, quads)
    are checked at once; a list of mixed cells is walked cell by cell, as
    nothing locates cell k without reading every count before it.
    """
    size = len(a)
    if size == 0:
        return n == 0
    c = int(a[0])
    if c >= 0 and size % (c + 1) == 0 and size // (c + 1) == n and (a[::c + 1] == c).all():
        return True
    a = a.tolist()
    p = cells = 0
    while p < size:
        c = a[p]
        if c < 0 or p + 1 + c > size:
            return False
        p += 1 + c
        cells += 1
    return cells == n


def _vtk_run(path, reader):
    """reader.Update() with VTK's messages captured instead of printed; a MeshError if VTK reported any.

    VTK readers report a malformed file through its output window and
    logger (printed on stderr) and often still return part of the data.
    While reading, curvlib swaps in a string output window and mutes the
    logger's stderr output, and treats any error or warning text as a
    failure to read.
    """
    from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow

    prev_window, window = vtkOutputWindow.GetInstance(), vtkStringOutputWindow()
    prev_verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkOutputWindow.SetInstance(window)
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        reader.SetFileName(str(path))
        reader.Update()
    finally:
        vtkOutputWindow.SetInstance(prev_window)
        vtkLogger.SetStderrVerbosity(prev_verbosity)
    text = window.GetOutput()
    if isinstance(text, bytes):   # VTK hands back bytes when the message quotes non-UTF-8 file content
        text = text.decode("utf-8", "replace")
    if text.strip() or reader.GetErrorCode():
        lines = [ln.strip() for ln in text.splitlines()]
        msg = next((ln.split("): ", 1)[-1] for ln in lines if ln and not ln.startswith(("ERROR:", "Warning:", "Generic Warning:"))), "")
        raise MeshError(f"{path}: VTK cannot read the file: {msg or f'error code {reader.GetErrorCode()}'}")
    return reader.GetOutput()


def _cell_array(path, cells, what):
    """(flat, counts) of a vtkCellArray, checked (offsets from 0, non-decreasing, ending at the connectivity)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if cells is None or cells.GetNumberOfCells() == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    off = vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    con = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    counts = np.diff(off)
    if off[0] != 0 or off[-1] != len(con) or (counts < 0).any():
        raise MeshError(f"{path}: inconsistent {what} offsets (they must rise from 0 to the {len(con)} point ids)")
    return con, counts


def _strip_triangles(path, flat, counts):
    """Triangles of triangle strips, in VTK's order (every other triangle swapped to keep the orientation).

    Triangles of a strip that repeat a point are how strips restart or
    turn: they are not faces, and are left out without a warning.
    """
    if len(counts) == 0:
        return np.zeros((0, 3), np.int64)
    if (counts < 3).any():
        k = int(np.flatnonzero(counts < 3)[0])
        raise MeshError(f"{path}: triangle strip {k} has {int(counts[k])} points; a strip needs at least 3")
    starts = np.cumsum(counts) - counts
    ntri = counts - 2
    j = np.arange(int(ntri.sum())) - np.repeat(np.cumsum(ntri) - ntri, ntri)
    s = np.repeat(starts, ntri) + j
    odd = (j % 2).astype(bool)
    T = np.stack([flat[s + odd], flat[s + ~odd], flat[s + 2]], axis=1)
    return T[(T[:, 0] != T[:, 1]) & (T[:, 1] != T[:, 2]) & (T[:, 2] != T[:, 0])]


def _read_vtk(path, raw, ext):
    """(V, flat, counts, None, point data) from a legacy .vtk (polydata or unstructured grid) or an XML .vtp."""
    try:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError:
        raise ImportError(f"{path}: reading .{ext} files needs VTK (pip install vtk, or pyvista)") from None
    _vtk_counts_fit(path, raw, ext)
    if ext == "vtk" and not raw.startswith(b"# vtk DataFile"):
        raise MeshError(f"{path}: not a legacy VTK file (it does not start with '# vtk DataFile')")
    if ext == "vtp" and b"<VTKFile" not in raw[:4096]:
        raise MeshError(f"{path}: not a VTK XML file (no <VTKFile> element)")
    if ext == "vtk":
        _vtk_legacy_layout(path, raw)
    out = _vtk_run(path, vtkGenericDataObjectReader() if ext == "vtk" else vtkXMLPolyDataReader())
    kind = out.GetClassName() if out is not None else "nothing"
    if kind not in ("vtkPolyData", "vtkUnstructuredGrid"):
        raise MeshError(f"{path}: the file holds a {kind.removeprefix('vtk')} dataset; read_mesh reads "
                        "POLYDATA and UNSTRUCTURED_GRID surfaces")
    pts = out.GetPoints()
    V = vtk_to_numpy(pts.GetData()).astype(np.float64) if pts is not None else np.zeros((0, 3))
    if V.ndim != 2 or V.shape[1] != 3:
        raise MeshError(f"{path}: the points are not 3D coordinates (shape {V.shape})")
    pieces, strips = [], np.zeros((0, 3), np.int64)
    if kind == "vtkPolyData":
        pieces.append(_cell_array(path, out.GetPolys(), "polygon"))
        strips = _strip_triangles(path, *_cell_array(path, out.GetStrips(), "triangle strip"))
    else:
        flat, counts = _cell_array(path, out.GetCells(), "cell")
        types = out.GetCellTypes() if hasattr(out, "GetCellTypes") else out.GetCellTypesArray()   # VTK >= 9.6
        typ = vtk_to_numpy(types).astype(np.int64) if len(counts) else np.zeros(0, np.int64)
        if len(typ) != len(counts):
            raise MeshError(f"{path}: {len(counts)} cells but {len(typ)} cell types")
        known = np.isin(typ, _VTK_CELL_TYPES)
        if not known.all():
            k = int(np.flatnonzero(~known)[0])
            raise MeshError(f"{path}: cell {k} has VTK cell type {int(typ[k])}, not a surface cell (volume or "
                            "higher-order cells: extract the surface first, e.g. with pyvista's extract_surface)")
        starts = np.cumsum(counts) - counts
        pix = typ == _VTK_PIXEL
        if pix.any():
            if (counts[pix] != 4).any():
                raise MeshError(f"{path}: a pixel cell needs 4 points")
            p = starts[pix, None] + np.array([0, 1, 3, 2])
            flat = flat.copy()
            flat[starts[pix, None] + np.arange(4)] = flat[p]
        face = np.isin(typ, _VTK_POLYGONS) | pix
        corner = np.repeat(face, counts)
        pieces.append((flat[corner], counts[face]))
        st = typ == _VTK_STRIP
        strips = _strip_triangles(path, flat[np.repeat(st, counts)], counts[st])
    pieces.append((strips.ravel(), np.full(len(strips), 3, np.int64)))
    flat = np.concatenate([p[0] for p in pieces])
    counts = np.concatenate([p[1] for p in pieces])
    data = {}
    pd = out.GetPointData()
    for k in range(pd.GetNumberOfArrays() if pd is not None else 0):
        arr = pd.GetArray(k)
        if arr is not None and arr.GetNumberOfComponents() == 1 and arr.GetNumberOfTuples() == len(V):
            data[arr.GetName() or f"array{k}"] = vtk_to_numpy(arr).astype(np.float64)
    return V, flat, counts, None, data


def _read_gltf(path):
    """(V, flat, counts, None) from a glTF 2.0 file (.gltf with its buffers, or .glb) through trimesh.

    The scene's meshes are placed by their node transforms and concatenated;
    points and lines primitives are ignored.
    """
    try:
        import trimesh
    except ImportError:
        raise ImportError(f"{path}: reading glTF files needs trimesh (pip install trimesh)") from None
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            scene = trimesh.load_scene(str(path), process=False)
            parts = []
            for node in scene.graph.nodes_geometry:   # each placement of a mesh, by its node's world transform
                T, name = scene.graph[node]
                g = scene.geometry.get(name)
                if not isinstance(g, trimesh.Trimesh):  # points and lines primitives
                    continue
                v, f = np.asarray(g.vertices, np.float64), np.asarray(g.faces, np.int64)
                T = np.asarray(T, np.float64)
                if not (T == np.eye(4)).all():
                    v = v @ T[:3, :3].T + T[:3, 3]
                    if np.linalg.det(T[:3, :3]) < 0:    # a mirroring transform reverses the winding (glTF 2.0)
                        f = f[:, ::-1]
                parts.append((v, f))
    except (Exception, MemoryError) as err:   # noqa: BLE001 - trimesh raises many kinds on a malformed file
        detail = str(err).splitlines()[0][:200] if str(err) else ""
        raise MeshError(f"{path}: cannot read the glTF file ({type(err).__name__}{': ' + detail if detail else ''})") from None
    if not parts:
        return np.zeros((0, 3)), np.zeros(0, np.int64), np.zeros(0, np.int64), None
    shift = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
    V = np.concatenate([v.reshape(-1, 3) for v, _ in parts])
    F = np.concatenate([f.reshape(-1, 3) + s for (_, f), s in zip(parts, shift)])
    return V, F.ravel(), np.full(len(F), 3, np.int64), None
