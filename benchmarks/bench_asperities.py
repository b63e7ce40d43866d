"""Benchmark of stage 2: the asperity catalogue (compiled and numpy paths) against a literal loop of Algorithm 1.

Both sides compute the whole catalogue that stage 2 writes: the peaks (Algorithm 1,
lines 5-12), every node's basin by steepest ascent, and, for the four catalogue levels,
each asperity's truncated node count M_ri and its scales r_t, l_i, G_i, n_i (lines 14-19,
Eqs. 5-6). The baseline visits every node and every asperity in plain Python. It runs on
a 128^2 crop and its time is scaled by the node count to 512^2 (all its loops are
O(nodes x path length) or O(nodes x levels); the crop's mean ascent path is printed so the
scaling can be judged). Both sides' results on the crop are compared before timing.
Run: python benchmarks/bench_asperities.py
"""

import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import keep_pages, minor_faults, release_pages, report  # noqa: E402

from roughgear.asperity import asperity_scales, build_catalogue  # noqa: E402
from roughgear.surface import surface_height  # noqa: E402
from roughgear.surface import SurfaceSpec  # noqa: E402

NEIGHBOURS = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1))
LEVELS = (0.9, 0.75, 0.5, 0.25)
PROFILE_DIMENSION, GAMMA = 1.5068, 1.5


def literal_algorithm1(z: np.ndarray, dx: float):
    """Algorithm 1 node by node. Returns peaks, labels, scales per level, mean ascent path."""
    z = z - z.mean()
    ny, nx = z.shape
    peaks = []
    for j in range(1, ny - 1):
        for k in range(1, nx - 1):
            if all(z[j, k] > z[j + dj, k + dk] for dj, dk in NEIGHBOURS):
                peaks.append((z[j, k], j, k))
    peaks.sort(key=lambda p: -p[0])
    index = {(j, k): i for i, (_, j, k) in enumerate(peaks)}
    basins = [[] for _ in peaks]
    label = np.full(z.shape, -1)
    steps = 0
    for j in range(ny):
        for k in range(nx):
            r, c = j, k
            while True:
                best, br, bc = z[r, c], r, c
                for dr, dc in NEIGHBOURS:
                    rr, cc = r + dr, c + dc
                    if 0 <= rr < ny and 0 <= cc < nx and z[rr, cc] > best:
                        best, br, bc = z[rr, cc], rr, cc
                if (br, bc) == (r, c):
                    break
                r, c = br, bc
                steps += 1
            i = index.get((r, c), -1)
            label[j, k] = i
            if i >= 0:
                basins[i].append(z[j, k])
    top = peaks[0][0]
    scales = []
    for fraction in LEVELS:
        d = fraction * top
        level = []
        for (height, _, _), basin in zip(peaks, basins):
            count = sum(1 for value in basin if value > d)
            if count == 0 or not height > d:
                level.append((count, math.nan, math.nan, math.nan))
                continue
            r_t = math.sqrt(count * dx * dx / math.pi)
            l_i = math.pi * r_t / math.acos(d / height)
            g_i = (height / l_i ** (2 - PROFILE_DIMENSION)) ** (1 / (PROFILE_DIMENSION - 1))
            level.append((count, l_i, g_i, -math.log(l_i) / math.log(GAMMA)))
        scales.append(level)
    return peaks, label, scales, steps / z.size


def vectorised_catalogue(z: np.ndarray, dx: float, engine: str = "compiled"):
    cat = build_catalogue(z, dx, engine=engine)
    scales = asperity_scales(cat, np.asarray(LEVELS) * cat.height[0], PROFILE_DIMENSION, GAMMA,
                             engine=engine)
    return cat, scales


def check_agreement(z: np.ndarray, dx: float) -> tuple[float, float]:
    start = time.perf_counter()
    peaks, label, scales, path = literal_algorithm1(z, dx)
    loop_time = time.perf_counter() - start
    cat, fast = vectorised_catalogue(z, dx)
    assert [(j, k) for _, j, k in peaks] == list(zip(cat.row.tolist(), cat.col.tolist()))
    assert int(np.sum(label >= 0)) == int(cat.basin_size.sum())
    for level, rows in enumerate(scales):
        counts = np.array([row[0] for row in rows])
        assert np.array_equal(counts, fast.node_count[:, level])
        np.testing.assert_allclose([row[1] for row in rows], fast.base_diameter[:, level], rtol=1e-12)
        np.testing.assert_allclose([row[2] for row in rows], fast.fractal_roughness[:, level], rtol=1e-10)
    return loop_time, path


def timed(z: np.ndarray, dx: float, engine: str, fresh: bool) -> tuple[float, float]:
    """Best of 20 calls and the median minor page faults per call; with ``fresh`` the heap's
    free pages are returned to the system before each call (``_timing.release_pages``)."""
    times, faults = [], []
    for _ in range(20):
        if fresh:
            release_pages()
        before = minor_faults()
        start = time.perf_counter()
        vectorised_catalogue(z, dx, engine)
        times.append(time.perf_counter() - start)
        faults.append(minor_faults() - before)
    return min(times), float(np.median(faults))


def main() -> None:
    n, crop = 512, 128
    spec = SurfaceSpec(2.5068, 8.2493e-10, 6.4e-4, n)
    z = surface_height(spec, 20240615, 0)
    loop_time, path = check_agreement(z[:crop, :crop], spec.spacing)
    baseline = loop_time * (n / crop) ** 2
    kept = keep_pages()
    fast, kept_faults = timed(z, spec.spacing, "compiled", fresh=False)
    fresh, fresh_faults = timed(z, spec.spacing, "compiled", fresh=True)
    vectorised, _ = timed(z, spec.spacing, "numpy", fresh=False)
    cat, _ = vectorised_catalogue(z, spec.spacing)
    memory = (f"memory kept between calls, {kept_faults:.0f} page faults per call" if kept else
              "glibc's allocator not found: memory as the C library keeps it")
    report(f"asperity catalogue {n}^2, 4 levels, compiled", fast, baseline,
           f"({cat.n_asperities} asperities; loop timed on {crop}^2: {loop_time:.2f} s x "
           f"{(n / crop) ** 2:.0f}; mean ascent {path:.1f} steps; {memory})")
    if kept:
        report(f"asperity catalogue {n}^2, 4 levels, fresh pages", fresh, baseline,
               f"(compiled, every call faulting in the memory it writes, as a single call in a new process does: "
               f"{fresh_faults:.0f} page faults per call)")
    report(f"asperity catalogue {n}^2, 4 levels, numpy", vectorised, baseline,
           "(the path a stage job of this size takes without numba loaded; memory kept)")


if __name__ == "__main__":
    main()
