"""Every kind of netCDF file the pipeline writes passes the IOOS compliance checker's CF-1.11 suite.

The checker (``compliance-checker`` on the package index, in the test extra) runs at all its
priorities (high, medium, low) on one file of each structure the ``config/test`` run writes
(a structure: the set of variable names and their dimensions; the smallest file of each, as
files of one structure come from one writer), and on a measured surface
(tests/workflow/test_measured.py's run). A structure whose file another checked file
contains whole is left out: every global attribute name and every variable with its
dimensions, type and attributes (values included) are in the other file, and every name its
variables' ``coordinates``, ``bounds`` and ``ancillary_variables`` attributes give is a
variable of its own (so no reference can dangle in it alone). That is the case of the
models' dynamics files: the paper's, the complete model's and the deviations model's are
each a part of the face model's, which adds its variables to the same writer's. A failed check at any priority fails the test, and
so does an exception inside the checker, but one: its monotonicity check of coordinate
variables takes differences of the values and raises on the string-valued ones (surface,
model, operating point, ...; the netCDF-4 data model allows them, CF 1.11 section 1.3 asks
coordinate variables to be numeric, docs/results.md says so). For those files the test makes
that check itself: numeric coordinate variables strictly monotonic, string ones unique.

``python -m tests.workflow.test_cf_conformance RESULTS`` prints the findings for any results
folder (every file, not one per structure).
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.workflow

SUITE = "cf:1.11"
#: the one check allowed to raise, and the exception it raises on string coordinate variables
_STRING_COORDINATE_CHECK = "check_coordinate_variables_strict_monotonicity"


def _coordinate_problems(path: Path) -> list[str]:
    """What the checker's monotonicity check would say: numeric coordinate variables not
    strictly monotonic, string ones not unique."""
    import netCDF4

    problems = []
    with netCDF4.Dataset(path) as ds:
        for name, variable in ds.variables.items():
            if variable.dimensions != (name,):
                continue
            values = variable[:]
            if variable.dtype is str or np.asarray(values).dtype.kind in "OSU":
                if len(set(np.asarray(values).tolist())) != len(values):
                    problems.append(f"{name}: string coordinate values not unique")
            elif values.size > 1:
                step = np.diff(np.asarray(values, dtype=np.float64))
                if not (np.all(step > 0) or np.all(step < 0)):
                    problems.append(f"{name}: coordinate variable not strictly monotonic")
    return problems


@functools.cache
def _suite():
    """The checker's suite with its checkers loaded (once a process)."""
    import warnings

    from compliance_checker.runner import CheckSuite

    with warnings.catch_warnings():  # the IOOS SOS checker it loads beside CF announces its removal
        warnings.filterwarnings("ignore", message="The ioos_sos checker is deprecated", category=DeprecationWarning)
        CheckSuite.load_all_available_checkers()
    return CheckSuite()


def cf_findings(path: Path) -> list[str]:
    """Every failed check (all priorities) and every checker exception of ``path`` but the
    string coordinates' monotonicity (which :func:`_coordinate_problems` replaces)."""
    suite = _suite()
    dataset = suite.load_dataset(str(path))
    try:
        results, errors = suite.run_all(dataset, [SUITE], skip_checks=[])[SUITE]
        report = suite.dict_output(SUITE, results, str(path), 1)
    finally:  # an open handle would make the next reader of the file fail (HDF error)
        dataset.close()
    found = [f"{priority.split('_')[0]}: {item['name']}: {message}"
             for priority in ("high_priorities", "medium_priorities", "low_priorities")
             for item in report[priority] if item["value"][0] < item["value"][1]
             for message in item["msgs"] or ["(no message)"]]
    for check, (exception, _) in errors.items():
        if check == _STRING_COORDINATE_CHECK and isinstance(exception, TypeError) and "'str'" in str(exception):
            found += _coordinate_problems(path)
        else:
            found.append(f"checker exception in {check}: {exception!r}")
    return found


#: the attributes by which a variable names other variables of its file (CF 1.11 5, 7.1, 3.4)
_REFERENCES = ("coordinates", "bounds", "ancillary_variables")


def _outline(ds) -> tuple[frozenset, frozenset, bool]:
    """A file's global attribute names; its variables, each with its dimensions, type and
    attributes (values as text); and whether every variable its variables name is in it."""
    variables = frozenset((name, variable.dimensions, str(variable.dtype),
                           tuple((key, repr(variable.getncattr(key))) for key in sorted(variable.ncattrs())))
                          for name, variable in ds.variables.items())
    named = {word for variable in ds.variables.values() for key in _REFERENCES if key in variable.ncattrs()
             for word in str(variable.getncattr(key)).split()}
    return frozenset(ds.ncattrs()), variables, named <= set(ds.variables)


def one_per_structure(results: Path) -> list[Path]:
    """The smallest netCDF file under ``results`` of each structure (variable names with
    their dimensions), less those another of them contains whole (module docstring)."""
    import netCDF4

    chosen: dict[tuple, Path] = {}
    outlines: dict[Path, tuple[frozenset, frozenset, bool]] = {}
    for path in sorted(results.rglob("*.nc"), key=lambda p: (p.stat().st_size, p.as_posix())):
        with netCDF4.Dataset(path) as ds:
            structure = tuple(sorted((name, variable.dimensions) for name, variable in ds.variables.items()))
            if structure not in chosen:
                chosen[structure] = path
                outlines[path] = _outline(ds)

    def contained(path: Path) -> bool:
        names, variables, whole = outlines[path]
        return whole and any(other != path and names <= outlines[other][0] and variables < outlines[other][1]
                             for other in outlines)

    return sorted(path for path in chosen.values() if not contained(path))


@pytest.mark.after_run_long
def test_every_structure_the_run_writes_passes_the_cf_checker(completed_run):
    files = one_per_structure(completed_run / "results")
    # every kind of the catalogue but the measured surfaces (below) and the lone run
    # datasets, several structures of some (test_variables_written.py checks the kinds);
    # the dynamics files of the face model alone, which hold the other models' whole
    assert len(files) >= 18, files
    dynamics = [path.relative_to(completed_run / "results").as_posix() for path in files
                if path.parent.name == "dynamics" and path.name.startswith("op")]
    assert dynamics == ["test/complete_face/dynamics/op2.nc"], dynamics
    findings = {path.relative_to(completed_run).as_posix(): cf_findings(path) for path in files}
    failed = {name: found for name, found in findings.items() if found}
    assert not failed, "\n".join(f"{name}: {found[:5]}" for name, found in failed.items())


def test_the_checker_finds_a_broken_file(completed_run, tmp_path):
    """The check can fail: a file of the run with a unit UDUNITS does not know and a
    coordinate made non-monotonic."""
    import netCDF4

    source = completed_run / "results" / "test" / "paper" / "mesh" / "grade5" / "seed0.nc"
    broken = tmp_path / "broken.nc"
    broken.write_bytes(source.read_bytes())
    assert cf_findings(broken) == []
    with netCDF4.Dataset(broken, "a") as ds:
        ds["pair_force"].units = "furlongs per fortnight squared"
        force = ds["force"][:]
        ds["force"][:2] = force[1::-1]
    found = cf_findings(broken)
    assert any("pair_force" in line and "units" in line.lower() for line in found), found
    # ours while the checker raises on the file's string coordinates, the checker's own if a
    # later version checks them
    assert any("force" in line and "monoton" in line for line in found), found


if __name__ == "__main__":
    for found_path in sorted(Path(sys.argv[1]).rglob("*.nc")):
        for line in cf_findings(found_path):
            print(f"{found_path}: {line}")
