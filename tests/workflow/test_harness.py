"""The test harness's in-process Snakemake (tests/workflow/conftest.py, ``snakemake``): a plan
in the test process says what a ``snakemake`` process says and leaves the process as it was."""

from __future__ import annotations

import os
import shutil
import signal
import sys

import pytest

from .conftest import TEST_CONFIG, copy_project, planned_outputs, snakemake

pytestmark = pytest.mark.workflow


def test_a_plan_in_process_says_what_a_process_says_and_leaves_the_process_as_it_was(tmp_path):
    workdir = copy_project(tmp_path)
    shutil.copy2(TEST_CONFIG, workdir / "study.yaml")
    (workdir / "twice.yaml").write_text(TEST_CONFIG.read_text() + "run: test\n")
    on_term = signal.getsignal(signal.SIGTERM)
    first = snakemake(workdir, "-n", "--configfile", "study.yaml")
    assert "results/test/roughgear.sqlite" in planned_outputs(first.stdout)
    assert signal.getsignal(signal.SIGTERM) == on_term  # not the finished scheduler's
    state = (list(sys.path), os.getcwd(), list(sys.argv))  # Snakemake's imports done by now

    # the Snakefile's refusal (a sys.exit with its message), as a process prints it
    refused = snakemake(workdir, "-n", "--configfile", "twice.yaml", check=False)
    assert refused.returncode == 1
    assert refused.stderr.strip().splitlines()[-1].startswith("roughgear config error: ")
    assert "key 'run' appears twice" in refused.stderr
    # Snakemake's own error (an exception its command line reports)
    bad = snakemake(workdir, "-n", "--cores", "x", "--configfile", "study.yaml", check=False)
    assert bad.returncode == 1 and "Error parsing number of cores" in bad.stderr
    again = snakemake(workdir, "-n", "--configfile", "study.yaml")
    assert planned_outputs(again.stdout) == planned_outputs(first.stdout)
    # its scheduler's SIGTERM handler, sys.path, the working directory and sys.argv put back
    assert signal.getsignal(signal.SIGTERM) == on_term
    assert (list(sys.path), os.getcwd(), list(sys.argv)) == state
    assert not (workdir / "results").exists()
