"""Compiled kernel of the proposed contact sweep (paper Eqs. 5-8 and 10), numba.

:func:`sweep` is :func:`roughgear.contact.proposed.proposed_curve`'s numpy path written as
loops over the asperities and their contacts: the same floating-point operations in
the same order (no fast-math, no fused multiply-adds), the same libm ``sqrt``, ``acos`` and
``pow``, and each level's sums taken over the asperities in catalogue order as
``numpy.bincount`` takes them, so both paths give the same bits
(``tests/contact/test_proposed.py``). What it saves is the temporaries: the numpy path
materialises about twenty arrays of the contacts' size, this kernel none (only arrays of the
levels' size and a table of the largest basin's node counts).
An asperity's contacts go through four loops over its levels (the truncated radii, the
``acos`` calls, the divisions and square roots, the regimes and sums): a call to libm
clobbers every vector register, so with the calls in a loop of their own the compiler
keeps the arithmetic of the third loop in SIMD registers, 8.95 -> 6.8-7.2 ms for the
benchmark's 469,776 contacts (IEEE division and ``sqrt`` round each lane as the scalar
instruction does: the same bits).

One host caveat: on a CPU with AVX-512 numpy evaluates ``arccos`` and ``power`` by Intel's
SVML, which is not correctly rounded, while this kernel calls the C library; there the two
paths agree to the last bits of a few contacts, not bit for bit (the tests check which
kind of host they run on). This project's machines are AMD EPYC, some without AVX-512
(x86-64-v3, bit for bit) and some with it (2026-12-24: avx512f, a few ulp).

Imported only when the compiled path runs (numba's import costs about 0.3 s, more than a
small sweep takes), with its machine code cached on disk (``cache=True``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

def kernel_array(array: np.ndarray) -> np.ndarray:
    """The array as the kernels are compiled for: C-contiguous and writeable (a copy if not)."""
    return np.require(array, requirements=("C", "W"))


# regime codes of roughgear.contact.laws (REGIME_NONE, REGIME_ELASTIC .. REGIME_PLASTIC)
_NONE, _ELASTIC, _EP1, _EP2, _PLASTIC = -1, 0, 1, 2, 3


@numba.njit(cache=True, error_model="numpy")
def _power(w, coefficient, exponent):
    """coefficient * w ** exponent; w^1 = w and w^0 = 1 exactly (as numpy's pow gives)."""
    if exponent == 1.0:
        return coefficient * w
    if exponent == 0.0:
        return coefficient * 1.0
    return coefficient * w**exponent


@numba.njit(cache=True, error_model="numpy")
def _count_at_least(flats, h, lo, hi):
    """Number of the decreasing ``flats`` >= h, searched in [lo, hi) (unsigned, as below)."""
    lo = np.uintp(lo)
    hi = np.uintp(hi)
    while lo < hi:
        mid = (lo + hi) >> np.uintp(1)
        if flats[mid] >= h:
            lo = mid + np.uintp(1)
        else:
            hi = mid
    return np.int64(lo)


@numba.njit(cache=True, error_model="numpy")
def sweep(heights, basin_start, basin_size, node_height, flats, spacing_x, spacing_y, eq5_pi, pi_squared,
          yield_squared, limits, effective_modulus, four_thirds_modulus, area_coef, area_exp, load_coef,
          load_exp, stiff_coef, stiff_exp, load, stiffness, area, counts):
    """Sum the contacts of every asperity at every flat height into the outputs.

    Parameters
    ----------
    heights, basin_start, basin_size, node_height : ndarray
        The catalogue (peaks highest first, basins contiguous in ``node_height``).
    flats : ndarray, shape (n,)
        Flat heights d, m, decreasing.
    spacing_x, spacing_y : float
        Grid spacings, m.
    eq5_pi, pi_squared, yield_squared : float
        ``eq5_factor * pi``, ``pi ** 2`` and ``(K H / 2 E*) ** 2`` as Python computes them.
    limits : ndarray, shape (3,)
        Upper w of the elastic, EP1 and EP2 regimes.
    effective_modulus, four_thirds_modulus : float
        E* and ``(4 / 3) * E*``, Pa.
    area_coef, area_exp, load_coef, load_exp, stiff_coef, stiff_exp : ndarray, shape (4,)
        The Kogut-Etsion fits per regime (:func:`roughgear.contact.laws.kogut_etsion_ratios`).
    load, stiffness, area : ndarray, shape (n,)
        Zeroed outputs, N, N/m, m^2 (on the generated patch).
    counts : ndarray of int64, shape (4, n)
        Zeroed contact counts per regime.
    """
    n = flats.shape[0]
    hist = np.zeros(n + 1, dtype=np.int64)
    # r_t of every node count a basin can reach (Eq. 6, the same expression per count): a
    # look-up per contact instead of two products, a division and a square root
    largest = 0
    for i in range(basin_size.shape[0]):
        largest = max(largest, basin_size[i])
    radius_of_count = np.empty(largest + 1)
    for m in range(largest + 1):
        radius_of_count[m] = math.sqrt(m * spacing_x * spacing_y / math.pi)
    # k0(h) = number of flats >= h, from a guess on a uniform table of 4 n height bins
    # corrected by a walk to the exact count (the walk's invariant makes it exact whatever
    # the guess; the guess makes it short where the nodes are, low on the surface)
    lowest, top = flats[n - 1], flats[0]
    bins = 4 * n
    scale = bins / (top - lowest) if top > lowest else 0.0
    guess = np.empty(bins + 1, dtype=np.int64)
    for b in range(bins + 1):
        guess[b] = _count_at_least(flats, lowest + (b + 0.5) / scale if scale > 0.0 else top, 0, n)
    r_t_of = np.empty(n)
    angle = np.empty(n)
    w_of = np.empty(n)
    radius_of = np.empty(n)
    delta_c_of = np.empty(n)
    root_of = np.empty(n)
    one = np.uintp(1)
    n_u = np.uintp(n)
    bins_u = np.uintp(bins)
    for i in range(heights.shape[0]):
        a = heights[i]
        first = _count_at_least(flats, a, 0, n)  # the first level below the peak
        if first == n:
            break  # this and every lower peak touch no flat
        for level in range(first, n + 1):
            hist[np.uintp(level)] = 0
        # unsigned indices below: numba checks every signed index for wraparound (a
        # negative index counts from the end), instructions at each access of these loops
        # (about 9 % of the sweep's time; the same values, so the same bits)
        start = np.uintp(basin_start[i])
        stop = start + np.uintp(basin_size[i])
        for node in range(start, stop):
            h = node_height[node]
            if h <= lowest:
                continue  # above no flat (k0 = n): counts nowhere
            b = int((h - lowest) * scale)
            k = np.uintp(guess[min(np.uintp(max(b, 0)), bins_u)])
            while k > 0 and flats[k - one] < h:
                k -= one
            while k < n_u and flats[k] >= h:
                k += one
            hist[k] += 1
        # the contacts of this asperity in four passes over its levels, so that the libm
        # acos calls (which clobber every vector register) sit in a loop of their own and
        # the divisions and square roots, the same operations in the same order, run in
        # SIMD registers (IEEE division and sqrt: the same bits as one at a time)
        m_ri = 0
        for level in range(first, n):
            k = np.uintp(level)
            m_ri += hist[k]
            r_t_of[k] = radius_of_count[np.uintp(m_ri)]  # Eq. 6
        for level in range(first, n):
            k = np.uintp(level)
            angle[k] = math.acos(flats[k] / a)
        pi_squared_a = pi_squared * a
        for level in range(first, n):
            k = np.uintp(level)
            d = flats[k]
            l_i = eq5_pi * r_t_of[k] / angle[k]  # Eq. 5
            l_sq = l_i * l_i
            radius = l_sq / pi_squared_a
            delta_c = yield_squared * l_sq / a  # Eq. 7
            w_of[k] = (a - d) / delta_c
            radius_of[k] = radius
            delta_c_of[k] = delta_c
            root_of[k] = math.sqrt(radius * delta_c)
        for level in range(first, n):
            k = np.uintp(level)
            w = w_of[k]
            if not w > 0.0:
                continue  # no contact (an interference lost to rounding): adds zeros
            if w <= limits[0]:
                code = np.uintp(_ELASTIC)
            elif w <= limits[1]:
                code = np.uintp(_EP1)
            elif w <= limits[2]:
                code = np.uintp(_EP2)
            else:
                code = np.uintp(_PLASTIC)
            radius = radius_of[k]
            delta_c = delta_c_of[k]
            root = root_of[k]
            area[k] += math.pi * radius * delta_c * _power(w, area_coef[code], area_exp[code])
            load[k] += four_thirds_modulus * root * delta_c * _power(w, load_coef[code], load_exp[code])
            stiffness[k] += effective_modulus * root * _power(w, stiff_coef[code], stiff_exp[code])
            counts[code, k] += 1
