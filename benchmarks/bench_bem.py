"""Benchmark of the BEM cross-check: FFT-BEM contact against a dense influence matrix.

Fast path: roughgear.contact.bem.bem_contact_curve (ContactMechanics' FreeFFTElasticHalfSpace,
non-periodic, kernel applied by FFT on the 2N x 2N padded grid, Polonsky-Keer constrained
conjugate gradients), elastic, on a 64 x 64 grade-6 W-M patch (D3 = 2.5068, G3 = 8.2493e-10 m,
L = 0.64 mm, dx = 10.2 um, seed 0), steel on steel (E* = 115.4 GPa), rigid flat at 4
approaches (0.1, 0.25, 0.5 and 0.9 x the highest peak A_1), 3 solves per level (the load at d and
the centred stiffness difference at d -/+ 0.01 approach), relative tolerance 1e-6.

Baseline: the same 12 solves, same order and warm starts, with the elastic half-space as a
dense (N^2 x N^2) influence matrix and a plain Polonsky-Keer iteration (Polonsky & Keer,
Wear 231 (1999) 206-219, displacement-controlled form: no load-balance step) whose two
products per iteration are dense matrix-vector products. The coefficients are the surface
displacement at each cell centre of a uniform pressure on each square cell, Love's closed
form for a uniformly loaded rectangle (A.E.H. Love, Phil. Trans. R. Soc. A 228 (1929)
377-420; Johnson, Contact Mechanics (1985) Eq. 3.25), with (1 - nu^2)/E replaced by 1/E*
for two elastic bodies. The matrix is built inside the timed baseline, as the fast path
builds its FFT kernel inside each call.

Agreement: ContactMechanics builds its kernel from the same Love expression on the same
cell-centred grid (each node owns one square cell; a node's force is pressure x dx^2), with
E* as its contact modulus, and the non-periodic padding reproduces the dense operator exactly
for the offsets within the patch. The two therefore solve the same discrete problem and
differ only by their stopping rules (observed <= 1e-6 of the load); the loads must agree
within LOAD_RTOL = 1e-3 (0.1 %, tighter than a few %, which no convention difference here
calls for), and the script exits non-zero otherwise. A convention mismatch would show far
above that: the load is linear in E*, so a missing (1 - nu^2) alone would give ~10 %.

The sweep stops at 0.9 A_1, short of the contact stage's last level (the mean plane, 1.0 A_1):
on this patch, at exactly d = 0 with h = 0.01 A_1, ContactMechanics' conjugate gradient
stalls on the warm-started d - h solve (no convergence in 20000 iterations), while the same
solve from a cold start, or with h changed by 0.1 %, converges in ~20 iterations.

Both run single-threaded (BLAS threads set to 1 before numpy is imported) so the ratio is
that of one core.
Run: python benchmarks/bench_bem.py
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from roughgear.contact.bem import bem_contact_curve  # noqa: E402
from roughgear.contact.laws import Material  # noqa: E402
from roughgear.surface import surface_height  # noqa: E402
from roughgear.surface import SurfaceSpec  # noqa: E402

MATERIAL = Material.from_bodies(210e9, 0.3, 210e9, 0.3, 0.994e9)
GRID = 64
APPROACH_FRACTIONS = (0.1, 0.25, 0.5, 0.9)  # of A_1, the highest peak above the mean plane
TOLERANCE = 1e-6
STIFFNESS_STEP = 0.01
LOAD_RTOL = 1e-3
MAX_ITERATIONS = 20000


def love_kernel(n: int, spacing: float, modulus: float) -> np.ndarray:
    """Displacement at cell offset (i, j) >= 0 per unit pressure on a square cell, m/Pa.

    Love (1929): u = p/(pi E*) sum over the corners of F(x -/+ a, y -/+ b), a = b = dx/2,
    with F(X, Y) = X asinh(Y/|X|) + Y asinh(X/|Y|), a double antiderivative of 1/r. It equals
    Love's logarithmic form X ln(Y + r) + Y ln(X + r) up to terms in X or Y alone, which
    cancel in the corner sum; asinh avoids the cancellation of X + r for X << 0. Cell
    centres sit at odd multiples of dx/2 from the cell edges, so X, Y are never zero.
    """
    a = 0.5 * spacing
    offset = np.arange(n) * spacing
    x, y = np.meshgrid(offset, offset, indexing="ij")

    def f(big_x, big_y):
        return (big_x * np.arcsinh(big_y / np.abs(big_x))
                + big_y * np.arcsinh(big_x / np.abs(big_y)))

    corners = f(x + a, y + a) - f(x + a, y - a) - f(x - a, y + a) + f(x - a, y - a)
    return corners / (np.pi * modulus)


def influence_matrix(n: int, spacing: float, modulus: float) -> np.ndarray:
    """Dense (n^2 x n^2) matrix: displacement of node (i, j) per unit pressure on cell (k, l)."""
    kernel = love_kernel(n, spacing, modulus)
    index = np.arange(n)
    dist = np.abs(index[:, None] - index[None, :])
    # entry [i, j, k, l] = kernel[|i - k|, |j - l|]; rows (i, j), columns (k, l), row-major
    return kernel[dist[:, None, :, None], dist[None, :, None, :]].reshape(n * n, n * n)


def polonsky_keer(matrix: np.ndarray, interference: np.ndarray, pressure: np.ndarray,
                  pentol: float) -> tuple[np.ndarray, int]:
    """Pressures p >= 0 with gap g = G p - h >= 0 and p g = 0, by constrained CG.

    Polonsky & Keer (1999), displacement-controlled: conjugate directions on the contact
    set S = {p > 0}; negative pressures are set to zero; nodes out of contact that
    penetrate (g < 0) receive pressure and restart the conjugacy. Converged when the gap
    is within ``pentol`` of zero on S and no node penetrates by more than ``pentol``.
    """
    p = pressure.copy()
    t = np.zeros_like(p)
    g_old, conjugate = 1.0, False
    for iteration in range(MAX_ITERATIONS):
        gap = matrix @ p - interference
        contact = p > 0
        gap_contact = gap[contact]
        if (gap_contact.size and np.max(np.abs(gap_contact)) <= pentol
                and np.min(gap) >= -pentol):
            return p, iteration
        g_new = gap_contact @ gap_contact
        t[contact] = gap_contact + (g_new / g_old * t[contact] if conjugate else 0.0)
        t[~contact] = 0.0
        g_old = g_new
        r = matrix @ t
        tau = (gap_contact @ t[contact]) / (r[contact] @ t[contact])
        p[contact] -= tau * t[contact]
        np.maximum(p, 0.0, out=p)
        overlap = (p == 0) & (gap < 0)
        conjugate = not overlap.any()
        p[overlap] -= tau * gap[overlap]
    raise RuntimeError(f"dense Polonsky-Keer did not converge in {MAX_ITERATIONS} iterations")


def dense_curve(heights, spacing, modulus, flats, approach):
    """Loads at d and stiffness (centred difference) like bem_contact_curve, dense operator."""
    n = heights.shape[0]
    matrix = influence_matrix(n, spacing, modulus)
    z = heights.ravel()
    step = STIFFNESS_STEP * approach
    points = [(flats[i] + sign * step[i], i, role)
              for i in range(flats.size) for role, sign in ((0, 1.0), (1, 0.0), (2, -1.0))]
    points.sort(key=lambda item: -item[0])  # increasing penetration, as the fast path
    loads = np.empty((flats.size, 3))
    iterations = np.zeros(flats.size, dtype=np.int64)
    pressure = None
    for flat, level, role in points:
        interference = z - flat
        if pressure is None:  # cold start: each penetrating cell pushed back by itself
            pressure = np.maximum(interference, 0.0) / matrix[0, 0]
        pressure, nit = polonsky_keer(matrix, interference, pressure, TOLERANCE * approach[level])
        loads[level, role] = pressure.sum() * spacing**2
        if role == 1:
            iterations[level] = nit
    return loads[:, 1], (loads[:, 2] - loads[:, 0]) / (2.0 * step), iterations


def main() -> None:
    spec = SurfaceSpec(2.5068, 8.2493e-10, 6.4e-4, GRID)
    z = surface_height(spec, 20240615, 0)
    spacing = spec.spacing
    modulus = MATERIAL.effective_modulus
    approach = np.array(APPROACH_FRACTIONS) * z.max()
    flats = z.max() - approach

    def fast_call():
        return bem_contact_curve(z, spacing, modulus, flats, approach, tolerance=TOLERANCE,
                                 stiffness_step=STIFFNESS_STEP)

    curve = fast_call()  # import ContactMechanics / muGrid before timing
    fast = best_time(fast_call, repeat=3)
    holder = {}
    slow = best_time(lambda: holder.update(out=dense_curve(z, spacing, modulus, flats, approach)),
                     repeat=3)
    load, stiffness, iterations = holder["out"]

    print(f"{'approach/A1':>11s} {'contact':>8s} {'load FFT (N)':>13s} {'load dense (N)':>15s} "
          f"{'rel. diff':>10s} {'K rel. diff':>12s} {'CG it. FFT/dense':>17s}")
    rel = load / curve.load - 1.0
    rel_k = stiffness / curve.stiffness - 1.0
    for i, fraction in enumerate(APPROACH_FRACTIONS):
        contact = curve.real_area[i] / (z.size * spacing**2)
        print(f"{fraction:11.2f} {contact:8.2%} {curve.load[i]:13.6g} {load[i]:15.6g} "
              f"{rel[i]:+10.2e} {rel_k[i]:+12.2e} {curve.iterations[i]:8d}/{iterations[i]:<8d}")
    worst = float(np.max(np.abs(rel)))
    if not worst <= LOAD_RTOL:
        print(f"FAIL: loads differ by {worst:.2e} > {LOAD_RTOL:.0e}; no speed ratio reported")
        sys.exit(1)
    print(f"loads agree: max |rel. diff| {worst:.2e} <= {LOAD_RTOL:.0e}")
    n_solves = 3 * len(APPROACH_FRACTIONS)
    report(f"BEM elastic {GRID}^2, {n_solves} solves", fast, slow,
           note=f"(dense {GRID**2}^2 matrix, {GRID**4 * 8 / 2**20:.0f} MiB, built in the baseline)")


if __name__ == "__main__":
    main()
