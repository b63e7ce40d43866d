"""A flipped byte in a finished run's result file is found by the next plan, the file moved
aside, and the next ``snakemake -j2`` remakes it and what reads it, to the same numbers
(roughgear.integrity; the unit cases in tests/test_integrity.py)."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import xarray as xr

from .conftest import planned_outputs, snakemake

pytestmark = pytest.mark.workflow

# an output of a rule with two (the Sobol indices and their ranking table), whose job and
# readers (the figure, the database) are remade, and a figure of a rule with three
GATHER = "results/test/paper/maps/sobol.nc"
RANKING = "results/test/paper/validation/sensitivity_ranking.csv"  # the rule's other output
FIGURE = "results/test/paper/figures/fig15_acceleration.png"


def _flip(path, where=0.5):
    data = bytearray(path.read_bytes())
    data[int(len(data) * where)] ^= 0x10
    path.write_bytes(bytes(data))


@pytest.mark.after_run_long
def test_a_flipped_byte_is_found_and_the_file_remade_by_the_next_run(completed_run, tmp_path):
    workdir = tmp_path / "run"
    shutil.copytree(completed_run, workdir, symlinks=True)
    with xr.open_dataset(workdir / GATHER) as ds:
        clean = ds.load()
    png, ranking = (workdir / FIGURE).read_bytes(), (workdir / RANKING).read_bytes()
    _flip(workdir / GATHER)
    _flip(workdir / FIGURE, where=0.9)

    dry = snakemake(workdir, "-n", "--configfile", "study.yaml")
    said = [line.removeprefix("roughgear: ") for line in dry.stderr.splitlines() if ": damaged (" in line]
    assert sorted(line.split(":")[0] for line in said) == sorted([GATHER, FIGURE]), dry.stderr
    assert all("its job is planned again" in line for line in said)
    planned = planned_outputs(dry.stdout)
    # the two files, their jobs' other outputs and what reads them (the Sobol figure and
    # the database), nothing upstream of them
    assert {GATHER, FIGURE, RANKING, "results/test/paper/figures/sobol_indices.png",
            "results/test/roughgear.sqlite"} <= planned, sorted(planned)
    assert not any(stage in p for stage in ("/surfaces/", "/contact/", "/mesh/", "/maps/fig", "/sensitivity/")
                   for p in planned), sorted(planned)
    assert (workdir / (GATHER + ".damaged")).exists() and not (workdir / GATHER).exists()

    snakemake(workdir, "-j2", "--configfile", "study.yaml")
    with xr.open_dataset(workdir / GATHER) as ds:
        remade = ds.load()
    for name in clean.variables:
        np.testing.assert_array_equal(remade[name].values, clean[name].values, err_msg=name)
    assert (workdir / FIGURE).read_bytes() == png and (workdir / RANKING).read_bytes() == ranking
    again = snakemake(workdir, "-n", "--configfile", "study.yaml")
    assert planned_outputs(again.stdout) == set() and ": damaged (" not in again.stderr
