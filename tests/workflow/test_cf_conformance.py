"""Every kind of netCDF file the pipeline writes passes the IOOS compliance checker's CF-1.11 suite.

The checker (``compliance-checker`` on the package index, in the test extra) runs at all its
priorities (high, medium, low) on one file of each structure the ``config/test`` run writes
(a structure: the set of variable names and their dimensions; the smallest file of each, as
files of one structure come from one writer), and on a measured surface
(tests/workflow/test_measured.py's run). A structure whose file another checked file
contains whole is left out (:func:`files_to_check`): each of its global attributes is in
the other file with its type (``Conventions``, ``featureType`` and ``external_variables``,
which the checker reads, with their values), each of its variables with its dimensions,
type and attributes (values included), each dimension with its size class (0, 1, more);
every variable its variables name (``coordinates``, ``bounds``, ``ancillary_variables``,
``grid_mapping``, ``cell_measures``, ``formula_terms``, ``climatology``, ``geometry``,
``node_coordinates``) is one of its own, so no reference can dangle in it alone; and none of
its variables carries an attribute the checker compares with the data (``actual_range``,
``valid_range``, ``flag_values``, ...). The checks that read the data then see nothing the
other file does not have, but the coordinate values: the test checks those of a left-out
file itself (:func:`_coordinate_problems`). That is the case of the models' dynamics files
(the paper's, the complete model's and the deviations model's are each a part of the face
model's, which adds its variables to the same writer's) and of the deviations model's
deviations (a part of the face model's, which adds the helix); not of the paper's dynamics
summary, whose seed dimension has two realisations where the complete model's has one.

A failed check at any priority fails the test, and so does an exception inside the
checker, but one: its monotonicity check of coordinate variables takes differences of the
values and raises on the string-valued ones (surface, model, operating point, ...; the
netCDF-4 data model allows them, CF 1.11 section 1.3 asks coordinate variables to be
numeric, docs/results.md says so). For those files the test makes that check itself:
numeric coordinate variables strictly monotonic, string ones unique.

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


#: the attributes by which a variable names other variables of its file (CF 1.11 sections
#: 3.4, 4.3.3, 5, 5.6, 7.1, 7.2, 7.4 and 7.5); ``key: name`` forms are read for the names
_REFERENCES = ("coordinates", "bounds", "ancillary_variables", "grid_mapping", "cell_measures",
               "formula_terms", "climatology", "geometry", "node_coordinates")
#: variable attributes the checker compares with the variable's data
_DATA_ATTRIBUTES = ("actual_range", "valid_range", "valid_min", "valid_max", "flag_values", "flag_masks",
                    "missing_value", "scale_factor", "add_offset")
#: global attributes whose values the checker reads (the others: their type)
_READ_GLOBALS = ("Conventions", "featureType", "external_variables")


def _value(value) -> tuple:
    """An attribute's value, exactly: its type, shape and bytes (a NaN equals itself)."""
    array = np.asarray(value)
    return array.dtype.str, array.shape, array.tobytes()


def _outline(ds) -> tuple[frozenset, frozenset, bool]:
    """What the checker sees of a file but its data (module docstring): its global
    attributes, its dimensions and variables; and whether it may be left out for a file
    that holds the same (every variable it names is its own, none of its variables carries
    an attribute the checker compares with the data)."""
    attributes = frozenset((key, _value(ds.getncattr(key)) if key in _READ_GLOBALS
                            else type(ds.getncattr(key)).__name__) for key in ds.ncattrs())
    sizes = {name: min(len(dimension), 2) for name, dimension in ds.dimensions.items()}
    variables = frozenset((name, tuple((dim, sizes[dim]) for dim in variable.dimensions), str(variable.dtype),
                           tuple((key, _value(variable.getncattr(key))) for key in sorted(variable.ncattrs())))
                          for name, variable in ds.variables.items())
    named = {word for variable in ds.variables.values() for key in _REFERENCES if key in variable.ncattrs()
             for word in str(variable.getncattr(key)).split() if not word.endswith(":")}
    plain = not any(key in variable.ncattrs() for variable in ds.variables.values() for key in _DATA_ATTRIBUTES)
    return attributes, variables, plain and named <= set(ds.variables)


def files_to_check(results: Path) -> tuple[list[Path], dict[Path, Path]]:
    """The smallest netCDF file under ``results`` of each structure (variable names with
    their dimensions), less those another of them holds whole (module docstring); and the
    files left out, each with the file that holds it."""
    import netCDF4

    chosen: dict[tuple, Path] = {}
    outlines: dict[Path, tuple[frozenset, frozenset, bool]] = {}
    for path in sorted(results.rglob("*.nc"), key=lambda p: (p.stat().st_size, p.as_posix())):
        with netCDF4.Dataset(path) as ds:
            structure = tuple(sorted((name, variable.dimensions) for name, variable in ds.variables.items()))
            if structure not in chosen:
                chosen[structure] = path
                outlines[path] = _outline(ds)

    def holder(path: Path) -> Path | None:
        attributes, variables, may_leave = outlines[path]
        return next((other for other in sorted(outlines) if may_leave and other != path
                     and attributes <= outlines[other][0] and variables < outlines[other][1]), None)

    held = {path: holder(path) for path in chosen.values()}
    return sorted(path for path, other in held.items() if other is None), \
        {path: other for path, other in held.items() if other is not None}


@pytest.mark.after_run_long
def test_every_structure_the_run_writes_passes_the_cf_checker(completed_run):
    results = completed_run / "results"
    files, left_out = files_to_check(results)
    # every kind of the catalogue but the measured surfaces (below) and the lone run
    # datasets, several structures of some (test_variables_written.py checks the kinds)
    assert len(files) == 22, files
    # the files another one holds whole (module docstring), each of them written by the
    # writer of the file that holds it
    relative = {path.relative_to(results).as_posix(): other.relative_to(results).as_posix()
                for path, other in left_out.items()}
    assert relative == {
        "test/paper/dynamics/op2.nc": "test/complete/dynamics/op2.nc",
        "test/complete/dynamics/op2.nc": "test/complete_deviations/dynamics/op2.nc",
        "test/complete_deviations/dynamics/op2.nc": "test/complete_face/dynamics/op2.nc",
        "test/complete_deviations/deviations/grade5/seed0.nc": "test/complete_face/deviations/grade5/seed0.nc",
    }, relative
    findings = {path.relative_to(completed_run).as_posix(): cf_findings(path) for path in files}
    # a left-out file's coordinate values are its own: checked here (the rest the checker
    # reads of it, its holder has)
    findings |= {path.relative_to(completed_run).as_posix(): _coordinate_problems(path) for path in left_out}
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
