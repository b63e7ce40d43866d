"""Fixtures that run the Snakemake workflow in a throw-away copy of the project."""

import contextlib
import dataclasses
import io
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import traceback
from dataclasses import dataclass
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


def copy_env(workdir: Path) -> dict[str, str]:
    """The environment of a Snakemake run in the copy ``workdir``: the package imported from
    the copy, and bytecode written as Python does by default. A copy starts without bytecode;
    where the host sets ``PYTHONDONTWRITEBYTECODE`` (this project's CI machines do) every job
    of a run would compile the package's modules again (0.15 s of a dynamics job's 0.9 s of
    imports). The installed packages have their bytecode from pip, so in practice only the
    copy's ``__pycache__`` folders are written (``PYTHONPYCACHEPREFIX`` would keep all of it
    elsewhere, but would then compile numpy, pandas and xarray anew in the first job)."""
    env = dict(os.environ, PYTHONPATH=str(workdir))
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


def _starts_no_job(args: tuple[str, ...]) -> bool:
    """Whether a command line only plans (``-n``/``--dry-run``), reports or lints: no job."""
    return any(arg in ("-n", "--dry-run", "--dryrun", "--report", "--lint") for arg in args)


#: one in-process Snakemake at a time (it changes the working directory and sys.argv)
_IN_PROCESS = threading.Lock()


def _snakemake_in_process(workdir: Path, args: tuple[str, ...]) -> subprocess.CompletedProcess:
    """Snakemake's command line (``snakemake.cli.main`` less its ``sys.exit``) in this process,
    in ``workdir``, with ``sys.argv`` as a ``snakemake`` process would have it (the Snakefile
    reads its targets from it) and stdout and stderr captured.

    What a process would print on its way out is printed to the captured stderr: the message
    of a ``sys.exit`` (the Snakefile's refusals, the argument parser's) and an exception's
    traceback. What Snakemake leaves on the process is put back: its scheduler's SIGTERM
    handler (a dry run builds one too; left in place, the test process would ignore
    SIGTERM), ``sys.path`` (it puts the workflow's folders first) and the working directory.
    """
    from snakemake.cli import args_to_api, parse_args

    out, err = io.StringIO(), io.StringIO()
    argv, cwd, path = sys.argv, os.getcwd(), list(sys.path)
    on_term = signal.getsignal(signal.SIGTERM)
    with _IN_PROCESS:
        try:
            sys.argv = ["snakemake", *args]
            os.chdir(workdir)
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                try:
                    parser, parsed = parse_args(list(args))
                    code = 0 if args_to_api(parsed, parser) else 1
                except SystemExit as stop:  # a refusal: as the interpreter reports sys.exit(x)
                    if stop.code is None or isinstance(stop.code, int):
                        code = stop.code or 0
                    else:  # a message: printed, exit status 1
                        print(stop.code, file=sys.stderr)
                        code = 1
                except Exception:  # noqa: BLE001 - snakemake.cli.main prints it and exits 1
                    traceback.print_exc(file=sys.stderr)
                    code = 1
        finally:
            os.chdir(cwd)
            sys.argv = argv
            sys.path[:] = path
            if on_term is not None:
                signal.signal(signal.SIGTERM, on_term)
    return subprocess.CompletedProcess(["snakemake", *args], code, out.getvalue(), err.getvalue())


def snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run Snakemake in ``workdir`` with the command line ``args``.

    A run that executes jobs is a ``python -m snakemake`` process whose jobs import the
    package from the copy. A dry run (``-n``), a report or a lint runs in this process,
    through the functions ``python -m snakemake`` runs (``snakemake.cli.parse_args`` and
    ``args_to_api``): it starts no job, and a new process would spend 1.5-2 s of a plan's
    2-3 s on the interpreter and Snakemake's imports. The Snakefile then imports the package
    this process has (the same sources as the copy's: a test that edits a module of the copy
    appends to it and asks what the code stamps, read from the copy's files, plan again).
    """
    if _starts_no_job(args):
        result = _snakemake_in_process(workdir, args)
    else:
        result = subprocess.run(
            [sys.executable, "-m", "snakemake", *args], cwd=workdir, env=copy_env(workdir),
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


@dataclass(frozen=True)
class KilledRun:
    """What the session's run looked like when it was killed (tests/workflow/test_faults.py)."""

    contact_files: int
    database_existed: bool


def _run_killed_then_resumed(workdir: Path, started: list[subprocess.Popen] | None = None) -> KilledRun:
    """Start the profile's run, SIGKILL its whole process tree once the run is well under
    way (three contact curves written), then do what the README tells a user after a
    killed run: release Snakemake's lock and run again, to the end. Each process started is
    appended to ``started`` (so that an aborted test session can stop it)."""
    env = copy_env(workdir)
    started = [] if started is None else started

    def start(*args: str, **kwargs) -> subprocess.Popen:
        process = subprocess.Popen([sys.executable, "-m", "snakemake", *args], cwd=workdir, env=env,
                                   start_new_session=True, **kwargs)
        started.append(process)
        return process

    process = start("--cores", "2", "--configfile", "study.yaml",
                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 600
    try:
        while time.monotonic() < deadline and process.poll() is None:
            if len(list((workdir / "results").glob("*/*/contact/*/seed*.nc"))) >= 3:
                break
            time.sleep(0.1)
        if process.poll() is not None:
            raise AssertionError("the run finished (or failed) before it could be killed")
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=60)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    killed = KilledRun(contact_files=len(list((workdir / "results").glob("*/*/contact/*/seed*.nc"))),
                       database_existed=any((workdir / "results").glob("*/roughgear.sqlite")))
    for args in (("--unlock", "--configfile", "study.yaml"), ("--cores", "2", "--configfile", "study.yaml")):
        process = start(*args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        stdout, stderr = process.communicate(timeout=900)
        if process.returncode != 0:
            raise AssertionError(f"snakemake {' '.join(args)} failed:\n{stdout}\n{stderr}")
    return killed


class _BackgroundRun:
    """The session's killed-and-resumed run, in a thread of one test process.

    Started as soon as collection ends (:func:`pytest_collection_finish`), so that the
    unit tests run while the workflow does. Under pytest-xdist the workers share one run:
    the first to claim it (an exclusive create of ``session-run.claim`` in the run's shared
    temporary directory) runs it and writes ``session-run.json`` (or ``.error``) when done;
    the others wait for that file.
    """

    def __init__(self, shared: Path, owner: bool, tmp_path_factory=None):
        self.shared = shared
        self.processes: list[subprocess.Popen] = []
        self._thread: threading.Thread | None = None
        if owner:
            from ..conftest import ensure_compiled

            ensure_compiled()  # first: the copy takes numba's on-disk cache along
            workdir = copy_project(tmp_path_factory.mktemp("workflow"))
            shutil.copy2(TEST_CONFIG, workdir / "study.yaml")
            self._thread = threading.Thread(target=self._run, args=(workdir,), daemon=True,
                                            name="session-workflow-run")
            self._thread.start()

    def _run(self, workdir: Path) -> None:
        try:
            killed = _run_killed_then_resumed(workdir, self.processes)
            text = json.dumps({"workdir": str(workdir), **dataclasses.asdict(killed)})
            (self.shared / "session-run.json.tmp").write_text(text)
            os.replace(self.shared / "session-run.json.tmp", self.shared / "session-run.json")
        except BaseException as error:  # noqa: BLE001 (reported to every test that waits)
            (self.shared / "session-run.error").write_text(f"{type(error).__name__}: {error}")

    def wait(self) -> tuple[Path, KilledRun]:
        deadline = time.monotonic() + 1800
        done, failed = self.shared / "session-run.json", self.shared / "session-run.error"
        while not (done.exists() or failed.exists()):
            if time.monotonic() > deadline:
                raise AssertionError("the session's workflow run did not finish within 30 minutes")
            time.sleep(0.2)
        if failed.exists():
            raise AssertionError(f"the session's workflow run failed: {failed.read_text()}")
        result = json.loads(done.read_text())
        return Path(result.pop("workdir")), KilledRun(**result)

    def stop(self, interrupted: bool) -> None:
        """At the end of this process's session: an interrupted session kills the run; else
        the owner waits for it, since another worker may still be waiting on its result."""
        if not interrupted and self._thread is not None:
            self._thread.join(timeout=1800)
        for process in self.processes:
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)


_BACKGROUND: dict[str, _BackgroundRun] = {}


def _session_run_handle(tmp_path_factory) -> _BackgroundRun:
    """This process's handle on the session's run, claiming and starting it if no one has."""
    if "run" not in _BACKGROUND:
        basetemp = tmp_path_factory.getbasetemp()
        # pytest-xdist gives each worker its own basetemp inside a common one
        shared = basetemp.parent if os.environ.get("PYTEST_XDIST_WORKER") else basetemp
        try:
            os.close(os.open(shared / "session-run.claim", os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            owner = True
        except FileExistsError:
            owner = False
        _BACKGROUND["run"] = _BackgroundRun(shared, owner, tmp_path_factory)
    return _BACKGROUND["run"]


def pytest_collection_finish(session):
    """Start the session's run when a collected test needs it (not for ``--collect-only``)."""
    if session.config.option.collectonly:
        return
    if any(name in item.fixturenames for item in session.items for name in ("completed_run", "killed_run")):
        _session_run_handle(session.config._tmp_path_factory)


def pytest_sessionfinish(session, exitstatus):
    if "run" in _BACKGROUND:
        _BACKGROUND["run"].stop(interrupted=exitstatus == pytest.ExitCode.INTERRUPTED)


@pytest.fixture(scope="session")
def _session_run(tmp_path_factory) -> tuple[Path, KilledRun]:
    return _session_run_handle(tmp_path_factory).wait()


@pytest.fixture(scope="session")
def completed_run(_session_run) -> Path:
    """The end-to-end run of config/test shared by the workflow tests, in a copy of the project.

    It is a killed and resumed run: killed half-way, unlocked, run again to the end. One run
    thus serves both promises. The fault tests check what the kill left and that the resumed
    run wrote no stray file; every other test, the pinned fingerprint above all
    (test_pinned_results.py, relative 1e-12 against the numbers committed in tests/data),
    sees the results a resumed run gives, so a resume that differed from a clean run fails
    there; and test_workflow.py reruns one job of each stage from a clean state and checks
    its file bit for bit against this run's. The dynamics kernel is compiled first, so the
    copy takes numba's cache along.
    """
    return _session_run[0]


@pytest.fixture(scope="session")
def killed_run(_session_run) -> KilledRun:
    """The state :func:`completed_run` was in when it was killed."""
    return _session_run[1]
