"""A measured topography file in the config runs through every stage of the workflow, as a
second study beside the finished test run in one copy of the project (the two keep their
results apart)."""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest
import xarray as xr
import yaml

from roughgear.surface import surface_height
from roughgear.surface import SurfaceSpec
from roughgear.topography import file_checksum

from .conftest import TEST_CONFIG, planned_outputs, snakemake

pytestmark = pytest.mark.workflow

SPACING = 1.25e-6


def write_scan(path, n=160, seed=4):
    """A measured-like scan: a W-M patch (D3 = 2.5) with a tilt and an offset, as x3p."""
    from SurfaceTopography import Topography

    z = surface_height(SurfaceSpec(2.5, 1e-9, (n - 1) * SPACING, n), 5, seed)
    yy, xx = np.mgrid[0:n, 0:n] * SPACING
    z = z + 2e-3 * xx - 1e-3 * yy + 4e-7
    path.parent.mkdir(parents=True, exist_ok=True)
    Topography(z.T, (n * SPACING, n * SPACING), unit="m", periodic=False).to_x3p(str(path))


def measured_config(workdir, file="data/scan.x3p", run=None):
    """The test profile with the scan as one more surface, written beside it; with ``run``,
    a study of that name whose one model (the paper's) runs the scan and one realisation of
    one W-M grade at one operating point, from another base seed."""
    config = yaml.safe_load(TEST_CONFIG.read_text())
    # an accuracy grade: the face-lead model takes its misalignment from it
    config["surfaces"]["scan"] = {"topography": {"file": file}, "grid_points": 128, "accuracy_grade": 6}
    name = "with_scan.yaml"
    if run is not None:
        config["run"] = run
        config["base_seed"] = config["base_seed"] + 1
        config["models"] = {"paper": {"scope": {"surfaces": ["grade5", "scan"], "seeds": [0]}}}
        for key in ("maps", "sensitivity", "bem"):
            config[key] = {**config.get(key, {}), "enabled": False}
        config["operating_points"] = {"op1": config["operating_points"]["op1"]}
        config["dynamics"] = {**config.get("dynamics", {}), "figure_operating_point": "op1"}
        name = f"{run}.yaml"
    (workdir / name).write_text(yaml.safe_dump(config))
    return name


def _job_inputs(dry_run_stdout: str, rule: str) -> set[str]:
    """Input files of the job of ``rule`` a ``snakemake -n`` run would execute."""
    lines = re.findall(rf"^rule {rule}:\n\s+input: (.+)$", dry_run_stdout, flags=re.MULTILINE)
    assert len(lines) == 1, f"no single job of rule {rule} planned"
    return {path.strip() for path in lines[0].split(", ")}


@pytest.mark.after_run_long
def test_measured_surface_runs_through_every_stage_as_a_second_study(completed_run, tmp_path):
    """A measured scan through every stage; and, run as a study of another name in the
    finished run's copy, the second study keeps its results apart from the first."""
    workdir = tmp_path / "run"
    shutil.copytree(completed_run, workdir, symlinks=True)
    first = {path: path.read_bytes() for path in (workdir / "results/test").rglob("*") if path.is_file()}
    write_scan(workdir / "data" / "scan.x3p")
    added = measured_config(workdir)

    dry = snakemake(workdir, "-n", "--cores", "2", "--configfile", added)
    planned = planned_outputs(dry.stdout)
    # the new surface's chain and the gathers that read every grade; no other grade's chain
    # reruns (its dynamics files do: one job per operating point runs every realisation)
    assert "results/test/paper/surfaces/scan/seed0.nc" in planned
    assert not any(f"/{stage}/grade" in p or "/maps/parts" in p for stage in ("surfaces", "contact", "mesh")
                   for p in planned), planned
    assert "results/test/paper/dynamics/op1.nc" in planned
    assert "results/test/validation/table2.csv" not in planned  # Table 2 is the W-M grades' check
    # the database gathers the scan's surface and catalogue (its table is built from them below)
    database_inputs = _job_inputs(dry.stdout, "database")
    assert {"results/test/paper/surfaces/scan/seed0.nc", "results/test/paper/asperities/scan/seed0.nc"} \
        <= database_inputs, sorted(database_inputs)

    # the scan's chain to the gather this test reads, run as a study of its own whose one
    # model runs the scan beside one realisation of one grade at one operating point: the
    # same jobs of the scan as in the study above, without every grade's dynamics again
    # (the figures that redraw with it are the same plotting calls as every grade's, tested
    # on the session run; the database job's own run, on the session run)
    run = "results/measured/paper"
    alone = measured_config(workdir, run="measured")
    snakemake(workdir, f"{run}/dynamics/summary.nc", "--cores", "2", "--configfile", alone)

    # two studies in one copy: the second wrote under its own prefix only (every stage that
    # computes from a seed, surface to dynamics), the first's files are as they were, its
    # grade is its own (another base seed: other heights), and what the second did not run
    # yet it plans under its prefix; the first, asked again, plans nothing
    written = {path.relative_to(workdir).as_posix() for path in (workdir / "results").rglob("*")
               if path.is_file() and not path.is_relative_to(workdir / "results/test")}
    assert {f"{run}/surfaces/grade5/seed0.nc", f"{run}/dynamics/op1.nc"} <= written, sorted(written)
    assert all(path.startswith("results/measured/") for path in written), sorted(written)
    assert {path: path.read_bytes() for path in (workdir / "results/test").rglob("*") if path.is_file()} == first
    with xr.open_dataset(workdir / f"{run}/surfaces/grade5/seed0.nc") as second, \
            xr.open_dataset(workdir / "results/test/paper/surfaces/grade5/seed0.nc") as one:
        assert not np.array_equal(second["height"].values, one["height"].values)
    rest = planned_outputs(snakemake(workdir, "-n", "--configfile", alone).stdout)
    assert "results/measured/roughgear.sqlite" in rest
    assert all(path.startswith("results/measured/") for path in rest) and not rest & written, sorted(rest)
    assert planned_outputs(snakemake(workdir, "-n", "--configfile", "study.yaml").stdout) == set()
    surface = xr.open_dataset(workdir / f"{run}/surfaces/scan/seed0.nc")
    assert surface.attrs["source"] == f"scan.x3p sha256:{file_checksum(workdir / 'data/scan.x3p')}"
    assert surface["height"].shape == (128, 128)  # the scan's grid_points, cropped from 160
    assert surface.attrs["sample_length"] == pytest.approx(127 * SPACING)
    # the fit's accuracy is tested in tests/test_topography.py (256 x 256, four realisations);
    # one realisation at 128 x 128 scatters by up to 0.16 in D3
    assert 2.0 < surface.attrs["fractal_dimension"] < 3.0
    assert not list((workdir / f"{run}/surfaces/scan").glob("seed1*"))  # one realisation
    # the measured surface's file is CF-1.11 (the session run has no measured surface)
    from tests.workflow.test_cf_conformance import cf_findings

    assert cf_findings(workdir / f"{run}/surfaces/scan/seed0.nc") == []
    contact = xr.open_dataset(workdir / f"{run}/contact/scan/seed0.nc")
    assert contact.attrs["fractal_dimension"] == surface.attrs["fractal_dimension"]
    assert np.all(np.diff(contact["load"].sel(model="proposed").values) >= 0)
    from roughgear.stages.dynamics import runs_of

    # a measured realisation stacks with a W-M one in the dynamics files and their summary
    runs = runs_of(xr.open_dataset(workdir / f"{run}/dynamics/op1.nc"))
    assert sorted(record.attrs["surface"] for record in runs) == ["grade5", "scan"]
    summary = xr.open_dataset(workdir / f"{run}/dynamics/summary.nc")
    assert sorted(str(s) for s in summary["surface"].values) == ["grade5", "scan"]
    from roughgear.database import surfaces_table

    with xr.open_dataset(workdir / f"{run}/asperities/scan/seed0.nc") as catalogue:
        surfaces = surfaces_table([surface], [catalogue], "paper")  # the database job's table of them
    assert list(surfaces["surface"]) == ["scan"] and list(surfaces["source"]) == [surface.attrs["source"]]
    assert int(surfaces["n_asperities"].iloc[0]) == catalogue.attrs["n_asperities"] > 0

    # editing the file reruns the scan's finished chain (its checksum is a parameter and it
    # is an input), and not the grade's beside it
    target = f"{run}/dynamics/summary.nc"
    assert planned_outputs(snakemake(workdir, "-n", target, "--configfile", alone).stdout) == set()
    write_scan(workdir / "data" / "scan.x3p", seed=5)
    planned = planned_outputs(snakemake(workdir, "-n", target, "--configfile", alone).stdout)
    assert {f"{run}/surfaces/scan/seed0.nc", f"{run}/contact/scan/seed0.nc", target} <= planned, sorted(planned)
    assert not any("/grade5/" in p for p in planned), sorted(planned)


# A missing or unreadable topography file is refused before any job: tests/test_config.py (REFUSALS).
