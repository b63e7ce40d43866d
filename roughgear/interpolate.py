"""Small interpolation helpers shared by the contact, mesh and dynamics stages."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["interp_rows", "loglog_points", "interpolate_loglog"]


def interp_rows(grid: NDArray[np.float64], rows: NDArray[np.float64],
                at: NDArray[np.float64]) -> NDArray[np.float64]:
    """Linear interpolation between the rows of a table tabulated on ``grid``.

    Parameters
    ----------
    grid : ndarray, shape (n,)
        Increasing abscissae of the rows (e.g. mesh positions, m).
    rows : ndarray, shape (n, m)
        One row of m values per grid point.
    at : ndarray
        Where to interpolate, any shape; clamped to [grid[0], grid[-1]].

    Returns
    -------
    ndarray, shape ``at.shape + (m,)``
    """
    at = np.asarray(at, dtype=np.float64)
    index = np.clip(np.searchsorted(grid, at, side="right") - 1, 0, grid.size - 2)
    weight = np.clip((at - grid[index]) / (grid[index + 1] - grid[index]), 0.0, 1.0)
    return rows[index] + weight[..., None] * (rows[index + 1] - rows[index])


def loglog_points(x: NDArray[np.float64], y: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """ln x and ln y of the finite positive points of y(x), sorted by x, repeated x dropped.

    The common first step of interpolating a curve such as K(P) linearly in log-log.
    """
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    order = np.argsort(x[ok])
    log_x, unique = np.unique(np.log(x[ok][order]), return_index=True)
    return log_x, np.log(y[ok][order])[unique]


def interpolate_loglog(x: np.ndarray, y: np.ndarray, x_new: np.ndarray) -> np.ndarray:
    """Interpolate y(x) linearly in log-log at ``x_new``; NaN outside the finite positive range."""
    out = np.full(np.shape(x_new), np.nan)
    lx, ly = loglog_points(x, y)
    if lx.size < 2:
        return out
    lnew = np.log(np.asarray(x_new, dtype=np.float64))
    inside = (lnew >= lx[0]) & (lnew <= lx[-1])
    out[inside] = np.exp(np.interp(lnew[inside], lx, ly))
    return out
