"""The workflow is lint-clean and snakefmt-formatted (house conventions)."""

import shutil
import subprocess

import pytest

from .conftest import ROOT, snakemake

pytestmark = pytest.mark.workflow


def test_snakemake_lint_is_clean():
    result = snakemake(ROOT, "--lint", check=False)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.skipif(shutil.which("snakefmt") is None, reason="snakefmt is not installed")
def test_workflow_files_are_snakefmt_formatted():
    result = subprocess.run(["snakefmt", "--check", "Snakefile", "workflow"], cwd=ROOT,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
