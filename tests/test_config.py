"""Tests of roughgear.config: schema validation with one-line messages, defaults, slices."""

import copy
from pathlib import Path

import pytest
import yaml

from roughgear.config import load_config, merge_overrides, surface_parameters, surface_seeds, validate_config
from roughgear.errors import ConfigError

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
    (with_change(["contact", "traditional", "variant"], "T3"), "config.contact.traditional.variant = 'T3'"),
    (with_change(["materials", "steel"], {"youngs_modulus": 2e11, "poisson_ratio": 0.7, "hardness": 1e9}),
     "config.materials.steel.poisson_ratio = 0.7: must be <= 0.5"),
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
                                          r"allowed keys here: Ra_measured, gamma, grid_points, topography$"):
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
