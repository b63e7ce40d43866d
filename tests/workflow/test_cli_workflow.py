"""``roughgear point`` and ``roughgear query`` against the session run of the test profile:
the command's answer at one of the study's operating points is the workflow's dynamics
record of that model, surface and seed, to 1e-12."""

from __future__ import annotations

import io
import math
from contextlib import redirect_stdout

import pandas as pd
import pytest

from roughgear import cli, results
from roughgear.config import load_study

from .conftest import TEST_CONFIG

pytestmark = pytest.mark.workflow

#: answer field -> the dynamics table's column
_COLUMNS = {
    "rms_acceleration": "rms_acceleration_m_s2",
    "peak_to_peak_acceleration": "peak_to_peak_acceleration_m_s2",
    "dynamic_factor": "dynamic_factor",
    "dynamic_factor_p99": "dynamic_factor_p99",
    "mean_mesh_stiffness": "mean_mesh_stiffness_N_per_m",
    "max_mesh_stiffness": "max_mesh_stiffness_N_per_m",
    "min_mesh_stiffness": "min_mesh_stiffness_N_per_m",
    "mesh_frequency": "mesh_frequency_Hz",
    "fraction_beyond_contact_curve": "fraction_beyond_contact_curve",
}


@pytest.mark.session_run
@pytest.mark.parametrize("model, grade, point", [("complete_face", 7, "op2"), ("paper", 5, "op1")])
def test_point_equals_the_workflow_s_dynamics_record(request, model, grade, point):
    # the answer first, from the study the session run copied (its study.yaml), while the
    # run may still be going
    study = load_study(TEST_CONFIG)
    op = study.model_config(model)["operating_points"][point]
    answer = cli.point_answer(study, model, torque=op["torque"], speed_rpm=op["speed_rpm"], grade=grade)
    completed_run = request.getfixturevalue("completed_run")
    assert (completed_run / "study.yaml").read_bytes() == TEST_CONFIG.read_bytes()
    row = results.read("dynamics", completed_run / "results" / "test" / "roughgear.sqlite", model=model,
                       surface=f"grade{grade}", seed=0, operating_point=point)
    assert len(row) == 1
    for field, column in _COLUMNS.items():
        want, got = float(row[column].iloc[0]), answer["per_seed"][0][field]
        assert math.isclose(got, want, rel_tol=1e-12, abs_tol=1e-300), (field, got, want)


def test_query_writes_a_table_and_a_select_as_csv(completed_run, tmp_path):
    database = str(completed_run / "results" / "test" / "roughgear.sqlite")
    buffer = io.StringIO()
    with redirect_stdout(buffer):
        assert cli.main(["query", "dynamics", "--database", database, "--where", "model=paper",
                         "--where", "seed=0"]) == 0
    frame = pd.read_csv(io.StringIO(buffer.getvalue()))
    want = results.read("dynamics", database, model="paper", seed=0)
    assert len(frame) == len(want) > 0 and set(frame["model"]) == {"paper"}
    out = tmp_path / "gear.csv"
    with redirect_stdout(io.StringIO()):
        assert cli.main(["query", "select model, contact_ratio from gear", "--database", database,
                         "-o", str(out)]) == 0
    gear = pd.read_csv(out)
    assert sorted(gear["model"]) == sorted(load_study(completed_run / "study.yaml").names)
    assert gear["contact_ratio"].between(1.0, 2.5).all()


def test_the_contact_reach_limits_are_the_mesh_stage_s_own(completed_run):
    """roughgear.points builds seed 0's tables through the chain: its limit is the mesh
    file's contact_law_limit, bit for bit."""
    import xarray as xr

    from roughgear.points import contact_reach

    study = load_study(completed_run / "study.yaml")
    reach = {(r.model, r.surface): r.limit for r in contact_reach(study)}
    for model, surface in (("paper", "grade5"), ("complete", "grade7"), ("complete_face", "grade5")):
        with xr.open_dataset(completed_run / "results" / "test" / model / "mesh" / surface / "seed0.nc") as ds:
            want = float(ds["contact_law_limit"].sel(contact_model="proposed"))
        assert reach[(model, surface)] == want, (model, surface)
    # complete_deviations reads complete's tables: the same limit
    assert reach[("complete_deviations", "grade7")] == reach[("complete", "grade7")]


def test_the_workflow_warns_before_any_job_of_a_point_beyond_the_curve(tmp_path):
    import yaml

    from .conftest import TEST_CONFIG, copy_project, snakemake

    workdir = copy_project(tmp_path)
    study = yaml.safe_load(TEST_CONFIG.read_text())
    study["models"] = {"paper": {}}
    study["validation"]["contact_reach"] = True
    (workdir / "study.yaml").write_text(yaml.safe_dump(study))
    dry = snakemake(workdir, "-n", "--configfile", "study.yaml")
    warned = [line for line in dry.stderr.splitlines() if line.startswith("roughgear: warning: operating point")]
    assert len(warned) == 1 and "op4 (T = 600 N m)" in warned[0] and "stays within the curve" in warned[0], warned
    assert not (workdir / "results").exists()
    again = snakemake(workdir, "-n", "--configfile", "study.yaml")   # the limits are kept
    assert [l for l in again.stderr.splitlines() if l.startswith("roughgear: warning: operating point")] == warned
