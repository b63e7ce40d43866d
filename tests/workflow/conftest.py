"""Fixtures that run the Snakemake workflow in a throw-away copy of the project."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TEST_CONFIG = ROOT / "config" / "test" / "config.yaml"


def _without_bytecode(directory: str, names: list[str]) -> set[str]:
    """Leave out Python bytecode and keep numba's on-disk cache (``*.nbi``, ``*.nbc``).

    The cache is keyed by the hash of the function's source, not its path, so the copy's
    jobs load the kernels compiled once per test run (tests/conftest.py) instead of each
    compiling them again; a copy whose source differs recompiles, as a checkout would.
    """
    if Path(directory).name == "__pycache__":
        return {name for name in names if not name.endswith((".nbi", ".nbc"))}
    return set()


def copy_project(target: Path) -> Path:
    """Copy what the workflow needs (not results/, not .snakemake/, no bytecode) into ``target``."""
    for name in ("Snakefile", "workflow", "config", "roughgear", "profiles"):
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, target / name, ignore=_without_bytecode)
        else:
            shutil.copy2(source, target / name)
    return target


def snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run ``python -m snakemake`` in ``workdir``; the package is imported from the copy."""
    env = dict(os.environ, PYTHONPATH=str(workdir))
    result = subprocess.run(
        [sys.executable, "-m", "snakemake", *args], cwd=workdir, env=env,
        capture_output=True, text=True, timeout=900,
    )
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.stdout}\n{result.stderr}")
    return result


def refused_run(workdir: Path, study: dict) -> str:
    """Write ``study`` to study.yaml, run the workflow on it, and check that it is refused
    before any job: non-zero exit and no results/. Returns the last line of stderr."""
    import yaml

    (workdir / "study.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(workdir, "--cores", "1", "--configfile", "study.yaml", check=False)
    assert result.returncode != 0, result.stdout
    assert not (workdir / "results").exists(), "a refused run wrote results/"
    return result.stderr.strip().splitlines()[-1]


def planned_outputs(dry_run_stdout: str) -> set[str]:
    """Output files of the jobs a ``snakemake -n`` run would execute."""
    lines = re.findall(r"^\s+output: (.+)$", dry_run_stdout, flags=re.MULTILINE)
    return {path.strip() for line in lines for path in line.split(", ")} - {""}


@pytest.fixture(scope="session")
def completed_run(tmp_path_factory, compiled_dynamics):
    """One end-to-end run of config/test in a copy of the project, shared by the tests
    (after the dynamics kernel is compiled, so the copies take numba's cache along)."""
    workdir = copy_project(tmp_path_factory.mktemp("workflow"))
    shutil.copy2(TEST_CONFIG, workdir / "study.yaml")
    snakemake(workdir, "--cores", "2", "--configfile", "study.yaml")
    return workdir
