"""The results of ``config/test`` are pinned: a refactor must not move them.

``tests/data/config_test_fingerprint.json`` is the fingerprint (``fingerprint.py``) of a
full run of ``config/test`` made before the science moved out of the stage layer; every
netCDF file, CSV file and database table of a run must match it to a relative 1e-12 (sums
over all elements: any change beyond the last bits of rounding shows). A deliberate change
of the results regenerates it, with the reason in the commit:
``python -m tests.workflow.fingerprint RESULTS tests/data/config_test_fingerprint.json``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from .fingerprint import differences, fingerprint

pytestmark = pytest.mark.workflow

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "config_test_fingerprint.json"


@pytest.fixture(scope="module")
def run_fingerprint(completed_run) -> dict:
    """The fingerprint of the session run's results (read once for this module)."""
    return fingerprint(completed_run / "results")


def test_results_of_the_test_profile_match_the_pinned_fingerprint(run_fingerprint):
    problems = differences(run_fingerprint, json.loads(REFERENCE.read_text()))
    assert not problems, "\n".join(problems[:20])


def test_the_fingerprint_sees_a_change_in_one_element(completed_run, run_fingerprint, tmp_path):
    """One element of one file changed by 1e-6: the run's fingerprint with that file's
    entry taken from the changed copy differs from the reference there."""
    import xarray as xr

    name = "test/paper/mesh/grade5/seed0.nc"
    with xr.open_dataset(completed_run / "results" / name) as ds:
        changed = ds.load()
    changed["mesh_stiffness"][0, 3, 7] = changed["mesh_stiffness"][0, 3, 7] * (1 + 1e-6)
    (tmp_path / name).parent.mkdir(parents=True)
    changed.to_netcdf(tmp_path / name)
    alone = fingerprint(tmp_path)
    assert set(alone) == {name}
    problems = differences({**run_fingerprint, **alone}, json.loads(REFERENCE.read_text()))
    assert problems and all(line.startswith(f"{name} mesh_stiffness") for line in problems), problems
