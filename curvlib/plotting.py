"""Figures of meshes and curvature with PyVista (imported on demand).

``import curvlib`` does not import this module; ``import curvlib.plotting``
imports pyvista. Rendering is off-screen, so it works headless: set
``VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow`` (the Makefile does) to
render through EGL without an X server.

Two kinds of output suit a static book:

* :func:`curvature_figure` returns a :class:`pyvista.Plotter` whose
  ``show()`` (with the ``static`` Jupyter backend) embeds a PNG;
* :func:`interactive_view` writes the same data as a small self-contained
  WebGL page (curvlib's own viewer, no library, no kernel, no network) and
  returns an object that displays it in a lazily loaded ``<iframe>``, so a
  reader can rotate and zoom it, also on a phone.
"""

import base64
import html
import json
import os
import pathlib
import re

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np  # noqa: E402
import pyvista as pv  # noqa: E402

from .check_mesh import MeshError, check_mesh  # noqa: E402

__all__ = ["to_pyvista", "curvature_figure", "interactive_view", "InteractiveView", "views_dir", "in_book_build"]

pv.OFF_SCREEN = True
if "PYVISTA_JUPYTER_BACKEND" not in os.environ:
    # a static PNG in notebooks; the interactive views are curvlib's own (interactive_view)
    pv.set_jupyter_backend("static")


def to_pyvista(V, F, **point_arrays):
    """A :class:`pyvista.PolyData` of the mesh with per-vertex arrays attached.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    **point_arrays : (n,) or (n, 3) arrays
        Attached as point data under their keyword names (e.g. ``K=K, H=H``).

    Returns
    -------
    pyvista.PolyData

    Examples
    --------
    >>> import curvlib, curvlib.plotting
    >>> s = curvlib.shapes.icosphere(1)
    >>> mesh = curvlib.plotting.to_pyvista(s.V, s.F, K=s.K)
    >>> mesh.n_points, mesh.n_cells, mesh.point_data["K"].shape
    (42, 80, (42,))
    """
    V, F = check_mesh(V, F)
    faces = np.hstack([np.full((len(F), 1), 3, dtype=np.int64), F]).ravel()
    mesh = pv.PolyData(V, faces)
    for name, values in point_arrays.items():
        values = np.asarray(values)
        if values.shape[0] != len(V):
            raise MeshError(f"point array {name!r} has {values.shape[0]} rows; the mesh has {len(V)} vertices")
        mesh.point_data[name] = values
    return mesh


def _default_clim(values, symmetric, robust):
    """Colour limits from the finite values: robust percentiles (2nd-98th; symmetric: the 98th of |v|),
    so that a few spikes (sharp edges, slivers of a real mesh) do not wash out the rest; or the extremes."""
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return (-1.0, 1.0)
    lo_q, hi_q = (2.0, 98.0) if robust else (0.0, 100.0)
    if symmetric:
        m = float(np.percentile(np.abs(finite), hi_q)) or float(np.abs(finite).max()) or 1.0
        return (-m, m)
    lo, hi = (float(x) for x in np.percentile(finite, [lo_q, hi_q]))
    if hi <= lo:
        lo, hi = float(finite.min()), float(finite.max())
    return (lo, hi) if hi > lo else (lo - 1.0, hi + 1.0)


def curvature_figure(V, F, values, *, name="K", cmap="RdBu_r", clim=None, symmetric=True, robust=True,
                     window_size=(720, 480), camera=None, show_edges=False, zoom=1.0):
    """An off-screen plotter showing a per-vertex scalar on the mesh.

    Signed curvature uses a diverging colour map centred at 0. Unless `clim`
    is given, the colour limits are robust: ``+-`` the 98th percentile of
    ``|values|`` (``symmetric``), or the 2nd and 98th percentiles, so that the
    few spikes of a real mesh do not wash out the colours; values beyond
    them take the end colours. ``robust=False`` uses the extremes instead.

    Parameters
    ----------
    V, F : mesh
    values : (n,) float array
        The scalar to show, e.g. Gaussian curvature.
    name : str
        Title of the scalar bar.
    cmap : str
        Matplotlib colour map name.
    clim : (float, float), optional
        Colour limits.
    symmetric : bool
        Centre the colour limits at 0 when `clim` is not given.
    robust : bool
        Default colour limits from percentiles (True) or the extremes.
    window_size : (int, int)
        Pixels.
    camera : str or list, optional
        A pyvista camera position (``"xy"``, ``"iso"``, or a position list).
    show_edges : bool
        Draw the triangle edges.
    zoom : float
        Camera zoom factor.

    Returns
    -------
    pyvista.Plotter
        Call ``.show()`` in a notebook, or ``.screenshot(path)``.
    """
    mesh = to_pyvista(V, F, **{name: values})
    values = np.asarray(values, dtype=float)
    if clim is None:
        clim = _default_clim(values, symmetric, robust)
    p = pv.Plotter(off_screen=True, window_size=list(window_size))
    p.set_background("white")
    p.add_mesh(mesh, scalars=name, cmap=cmap, clim=clim, smooth_shading=True, show_edges=show_edges,
               edge_color="#555555", line_width=0.5,
               scalar_bar_args=dict(title=name, color="black", vertical=True, position_x=0.86,
                                    position_y=0.12, width=0.06, height=0.72, fmt="%.2g",
                                    title_font_size=14, label_font_size=12, n_labels=5))
    if camera is not None:
        p.camera_position = camera
    p.camera.zoom(zoom)
    return p


def views_dir():
    """Folder where :func:`interactive_view` writes its pages.

    ``$CURVLIB_VIEWS_DIR`` if set; otherwise ``_build/.views/views`` under the
    book's root (the nearest parent folder holding ``_config.yml``), which the
    book's ``html_extra_path`` copies to ``_build/html/views/``.
    """
    env = os.environ.get("CURVLIB_VIEWS_DIR")
    if env:
        return pathlib.Path(env)
    here = pathlib.Path.cwd().resolve()
    for folder in [here, *here.parents]:
        if (folder / "_config.yml").exists():
            return folder / "_build" / ".views" / "views"
    return here / "views"


def in_book_build():
    """True while the book's own build executes the page (``$CURVLIB_BOOK_BUILD`` is ``1``).

    The book's Sphinx extension (book/_ext/curvlib_book.py) sets the variable
    in the build process, and the kernels that execute the pages inherit it.
    A ``_config.yml`` in a parent folder is not enough: the notebooks that
    ``make notebooks`` writes under ``_build/notebooks/`` sit inside the
    checkout too, but no book page links to their views.
    """
    return os.environ.get("CURVLIB_BOOK_BUILD") == "1"


class InteractiveView:
    """A self-contained viewer page, displayed in a lazily loaded ``<iframe>``.

    In the book's build the page is a file under :func:`views_dir` and the
    iframe points at it (`src`); anywhere else (JupyterLab, Colab, a notebook
    copied out of the repository) the page is embedded in the iframe's
    ``srcdoc``, so the view shows with no file beside the notebook.

    Attributes
    ----------
    path : pathlib.Path or None
        The HTML file, or None when the view is embedded.
    src : str or None
        The URL the iframe uses, relative to the displaying page; None when embedded.
    page : str
        The viewer's HTML.
    """

    def __init__(self, path, src, height, caption, page=None):
        self.path = pathlib.Path(path) if path is not None else None
        self.src, self.height, self.caption, self.page = src, int(height), caption, page

    def _repr_html_(self):
        title = html.escape(self.caption or "interactive 3D view")
        if self.src is not None:
            where = f'src="{html.escape(self.src)}"'
        else:
            where = f'srcdoc="{html.escape(self.page, quote=True)}"'
        return (
            f'<figure class="curvlib-view"><iframe class="curvlib-3d" {where} '
            f'title="{title}" loading="lazy" style="width:100%;height:{self.height}px;max-height:60vh;'
            f'border:1px solid #ddd;border-radius:4px;background:#fff"></iframe>'
            f'<figcaption>{title} (drag to rotate; click the view or hold Ctrl/⌘ to zoom with the wheel; '
            f'two fingers to rotate or pinch on a touch screen; double-click to reset)</figcaption></figure>'
        )

    def __repr__(self):
        return f"InteractiveView({self.path.name if self.path is not None else 'embedded'})"


_PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; background: #fff; font: 12px sans-serif; color: #222; overflow: hidden; }}
#view {{ width: 100%; height: 100%; display: block; touch-action: pan-y; cursor: grab; }}
.hint {{ position: absolute; top: 6px; left: 0; right: 0; margin: 0 auto; width: fit-content; max-width: 90%; padding: 2px 8px; border-radius: 3px; background: rgba(255,255,255,.85); color: #444; font-size: 11px; text-align: center; pointer-events: none; opacity: .75; transition: opacity .3s; }}
.hint.show, body.active .hint {{ opacity: 1; background: #333; color: #fff; }}
body.active #view {{ outline: 2px solid #4a7bd0; outline-offset: -2px; }}
.bar {{ position: absolute; left: 50%; transform: translateX(-50%); bottom: 8px; width: min(60%, 320px); text-align: center; pointer-events: none; }}
.bar .ramp {{ height: 10px; border: 1px solid #999; background: linear-gradient(to right, {stops}); }}
.bar .ticks {{ display: flex; justify-content: space-between; }}
.msg {{ position: absolute; top: 40%; width: 100%; text-align: center; }}
</style></head><body>
<canvas id="view" aria-label="{title}"></canvas>
{bar}
<script id="curvlib-data" type="application/json">{data}</script>
<script>{script}</script>
</body></html>
"""


def _b64(array, dtype):
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode("ascii")


def _rotation(azimuth, elevation):
    """World-to-view rotation: z up, seen from `azimuth` (deg, about z) and `elevation` (deg)."""
    a, e = np.radians(azimuth), np.radians(elevation)
    eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])  # from the centre to the eye
    up = np.array([0.0, 0.0, 1.0])
    x = np.cross(up, eye)
    x = x / np.linalg.norm(x) if np.linalg.norm(x) > 1e-12 else np.array([1.0, 0, 0])
    y = np.cross(eye, x)
    return np.stack([x, y, eye])  # rows: view axes in world coordinates


def interactive_view(V, F, values=None, *, name, cmap="RdBu_r", clim=None, symmetric=True, robust=True, title="",
                     color=(0.8, 0.8, 0.82), azimuth=-40.0, elevation=30.0, height=420, caption=None,
                     relative_to="book", embed=None):
    """A rotatable 3D view of a mesh coloured by a per-vertex scalar.

    The view is one small HTML page with the mesh data and curvlib's own
    WebGL viewer inlined (no library, no network, no kernel): drag to rotate,
    click the view (or hold Ctrl/⌘) and use the wheel to zoom, two fingers
    on a touch screen, double-click to reset. The returned object displays
    it in a lazily loaded ``<iframe>``: in the book's build the page is
    written to :func:`views_dir` and the iframe points at it; anywhere else
    it is embedded in the iframe (``srcdoc``), so it shows in JupyterLab,
    Colab or a notebook copied out of the repository.

    Parameters
    ----------
    V, F : mesh
    values : (n,) float array, optional
        Per-vertex scalar; omitted: a plain colour.
    name : str
        File stem, letters, digits, ``-`` and ``_`` only; unique per book.
    cmap : str
        Matplotlib colour map. Signed curvature: a diverging map, centred at 0.
    clim : (float, float), optional
        Colour limits; default robust ones, as :func:`curvature_figure`:
        ``+-`` the 98th percentile of ``|values|`` if `symmetric`, else the
        2nd and 98th percentiles.
    symmetric : bool
        Centre the default colour limits at 0.
    robust : bool
        Default limits from percentiles (True) or the extremes (False).
    title : str
        Label of the colour bar.
    color : (float, float, float)
        Colour used when `values` is omitted.
    azimuth, elevation : float
        Initial viewing direction in degrees (z is up).
    height : int
        Height of the iframe in pixels.
    caption : str, optional
        Text under the view (also the iframe's accessible title).
    relative_to : str
        Folder of the displaying page relative to the book root; the iframe
        source is computed from it (pages live in ``book/``).
    embed : bool, optional
        Embed the page in the iframe (True) or write it to :func:`views_dir`
        and link it (False). Default: link in the book's build
        (:func:`in_book_build`), embed everywhere else.

    Returns
    -------
    InteractiveView

    Examples
    --------
    >>> import os, tempfile, curvlib, curvlib.plotting
    >>> s = curvlib.shapes.icosphere(2)
    >>> view = curvlib.plotting.interactive_view(s.V, s.F, s.V[:, 2], name="demo", title="z", embed=True)
    >>> view.src is None, view.path is None, "srcdoc=" in view._repr_html_()
    (True, True, True)
    >>> os.environ["CURVLIB_VIEWS_DIR"] = tempfile.mkdtemp()
    >>> view = curvlib.plotting.interactive_view(s.V, s.F, s.V[:, 2], name="demo", title="z", embed=False)
    >>> view.src, view.path.stat().st_size < 100_000
    ('../views/demo.html', True)
    """
    from matplotlib import colormaps

    if not re.fullmatch(r"[A-Za-z0-9_-]+", str(name)):
        raise ValueError(f"view name must use letters, digits, '-' and '_' only; got {name!r}")
    V, F = check_mesh(V, F)
    from .vertex_normals import vertex_normals

    N = vertex_normals(V, F)
    ramp = colormaps[cmap]
    if values is None:
        rgb = np.tile(np.asarray(color, dtype=float), (len(V), 1))
        bar = ""
    else:
        values = np.asarray(values, dtype=float)
        if values.shape != (len(V),):
            raise MeshError(f"values must have shape ({len(V)},); got {values.shape}")
        if clim is None:
            clim = _default_clim(values, symmetric, robust)
        lo, hi = clim
        t = np.clip((values - lo) / ((hi - lo) or 1.0), 0, 1)
        rgb = ramp(np.nan_to_num(t, nan=0.5))[:, :3]
        rgb[~np.isfinite(values)] = 0.6
        stops = ", ".join(
            "rgb({:.0f},{:.0f},{:.0f})".format(*(255 * np.asarray(ramp(x)[:3]))) for x in np.linspace(0, 1, 11)
        )
        mid = f"<span>{(lo + hi) / 2:.3g}</span>"
        bar = (f'<div class="bar"><div>{html.escape(title)}</div><div class="ramp"></div>'
               f'<div class="ticks"><span>{lo:.3g}</span>{mid}<span>{hi:.3g}</span></div></div>')
    if values is None:
        stops = "#ccc, #ccc"
    center = 0.5 * (V.min(axis=0) + V.max(axis=0))
    radius = float(np.linalg.norm(V - center, axis=1).max()) or 1.0
    data = {
        "positions": _b64(V, "<f4"), "normals": _b64(N, "<f4"), "faces": _b64(F, "<u4"),
        "colors": _b64(np.round(255 * rgb), "u1"),
        "rotation": _rotation(azimuth, elevation).ravel().tolist(), "center": center.tolist(), "radius": radius,
    }
    script = (pathlib.Path(__file__).with_name("_viewer.js")).read_text()
    page = _PAGE.format(title=html.escape(caption or title or name), stops=stops, bar=bar,
                        data=json.dumps(data), script=script)
    if embed is None:
        embed = not in_book_build()
    if embed:
        return InteractiveView(None, None, height, caption, page)
    folder = views_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.html"
    path.write_text(page, encoding="utf-8")
    depth = len(pathlib.PurePosixPath(relative_to).parts) if relative_to else 0
    return InteractiveView(path, "../" * depth + f"views/{name}.html", height, caption, page)
