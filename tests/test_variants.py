"""Model variants: the two-flank surface, the deviations file, the hunting-period dynamics,
the config's variant checks and the variant rows of the database (in process)."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from roughgear import surface
from roughgear.config import load_config, surface_parameters, validate_config
from roughgear.dynamics import GearSystem, PairSeparation, linear_pair_force_table, quasi_static_mesh
from roughgear.dynamics.deviations import loaded_transmission_error, pair_separation
from roughgear.dynamics.run import hunting_operating_point, static_transmission_error_p2p
from roughgear.errors import ConfigError
from roughgear.gear.geometry import GearPair, gear_geometry
from roughgear.gear.iso1328 import pair_deviations
from roughgear.stages.deviations import deviations_job, separation_from_dataset
from roughgear.stages.surfaces import surface_job, two_flank_surface_job


@pytest.fixture(scope="module")
def config():
    from pathlib import Path

    return load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")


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
    # reference sheet Section 2, the Table 1 pinion (d = 140 mm) at grade 6, to 0.01 um
    pinion = {name: float(ds[f"{name}_tolerance"].sel(gear="driving")) * 1e6 for name in
              ("single_pitch", "total_cumulative_pitch", "total_profile", "profile_form", "profile_slope")}
    assert pinion == pytest.approx({"single_pitch": 9.53, "total_cumulative_pitch": 30.53,
                                    "total_profile": 13.72, "profile_form": 10.62,
                                    "profile_slope": 8.71}, abs=0.005)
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


# --- config ---------------------------------------------------------------------------------


def _with(config, **variants):
    raw = copy.deepcopy(config)
    raw["variants"] = variants
    return raw


@pytest.mark.parametrize("variants, message", [
    ({"x": {"contact_of": "nowhere"}}, r"config.variants.x.contact_of = 'nowhere': allowed: a variant with "
                                       r"a contact of its own \(none configured\)"),
    ({"a": {"flanks": 2}, "b": {"contact_of": "a", "flanks": 1}},
     r"config.variants.b.flanks = 1: not allowed beside contact_of \(the contact is that of variant 'a'\)"),
    ({"a": {"material": "unobtainium"}}, r"config.variants.a.material = 'unobtainium': no such material"),
    ({"a": {"surfaces": ["grade9"]}}, r"config.variants.a.surfaces: 'grade9' is not a surface"),
    ({"a": {"seeds": [7]}}, r"config.variants.a.seeds: 7 is not a realisation of surface 'grade5'; "
                            r"allowed: 0 to 2"),
    ({"a": {"seeds": [0]}, "b": {"contact_of": "a", "seeds": [1]}},
     r"config.variants.b: surface 'grade5' seed 1 has no contact in variant 'a'"),
    ({"paper": {}}, r"config.variants.paper: the name 'paper'"),
])
def test_inconsistent_variants_are_refused_naming_the_key(config, variants, message):
    with pytest.raises(ConfigError, match=message):
        validate_config(_with(config, **variants))


def test_a_variant_with_deviations_needs_the_grade_of_each_of_its_surfaces(config):
    raw = _with(config, d={"deviations": True})
    del raw["surfaces"]["grade6"]["accuracy_grade"]
    with pytest.raises(ConfigError, match=r"config.variants.d.deviations = true: "
                                          r"config.surfaces.grade6.accuracy_grade is not set"):
        validate_config(raw)
    raw["variants"]["d"]["surfaces"] = ["grade5", "grade7"]
    assert validate_config(raw)["variants"]["d"]["surfaces"] == ["grade5", "grade7"]


def test_deviations_need_a_discard_range_that_reaches_a_hunting_period(config):
    raw = _with(config, d={"deviations": True})
    raw["dynamics"] = dict(raw["dynamics"], max_discard_periods=1000)
    with pytest.raises(ConfigError, match=r"config.dynamics.max_discard_periods = 1000: .* allowed: at least 1192"):
        validate_config(raw)
    # a fixed discard is taken as given, as simulate() takes it
    raw["dynamics"]["min_discard_periods"] = 1000
    assert validate_config(raw)["dynamics"]["max_discard_periods"] == 1000


def test_deviations_are_refused_with_the_update_coupling_before_any_job(config):
    raw = _with(config, d={"deviations": True})
    raw["dynamics"] = dict(raw["dynamics"], coupling="update")
    with pytest.raises(ConfigError, match=r"config.dynamics.coupling = 'update': .*allowed: 'table'"):
        validate_config(raw)
    raw["variants"]["d"]["deviations"] = False  # the variants without deviations take any coupling
    assert validate_config(raw)["dynamics"]["coupling"] == "update"
