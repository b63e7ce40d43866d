"""The study's models beyond the paper's: the two-flank surface, the deviations file, the
hunting-period dynamics, and the models themselves (overlays, extends, scope, the checks of
each model's config and which model's file serves a stage, :mod:`roughgear.study`)."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest

from roughgear import slices, surface
from roughgear.config import (
    load_config,
    load_study,
    merge_overrides,
    read_config_file,
    surface_parameters,
    validate_config,
)
from roughgear.dynamics import (
    GearSystem,
    PairSeparation,
    linear_pair_force_table,
    quasi_static_mesh,
)
from roughgear.dynamics.deviations import loaded_transmission_error, pair_separation
from roughgear.dynamics.run import hunting_operating_point, static_transmission_error_p2p
from roughgear.errors import ConfigError
from roughgear.gear.geometry import GearPair, gear_geometry
from roughgear.gear.iso1328 import pair_deviations
from roughgear.stages.deviations import deviations_job, separation_from_dataset
from roughgear.stages.surfaces import surface_job, two_flank_surface_job
from roughgear.study import model_overlay, resolve_study

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def config():
    return load_config(ROOT / "config" / "config.yaml")


@pytest.fixture()
def raw():
    """config/config.yaml as written (the study that each model's overlay merges into)."""
    return read_config_file(ROOT / "config" / "config.yaml")


# --- two flanks ---------------------------------------------------------------------------


def test_the_equivalent_roughness_carries_sqrt2_the_amplitude_of_one_flank():
    for d in (2.3, 2.5, 2.7):
        g = 1e-9
        g_eq = surface.equivalent_fractal_roughness(d, g)
        # heights scale as G^(D - 2): the closed-form Ra of G_eq is sqrt(2) that of G
        spec = surface.SurfaceSpec(d, g, 6.4e-4, 128)
        ra = surface.ra_closed_form(d, g, spec.sample_length, spec.gamma, spec.n_max)
        ra_eq = surface.ra_closed_form(d, g_eq, spec.sample_length, spec.gamma, spec.n_max)
        assert ra_eq == pytest.approx(math.sqrt(2.0) * ra, rel=1e-12)


def test_two_flanks_are_the_flank_plus_an_independent_mating_flank(config):
    params = dict(surface_parameters(config, "grade6"), grid_points=128)
    cross, squares, correlations = [], [], []
    for seed in range(6):
        flank = surface_job(params, seed, 11, "grade6")
        both = two_flank_surface_job(flank, params, "grade6")
        mate = surface.mating_flank_height(surface.SurfaceSpec.from_parameters(params), 11, seed)
        np.testing.assert_array_equal(both["height"].values, flank["height"].values + mate)
        assert both.attrs["flanks"] == 2 and both.attrs["flank_Sq"] == flank.attrs["Sq"]
        assert both.attrs["fractal_roughness"] == pytest.approx(
            surface.equivalent_fractal_roughness(params["fractal_dimension"], params["fractal_roughness"]))
        z1 = flank["height"].values
        # Sq^2 of the sum = Sq^2 of each flank + twice their covariance (both have zero mean)
        assert both.attrs["Sq"] ** 2 == pytest.approx(
            flank.attrs["Sq"] ** 2 + np.mean(mate**2) + 2 * np.mean(z1 * mate), rel=1e-9)
        cross.append(2 * np.mean(z1 * mate))
        squares.append(flank.attrs["Sq"] ** 2 + np.mean(mate**2))
        correlations.append(np.corrcoef(z1.ravel(), mate.ravel())[0, 1])
    # independent flanks add their variances (Sq grows by sqrt(2)): the covariance averages
    # out over seeds (one W-M realisation of a few long waves correlates by chance)
    assert abs(np.mean(cross)) < 0.1 * np.mean(squares)
    assert abs(np.mean(correlations)) < 0.1
    # the mate is seeded: the same seed gives the same flank, another seed another one
    spec = surface.SurfaceSpec.from_parameters(params)
    np.testing.assert_array_equal(surface.mating_flank_height(spec, 11, 2),
                                  surface.mating_flank_height(spec, 11, 2))
    assert not np.array_equal(surface.mating_flank_height(spec, 11, 2), surface.surface_height(spec, 11, 2))


def test_a_measured_scan_has_sqrt2_times_its_heights_as_the_two_flank_equivalent(config):
    params = dict(surface_parameters(config, "grade6"), grid_points=64)
    flank = surface_job(params, 0, 11, "scan")
    flank.attrs["measured"] = 1
    both = two_flank_surface_job(flank, params, "scan")
    np.testing.assert_allclose(both["height"].values, math.sqrt(2.0) * flank["height"].values, rtol=1e-15)
    assert "sqrt(2)" in both.attrs["mate"]


# --- deviations ---------------------------------------------------------------------------


def test_the_deviations_file_holds_the_sheet_tolerances_and_deviations_inside_them(config):
    ds = deviations_job(gear=config["gear"], grade=6, fraction=0.5, settings=config["deviations"],
                        base_seed=3, seed=1, name="grade6")
    # ISO 1328-1:2013's formulas for the Table 1 pinion (d = 140 mm) at grade 6, to 0.01 um
    pinion = {name: float(ds[f"{name}_tolerance"].sel(gear="driving")) * 1e6 for name in
              ("single_pitch", "total_cumulative_pitch", "total_profile", "profile_form", "profile_slope")}
    assert pinion == pytest.approx({"single_pitch": 9.53, "total_cumulative_pitch": 30.53,
                                    "total_profile": 13.02, "profile_form": 10.18,
                                    "profile_slope": 8.12}, abs=0.01)
    for side in ("driving", "driven"):
        tol = {name: float(ds[f"{name}_tolerance"].sel(gear=side)) for name in
               ("single_pitch", "total_cumulative_pitch", "profile_form", "profile_slope")}
        assert np.max(np.abs(ds[f"single_pitch_{side}"].values)) <= 0.5 * tol["single_pitch"] * (1 + 1e-12)
        assert np.ptp(ds[f"cumulative_pitch_{side}"].values) <= 0.5 * tol["total_cumulative_pitch"] * (1 + 1e-12)
        assert np.all(np.abs(ds[f"profile_slope_{side}"].values) <= 0.5 * tol["profile_slope"])
        assert np.all((ds[f"profile_form_{side}"].values >= 0)
                      & (ds[f"profile_form_{side}"].values <= 0.5 * tol["profile_form"]))
        # the cumulative pitch deviation closes over a revolution
        assert abs(float(ds[f"single_pitch_{side}"].sum())) < 1e-18
    assert ds.sizes["mesh_period"] == 1190 and ds.attrs["hunting_period"] == 1190
    # the separation is that of the drawn deviations, and it reads back as a PairSeparation
    geometry = gear_geometry(GearPair.from_section(config["gear"]))
    drawn = pair_deviations(35, 34, 4e-3, 35e-3, 6, 0.5, 3, 1)
    expected = pair_separation(geometry, drawn.driving, drawn.driven,
                               positions=config["deviations"]["positions"])
    back = separation_from_dataset(ds)
    np.testing.assert_array_equal(back.separation, expected.separation)
    np.testing.assert_array_equal(back.position, expected.position)
    again = deviations_job(gear=config["gear"], grade=6, fraction=0.5, settings=config["deviations"],
                           base_seed=3, seed=1, name="grade6")
    np.testing.assert_array_equal(again["separation"].values, ds["separation"].values)
    other = deviations_job(gear=config["gear"], grade=6, fraction=0.5, settings=config["deviations"],
                           base_seed=3, seed=2, name="grade6")
    assert not np.array_equal(other["separation"].values, ds["separation"].values)


def test_a_finer_grade_has_smaller_deviations_by_sqrt2_per_class(config):
    spans = [deviations_job(gear=config["gear"], grade=grade, fraction=0.5, settings=config["deviations"],
                            base_seed=3, seed=1)["single_pitch_tolerance"].values for grade in (5, 6, 7)]
    np.testing.assert_allclose(spans[1] / spans[0], math.sqrt(2.0), rtol=1e-12)
    np.testing.assert_allclose(spans[2] / spans[1], math.sqrt(2.0), rtol=1e-12)


# --- dynamics over hunting periods ----------------------------------------------------------

GEOMETRY = gear_geometry(GearPair(35, 34, 4e-3, math.radians(25), 0.2565, 0.2596, 35e-3))
DYNAMICS = {"coupling": "table", "bearing_stiffness": 1.9e8, "bearing_damping_ratio": 0.05,
            "mesh_damping_ratio": 0.05, "steps_per_mesh_period": 100, "stability_factor": 0.05,
            "min_discard_periods": 50, "max_discard_periods": 2400, "record_periods": 20,
            "steady_state_tolerance": 1e-3, "output_rate": 50000.0, "harmonics": 3,
            "vertical_axis": "x"}
GEAR = {"mass_driving": 3.1791, "inertia_driving": 9.47e-3, "mass_driven": 2.9387,
        "inertia_driven": 8.29e-3}
SETTINGS = {"hunting_periods": 1, "sideband_orders": 3, "static_samples_per_period": 16}


def _table():
    pos = np.linspace(GEOMETRY.s_A, GEOMETRY.s_E, 41)
    k = 4.2e8 + 2e8 * np.sin(np.pi * (pos - GEOMETRY.s_A) / (GEOMETRY.s_E - GEOMETRY.s_A))
    return linear_pair_force_table(pos, k, 400e-6)


def test_a_hunting_record_has_its_shaft_lines_on_bins_and_deviations_raise_them():
    table = _table()
    drawn = pair_deviations(35, 34, 4e-3, 35e-3, 6, 0.5, 3, 1)
    separation = pair_separation(GEOMETRY, drawn.driving, drawn.driven)
    runs = {}
    for name, sep in (("none", None), ("grade6", separation)):
        runs[name] = hunting_operating_point(
            table, np.geomspace(1.0, 3e4, 20), GEOMETRY, gear=GEAR, dynamics=DYNAMICS,
            deviations=SETTINGS, torque=250.0, speed_rpm=2000.0, separation=sep)
    result, metrics, lines = runs["grade6"]
    assert result.periods_recorded == 1190 and result.hunting_period == 1190
    # an integer number of samples per mesh period, at least the configured rate
    assert lines.samples_per_period == math.ceil(50000.0 / result.mesh_frequency)
    assert result.output_rate == pytest.approx(lines.samples_per_period * result.mesh_frequency, rel=1e-12)
    assert result.output_rate >= 50000.0
    assert result.steady_state_reached
    assert list(lines.shaft_orders) == [-3, -2, -1, 1, 2, 3] and list(lines.mesh_harmonics) == [1, 2]
    # without deviations the excitation is mesh-periodic: its shaft lines are what is left of
    # the transient (the steady-state criterion stops at 1e-3), far below the deviations' lines
    quiet = runs["none"][2].sideband_amplitude
    assert np.max(quiet) < 0.02 * np.max(lines.sideband_amplitude)
    assert np.max(lines.sideband_amplitude) > 0.05 * metrics.harmonic_amplitude[0]
    # the static transmission error: without deviations one mesh period tells it all
    system = GearSystem(geometry=GEOMETRY, pair_force=table, torque_driving=250.0)
    u = np.arange(16) * GEOMETRY.base_pitch / 16
    assert runs["none"][2].static_transmission_error_p2p == pytest.approx(
        np.ptp(quasi_static_mesh(system, u).transmission_error), rel=1e-12)
    zero = PairSeparation(separation.position, np.zeros_like(separation.separation), 35, 34)
    assert static_transmission_error_p2p(system, None, 16) == pytest.approx(
        loaded_transmission_error(system, zero, samples_per_period=16).peak_to_peak, rel=1e-9)
    assert lines.static_transmission_error_p2p == pytest.approx(
        loaded_transmission_error(system, separation, samples_per_period=16).peak_to_peak, rel=1e-12)
    assert lines.static_transmission_error_p2p > 3 * runs["none"][2].static_transmission_error_p2p


# --- the study's models -------------------------------------------------------------------


def _study(raw):
    """The :class:`~roughgear.study.Study` of a study as written, as the workflow resolves it."""
    return resolve_study(raw, validate_config(raw), validate_config)


def _with(raw, **models):
    """The study ``raw`` with ``models`` added to (or replacing) its models."""
    out = copy.deepcopy(raw)
    out["models"] = {**out["models"], **models}
    return out


@pytest.mark.parametrize("models, message", [
    ({"x": {"extends": "nowhere"}}, r"^config\.models\.x\.extends = 'nowhere': no such model; known: paper, "),
    ({"a": {"extends": "b"}, "b": {"extends": "a"}},
     (r"^config\.models\.a\.extends: the chain a -> b -> a is a cycle; allowed: a chain that ends at a model "
      r"without extends$")),
    ({"a": {"extends": "a"}}, r"^config\.models\.a\.extends: the chain a -> a is a cycle"),
    # a model's keys are config sections: the old per-variant keys are refused by name
    ({"a": {"flanks": 2}}, r"^config\.models\.a\.flanks: unknown key 'flanks'; allowed keys here: "),
    ({"a": {"run": "other"}}, r"^config\.models\.a\.run: unknown key 'run'"),  # the study's, not a model's
    ({"a": {"contact": {"material": "unobtainium"}}},
     (r"^config\.models\.a \(the study with its overlay\): config\.contact\.material = 'unobtainium': "
      r"no such material")),
    ({"a": {"scope": {"surfaces": ["grade9"]}}}, r"^config\.models\.a\.scope\.surfaces: 'grade9' is not a surface"),
    ({"a": {"scope": {"seeds": [7]}}},
     r"^config\.models\.a\.scope\.seeds: 7 is not a realisation of any surface of the model; allowed: 0 to 2$"),
    ({"1st": {}}, r"^config\.models\.1st: the name '1st'"),
    ({"a": {"maps": {"enabled": False}}},
     r"^config\.models\.a: sensitivity\.enabled = true needs maps\.enabled = true"),
])
def test_inconsistent_models_are_refused_naming_the_key(raw, models, message):
    with pytest.raises(ConfigError, match=message):
        _study(_with(raw, **models))


def test_an_extends_chain_that_does_not_resolve_is_refused_by_model_overlay():
    models = {"a": {"extends": "b"}, "b": {"extends": "c"}, "c": {"extends": "a"}, "d": {"extends": "gone"}}
    with pytest.raises(ConfigError, match=r"^config\.models\.a\.extends: the chain a -> b -> c -> a is a cycle"):
        model_overlay(models, "a")
    with pytest.raises(ConfigError, match=r"^config\.models\.d\.extends = 'gone': no such model"):
        model_overlay(models, "d")
    # the unknown name is named where it is written, at the end of a longer chain
    with pytest.raises(ConfigError, match=r"^config\.models\.y\.extends = 'gone': no such model"):
        model_overlay({"x": {"extends": "y"}, "y": {"extends": "gone"}}, "x")


def test_an_overlay_merges_key_by_key_over_the_model_it_extends():
    models = {"base": {"description": "b", "contact": {"flanks": 2, "material": "m"}, "mesh": {"contact_law": "series"}},
              "child": {"extends": "base", "contact": {"material": "n"}, "dynamics": {"record": "hunting"}},
              "grandchild": {"extends": "child", "mesh": {"contact_law": "paper"}, "scope": {"seeds": [0]}}}
    assert model_overlay(models, "base") == {"contact": {"flanks": 2, "material": "m"},
                                             "mesh": {"contact_law": "series"}}
    # the model keys (description, extends, scope) are no config sections
    assert model_overlay(models, "grandchild") == {
        "contact": {"flanks": 2, "material": "n"}, "mesh": {"contact_law": "paper"},
        "dynamics": {"record": "hunting"}}
    assert model_overlay({"paper": {}}, "paper") == {}


def test_the_paper_s_model_is_the_study_and_complete_deviations_is_complete_with_deviations(raw):
    study = _study(raw)
    assert study.run == "default"
    assert study.names == ["paper", "complete", "complete_deviations", "complete_relief", "complete_face"]
    # the empty overlay: the paper's config is the study's own
    assert study.model_config("paper") == {key: value for key, value in study.config.items() if key != "models"}
    complete, deviations = study.model_config("complete"), study.model_config("complete_deviations")
    assert complete["contact"]["flanks"] == 2 and complete["contact"]["material"] == "case_hardened_steel"
    assert complete["mesh"]["contact_law"] == "series" and complete["mesh"]["rough_pressure_area"] == "hertz_strip"
    assert complete["dynamics"]["record"] == "hunting"
    # the rest of a section it overlays is the study's
    assert complete["mesh"]["positions"] == study.config["mesh"]["positions"]
    assert complete["contact"]["levels"] == study.config["contact"]["levels"]
    assert not study.with_deviations("complete") and study.with_deviations("complete_deviations")
    assert deviations == merge_overrides(complete, {"deviations": {"enabled": True}})
    assert [study.flank_stage(m) for m in study.names] == ["surface"] + ["two_flank"] * 4
    assert all(study.with_maps(m) and study.with_sensitivity(m) for m in study.names[:3])
    # complete_relief: complete_deviations with a designed tip relief on both gears, its own
    # mesh tables (the relief is in their load sharing), complete's surfaces and contact
    relief = study.model_config("complete_relief")
    assert relief["mesh"]["profile_modification"]["driving"]["tip_relief"] == "design"
    assert relief["mesh"]["profile_modification"]["driven"]["tip_relief"] == "design"
    assert study.with_modification("complete_relief") and not study.with_modification("complete_deviations")
    assert study.with_deviations("complete_relief") and not study.with_maps("complete_relief")
    assert study.home("contact", "complete_relief", "grade6", 0) == "complete"
    assert study.home("mesh", "complete_relief", "grade6", 0) == "complete_relief"
    # complete_face: complete_relief with the grade's misalignment across the face, its own
    # mesh tables (the lead is in their pair law), complete's contact
    face = study.model_config("complete_face")
    assert face["mesh"]["face_lead"] == {"misalignment": None, "crowning": 0.0}
    assert relief["mesh"]["face_lead"] == {"misalignment": 0.0, "crowning": 0.0}
    assert face["mesh"]["profile_modification"] == relief["mesh"]["profile_modification"]
    assert face["dynamics"] == relief["dynamics"] and study.with_deviations("complete_face")
    assert study.home("contact", "complete_face", "grade6", 0) == "complete"
    assert study.home("mesh", "complete_face", "grade6", 0) == "complete_face"
    assert load_study(ROOT / "config" / "config.yaml").models == study.models


def test_a_model_extending_another_takes_its_overlay_and_its_scope():
    study = load_study(ROOT / "config" / "test" / "config.yaml")
    assert study.run == "test"
    # config/test scopes complete to grade5 and grade7, seed 0; complete_deviations extends it
    for model in ("complete", "complete_deviations"):
        assert study.surfaces(model) == ["grade5", "grade7"]
        assert study.seeds(model, "grade5") == [0]
        assert study.realisations(model) == [("grade5", 0), ("grade7", 0)]
        assert study.specimens(model) == []  # Figs. 9-11 need every specimen
        assert not study.with_maps(model)
    assert study.realisations("paper") == [(name, seed) for name in ("grade5", "grade6", "grade7")
                                           for seed in (0, 1)]
    assert study.specimens("paper") == ["grinding", "milling"]
    assert study.realisations("paper", specimens=True)[-2:] == [("grinding", 0), ("milling", 0)]
    assert study.model_config("complete_deviations")["contact"]["flanks"] == 2


def test_a_model_s_own_scope_replaces_the_one_it_extends():
    test_raw = read_config_file(ROOT / "config" / "test" / "config.yaml")
    own = _with(test_raw, complete_deviations={"extends": "complete", "deviations": {"enabled": True},
                                               "scope": {"seeds": [1]}})
    study = _study(own)
    assert study.surfaces("complete_deviations") == ["grade5", "grade6", "grade7"]  # not complete's
    assert study.seeds("complete_deviations", "grade6") == [1]
    assert study.surfaces("complete") == ["grade5", "grade7"]


def test_every_model_reads_the_paper_s_surfaces_and_complete_deviations_complete_s_contact(raw):
    study = _study(raw)
    for model in study.names:
        for name, seed in study.realisations(model, specimens=True):
            assert study.home("surface", model, name, seed) == "paper"
    for name, seed in study.realisations("complete_deviations", specimens=True):
        for stage in ("two_flank", "asperities", "contact"):
            assert study.home(stage, "complete_deviations", name, seed) == "complete"
            assert study.home(stage, "complete", name, seed) == "complete"
        assert study.home("contact", "paper", name, seed) == "paper"
    for name, seed in study.realisations("complete_deviations"):
        assert study.home("mesh", "complete_deviations", name, seed) == "complete"
    # the complete contact on two case-hardened flanks is not the paper's
    assert study.home("contact", "complete", "grade6", 0) == "complete"
    assert study.owns("surface", "paper") == study.realisations("paper", specimens=True)
    assert study.owns("surface", "complete") == []
    assert study.owns("two_flank", "paper") == []  # one rough flank: no two-flank file
    for stage in ("two_flank", "asperities", "contact", "mesh"):
        assert study.owns(stage, "complete_deviations") == []
    assert study.owns("mesh", "complete") == study.realisations("complete")
    assert study.aggregate_home("contact", "complete_deviations", "grade5") == "complete"
    assert study.aggregate_home("mesh", "complete_deviations", "grade7") == "complete"
    assert study.aggregate_home("mesh", "paper", "grade7") == "paper"


def test_a_shared_file_must_hold_the_realisation_and_a_partial_ensemble_is_its_own(raw):
    test_raw = read_config_file(ROOT / "config" / "test" / "config.yaml")
    # `late` has complete's contact on every surface and seed, but complete runs only
    # grade5 and grade7 at seed 0: the other realisations are late's own
    study = _study(_with(test_raw, late={"extends": "complete", "scope": {"surfaces": ["grade5", "grade6"]}}))
    assert study.realisations("late") == [("grade5", 0), ("grade5", 1), ("grade6", 0), ("grade6", 1)]
    assert study.home("contact", "late", "grade5", 0) == "complete"
    assert study.home("contact", "late", "grade5", 1) == "late"
    assert study.home("contact", "late", "grade6", 0) == "late"
    assert study.home("surface", "late", "grade6", 1) == "paper"
    assert study.owns("mesh", "late") == [("grade5", 1), ("grade6", 0), ("grade6", 1)]
    # the seed ensemble of grade5 is complete's seed 0 and late's seed 1: late gathers it
    assert study.aggregate_home("contact", "late", "grade5") == "late"
    # complete_deviations runs complete's realisations: its ensembles are complete's
    assert study.aggregate_home("contact", "complete_deviations", "grade5") == "complete"


def test_a_model_with_deviations_needs_the_grade_of_each_of_its_surfaces(raw):
    study = copy.deepcopy(raw)
    del study["surfaces"]["grade6"]["accuracy_grade"]
    face = study["models"].pop("complete_face")  # its misalignment needs the grade too (below)
    with pytest.raises(ConfigError, match=r"^config\.models\.complete_deviations: deviations\.enabled = true, but "
                                          r"config\.surfaces\.grade6\.accuracy_grade is not set"):
        _study(study)
    study["models"]["complete_deviations"]["scope"] = {"surfaces": ["grade5", "grade7"]}
    assert _study(study).surfaces("complete_deviations") == ["grade5", "grade7"]
    study["models"]["complete_face"] = face
    with pytest.raises(ConfigError, match=r"^config\.models\.complete_face .*config\.surfaces\.grade6\.accuracy_grade "
                                          r"is not set, and config\.mesh\.face_lead\.misalignment = null"):
        _study(study)


def test_deviations_need_a_discard_range_that_reaches_a_hunting_period(raw):
    study = copy.deepcopy(raw)
    study["dynamics"] = dict(study["dynamics"], max_discard_periods=1000)
    with pytest.raises(ConfigError, match=r"^config\.models\.complete_deviations \(the study with its overlay\): "
                                          r"config\.dynamics\.max_discard_periods = 1000: .* allowed: at least 1192"):
        _study(study)
    # a fixed discard is taken as given, as simulate() takes it
    study["dynamics"]["min_discard_periods"] = 1000
    assert _study(study).model_config("complete_deviations")["dynamics"]["max_discard_periods"] == 1000


def test_deviations_are_refused_with_the_update_coupling_or_the_periods_record_before_any_job(raw):
    study = copy.deepcopy(raw)
    study["dynamics"] = dict(study["dynamics"], coupling="update")
    relief = study["models"].pop("complete_relief")
    face = study["models"].pop("complete_face")  # it extends complete_relief
    with pytest.raises(ConfigError, match=r"^config\.models\.complete_deviations \(the study with its overlay\): "
                                          r"config\.dynamics\.coupling = 'update': .*allowed: 'table'"):
        _study(study)
    study["models"]["complete_deviations"]["deviations"]["enabled"] = False  # without deviations: any coupling
    assert _study(study).model_config("complete_deviations")["dynamics"]["coupling"] == "update"
    # but not with a relief (complete_relief extends it: no deviations, a relief)
    study["models"]["complete_relief"] = relief
    study["models"]["complete_face"] = face
    with pytest.raises(ConfigError, match=r"config\.models\.complete_relief .*coupling = 'update' with a profile "
                                          r"modification"):
        _study(study)
    # deviations need whole hunting periods: a model that records the paper's periods is refused
    record = _with(raw, complete_deviations={"extends": "complete", "deviations": {"enabled": True},
                                             "dynamics": {"record": "periods"}})
    with pytest.raises(ConfigError, match=r"config\.dynamics\.record = 'periods': deviations\.enabled needs whole "
                                          r"hunting-tooth periods"):
        _study(record)


# --- one file per (model, operating point): the runs stacked ---------------------------------

def _mesh_dataset(geometry, surface, seed, stiffness):
    """Stage-4 tables of one realisation with a linear pair law of ``stiffness`` (N/m)."""
    import xarray as xr

    pos = np.linspace(geometry.s_A, geometry.s_E, 41)
    k = stiffness + 2e8 * np.sin(np.pi * (pos - geometry.s_A) / (geometry.s_E - geometry.s_A))
    table = linear_pair_force_table(pos, k, 400e-6)
    return xr.Dataset(
        {"pair_force": (("contact_model", "position", "deflection"), table.force[None]),
         "force": ("force", np.geomspace(1.0, 3e4, 20))},
        coords={"contact_model": ["proposed"], "position": pos, "deflection": table.deflection},
        attrs={"surface": surface, "seed": seed})


def _assert_same_run(back, run):
    """``back`` holds ``run``'s variables, coordinates and attributes bit for bit."""
    assert sorted(back.data_vars) == sorted(run.data_vars)
    assert sorted(back.coords) == sorted(run.coords)
    for name in [*run.data_vars, *run.coords]:
        assert back[name].dims == run[name].dims, name
        assert back[name].dtype == run[name].dtype, name
        np.testing.assert_array_equal(back[name].values, run[name].values, err_msg=name, strict=True)
        assert back[name].attrs == run[name].attrs, name
    assert back.attrs.keys() == run.attrs.keys()
    for key, value in run.attrs.items():
        # a netCDF attribute reads back as a numpy scalar of the same kind
        assert np.asarray(back.attrs[key]).dtype.kind == np.asarray(value).dtype.kind, key
        both_nan = isinstance(value, float) and math.isnan(value) and math.isnan(back.attrs[key])
        assert back.attrs[key] == value or both_nan, key


@pytest.mark.parametrize("record", ["periods", "hunting"])
def test_the_runs_of_one_job_stack_into_one_file_and_come_back_bit_identical(tmp_path, config, record):
    from roughgear.io import read_netcdf, write_netcdf
    from roughgear.stages.dynamics import dynamics_job, dynamics_summary_job, runs_of, stack_runs

    dynamics = dict(DYNAMICS, contact_model="proposed", record=record, record_periods=10,
                    max_discard_periods=200 if record == "periods" else 2400)
    drawn = {seed: pair_deviations(35, 34, 4e-3, 35e-3, 6, 0.5, 3, seed) for seed in (0, 1)}
    geometry = gear_geometry(GearPair.from_section(config["gear"]))
    runs = []
    for name, seed, stiffness in (("grade5", 0, 4.2e8), ("grade6", 1, 3.9e8)):
        mesh_ds = _mesh_dataset(geometry, name, seed, stiffness)
        separation = (pair_separation(geometry, drawn[seed].driving, drawn[seed].driven)
                      if record == "hunting" else None)
        runs.append(dynamics_job(
            mesh_ds, separation, gear=config["gear"], dynamics=dynamics,
            operating_point={"torque": 250.0, "speed_rpm": 2000.0},
            deviations=SETTINGS if record == "hunting" else None, with_deviations=separation is not None,
            name="op1", model="complete_deviations" if record == "hunting" else "paper",
            accuracy={"accuracy_grade": 6, "deviation_fraction": 0.5} if record == "hunting" else None))
    if record == "hunting":
        assert runs[0].attrs["periods_recorded"] == 1190 and runs[0].attrs["deviations"] == 1
    stacked = stack_runs(runs)
    assert stacked.sizes["run"] == 2
    assert ("sideband_amplitude" in stacked) == (record == "hunting")
    assert list(stacked["surface"].values) == ["grade5", "grade6"] and list(stacked["seed"].values) == [0, 1]
    assert stacked.attrs["model"] == runs[0].attrs["model"] and stacked.attrs["operating_point"] == "op1"
    if record == "hunting":  # each run's grade is kept over run
        np.testing.assert_array_equal(stacked["run_accuracy_grade"].values, [6, 6])
    path = tmp_path / "op1.nc"
    write_netcdf(stacked, path)
    for back in (runs_of(stacked), runs_of(read_netcdf(path))):
        assert len(back) == 2
        for one, run in zip(back, runs, strict=True):
            _assert_same_run(one, run)
    # the gather of a stacked file is that of its runs
    summary = dynamics_summary_job(runs)
    again = dynamics_summary_job(runs_of(read_netcdf(path)))
    for name in summary.data_vars:
        np.testing.assert_array_equal(again[name].values, summary[name].values, err_msg=name)
    assert ("sideband_amplitude" in summary) == (record == "hunting")


def test_runs_of_one_job_must_share_their_record():
    import xarray as xr

    from roughgear.stages.dynamics import stack_runs

    with pytest.raises(ValueError, match="no runs to stack"):
        stack_runs([])
    one = xr.Dataset({"v": ("time", np.zeros(3))}, coords={"time": np.arange(3.0)},
                     attrs={"surface": "grade5", "seed": 0, "operating_point": "op1"})
    longer = xr.Dataset({"v": ("time", np.zeros(4))}, coords={"time": np.arange(4.0)},
                        attrs={"surface": "grade6", "seed": 0, "operating_point": "op1"})
    with pytest.raises(ValueError, match="differ in their record length"):
        stack_runs([one, longer])
    other_point = one.assign_attrs(operating_point="op2", surface="grade6")
    with pytest.raises(ValueError, match="differ in their attributes"):
        stack_runs([one, other_point])


def test_a_model_without_maps_is_not_refused_for_the_maps_speeds():
    study = read_config_file(ROOT / "config" / "test" / "config.yaml")
    study["maps"] = dict(study["maps"], speed_rpm=[10.0, 1000.0, 1500.0])
    study["deviations"] = {"hunting_periods": 3}  # 3570 mesh periods: too many samples at 10 rpm
    # the paper's maps at 10 rpm record its periods; complete's hunting record would not
    # fit, but config/test's complete has no maps (maps.enabled = false)
    resolved = _study(study)
    assert not resolved.with_maps("complete")


@pytest.mark.parametrize("path", [ROOT / "config" / "config.yaml", ROOT / "config" / "test" / "config.yaml"],
                         ids=["default", "test"])
def test_the_order_of_the_models_changes_no_home_and_no_reference(path):
    """A study file whose models are written in another order (yaml.safe_dump sorts them)
    is the same study: every shared file has the same home, the reference model is the one
    of the smallest overlay, and every model's slices are the same."""
    from roughgear import slices

    raw = read_config_file(path)
    reordered = copy.deepcopy(raw)
    reordered["models"] = dict(reversed(list(raw["models"].items())))
    first, second = _study(raw), _study(reordered)
    assert first.names == list(reversed(second.names))
    assert first.reference == second.reference == "paper"
    assert first.precedence == second.precedence
    assert slices.grade_effect_parameters(first) == slices.grade_effect_parameters(second)
    for model in first.names:
        for stage in ("surface", "two_flank", "asperities", "contact", "mesh"):
            assert first.owns(stage, model) == second.owns(stage, model), (model, stage)
            for surface, seed in first.realisations(model, specimens=stage != "mesh"):
                assert first.home(stage, model, surface, seed) == second.home(stage, model, surface, seed)
        assert (slices.rule_slice("dynamics", first.model_config(model), operating_point="op1")
                == slices.rule_slice("dynamics", second.model_config(model), operating_point="op1"))


def test_the_model_of_the_smaller_overlay_computes_a_shared_file():
    """complete_deviations extends complete (one value more): complete computes their shared
    contact tree whatever the order; a copy of the paper's model under another name with an
    empty overlay too shares the paper's files, and the earlier name wins the tie."""
    raw = read_config_file(ROOT / "config" / "test" / "config.yaml")
    raw["models"] = {"complete_deviations": raw["models"]["complete_deviations"],
                     "complete": raw["models"]["complete"], "zz_paper": {}, "paper": {}}
    study = _study(raw)
    assert study.precedence == ["paper", "zz_paper", "complete", "complete_deviations"]
    assert study.home("contact", "complete_deviations", "grade5", 0) == "complete"
    assert study.home("contact", "zz_paper", "grade6", 1) == "paper"
    assert not study.owns("contact", "zz_paper") and study.owns("contact", "paper")


def test_the_robustness_variations_are_their_base_with_one_value_changed():
    raw = read_config_file("config/test/config.yaml")
    raw["robustness"] = {"mesh_damping_ratio": [0.03, 0.05], "deviation_fraction": [1.0]}
    study = resolve_study(raw, validate_config(raw), validate_config)
    # every model with deviations: complete_deviations, complete_face
    assert sorted(study.variations) == ["complete_deviations_damping003", "complete_deviations_share100",
                                        "complete_face_damping003", "complete_face_share100"]
    assert not set(study.variations) & set(study.precedence)  # not run by default
    damped = study.model_config("complete_deviations_damping003")
    base = study.model_config("complete_deviations")
    assert damped["dynamics"]["mesh_damping_ratio"] == 0.03 and base["dynamics"]["mesh_damping_ratio"] == 0.05
    assert {k: v for k, v in damped.items() if k not in ("dynamics", "maps")} == \
        {k: v for k, v in base.items() if k not in ("dynamics", "maps")}
    shared = study.model_config("complete_deviations_share100")
    graded = [s for s, v in shared["surfaces"].items() if v.get("accuracy_grade") is not None]
    assert graded and all(shared["surfaces"][s]["deviation_fraction"] == 1.0 for s in graded)
    # the variations read their base's contact and mesh files; the maps are the base's own
    for name, variation in study.variations.items():
        for surface, seed in study.realisations(name):
            assert study.home("mesh", name, surface, seed) == study.home("mesh", variation["base"], surface, seed)
        assert not study.with_maps(name)
    # two values that round to one name are refused, naming the key
    raw["robustness"] = {"mesh_damping_ratio": [0.03, 0.031]}
    with pytest.raises(ConfigError, match=r"config.robustness.mesh_damping_ratio: 0.031 gives the model name "
                                          r"'complete_deviations_damping003'"):
        resolve_study(raw, validate_config(raw), validate_config)
    # a base that is not a model is refused, naming it
    raw["robustness"] = {"models": ["nosuch"]}
    with pytest.raises(ConfigError, match="config.robustness.models: 'nosuch' is not a model"):
        resolve_study(raw, validate_config(raw), validate_config)


def test_a_rechecked_variation_is_the_config_a_full_validation_gives():
    """recheck_config skips the schema pass of a robustness variation: the result must be
    what validate_config gives the same changed config (defaults, numbers and all)."""
    from roughgear.config import recheck_config

    raw = read_config_file("config/test/config.yaml")
    raw["robustness"] = {"mesh_damping_ratio": [0.03, 0.10], "deviation_fraction": [0.25, 1.0]}
    fast = resolve_study(raw, validate_config(raw), validate_config, recheck_config)
    full = resolve_study(raw, validate_config(raw), validate_config)
    # two models with deviations x (two dampings + two shares)
    assert sorted(fast.variations) == sorted(full.variations) and len(fast.variations) == 8
    for name in fast.variations:
        config = dict(fast.model_config(name))
        assert config == dict(full.model_config(name)), name
        again = dict(validate_config(config))
        again.pop("models", None)
        assert again == config, name


def test_extended_contact_is_refused_with_the_update_coupling_before_any_job(raw):
    study = _with(raw, plain={"dynamics": {"extended_contact": True, "coupling": "update"}})
    with pytest.raises(ConfigError, match=r"^config\.models\.plain .*config\.dynamics\.coupling = 'update' with "
                                          r"config\.dynamics\.extended_contact: .*allowed: 'table'"):
        _study(study)
    # complete_relief (config/config.yaml) has it with the table coupling
    assert _study(raw).model_config("complete_relief")["dynamics"]["extended_contact"] is True
    assert _study(raw).model_config("complete_deviations")["dynamics"]["extended_contact"] is False


def test_the_readme_s_own_pair_study_resolves_with_computed_masses_and_its_own_figure_point():
    """config/examples/own_pair.yaml, the README's first own study: valid before any job, the
    gears' masses and inertias those of their solid blanks, Fig. 15 at its first point."""
    import math

    from roughgear.gear.blank import solid_blank

    raw = read_config_file(ROOT / "config" / "examples" / "own_pair.yaml")
    study = _study(raw)
    assert study.names == ["complete_deviations", "complete_relief"]
    config = study.model_config("complete_relief")
    gear = config["gear"]
    density = config["materials"]["case_hardened_steel"]["density"]
    mass, inertia = solid_blank(0.5 * 27 * 3e-3, 15e-3, 25e-3, density)
    assert gear["mass_driving"] == pytest.approx(mass, rel=1e-12)
    assert gear["inertia_driving"] == pytest.approx(inertia, rel=1e-12)
    # a solid disc less its bore: m = rho pi (r^2 - r_b^2) b
    assert mass == pytest.approx(density * math.pi * (0.0405 ** 2 - 0.015 ** 2) * 25e-3, rel=1e-12)
    assert slices.figure_operating_point(config) == "light"
    assert config["dynamics"]["extended_contact"] is True
    assert study.with_modification("complete_relief") and study.with_deviations("complete_deviations")
