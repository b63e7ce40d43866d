"""End to end: measured vibration records added to a finished tiny run (config validation.measured_vibration)."""

import math
import shutil

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

from roughgear.config import load_config
from roughgear.gear.geometry import mesh_frequency

from .conftest import planned_outputs, snakemake

pytestmark = pytest.mark.workflow

OUTPUTS = {"results/test/paper/validation/vibration.csv", "results/test/paper/figures/vibration_measured.png"}
AMPLITUDES = np.array([40.0, 25.0, 10.0, 5.0, 2.0])  # m s-2 at k f_m, k = 1..5
OFFSET = 1.5  # m s-2


def write_csv(path, time, acceleration, header="time_s,acceleration_m_s2"):
    lines = [header] + [f"{t!r},{a!r}" for t, a in zip(np.asarray(time).tolist(), np.asarray(acceleration).tolist())]
    path.write_text("\n".join(lines) + "\n")


def synthetic_record(f_m, periods=20, per_period=60):
    """Cosines at k f_m plus an offset, sampled 60 times a period over whole periods."""
    time = np.arange(periods * per_period) / (per_period * f_m)
    theta = 2 * np.pi * f_m * time
    return time, OFFSET + sum(a * np.cos(k * theta + 0.5 * k) for k, a in enumerate(AMPLITUDES, start=1))


@pytest.mark.after_run_long
def test_measured_files_rerun_only_the_comparison_and_its_figure(completed_run, tmp_path):
    # the finished run whole (its code, config, results and Snakemake metadata), so only the
    # measured files differ from what produced the results
    workdir = tmp_path / "run"
    shutil.copytree(completed_run, workdir, ignore=shutil.ignore_patterns("__pycache__"))
    config = load_config(workdir / "study.yaml")
    grades = list(config["surfaces"])
    teeth = config["gear"]["teeth_driving"]
    f_m1 = float(mesh_frequency(teeth, config["operating_points"]["op1"]["speed_rpm"]))
    write_csv(workdir / "op1.csv", *synthetic_record(f_m1))
    # op2, grade5 only: the simulated record of seed 0 itself, whose metrics the run stored
    from roughgear.stages.dynamics import runs_of

    run = next(r for r in runs_of(xr.open_dataset(completed_run / "results/test/paper/dynamics/op2.nc").load())
               if r.attrs["surface"] == "grade5" and r.attrs["seed"] == 0)
    axis = config["dynamics"]["vertical_axis"]
    write_csv(workdir / "op2_grade5.csv", run["time"].values, run[f"acceleration_{axis}_driving"].values)
    study = yaml.safe_load((workdir / "study.yaml").read_text())
    study.setdefault("validation", {})["measured_vibration"] = {"op1": "op1.csv", "op2": {"grade5": "op2_grade5.csv"}}
    (workdir / "study.yaml").write_text(yaml.safe_dump(study, sort_keys=False))

    plan = snakemake(workdir, "-n", "--configfile", "study.yaml")
    assert planned_outputs(plan.stdout) == OUTPUTS, plan.stdout
    snakemake(workdir, "--cores", "2", "--configfile", "study.yaml")
    assert planned_outputs(snakemake(workdir, "-n", "--configfile", "study.yaml").stdout) == set()
    assert (workdir / "results/test/paper/figures/vibration_measured.png").read_bytes()[:4] == b"\x89PNG"

    table = pd.read_csv(workdir / "results/test/paper/validation/vibration.csv")
    metrics = ["rms", "peak_to_peak"] + [f"harmonic_{k}" for k in range(1, 6)]
    expected_keys = {("op1", g, m) for g in grades for m in metrics} | {("op2", "grade5", m) for m in metrics}
    assert set(zip(table["operating_point"], table["grade"], table["metric"])) == expected_keys
    assert len(table) == len(expected_keys)

    # op1: the synthetic record's closed form (rel 1e-8: roughgear.io.write_csv keeps 10 significant digits)
    op1 = table[table["operating_point"] == "op1"].set_index(["grade", "metric"])
    for grade in grades:
        assert op1.loc[(grade, "rms"), "measured_m_s2"] == pytest.approx(
            math.sqrt(OFFSET**2 + np.sum(AMPLITUDES**2) / 2), rel=1e-8)
        for k, amplitude in enumerate(AMPLITUDES, start=1):
            assert op1.loc[(grade, f"harmonic_{k}"), "measured_m_s2"] == pytest.approx(amplitude, rel=1e-8)
    # simulated: the mean over seeds of the dynamics summary, and the relative error from it
    summary = xr.open_dataset(workdir / "results/test/paper/dynamics/summary.nc")
    for grade in grades:
        simulated = float(summary["rms_acceleration"].sel(surface=grade, operating_point="op1").mean("seed"))
        row = op1.loc[(grade, "rms")]
        assert row["simulated_m_s2"] == pytest.approx(simulated, rel=1e-8)
        # both operands are rounded to 10 digits in the CSV: bound the error of their quotient
        measured = row["measured_m_s2"]
        assert row["relative_error"] == pytest.approx((simulated - measured) / measured,
                                                      abs=1e-8 * (1 + abs(simulated) / measured))
        h3 = float(summary["harmonic_amplitude"].sel(surface=grade, operating_point="op1", harmonic=3).mean("seed"))
        assert op1.loc[(grade, "harmonic_3"), "simulated_m_s2"] == pytest.approx(h3, rel=1e-8)

    # op2: the simulation's own record measured as a measured one gives the stored metrics
    op2 = table[table["operating_point"] == "op2"].set_index("metric")
    assert op2.loc["rms", "measured_m_s2"] == pytest.approx(float(run["rms_acceleration"]), rel=1e-8)
    assert op2.loc["peak_to_peak", "measured_m_s2"] == pytest.approx(float(run["peak_to_peak_acceleration"]),
                                                                     rel=1e-8)
    np.testing.assert_allclose(op2.loc[[f"harmonic_{k}" for k in range(1, 6)], "measured_m_s2"],
                               run["harmonic_amplitude"].values, rtol=1e-8)
    assert op2.loc["rms", "measured_periods"] == pytest.approx(config["dynamics"]["record_periods"])


def test_without_measured_files_there_is_no_comparison_target(completed_run):
    assert not (completed_run / "results/test/paper/validation/vibration.csv").exists()
    assert not (completed_run / "results/test/paper/figures/vibration_measured.png").exists()


# A malformed measured vibration file, or one for an unknown operating point, is refused
# before any job: tests/test_config.py (REFUSALS).
