"""Small interpolation helpers shared by the contact, mesh and dynamics stages."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["interp_last_axis", "interp_rows", "interp_rows_last_axis", "interp_shared_grid", "loglog_points",
           "interpolate_loglog", "row_cells"]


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
    index, weight = row_cells(grid, at)
    return rows[index] + weight[..., None] * (rows[index + 1] - rows[index])


def row_cells(grid: NDArray[np.float64], at: NDArray[np.float64]) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Cell index (0 .. n-2) and weight (clamped to [0, 1]) of each ``at`` on ``grid``, as
    :func:`interp_rows` interpolates between rows ``index`` and ``index + 1``."""
    at = np.asarray(at, dtype=np.float64)
    index = np.clip(np.searchsorted(grid, at, side="right") - 1, 0, grid.size - 2)
    weight = np.clip((at - grid[index]) / (grid[index + 1] - grid[index]), 0.0, 1.0)
    return index, weight


def _column_cells(grid: NDArray[np.float64], x: NDArray[np.float64],
                  clamp: bool) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Cell and fraction of each ``x`` as :func:`interp_last_axis` reads a row: held below
    ``grid[0]``, clamped or extrapolated above ``grid[-1]``."""
    idx = np.clip(np.searchsorted(grid, x, side="right") - 1, 0, grid.size - 2)
    b = np.maximum((x - grid[idx]) / (grid[idx + 1] - grid[idx]), 0.0)
    return idx, np.minimum(b, 1.0) if clamp else b


def interp_last_axis(grid: NDArray[np.float64], rows: NDArray[np.float64], x: NDArray[np.float64],
                     clamp: bool) -> NDArray[np.float64]:
    """Piecewise-linear value of each row of ``rows`` at its own ``x``, extrapolated above.

    Parameters
    ----------
    grid : ndarray, shape (m,)
        Increasing abscissae of the last axis of ``rows`` (e.g. pair deflections, m).
    rows : ndarray, shape (..., m)
        One curve per leading index.
    x : ndarray, shape (...)
        Where to read each curve (same leading shape as ``rows``). Below ``grid[0]`` the
        first value is held.
    clamp : bool
        Hold the last value above ``grid[-1]`` (True) or continue the last cell's line.

    Returns
    -------
    ndarray, shape (...)
    """
    idx, b = _column_cells(grid, x, clamp)
    lo = np.take_along_axis(rows, idx[..., None], axis=-1)[..., 0]
    hi = np.take_along_axis(rows, idx[..., None] + 1, axis=-1)[..., 0]
    return lo + b * (hi - lo)


def interp_rows_last_axis(grid: NDArray[np.float64], rows: NDArray[np.float64], at: NDArray[np.float64],
                          last_grid: NDArray[np.float64], x: NDArray[np.float64],
                          clamp: bool) -> NDArray[np.float64]:
    """``interp_last_axis(last_grid, interp_rows(grid, rows, at), x, clamp)``, bit for bit,
    without the intermediate table.

    Reads each interpolated row only at the two columns that bracket its ``x``, with the same
    floating-point operations in the same order as the two-step form (so the result is
    identical), at the cost of ``at.size`` instead of ``at.size * rows.shape[1]`` values.

    Parameters
    ----------
    grid : ndarray, shape (n,)
        Increasing abscissae of the rows.
    rows : ndarray, shape (n, m)
        The table.
    at : ndarray, shape (...)
        Where to interpolate between rows (clamped as :func:`interp_rows` clamps).
    last_grid : ndarray, shape (m,)
        Increasing abscissae of the columns.
    x : ndarray, shape (...)
        Where to read each interpolated row (as :func:`interp_last_axis`).
    clamp : bool
        As :func:`interp_last_axis`.

    Returns
    -------
    ndarray, shape (...)
    """
    index, weight = row_cells(grid, at)
    idx, b = _column_cells(last_grid, x, clamp)

    def row_value(column: NDArray[np.intp]) -> NDArray[np.float64]:
        below, above = rows[index, column], rows[index + 1, column]
        return below + weight * (above - below)

    lo, hi = row_value(idx), row_value(idx + 1)
    return lo + b * (hi - lo)


def interp_shared_grid(x: NDArray[np.float64], xp: NDArray[np.float64],
                       fp: NDArray[np.float64]) -> NDArray[np.float64]:
    """``np.stack([np.interp(x, xp, row) for row in fp])``, bit for bit, in one pass.

    Every row of ``fp`` is tabulated on the same increasing ``xp``, so the cell of each ``x``
    is found once. The arithmetic is numpy's own (``numpy/_core/src/multiarray/compiled_base.c``,
    ``arr_interp``): ``slope * (x - xp[j]) + fp[j]``, retried from the right node where that is
    NaN, ``fp[j]`` where ``x == xp[j]``, and the end values outside ``[xp[0], xp[-1]]``
    (bit for bit where numpy's C code does not fuse the multiply and the add, as on x86-64).

    Parameters
    ----------
    x : ndarray, shape (k,)
        Where to interpolate.
    xp : ndarray, shape (m,)
        Increasing abscissae, m >= 2.
    fp : ndarray, shape (n, m)
        One row of ordinates per curve.

    Returns
    -------
    ndarray, shape (n, k)
    """
    x = np.asarray(x, dtype=np.float64)
    xp = np.asarray(xp, dtype=np.float64)
    fp = np.asarray(fp, dtype=np.float64)
    j = np.clip(np.searchsorted(xp, x, side="right") - 1, 0, xp.size - 2)
    left, right = fp[:, j], fp[:, j + 1]
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        slope = (right - left) / (xp[j + 1] - xp[j])
        out = slope * (x - xp[j]) + left
        retry = np.isnan(out)
        if retry.any():
            again = slope * (x - xp[j + 1]) + right
            again = np.where(np.isnan(again) & (left == right), left, again)
            out = np.where(retry, again, out)
    out = np.where(x == xp[j], left, out)
    out = np.where(x < xp[0], fp[:, :1], out)
    out = np.where(x >= xp[-1], fp[:, -1:], out)
    out = np.where(np.isnan(x), np.nan, out)
    return out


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
