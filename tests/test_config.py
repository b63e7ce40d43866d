"""Tests of roughgear.config: schema validation with one-line messages, defaults, slices,
and the studies the workflow refuses before any job (the Snakefile's checks, in process)."""

import copy
import functools
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import yaml

from roughgear.config import (
    load_config,
    merge_overrides,
    read_config_file,
    surface_parameters,
    surface_seeds,
    validate_config,
    workflow_config,
    workflow_study,
)
from roughgear.errors import ConfigError, DataError

ROOT = Path(__file__).resolve().parents[1]
GOOD = {"surfaces": {"g": {"fractal_dimension": 2.5, "fractal_roughness": 1.0e-9}}}


def with_change(path, value):
    config = copy.deepcopy(GOOD)
    node = config
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = value
    return config


# (config, text that the message must contain)
INVALID = [
    (with_change(["surfaces", "g", "fractal_dimension"], 3.5), "config.surfaces.g.fractal_dimension = 3.5"),
    (with_change(["surfaces", "g", "fractal_dimension"], 2.0), "must be > 2"),
    (with_change(["surfaces", "g", "fractal_roughness"], -1e-9), "config.surfaces.g.fractal_roughness = -1e-09"),
    (with_change(["surfaces", "g", "fractal_roughness"], float("nan")), "must be a finite number"),
    (with_change(["surfaces", "g", "fractal_roughness"], "rough"), "must be of type number"),
    (with_change(["surfaces", "g", "grid_points"], 0), "config.surfaces.g.grid_points = 0: must be >= 16"),
    (with_change(["surface_defaults", "grid_points"], 100000), "must be <= 4096"),
    (with_change(["surface_defaults", "grid_points"], 64.5), "must be of type integer"),
    (with_change(["surface_defaults", "realisations"], 0), "config.surface_defaults.realisations = 0"),
    (with_change(["surface_defaults", "gamma"], 1.0), "config.surface_defaults.gamma = 1.0: must be > 1"),
    (with_change(["surface_defaults", "cutoff_length"], 1.0), "must be smaller than sample_length"),
    (with_change(["surface_defaults", "sample_length"], float("inf")), "must be a finite number"),
    (with_change(["surfaces", "g", "Ra_measured"], 0.0), "config.surfaces.g.Ra_measured = 0.0"),
    (with_change(["surfaces", "g", "colour"], "red"), "unknown key 'colour'"),
    (with_change(["surfacs"], {}), "unknown key 'surfacs'"),
    (with_change(["asperities", "eq5_factor"], 3), "must be one of [1, 2]"),
    (with_change(["asperities", "catalogue_levels"], [0.5, 1.5]), "config.asperities.catalogue_levels[1] = 1.5"),
    (with_change(["base_seed"], -3), "config.base_seed = -3: must be >= 0"),
    (with_change(["validation", "table2_realisations"], 1), "must be >= 2"),
    ({"surfaces": {}}, "config.surfaces = {}: must have at least 1"),
    ({"surfaces": {"1st": {"fractal_dimension": 2.5, "fractal_roughness": 1e-9}}}, "config.surfaces.1st: the name '1st'"),
    ({"surfaces": {"g": {"fractal_dimension": 2.5}}}, "config.surfaces.g.fractal_roughness: required key is missing"),
    ({}, "config.surfaces: required key is missing"),
    (with_change(["surfaces", "g", "fractal_dimension"], True), "true/false is not a number"),
    (with_change(["contact", "material"], "unobtainium"), "config.contact.material = 'unobtainium': no such material"),
    (with_change(["contact", "levels"], 50), "config.contact.levels = 50: must be >= 200"),
    (with_change(["contact", "plastic_stiffness"], "soft"), "must be one of ['derivative', 'zero']"),
    (with_change(["contact", "traditional", "form"], "T3"), "config.contact.traditional.form = 'T3'"),
    (with_change(["materials", "steel"], {"youngs_modulus": 2e11, "poisson_ratio": 0.7, "hardness": 1e9}),
     "config.materials.steel.poisson_ratio = 0.7: must be < 0.5"),
    (with_change(["materials", "steel"], {"youngs_modulus": 2e11, "poisson_ratio": 0.3}),
     "config.materials.steel.hardness: required key is missing"),
    (with_change(["specimens", "pressure_range"], [1e7, 1e4]), "must be [low, high] with low < high"),
    (with_change(["operating_points"], {}), "config.operating_points = {}: must have at least 1"),
    (with_change(["operating_points", "op9"], {"torque": -5.0, "speed_rpm": 1000.0}), "config.operating_points.op9.torque = -5.0: must be > 0"),
    (with_change(["operating_points", "op9"], {"torque": 5.0}), "config.operating_points.op9.speed_rpm: required key is missing"),
    (with_change(["dynamics", "figure_operating_point"], "op99"), "config.dynamics.figure_operating_point = 'op99': no such operating point"),
    (with_change(["dynamics", "coupling"], "loose"), "config.dynamics.coupling = 'loose': must be one of"),
    (with_change(["gear", "teeth_driving"], 8), "config.gear: infeasible gear pair"),
    (with_change(["gear", "bore_radius_driving"], 0.1), "config.gear.bore_radius_driving = 0.1: must be below the root radius"),
    (with_change(["mesh", "max_force"], 100.0), "config.mesh.max_force = 100.0: must exceed the largest static mesh force"),
    (with_change(["mesh", "lambda_c"], {"model": "paper", "alpha_driving": 1.0, "alpha_driven": 1.0}), "config.mesh.lambda_c: 1/alpha_driving + 1/alpha_driven = 2: must be < 2"),
    (with_change(["gear", "material"], "cast_iron"), "config.gear.material = 'cast_iron': must be the tooth-surface material"),
    (with_change(["specimens", "cases"], {"g": {"fractal_dimension_profile": 1.4, "fractal_roughness_profile": 1e-10}}),
     "config.specimens.cases.g: the name is also a surface"),
    (with_change(["specimens", "cases"], {"s": {"fractal_dimension_profile": 2.4, "fractal_roughness_profile": 1e-10}}),
     "config.specimens.cases.s.fractal_dimension_profile = 2.4: must be < 2"),
]


@pytest.mark.parametrize("config, expected", INVALID, ids=[text[:40] for _, text in INVALID])
def test_invalid_config_is_rejected_with_one_line_naming_key_and_value(config, expected):
    with pytest.raises(ConfigError) as info:
        validate_config(config)
    message = str(info.value)
    assert expected in message
    assert "\n" not in message
    assert message.startswith("config")


def test_exponent_without_decimal_point_is_read_as_a_number():
    # YAML 1.1 reads 1e-9 as a string
    config = yaml.safe_load("surfaces: {g: {fractal_dimension: 2.5, fractal_roughness: 1e-9}}")
    assert isinstance(config["surfaces"]["g"]["fractal_roughness"], str)
    assert validate_config(config)["surfaces"]["g"]["fractal_roughness"] == 1e-9


def test_defaults_are_filled_and_overrides_win():
    config = validate_config(with_change(["surfaces", "g", "grid_points"], 128))
    params = surface_parameters(config, "g")
    assert params["grid_points"] == 128
    assert params["sample_length"] == 6.4e-4
    assert config["asperities"]["eq5_factor"] == 1
    assert surface_seeds(config, "g") == [0, 1, 2]


def test_the_shipped_configs_are_valid_and_hold_paper_table2():
    full = load_config(ROOT / "config" / "config.yaml")
    assert surface_parameters(full, "grade6")["fractal_dimension"] == 2.5068
    assert surface_parameters(full, "grade7")["fractal_roughness"] == 2.9945e-10
    assert surface_parameters(full, "grade5")["Ra_measured"] == pytest.approx(0.3164e-6)
    load_config(ROOT / "config" / "test" / "config.yaml")


def test_merge_overrides_is_recursive():
    merged = merge_overrides({"a": {"b": 1, "c": 2}, "d": 3}, {"a": {"c": 5}})
    assert merged == {"a": {"b": 1, "c": 5}, "d": 3}


def test_missing_or_malformed_config_file(tmp_path):
    with pytest.raises(ConfigError, match="does not exist"):
        load_config(tmp_path / "none.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("surfaces: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(bad)


def test_unknown_key_beside_valid_ones_is_named_and_the_allowed_keys_listed():
    """The if/then/else of a surface (W-M or measured) must not blame a valid key."""
    config = copy.deepcopy(GOOD)
    config["surfaces"]["g"]["Ra_measured"] = 4e-7
    config["surfaces"]["g"]["bogus"] = 1
    with pytest.raises(ConfigError) as info:
        validate_config(config)
    message = str(info.value)
    assert message.startswith("config.surfaces.g.bogus: unknown key 'bogus'; allowed keys here: ")
    assert "Ra_measured" in message and "fractal_dimension" in message
    measured = copy.deepcopy(GOOD)
    measured["surfaces"]["m"] = {"topography": {"file": "x.x3p"}, "fractal_dimension": 2.5}
    with pytest.raises(ConfigError, match=r"^config\.surfaces\.m\.fractal_dimension: unknown key 'fractal_dimension'; "
                                          r"allowed keys here: Ra_measured, accuracy_grade, deviation_fraction, gamma, grid_points, "
                                          r"topography$"):
        validate_config(measured)


def test_figure_level_must_be_a_catalogue_level():
    config = copy.deepcopy(GOOD)
    config["asperities"] = {"catalogue_levels": [0.9, 0.5], "figure_level_fraction": 0.6}
    with pytest.raises(ConfigError, match=r"^config\.asperities\.figure_level_fraction = 0\.6: must be one of "
                                          r"config\.asperities\.catalogue_levels = \[0\.9, 0\.5\]$"):
        validate_config(config)
    config["asperities"]["figure_level_fraction"] = 0.5
    assert validate_config(config)["dynamics"]["figure_mesh_periods"] == 5


def test_booleans_given_as_text_are_converted_where_the_schema_wants_one():
    """`snakemake --config 'bem={"enabled": true}'` hands the value over as the text 'true'."""
    config = copy.deepcopy(GOOD)
    config["bem"] = {"enabled": "false", "plasticity": "True"}
    checked = validate_config(config)
    assert checked["bem"]["enabled"] is False and checked["bem"]["plasticity"] is True
    config["bem"] = {"enabled": "yes"}
    with pytest.raises(ConfigError, match=r"config\.bem\.enabled = 'yes': must be one of"):
        validate_config(config)


# --------------------------------------------------------------------------------------
# Studies the workflow refuses before any job, checked in process
# --------------------------------------------------------------------------------------
#
# Each case is a study (config/test with one mistake, and the data files it names) and the
# one line the Snakefile must exit with. `snakefile_refusal` makes the calls the top of
# workflow/rules/common.smk makes; three of the cases (END_TO_END in
# tests/workflow/test_workflow.py) also run through `snakemake` itself, which checks the
# rest: the exit status, the line on stderr and that no job wrote results/.

TEST_CONFIG = ROOT / "config" / "test" / "config.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def snakefile_refusal(study: dict, workdir: Path) -> str:
    """The line ``snakemake --configfile study.yaml`` run in ``workdir`` exits with.

    Writes ``study`` to ``workdir/study.yaml`` and reads it back with Snakemake's own
    config-file reader (what ``--configfile`` hands the Snakefile), then validates it as
    ``workflow/rules/common.smk`` does: a config file given replaces config/config.yaml,
    so the study is the whole config; then the schema and cross-key checks, then the
    measured stiffness files of the specimens and the measured vibration files, then each
    model's config (the study with the model's overlay, :func:`workflow_study`). Data
    files are found relative to the working directory, as in the workflow, so the caller
    must ``chdir`` to ``workdir``. Fails the test if the study is accepted.
    """
    from snakemake.common.configfile import load_configfile

    path = workdir / "study.yaml"
    path.write_text(yaml.safe_dump(study))
    raw_config = dict(load_configfile(str(path)))
    try:
        workflow_study(raw_config, configfile_given=True, default_configfile=ROOT / "config/config.yaml",
                        schema_path=SCHEMA)
    except ConfigError as error:
        return f"roughgear config error: {error}"
    except DataError as error:
        return f"roughgear data error: {error}"
    pytest.fail("the study was accepted")


@dataclass(frozen=True)
class Refusal:
    """A study the workflow must refuse, and what its one line must say."""

    id: str
    build: Callable[[Path], dict]  # writes the data files into the folder, returns the study
    starts_with: str
    contains: str = ""

    def matches(self, line: str) -> bool:
        return line.startswith(self.starts_with) and self.contains in line


@functools.cache
def _validated_test_config() -> dict:
    return load_config(TEST_CONFIG)


def _test_defaults() -> dict:
    """config/test validated, defaults filled (a copy: the cases edit it)."""
    return copy.deepcopy(_validated_test_config())


def _override(path: list, value) -> Callable[[Path], dict]:
    """config/test with the key at ``path`` set to ``value``; a section the test profile
    leaves at its defaults is first filled with them."""

    def build(workdir: Path) -> dict:
        study = yaml.safe_load(TEST_CONFIG.read_text())
        defaults = _test_defaults()
        node = study
        for depth, part in enumerate(path[:-1]):
            if part not in node:
                source = defaults
                for section in path[: depth + 1]:
                    source = source[section]
                node[part] = dict(source)
            node = node[part]
        node[path[-1]] = value
        return study

    return build


def _with_model_maps(study: dict) -> dict:
    """``study`` with the maps of config/test's model ``complete`` switched on."""
    study["models"]["complete"]["maps"] = {"enabled": True}
    return study


def _bad_key(key: str, path: list, value) -> Refusal:
    return Refusal(f"{key}={value!r}", _override(path, value), "roughgear config error: config." + key)


def _measured_stiffness(content: str) -> Callable[[Path], dict]:
    def build(workdir: Path) -> dict:
        (workdir / "measured.csv").write_text(content)
        study = yaml.safe_load(TEST_CONFIG.read_text())
        study["specimens"]["cases"] = {"grinding": {"fractal_dimension_profile": 1.4058,
                                                    "fractal_roughness_profile": 2.2826e-10,
                                                    "measured_stiffness": "measured.csv"}}
        return study

    return build


def _topography(content: bytes | None) -> Callable[[Path], dict]:
    def build(workdir: Path) -> dict:
        if content is not None:
            (workdir / "data").mkdir()
            (workdir / "data" / "scan.x3p").write_bytes(content)
        study = yaml.safe_load(TEST_CONFIG.read_text())
        study["surfaces"]["scan"] = {"topography": {"file": "data/scan.x3p"}, "grid_points": 128}
        return study

    return build


def _vibration_record(header: str, corrupt: str | None) -> Callable[[Path], dict]:
    """A valid record at 2000 rpm (op1 of config/test), cosines at k f_m over 20 whole
    periods, with sample 11 corrupted: a NaN acceleration or a repeated time."""

    def build(workdir: Path) -> dict:
        from roughgear.gear.geometry import mesh_frequency

        f_m = float(mesh_frequency(_validated_test_config()["gear"]["teeth_driving"], 2000.0))
        time = np.arange(20 * 60) / (60 * f_m)
        theta = 2 * np.pi * f_m * time
        signal = 1.5 + sum(a * np.cos(k * theta + 0.5 * k) for k, a in enumerate([40.0, 25.0, 10.0, 5.0, 2.0], 1))
        if corrupt == "nan":
            signal[10] = np.nan
        elif corrupt == "time":
            time[10] = time[9]
        lines = [header] + [f"{t!r},{a!r}" for t, a in zip(time.tolist(), signal.tolist())]
        (workdir / "measured_vibration.csv").write_text("\n".join(lines) + "\n")
        study = yaml.safe_load(TEST_CONFIG.read_text())
        study.setdefault("validation", {})["measured_vibration"] = {"op1": "measured_vibration.csv"}
        return study

    return build


def _vibration_at_unknown_point(workdir: Path) -> dict:
    study = yaml.safe_load(TEST_CONFIG.read_text())
    study.setdefault("validation", {})["measured_vibration"] = {"op42": "measured_vibration.csv"}
    return study


REFUSALS = [
    # schema: ranges, types, unknown keys, enumerations, sizes
    _bad_key("surfaces.grade5.fractal_dimension", ["surfaces", "grade5", "fractal_dimension"], 3.2),
    _bad_key("surfaces.grade6.fractal_roughness", ["surfaces", "grade6", "fractal_roughness"], -1.0e-9),
    _bad_key("surface_defaults.grid_points", ["surface_defaults", "grid_points"], 5),
    _bad_key("surface_defaults.sample_lenght", ["surface_defaults", "sample_lenght"], 1.0e-3),
    _bad_key("surfaces.grade7.Ra_measured", ["surfaces", "grade7", "Ra_measured"], float("nan")),
    _bad_key("contact.levels", ["contact", "levels"], 10),
    _bad_key("operating_points.op1.speed_rpm", ["operating_points", "op1", "speed_rpm"], -100.0),
    _bad_key("materials.gear_steel.poisson_ratio", ["materials", "gear_steel", "poisson_ratio"], 0.9),
    _bad_key("surfaces.grade5.fractal_dimension", ["surfaces", "grade5", "fractal_dimension"], 1.5),
    _bad_key("surfaces.grade5.fractal_dimension", ["surfaces", "grade5", "fractal_dimension"], "two and a half"),
    _bad_key("surfaces.grade6.fractal_roughness", ["surfaces", "grade6", "fractal_roughness"], 0.0),
    _bad_key("surfaces.grade6.grid_points", ["surfaces", "grade6", "grid_points"], 0),
    _bad_key("surface_defaults.grid_points", ["surface_defaults", "grid_points"], 100000),
    _bad_key("surface_defaults.sample_length", ["surface_defaults", "sample_length"], -1.0e-3),
    _bad_key("surface_defaults.ridges", ["surface_defaults", "ridges"], 0),
    _bad_key("surface_defaults.gamma", ["surface_defaults", "gamma"], 1.0),
    _bad_key("surface_defaults.realisations", ["surface_defaults", "realisations"], 2.5),
    _bad_key("base_seed", ["base_seed"], -1),
    _bad_key("asperities.eq5_factor", ["asperities", "eq5_factor"], 3),
    _bad_key("contact.plastic_stiffness", ["contact", "plastic_stiffness"], "soft"),
    _bad_key("specimens.nominal_area", ["specimens", "nominal_area"], 0.0),
    _bad_key("mesh.slices", ["mesh", "slices"], 0),
    _bad_key("operating_points", ["operating_points"], {}),
    _bad_key("dynamics.mesh_damping_ratio", ["dynamics", "mesh_damping_ratio"], 2.0),
    _bad_key("maps.fractal_dimension[0]", ["maps", "fractal_dimension"], [3.5, 2.5]),
    # cross-key: what the schema cannot say (roughgear.config._check_cross_keys)
    _bad_key("gear", ["gear", "teeth_driving"], 7),
    _bad_key("maps.base.torque", ["maps", "base", "torque"], 333.0),
    _bad_key("surface_defaults.cutoff_length", ["surface_defaults", "cutoff_length"], 1.0),
    _bad_key("contact.material", ["contact", "material"], "unobtainium"),
    _bad_key("mesh.max_force", ["mesh", "max_force"], 10.0),
    Refusal("validation.measured_vibration: unknown operating point", _vibration_at_unknown_point,
            "roughgear config error: config.validation.measured_vibration.op42: no such operating point"),
    # data files named in the config
    Refusal("measured_stiffness: NaN in a data row",
            _measured_stiffness("load_N,stiffness_N_per_m\n100,2e8\n200,nan\n"),
            "roughgear data error: measured.csv", "data row 2, column stiffness_N_per_m"),
    Refusal("measured_stiffness: wrong column names", _measured_stiffness("load,stiffness\n100,2e8\n"),
            "roughgear data error: measured.csv", "missing column(s)"),
    Refusal("measured_stiffness: no data rows", _measured_stiffness("load_N,stiffness_N_per_m\n"),
            "roughgear data error: measured.csv", "no data rows"),
    Refusal("topography: not an x3p file", _topography(b"PK\x03\x04 not a zip at all"),
            "roughgear data error: topography file 'data/scan.x3p'", "cannot be read as a topography"),
    Refusal("topography: no such file", _topography(None),
            "roughgear data error: topography file 'data/scan.x3p'", "no such file"),
    Refusal("measured_vibration: NaN acceleration", _vibration_record("time_s,acceleration_m_s2", "nan"),
            "roughgear data error: measured_vibration.csv", "data row 11, column acceleration_m_s2"),
    Refusal("measured_vibration: time not increasing", _vibration_record("time_s,acceleration_m_s2", "time"),
            "roughgear data error: measured_vibration.csv", "data row 11, column time_s"),
    Refusal("measured_vibration: wrong column names", _vibration_record("time,acceleration", None),
            "roughgear data error: measured_vibration.csv", "missing column(s)"),
]


def _renamed_surface(name: str) -> Callable[[Path], dict]:
    def build(workdir: Path) -> dict:
        study = yaml.safe_load(TEST_CONFIG.read_text())
        study["surfaces"][name] = study["surfaces"].pop("grade6")
        return study

    return build


REFUSALS += [
    # names: matched whole and limited in length (a name becomes a directory of results/)
    Refusal("surface name ending in a newline", _renamed_surface("grade6\n"),
            "roughgear config error: config.surfaces.'grade6\\n': the name 'grade6\\n'"),
    Refusal("surface name of 301 characters", _renamed_surface("g" * 301),
            "roughgear config error: config.surfaces.", "(301 characters) must match"),
    Refusal("surface name of 65 characters", _renamed_surface("g" * 65),
            "roughgear config error: config.surfaces.", "(65 characters) must match"),
    Refusal("operating point name starting with a digit", lambda workdir: {
        **yaml.safe_load(TEST_CONFIG.read_text()),
        "operating_points": {"1st": {"torque": 100.0, "speed_rpm": 1000.0}}},
        "roughgear config error: config.operating_points.1st: the name '1st'"),
    # a wildcard value Snakemake would take for a rule feeding itself (PeriodicWildcardError)
    Refusal("surface name ending in 20 repeats", _renamed_surface("grade" + "ab" * 20),
            "roughgear config error: config.surfaces.grade" + "ab" * 20, "repeated 20 times or more"),
]


def _name_patterns() -> list[tuple[str, str]]:
    """(where, pattern) of every name rule of the schema: the run and each propertyNames."""
    schema = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
    found = [("run", schema["properties"]["run"]["pattern"])]

    def walk(node, where):
        if isinstance(node, dict):
            names = node.get("propertyNames")
            if isinstance(names, dict) and "pattern" in names:
                found.append((where, names["pattern"]))
            for key, value in node.items():
                walk(value, f"{where}.{key}")
        elif isinstance(node, list):
            for value in node:
                walk(value, where)

    walk(schema, "")
    return found


def test_every_name_rule_refuses_exactly_what_snakemake_calls_periodic():
    import re

    from hypothesis import given, settings
    from hypothesis import strategies as st
    from snakemake.io import PeriodicityDetector

    detector = PeriodicityDetector()
    patterns = _name_patterns()
    assert len(patterns) == 8, patterns
    letters = st.text("aZ_1", min_size=1, max_size=3)

    @settings(max_examples=300, deadline=None, derandomize=True)
    @given(head=st.text("gq", min_size=1, max_size=6), unit=letters, repeats=st.integers(1, 30))
    def check(head, unit, repeats):
        name = head + unit * repeats
        for where, pattern in patterns:
            plain = re.sub(r"^\^\(\?!\.\*\(\.\+\)\\1\{19,\}\$\)", "^", pattern)
            assert plain != pattern, (where, pattern)
            expected = bool(re.search(plain, name)) and detector.is_periodic(name) is None
            assert bool(re.search(pattern, name)) == expected, (where, name)

    check()

REFUSALS += [
    # what a dynamics run refuses, refused before any job (limits of roughgear/dynamics/limits.py)
    _bad_key("dynamics.stability_factor", ["dynamics", "stability_factor"], 0.45),
    Refusal("dynamics.harmonics=25 (Nyquist at 2000 rpm)", _override(["dynamics", "harmonics"], 25),
            "roughgear config error: config.dynamics.harmonics = 25: harmonic 25 of the mesh frequency 1166.67 Hz "
            "at config.operating_points.op1.speed_rpm = 2000"),
    Refusal("operating point at 9000 rpm (Nyquist of the 5th harmonic)",
            _override(["operating_points", "op1", "speed_rpm"], 9000.0),
            "roughgear config error: config.dynamics.harmonics = 5:", "speed_rpm = 9000 reaches the Nyquist"),
    Refusal("operating point at 0.5 rpm (output samples)", _override(["operating_points", "op1", "speed_rpm"], 0.5),
            "roughgear config error: config.operating_points.op1.speed_rpm = 0.5:", "31200000 samples"),
    Refusal("maps speed grid at 9000 rpm", _override(["maps", "speed_rpm"], [1000.0, 1500.0, 9000.0]),
            "roughgear config error: config.dynamics.harmonics = 5:", "config.maps.speed_rpm[2] = 9000"),
    Refusal("sensitivity speed bound at 9000 rpm", _override(["sensitivity", "bounds", "speed_rpm"], [1000.0, 9000.0]),
            "roughgear config error: config.dynamics.harmonics = 5:", "config.sensitivity.bounds.speed_rpm[1] = 9000"),
    # the paper's record at 10 rpm fits; the hunting record of config/test's model
    # `complete` (dynamics.record = hunting) does not, and is refused naming the model
    Refusal("the hunting records of a model at 10 rpm", lambda workdir: {
        **_override(["operating_points", "op1", "speed_rpm"], 10.0)(workdir), "deviations": {"hunting_periods": 3}},
        "roughgear config error: config.models.complete (the study with its overlay): "
        "config.operating_points.op1.speed_rpm = 10:", "config.dynamics.record = 'hunting' records"),
    Refusal("the maps' hunting records of a model at 10 rpm", lambda workdir: _with_model_maps({
        **_override(["maps", "speed_rpm"], [10.0, 1000.0, 1500.0])(workdir), "deviations": {"hunting_periods": 3}}),
        "roughgear config error: config.models.complete (the study with its overlay): "
        "config.maps.speed_rpm[0] = 10:", "config.dynamics.record = 'hunting' records"),
    Refusal("RK4 steps beyond the cap", lambda workdir: {
        **yaml.safe_load(TEST_CONFIG.read_text()),
        "dynamics": {"steps_per_mesh_period": 100000, "max_discard_periods": 30000}},
        "roughgear config error: config.dynamics.steps_per_mesh_period = 100000", "allowed: at most 2000000000"),
    # physical plausibility: the expected rms height against the sample length, one G3 range
    Refusal("D3 = 2.01 with G3 = 1e-12 m (Sq half the patch)", lambda workdir: {
        **yaml.safe_load(TEST_CONFIG.read_text()),
        "surfaces": {**yaml.safe_load(TEST_CONFIG.read_text())["surfaces"],
                     "grade5": {"fractal_dimension": 2.01, "fractal_roughness": 1.0e-12, "accuracy_grade": 5}}},
        "roughgear config error: config.surfaces.grade5: D3 = 2.01 with G3 = 1e-12 m", "49.5 % of the sample length"),
    _bad_key("maps.fractal_roughness[1]", ["maps", "fractal_roughness"], [1.0e-10, 10.0]),
    Refusal("maps grid corner with Sq a third of the patch", _override(["maps", "fractal_roughness"], [1.0e-10, 1.0e-9, 1.0e-4]),
            "roughgear config error: config.maps (grid corner): D3 = 2.4 with G3 = 0.0001 m", "34.5 %"),
    Refusal("sensitivity bounds corner with Sq beyond the patch",
            _override(["sensitivity", "bounds", "fractal_roughness"], [1.0e-10, 1.0e-3]),
            "roughgear config error: config.sensitivity.bounds (corner): D3 = 2.4 with G3 = 0.001 m"),
    Refusal("RK4 steps of a model's hunting records beyond the cap", lambda workdir: {
        **yaml.safe_load(TEST_CONFIG.read_text()), "deviations": {"hunting_periods": 3},
        "dynamics": {"steps_per_mesh_period": 100000, "max_discard_periods": 18000}},
        "roughgear config error: config.models.complete (the study with its overlay): "
        "config.dynamics.steps_per_mesh_period = 100000",
        "(max_discard_periods + the hunting record's 3570 mesh periods)"),
    _bad_key("base_seed", ["base_seed"], 10**40),
    _bad_key("base_seed", ["base_seed"], 1000.5),
    # found by the property test (tests/test_config_property.py): accepted, then a stage failed
    Refusal("a speed of 5e-324 rpm (samples overflow)", _override(["operating_points", "op1", "speed_rpm"], 5e-324),
            "roughgear config error: config.operating_points.op1.speed_rpm = 4.94066e-324:", "samples"),
    Refusal("stability_factor 5e-324 (the step cap)", _override(["dynamics", "stability_factor"], 5e-324),
            "roughgear config error: config.operating_points.op1.speed_rpm = 2000 with config.dynamics.stability_factor",
            "allowed: at most 2000000000 steps"),
    Refusal("stability_factor 1e-4 at 50 rpm (the step cap at a crawl)", lambda workdir: {
        **_override(["operating_points", "op1", "speed_rpm"], 50.0)(workdir), "dynamics": {"stability_factor": 1.0e-4}},
        "roughgear config error: config.operating_points.op1.speed_rpm = 50 with config.dynamics.stability_factor"),
    Refusal("a face width below one module", _override(["gear", "face_width"], 1.0e-3),
            "roughgear config error: config.gear.face_width = 0.001: must be at least one module"),
    _bad_key("mesh.min_force", ["mesh", "min_force"], 5e-324),
    _bad_key("materials.gear_steel.poisson_ratio", ["materials", "gear_steel", "poisson_ratio"], 0.5),
    Refusal("a bore of a thousandth of the root radius", _override(["gear", "bore_radius_driving"], 6.0e-5),
            "roughgear config error: config.gear.bore_radius_driving = 6e-05: must be at least 1/10 of the root radius"),
]


def _special_stiffness_file(kind: str) -> Callable[[Path], dict]:
    """A specimen whose measured-stiffness 'file' is a directory, a FIFO, /dev/zero or a
    regular file above a 1 KiB limit: each refused before a byte is read (a FIFO would block
    the read, /dev/zero never ends)."""
    import os

    def build(workdir: Path) -> dict:
        path = workdir / "measured.csv"
        if kind == "directory":
            path.mkdir()
        elif kind == "fifo":
            os.mkfifo(path)
        elif kind == "large":
            path.write_text("load_N,stiffness_N_per_m\n" + "100,2e8\n" * 300)
        study = yaml.safe_load(TEST_CONFIG.read_text())
        study["specimens"]["cases"] = {"grinding": {"fractal_dimension_profile": 1.4058,
                                                    "fractal_roughness_profile": 2.2826e-10,
                                                    "measured_stiffness": "/dev/zero" if kind == "device" else "measured.csv"}}
        if kind == "large":
            study["data_files"] = {"max_megabytes": 0.001}
        return study

    return build


REFUSALS += [
    # data files: a regular file within the size limit, checked before any read
    Refusal("measured_stiffness: a directory", _special_stiffness_file("directory"),
            "roughgear data error: measured stiffness file 'measured.csv': is a directory; allowed: a regular file"),
    Refusal("measured_stiffness: a FIFO", _special_stiffness_file("fifo"),
            "roughgear data error: measured stiffness file 'measured.csv': is a FIFO"),
    Refusal("measured_stiffness: /dev/zero", _special_stiffness_file("device"),
            "roughgear data error: measured stiffness file '/dev/zero': is a character device"),
    Refusal("measured_stiffness: above data_files.max_megabytes", _special_stiffness_file("large"),
            "roughgear data error: measured stiffness file 'measured.csv':", "allowed: at most 1048 bytes"),
    Refusal("topography: a directory", lambda workdir: (
        (workdir / "data" / "scan.x3p").mkdir(parents=True),
        {**yaml.safe_load(TEST_CONFIG.read_text()),
         "surfaces": {**yaml.safe_load(TEST_CONFIG.read_text())["surfaces"],
                      "scan": {"topography": {"file": "data/scan.x3p"}, "grid_points": 128}}})[1],
        "roughgear data error: topography file 'data/scan.x3p': is a directory"),
    Refusal("measured_vibration: a FIFO", lambda workdir: (
        __import__("os").mkfifo(workdir / "measured_vibration.csv"),
        {**yaml.safe_load(TEST_CONFIG.read_text()), "validation": {"measured_vibration": {"op1": "measured_vibration.csv"}}})[1],
        "roughgear data error: measured vibration file 'measured_vibration.csv': is a FIFO"),
]
REFUSALS_BY_ID = {case.id: case for case in REFUSALS}
assert len(REFUSALS_BY_ID) == len(REFUSALS), "two refusal cases share an id"


@pytest.mark.parametrize("case", REFUSALS, ids=[case.id for case in REFUSALS])
def test_refused_study_stops_with_one_line_before_any_job(tmp_path, monkeypatch, case):
    monkeypatch.chdir(tmp_path)
    line = snakefile_refusal(case.build(tmp_path), tmp_path)
    assert "\n" not in line, line
    assert case.matches(line), line


# Config files whose text the workflow refuses before anything reads their values: keys that
# are not text, a key twice in one mapping, and plain scalars that YAML 1.1 (PyYAML, and
# Snakemake's reader) and YAML 1.2 read differently. Each is appended to config/test's text,
# so the rest of the file is a valid study.
TEXT_REFUSALS = [
    ("duplicate top-level key", "base_seed: 8\n", "key 'base_seed' appears twice in one mapping (first on line"),
    ("duplicate nested key", "mesh:\n  positions: 61\n  positions: 81\n",
     "key 'positions' appears twice in one mapping"),
    ("integer key", "operating_points:\n  5: {torque: 100.0, speed_rpm: 1000.0}\n",
     "key '5' reads as int 5; allowed: text keys (quote it)"),
    ("boolean key on", "operating_points:\n  on: {torque: 100.0, speed_rpm: 1000.0}\n",
     "key 'on' reads as the boolean True in YAML 1.1 and as text in YAML 1.2"),
    ("boolean key no", "operating_points:\n  no: {torque: 100.0, speed_rpm: 1000.0}\n",
     "key 'no' reads as the boolean False in YAML 1.1"),
    ("null key", "operating_points:\n  ~: {torque: 100.0, speed_rpm: 1000.0}\n", "key '~' reads as NoneType None"),
    ("float key", "operating_points:\n  1.5: {torque: 100.0, speed_rpm: 1000.0}\n", "key '1.5' reads as float 1.5"),
    ("octal 010", "dynamics:\n  harmonics: 010\n",
     "'010' reads as the integer 8 in YAML 1.1 and as the integer 10 in YAML 1.2"),
    ("octal 0100", "contact:\n  levels: 0300\n", "'0300' reads as the integer 192 in YAML 1.1 and as the integer 300"),
    ("sexagesimal 1:30", "mesh:\n  positions: 1:30\n", "'1:30' reads as the integer 90 in YAML 1.1 and as text"),
    ("sexagesimal float", "operating_points:\n  op1: {torque: 1:30.5, speed_rpm: 1000.0}\n",
     "'1:30.5' reads as the number 90.5"),
    ("digit groups 1_000", "contact:\n  levels: 1_000\n", "'1_000' reads as the integer 1000"),
    ("digit groups in a float", "operating_points:\n  op1: {torque: 1_000.5, speed_rpm: 1000.0}\n",
     "'1_000.5' reads as the number 1000.5"),
    ("binary 0b101", "contact:\n  levels: 0b11111111\n", "'0b11111111' reads as the integer 255"),
    ("boolean yes", "bem:\n  enabled: yes\n", "'yes' reads as the boolean True in YAML 1.1 and as text"),
    ("boolean Off", "models:\n  paper: {}\n  complete:\n    deviations: {enabled: Off}\n",
     "'Off' reads as the boolean False"),
]


@pytest.mark.parametrize("appended, expected", [case[1:] for case in TEXT_REFUSALS],
                         ids=[case[0] for case in TEXT_REFUSALS])
def test_config_text_snakemake_reads_one_way_and_yaml_1_2_another_is_refused(tmp_path, appended, expected):
    from snakemake.common.configfile import load_configfile

    path = tmp_path / "study.yaml"
    text = TEST_CONFIG.read_text()
    for section in ("mesh", "contact", "bem", "models", "operating_points", "dynamics"):
        # the appended section replaces config/test's own (so a key is duplicated only on purpose)
        text = _without_section(text, section) if appended.startswith(f"{section}:") else text
    path.write_text(text + appended)
    try:
        config = dict(load_configfile(str(path)))  # what --configfile hands the Snakefile
    except Exception as error:  # noqa: BLE001 (Snakemake's reader refusing it first is fine too)
        pytest.fail(f"Snakemake's reader raised {error!r}; roughgear never saw the file")
    with pytest.raises(ConfigError) as refused:
        workflow_config(config, configfile_given=True, default_configfile=ROOT / "config/config.yaml",
                        schema_path=SCHEMA, configfiles=[path])
    message = str(refused.value)
    assert "\n" not in message and message.startswith(f"config file {str(path)!r}, line "), message
    assert expected in message, message


def _alias_bomb(levels: int) -> str:
    """A list of nested lists whose aliases expand to 9^levels scalars (a "billion laughs")."""
    rows = ["[&l0 [1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    rows += [f"&l{i} [{', '.join([f'*l{i - 1}'] * 9)}]" for i in range(1, levels)]
    return ", ".join(rows) + "]"


@pytest.mark.parametrize("where", ["an unknown key", "inside an allowed key"])
def test_a_yaml_alias_bomb_is_refused_before_anything_walks_it(tmp_path, where):
    from snakemake.common.configfile import load_configfile

    bomb = _alias_bomb(9)  # 9^9 = 387 million values from about 500 bytes
    assert len(bomb) < 600
    path = tmp_path / "study.yaml"
    text = TEST_CONFIG.read_text()
    if where == "an unknown key":
        text += f"laughs: {bomb}\n"
    else:
        text = _without_section(text, "sensitivity") + f"sensitivity:\n  bounds:\n    torque: {bomb}\n"
    path.write_text(text)
    config = dict(load_configfile(str(path)))  # Snakemake's reader shares the aliased lists
    with pytest.raises(ConfigError) as refused:
        workflow_config(config, configfile_given=True, default_configfile=ROOT / "config/config.yaml",
                        schema_path=SCHEMA, configfiles=[path])
    message = str(refused.value)
    assert "\n" not in message and len(message) < 300, message
    assert "its aliases expand to" in message and "allowed: at most 100000" in message, message
    # a file with a few aliases of its own is read as written
    path.write_text(TEST_CONFIG.read_text() + "x: &x [1, 2]\ny: *x\n")
    assert read_config_file(path)["y"] == [1, 2]


def _without_section(text: str, section: str) -> str:
    """``text`` without the top-level block ``section:`` (up to the next top-level key)."""
    lines, out, skipping = text.splitlines(keepends=True), [], False
    for line in lines:
        if line[:1].strip() and not line.startswith("#"):
            skipping = line.startswith(f"{section}:")
        if not skipping:
            out.append(line)
    return "".join(out)


def test_the_shipped_configs_read_the_same_in_snakemake_and_in_roughgear():
    """Every config the project ships passes the text checks and gives Snakemake's values."""
    from snakemake.common.configfile import load_configfile

    for path in [ROOT / "config/config.yaml", TEST_CONFIG]:
        ours, theirs = read_config_file(path), dict(load_configfile(str(path)))
        assert validate_config(ours) == validate_config(theirs)


def test_an_integral_float_where_an_integer_is_meant_is_that_integer():
    """base_seed: 1000.0 (or 1e3, a float in YAML 1.2) is the seed 1000, not a TypeError in
    the first surface job; 1000.5 is refused (REFUSALS)."""
    study = yaml.safe_load(TEST_CONFIG.read_text())
    study["base_seed"], study["contact"]["levels"] = 1000.0, 2.0e2
    config = validate_config(study)
    assert config["base_seed"] == 1000 and type(config["base_seed"]) is int
    assert config["contact"]["levels"] == 200 and type(config["contact"]["levels"]) is int


def test_the_schema_s_stability_limit_is_the_integrator_s():
    from roughgear.config import load_schema
    from roughgear.dynamics import limits

    schema = load_schema(SCHEMA)
    assert schema["properties"]["dynamics"]["properties"]["stability_factor"]["maximum"] == limits.MAX_STABILITY_FACTOR


@pytest.mark.parametrize("path, value", [
    (["maps", "torque"], [[1.0] * 1000] * 1000),  # what an alias bomb in an allowed key expands to
    (["dynamics", "vertical_axis"], "z" * 100000),
    (["surfaces", "grade5", "fractal_dimension"], {f"k{i}": i for i in range(10000)}),
])
def test_a_huge_value_gives_a_short_one_line_message(path, value):
    study = _override(path, value)(Path("."))
    with pytest.raises(ConfigError) as refused:
        validate_config(study)
    message = str(refused.value)
    assert "\n" not in message and len(message) <= 600, (len(message), message[:200])
    assert message.startswith("config." + ".".join(path[:2]))


def test_data_files_are_parsed_once_per_content_not_on_every_call(tmp_path, monkeypatch):
    """The Snakefile's check of a measured-stiffness file parses it on the first call, only
    stats it on the next (a dry run), hashes it after a touch, and parses it again when its
    content changes: a bad new content is still refused before any job."""
    import os

    import roughgear.io as rio

    monkeypatch.chdir(tmp_path)
    parsed = []
    original = rio.read_measured_stiffness
    monkeypatch.setattr(rio, "read_measured_stiffness",
                        lambda path, **kw: (parsed.append(path), original(path, **kw))[1])
    data = tmp_path / "measured.csv"
    data.write_text("load_N,stiffness_N_per_m\n" + "".join(f"{10 * (i + 1)},{2e8 + i}\n" for i in range(12)))
    study = yaml.safe_load(TEST_CONFIG.read_text())
    study["specimens"]["cases"] = {"grinding": {"fractal_dimension_profile": 1.4058,
                                                "fractal_roughness_profile": 2.2826e-10,
                                                "measured_stiffness": "measured.csv"}}

    def call():
        return workflow_config(study, configfile_given=True, default_configfile=ROOT / "config/config.yaml",
                               schema_path=SCHEMA, cache_dir=tmp_path / ".snakemake" / "roughgear")

    call()
    assert len(parsed) == 1 and (tmp_path / ".snakemake" / "roughgear" / "data-checks.json").is_file()
    call()
    assert len(parsed) == 1  # the same file: a stat, no read
    os.utime(data, ns=(1, 1))
    call()
    assert len(parsed) == 1  # touched, same bytes: a checksum, no parse
    data.write_text(data.read_text().replace("2e8", "nan", 1).replace("200000000.0", "nan", 1) + "x,y\n")
    with pytest.raises(DataError, match="measured.csv"):
        call()
    assert len(parsed) == 2
    # without a cache directory (the API) every call parses
    data.write_text("load_N,stiffness_N_per_m\n" + "".join(f"{10 * (i + 1)},{3e8 + i}\n" for i in range(12)))
    for _ in range(2):
        workflow_config(study, configfile_given=True, default_configfile=ROOT / "config/config.yaml",
                        schema_path=SCHEMA)
    assert len(parsed) == 4


def test_a_measured_topography_is_fitted_once_per_content_across_snakefile_parses(tmp_path, monkeypatch):
    """A Snakefile parse validates the config and then reads the fitted parameters of a
    measured surface again for the rules' params; with the cache both come from one fit,
    and a second parse (a new process: the in-process cache cleared) fits nothing."""
    import roughgear.config as rc
    import roughgear.topography as topo
    from roughgear import slices

    from .test_topography import wm_patch, write_asc

    monkeypatch.chdir(tmp_path)
    (tmp_path / "data").mkdir()
    write_asc(tmp_path / "data" / "scan.asc", wm_patch(n=128), 5.0)
    study = yaml.safe_load(TEST_CONFIG.read_text())
    study["surfaces"]["scan"] = {"topography": {"file": "data/scan.asc"}, "grid_points": 128}
    fits = []
    original = topo.measured_topography
    monkeypatch.setattr(topo, "measured_topography", lambda *a, **k: (fits.append(1), original(*a, **k))[1])

    def parse():
        rc._read_measured.cache_clear()  # each Snakemake call is a new interpreter
        config = workflow_config(study, configfile_given=True, default_configfile=ROOT / "config/config.yaml",
                                 schema_path=SCHEMA, cache_dir=tmp_path / ".snakemake" / "roughgear")
        return slices.surface_shape(config, "scan")  # what a rule's params read afterwards

    first = parse()
    assert len(fits) == 1
    assert parse() == first and len(fits) == 1


@pytest.mark.parametrize("content", ['{"files": [1], "results": {}}', '{"results": "ab"}',
                                     '{"files": {"x": 3}, "results": {}}', '{"files": {"x": {"stamp": [1]}}}',
                                     "\udcff not json", "[]"])
def test_a_damaged_data_check_cache_is_ignored_and_rewritten(tmp_path, content):
    from roughgear.io import DataCheckCache

    cache_dir = tmp_path / "cache"
    cache_dir.mkdir()
    (cache_dir / "data-checks.json").write_bytes(content.encode("utf-8", "surrogateescape"))
    data = tmp_path / "d.csv"
    data.write_text("a\n1\n")
    calls = []
    cache = DataCheckCache(cache_dir)
    assert cache.result(data, "check", lambda: calls.append(1) or 7) == 7
    assert DataCheckCache(cache_dir).result(data, "check", lambda: calls.append(1) or 8) == 7
    assert calls == [1]


def test_validation_leaves_the_shared_schema_as_read():
    """validate_config reads the one parsed schema of the process (schema.shared_schema)
    without a copy: filling the defaults of a study, its models and a user's own keys must
    not change it (a changed schema would validate every later config differently)."""
    from roughgear.config.schema import shared_schema
    from roughgear.config.entrance import load_study

    def scribble(value):  # a caller changing every list and mapping of its own config
        if isinstance(value, dict):
            for item in list(value.values()):
                scribble(item)
            value["scribbled"] = True
        elif isinstance(value, list):
            for item in value:
                scribble(item)
            value.append("scribbled")

    before = copy.deepcopy(shared_schema())
    for path in (ROOT / "config" / "config.yaml", ROOT / "config" / "test" / "config.yaml"):
        study = load_study(path)
        for config in (study.config, *study.models.values()):
            scribble(config)
    assert shared_schema() == before


def _schema_keys(node, path=()):
    """Every key the schema allows, as its path (``*`` for a mapping's free keys or a list item)."""
    if not isinstance(node, dict):
        return
    for key, sub in (node.get("properties") or {}).items():
        yield (*path, key)
        yield from _schema_keys(sub, (*path, key))
    for key in ("additionalProperties", "items"):
        if isinstance(node.get(key), dict):
            yield from _schema_keys(node[key], (*path, "*"))
    for key in ("oneOf", "anyOf", "allOf"):
        for sub in node.get(key) or []:
            yield from _schema_keys(sub, path)


def test_every_key_of_the_schema_is_documented_in_the_config_readme():
    """config/README.md is the user's reference of the study file: each key the schema
    allows is in code type in the first cell of a table row of its section's table (alone,
    or as a part of a dotted path such as ``lambda_c.model``, or as the section's own
    dotted path: ``contact.flanks`` in the models' table); a key added to the schema
    without a row there fails."""
    from roughgear.config import load_schema

    documented = {(section, word) for (section, key) in _readme_rows()
                  for word in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", key)}
    keys = list(_schema_keys(load_schema(SCHEMA)))
    assert len(keys) > 200
    missing = [".".join(path) for path in keys
               if ("" if len(path) == 1 else path[0], path[-1]) not in documented]
    assert not missing, f"schema keys without a row in config/README.md: {missing}"


def _readme_rows() -> dict[tuple[str, str], list[tuple[int, str | None]]]:
    """config/README.md's tables: (section, key in code type in a row's first cell) -> (line,
    the row's cell under the header ``default``, None where the table has none). A table's
    sections are the names in code type of the heading above it (their first dotted part;
    none under "Top level"); a dotted key ``contact.flanks`` is also one of section
    ``contact``."""
    rows: dict[tuple[str, str], list[tuple[int, str | None]]] = {}
    column, sections, fenced = None, {""}, False
    lines = (ROOT / "config" / "README.md").read_text(encoding="utf-8").splitlines()
    for number, line in enumerate(lines, start=1):
        if line.startswith("```"):
            fenced = not fenced
        if fenced:
            continue
        if line.startswith("#"):
            sections = {name.split(".")[0] for name in re.findall(r"`([^`]+)`", line)} or {""}
        if not line.startswith("|"):
            column = None
            continue
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if column is None:  # the header
            column = cells.index("default") if "default" in cells else -1
        elif not set(line) <= set("|-: "):
            for key in re.findall(r"`([^`]+)`", cells[0]):
                for section in sections | ({key.split(".")[0]} if "." in key else set()):
                    cell = cells[column] if 0 <= column < len(cells) else None
                    rows.setdefault((section, key), []).append((number, cell))
    return rows


def _schema_defaults(node, path=()):
    """(path, default) of every key whose schema default is a number, a string, a boolean or
    null (``*``: a mapping's free keys, the surfaces' and the models')."""
    for key, sub in ((node or {}).get("properties") or {}).items():
        if isinstance(sub, dict):
            value = sub.get("default", ...)
            if value is None or isinstance(value, (bool, int, float, str)):
                yield (*path, key), value
            yield from _schema_defaults(sub, (*path, key))
    if isinstance((node or {}).get("additionalProperties"), dict):
        yield from _schema_defaults(node["additionalProperties"], (*path, "*"))


def _states(value, cell: str) -> bool:
    """Whether a default cell states ``value``: one of its comma-separated values, remarks in
    parentheses left out (``null (the first point; config/config.yaml: op2)`` states null,
    not ``op2``), numbers in any notation."""
    while re.search(r"\([^()]*\)", cell):
        cell = re.sub(r"\([^()]*\)", "", cell)
    tokens = [token.strip().strip("`").strip().strip("\"'") for token in cell.split(",")]
    if value is None:
        return any(token in ("null", "none") for token in tokens)
    if isinstance(value, bool):
        return ("true" if value else "false") in tokens
    if isinstance(value, (int, float)):
        numbers = [float(n) for token in tokens
                   for n in re.findall(r"^-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?", token.replace(" ", ""))]
        return any(np.isclose(n, value, rtol=1e-9, atol=0.0) for n in numbers)
    return value in tokens


def test_the_config_readme_states_the_schema_s_defaults():
    """Where config/README.md has a row for a key (the key alone or as the tail of its
    dotted path) its default column states the schema's default: the number (in any
    notation), the boolean or the string. A default changed in the schema and not in the
    reference fails (`dynamics.figure_operating_point` said `op2`, the schema's null)."""
    from roughgear.config import load_schema

    rows = _readme_rows()
    checked, wrong = 0, []
    for path, default in _schema_defaults(load_schema(SCHEMA)):
        # the section's table, the key alone or as the tail of its dotted path
        section, rest = ("", list(path)) if len(path) == 1 else (path[0], [p for p in path[1:] if p != "*"])
        tails = [".".join(rest[start:]) for start in range(len(rest))]
        found = next(([(line, cell) for line, cell in rows[section, tail] if cell is not None]
                      for tail in tails if (section, tail) in rows), None)
        if not found:
            continue
        checked += 1
        if not any(_states(default, cell) for _, cell in found):
            line, cell = found[0]
            wrong.append(f"{'.'.join(path)}: schema {default!r}, config/README.md:{line} {cell!r}")
    assert checked > 100
    assert not wrong, "\n".join(wrong)
