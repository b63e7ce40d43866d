"""Compiled kernels of Algorithm 1's hill climbing (numba), for :func:`roughgear.asperity.build_catalogue`.

The numpy path finds each node's steepest-ascent neighbour from eight shifted views of the
grid, its root by pointer jumping and the basins by a stable sort of the labels. These
kernels do the same in a few passes over the nodes, written so that the branches left in
their loops are the predictable ones (times at 512^2, 10449 peaks, on the 2-core machine
of 2026-12-24):

1. :func:`ascent`, the steepest-ascent parent of every node: the highest of the 8
   neighbours, read in the numpy path's neighbour order with a strict ``>`` (ties to the
   first), cells outside the grid at -inf, a move only to a strictly higher neighbour.
   Roots are coded in place, negative: :data:`PEAK` or :data:`OTHER_ROOT`. The interior
   loop is written as selects over unsigned indices, which the compiler vectorises
   (0.2 ms, against 1.1 ms for a loop over an offset table). :func:`peak_nodes` lists the
   peaks; numpy sorts them (highest first) and the asperity of rank k is coded -2 - k.
2. :func:`basin_labels`: every node's root code by pointer jumping in place (:func:`settle`,
   ``p[i] = p[p[i]]``) in sweeps alternately forward and backward. A sweep in place
   compresses at once a path whose steps all point back against its direction, so two
   full sweeps leave 2 % of the nodes unsettled (the longest ascent is 23 steps, the mean
   2.9), which two more sweeps over their list settle: 0.27 ms. A walk per node with
   memoised roots, the earlier kernel, spent 1.6 ms, mostly in mispredicted branches.
   Then the basin sizes, counted per quarter of the grid.
3. :func:`grouped_heights`, a counting sort of the labels (stable, so each basin keeps the
   grid order), the four quarters of the grid filled side by side.
4. :func:`truncated_counts`, the truncated node counts of :func:`roughgear.asperity.truncated_counts`,
   a vectorised comparison per basin and level (for a few levels; numpy searches for many).

Only comparisons and copies of the heights: both paths give the same catalogue exactly
(``tests/test_asperity.py``). The index arrays are int32 where the grid has fewer than
2^31 - 1 nodes (half the memory traffic of int64) and int64 beyond; numba compiles each. No
centred copy of the grid is made: the kernels subtract the mean where they read a height,
the same subtraction as the numpy path's.

Imported only when the compiled path runs (numba's import costs about 0.3 s); machine code
cached on disk.
"""

from __future__ import annotations

import numba
import numpy as np

#: Codes of the roots in the parent array, all negative (a node index is not): a node that
#: climbs to no peak carries OTHER_ROOT, the asperity of rank k carries -2 - k.
OTHER_ROOT = -1
PEAK = -2

#: The neighbour order of :func:`ascent`'s interior loop, written out there; it must be
#: ``roughgear.asperity._NEIGHBOURS`` (checked by ``tests/test_asperity.py``).
NEIGHBOURS = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1))


@numba.njit(cache=True)
def _edge_parent(z, mean, r, c, dr, dc):
    """Steepest-ascent parent of a node of the boundary ring (heights ``z - mean``), or
    :data:`OTHER_ROOT` (the ring holds no peak)."""
    ny, nx = z.shape
    best = -np.inf
    best_index = -1
    for q in range(8):
        rr = r + dr[q]
        cc = c + dc[q]
        if 0 <= rr < ny and 0 <= cc < nx:
            v = z[rr, cc] - mean
            if v > best:
                best = v
                best_index = q
    if best > z[r, c] - mean:
        return (r + dr[best_index]) * nx + c + dc[best_index]
    return OTHER_ROOT


@numba.njit(cache=True, inline="always")
def _higher(flat, index, mean, best, step):
    """(height, index) of the neighbour at ``index`` if strictly higher than ``best``, else
    (``best``, ``step``): one select of :func:`ascent`'s scan (ties keep the earlier)."""
    v = flat[index] - mean
    if v > best:
        return v, index
    return best, step


@numba.njit(cache=True)
def ascent(z, mean, dr, dc, parent):
    """Steepest-ascent parent (flat index) of every node, or the code of a root.

    Parameters
    ----------
    z : ndarray, shape (ny, nx)
        Heights, finite, C-contiguous.
    mean : float
        Subtracted from every height before it is compared: the comparisons are those of
        the numpy path, which centres the grid first (a difference of two heights may round
        to zero after centring), without a centred copy of the grid in memory.
    dr, dc : ndarray of int64, shape (8,)
        Neighbour offsets in tie-breaking order (:data:`NEIGHBOURS`), for the boundary ring.
    parent : ndarray of int32 or int64, shape (ny * nx,)
        Output: the highest neighbour if it is strictly higher; else :data:`PEAK` at an
        interior node strictly higher than all 8 neighbours, :data:`OTHER_ROOT` at a
        plateau or boundary maximum.

    Returns
    -------
    int
        The number of peaks.

    Notes
    -----
    The interior loop reads the eight neighbours in :data:`NEIGHBOURS` order and keeps the
    first maximum (a strict ``>``). Unsigned indices, so that numba does not wrap negative
    ones, and selects instead of an offset table let the compiler vectorise it.
    """
    ny, nx = z.shape
    flat = z.ravel()
    one = np.uintp(1)
    width = np.uintp(nx)
    peaks = 0
    for r in range(1, ny - 1):
        mid = np.uintp(r * nx)
        up = mid - width
        down = mid + width
        for c in range(1, nx - 1):
            cc = np.uintp(c)
            best = flat[up + cc - one] - mean
            step = up + cc - one
            best, step = _higher(flat, up + cc, mean, best, step)
            best, step = _higher(flat, up + cc + one, mean, best, step)
            best, step = _higher(flat, mid + cc - one, mean, best, step)
            best, step = _higher(flat, mid + cc + one, mean, best, step)
            best, step = _higher(flat, down + cc - one, mean, best, step)
            best, step = _higher(flat, down + cc, mean, best, step)
            best, step = _higher(flat, down + cc + one, mean, best, step)
            node = mid + cc
            h = flat[node] - mean
            # both int64 (numba unifies uintp with int64 to float64)
            code = PEAK if h > best else OTHER_ROOT
            parent[node] = np.int64(step) if best > h else code
            peaks += h > best
    for c in range(nx):
        parent[c] = _edge_parent(z, mean, 0, c, dr, dc)
        parent[(ny - 1) * nx + c] = _edge_parent(z, mean, ny - 1, c, dr, dc)
    for r in range(1, ny - 1):
        parent[r * nx] = _edge_parent(z, mean, r, 0, dr, dc)
        parent[r * nx + nx - 1] = _edge_parent(z, mean, r, nx - 1, dr, dc)
    return peaks


@numba.njit(cache=True)
def peak_nodes(parent, n_peaks):
    """Flat indices, ascending, of the nodes :func:`ascent` coded :data:`PEAK`."""
    out = np.empty(n_peaks, dtype=np.int64)
    k = 0
    for i in range(parent.shape[0]):
        if parent[i] == PEAK:
            out[k] = i
            k += 1
    return out


@numba.njit(cache=True)
def _jump(p, i):
    """``p[i] = p[p[i]]`` unless ``p[i]`` is a root code (negative); whether ``p[i]`` is still
    a node index after it. Without a branch (a root code reads ``p[0]`` and keeps its value):
    whether a node is settled is no pattern a branch predictor can learn."""
    a = p[i]
    b = p[np.uintp(max(a, 0))]
    b = b if a >= 0 else a
    p[i] = b
    return b >= 0


@numba.njit(cache=True)
def _quarters(n):
    """Length m of the first three quarters of n nodes ([q m, (q + 1) m), q < 3; the last
    is [3 m, n)) and the start 4 m of the last quarter's tail."""
    m = n // 4
    return m, 4 * m


@numba.njit(cache=True)
def settle(code):
    """Replace every node index in ``code`` by the root code it leads to, in place.

    Pointer jumping (:func:`_jump`) in sweeps, alternately forward and backward: a forward
    sweep over all nodes, a backward one that lists the nodes still unsettled (about 2 % of
    them at 512^2), then sweeps over that list, shortened as they go, until it is empty.
    Returns the number of sweeps.
    """
    n = code.shape[0]
    for j in range(n):
        _jump(code, np.uintp(j))
    unsettled = np.empty_like(code)
    left = 0
    for j in range(n - 1, -1, -1):
        unsettled[left] = j
        left += _jump(code, np.uintp(j))
    # the list holds nodes in descending order: read from its end, a sweep runs forward
    low, high = 0, left
    sweeps = 2
    while high > low:
        kept = 0
        if sweeps % 2 == 0:  # forward; survivors packed at the end, behind the reading
            for j in range(high - 1, low - 1, -1):
                node = unsettled[j]
                unsettled[high - 1 - kept] = node
                kept += _jump(code, np.uintp(node))
            low = high - kept
        else:  # backward; survivors packed at the start
            for j in range(low, high):
                node = unsettled[j]
                unsettled[low + kept] = node
                kept += _jump(code, np.uintp(node))
            high = low + kept
        sweeps += 1
    return sweeps


@numba.njit(cache=True)
def basin_labels(code, n_asperities):
    """Settle every node on its root's code (:func:`settle`) and count the nodes of each
    label in each quarter of the grid.

    Parameters
    ----------
    code : ndarray of int32 or int64, shape (n,)
        :func:`ascent`'s parents, with the asperity of rank k coded -2 - k at its peak
        (and :data:`OTHER_ROOT` at the other roots). Overwritten: each node then holds its
        root's code, -2 - k for a node of asperity k, :data:`OTHER_ROOT` for one of none.
    n_asperities : int

    Returns
    -------
    count : ndarray of int64, shape (4, n_asperities + 1)
        ``count[q, k + 1]`` nodes of quarter q (:func:`_quarters`) carry label k (-1: none).

    Notes
    -----
    Neighbouring nodes mostly share a basin, so one histogram would make each increment
    wait for the one before; the four quarters of the grid are counted side by side.
    """
    settle(code)
    n = code.shape[0]
    m, tail = _quarters(n)
    count = np.zeros((4, n_asperities + 1), dtype=np.int64)
    for j in range(m):
        for q in range(4):
            count[q, -1 - code[np.uintp(q * m + j)]] += 1
    for j in range(tail, n):
        count[3, -1 - code[j]] += 1
    return count


@numba.njit(cache=True)
def grouped_heights(code, count, height, mean, out):
    """Heights ``height - mean`` of the labelled nodes grouped by asperity, each basin in grid
    order (a stable counting sort, as ``argsort(label, kind="stable")`` orders them).

    Parameters
    ----------
    code, count : ndarray
        :func:`basin_labels`'s codes and per-quarter counts. ``count`` is overwritten (it
        becomes the write cursors): each quarter of the grid fills its own part of every
        basin, the four side by side, since one cursor per basin would make each node wait
        for the one before.
    height : ndarray of float64, shape (n,)
        The grid's heights, flat.
    mean : float
        Subtracted from each height.
    out : ndarray of float64, shape (labelled nodes,)
        Output, the node heights grouped (allocated by the caller: numpy advises huge pages
        for a block of 4 MiB or more, which saves most of its page faults).

    Returns
    -------
    basin_size : ndarray of int64, shape (n_asperities,)
    """
    n_asperities = count.shape[1] - 1
    if out.shape[0] != code.shape[0] - (count[0, 0] + count[1, 0] + count[2, 0] + count[3, 0]):
        raise ValueError("out must hold one height per labelled node")
    size = np.empty(n_asperities, dtype=np.int64)
    total = 0
    for k in range(1, n_asperities + 1):
        start = total
        for q in range(4):
            nodes = count[q, k]
            count[q, k] = total
            total += nodes
        size[k - 1] = total - start
    n = code.shape[0]
    m, tail = _quarters(n)
    for j in range(m):
        for q in range(4):
            i = q * m + j
            k = -1 - code[i]  # column of asperity -2 - code
            if k > 0:
                out[count[q, k]] = height[i] - mean
                count[q, k] += 1
    for i in range(tail, n):
        k = -1 - code[i]
        if k > 0:
            out[count[3, k]] = height[i] - mean
            count[3, k] += 1
    return size


@numba.njit(cache=True)
def truncated_counts(node_height, basin_size, peak_height, sorted_levels, n_truncated):
    """Nodes of each of the first ``n_truncated`` basins above each of ``sorted_levels``.

    The counts of :func:`roughgear.asperity.truncated_counts`, level by level: a basin's
    nodes are compared with one level at a time (a loop the compiler vectorises), from the
    lowest up to the last level below the basin's peak; no node of a basin is higher than
    its peak, so the count is 0 from there on. Cost O(nodes x levels below their peak): for
    the few levels of a catalogue that is less than a search per node.

    Parameters
    ----------
    node_height : ndarray of float64
        The catalogue's node heights, grouped by asperity.
    basin_size : ndarray of int64
        Basin lengths, in the same order.
    peak_height : ndarray of float64
        Peak height of each basin, the highest of its nodes.
    sorted_levels : ndarray of float64, shape (n_levels,)
        Flat heights, ascending (NaN last, as numpy sorts them).
    n_truncated : int
        Basins to count, from the first.

    Returns
    -------
    ndarray of int64, shape (n_truncated, n_levels)
    """
    n_levels = sorted_levels.shape[0]
    counts = np.zeros((n_truncated, n_levels), dtype=np.int64)
    start = 0
    for k in range(n_truncated):
        end = start + basin_size[k]
        for b in range(n_levels):
            level = sorted_levels[b]
            if not peak_height[k] > level:
                break
            above = 0
            for j in range(start, end):
                above += node_height[j] > level
            counts[k, b] = above
        start = end
    return counts
