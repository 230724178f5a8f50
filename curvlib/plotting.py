"""Figures of meshes and curvature with PyVista (imported on demand).

``import curvlib`` does not import this module; ``import curvlib.plotting``
imports pyvista. Rendering is off-screen, so it works headless: set
``VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow`` (the Makefile does) to
render through EGL without an X server.

Two kinds of output suit a static book:

* :func:`curvature_figure` returns a :class:`pyvista.Plotter` whose
  ``show()`` (with the ``static`` Jupyter backend) embeds a PNG;
* :func:`interactive_view` exports the same scene as a self-contained vtk.js
  page (no kernel, no network) and returns an object that displays it in a
  lazily loaded ``<iframe>``, so a reader can rotate and zoom it.
"""

import html
import os
import pathlib
import re

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np  # noqa: E402
import pyvista as pv  # noqa: E402

from .check_mesh import MeshError, check_mesh  # noqa: E402

__all__ = ["to_pyvista", "curvature_figure", "interactive_view", "InteractiveView", "views_dir"]

pv.OFF_SCREEN = True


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
               scalar_bar_args=dict(title=name, color="black", vertical=False, position_x=0.25,
                                    position_y=0.03, width=0.5, height=0.08, fmt="%.2g"))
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
    """A vtk.js page written to disk, displayed as a lazily loaded ``<iframe>``.

    Attributes
    ----------
    path : pathlib.Path
        The self-contained HTML file (vtk.js inlined; no network needed).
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
            f'<figcaption>{title} (drag to rotate, scroll to zoom)</figcaption></figure>'
        )

    def __repr__(self):
        return f"InteractiveView({self.path.name})"


def interactive_view(plotter, name, *, height=420, caption=None, relative_to="book"):
    """Export a plotter's scene as a stand-alone interactive vtk.js page.

    Parameters
    ----------
    plotter : pyvista.Plotter
        The scene (e.g. from :func:`curvature_figure`).
    name : str
        File stem, letters, digits, ``-`` and ``_`` only; unique per book.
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
    """
    if not re.fullmatch(r"[A-Za-z0-9_-]+", name):
        raise ValueError(f"view name must use letters, digits, '-' and '_' only; got {name!r}")
    folder = views_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.html"
    _export_vtkjs(plotter, path)
    depth = len(pathlib.PurePosixPath(relative_to).parts) if relative_to else 0
    return InteractiveView(path, "../" * depth + f"views/{name}.html", height, caption)


def _export_vtkjs(plotter, path):
    """Write the plotter's scene as a stand-alone vtk.js page, with no network.

    trame-pyvista exports through a local trame server, whose optional
    VTK-wasm module would otherwise try to download its WebAssembly files:
    pointing it at an empty local folder keeps it offline. What the server
    prints while starting is captured, not shown in the page.
    """
    import contextlib
    import io
    import tempfile

    empty = pathlib.Path(tempfile.gettempdir()) / "curvlib-no-vtk-wasm"
    empty.mkdir(exist_ok=True)
    os.environ["VTK_WASM_DIR_OVERRIDE"] = str(empty)
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        plotter.trame.export_html(str(path))
