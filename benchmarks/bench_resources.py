"""The resources a job asks for (roughgear.resources) against what it uses, at two sizes.

Each case runs one job's science in a fresh interpreter (so the peak resident memory is
the job's own: imports, arrays, the dataset it writes) and prints its measured peak and
wall time beside the ``mem_mb`` and estimated ``seconds`` that ``roughgear.resources``
gives the job of that size, and the ratios. Two sizes per kind:

- dynamics: the 182-period record of the default config at 2000 rpm (7800 samples) and
  at 20 rpm (780,000 samples), one operating point on the smooth-Hertz table (a job of one
  operating point over one realisation; the stage's jobs run every realisation, and their
  request grows with the count);
- mesh tables: the default grids (201 positions, 200 x 200 cycle x forces, 400
  deflections) and 700 points a side, the three contact models.

The baseline of this benchmark is the measurement: a ratio declared / measured above 1
means the job asks for enough; the printed ratio is the margin.
Run: python benchmarks/bench_resources.py
"""

from __future__ import annotations

import copy
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the checkout, installed or not
CASES = [("dynamics", 2000.0), ("dynamics", 20.0), ("mesh", 201), ("mesh", 700)]


def _config(kind: str, size: float) -> dict:
    from roughgear.config import load_config, validate_config

    config = copy.deepcopy(load_config(ROOT / "config" / "config.yaml"))
    if kind == "dynamics":
        config["operating_points"] = {"op1": {"torque": 250.0, "speed_rpm": float(size)}}
        # one realisation: the job of the one operating point is then the one run measured
        config["surfaces"] = {"grade6": config["surfaces"]["grade6"]}
        config["surface_defaults"]["realisations"] = 1
        config["variants"] = {}
        config["maps"]["variants"] = []
        config["dynamics"]["figure_operating_point"] = "op1"
        config["validation"]["measured_vibration"] = {}
    elif size != 201:
        n = int(size)
        config["mesh"].update(positions=n, cycle_positions=n, forces=n, deflections=n)
    return validate_config(config)


def child(kind: str, size: float) -> None:
    """Run the job's science once and print its peak RSS (MB) and wall time (s) as JSON."""
    import tempfile

    import numpy as np

    from roughgear import mesh as mesh_tables
    from roughgear.gear.geometry import GearPair, gear_geometry
    from roughgear.io import write_netcdf
    from roughgear.mesh import PatchCurve
    from roughgear.slices import dynamics_options, mesh_parameters
    from roughgear.stages.dynamics import dynamics_job
    from roughgear.stages.mesh import tables_dataset

    config = _config(kind, size)
    params = mesh_parameters(config, "grade6")
    start = time.perf_counter()
    # a rough curve of the right shape for the rough models (P ~ delta^1.5), and Hertz
    load = np.geomspace(1e-3, 1e3, 300)
    curve = PatchCurve(load=load, stiffness=1.5 * load / (1e-6 * (load / 1e3) ** (2 / 3)),
                       approach=1e-6 * (load / 1e3) ** (2 / 3))
    models = ("hertz",) if kind == "dynamics" else ("proposed", "traditional", "hertz")
    curves = {} if kind == "dynamics" else {"proposed": curve,
                                            "traditional": PatchCurve(curve.load, curve.stiffness, None)}
    tables = mesh_tables.mesh_tables(
        gear_geometry(GearPair.from_section(params["gear"])), curves, nominal_area=4.1e-7,
        patch_area=params["sample_length"] ** 2, youngs_modulus=params["material"]["youngs_modulus"],
        poisson_ratio=params["material"]["poisson_ratio"],
        bore_radius_driving=params["gear"]["bore_radius_driving"],
        bore_radius_driven=params["gear"]["bore_radius_driven"],
        options=mesh_tables.MeshOptions.from_parameters(params["mesh_params"]),
        sample_length=params["sample_length"], models=models)
    ds = tables_dataset(tables, surface="grade6", seed=0,
                        parameters={"gear": params["gear"], "material": params["material"],
                                    "mesh": params["mesh_params"], "sample_length": params["sample_length"]})
    if kind == "dynamics":
        dynamics = {**dynamics_options(config), "contact_model": "hertz"}
        ds = dynamics_job(ds, gear=config["gear"], dynamics=dynamics,
                          operating_point=config["operating_points"]["op1"], name="op1")
    with tempfile.TemporaryDirectory() as tmp:
        write_netcdf(ds, Path(tmp) / "out.nc")
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux
    print(json.dumps({"rss_mb": peak, "seconds": seconds}))


def main() -> None:
    from roughgear.resources import job_resources

    print(f"{'job':<34s} {'asked MB':>9s} {'peak MB':>9s} {'ratio':>6s}   {'estimate s':>10s} "
          f"{'measured s':>10s} {'ratio':>6s}   {'runtime asked':>13s}")
    for kind, size in CASES:
        declared = job_resources(kind, _config(kind, size), surface="grade6", operating_point="op1")
        out = subprocess.run([sys.executable, __file__, "--child", kind, str(size)], check=True,
                             capture_output=True, text=True, cwd=ROOT).stdout.strip().splitlines()[-1]
        measured = json.loads(out)
        label = f"{kind} at {size:g} rpm" if kind == "dynamics" else f"mesh tables, {size:g} a side"
        print(f"{label:<34s} {declared['mem_mb']:9d} {measured['rss_mb']:9.0f} "
              f"{declared['mem_mb'] / measured['rss_mb']:6.2f}   {declared['seconds']:10.1f} "
              f"{measured['seconds']:10.1f} {declared['seconds'] / measured['seconds']:6.2f}   "
              f"{declared['runtime']:10d} min")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--child":
        child(sys.argv[2], float(sys.argv[3]))
    else:
        main()
