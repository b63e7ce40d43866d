"""Sensitivity maps of the paper's Sec. 4 (Figs. 20-22), computed in jobs grouped by surface.

Around a base point (T, S, D, G) the maps vary torque, speed, D and G. At fixed D, seed
and grid, Eq. 1 surfaces that differ only in G are scaled copies of one another
(z proportional to G^(D-2)), so their peaks and basins are the same: one job per (D, seed)
generates one surface and one asperity catalogue and derives every G of the grid from it
by scaling (:meth:`roughgear.asperity.AsperityCatalogue.scaled`). For each (D, G) it
builds the contact curve of the dynamics' contact model, the mesh table and the dynamics
runs that the maps need:

- every (D, G): the base operating point (Fig. 21e, Fig. 22);
- G = G_base (every D) and D = D_base (every G): the torque sweep at the base speed and the
  speed sweep at the base torque (Figs. 21a-d);
- D = D_base, G = G_base: the mesh stiffness over a few mesh periods for every torque,
  speed, and (at the base point) every D and G (Fig. 20).

A gather job assembles the part files into ``fig20.nc``, ``fig21.nc`` and ``fig22.nc``
(mean and spread over seeds), the sensitivity ranking and the machining-grade
recommendation.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd
import xarray as xr

from roughgear import asperity, surface
from roughgear.contact.proposed import approach_levels, proposed_curve
from roughgear.io import check_finite, provenance_attributes
from roughgear.stages.contact import (
    evaluate_traditional,
    material_from_parameters,
    traditional_parameters,
)
from roughgear.stages.dynamics import dynamics_job
from roughgear.stages.mesh import mesh_job
from roughgear.stages.surfaces import surface_height, surface_spec

__all__ = ["map_part_job", "maps_gather_job", "point_dynamics", "point_tables", "recommendation_table",
           "sensitivity_table"]

SWEEPS = ("torque", "speed")

COORDINATE_ATTRS = {
    "fractal_dimension": {"units": "1", "long_name": "fractal dimension D3"},
    "fractal_roughness": {"units": "m", "long_name": "fractal roughness G3"},
    "torque": {"units": "N m", "long_name": "driving torque"},
    "speed": {"units": "rpm", "long_name": "driving speed"},
    "seed": {"units": "1", "long_name": "realisation"},
    "time": {"units": "s", "long_name": "time in the steady-state record"},
}


def _contact_dataset(cat: asperity.AsperityCatalogue, *, model: str, material: Mapping[str, float],
                     contact: Mapping[str, Any], spec: surface.SurfaceSpec, eq5_factor: int) -> xr.Dataset:
    """A minimal stage-3 dataset (load, stiffness of one model) for the mesh job."""
    mat = material_from_parameters(material)
    flats = approach_levels(float(cat.height[0]), int(contact["levels"]), float(contact["first_approach_fraction"]))
    curve = proposed_curve(cat, mat, flats, eq5_factor=eq5_factor, plastic_stiffness=contact["plastic_stiffness"])
    stiffness = curve.stiffness
    if model == "traditional":
        name, params = traditional_parameters(
            contact["traditional"]["variant"], surface_dimension=spec.fractal_dimension,
            surface_roughness=spec.fractal_roughness, sample_length=spec.sample_length, spacing=spec.spacing,
            gamma=spec.gamma, material=mat, plastic_stiffness=contact["plastic_stiffness"],
            elastic_stiffness=contact["traditional"]["elastic_stiffness"])
        stiffness, _ = evaluate_traditional(name, params, curve.load, curve.nominal_area)
    ds = xr.Dataset(
        {"load": (("model", "level"), curve.load[None, :], {"units": "N", "long_name": "load"}),
         "stiffness": (("model", "level"), stiffness[None, :], {"units": "N m-1", "long_name": "stiffness"})},
        coords={"model": ("model", [model], {"units": "1", "long_name": "contact model"})},
    )
    ds.attrs.update(nominal_area=curve.nominal_area, patch_area=curve.patch_area)
    return ds


def point_tables(catalogue: asperity.AsperityCatalogue, spec: surface.SurfaceSpec, *, model: str,
                 material: Mapping[str, float], contact: Mapping[str, Any], eq5_factor: int,
                 gear: Mapping[str, Any], mesh_params: Mapping[str, Any], surface_name: str,
                 seed: int) -> xr.Dataset:
    """Mesh-stiffness tables of one map point: contact curve of ``model`` -> stage-4 tables.

    Parameters
    ----------
    catalogue : AsperityCatalogue
        Asperity catalogue of the point's surface (G already applied, e.g. by scaling).
    spec : SurfaceSpec
        The point's surface specification (D3, G3, L, grid).
    model : str
        Contact model of the dynamics (``proposed``, ``traditional``, ``hertz``).
    material, contact, gear, mesh_params : mapping
        Config slices of the contact and mesh stages.
    eq5_factor : int
        Factor of Eq. 5.
    surface_name : str
        Label recorded in the tables' attributes.
    seed : int
        Realisation, recorded in the tables' attributes.

    Returns
    -------
    xarray.Dataset
        The stage-4 tables of ``model`` only (:func:`roughgear.stages.mesh.mesh_job`).
    """
    curves = _contact_dataset(catalogue, model=model, material=material, contact=contact, spec=spec,
                              eq5_factor=eq5_factor)
    curves.attrs.update(surface=surface_name, seed=seed)
    return mesh_job(curves, gear=gear, material=material, mesh_params=mesh_params,
                    sample_length=spec.sample_length, models=(model,))


def point_dynamics(tables: xr.Dataset, *, torque: float, speed_rpm: float, gear: Mapping[str, Any],
                   dynamics: Mapping[str, Any]) -> xr.Dataset:
    """Steady-state dynamics of one map point at (``torque`` N m, ``speed_rpm``).

    Returns
    -------
    xarray.Dataset
        :func:`roughgear.stages.dynamics.dynamics_job` output; ``max_mesh_stiffness``
        (N m-1) and ``rms_acceleration`` (m s-2) are the map metrics.
    """
    return dynamics_job(tables, gear=gear, dynamics=dynamics,
                        operating_point={"torque": float(torque), "speed_rpm": float(speed_rpm)},
                        name=f"T{torque:g}_S{speed_rpm:g}")


def map_part_job(*, dimension_index: int, seed: int, base_seed: int, maps: Mapping[str, Any],
                 surface_params: Mapping[str, Any], eq5_factor: int, material: Mapping[str, float],
                 contact: Mapping[str, Any], gear: Mapping[str, Any], mesh_params: Mapping[str, Any],
                 dynamics: Mapping[str, Any]) -> xr.Dataset:
    """All map quantities of one fractal dimension and seed (every G of the grid).

    Parameters
    ----------
    dimension_index : int
        Index of D in ``maps["fractal_dimension"]``.
    seed : int
        Realisation.
    base_seed : int
        Config ``base_seed``.
    maps : mapping
        The config's ``maps`` section (grids, base point, Fig. 20 periods).
    surface_params : mapping
        Resolved surface parameters of the map surfaces (grid, L, M, gamma, L_s).
    eq5_factor : int
        Factor of Eq. 5.
    material, contact, gear, mesh_params, dynamics : mapping
        Config slices of the contact, mesh and dynamics stages.

    Returns
    -------
    xarray.Dataset
        Over ``fractal_roughness``: ``rms_acceleration``, ``peak_to_peak_acceleration``,
        ``max_mesh_stiffness`` at the base operating point; over (sweep value,
        ``fractal_roughness``) the same for the torque and speed sweeps (NaN where a map
        does not need them); ``mesh_stiffness_trace`` for Fig. 20.
    """
    dimensions = [float(d) for d in maps["fractal_dimension"]]
    roughness = np.asarray(maps["fractal_roughness"], dtype=np.float64)
    base = maps["base"]
    dimension = dimensions[dimension_index]
    is_base_dimension = np.isclose(dimension, base["fractal_dimension"])
    base_g = int(np.argmin(np.abs(np.log(roughness / base["fractal_roughness"]))))
    reference = dict(surface_params, fractal_dimension=dimension, fractal_roughness=float(roughness[0]))
    spec0 = surface_spec(reference)
    catalogue0 = asperity.build_catalogue(surface_height(spec0, base_seed, seed), spec0.spacing)
    torques = np.asarray(maps["torque"], dtype=np.float64)
    speeds = np.asarray(maps["speed_rpm"], dtype=np.float64)
    n_g = roughness.size
    metrics = ("rms_acceleration", "peak_to_peak_acceleration", "max_mesh_stiffness")
    at_base = {m: np.full(n_g, np.nan) for m in metrics}
    sweep = {(axis, m): np.full((len(values), n_g), np.nan)
             for axis, values in (("torque", torques), ("speed", speeds)) for m in metrics}
    periods = int(maps["fig20_mesh_periods"])
    f_base = float(gear["teeth_driving"]) * float(base["speed_rpm"]) / 60.0
    rate = float(dynamics["output_rate"])
    n_trace = int(round(periods / f_base * rate))
    trace_torque = np.full((torques.size, n_trace), np.nan)
    trace_speed = np.full((speeds.size, n_trace), np.nan)
    trace_g = np.full((n_g, n_trace), np.nan)
    trace_base = np.full(n_trace, np.nan)
    model = dynamics["contact_model"]
    for j, g in enumerate(roughness):
        spec = surface_spec(dict(reference, fractal_roughness=float(g)))
        catalogue = catalogue0.scaled((g / roughness[0]) ** (dimension - 2.0))
        tables = point_tables(catalogue, spec, model=model, material=material, contact=contact,
                              eq5_factor=eq5_factor, gear=gear, mesh_params=mesh_params,
                              surface_name=f"map_D{dimension_index}_G{j}", seed=seed)

        def run(torque: float, speed: float) -> xr.Dataset:
            return point_dynamics(tables, torque=torque, speed_rpm=speed, gear=gear, dynamics=dynamics)

        result = run(base["torque"], base["speed_rpm"])
        for m in metrics:
            at_base[m][j] = float(result[m])
        if j == base_g:
            trace_base = _trace(result, n_trace)
        if is_base_dimension:
            trace_g[j] = _trace(result, n_trace)
        if j == base_g or is_base_dimension:
            for axis, values in (("torque", torques), ("speed", speeds)):
                for i, value in enumerate(values):
                    torque = value if axis == "torque" else base["torque"]
                    speed = value if axis == "speed" else base["speed_rpm"]
                    out = run(torque, speed)
                    for m in metrics:
                        sweep[(axis, m)][i, j] = float(out[m])
                    if j == base_g and is_base_dimension:
                        (trace_torque if axis == "torque" else trace_speed)[i] = _trace(out, n_trace)
    units = {"rms_acceleration": "m s-2", "peak_to_peak_acceleration": "m s-2", "max_mesh_stiffness": "N m-1"}
    data: dict[str, Any] = {}
    nan_ok = {"valid_nan": "yes"}
    for m in metrics:
        data[m] = ("fractal_roughness", at_base[m], {"units": units[m], "long_name": f"{m.replace('_', ' ')} at the base operating point", **nan_ok})
        for axis in SWEEPS:
            data[f"{m}_{axis}_sweep"] = ((axis, "fractal_roughness"), sweep[(axis, m)],
                                         {"units": units[m], "long_name": f"{m.replace('_', ' ')} over the {axis} sweep", **nan_ok})
    trace_attrs = {"units": "N m-1", "long_name": "tangent mesh stiffness of the dynamic run", **nan_ok}
    data["trace_base"] = ("time", trace_base, trace_attrs)
    data["trace_torque"] = (("torque", "time"), trace_torque, trace_attrs)
    data["trace_speed"] = (("speed", "time"), trace_speed, trace_attrs)
    data["trace_roughness"] = (("fractal_roughness", "time"), trace_g, trace_attrs)
    ds = xr.Dataset(data, coords={
        "fractal_roughness": ("fractal_roughness", roughness, {"units": "m", "long_name": "fractal roughness G3"}),
        "torque": ("torque", torques, {"units": "N m", "long_name": "driving torque"}),
        "speed": ("speed", speeds, {"units": "rpm", "long_name": "driving speed"}),
        "time": ("time", np.arange(n_trace) / rate, {"units": "s", "long_name": "time in the steady-state record"}),
    })
    ds = ds.expand_dims(fractal_dimension=[dimension], seed=[seed])
    ds["fractal_dimension"].attrs.update(units="1", long_name="fractal dimension D3")
    ds["seed"].attrs.update(units="1", long_name="realisation")
    ds.attrs.update(provenance_attributes(f"sensitivity map part D = {dimension:g} seed {seed}", {"maps": dict(maps)}))
    check_finite(ds, f"maps D = {dimension:g} seed {seed}")
    return ds


def _trace(result: xr.Dataset, n: int) -> np.ndarray:
    values = result["mesh_stiffness"].values[:n]
    out = np.full(n, np.nan)
    out[: values.size] = values
    return out


def maps_gather_job(parts: Sequence[xr.Dataset], maps: Mapping[str, Any]) -> dict[str, xr.Dataset]:
    """The datasets of Figs. 20, 21 and 22 from the part files (mean and spread over seeds)."""
    whole = xr.combine_by_coords(list(parts), combine_attrs="override")
    base = maps["base"]
    d0 = float(whole["fractal_dimension"].sel(fractal_dimension=base["fractal_dimension"], method="nearest"))
    g0 = float(whole["fractal_roughness"].sel(fractal_roughness=base["fractal_roughness"], method="nearest"))

    def stats(da: xr.DataArray, name: str, out: dict) -> None:
        out[f"{name}_seeds"] = da
        out[name] = da.mean("seed")
        out[f"{name}_sd"] = da.std("seed", ddof=1) if da.sizes["seed"] > 1 else xr.zeros_like(da.mean("seed"))
        for key in (name, f"{name}_sd", f"{name}_seeds"):
            out[key].attrs = dict(da.attrs)
        out[f"{name}_sd"].attrs["long_name"] = "standard deviation over seeds of " + da.attrs.get("long_name", name)

    fig21: dict[str, xr.DataArray] = {}
    k = "max_mesh_stiffness"
    stats(whole[f"{k}_torque_sweep"].sel(fractal_roughness=g0, drop=True), "max_mesh_stiffness_torque_D", fig21)
    stats(whole[f"{k}_torque_sweep"].sel(fractal_dimension=d0, drop=True), "max_mesh_stiffness_torque_G", fig21)
    stats(whole[f"{k}_speed_sweep"].sel(fractal_roughness=g0, drop=True), "max_mesh_stiffness_speed_D", fig21)
    stats(whole[f"{k}_speed_sweep"].sel(fractal_dimension=d0, drop=True), "max_mesh_stiffness_speed_G", fig21)
    stats(whole[k], "max_mesh_stiffness_G_D", fig21)
    fig22: dict[str, xr.DataArray] = {}
    stats(whole["rms_acceleration"], "rms_acceleration", fig22)
    stats(whole["peak_to_peak_acceleration"], "peak_to_peak_acceleration", fig22)
    fig20: dict[str, xr.DataArray] = {}
    stats(whole["trace_torque"].sel(fractal_dimension=d0, drop=True), "mesh_stiffness_torque", fig20)
    stats(whole["trace_speed"].sel(fractal_dimension=d0, drop=True), "mesh_stiffness_speed", fig20)
    stats(whole["trace_base"].sel(fractal_roughness=g0, drop=True) if "fractal_roughness" in whole["trace_base"].dims
          else whole["trace_base"], "mesh_stiffness_dimension", fig20)
    stats(whole["trace_roughness"].sel(fractal_dimension=d0, drop=True), "mesh_stiffness_roughness", fig20)
    # sweeps of RMS and peak-to-peak too, for the sensitivity ranking
    for m in ("rms_acceleration",):
        stats(whole[f"{m}_torque_sweep"].sel(fractal_roughness=g0, fractal_dimension=d0, drop=True), f"{m}_torque", fig22)
        stats(whole[f"{m}_speed_sweep"].sel(fractal_roughness=g0, fractal_dimension=d0, drop=True), f"{m}_speed", fig22)
    out = {}
    for name, variables in (("fig20", fig20), ("fig21", fig21), ("fig22", fig22)):
        ds = xr.Dataset(variables)
        for coord in ds.coords:
            ds[coord].attrs = dict(COORDINATE_ATTRS[coord])
        ds.attrs.update(provenance_attributes(f"sensitivity map {name} (paper Sec. 4)", {"maps": dict(maps)}))
        ds.attrs.update(base_torque=float(base["torque"]), base_speed_rpm=float(base["speed_rpm"]),
                        base_fractal_dimension=d0, base_fractal_roughness=g0)
        out[name] = ds
    return out


def _relative_change(values: np.ndarray) -> float:
    values = np.asarray(values, dtype=np.float64)
    return float((np.nanmax(values) - np.nanmin(values)) / np.nanmean(values))


def sensitivity_table(fig21: xr.Dataset, fig22: xr.Dataset) -> pd.DataFrame:
    """Relative change (max - min) / mean of the maximum mesh stiffness and of the RMS
    acceleration across each parameter's range, the others at the base point; ranked by
    the mesh-stiffness change (the paper's sensitivity ranking)."""
    d0, g0 = fig21.attrs["base_fractal_dimension"], fig21.attrs["base_fractal_roughness"]
    rows = [
        ("torque", fig21["max_mesh_stiffness_torque_D"].sel(fractal_dimension=d0), fig22["rms_acceleration_torque"]),
        ("speed", fig21["max_mesh_stiffness_speed_D"].sel(fractal_dimension=d0), fig22["rms_acceleration_speed"]),
        ("fractal_dimension", fig21["max_mesh_stiffness_G_D"].sel(fractal_roughness=g0), fig22["rms_acceleration"].sel(fractal_roughness=g0)),
        ("fractal_roughness", fig21["max_mesh_stiffness_G_D"].sel(fractal_dimension=d0), fig22["rms_acceleration"].sel(fractal_dimension=d0)),
    ]
    units = {"torque": "N m", "speed": "rpm", "fractal_dimension": "1", "fractal_roughness": "m"}
    table = pd.DataFrame([{
        "parameter": name, "unit": units[name],
        "range_low": float(k[k.dims[0]].min()), "range_high": float(k[k.dims[0]].max()),
        "max_mesh_stiffness_relative_change": _relative_change(k.values),
        "rms_acceleration_relative_change": _relative_change(r.values),
    } for name, k, r in rows])
    table["rank_by_mesh_stiffness"] = table["max_mesh_stiffness_relative_change"].rank(ascending=False).astype(int)
    table["rank_by_rms"] = table["rms_acceleration_relative_change"].rank(ascending=False).astype(int)
    return table.sort_values("rank_by_mesh_stiffness").reset_index(drop=True)


def recommendation_table(fig22: xr.Dataset, *, metric: str, margin: float, sample_length: float,
                         gamma: float, n_max: int) -> pd.DataFrame:
    """Machining-grade recommendation: the roughest (D, G) whose mean ``metric`` stays
    within ``margin`` (relative) of the smoothest point of the G x D map.

    Roughness is the expected Ra of the Eq. 1 surface (reference A.3 closed form); the
    smoothest point is the one with the smallest Ra.
    """
    values = fig22[metric]
    ra = xr.apply_ufunc(
        lambda d, g: surface.ra_closed_form(float(d), float(g), sample_length, gamma, n_max),
        fig22["fractal_dimension"], fig22["fractal_roughness"], vectorize=True)
    frame = pd.DataFrame({
        "fractal_dimension": np.repeat(values["fractal_dimension"].values, values.sizes["fractal_roughness"]),
        "fractal_roughness_m": np.tile(values["fractal_roughness"].values, values.sizes["fractal_dimension"]),
    })
    stacked = values.transpose("fractal_dimension", "fractal_roughness").values.ravel()
    frame[metric] = stacked
    frame["Ra_m"] = ra.transpose("fractal_dimension", "fractal_roughness").values.ravel()
    smooth = frame.loc[frame["Ra_m"].idxmin()]
    limit = (1.0 + margin) * smooth[metric]
    acceptable = frame[frame[metric] <= limit]
    pick = acceptable.loc[acceptable["Ra_m"].idxmax()]
    return pd.DataFrame([{
        "criterion": f"roughest surface whose {metric} is within {100 * margin:g} % of the smoothest",
        "metric": metric, "margin": margin,
        "recommended_fractal_dimension": pick["fractal_dimension"], "recommended_fractal_roughness_m": pick["fractal_roughness_m"],
        "recommended_Ra_m": pick["Ra_m"], f"recommended_{metric}": pick[metric],
        "smoothest_fractal_dimension": smooth["fractal_dimension"], "smoothest_fractal_roughness_m": smooth["fractal_roughness_m"],
        "smoothest_Ra_m": smooth["Ra_m"], f"smoothest_{metric}": smooth[metric],
        "paper_recommendation": "G = 1e-10 m, D = 2.5 (about grade 6)",
    }])
