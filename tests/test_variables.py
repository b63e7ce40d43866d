"""``docs/results.md`` lists exactly the variables of ``roughgear.variables``, with their units.

The document heads a section per netCDF file with its path in backticks (several paths in
one heading share the section: a file of the paper's model and its twin in the model
variants' tree); the section's
tables whose first column is ``variable`` or ``coordinate`` list the file's data variables
and coordinates, several names of the same units to a row, ``a_{b,c}`` for ``a_b`` and
``a_c``. Every file of the catalogue must have a section that lists exactly its variables
and coordinates, each with the catalogue's units, and every section a file. (That the
catalogue is what the pipeline writes is ``tests/workflow/test_variables_written.py``.)
"""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import pytest
import xarray as xr

from roughgear.variables import OUTPUT_FILES, Variable, describe, variable

DOC = Path(__file__).resolve().parents[1] / "docs" / "results.md"
ROLES = {"variable": "data_vars", "coordinate": "coords"}


def expand(pattern: str) -> list[str]:
    """The names a pattern stands for: ``a_{b,c}_{d,e}`` -> a_b_d, a_b_e, a_c_d, a_c_e."""
    pieces = re.split(r"\{([^{}]*,[^{}]*)\}", pattern)
    choices = [[piece] if i % 2 == 0 else piece.split(",") for i, piece in enumerate(pieces)]
    return ["".join(parts) for parts in itertools.product(*choices)]


def _cells(line: str) -> list[str]:
    return [cell.strip() for cell in line.strip().strip("|").split("|")]


def documented(text: str) -> dict[str, dict[str, dict[str, str]]]:
    """Path -> role (``data_vars``, ``coords``) -> name -> units, from the document's tables.

    Raises
    ------
    ValueError
        If a section lists a name twice or two sections have the same path.
    """
    files: dict[str, dict[str, dict[str, str]]] = {}
    path = role = None
    for line in text.splitlines():
        if line.startswith("#"):
            # a heading names the file(s) its section documents: several paths share it
            # (the paper's file and its twin in a model variant's tree)
            paths = re.findall(r"`([^`]+\.nc)`", line)
            path, role = (paths[0] if paths else None), None
            if path is not None:
                section: dict[str, dict[str, str]] = {"data_vars": {}, "coords": {}}
                for name in paths:
                    if name in files:
                        raise ValueError(f"two sections for {name}")
                    files[name] = section
            continue
        if not line.startswith("|"):
            role = None
            continue
        cells = _cells(line)
        if cells[0] in ROLES and path is not None:
            role, units_column = ROLES[cells[0]], cells.index("units")
            continue
        if role is None or set(cells[0]) <= {"-"}:
            continue
        for name in (n for pattern in re.findall(r"`([^`]+)`", cells[0]) for n in expand(pattern)):
            listed = files[path][role]
            if name in listed:
                raise ValueError(f"{path}: {name} listed twice")
            listed[name] = cells[units_column]
    return files


def doc_differences(text: str) -> list[str]:
    """What the document says otherwise than the catalogue (empty when they agree)."""
    files = documented(text)
    problems = [f"{path}: a section for a file the catalogue does not have"
                for path in sorted(set(files) - {entry.path for entry in OUTPUT_FILES.values()})]
    for kind, entry in OUTPUT_FILES.items():
        if entry.path not in files:
            problems.append(f"{entry.path} ({kind}): no section")
            continue
        for role in ("data_vars", "coords"):
            listed = files[entry.path][role]
            catalogued = {name: v.units for name, v in getattr(entry, role).items()}
            for name in sorted(set(catalogued) - set(listed)):
                problems.append(f"{entry.path} ({kind}): {role} {name} is not listed")
            for name in sorted(set(listed) - set(catalogued)):
                problems.append(f"{entry.path} ({kind}): {role} {name} is listed but not written")
            for name in sorted(set(listed) & set(catalogued)):
                if listed[name] != catalogued[name]:
                    problems.append(f"{entry.path} ({kind}): {name} in {listed[name]!r}, "
                                    f"written in {catalogued[name]!r}")
    return problems


def test_the_document_lists_exactly_the_catalogued_variables_with_their_units():
    problems = doc_differences(DOC.read_text())
    assert not problems, "\n".join(problems)


def test_the_check_sees_a_dropped_variable_a_wrong_unit_and_an_unknown_file():
    text = DOC.read_text()
    dropped = "".join(line for line in text.splitlines(keepends=True)
                      if not line.startswith("| `truncated_radius` |"))
    assert len(dropped) < len(text)
    # the asperity section documents the paper's file and its twin in the variants' tree
    assert doc_differences(dropped) == [
        "results/asperities/{surface}/seed{seed}.nc (asperities): data_vars truncated_radius "
        "is not listed",
        "results/variants/{variant}/asperities/{surface}/seed{seed}.nc (variant_asperities): "
        "data_vars truncated_radius is not listed"]
    wrong = text.replace("| `mesh_frequency` | () | Hz | f_m = z_p n / 60 |",
                         "| `mesh_frequency` | () | s-1 | f_m = z_p n / 60 |")
    assert doc_differences(wrong) == [
        "results/dynamics/{surface}/seed{seed}/{operating_point}.nc (dynamics): mesh_frequency "
        "in 's-1', written in 'Hz'"]
    extra = text + "\n## `results/extra.nc`\n\n| variable | units |\n|---|---|\n| `z` | m |\n"
    assert doc_differences(extra) == [
        "results/extra.nc: a section for a file the catalogue does not have"]


def test_patterns_and_tables_are_read_as_documented():
    assert expand("compliance_{bending,shear}_{driving,driven}") == [
        "compliance_bending_driving", "compliance_bending_driven",
        "compliance_shear_driving", "compliance_shear_driven"]
    assert expand("rms{,_seeds,_sd}") == ["rms", "rms_seeds", "rms_sd"]
    assert expand("height") == ["height"]
    text = ("## `results/a/{surface}.nc` (rule `a`)\n\n"
            "| variable | dims | units | meaning |\n|---|---|---|---|\n"
            "| `p`, `q_{x,y}` | (x) | N m-1 | `p` is not `r` |\n\nprose\n\n"
            "| coordinate | dims | units | meaning |\n|---|---|---|---|\n| `x` | (x) | m | x |\n"
            "\n| file | content |\n|---|---|\n| `other.png` | not a variable |\n")
    assert documented(text) == {"results/a/{surface}.nc": {
        "data_vars": {"p": "N m-1", "q_x": "N m-1", "q_y": "N m-1"}, "coords": {"x": "m"}}}


def test_a_name_keeps_its_meaning_within_a_file_and_shared_quantities_agree():
    # one Variable for a quantity several files share: the same units and long name
    assert variable("contact", "approach") is variable("contact_bem", "approach")
    assert variable("mesh", "cycle_position") is variable("quasi_static", "cycle_position")
    # a name that means something else in another file has its own entry
    assert variable("surface", "height").long_name == "height above the mean plane"
    assert variable("asperities", "height").long_name == "peak height A_i above the mean plane"
    assert variable("fig21", "max_mesh_stiffness_G_D_sd").long_name == (
        "standard deviation over seeds of max mesh stiffness at the base operating point")
    for entry in OUTPUT_FILES.values():
        assert not set(entry.data_vars) & set(entry.coords), entry.path
        for v in (*entry.data_vars.values(), *entry.coords.values()):
            assert v.units and v.long_name and v.description, (entry.path, v)


def test_describe_writes_the_catalogue_attributes_and_refuses_other_variables():
    plain = xr.Dataset({"height": (("y", "x"), [[0.0]])}, coords={"x": [0.0], "y": [0.0]})
    described = describe(plain, "surface")
    assert described["height"].attrs == {"units": "m", "long_name": "height above the mean plane"}
    assert described["x"].attrs == {"units": "m", "long_name": "position along x"}
    assert plain["height"].attrs == {}  # the input is left as it was
    with pytest.raises(KeyError, match="lean"):
        describe(plain.assign(lean=("x", [1.0])), "surface")
    with pytest.raises(KeyError, match="height"):
        describe(plain.drop_vars("height"), "surface")
    base = variable("asperities", "base_diameter")
    assert list(base.attrs()) == ["units", "long_name", "valid_nan", "comment"]
    assert isinstance(base, Variable)
