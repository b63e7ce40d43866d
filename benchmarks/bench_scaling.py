"""Scaling of the hot stages: time and peak memory against the size of the job.

Each point runs in a fresh interpreter and reports the wall time of the work (best of 3)
and the peak resident memory of its first run over the resident memory before it (the
peak is reset first, Linux ``/proc/self/clear_refs``; inputs and imports excluded). The
growth order is the slope of log(time) and log(memory) against log(size) between the two
largest sizes, where fixed costs matter least.

- grid: the W-M surface (Eq. 1, 10 ridges, n_max at the Nyquist cap), its catalogue
  (Algorithm 1, the compiled and the numpy path) and the contact sweep (Eq. 10, 300
  levels, compiled) at 256^2 to 2048^2 nodes;
- levels: the contact sweep of a 512^2 catalogue at 100 to 3200 flat heights;
- table points: the mesh tables (Eqs. 11-12, one model) at 101 to 1601 positions and as
  many table forces, and the pair-force table at 2x as many deflections.

Expected (``roughgear/resources.py`` sizes jobs on these): linear in grid nodes (the
surface also in its n_max terms, which grow as log N), linear in sweep contacts (the
levels times the asperities each touches), linear in table points.

Run: ``python benchmarks/bench_scaling.py [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_PRELUDE = """
import json, sys, time
import numpy as np
def _status(key):
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith(key)) / 1e3
def rss_mb():
    # reset the peak (Linux: 5 > clear_refs), then the resident set the work starts from
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    return _status("VmRSS:")
def peak_mb():
    return _status("VmHWM:")
def best(work, repeat=3):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)
"""

_GRID = _PRELUDE + """
from roughgear.surface import SurfaceSpec, surface_height
from roughgear.asperity import build_catalogue
from roughgear.contact.laws import Material
from roughgear.contact.proposed import approach_levels, proposed_curve
n, what = int(sys.argv[1]), sys.argv[2]
spec = SurfaceSpec(2.5068, 8.2493e-10, 6.4e-4, n)
if what != "surface":
    z = surface_height(spec, 20240615, 0)
if what == "sweep":
    cat = build_catalogue(z, spec.spacing, engine="compiled")
    material = Material.from_bodies(210e9, 0.3, 210e9, 0.3, 0.994e9)
    flats = approach_levels(cat.height[0], 300)
    proposed_curve(cat, material, approach_levels(cat.height[0], 3), engine="compiled")  # load the kernel
if what.startswith("catalogue"):
    build_catalogue(z[:8, :8], spec.spacing, engine="compiled")  # load the kernel
def work():
    if what == "surface":
        surface_height(spec, 20240615, 0)
    elif what == "catalogue":
        build_catalogue(z, spec.spacing, engine="compiled")
    elif what == "catalogue-numpy":
        build_catalogue(z, spec.spacing, engine="numpy")
    else:
        proposed_curve(cat, material, flats, engine="compiled")
before = rss_mb()
work()
memory = peak_mb() - before
print(json.dumps({"time": best(work), "memory": memory}))
"""

_LEVELS = _PRELUDE + """
from roughgear.surface import SurfaceSpec, surface_height
from roughgear.asperity import build_catalogue
from roughgear.contact.laws import Material
from roughgear.contact.proposed import approach_levels, proposed_curve
levels = int(sys.argv[1])
spec = SurfaceSpec(2.5068, 8.2493e-10, 6.4e-4, 512)
cat = build_catalogue(surface_height(spec, 20240615, 0), spec.spacing)
material = Material.from_bodies(210e9, 0.3, 210e9, 0.3, 0.994e9)
flats = approach_levels(cat.height[0], levels)
proposed_curve(cat, material, approach_levels(cat.height[0], 3), engine="compiled")
before = rss_mb()
curve = proposed_curve(cat, material, flats, engine="compiled")
memory = peak_mb() - before
elapsed = best(lambda: proposed_curve(cat, material, flats, engine="compiled"))
print(json.dumps({"time": elapsed, "memory": memory, "contacts": int(curve.n_contacts.sum())}))
"""

_TABLES = _PRELUDE + """
from roughgear.config import load_config
from roughgear import chain, slices, mesh
points = int(sys.argv[1])
config = load_config(sys.argv[2])
config["mesh"].update(positions=points, forces=points, deflections=2 * points)
settings = chain.ChainSettings.from_slice(slices.chain_slice(config))
spec = settings.spec(2.5, 1e-9)
catalogue = chain.catalogue_of(spec, settings.base_seed, 0)
def work():
    tables = chain.point_tables(catalogue, spec, settings, "proposed")
    return tables.mesh  # the load sharing over the mesh cycle, as the mesh stage writes it
before = rss_mb()
work()
memory = peak_mb() - before
print(json.dumps({"time": best(work, 2), "memory": memory}))
"""


def run(code: str, *args: object) -> dict:
    out = subprocess.run([sys.executable, "-c", code, *map(str, args)], check=True, cwd=ROOT,
                         capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def order(sizes: list[float], values: list[float]) -> float:
    """Slope of log(value) against log(size) between the two largest sizes (where fixed
    costs matter least)."""
    if values[-2] <= 0 or values[-1] <= 0:
        return math.nan
    return math.log(values[-1] / values[-2]) / math.log(sizes[-1] / sizes[-2])


def table(title: str, unit: str, sizes: list[int], size_of, rows: dict[str, list[dict]]) -> None:
    print(f"\n{title}")
    print(f"| {'job':<22s} | " + " | ".join(f"{s:>10d}" for s in sizes) + " | order (time, memory) |")
    print("|" + "---|" * (len(sizes) + 2))
    x = [float(size_of(s)) for s in sizes]
    for name, points in rows.items():
        cells = " | ".join(f"{p['time'] * 1e3:6.0f} ms {p['memory']:5.0f} MB" for p in points)
        print(f"| {name:<22s} | {cells} | {order(x, [p['time'] for p in points]):.2f}, "
              f"{order(x, [p['memory'] for p in points]):.2f} |")
    print(f"(size: {unit})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the two smallest sizes of each axis")
    args = parser.parse_args()
    grids = [256, 512, 1024, 2048][: 2 if args.quick else None]
    rows = {what: [run(_GRID, n, what) for n in grids]
            for what in ("surface", "catalogue", "catalogue-numpy", "sweep")}
    table("Grid nodes per side (time of the work, peak RSS growth)", "nodes per side N; order against N^2",
          grids, lambda n: n * n, rows)
    levels = [100, 400, 1600, 3200][: 2 if args.quick else None]
    sweep = [run(_LEVELS, n) for n in levels]
    table("Sweep levels, 512^2 catalogue", "flat heights; order against the contacts evaluated",
          levels, lambda n: sweep[levels.index(n)]["contacts"], {"contact sweep": sweep})
    print("contacts evaluated: " + ", ".join(str(p["contacts"]) for p in sweep))
    points = [101, 201, 401, 801, 1601][: 2 if args.quick else None]
    tables = [run(_TABLES, n, ROOT / "config" / "config.yaml") for n in points]
    table("Mesh-table points (positions = forces = deflections / 2)",
          "points per axis; order against positions x (forces + deflections)",
          points, lambda n: n * 3 * n, {"mesh tables + load sharing": tables})


if __name__ == "__main__":
    main()
