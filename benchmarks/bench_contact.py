"""Benchmark of stage 3: the vectorised proposed contact curve against a per-level loop.

Fast paths: roughgear.contact.proposed.proposed_curve on the catalogue of a 1024^2 grade-6
surface at 500 flat positions, by its compiled kernel (numba) and by its vectorised numpy
path (both give the same bits). Baseline: a plain Python loop over levels and, inside, over
the asperities the flat touches: the truncated node count of each basin (one numpy count
per asperity), then Eqs. 5-8 and the Kogut-Etsion law in scalar math. The loop runs on
every 10th level and its time (best of 3, as the fast paths' best of 5) is scaled by 10 (the
work per level varies, the sample spans the whole sweep); both results are compared on
those levels first.
Run: python benchmarks/bench_contact.py
"""

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from roughgear.asperity import build_catalogue  # noqa: E402
from roughgear.contact.laws import Material  # noqa: E402
from roughgear.contact.proposed import approach_levels, proposed_curve  # noqa: E402
from roughgear.surface import surface_height  # noqa: E402
from roughgear.surface import SurfaceSpec  # noqa: E402

MATERIAL = Material.from_bodies(210e9, 0.3, 210e9, 0.3, 0.994e9)


def scalar_kogut_etsion(delta: float, radius: float, delta_c: float) -> tuple[float, float]:
    e, k = MATERIAL.effective_modulus, MATERIAL.hardness_coefficient
    w = delta / delta_c
    p_c = 4 / 3 * e * math.sqrt(radius) * delta_c**1.5
    unit = e * math.sqrt(radius * delta_c)
    if w <= 1:
        return p_c * w**1.5, 2 * unit * w**0.5
    if w <= 6:
        return p_c * 1.03 * w**1.425, 4 / 3 * 1.03 * 1.425 * unit * w**0.425
    if w <= 110:
        return p_c * 1.40 * w**1.263, 4 / 3 * 1.40 * 1.263 * unit * w**0.263
    return p_c * 3 / k * w, 4 / 3 * 3 / k * unit


def loop_curve(cat, flats):
    yield_ratio = (MATERIAL.hardness_coefficient * MATERIAL.hardness / (2 * MATERIAL.effective_modulus)) ** 2
    loads, stiffnesses = [], []
    for d in flats:
        load = stiffness = 0.0
        for i in range(cat.n_asperities):
            a = cat.height[i]
            if a <= d:
                break  # heights are sorted, highest first
            start = cat.basin_start[i]
            count = np.count_nonzero(cat.node_height[start:start + cat.basin_size[i]] > d)
            r_t = math.sqrt(count * cat.spacing_x * cat.spacing_y / math.pi)
            l_i = math.pi * r_t / math.acos(d / a)
            p, k = scalar_kogut_etsion(a - d, l_i**2 / (math.pi**2 * a), yield_ratio * l_i**2 / a)
            load += p
            stiffness += k
        loads.append(load)
        stiffnesses.append(stiffness)
    return np.array(loads), np.array(stiffnesses)


def main() -> None:
    spec = SurfaceSpec(2.5068, 8.2493e-10, 6.4e-4, 1024)
    cat = build_catalogue(surface_height(spec, 20240615, 0), spec.spacing)
    flats = approach_levels(cat.height[0], 500)
    proposed_curve(cat, MATERIAL, flats, engine="compiled")  # compile, or load numba's cache
    fast = best_time(lambda: proposed_curve(cat, MATERIAL, flats, engine="compiled"), repeat=5)
    vectorised = best_time(lambda: proposed_curve(cat, MATERIAL, flats, engine="numpy"), repeat=5)
    curve = proposed_curve(cat, MATERIAL, flats, engine="compiled")
    sample = slice(0, None, 10)
    loop_time = best_time(lambda: loop_curve(cat, flats[sample]), repeat=3)
    loads, stiffnesses = loop_curve(cat, flats[sample])
    np.testing.assert_allclose(loads, curve.load[sample], rtol=1e-9)
    np.testing.assert_allclose(stiffnesses, curve.stiffness[sample], rtol=1e-9)
    contacts = int(curve.n_contacts.sum())
    report("proposed curve 1024^2, 500 levels, compiled", fast, loop_time * 10,
           f"({cat.n_asperities} asperities, {contacts} contacts; loop timed on 50 levels: "
           f"{loop_time:.1f} s x 10)")
    report("proposed curve 1024^2, 500 levels, numpy", vectorised, loop_time * 10,
           "(the vectorised path a small sweep takes without numba loaded)")


if __name__ == "__main__":
    main()
