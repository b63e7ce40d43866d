"""Compiled inversion of the pair laws (numba), for :func:`roughgear.mesh.pair_force_table`.

Each position's law deflection(force) is inverted on the deflection grid: ``numpy.interp``
row by row, continued linearly beyond the law's last force with its last tangent. This
kernel walks each row's nodes once along the increasing grid (a merge, instead of one
``numpy.interp`` call per position) and evaluates numpy's own expressions
(``numpy/_core/src/multiarray/compiled_base.c``, ``arr_interp``: the node value where the
grid hits a node, ``slope * (x - x_j) + y_j`` otherwise, retried from the right node where
that is NaN), so both give the same bits (``tests/test_mesh.py``) where numpy's C code keeps
the multiply and the add apart, as its x86-64 builds do (a build that fuses them, possible
on aarch64, differs in the last bit).

Imported only where numba is already loaded (the in-process chain); machine code cached
on disk.
"""

from __future__ import annotations

import math

import numba


@numba.njit(cache=True)
def invert_rows(grid, deflection, force, last_tangent, out):
    """Pair force at every grid deflection of every position, into ``out``.

    Parameters
    ----------
    grid : ndarray, shape (m,)
        Deflections, increasing.
    deflection : ndarray, shape (n, k)
        The law's deflection at each of its forces, per position (non-decreasing).
    force : ndarray, shape (k,)
        The law's forces.
    last_tangent : ndarray, shape (n,)
        Tangent stiffness at the law's last force, per position.
    out : ndarray, shape (n, m)
    """
    n, k = deflection.shape
    m = grid.shape[0]
    for row in range(n):
        xp = deflection[row]
        first, last = xp[0], xp[k - 1]
        j = 0
        for i in range(m):
            x = grid[i]
            if x > last:
                out[row, i] = force[k - 1] + last_tangent[row] * (x - last)
                continue
            if x < first:
                out[row, i] = force[0]
                continue
            while j < k - 1 and xp[j + 1] <= x:
                j += 1
            if j == k - 1 or xp[j] == x:
                out[row, i] = force[j]
                continue
            slope = (force[j + 1] - force[j]) / (xp[j + 1] - xp[j])
            value = slope * (x - xp[j]) + force[j]
            if math.isnan(value):
                value = slope * (x - xp[j + 1]) + force[j + 1]
                if math.isnan(value) and force[j] == force[j + 1]:
                    value = force[j]
            out[row, i] = value
