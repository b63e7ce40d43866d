"""Validation jobs: checks against the paper's tables."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import pandas as pd

from roughgear import surface
from roughgear.io import read_netcdf

__all__ = ["table2_job", "grade_effect_job", "dynamic_factor_job", "modes_job", "robustness_job",
           "read_summaries"]


def read_summaries(paths: Any, required: tuple[str, ...]) -> dict[str, Any]:
    """Model name -> its dynamics summary, read from ``paths`` (the gathers of several models:
    grade effect, dynamic factor, robustness), each checked for the variables ``required``."""
    summaries = {}
    for path in paths:
        summary = read_netcdf(path, required=required)
        summaries[str(summary.attrs["model"])] = summary
    return summaries


def table2_job(surfaces: Mapping[str, Mapping[str, Any]], realisations: int,
               base_seed: int) -> pd.DataFrame:
    """Paper Table 2 check: simulated Ra over many realisations against the measured Ra.

    Parameters
    ----------
    surfaces : mapping
        Surface name to resolved parameters; only surfaces with ``Ra_measured`` are listed.
    realisations : int
        Seeds 0 .. realisations-1 per surface (the first ones are the pipeline's surfaces).
    base_seed : int
        Config ``base_seed``.

    Returns
    -------
    pandas.DataFrame
        Columns ``surface, fractal_dimension, fractal_roughness_m, Ra_measured_m,
        Ra_simulated_mean_m, Ra_simulated_sd_m, relative_error`` with relative_error =
        (mean simulated - measured) / measured.
    """
    rows = []
    for name, params in surfaces.items():
        if params.get("Ra_measured") is None:
            continue
        spec = surface.SurfaceSpec.from_parameters(params)
        ra = surface.realisation_ra(spec, base_seed, range(realisations))
        measured = float(params["Ra_measured"])
        rows.append({
            "surface": name,
            "fractal_dimension": spec.fractal_dimension,
            "fractal_roughness_m": spec.fractal_roughness,
            "Ra_measured_m": measured,
            "Ra_simulated_mean_m": float(ra.mean()),
            "Ra_simulated_sd_m": float(ra.std(ddof=1)),
            "relative_error": float((ra.mean() - measured) / measured),
        })
    return pd.DataFrame(rows, columns=[
        "surface", "fractal_dimension", "fractal_roughness_m", "Ra_measured_m",
        "Ra_simulated_mean_m", "Ra_simulated_sd_m", "relative_error",
    ])


def grade_effect_job(summaries: Mapping[str, Any], grades: list[str], splits: list[list[str]], *,
                     harmonics: int, conf_level: float) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The grade effect per model: statistics per grade, and the finest-to-coarsest change.

    Parameters
    ----------
    summaries : mapping of str to xarray.Dataset
        Model name -> its dynamics summary.
    grades : list of str
        The graded surfaces, finest grade first.
    splits : list of [str, str]
        (model without deviations, model with them) pairs sharing one contact: the
        change of the second is split into the roughness part (the first's change) and the
        deviations' part.
    harmonics : int
        Mesh harmonics reported.
    conf_level : float
        Confidence level of the intervals over seeds.

    Returns
    -------
    effect : pandas.DataFrame
        :func:`roughgear.grade_effect.grade_statistics` (``grade_effect.csv``).
    change : pandas.DataFrame
        :func:`roughgear.grade_effect.grade_change` from ``grades[0]`` to ``grades[-1]``,
        with the columns ``roughness_model``, ``roughness_part``, ``deviation_part`` and
        ``deviation_share`` of
        :func:`roughgear.grade_effect.grade_change_split` for the split models
        (``grade_change.csv``).
    """
    from roughgear import grade_effect

    effect = grade_effect.grade_statistics(summaries, grades, harmonics=harmonics,
                                           conf_level=conf_level)
    change = grade_effect.grade_change(summaries, grades[0], grades[-1], harmonics=harmonics,
                                       conf_level=conf_level)
    change.insert(1, "from_grade", grades[0])
    change.insert(2, "to_grade", grades[-1])
    parts = [grade_effect.grade_change_split(change, roughness=a, complete=b) for a, b in splits]
    if parts:
        split = pd.concat(parts, ignore_index=True)[
            ["model", "operating_point", "metric", "roughness_model", "roughness_part", "deviation_part",
             "deviation_share"]]
        change = change.merge(split, on=["model", "operating_point", "metric"], how="left")
    else:
        change = change.assign(roughness_model="", roughness_part=float("nan"), deviation_part=float("nan"),
                               deviation_share=float("nan"))
    return effect, change


def dynamic_factor_job(summaries: Mapping[str, Any], grades: list[str], accuracy: Mapping[str, int], *,
                       gear: Mapping[str, Any], iso: Mapping[str, Any],
                       conf_level: float) -> pd.DataFrame:
    """The simulated dynamic factor of every model beside ISO 6336-1:2019 Method B's K_v.

    The simulation's dynamic factor is the largest dynamic mesh force of a run over the
    static force T_p / r_bp, over the whole record
    (:class:`roughgear.dynamics.signals.MeshForceFactors`); its mean over seeds and Student-t
    interval are :func:`roughgear.grade_effect.grade_statistics`'. K_v is the standard's for
    the surface's accuracy grade at the operating point's torque and speed
    (:func:`roughgear.gear.dynamic_factor.iso6336_dynamic_factor`), the gear pair's inertias
    and the running-in material of ``iso``.

    Parameters
    ----------
    summaries : mapping of str to xarray.Dataset
        Model name -> its dynamics summary.
    grades : list of str
        The graded surfaces, finest first.
    accuracy : mapping of str to int
        Surface -> its ISO 1328-1 accuracy grade.
    gear : mapping
        The study's ``gear`` section (geometry, inertias).
    iso : mapping
        ``material``, ``allowable_contact_stress`` (Pa) and ``application_factor`` of
        ``validation.iso6336``.
    conf_level : float
        Confidence level of the intervals over seeds.

    Returns
    -------
    pandas.DataFrame
        One row per (model, grade, operating point): model, grade, accuracy_grade,
        operating_point, torque_Nm, speed_rpm, n_seeds, dynamic_factor (mean over seeds),
        ci_low, ci_high, dynamic_factor_p99, iso_kv, iso_speed_range, iso_resonance_ratio,
        iso_method_b_recommended, iso_low_load, ratio_to_iso (simulated mean / K_v).
    """
    from roughgear import grade_effect
    from roughgear.gear.dynamic_factor import iso6336_dynamic_factor
    from roughgear.gear.geometry import GearPair, gear_geometry

    geometry = gear_geometry(GearPair.from_section(gear))
    stats = grade_effect.grade_statistics(summaries, grades, harmonics=0, conf_level=conf_level)
    keys = ["model", "grade", "operating_point"]
    mean = stats[stats["metric"] == "dynamic_factor"].set_index(keys)
    p99 = stats[stats["metric"] == "dynamic_factor_p99"].set_index(keys)["mean"]
    rows = []
    iso_cache: dict[tuple[int, float, float], Any] = {}
    for key, row in mean.iterrows():
        model, grade, point = key
        torque, speed = float(row["torque_Nm"]), float(row["speed_rpm"])
        index = (int(accuracy[grade]), torque, speed)
        if index not in iso_cache:
            iso_cache[index] = iso6336_dynamic_factor(
                geometry, index[0], torque, speed, float(gear["inertia_driving"]),
                float(gear["inertia_driven"]), application_factor=float(iso["application_factor"]),
                material=str(iso["material"]),
                allowable_contact_stress_N_per_mm2=float(iso["allowable_contact_stress"]) / 1e6)
        kv = iso_cache[index]
        rows.append({
            "model": model, "grade": grade, "accuracy_grade": index[0], "operating_point": point,
            "torque_Nm": torque, "speed_rpm": speed, "n_seeds": int(row["n_seeds"]),
            "dynamic_factor": float(row["mean"]), "ci_low": float(row["ci_low"]),
            "ci_high": float(row["ci_high"]), "dynamic_factor_p99": float(p99.loc[key]),
            "iso_kv": kv.dynamic_factor, "iso_speed_range": kv.speed_range,
            "iso_resonance_ratio": kv.resonance_ratio,
            "iso_method_b_recommended": int(kv.method_b_recommended), "iso_low_load": int(kv.low_load),
            "ratio_to_iso": float(row["mean"]) / kv.dynamic_factor,
        })
    return pd.DataFrame(rows)


def modes_job(summaries: Mapping[str, Any], *, gear: Mapping[str, Any], dynamics: Mapping[str, Any],
              harmonics: int, least_mesh_share: float = 0.01) -> pd.DataFrame:
    """The linearised natural frequencies at each operating point beside the mesh harmonics.

    Per model and operating point, the undamped modes of the 6-DOF model of paper Eq. 13
    linearised at the record's mean tangent mesh stiffness k (its mean over the surfaces
    and seeds of the model's summary): K phi = omega^2 M phi with K = K_b + k b b^T
    (:func:`roughgear.dynamics.linearised_matrices`). A mode is excited by the mesh in the
    measure of its share of strain energy in the mesh spring, k (b . phi)^2 / phi^T K phi:
    with equal bearings in x and y, three of the five elastic modes do not move the mesh
    at all (share 0) and no mesh harmonic can drive them. For each mesh harmonic k f_m the
    nearest mode among those with a share of at least ``least_mesh_share`` is named, with the
    harmonic's distance from it, (k f_m - f_mode) / f_mode: a line within a few per cent
    of such a mode is resonant.

    Returns
    -------
    pandas.DataFrame
        One row per (model, operating point, harmonic): model, operating_point, torque_Nm,
        speed_rpm, mean_mesh_stiffness_N_per_m, harmonic, harmonic_frequency_Hz,
        nearest_mode, nearest_mode_frequency_Hz, nearest_mode_mesh_share, detuning, and
        mode_1_Hz .. mode_5_Hz with mode_1_mesh_share .. mode_5_mesh_share (the five
        elastic modes, ascending).
    """
    import math

    import numpy as np
    import scipy.linalg

    from roughgear.dynamics import GearSystem, linear_pair_force_table, linearised_matrices
    from roughgear.gear.geometry import GearPair, gear_geometry

    geometry = gear_geometry(GearPair.from_section(gear))
    positions = np.linspace(geometry.s_A, geometry.s_E, 3)
    rows = []
    for model, summary in summaries.items():
        for point in summary["operating_point"].values.astype(str):
            at_point = summary.sel(operating_point=point)
            k = float(np.nanmean(at_point["mean_mesh_stiffness"].values))
            f_m = float(np.nanmean(at_point["mesh_frequency"].values))
            torque = float(at_point["torque"])
            # the linearised model needs only the masses, bearings and coupling: a linear
            # pair law of the mean stiffness stands in for the tables
            system = GearSystem(
                geometry=geometry, pair_force=linear_pair_force_table(positions, np.full(3, k), 1e-4),
                torque_driving=torque, mass_driving=float(gear["mass_driving"]),
                inertia_driving=float(gear["inertia_driving"]), mass_driven=float(gear["mass_driven"]),
                inertia_driven=float(gear["inertia_driven"]),
                bearing_stiffness=float(dynamics["bearing_stiffness"]),
                bearing_damping_ratio=float(dynamics["bearing_damping_ratio"]),
                mesh_damping_ratio=float(dynamics["mesh_damping_ratio"]))
            mass, _, stiffness = linearised_matrices(system, k)
            eigenvalues, shapes = scipy.linalg.eigh(stiffness, mass)
            eigenvalues, shapes = eigenvalues[1:], shapes[:, 1:]  # the first: the rigid rotation
            modes = np.sqrt(np.clip(eigenvalues, 0.0, None)) / (2.0 * math.pi)
            b = system.coupling_vector
            share = np.array([k * float(b @ phi) ** 2 / float(phi @ stiffness @ phi) for phi in shapes.T])
            excited = np.flatnonzero(share >= least_mesh_share)
            for order in range(1, harmonics + 1):
                line = order * f_m
                nearest = int(excited[np.argmin(np.abs(modes[excited] - line))])
                rows.append({
                    "model": model, "operating_point": point, "torque_Nm": torque,
                    "speed_rpm": float(at_point["speed"]), "mean_mesh_stiffness_N_per_m": k,
                    "harmonic": order, "harmonic_frequency_Hz": line, "nearest_mode": nearest + 1,
                    "nearest_mode_frequency_Hz": float(modes[nearest]),
                    "nearest_mode_mesh_share": float(share[nearest]),
                    "detuning": float((line - modes[nearest]) / modes[nearest]),
                    **{f"mode_{i + 1}_Hz": float(f) for i, f in enumerate(modes)},
                    **{f"mode_{i + 1}_mesh_share": float(x) for i, x in enumerate(share)}})
    return pd.DataFrame(rows)


def robustness_job(summaries: Mapping[str, Any], variations: Mapping[str, Mapping[str, Any]],
                   grades: list[str], *, conf_level: float,
                   base_values: Mapping[str, Mapping[str, float]]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Does the grade effect hold over the assumed values? One value changed at a time.

    For each base model and each of its variations (the base with one assumed value
    changed: :attr:`roughgear.study.Study.variations`) the RMS change from the finest to the
    coarsest grade (:func:`roughgear.grade_effect.grade_change`, paired by seed), and per
    (base model, operating point) whether its sign and size hold over every value tried:
    the sign holds when every setting's change has the base's sign and its seed interval
    excludes zero, it flips when a setting's change has the other sign, and it is unresolved
    otherwise (one seed, or an interval that includes zero: the seeds cannot tell); the size
    holds when the sign holds and every setting's relative change lies within a factor of 2
    of the base's.

    Parameters
    ----------
    summaries : mapping of str to xarray.Dataset
        Dynamics summaries of the base models and of every variation.
    variations : mapping of str to mapping
        Variation name -> ``base``, ``key``, ``value``.
    grades : list of str
        The graded surfaces, finest first.
    conf_level : float
        Confidence level of the intervals over seeds.
    base_values : mapping of str to mapping
        Base model -> its own value of each varied key.

    Returns
    -------
    settings : pandas.DataFrame
        One row per (base model, key, value, operating point): model (the variation's or the
        base's name), base_model, key, value, operating_point, torque_Nm, speed_rpm,
        change_m_s2, ci_low_m_s2, ci_high_m_s2, relative_change, resolved, n_seeds.
    verdict : pandas.DataFrame
        One row per (base model, operating point): base_model, operating_point, torque_Nm,
        speed_rpm, n_seeds, base_relative_change, least_relative_change,
        largest_relative_change, sign (``holds``, ``flips``, ``unresolved``), size_holds,
        settings (how many were compared).

    Raises
    ------
    ValueError
        If there is no variation to compare.
    """
    import numpy as np

    from roughgear import grade_effect

    rows = []
    bases = sorted({v["base"] for v in variations.values()})
    for base in bases:
        members = [(base, key, float(base_values[base][key]))
                   for key in sorted({v["key"] for v in variations.values() if v["base"] == base})]
        members += [(name, v["key"], float(v["value"])) for name, v in sorted(variations.items())
                    if v["base"] == base]
        for model, key, value in members:
            change = grade_effect.grade_change({model: summaries[model]}, grades[0], grades[-1],
                                               harmonics=0, conf_level=conf_level)
            change = change[change["metric"] == "rms_acceleration"]
            for _, r in change.iterrows():
                rows.append({"model": model, "base_model": base, "key": key, "value": value,
                             "operating_point": r["operating_point"], "torque_Nm": r["torque_Nm"],
                             "speed_rpm": r["speed_rpm"], "change_m_s2": r["change"],
                             "ci_low_m_s2": r["ci_low"], "ci_high_m_s2": r["ci_high"],
                             "relative_change": r["relative_change"], "resolved": bool(r["resolved"]),
                             "n_seeds": int(r["n_seeds"])})
    if not rows:
        raise ValueError("no robustness variation to compare: the study has no model with deviations "
                         "(or config robustness lists no value other than the base's)")
    settings = pd.DataFrame(rows).drop_duplicates(["model", "key", "operating_point"])
    verdict = []
    for (base, point), group in settings.groupby(["base_model", "operating_point"], sort=False):
        own = float(group[group["model"] == base]["relative_change"].iloc[0])
        finite = group[np.isfinite(group["relative_change"].to_numpy(dtype=float))]
        rel = finite["relative_change"].to_numpy(dtype=float)
        flips = bool(np.any(np.sign(rel) != np.sign(own)))
        resolved = len(finite) == len(group) and bool(group["resolved"].all())
        sign = "flips" if flips else "holds" if resolved else "unresolved"
        size = sign == "holds" and bool(np.all((rel / own <= 2.0) & (rel / own >= 0.5)))
        first = group.iloc[0]
        verdict.append({"base_model": base, "operating_point": point, "torque_Nm": first["torque_Nm"],
                        "speed_rpm": first["speed_rpm"], "n_seeds": int(first["n_seeds"]),
                        "base_relative_change": own,
                        "least_relative_change": float(rel.min()) if rel.size else np.nan,
                        "largest_relative_change": float(rel.max()) if rel.size else np.nan,
                        "sign": sign, "size_holds": size,
                        "settings": int(group["model"].nunique())})
    return settings.reset_index(drop=True), pd.DataFrame(verdict)
