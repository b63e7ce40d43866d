"""Benchmark of one model run of the in-process chain (the Sobol/Morris and map runs).

Fast path: ``roughgear.chain.point`` on the first rows of the default config's Saltelli
design (N = 256, realisation seed 0, the 256 x 256 map surface): surface (Eq. 1),
catalogue (Algorithm 1), contact curve (Eq. 10), mesh tables (Eqs. 11-12) and the 6-DOF
run (Eqs. 13-16) with its RMS and maximum mesh stiffness, as a sensitivity batch job runs
them. Its median, and the median of each part, over ``--rows`` rows.

Baseline: the same rows through the per-file stages in one process (``surface_job``,
``catalogue_job``, ``contact_job``, ``mesh_job``, ``dynamics_job``, the codecs the workflow's
stage jobs call, without the files): every quantity a stage writes, both contact models'
curves, the mesh tables of the dynamics' model with the load sharing, the spectra. Both give the
same RMS and maximum stiffness (checked, bit for bit), so the ratio is the price of what a
design row does not need plus the per-stage datasets.

Run: ``python benchmarks/bench_chain.py [--rows 48] [--baseline-rows 6]``.
"""

from __future__ import annotations

import argparse
import copy
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import report  # noqa: E402

from roughgear import asperity, chain, sensitivity, slices, surface  # noqa: E402
from roughgear.config import load_config  # noqa: E402


def design_rows(config: dict, rows: int) -> list[dict]:
    """The first ``rows`` rows of the config's Saltelli design, as chain keyword arguments."""
    settings = config["sensitivity"]
    problem = sensitivity.problem_from_bounds(settings["bounds"])
    design = sensitivity.to_physical(sensitivity.sobol_design(problem, settings["base_samples"], settings["seed"]))
    seed = int(settings["realisation_seed"])
    return [{"torque": float(design["torque"][i]), "speed_rpm": float(design["speed"][i]),
             "fractal_dimension": float(design["fractal_dimension"][i]),
             "fractal_roughness": float(design["fractal_roughness"][i]), "seed": seed} for i in range(rows)]


def stage_path(config: dict, row: dict) -> tuple[float, float]:
    """One row through the per-file stages' codecs: (max mesh stiffness, RMS)."""
    from roughgear.stages.asperities import catalogue_from_dataset, catalogue_job
    from roughgear.stages.contact import contact_job
    from roughgear.stages.dynamics import dynamics_job
    from roughgear.stages.mesh import mesh_job
    from roughgear.stages.surfaces import surface_job

    cfg = copy.deepcopy(config)
    cfg["surface_defaults"] = {**cfg["surface_defaults"], **cfg["maps"]["surface"]}
    template = next(iter(cfg["surfaces"].values()))
    cfg["surfaces"] = {"row": {**template, "fractal_dimension": row["fractal_dimension"],
                               "fractal_roughness": row["fractal_roughness"]}}
    surface_ds = surface_job(slices.surface_shape(cfg, "row"), row["seed"], cfg["base_seed"], "row")
    catalogue_ds = catalogue_job(surface_ds, cfg["asperities"]["eq5_factor"], cfg["asperities"]["catalogue_levels"])
    contact_ds = contact_job(catalogue_from_dataset(catalogue_ds), catalogue_ds.attrs,
                             **slices.contact_parameters(cfg, "row"))
    # the tables of the dynamics' model only (the deflection grid spans the models tabulated)
    mesh_ds = mesh_job(contact_ds, **slices.mesh_parameters(cfg, "row"),
                       models=(cfg["dynamics"]["contact_model"],))
    run = dynamics_job(mesh_ds, gear=cfg["gear"], dynamics=slices.dynamics_options(cfg),
                       operating_point={"torque": row["torque"], "speed_rpm": row["speed_rpm"]})
    return float(run["max_mesh_stiffness"]), float(run["rms_acceleration"])


def parts(settings: chain.ChainSettings, row: dict) -> dict[str, float]:
    """Wall time (s) of each part of one chain point, as chain.point runs them."""
    model = settings.dynamics["contact_model"]
    spec = settings.spec(row["fractal_dimension"], row["fractal_roughness"])
    out, start = {}, time.perf_counter()
    height = surface.surface_height(spec, settings.base_seed, row["seed"])
    out["surface (Eq. 1)"], start = time.perf_counter() - start, time.perf_counter()
    catalogue = asperity.build_catalogue(height, spec.spacing)
    out["catalogue (Alg. 1)"], start = time.perf_counter() - start, time.perf_counter()
    chain.patch_curve(catalogue, settings.contact_spec(spec), model=model, material=settings.material,
                      contact=settings.contact, eq5_factor=settings.eq5_factor)
    out["contact curve (Eq. 10)"], start = time.perf_counter() - start, time.perf_counter()
    tables = chain.point_tables(catalogue, spec, settings, model)
    out["mesh tables (Eqs. 11-12)"] = time.perf_counter() - start
    out["mesh tables (Eqs. 11-12)"] -= out["contact curve (Eq. 10)"]
    start = time.perf_counter()
    chain._point_run(tables, settings, model, row["torque"], row["speed_rpm"], "benchmark")
    out["dynamics and metrics (Eqs. 13-16)"] = time.perf_counter() - start
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=48)
    parser.add_argument("--baseline-rows", type=int, default=6)
    args = parser.parse_args()
    config = load_config(ROOT / "config" / "config.yaml")
    settings = chain.ChainSettings.from_slice(slices.chain_slice(config))
    rows = design_rows(config, args.rows)
    chain.point(settings, **rows[0])  # numba: compile or load the cache first
    fast, results = [], []
    for row in rows:
        start = time.perf_counter()
        metrics = chain.point(settings, **row).metrics
        fast.append(time.perf_counter() - start)
        results.append((metrics.max_mesh_stiffness, metrics.rms_acceleration))
    slow = []
    for i, row in enumerate(rows[: args.baseline_rows]):
        start = time.perf_counter()
        expected = stage_path(config, row)
        slow.append(time.perf_counter() - start)
        assert expected == results[i], (i, expected, results[i])
    split = [parts(settings, row) for row in rows]
    median_fast, median_slow = float(np.median(fast)), float(np.median(slow))
    report(f"chain model run, 256^2, median of {len(rows)}", median_fast, median_slow,
           f"(stage path: median of {len(slow)}; identical RMS and max stiffness)")
    for name in split[0]:
        values = [s[name] for s in split]
        print(f"  {name:<44s} median {np.median(values) * 1e3:7.2f} ms   "
              f"({np.median(values) / sum(np.median([s[k] for s in split]) for k in split[0]):.0%})")
    print(f"  quartiles of the whole run: {np.percentile(fast, 25) * 1e3:.1f} / "
          f"{np.percentile(fast, 75) * 1e3:.1f} ms (the record's length grows as the speed falls)")


if __name__ == "__main__":
    main()
