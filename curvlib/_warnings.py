"""The warning category curvlib emits about a mesh it can still work with."""

__all__ = ["MeshWarning"]


class MeshWarning(UserWarning):
    """Emitted when a mesh is usable but something about it is likely wrong.

    A subclass of :class:`UserWarning` (so it is shown by default), for
    example when :func:`curvlib.mean_curvature_flow` with
    ``on_degenerate="warn"`` goes on past flipped faces. Turn it into an
    error with ``warnings.simplefilter("error", curvlib.MeshWarning)``.

    Examples
    --------
    >>> import warnings, curvlib
    >>> issubclass(curvlib.MeshWarning, UserWarning)
    True
    """
