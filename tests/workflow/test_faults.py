"""Faults: a killed run resumes to a complete run and leaves no stray file."""

import numpy as np
import pandas as pd
import pytest

pytestmark = pytest.mark.workflow


def test_killed_run_resumes_to_a_complete_run_without_stray_files(completed_run, killed_run):
    """The session's run was SIGKILLed half-way (whole process tree), unlocked and resumed.

    Here: it was killed mid-way (some contact curves written, no database yet) and the
    resumed run left no temporary file. That the resumed run's numbers are those of a clean
    run is checked by the pinned fingerprint (test_pinned_results.py), and the bit-for-bit
    reproducibility of every stage by test_workflow.py's rerun of one job of each stage.
    """
    assert killed_run.contact_files >= 3
    assert not killed_run.database_existed, "the run was killed after its last stage"
    assert not list((completed_run / "results").rglob(".*.tmp")), "a temporary file survived the rerun"
    assert not list((completed_run / "results").rglob("*-journal")), "an SQLite journal survived the rerun"
    assert (completed_run / "results/roughgear.sqlite").is_file()


def test_stale_temporary_file_of_a_killed_write_is_removed(tmp_path):
    from roughgear.io import write_csv

    stale = tmp_path / ".table.csv.abc123.tmp"
    stale.write_text("half")
    write_csv(pd.DataFrame({"a": np.arange(3)}), tmp_path / "table.csv")
    assert not stale.exists()
    assert (tmp_path / "table.csv").read_text().splitlines()[0] == "a"
