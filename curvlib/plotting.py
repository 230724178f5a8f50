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

__all__ = ["to_pyvista", "curvature_figure", "interactive_view", "InteractiveView", "views_dir"]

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


def curvature_figure(V, F, values, *, name="K", cmap="RdBu_r", clim=None, symmetric=True,
                     window_size=(720, 480), camera=None, show_edges=False, zoom=1.0):
    """An off-screen plotter showing a per-vertex scalar on the mesh.

    Signed curvature uses a diverging colour map centred at 0 (``symmetric``:
    the colour limits are ``+-max|values|`` unless `clim` is given).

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
        if symmetric:
            m = float(np.nanmax(np.abs(values))) or 1.0
            clim = (-m, m)
        else:
            clim = (float(np.nanmin(values)), float(np.nanmax(values)))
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


class InteractiveView:
    """A viewer page written to disk, displayed as a lazily loaded ``<iframe>``.

    Attributes
    ----------
    path : pathlib.Path
        The self-contained HTML file.
    src : str
        The URL the iframe uses, relative to the page that displays it.
    """

    def __init__(self, path, src, height, caption):
        self.path, self.src, self.height, self.caption = pathlib.Path(path), src, int(height), caption

    def _repr_html_(self):
        title = html.escape(self.caption or "interactive 3D view")
        return (
            f'<figure class="curvlib-view"><iframe class="curvlib-3d" src="{html.escape(self.src)}" '
            f'title="{title}" loading="lazy" style="width:100%;height:{self.height}px;border:1px solid #ddd;'
            f'border-radius:4px;background:#fff"></iframe>'
            f'<figcaption>{title} (drag to rotate, scroll or pinch to zoom, double-click to reset)</figcaption></figure>'
        )

    def __repr__(self):
        return f"InteractiveView({self.path.name})"


_PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; background: #fff; font: 12px sans-serif; color: #222; overflow: hidden; }}
#view {{ width: 100%; height: 100%; display: block; touch-action: none; cursor: grab; }}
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


def interactive_view(V, F, values=None, *, name, cmap="RdBu_r", clim=None, symmetric=True, title="",
                     color=(0.8, 0.8, 0.82), azimuth=-40.0, elevation=30.0, height=420, caption=None,
                     relative_to="book"):
    """Write a rotatable 3D view of a mesh coloured by a per-vertex scalar.

    The view is one small HTML file with the mesh data and curvlib's own
    WebGL viewer inlined (no library, no network, no kernel): drag to rotate,
    wheel or pinch to zoom, double-click to reset. The returned object
    displays it in a lazily loaded ``<iframe>`` in a notebook or book page.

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
        Colour limits; default ``+-max|values|`` if `symmetric`, else min/max.
    symmetric : bool
        Centre the default colour limits at 0.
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

    Returns
    -------
    InteractiveView

    Examples
    --------
    >>> import os, tempfile, curvlib, curvlib.plotting
    >>> os.environ["CURVLIB_VIEWS_DIR"] = tempfile.mkdtemp()
    >>> s = curvlib.shapes.icosphere(2)
    >>> view = curvlib.plotting.interactive_view(s.V, s.F, s.V[:, 2], name="demo", title="z")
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
            finite = values[np.isfinite(values)]
            m = float(np.max(np.abs(finite))) if finite.size else 1.0
            clim = (-m, m) if symmetric else (float(finite.min()), float(finite.max()))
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
    folder = views_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.html"
    path.write_text(page, encoding="utf-8")
    depth = len(pathlib.PurePosixPath(relative_to).parts) if relative_to else 0
    return InteractiveView(path, "../" * depth + f"views/{name}.html", height, caption)
