r"""Compiled forming of the face-slice pair laws (numba), for :func:`roughgear.face_laws.face_laws`.

Class k's law at deflection node j is the mean over the class's N slices of the uniform law
read, linearly between its nodes, at d_j - Q_ki (0 at and below zero approach):

.. math::

    F_k(s, d_j) = \frac{1}{N} \sum_{i=1}^{N} \bigl[(1 - w_{ij}) F(s, d_{a_{ij}})
                  + w_{ij} F(s, d_{a_{ij} + 1})\bigr],

with a_ij the node cell of d_j - Q_ki and w_ij its fraction. Because the gaps Q_ki of a class
are sorted, d_j - Q_ki falls as i rises, so the cells are found by one walk down the grid
(no search per slice), and the slices' weights on each node are summed first: a node then
enters the law once, with its summed weight, whatever the number of slices that read it.
The work is (positions) x (distinct nodes a law reads), about a twentieth of the dense
matrix product F [M_1 ... M_K] it replaces (64 classes of the default grids: 0.035 s against
0.16 s, ``benchmarks/bench_dynamics.py``); the laws agree with it to 1e-15 of the largest
force (the sums are taken in another order).

Face laws are formed only where the dynamics run (numba loaded for the integrator anyway)
and by the loaded transmission error of a helix model; machine code cached on disk.
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, error_model="numpy")
def shifted_means(deflection, force_t, shapes, weight, touched, acc, out):  # pragma: no cover - compiled
    """Every class's law at every node, into ``out`` (classes, positions, deflections).

    Parameters
    ----------
    deflection : ndarray, shape (n_d,)
        Increasing deflection grid from 0 [m].
    force_t : ndarray, shape (n_d, n_s)
        The uniform law, deflection first (C-contiguous) [N].
    shapes : ndarray, shape (K, N)
        Each class's gaps, sorted ascending, >= 0 [m].
    weight, touched, acc : ndarray, shapes (n_d,), (2 N,) int64, (n_s,)
        Work arrays, ``weight`` all 0 (left so); passed in, as allocating them here would
        load numba's array-function module (about 0.3 s of every job's start-up).
    out : ndarray, shape (K, n_s, n_d)
        Filled with F_k(s, d_j) at [k, s, j].
    """
    n_d, n_s = force_t.shape
    n_classes, n = shapes.shape
    share = 1.0 / n
    for k in range(n_classes):
        for j in range(n_d):
            dj = deflection[j]
            a = j
            m = 0
            for i in range(n):
                x = dj - shapes[k, i]
                if not x > 0.0:  # this slice and every later one (larger gaps) out of contact
                    break
                while a > 0 and deflection[a] > x:  # (below the first node: cell 0, extrapolated)
                    a -= 1
                cell = min(a, n_d - 2)
                if x == deflection[cell]:  # on a node: all weight on it
                    if weight[cell] == 0.0:
                        touched[m] = cell
                        m += 1
                    weight[cell] += share
                else:
                    w = (x - deflection[cell]) / (deflection[cell + 1] - deflection[cell])
                    # a node listed twice (its weight still 0 after a 0 share) adds 0 the
                    # second time: its weight is reset when it is first used below
                    if weight[cell + 1] == 0.0:
                        touched[m] = cell + 1
                        m += 1
                    weight[cell + 1] += share * w
                    if weight[cell] == 0.0:
                        touched[m] = cell
                        m += 1
                    weight[cell] += share * (1.0 - w)
            for s in range(n_s):
                acc[s] = 0.0
            for t in range(m):
                b = touched[t]
                wb = weight[b]
                row = force_t[b]
                for s in range(n_s):
                    acc[s] += wb * row[s]
                weight[b] = 0.0
            for s in range(n_s):
                out[k, s, j] = acc[s]


@numba.njit(cache=True, error_model="numpy")
def gradient_rows(rows, a, b, c, uniform_step, out):  # pragma: no cover - compiled
    """numpy.gradient of every row of ``rows`` (R, n) along its last axis, second order
    inside and at both ends, into ``out``, with numpy's own expressions and order of
    operations, so both give the same bits where neither fuses a multiply and an add
    (``tests/test_face_laws.py``).

    Parameters
    ----------
    rows : ndarray, shape (R, n), n >= 3
    a, b, c : ndarray, shape (n,)
        numpy.gradient's coefficients of the three nodes each output node reads (for a
        non-uniform grid; :func:`gradient_coefficients`); unused with ``uniform_step``.
    uniform_step : float
        The grid step where numpy.gradient takes the grid as uniform (every step equal),
        else 0 (a grid's steps are never 0).
    out : ndarray, shape (R, n)
    """
    n_rows, n = rows.shape
    for r in range(n_rows):
        f = rows[r]
        o = out[r]
        if uniform_step != 0.0:  # (a decreasing uniform grid has a negative step)
            h = uniform_step
            for j in range(1, n - 1):
                o[j] = (f[j + 1] - f[j - 1]) / (2.0 * h)
            o[0] = (-1.5 / h) * f[0] + (2.0 / h) * f[1] + (-0.5 / h) * f[2]
            o[n - 1] = (0.5 / h) * f[n - 3] + (-2.0 / h) * f[n - 2] + (1.5 / h) * f[n - 1]
        else:
            for j in range(1, n - 1):
                o[j] = a[j] * f[j - 1] + b[j] * f[j] + c[j] * f[j + 1]
            o[0] = a[0] * f[0] + b[0] * f[1] + c[0] * f[2]
            o[n - 1] = a[n - 1] * f[n - 3] + b[n - 1] * f[n - 2] + c[n - 1] * f[n - 1]


def gradient_coefficients(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """numpy.gradient's coefficients on the grid ``x`` (n >= 3, edge order 2), as
    :func:`gradient_rows` takes them: (a, b, c) per output node (the end nodes read nodes
    0-2 and n-3 .. n-1), or the step where numpy takes the grid as uniform."""
    dx = np.diff(np.asarray(x, dtype=np.float64))
    a, b, c = np.zeros(x.size), np.zeros(x.size), np.zeros(x.size)
    if (dx == dx[0]).all():  # numpy.gradient's own test for a uniform coordinate
        return a, b, c, float(dx[0])
    dx1, dx2 = dx[0:-1], dx[1:]
    a[1:-1] = -(dx2) / (dx1 * (dx1 + dx2))
    b[1:-1] = (dx2 - dx1) / (dx1 * dx2)
    c[1:-1] = dx1 / (dx2 * (dx1 + dx2))
    dx1, dx2 = dx[0], dx[1]
    a[0] = -(2. * dx1 + dx2) / (dx1 * (dx1 + dx2))
    b[0] = (dx1 + dx2) / (dx1 * dx2)
    c[0] = - dx1 / (dx2 * (dx1 + dx2))
    dx1, dx2 = dx[-2], dx[-1]
    a[-1] = (dx2) / (dx1 * (dx1 + dx2))
    b[-1] = - (dx2 + dx1) / (dx1 * dx2)
    c[-1] = (2. * dx2 + dx1) / (dx2 * (dx1 + dx2))
    return a, b, c, 0.0
