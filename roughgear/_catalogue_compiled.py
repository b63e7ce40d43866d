"""Compiled kernel of Algorithm 1's hill climbing (numba), for :func:`roughgear.asperity.build_catalogue`.

The numpy path finds each node's steepest-ascent neighbour from eight shifted views of the
grid, its root by pointer jumping and the basins by a stable sort of the labels. This kernel
does the same in three loops: one pass over the nodes for the ascent direction (the
highest of the 8 neighbours, ties to the first in the numpy path's neighbour order, cells
outside the grid at -inf, a move only to a strictly higher neighbour), one walk per node
to its root with every node of the walk remembered, and a counting sort of the labels
(stable, so each basin keeps the grid order). Only comparisons and copies of the heights:
both paths give the same catalogue exactly (``tests/test_asperity.py``).

Imported only when the compiled path runs (numba's import costs about 0.3 s); machine code
cached on disk.
"""

from __future__ import annotations

import numba
import numpy as np

@numba.njit(cache=True)
def _edge_parent(z, r, c, dr, dc):
    """Steepest-ascent parent and peak flag of a node of the boundary ring."""
    ny, nx = z.shape
    best = -np.inf
    best_index = -1
    for q in range(8):
        rr = r + dr[q]
        cc = c + dc[q]
        if 0 <= rr < ny and 0 <= cc < nx:
            v = z[rr, cc]
            if v > best:
                best = v
                best_index = q
    if best > z[r, c]:
        return (r + dr[best_index]) * nx + c + dc[best_index]
    return r * nx + c


@numba.njit(cache=True)
def ascent(z, dr, dc):
    """Steepest-ascent parent (flat index) of every node and whether it is an interior peak.

    Parameters
    ----------
    z : ndarray, shape (ny, nx)
        Heights, finite, C-contiguous.
    dr, dc : ndarray of int64, shape (8,)
        Neighbour offsets in tie-breaking order (``roughgear.asperity._NEIGHBOURS``).

    Returns
    -------
    parent : ndarray of int64, shape (ny * nx,)
        The highest neighbour if it is strictly higher, else the node itself.
    peak : ndarray of bool, shape (ny * nx,)
        Interior nodes strictly higher than all 8 neighbours.

    Notes
    -----
    The interior loop reads the eight neighbours in the tie-breaking order and keeps the
    first maximum (a strict ``>``), which the compiler turns into selects, not branches.
    """
    ny, nx = z.shape
    flat = z.ravel()
    parent = np.empty(ny * nx, dtype=np.int64)
    peak = np.zeros(ny * nx, dtype=np.bool_)
    off = np.empty(8, dtype=np.int64)
    for q in range(8):
        off[q] = dr[q] * nx + dc[q]
    for r in range(1, ny - 1):
        row = r * nx
        for node in range(row + 1, row + nx - 1):
            best = flat[node + off[0]]
            step = off[0]
            for q in range(1, 8):
                v = flat[node + off[q]]
                if v > best:
                    best, step = v, off[q]
            higher = best > flat[node]
            parent[node] = node + step if higher else node
            peak[node] = not higher and flat[node] > best
    for c in range(nx):
        parent[c] = _edge_parent(z, 0, c, dr, dc)
        parent[(ny - 1) * nx + c] = _edge_parent(z, ny - 1, c, dr, dc)
    for r in range(1, ny - 1):
        parent[r * nx] = _edge_parent(z, r, 0, dr, dc)
        parent[r * nx + nx - 1] = _edge_parent(z, r, nx - 1, dr, dc)
    return parent, peak


@numba.njit(cache=True)
def roots(parent):
    """The fixed point reached from every node by following ``parent``.

    A walk from each node not yet settled finds its root, a second walk writes it on every
    node of the path, up to the first settled one: each node is written once, O(N).
    """
    n = parent.shape[0]
    root = np.full(n, -1, dtype=np.int64)
    for start in range(n):
        if root[start] >= 0:
            continue
        node = start
        while root[node] < 0 and parent[node] != node:
            node = parent[node]
        top = root[node] if root[node] >= 0 else node
        node = start
        while root[node] < 0:
            root[node] = top
            node = parent[node]
    return root


@numba.njit(cache=True)
def labels(root, asperity_of_root, n_asperities):
    """Asperity of every node (-1: none) and the node count of each label, -1 first."""
    n = root.shape[0]
    label = np.empty(n, dtype=np.int64)
    count = np.zeros(n_asperities + 1, dtype=np.int64)
    for i in range(n):
        k = asperity_of_root[root[i]]
        label[i] = k
        count[k + 1] += 1
    return label, count


@numba.njit(cache=True)
def grouped_heights(label, count, height):
    """Heights of the labelled nodes grouped by asperity, each basin in grid order (a stable
    counting sort, as ``argsort(label, kind="stable")`` orders them)."""
    n_asperities = count.shape[0] - 1
    offset = np.empty(n_asperities, dtype=np.int64)
    total = 0
    for k in range(n_asperities):
        offset[k] = total
        total += count[k + 1]
    out = np.empty(total, dtype=np.float64)
    for i in range(label.shape[0]):
        k = label[i]
        if k >= 0:
            out[offset[k]] = height[i]
            offset[k] += 1
    return out
