"""The dynamic-factor, modal, robustness and lubrication tables of the validation stage.

Synthetic dynamics summaries with known values stand in for the dynamics stage; the ISO
6336-1 K_v of each row is the standard's function's own (tested in
tests/gear/test_iso6336_dynamic_factor.py), the closed forms here are the table's
bookkeeping, the linearised modes' torsional limit and the film's scaling.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr

from roughgear.config import load_config
from roughgear.gear.dynamic_factor import iso6336_dynamic_factor
from roughgear.gear.geometry import GearPair, gear_geometry
from roughgear.stages.validation import dynamic_factor_job, modes_job, robustness_job

CONFIG = load_config("config/config.yaml")
GEAR = CONFIG["gear"]
SURFACES = ["grade5", "grade7"]
POINTS = {"op1": (125.0, 2000.0), "op4": (600.0, 1000.0)}


def summary(factor: np.ndarray, rms: np.ndarray, stiffness: float = 8.2e8) -> xr.Dataset:
    dims = ("surface", "seed", "operating_point")
    f_m = np.array([35 * s / 60 for _, s in POINTS.values()])
    return xr.Dataset(
        {"dynamic_factor": (dims, factor), "dynamic_factor_p99": (dims, 0.9 * factor),
         "rms_acceleration": (dims, rms), "peak_to_peak_acceleration": (dims, 5 * rms),
         "mean_mesh_stiffness": (dims, np.full(factor.shape, stiffness)),
         "mesh_frequency": (dims, np.broadcast_to(f_m, factor.shape).copy())},
        coords={"surface": SURFACES, "seed": [0, 1, 2], "operating_point": list(POINTS),
                "torque": ("operating_point", [t for t, _ in POINTS.values()]),
                "speed": ("operating_point", [s for _, s in POINTS.values()])})


def test_the_dynamic_factor_table_is_the_seed_mean_beside_iso_kv():
    rng = np.random.default_rng(1)
    factor = 1.5 + 0.1 * rng.random((2, 3, 2))
    table = dynamic_factor_job({"m": summary(factor, np.ones((2, 3, 2)))}, SURFACES,
                               {"grade5": 5, "grade7": 7}, gear=GEAR,
                               iso={"material": "case_hardened", "allowable_contact_stress": 1.5e9,
                                    "application_factor": 1.0}, conf_level=0.95)
    assert len(table) == 4
    row = table[(table["grade"] == "grade7") & (table["operating_point"] == "op4")].iloc[0]
    assert row["dynamic_factor"] == pytest.approx(factor[1, :, 1].mean(), rel=1e-14)
    assert row["dynamic_factor_p99"] == pytest.approx(0.9 * factor[1, :, 1].mean(), rel=1e-14)
    assert row["ci_low"] < row["dynamic_factor"] < row["ci_high"] and row["n_seeds"] == 3
    geometry = gear_geometry(GearPair.from_section(GEAR))
    kv = iso6336_dynamic_factor(geometry, 7, 600.0, 1000.0, GEAR["inertia_driving"], GEAR["inertia_driven"])
    assert row["iso_kv"] == kv.dynamic_factor and row["iso_speed_range"] == kv.speed_range
    assert row["accuracy_grade"] == 7
    assert row["ratio_to_iso"] == pytest.approx(row["dynamic_factor"] / kv.dynamic_factor, rel=1e-14)
    # a coarser grade has the larger K_v at one operating point
    op1 = table[table["operating_point"] == "op1"].set_index("grade")["iso_kv"]
    assert op1["grade7"] > op1["grade5"] > 1.0


def test_the_modes_approach_the_torsional_mode_with_rigid_bearings_and_name_only_excited_ones():
    k = 8e8
    ds = summary(np.ones((2, 3, 2)), np.ones((2, 3, 2)), stiffness=k)
    rigid = {"bearing_stiffness": 1e14, "bearing_damping_ratio": 0.05, "mesh_damping_ratio": 0.05}
    modes = modes_job({"m": ds}, gear=GEAR, dynamics=rigid, harmonics=5)
    assert len(modes) == 2 * 5
    ip, ig = GEAR["inertia_driving"], GEAR["inertia_driven"]
    geometry = gear_geometry(GearPair.from_section(GEAR))
    rp, rg = geometry.driving.base_radius, geometry.driven.base_radius
    torsional = math.sqrt(k / (ip * ig / (ip * rg**2 + ig * rp**2))) / (2 * math.pi)
    lowest = modes.iloc[0][[f"mode_{i}_Hz" for i in range(1, 6)]].to_numpy(dtype=float)
    shares = modes.iloc[0][[f"mode_{i}_mesh_share" for i in range(1, 6)]].to_numpy(dtype=float)
    torsional_mode = int(np.argmin(np.abs(lowest / torsional - 1)))
    assert abs(lowest[torsional_mode] / torsional - 1) < 1e-5
    assert shares[torsional_mode] > 0.999  # on rigid bearings the mesh spring is all of that mode
    # with the study's bearings, equal in x and y, three modes leave the mesh undeformed and
    # are never named as a harmonic's resonance
    default = modes_job({"m": ds}, gear=GEAR, dynamics=CONFIG["dynamics"], harmonics=5)
    shares = default.iloc[0][[f"mode_{i}_mesh_share" for i in range(1, 6)]].to_numpy(dtype=float)
    assert np.sum(shares < 1e-3) == 3 and shares.max() > 0.9
    assert (default["nearest_mode_mesh_share"] >= 0.01).all()
    row = default.iloc[3]  # op1, 4th harmonic
    line = 4 * 35 * 2000 / 60
    assert row["harmonic_frequency_Hz"] == pytest.approx(line, rel=1e-12)
    assert row["detuning"] == pytest.approx((line - row["nearest_mode_frequency_Hz"]) / row["nearest_mode_frequency_Hz"],
                                            rel=1e-12)


def test_robustness_marks_a_sign_that_flips_and_a_size_that_holds(tmp_path, monkeypatch):
    base = np.array([100.0, 100.0])[:, None, None] + np.zeros((2, 3, 2))
    rng = np.random.default_rng(3)
    noise = 0.1 * rng.standard_normal((2, 3, 2))

    def model(op1_step: float, op4_step: float) -> xr.Dataset:
        rms = base + noise
        rms[1, :, 0] += op1_step
        rms[1, :, 1] += op4_step
        return summary(np.ones((2, 3, 2)), rms)

    summaries = {"dev": model(20.0, 10.0), "dev_damping003": model(30.0, -5.0),
                 "dev_damping010": model(15.0, 12.0)}
    variations = {"dev_damping003": {"base": "dev", "key": "mesh_damping_ratio", "value": 0.03},
                  "dev_damping010": {"base": "dev", "key": "mesh_damping_ratio", "value": 0.10}}
    settings, verdict = robustness_job(summaries, variations, SURFACES, conf_level=0.95,
                                       base_values={"dev": {"mesh_damping_ratio": 0.05}})
    assert len(settings) == 3 * 2
    assert set(settings["value"]) == {0.03, 0.05, 0.10}
    by_point = verdict.set_index("operating_point")
    assert by_point.loc["op1", "sign"] == "holds" and bool(by_point.loc["op1", "size_holds"])  # +15 .. +30 %
    assert by_point.loc["op4", "sign"] == "flips" and not bool(by_point.loc["op4", "size_holds"])
    assert by_point.loc["op4", "least_relative_change"] == pytest.approx(-0.05, abs=0.01)
    assert by_point.loc["op1", "settings"] == 3 and by_point.loc["op1", "n_seeds"] == 3
    # the figure draws one panel per base model with a marker per setting and point
    from roughgear import plotting_validation

    drawn = []
    real_save = plotting_validation._save
    monkeypatch.setattr(plotting_validation, "_save", lambda fig, path, **kw: drawn.append(fig) or real_save(fig, path, **kw))
    plotting_validation.robustness_figure(settings, verdict, tmp_path / "robustness.png")
    assert (tmp_path / "robustness.png").read_bytes()[:4] == b"\x89PNG"
    (ax,) = drawn[0].axes
    assert len(ax.get_xticklabels()) == 2  # the two operating points
    # one seed cannot resolve a sign: unresolved, not holding nor flipping
    one = {name: ds.isel(seed=[0]) for name, ds in summaries.items()}
    _, verdict = robustness_job(one, variations, SURFACES, conf_level=0.95,
                                base_values={"dev": {"mesh_damping_ratio": 0.05}})
    assert verdict.set_index("operating_point").loc["op1", "sign"] == "unresolved"
    with pytest.raises(ValueError, match="no robustness variation"):
        robustness_job({}, {}, SURFACES, conf_level=0.95, base_values={})


def test_the_lubrication_file_scales_with_the_roughness_and_warns_at_full_film(caplog):
    from roughgear.lubrication import gear_film
    from roughgear.stages.lubrication import lubrication_job

    section = {"temperature": 80.0, "viscosity": None, "pressure_viscosity": None, "positions": 21}
    material = CONFIG["materials"]["gear_steel"]
    points = {"op1": {"torque": 125.0, "speed_rpm": 2000.0}}
    ds = lubrication_job({("grade5", 0): 4e-7, ("grade5", 1): 2e-7, ("grade7", 0): 1e-9}, gear=GEAR,
                         material=material, operating_points=points, lubrication=section)
    lam = ds["film_parameter_pitch"].sel(operating_point="op1")
    # lambda ~ 1 / Sq: halving the roughness doubles it
    assert float(lam.sel(surface="grade5", seed=1) / lam.sel(surface="grade5", seed=0)) == pytest.approx(2.0, rel=1e-12)
    assert np.isnan(float(lam.sel(surface="grade7", seed=1)))  # not a realisation
    geometry = gear_geometry(GearPair.from_section(GEAR))
    film = gear_film(geometry, 2000.0, 125.0 / geometry.driving.base_radius, sq_driving=4e-7, sq_driven=4e-7,
                     positions=ds["position"].values, youngs_modulus=material["youngs_modulus"],
                     poisson_ratio=material["poisson_ratio"])
    np.testing.assert_array_equal(ds["film_minimum"].sel(operating_point="op1").values, film.h_min)
    assert float(ds["composite_roughness"].sel(surface="grade5", seed=0)) == pytest.approx(math.sqrt(2) * 4e-7)
    assert "lambda > 3" in caplog.text and "grade7 seed 0 op1" in caplog.text  # a 1 nm finish: full film
    assert ds["film_parameter"].attrs["units"] == "1" and ds["film_minimum"].attrs["units"] == "m"


def test_an_oil_needs_both_its_viscosity_and_its_pressure_coefficient():
    from roughgear.config import read_config_file, validate_config
    from roughgear.errors import ConfigError

    raw = read_config_file("config/test/config.yaml")
    raw["lubrication"] = {"viscosity": 0.02}
    with pytest.raises(ConfigError, match=r"lubrication\.viscosity = 0\.02 without config\.lubrication\.pressure_viscosity"):
        validate_config(raw)
    raw["lubrication"] = {"viscosity": 0.02, "pressure_viscosity": 2e-8, "temperature": 120}
    with pytest.raises(ConfigError, match="temperature"):
        validate_config(raw)
