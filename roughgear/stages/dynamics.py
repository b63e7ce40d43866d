"""Stage 5 jobs: 6-DOF gear dynamics with force-dependent mesh stiffness (paper Eqs. 13-16).

One job per operating point runs every surface realisation (a changed torque or speed
reruns that point's job only): the stage-4 pair force table drives the compiled
integrator; the steady-state record is written at the output rate with its
spectrum and the scalar metrics the maps and the database use. A gather job collects the
scalars and spectra of every run for the figures.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from roughgear.dynamics import DOF_NAMES, PairForceTable, PairSeparation
from roughgear.dynamics.run import operating_point as run_operating_point
from roughgear.errors import DataError, NumericalError
from roughgear.gear.geometry import GearPair, gear_geometry
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = ["check_realisation", "dynamics_job", "dynamics_summary_job", "variant_dynamics_job",
           "variant_dynamics_summary_job", "SCALARS"]

SCALARS = ("rms_acceleration", "peak_to_peak_acceleration", "max_mesh_stiffness",
           "mean_mesh_stiffness", "min_mesh_stiffness", "mesh_frequency")


def check_realisation(dataset: xr.Dataset, source: str, output: str) -> str:
    """Refuse an input whose realisation is not the output's; return the realisation.

    A dynamics job of one operating point pairs its inputs (mesh tables, deviations) with
    its outputs ``.../{surface}/seed{seed}/{operating_point}.nc`` by position; this checks
    the pairing from the input's ``surface`` and ``seed`` attributes.

    Returns
    -------
    str
        ``"{surface} seed{seed}"``, for the job's log.

    Raises
    ------
    DataError
        Naming ``source``, its realisation and the output's.
    """
    from pathlib import PurePath

    parts = PurePath(output).parts
    wanted = (parts[-3], parts[-2])
    found = (str(dataset.attrs.get("surface", "")), f"seed{dataset.attrs.get('seed', '')}")
    if found != wanted:
        raise DataError(f"{source}: realisation {found[0]} {found[1]}, but it is the input of "
                        f"{output}; allowed: {wanted[0]} {wanted[1]}")
    return f"{found[0]} {found[1]}"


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
    where = (f"dynamics {mesh_ds.attrs.get('surface', '')} seed {mesh_ds.attrs.get('seed', '')} "
             f"operating point {name}")
    pair_force, limit = _pair_law(mesh_ds, dynamics["contact_model"])
    result, metrics = run_operating_point(
        pair_force, mesh_ds["force"].values, gear_geometry(GearPair.from_section(gear)),
        gear=gear, dynamics=dynamics, torque=torque, speed_rpm=speed, contact_law_limit=limit,
        where=where)
    return _run_dataset(result, metrics, mesh_ds, gear=gear, dynamics=dynamics,
                        operating_point=operating_point, name=name, where=where)


def _pair_law(mesh_ds: xr.Dataset, model: str) -> tuple[PairForceTable, float]:
    """The pair force table of ``model`` and the pair force beyond which its rough contact law
    is extrapolated past its stage-3 curve (NaN for the smooth Hertz law, which has none)."""
    pair_force = PairForceTable(position=mesh_ds["position"].values,
                                deflection=mesh_ds["deflection"].values,
                                force=mesh_ds["pair_force"].sel(contact_model=model).values)
    limit = (float(mesh_ds["contact_law_limit"].sel(contact_model=model))
             if "contact_law_limit" in mesh_ds else float("nan"))
    return pair_force, limit


def _run_dataset(result: Any, metrics: Any, mesh_ds: xr.Dataset, *, gear: Mapping[str, Any],
                 dynamics: Mapping[str, Any], operating_point: Mapping[str, float], name: str,
                 where: str, kind: str = "dynamics", stored: int | None = None,
                 extra: Mapping[str, Any] | None = None,
                 extra_coords: Mapping[str, Any] | None = None) -> xr.Dataset:
    """The dataset of one run: the first ``stored`` output samples (all: None) of the time
    series, the spectrum and scalars of the whole record, ``extra`` variables."""
    torque, speed = float(operating_point["torque"]), float(operating_point["speed_rpm"])
    keep = slice(None, stored)
    k = result.mesh_stiffness
    in_contact = ~result.contact_lost
    frequency, amplitude = metrics.frequency, metrics.amplitude
    harmonics = metrics.harmonic_amplitude
    beyond_curve = metrics.fraction_beyond_contact_curve
    data: dict[str, Any] = {f"acceleration_{dof}": ("time", result.acceleration[keep, column])
                            for column, dof in enumerate(DOF_NAMES)}
    data.update({
        "mesh_force": ("time", result.mesh_force[keep]),
        "transmission_error": ("time", result.transmission_error[keep]),
        "mesh_stiffness": ("time", k[keep]),
        "mesh_stiffness_secant": ("time", result.mesh_stiffness_secant[keep]),
        "pairs_in_contact": ("time", result.pairs_in_contact[keep].astype(np.int8)),
        "contact_lost": ("time", result.contact_lost[keep].astype(np.int8)),
        "amplitude": ("frequency", amplitude),
        "harmonic_amplitude": ("harmonic", harmonics),
        "rms_acceleration": ((), metrics.rms_acceleration),
        "peak_to_peak_acceleration": ((), metrics.peak_to_peak_acceleration),
        "max_mesh_stiffness": ((), metrics.max_mesh_stiffness),
        "mean_mesh_stiffness": ((), metrics.mean_mesh_stiffness),
        "min_mesh_stiffness": ((), metrics.min_mesh_stiffness),
        "mesh_frequency": ((), result.mesh_frequency),
    })
    data.update(extra or {})
    ds = describe(xr.Dataset(data, coords={
        "time": ("time", (result.time - result.time[0])[keep]),
        "frequency": ("frequency", frequency),
        "harmonic": ("harmonic", np.arange(1, harmonics.size + 1)),
        **(extra_coords or {}),
    }), kind)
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


def dynamics_summary_job(datasets: Sequence[xr.Dataset], *, extra: Sequence[str] = (),
                         kind: str = "dynamics_summary") -> xr.Dataset:
    """Scalars and spectra of every run over (surface, seed, operating_point).

    Spectra are stacked on the mesh-order axis f / f_m. A record of P whole mesh periods
    has its frequency bins at multiples of f_m / P, so with one ``record_periods`` every
    run's bins fall on the same orders (and every mesh harmonic on a bin): the spectra
    stack exactly, with no interpolation, up to the lowest Nyquist order of the runs.

    Raises
    ------
    ValueError
        If the runs were recorded over different numbers of mesh periods.

    ``extra`` names further run variables to stack (the variants' shaft-order lines), into
    a summary of catalogue kind ``kind``.
    """
    periods = {int(ds.attrs["periods_recorded"]) for ds in datasets}
    if len(periods) != 1:
        raise ValueError(f"runs recorded over different numbers of mesh periods: {sorted(periods)}")
    n_bins = min(ds.sizes["frequency"] for ds in datasets)
    order = np.arange(n_bins) / periods.pop()
    first = datasets[0]

    def one_run(ds: xr.Dataset) -> xr.Dataset:
        run = ds[list(SCALARS) + ["harmonic_amplitude", *extra]].reset_coords(drop=True)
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
    coordinates += tuple(name for name in ds.coords if name not in coordinates)
    ds = describe(xr.Dataset(
        {name: ds[name].variable for name in (*SCALARS, "harmonic_amplitude", "amplitude", *extra)},
        coords={name: ds[name].variable for name in coordinates}), kind)
    ds.attrs.update(
        provenance_attributes("gear dynamics of every surface, seed and operating point"))
    for key in ("contact_model", "coupling", "vertical_axis"):
        ds.attrs[key] = first.attrs[key]
    ds.attrs["teeth_driving"] = int(first.attrs["teeth_driving"])
    return ds


def variant_dynamics_job(mesh_ds: xr.Dataset, separation: PairSeparation | None, *,
                         gear: Mapping[str, Any], dynamics: Mapping[str, Any],
                         deviations: Mapping[str, Any], operating_point: Mapping[str, float],
                         name: str = "", variant: str = "",
                         accuracy: Mapping[str, Any] | None = None) -> xr.Dataset:
    """A model variant's run at one operating point: whole hunting periods, shaft-order lines.

    As :func:`dynamics_job`, but recorded over ``deviations["hunting_periods"]`` hunting
    periods (:func:`roughgear.dynamics.run.hunting_operating_point`), with the pairs'
    no-load ``separation`` when given (the variants with deviations; ``accuracy``, the
    deviations file's ``accuracy_grade`` and ``deviation_fraction``, recorded). The
    spectrum, RMS, peak-to-peak and harmonics are those of the whole record; the time
    series hold its first ``dynamics["record_periods"]`` mesh periods (a hunting period of
    every variable would be several MB per run).

    Returns
    -------
    xarray.Dataset
        The variables of :func:`dynamics_job` plus ``sideband_amplitude`` over
        (``mesh_harmonic``, ``shaft_order``) and ``static_transmission_error_p2p``; the
        attributes of :func:`dynamics_job` plus ``variant``, ``deviations`` (1 or 0),
        ``samples_per_mesh_period``, ``output_rate`` (Hz) and ``hunting_period``.
    """
    from roughgear.dynamics.run import hunting_operating_point

    torque, speed = float(operating_point["torque"]), float(operating_point["speed_rpm"])
    where = (f"variant {variant} dynamics {mesh_ds.attrs.get('surface', '')} seed "
             f"{mesh_ds.attrs.get('seed', '')} operating point {name}")
    pair_force, limit = _pair_law(mesh_ds, dynamics["contact_model"])
    result, metrics, lines = hunting_operating_point(
        pair_force, mesh_ds["force"].values, gear_geometry(GearPair.from_section(gear)),
        gear=gear, dynamics=dynamics, deviations=deviations, torque=torque, speed_rpm=speed,
        separation=separation, contact_law_limit=limit, where=where)
    ds = _run_dataset(
        result, metrics, mesh_ds, gear=gear, dynamics=dynamics, operating_point=operating_point,
        name=name, where=where, kind="variant_dynamics",
        stored=int(dynamics["record_periods"]) * lines.samples_per_period,
        extra={"sideband_amplitude": (("mesh_harmonic", "shaft_order"), lines.sideband_amplitude),
               "static_transmission_error_p2p": ((), lines.static_transmission_error_p2p)},
        extra_coords={"mesh_harmonic": ("mesh_harmonic", lines.mesh_harmonics),
                      "shaft_order": ("shaft_order", lines.shaft_orders)})
    ds.attrs.update(variant=variant, deviations=int(separation is not None),
                    samples_per_mesh_period=lines.samples_per_period, output_rate=result.output_rate,
                    hunting_period=int(result.periods_recorded // int(deviations["hunting_periods"])))
    if separation is not None and accuracy is not None:
        ds.attrs.update(accuracy_grade=int(accuracy["accuracy_grade"]),
                        deviation_fraction=float(accuracy["deviation_fraction"]))
    ds.attrs["units_of_attributes"] += "; output_rate Hz"
    return ds


def variant_dynamics_summary_job(datasets: Sequence[xr.Dataset]) -> xr.Dataset:
    """:func:`dynamics_summary_job` of a variant's runs, with their shaft-order lines."""
    ds = dynamics_summary_job(datasets, extra=("sideband_amplitude", "static_transmission_error_p2p"),
                              kind="variant_dynamics_summary")
    ds.attrs["variant"] = str(datasets[0].attrs["variant"])
    ds.attrs["deviations"] = int(datasets[0].attrs["deviations"])
    return ds
