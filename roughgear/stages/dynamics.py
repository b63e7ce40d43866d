"""Stage 5 jobs: 6-DOF gear dynamics with force-dependent mesh stiffness (paper Eqs. 13-16).

One job per surface, seed and operating point: the stage-4 pair force table drives the
compiled integrator; the steady-state record is written at the output rate with its
spectrum and the scalar metrics the maps and the database use. A gather job collects the
scalars and spectra of every run for the figures.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from roughgear.dynamics import DOF_NAMES, PairForceTable
from roughgear.dynamics.run import operating_point as run_operating_point
from roughgear.errors import NumericalError
from roughgear.gear.geometry import GearPair, gear_geometry
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = ["dynamics_job", "dynamics_summary_job", "SCALARS"]

SCALARS = ("rms_acceleration", "peak_to_peak_acceleration", "max_mesh_stiffness",
           "mean_mesh_stiffness", "min_mesh_stiffness", "mesh_frequency")


def dynamics_job(mesh_ds: xr.Dataset, *, gear: Mapping[str, Any], dynamics: Mapping[str, Any],
                 operating_point: Mapping[str, float], name: str = "") -> xr.Dataset:
    """Stage 5: steady-state vibration of the gear pair at one operating point.

    Parameters
    ----------
    mesh_ds : xarray.Dataset
        Stage-4 tables of the surface realisation.
    gear : mapping
        The config's ``gear`` section (geometry, masses, inertias).
    dynamics : mapping
        The config's ``dynamics`` section.
    operating_point : mapping
        ``torque`` (N m) and ``speed_rpm``.
    name : str
        Operating-point name, recorded as an attribute.

    Returns
    -------
    xarray.Dataset
        Time series over ``time`` (s, at the output rate): accelerations of both gears in
        x, y and theta, dynamic mesh force, transmission error, tangent and secant mesh
        stiffness, pairs in contact, contact loss; the one-sided amplitude spectrum of the
        driving gear's vertical acceleration over ``frequency``; 0-d ``rms_acceleration``,
        ``peak_to_peak_acceleration`` (driving gear, vertical axis of ``docs/model.md``),
        ``harmonic_amplitude`` over ``harmonic`` (at k f_m), ``max_mesh_stiffness``,
        ``mean_mesh_stiffness``, ``min_mesh_stiffness`` and ``mesh_frequency``.
    """
    torque, speed = float(operating_point["torque"]), float(operating_point["speed_rpm"])
    model = dynamics["contact_model"]
    where = (f"dynamics {mesh_ds.attrs.get('surface', '')} seed {mesh_ds.attrs.get('seed', '')} "
             f"operating point {name}")
    pair_force = PairForceTable(position=mesh_ds["position"].values,
                                deflection=mesh_ds["deflection"].values,
                                force=mesh_ds["pair_force"].sel(contact_model=model).values)
    # pair force above which the rough contact law is extrapolated beyond its stage-3
    # curve (NaN for the smooth Hertz law, which has none)
    limit = (float(mesh_ds["contact_law_limit"].sel(contact_model=model))
             if "contact_law_limit" in mesh_ds else float("nan"))
    result, metrics = run_operating_point(
        pair_force, mesh_ds["force"].values, gear_geometry(GearPair.from_section(gear)),
        gear=gear, dynamics=dynamics, torque=torque, speed_rpm=speed, contact_law_limit=limit,
        where=where)
    k = result.mesh_stiffness
    in_contact = ~result.contact_lost
    frequency, amplitude = metrics.frequency, metrics.amplitude
    harmonics = metrics.harmonic_amplitude
    beyond_curve = metrics.fraction_beyond_contact_curve
    data: dict[str, Any] = {f"acceleration_{dof}": ("time", result.acceleration[:, column])
                            for column, dof in enumerate(DOF_NAMES)}
    data.update({
        "mesh_force": ("time", result.mesh_force),
        "transmission_error": ("time", result.transmission_error),
        "mesh_stiffness": ("time", k),
        "mesh_stiffness_secant": ("time", result.mesh_stiffness_secant),
        "pairs_in_contact": ("time", result.pairs_in_contact.astype(np.int8)),
        "contact_lost": ("time", result.contact_lost.astype(np.int8)),
        "amplitude": ("frequency", amplitude),
        "harmonic_amplitude": ("harmonic", harmonics),
        "rms_acceleration": ((), metrics.rms_acceleration),
        "peak_to_peak_acceleration": ((), metrics.peak_to_peak_acceleration),
        "max_mesh_stiffness": ((), metrics.max_mesh_stiffness),
        "mean_mesh_stiffness": ((), metrics.mean_mesh_stiffness),
        "min_mesh_stiffness": ((), metrics.min_mesh_stiffness),
        "mesh_frequency": ((), result.mesh_frequency),
    })
    ds = describe(xr.Dataset(data, coords={
        "time": ("time", result.time - result.time[0]),
        "frequency": ("frequency", frequency),
        "harmonic": ("harmonic", np.arange(1, harmonics.size + 1)),
    }), "dynamics")
    ds.attrs.update(provenance_attributes(
        f"gear dynamics of {mesh_ds.attrs.get('surface', '')} seed {mesh_ds.attrs.get('seed', '')} "
        f"at {name}",
        {"gear": dict(gear), "dynamics": dict(dynamics), "operating_point": dict(operating_point)}))
    ds.attrs.update(
        surface=mesh_ds.attrs.get("surface", ""), seed=int(mesh_ds.attrs.get("seed", 0)),
        operating_point=name, torque=torque, speed_rpm=speed,
        contact_model=dynamics["contact_model"], coupling=dynamics["coupling"],
        vertical_axis=dynamics["vertical_axis"], time_step=result.time_step,
        steps_per_mesh_period=result.steps_per_mesh_period,
        periods_discarded=result.periods_discarded, periods_recorded=result.periods_recorded,
        steady_state_reached=int(result.steady_state_reached),
        static_mesh_force=result.static_mesh_force, mesh_damping=result.mesh_damping,
        contact_loss_steps=int(result.contact_loss_steps),
        beyond_table_steps=int(result.beyond_table_steps),
        teeth_driving=int(gear["teeth_driving"]), fraction_beyond_contact_curve=beyond_curve,
    )
    ds.attrs["units_of_attributes"] = ("torque N m; speed_rpm rpm; time_step s; "
                                       "static_mesh_force N; mesh_damping N s m-1")
    check_finite(ds, where)
    if np.any(k[in_contact] <= 0):
        raise NumericalError(f"{where}: non-positive mesh stiffness while in contact")
    return ds


def dynamics_summary_job(datasets: Sequence[xr.Dataset]) -> xr.Dataset:
    """Scalars and spectra of every run over (surface, seed, operating_point).

    Spectra are stacked on the mesh-order axis f / f_m. A record of P whole mesh periods
    has its frequency bins at multiples of f_m / P, so with one ``record_periods`` every
    run's bins fall on the same orders (and every mesh harmonic on a bin): the spectra
    stack exactly, with no interpolation, up to the lowest Nyquist order of the runs.

    Raises
    ------
    ValueError
        If the runs were recorded over different numbers of mesh periods.
    """
    periods = {int(ds.attrs["periods_recorded"]) for ds in datasets}
    if len(periods) != 1:
        raise ValueError(f"runs recorded over different numbers of mesh periods: {sorted(periods)}")
    n_bins = min(ds.sizes["frequency"] for ds in datasets)
    order = np.arange(n_bins) / periods.pop()
    first = datasets[0]

    def one_run(ds: xr.Dataset) -> xr.Dataset:
        run = ds[list(SCALARS) + ["harmonic_amplitude"]].reset_coords(drop=True)
        run["amplitude"] = xr.DataArray(ds["amplitude"].values[:n_bins], dims="order")
        run = run.assign_coords(order=order, harmonic=ds["harmonic"].values)
        index = {"surface": [ds.attrs["surface"]], "seed": [int(ds.attrs["seed"])],
                 "operating_point": [ds.attrs["operating_point"]]}
        run = run.expand_dims(index)
        return run.assign_coords(torque=("operating_point", [float(ds.attrs["torque"])]),
                                 speed=("operating_point", [float(ds.attrs["speed_rpm"])]))

    # a missing (surface, seed, operating point) run is NaN; the coordinates come sorted
    ds = xr.combine_by_coords([one_run(run) for run in datasets], fill_value=np.nan,
                              combine_attrs="drop", coords="different", compat="equals",
                              join="outer")
    # names as fixed-width text, as a list of names gives (object arrays write another type)
    ds = ds.assign_coords(surface=ds["surface"].values.astype(str),
                          operating_point=ds["operating_point"].values.astype(str))
    # the file's variable order of earlier versions (byte-identical files across versions)
    coordinates = ("harmonic", "surface", "seed", "operating_point", "torque", "speed", "order")
    ds = describe(xr.Dataset(
        {name: ds[name].variable for name in (*SCALARS, "harmonic_amplitude", "amplitude")},
        coords={name: ds[name].variable for name in coordinates}), "dynamics_summary")
    ds.attrs.update(
        provenance_attributes("gear dynamics of every surface, seed and operating point"))
    for key in ("contact_model", "coupling", "vertical_axis"):
        ds.attrs[key] = first.attrs[key]
    ds.attrs["teeth_driving"] = int(first.attrs["teeth_driving"])
    return ds
