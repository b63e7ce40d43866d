"""Which rules a config key reaches: every key of the config, changed one at a time.

A rule's params are its config slice (:mod:`roughgear.slices`); Snakemake reruns a job when
they change. Each leaf key of the default config (every schema key, with the defaults
filled in, and every key of each named surface, material, specimen and operating point) is
changed to another valid value, and the set of rules whose slice moves must be exactly
the one written below: a key a job uses but its slice lacks would leave a stale file, a
key in a slice that its job does not use would rerun work for nothing.
"""

from __future__ import annotations

import copy
import fnmatch
from pathlib import Path

import pytest

from roughgear import slices
from roughgear.config import (load_config, map_variants, surface_names, validate_config, variant_names,
                              variant_surfaces)
from roughgear.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
BASE = load_config(ROOT / "config" / "config.yaml")

GEAR_SHAPE = {"mesh", "dynamics", "map_part", "sensitivity_batch", "mesh_variant",
              "dynamics_variant", "deviations", "map_part_variant"}
# the in-process chain of the paper's model, and with the variants' maps
PAPER_CHAIN = {"map_part", "sensitivity_batch"}
CHAIN = PAPER_CHAIN | {"map_part_variant"}
MAPS = {"map_part", "maps", "map_part_variant", "maps_variant"}
MAP_SURFACE = {"surface", "table2", "sensitivity_batch", "surface_variant"} | MAPS

# key pattern (fnmatch, first match wins) -> the rules whose slice it changes
EXPECTED: list[tuple[str, set[str]]] = [
    ("base_seed", {"surface", "table2", "surface_variant", "deviations"} | CHAIN),
    ("surface_defaults.realisations", set()),  # the targets, not a job's inputs
    # the maps have their own grid
    ("surface_defaults.grid_points", {"surface", "table2", "surface_variant"}),
    ("surface_defaults.sample_length", MAP_SURFACE | {"contact", "mesh", "contact_variant",
                                                      "mesh_variant"}),
    ("surface_defaults.gamma", MAP_SURFACE | {"contact", "contact_variant"}),
    ("surface_defaults.*", MAP_SURFACE),
    ("surfaces.*.Ra_measured", {"table2"}),
    ("surfaces.*.accuracy_grade", {"deviations"}),
    ("surfaces.*.deviation_fraction", {"deviations"}),
    ("surfaces.*", {"surface", "table2", "surface_variant"}),
    # the contact tree of a variant: its choices reach its contact and mesh jobs; flanks and
    # the surfaces and seeds choose inputs and targets, not params
    # the chain of a variant's maps reads its flanks as a param (the stages as an input)
    ("variants.complete.flanks", {"map_part_variant"}),
    ("variants.complete.material", {"contact_variant", "mesh_variant", "map_part_variant"}),
    ("variants.complete.contact_law", {"mesh_variant", "map_part_variant"}),
    ("variants.complete.rough_pressure_area", {"mesh_variant", "map_part_variant"}),
    # which variants have deviations pairs them for the grade-effect split
    ("variants.*.deviations", {"dynamics_variant", "grade_effect", "map_part_variant"}),
    # the grade-effect tables compare the graded surfaces every variant runs
    ("variants.complete.surfaces", set()),  # changed to the list of every surface: null's meaning
    ("variants.*.surfaces", {"grade_effect"}),
    ("variants.*", set()),
    ("deviations.hunting_periods", {"dynamics_variant", "map_part_variant"}),
    ("deviations.sideband_orders", {"dynamics_variant"}),
    ("deviations.static_samples_per_period", {"dynamics_variant"}),
    ("deviations.*", {"deviations", "map_part_variant"}),
    ("asperities.eq5_factor", {"asperities"} | CHAIN),
    ("asperities.catalogue_levels", {"asperities"}),
    ("asperities.figure_level_fraction", {"contact_figures"}),
    ("validation.table2_realisations", {"table2"}),
    ("validation.grade_effect_conf_level", {"grade_effect"}),
    ("sensitivity.batch_size", {"sensitivity_batch", "sobol"}),
    ("sensitivity.realisation_seed", {"sensitivity_batch", "sobol"}),
    ("sensitivity.num_resamples", {"sobol"}),
    ("sensitivity.conf_level", {"sobol"}),
    ("sensitivity.*", {"sensitivity_samples", "sobol"}),
    ("data_files.max_megabytes", set()),  # a check before any job, no job's input
    ("bem.enabled", set()),  # whether the BEM rules exist
    ("bem.surfaces", {"bem_figure"}),
    ("bem.seeds", {"bem_figure"}),
    ("bem.plasticity", {"contact_bem"}),
    ("bem.*", {"contact_bem", "contact_bem_elastic"}),
    ("materials.gear_steel.hardness", {"contact"} | PAPER_CHAIN),  # not the teeth's elasticity
    ("materials.gear_steel.*", {"contact", "mesh"} | PAPER_CHAIN),
    ("materials.case_hardened_steel.hardness", {"contact_variant", "map_part_variant"}),
    ("materials.case_hardened_steel.*", {"contact_variant", "mesh_variant", "map_part_variant"}),
    ("materials.cast_iron.*", {"contact"}),
    # the dynamics slice carries the whole gear section (its files record it)
    # (the variants name their own material; their dynamics slice records the gear section)
    ("contact.material+gear.material", {"contact", "mesh", "dynamics", "dynamics_variant"} | PAPER_CHAIN),
    ("contact.summary_loads", {"contact_summary"}),
    ("contact.*", {"contact", "contact_variant"} | CHAIN),
    ("specimens.material", {"contact"}),
    ("specimens.nominal_area", {"contact"}),
    ("specimens.roughness_from", {"surface"}),
    ("specimens.pressure_range", {"contact_specimens", "contact_figures"}),
    ("specimens.surface.realisations", set()),
    ("specimens.surface.sample_length", {"surface", "contact", "mesh"}),
    # G of the profile is not used while roughness_from = Ra (G3 is fitted to Ra)
    ("specimens.cases.*.fractal_roughness_profile", set()),
    ("specimens.cases.*", {"surface"}),
    ("gear.mass_*", {"dynamics", "dynamics_variant"} | CHAIN),
    ("gear.inertia_*", {"dynamics", "dynamics_variant"} | CHAIN),
    ("gear.*", GEAR_SHAPE),
    # the variants set their own contact law and pressure area
    ("mesh.contact_law", {"mesh"} | PAPER_CHAIN),
    ("mesh.rough_pressure_area", {"mesh"} | PAPER_CHAIN),
    ("mesh.*", {"mesh", "mesh_variant"} | CHAIN),
    ("operating_points.*.torque", {"dynamics", "quasi_static", "dynamics_variant"}),
    ("operating_points.*.speed_rpm", {"dynamics", "dynamics_variant"}),
    ("dynamics.figure_operating_point", set()),  # an input of dynamics_figures, not a param
    ("dynamics.figure_mesh_periods", {"dynamics_figures"}),
    ("dynamics.harmonics", {"dynamics", "dynamics_figures", "dynamics_variant", "grade_effect"} | CHAIN),
    ("dynamics.coupling+no deviations", {"dynamics", "dynamics_variant", "grade_effect"} | CHAIN),
    ("dynamics.*", {"dynamics", "dynamics_variant"} | CHAIN),
    ("maps.recommendation.*", {"maps", "maps_variant"}),
    ("maps.surface.*", MAPS | {"sensitivity_batch"}),
    ("maps.variants", set()),  # which variants have maps: targets, not params
    ("maps.deviations.*", {"map_part_variant"}),
    ("maps.*", MAPS),
]

# keys whose only valid changes are joint (cross-key rules) or need a value of their own
JOINT = {"contact.material": ("contact.material+gear.material", {"gear.material": "cast_iron"}),
         # the update coupling is refused beside a variant with deviations
         "dynamics.coupling": ("dynamics.coupling+no deviations",
                               {"variants.complete_deviations.deviations": False}),
         "gear.material": None}  # changed together with contact.material
OWN_VALUE = {
    "mesh.slices": 10, "gear.centre_distance": 0.1402, "contact.nominal_area": 1e-6,
    "bem.surfaces": ["grade5"], "gear.cutter_tip_radius_coefficient": 0.3,
    "asperities.figure_level_fraction": 0.75, "contact.material": "cast_iron",
    "specimens.material": "gear_steel", "maps.base.torque": 200.0, "maps.base.speed_rpm": 750.0,
    "maps.base.fractal_dimension": 2.45, "maps.base.fractal_roughness": 3.1623e-10,
    "bem.enabled": "true", "dynamics.figure_operating_point": "op1", "bem.seeds": [0, 1],
    "sensitivity.base_samples": 512, "sensitivity.morris.levels": 6,
    "variants.complete.material": "cast_iron", "deviations.edition": "1995",
    "variants.complete.surfaces": ["grade5", "grade6", "grade7"],
    "variants.complete_deviations.surfaces": ["grade5"], "variants.complete.seeds": [0, 1, 2],
    "variants.complete_deviations.seeds": [0],
    "dynamics.max_discard_periods": 2001,
}
ENUMS = {"contact.plastic_stiffness": "zero", "contact.traditional.variant": "T2_literal",
         "contact.traditional.elastic_stiffness": "jiang", "specimens.roughness_from": "profile_G",
         "mesh.lambda_c.model": "paper", "mesh.lambda_c.half_width": "printed",
         "mesh.contact_law": "series", "mesh.rough_pressure_area": "patch",
         "variants.complete.contact_law": "paper", "variants.complete.rough_pressure_area": "patch",
         "dynamics.contact_model": "traditional", "dynamics.coupling": "update",
         "dynamics.vertical_axis": "y", "maps.recommendation.metric": "peak_to_peak_acceleration",
         "maps.variants": ["complete"]}
# leaves with nothing to change to here (a file path or an empty mapping of files)
NO_CHANGE = {"validation.measured_vibration", "specimens.cases.grinding.measured_stiffness",
             "specimens.cases.milling.measured_stiffness",
             # the only other value, null, needs the contact keys of its own
             "variants.complete_deviations.contact_of", "variants.complete.contact_of"}


def leaves(mapping, prefix=()):
    for key, value in mapping.items():
        path = prefix + (str(key),)
        if isinstance(value, dict) and value:
            yield from leaves(value, path)
        else:
            yield path, value


KEYS = [".".join(path) for path, _ in leaves(BASE)]


def new_values(key, value):
    if key in OWN_VALUE:
        return [OWN_VALUE[key]]
    if key in ENUMS:
        return [ENUMS[key]]
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, int):
        return [value + 1, value - 1]
    if isinstance(value, float):
        return [value * 1.01, value * 0.99]
    if isinstance(value, list) and value and all(isinstance(x, float) for x in value):
        return [[value[0] * 1.01] + value[1:], [value[0] * 0.99] + value[1:]]
    return []


def changed(config, key, value):
    out = copy.deepcopy(config)
    node = out
    *parents, last = key.split(".")
    for part in parents:
        node = node[part]
    node[last] = value
    return out


def all_slices(config):
    out = {}
    for rule in slices.RULE_SLICES:
        wildcards = slices.WILDCARD_RULES.get(rule, ())
        if rule in ("map_part_variant", "maps_variant"):  # one per variant with maps
            for variant in map_variants(config):
                out[(rule, variant)] = slices.rule_slice(rule, config, variant=variant)
        elif rule == "dynamics_variant":  # one job per variant and operating point
            for variant in variant_names(config):
                for point in config["operating_points"]:
                    out[(rule, variant, point)] = slices.rule_slice(
                        rule, config, variant=variant, operating_point=point)
        elif rule == "dynamics":  # one job per operating point
            for point in config["operating_points"]:
                out[(rule, point)] = slices.rule_slice(rule, config, operating_point=point)
        elif "variant" in wildcards:
            # the contact stages run for the variants with a contact of their own
            for variant in (v for v in variant_names(config)
                            if config["variants"][v]["contact_of"] is None):
                for name in variant_surfaces(config, variant):
                    out[(rule, variant, name)] = slices.rule_slice(rule, config, variant=variant,
                                                                   surface=name)
        elif rule == "deviations":  # the graded surfaces
            for name in config["surfaces"]:
                if config["surfaces"][name].get("accuracy_grade") is not None:
                    out[(rule, name)] = slices.rule_slice(rule, config, surface=name)
        elif wildcards:
            for name in surface_names(config):
                out[(rule, name)] = slices.rule_slice(rule, config, surface=name)
        else:
            out[(rule,)] = slices.rule_slice(rule, config)
    return out


REFERENCE = all_slices(BASE)


def expected_rules(pattern_key):
    for pattern, rules in EXPECTED:
        if fnmatch.fnmatchcase(pattern_key, pattern):
            return rules
    raise AssertionError(f"no expectation written for config key {pattern_key!r}")


def test_every_key_of_the_default_config_is_covered():
    assert len(KEYS) > 100  # the schema's keys with defaults filled in
    missing = [key for key in KEYS if key not in NO_CHANGE and key not in JOINT
               and not new_values(key, dict(leaves(BASE))[tuple(key.split("."))])]
    assert missing == []


@pytest.mark.parametrize("key", [k for k in KEYS if k not in NO_CHANGE and JOINT.get(k, 0) is not None])
def test_a_key_changes_the_slices_of_exactly_its_rules(key):
    value = dict(leaves(BASE))[tuple(key.split("."))]
    pattern_key, extra = JOINT.get(key, (key, {}))
    for new in new_values(key, value):
        config = changed(BASE, key, new)
        for other, other_value in extra.items():
            config = changed(config, other, other_value)
        try:
            config = validate_config(config)
        except ConfigError:
            continue
        got = all_slices(config)
        # a job that a change adds or removes (variants.*.surfaces) is a target, not a param
        moved = {name[0] for name in REFERENCE if name in got and REFERENCE[name] != got[name]}
        assert moved == expected_rules(pattern_key), f"{key}: {value!r} -> {new!r}"
        return
    pytest.fail(f"{key}: no valid other value among {new_values(key, value)!r}")


def test_reordering_keys_changes_no_slice():
    reordered = {key: BASE[key] for key in reversed(list(BASE))}
    reordered["gear"] = {key: BASE["gear"][key] for key in reversed(list(BASE["gear"]))}
    assert all_slices(reordered) == REFERENCE


@pytest.mark.parametrize("key", ["torque", "speed_rpm"])
def test_one_operating_point_changes_only_its_own_dynamics_jobs(key):
    # the dynamics run one job per operating point (every realisation): a changed torque or
    # speed of op2 reruns the op2 jobs of the paper's model and of each variant, no other
    config = copy.deepcopy(BASE)
    config["operating_points"]["op2"][key] *= 1.1
    got = all_slices(validate_config(config))
    moved = {name for name in REFERENCE if REFERENCE[name] != got[name]
             and name[0] in ("dynamics", "dynamics_variant")}
    assert moved == {("dynamics", "op2")} | {("dynamics_variant", variant, "op2")
                                             for variant in variant_names(BASE)}


def test_the_rules_take_their_params_from_the_slices():
    text = "".join(path.read_text() for path in (ROOT / "workflow" / "rules").glob("*.smk"))
    for rule in slices.RULE_SLICES:
        # rule_params("<rule>") or, in a rule per variant, rule_params("<rule>", variant=...)
        assert f'rule_params("{rule}")' in text or f'rule_params("{rule}", ' in text, rule
