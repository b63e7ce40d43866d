"""Session-wide set-up: the compiled kernels (dynamics, contact sweep, catalogue) are built once per test run.

The RK4 kernel of :mod:`roughgear.dynamics.integrator` is compiled by numba on its first
call (tens of seconds from cold) and cached on disk beside its source (about a second to
load). Without a warm-up that cost lands in whichever physics test happens to run first,
and ``--durations`` blames it; here it is paid once, before the first test, by
:func:`compiled_dynamics`, and reported at the end of the run. The workflow tests copy the
project; their copies take the same on-disk cache along (``tests/workflow/conftest.py``),
so the Snakemake jobs do not compile it again in every copy.

On a run of the whole suite (the README's command) the compilation starts at once, in two
processes beside pytest's collection (the dynamics kernel, about 16 s from cold on the
project's 2-core machine, and the contact kernels, about 6 s): from a fresh clone the
first test then starts when the longer of them ends, not after collection plus both. A
worker's warm-up waits for them and loads the cache.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
import threading
import time
import warnings
from pathlib import Path

import pytest

_WARM_UP: dict[str, float | str] = {}
ROOT = Path(__file__).resolve().parents[1]
#: the kernels compiled by a background process each (:func:`warm_up_part`)
PARTS = ("dynamics", "contact")
#: the directory where the background compilation says it is done (``<part>.done``)
_BACKGROUND = "ROUGHGEAR_TEST_WARM_UP"
#: the compilation processes this process started (stopped at the end of the session)
_COMPILING: list[subprocess.Popen] = []


def warm_up_part(part: str) -> None:
    """Compile (or load from numba's cache) one part of the kernels the tests and jobs use.

    ``"dynamics"``: the integrator for both mesh couplings and the table coupling with
    flank deviations (the jobs of a model with deviations), by one mesh period of a small
    linear-law system through the public API, so every kernel ``simulate`` uses gets
    compiled with the argument types the tests give it. ``"contact"``: the kernels of the
    asperity catalogue and the contact sweep, which every chain job (map part, sensitivity
    batch) of the session's workflow run loads, and the face laws' forming (a helix model).
    """
    import numpy as np

    if part == "dynamics":
        from roughgear.dynamics import (GearSystem, PairSeparation, linear_pair_force_table,
                                        secant_stiffness_table, simulate)
        from roughgear.gear.geometry import GearPair, gear_geometry, hunting_period

        geometry = gear_geometry(GearPair(35, 34, 4e-3, math.radians(25), 0.2565, 0.2596, 35e-3))
        positions = np.linspace(geometry.s_A, geometry.s_E, 11)
        table = linear_pair_force_table(positions, np.full(positions.size, 5e8), 40e-6)
        system = GearSystem(geometry=geometry, pair_force=table, torque_driving=250.0,
                            stiffness_force=secant_stiffness_table(table, np.geomspace(1.0, 1.2e4, 8)))
        for coupling in ("table", "update"):
            simulate(system, 1000.0, coupling=coupling, mesh_periods_discard=0, mesh_periods_record=1)
        flat = PairSeparation(positions, np.zeros((hunting_period(35, 34), positions.size)), 35, 34)
        simulate(system, 1000.0, separation=flat, mesh_periods_discard=0, mesh_periods_record=1)
    elif part == "contact":
        from roughgear.asperity import build_catalogue
        from roughgear.contact.laws import Material
        from roughgear.contact.proposed import approach_levels, proposed_curve

        bumps = np.sin(np.linspace(0.0, 12.0, 24))[:, None] * np.cos(np.linspace(0.0, 9.0, 20))[None, :] * 1e-6
        catalogue = build_catalogue(bumps, 1e-6, engine="compiled")
        proposed_curve(catalogue, Material.from_bodies(210e9, 0.3, 210e9, 0.3, 1e9),
                       approach_levels(float(catalogue.height[0]), 5), engine="compiled")
        # the face laws of a helix model (its dynamics and loaded-TE jobs)
        from roughgear.face_laws import face_laws

        grid = np.concatenate([[0.0], np.geomspace(1e-8, 1e-5, 9)])
        laws = face_laws(grid, np.outer(np.ones(3), grid), np.linspace(0.0, 2e-6, 12).reshape(3, 4), 2)
        laws.stacked_tangent(grid)
    else:
        raise ValueError(f"part {part!r}; allowed: {', '.join(PARTS)}")


def _start_background_compilation() -> None:
    """One process per part of :data:`PARTS`; a thread writes ``<part>.done`` (its exit
    status and the end of its error output) when each ends."""
    directory = Path(tempfile.mkdtemp(prefix="roughgear-warm-up-"))
    os.environ[_BACKGROUND] = str(directory)  # the xdist workers inherit it
    for part in PARTS:
        process = subprocess.Popen([sys.executable, "-c", f"import tests.conftest as c; c.warm_up_part({part!r})"],
                                   cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        _COMPILING.append(process)

        def wait(process=process, part=part, start=time.perf_counter()):
            _, error = process.communicate()
            seconds = time.perf_counter() - start
            try:  # (the session may have ended and removed the directory)
                (directory / f"{part}.tmp").write_text(f"{process.returncode} {seconds:.1f}\n{error[-2000:]}")
                os.replace(directory / f"{part}.tmp", directory / f"{part}.done")
            except OSError:
                pass

        threading.Thread(target=wait, daemon=True, name=f"warm-up-{part}").start()


def _wait_for_background_compilation(timeout: float = 900.0) -> str:
    """Wait for :func:`_start_background_compilation`'s processes, if this run started
    them; their times, or what failed (the warm-up in process then compiles instead)."""
    directory = os.environ.get(_BACKGROUND)
    if not directory:
        return ""
    deadline = time.monotonic() + timeout
    said = []
    for part in PARTS:
        done = Path(directory) / f"{part}.done"
        while not done.exists():
            if time.monotonic() > deadline:
                return "the background compilation did not end in time"
            time.sleep(0.05)
        status, seconds, *error = done.read_text().split(maxsplit=2)
        said.append(f"{part} {seconds} s" if status == "0" else f"{part} failed: {' '.join(error)[-300:]}")
    return ", ".join(said)


def pytest_unconfigure(config):
    """A session that ends before the compilation does (an error in collection, say) leaves
    no compiling process behind."""
    for process in _COMPILING:
        if process.poll() is None:
            process.kill()
    if _COMPILING:  # the process that started them made the directory
        import shutil

        for process in _COMPILING:
            process.wait()
        shutil.rmtree(os.environ.pop(_BACKGROUND, ""), ignore_errors=True)


def pytest_configure(config):
    """Start the compilation beside the collection on a run of the whole suite (no paths or
    node ids given; not in an xdist worker, which inherits the controller's)."""
    whole_suite = not config.args or [Path(arg).resolve() for arg in config.args] == [ROOT / "tests"]
    if (whole_suite and not os.environ.get("PYTEST_XDIST_WORKER") and _BACKGROUND not in os.environ
            and not config.option.collectonly):
        _start_background_compilation()


def warm_up_dynamics() -> float:
    """Compile (or load from numba's cache) every part of :func:`warm_up_part` in this
    process; the seconds it took."""
    start = time.perf_counter()
    for part in PARTS:
        warm_up_part(part)
    return time.perf_counter() - start


def ensure_compiled() -> bool:
    """Warm up once per test run (:func:`warm_up_dynamics`); False if the warm-up failed.

    A failed warm-up (the package mid-refactor, say) is a warning, not an error: the
    tests that use the dynamics then compile on first use and report their own failures.
    """
    if "seconds" not in _WARM_UP and "error" not in _WARM_UP:
        _WARM_UP["background"] = _wait_for_background_compilation()
        try:
            _WARM_UP["seconds"] = warm_up_dynamics()
        except Exception as error:  # noqa: BLE001 (an optimisation must not fail the session)
            _WARM_UP["error"] = f"{type(error).__name__}: {error}"
            warnings.warn(f"warm-up of the dynamics kernel failed: {_WARM_UP['error']}", stacklevel=1)
    return "seconds" in _WARM_UP


@pytest.fixture(scope="session")
def compiled_dynamics() -> bool:
    """The integrator compiled and cached on disk; False if the warm-up failed."""
    return ensure_compiled()


@pytest.fixture(scope="session", autouse=True)
def _compile_dynamics_once(request):
    """Warm up before the first test when any collected test module imports the dynamics."""
    if "roughgear.dynamics" in sys.modules:
        request.getfixturevalue("compiled_dynamics")


def pytest_terminal_summary(terminalreporter):
    if "seconds" in _WARM_UP:
        background = f"; compiled beside the collection first: {_WARM_UP['background']}" \
            if _WARM_UP.get("background") else ""
        terminalreporter.write_line(
            f"compiled kernels (dynamics, sweep, catalogue) built or loaded from numba's cache once, in "
            f"{_WARM_UP['seconds']:.1f} s{background} "
            "(session set-up, tests/conftest.py)")
    elif "error" in _WARM_UP:
        terminalreporter.write_line(f"dynamics kernel warm-up failed: {_WARM_UP['error']}")


#: the fixtures that wait for the session's end-to-end run (tests/workflow/conftest.py)
_SESSION_RUN = ("completed_run", "killed_run")


def _waits(item) -> bool:
    """Whether ``item`` waits for the session's workflow run."""
    return item.get_closest_marker("session_run") is not None or any(name in item.fixturenames
                                                                      for name in _SESSION_RUN)


def pytest_collection_modifyitems(session, config, items):
    """The tests that wait for the session's workflow run after every other test (each
    group in collection order): under pytest-xdist a worker blocked in such a test's set-up
    holds the tests queued behind it, so the refusals, the lint and the unit tests that
    come after a waiting test in file order would idle a core while the run is going. A
    test that asks for the run late (``request.getfixturevalue``, after work of its own)
    says so with the ``session_run`` mark.

    Among the waiting tests the long ones (``after_run_long``: 10-25 s each, most of them
    Snakemake runs on a copy of the finished run) come first, so that the short ones fill
    in beside them on the other worker instead of one long test running alone at the end
    (the last minute of the suite is these tests on both workers)."""
    items[:] = sorted(items, key=lambda item: (_waits(item), _waits(item)
                                               and item.get_closest_marker("after_run_long") is None))
