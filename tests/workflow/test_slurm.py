"""The workflow on a real (one-node, localhost) SLURM cluster through Snakemake's executor plugin.

Runs when the machine allows it: root (to start the daemons), Debian's apt (to install
slurm-wlm and munge if missing) and the snakemake-executor-plugin-slurm package; skipped
with the reason otherwise. The daemons are started by ``tests/slurm/local_slurm.sh`` and
stopped by pid afterwards.
"""

import importlib.util
import os
import shutil
import subprocess

import pytest
import xarray as xr

from .conftest import ROOT, TEST_CONFIG, copy_project, snakemake

pytestmark = pytest.mark.workflow

SCRIPT = ROOT / "tests" / "slurm" / "local_slurm.sh"
# two jobs of two stages that read no other stage's file: as many as the one-node cluster
# runs side by side (one CPU each), so they finish in one round of the plugin's status
# polling (its interval grows by 10 s after every round that sees no job finish: a second
# round of jobs costs 15-25 s of waiting). Needing no earlier stage, the test runs from a
# fresh copy beside the session's run rather than after it: most of its half minute is
# waiting on the scheduler, which then overlaps the run's work instead of adding to the
# suite's time after it
TARGETS = ("results/test/paper/surfaces/grade5/seed0.nc", "results/test/complete_deviations/deviations/grade5/seed0.nc")


def _skip_reason() -> str | None:
    if os.geteuid() != 0:
        return "starting slurmctld, slurmd and munged needs root"
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        return "snakemake-executor-plugin-slurm is not installed"
    if shutil.which("slurmctld") is None and shutil.which("apt-get") is None:
        return "SLURM is not installed and there is no apt-get to install it"
    conf = "/etc/slurm/slurm.conf"
    if os.path.exists(conf) and not os.path.islink(conf):
        return f"{conf} belongs to a real SLURM installation; not touching it"
    return None


@pytest.fixture(scope="module")
def local_slurm(tmp_path_factory):
    reason = _skip_reason()
    if reason:
        pytest.skip(reason)
    state = tmp_path_factory.mktemp("slurm")
    started = subprocess.run(["bash", str(SCRIPT), "start", str(state)], capture_output=True, text=True,
                             timeout=600)
    if started.returncode != 0:
        subprocess.run(["bash", str(SCRIPT), "stop", str(state)], timeout=120)
        pytest.skip(f"the local SLURM cluster did not start: {started.stderr.strip()[-300:]}")
    yield state
    subprocess.run(["bash", str(SCRIPT), "stop", str(state)], timeout=120, check=True)


def test_slurm_executor_reproduces_the_local_results(local_slurm, tmp_path):
    runs = {}
    for name in ("local", "cluster"):
        (tmp_path / name).mkdir()
        runs[name] = copy_project(tmp_path / name)
        shutil.copy2(TEST_CONFIG, runs[name] / "study.yaml")
    snakemake(runs["local"], *TARGETS, "--cores", "2", "--configfile", "study.yaml")
    run = snakemake(runs["cluster"], *TARGETS, "--workflow-profile", "profiles/slurm-local", "--configfile",
                    "study.yaml")
    submitted = (run.stdout + run.stderr).count("has been submitted with SLURM jobid")
    assert submitted == len(TARGETS), "the jobs did not run through SLURM"
    for target in TARGETS:
        with xr.open_dataset(runs["local"] / target) as local, xr.open_dataset(runs["cluster"] / target) as cluster:
            xr.testing.assert_identical(local.load(), cluster.load())
