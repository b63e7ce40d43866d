"""Faults and reproducibility: a killed run resumes to the results of a clean run, bit for bit."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from roughgear import results

from .conftest import TEST_CONFIG, copy_project, snakemake

pytestmark = pytest.mark.workflow

COMPARED_TABLES = ("surfaces", "contact", "mesh", "dynamics", "maps", "validation")


def assert_same_results(first: Path, second: Path) -> None:
    """Every netCDF file and database table of two runs holds the same numbers, bit for bit."""
    files = sorted(p.relative_to(first) for p in (first / "results").rglob("*.nc"))
    assert files == sorted(p.relative_to(second) for p in (second / "results").rglob("*.nc"))
    assert len(files) > 50
    for name in files:
        with xr.open_dataset(first / name) as a, xr.open_dataset(second / name) as b:
            xr.testing.assert_identical(a.load(), b.load())
    for table in COMPARED_TABLES:
        pd.testing.assert_frame_equal(results.read(table, first / "results/roughgear.sqlite"),
                                      results.read(table, second / "results/roughgear.sqlite"))
    for csv in ("table2", "contact_specimens", "sensitivity", "recommendation"):
        assert (first / f"results/validation/{csv}.csv").read_bytes() == (second / f"results/validation/{csv}.csv").read_bytes()


def test_killed_run_resumes_to_the_results_of_an_uninterrupted_run(completed_run, tmp_path):
    """A second clean run, killed half-way and resumed, gives the first run's numbers bit for bit.

    This one run proves both promises: the jobs finished before the kill and those run after
    the resume all started from a clean copy, so equality with the session's run shows that
    two clean runs agree and that a resumed run agrees (one full run of the profile fewer
    than a separate test of each).
    """
    workdir = copy_project(tmp_path)
    shutil.copy2(TEST_CONFIG, workdir / "study.yaml")
    env = dict(os.environ, PYTHONPATH=str(workdir))
    process = subprocess.Popen([sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", "study.yaml"],
                               cwd=workdir, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               start_new_session=True)
    deadline = time.monotonic() + 300
    try:
        # wait until the run is well under way (contact curves written), then kill the whole tree
        while time.monotonic() < deadline and process.poll() is None:
            if len(list((workdir / "results").glob("contact/*/seed*.nc"))) >= 3:
                break
            time.sleep(0.2)
        assert process.poll() is None, "the run finished before it could be killed"
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=60)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    assert not (workdir / "results/roughgear.sqlite").exists()  # killed before the end
    # what the README tells a user after a killed run: release Snakemake's lock, run again
    snakemake(workdir, "--unlock", "--configfile", "study.yaml")
    snakemake(workdir, "--cores", "2", "--configfile", "study.yaml")
    assert not list((workdir / "results").rglob(".*.tmp")), "a temporary file survived the rerun"
    assert_same_results(completed_run, workdir)


def test_stale_temporary_file_of_a_killed_write_is_removed(tmp_path):
    from roughgear.io import write_csv

    stale = tmp_path / ".table.csv.abc123.tmp"
    stale.write_text("half")
    write_csv(pd.DataFrame({"a": np.arange(3)}), tmp_path / "table.csv")
    assert not stale.exists()
    assert (tmp_path / "table.csv").read_text().splitlines()[0] == "a"
