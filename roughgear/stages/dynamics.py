"""Stage 5 jobs: 6-DOF gear dynamics with force-dependent mesh stiffness (paper Eqs. 13-16).

One job per (model, operating point) runs every surface realisation of the model (a
changed torque or speed reruns that point's jobs only): the stage-4 pair force table
drives the compiled integrator; the steady-state record is written with its spectrum and
the scalar metrics the maps and the database use. The record is the model's
``dynamics.record``: the paper's ``record_periods`` mesh periods at the output rate, or
whole hunting-tooth periods with the shaft-order sidebands (and, with
``deviations.enabled``, the pairs' no-load separations from the grade's ISO 1328-1
deviations). The runs of one job are stacked over a ``run`` dimension in one file
(:func:`stack_runs`), and :func:`runs_of` gives them back one by one. A gather job collects
the scalars and spectra of every run for the figures.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from roughgear.dynamics import DOF_NAMES, PairForceTable, PairSeparation
from roughgear.dynamics.bearings import (
    BEARING_FORCE_NAMES,
    bearing_force_harmonics,
    bearing_force_rms,
    bearing_force_spectra,
)
from roughgear.dynamics.deviations import combine_separations
from roughgear.dynamics.signals import FACTOR_NAMES
from roughgear.errors import DataError, NumericalError
from roughgear.gear.geometry import GearGeometry, GearPair, gear_geometry
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = [
    "RUN_ATTRIBUTES",
    "SCALARS",
    "check_realisation",
    "dynamics_job",
    "dynamics_summary_job",
    "modification_of",
    "runs_of",
    "stack_runs",
]

SCALARS = ("rms_acceleration", "peak_to_peak_acceleration", "max_mesh_stiffness",
           "mean_mesh_stiffness", "min_mesh_stiffness", "mesh_frequency", "dynamic_factor",
           "dynamic_factor_p99", "minimum_force_ratio", "fraction_mesh_out_of_contact",
           "fraction_pair_out_of_contact")


def check_realisation(dataset: xr.Dataset, source: str, wanted: str | None = None) -> str:
    """The realisation ``"{surface} seed{seed}"`` of an input, refused if it is not ``wanted``.

    A dynamics job of one operating point pairs its inputs (mesh tables, deviations) by
    position; this checks the pairing from the inputs' ``surface`` and ``seed`` attributes.

    Raises
    ------
    DataError
        Naming ``source``, its realisation and the one wanted.
    """
    found = f"{dataset.attrs.get('surface', '')} seed{dataset.attrs.get('seed', '')}"
    if wanted is not None and found != wanted:
        raise DataError(f"{source}: realisation {found}, but it is paired with {wanted}; allowed: "
                        f"{wanted}")
    return found


def dynamics_job(mesh_ds: xr.Dataset, separation: PairSeparation | None = None, *,
                 gear: Mapping[str, Any], dynamics: Mapping[str, Any],
                 operating_point: Mapping[str, float], deviations: Mapping[str, Any] | None = None,
                 with_deviations: bool = False, name: str = "", model: str = "paper",
                 accuracy: Mapping[str, Any] | None = None, helix: Any = None) -> xr.Dataset:
    """Stage 5: steady-state vibration of the gear pair at one operating point.

    Parameters
    ----------
    mesh_ds : xarray.Dataset
        Stage-4 tables of the surface realisation.
    separation : PairSeparation, optional
        The pairs' no-load separations (a model with ``deviations.enabled``).
    gear : mapping
        The config's ``gear`` section (geometry, masses, inertias).
    dynamics : mapping
        The config's ``dynamics`` section; ``record`` chooses the record.
    operating_point : mapping
        ``torque`` (N m) and ``speed_rpm``.
    deviations : mapping, optional
        ``hunting_periods``, ``sideband_orders``, ``static_samples_per_period`` of the
        hunting record (needed when ``dynamics["record"]`` is ``hunting``).
    with_deviations : bool
        Whether the model has deviations (recorded; ``separation`` must then be given).
    name, model : str
        Operating-point and model name, recorded as attributes.
    accuracy : mapping, optional
        The deviations file's ``accuracy_grade`` and ``deviation_fraction``, recorded.
    helix : (HelixDeviations, HelixDeviations), optional
        The helix deviations of both gears (a model with ``deviations.helix``,
        :func:`roughgear.face_laws.helix_from_dataset`): each tooth pair then reads
        its class's face law (:func:`roughgear.face_laws.tables_helix_laws`, with
        ``deviations["face_classes"]``); its ``face_classes``, ``face_gap_error`` and ``face_gap_rms`` are written.

    Returns
    -------
    xarray.Dataset
        Time series over ``time`` (s, at the output rate): accelerations of both gears in
        x, y and theta, dynamic mesh force, transmission error, tangent and secant mesh
        stiffness, pairs in contact, contact loss; the one-sided amplitude spectrum of the
        driving gear's vertical acceleration over ``frequency``; 0-d ``rms_acceleration``,
        ``peak_to_peak_acceleration`` (driving gear, vertical axis of ``docs/model.md``),
        ``harmonic_amplitude`` over ``harmonic`` (at k f_m), ``max_mesh_stiffness``,
        ``mean_mesh_stiffness``, ``min_mesh_stiffness``, ``mesh_frequency`` and the dynamic
        mesh force against the static one over the whole record
        (:class:`~roughgear.dynamics.signals.MeshForceFactors`: ``dynamic_factor``,
        ``dynamic_factor_p99``, ``minimum_force_ratio``, ``fraction_mesh_out_of_contact``,
        ``fraction_pair_out_of_contact``). With the
        hunting record (:func:`roughgear.dynamics.run.hunting_operating_point`) also
        ``sideband_amplitude`` over (``mesh_harmonic``, ``shaft_order``) and
        ``static_transmission_error_p2p``; its spectrum, RMS, peak-to-peak and harmonics
        are those of the whole record, its time series the first
        ``dynamics["record_periods"]`` mesh periods (a hunting period of every variable
        would be several MB per run).
    """
    torque, speed = float(operating_point["torque"]), float(operating_point["speed_rpm"])
    where = (f"model {model} dynamics {mesh_ds.attrs.get('surface', '')} seed "
             f"{mesh_ds.attrs.get('seed', '')} operating point {name}")
    pair_force, limit = _pair_law(mesh_ds, dynamics["contact_model"])
    geometry = gear_geometry(GearPair.from_section(gear))
    deviations_given = separation is not None
    # the tables' profile modification adds to every pair's separation (docs/model.md)
    relief = modification_of(mesh_ds, geometry)
    separation = combine_separations(separation, relief)
    if helix is not None:  # each tooth pair's face slices from gaps of their own
        from roughgear.face_laws import tables_helix_laws
        from roughgear.separation import with_face_laws

        if separation is None or deviations is None or "face_classes" not in deviations:
            raise ValueError(f"{where}: helix deviations need the pitch and profile deviations and "
                             "deviations.face_classes")
        separation = with_face_laws(separation, tables_helix_laws(
            mesh_ds, dynamics["contact_model"], geometry, helix, int(deviations["face_classes"])))
    if dynamics.get("record", "periods") != "hunting":
        # the runner (and with it numba and the compiled integrator, about 0.2 s) is imported
        # here: the summary and the figures read this stage's files without running it
        from roughgear.dynamics.run import operating_point as run_operating_point

        if deviations_given:
            raise ValueError(f"{where}: a run with deviations records whole hunting periods")
        result, metrics = run_operating_point(
            pair_force, mesh_ds["force"].values, geometry, gear=gear, dynamics=dynamics,
            torque=torque, speed_rpm=speed, contact_law_limit=limit, where=where,
            separation=separation)
        ds = _run_dataset(result, metrics, mesh_ds, gear=gear, dynamics=dynamics,
                          operating_point=operating_point, name=name, where=where)
    else:
        from roughgear.dynamics.run import hunting_operating_point

        if deviations is None:
            raise ValueError(f"{where}: the hunting record needs the deviations settings")
        result, metrics, lines = hunting_operating_point(
            pair_force, mesh_ds["force"].values, geometry, gear=gear, dynamics=dynamics,
            deviations=deviations, torque=torque, speed_rpm=speed, separation=separation,
            contact_law_limit=limit, where=where)
        face = {} if helix is None else {"face_classes": ((), separation.face.classes),
                                         "face_gap_error": ((), separation.face.gap_error),
                                         "face_gap_rms": ((), separation.face.gap_rms)}
        ds = _run_dataset(
            result, metrics, mesh_ds, gear=gear, dynamics=dynamics, operating_point=operating_point,
            name=name, where=where, kind="dynamics_hunting" if helix is None else "dynamics_hunting_face",
            stored=int(dynamics["record_periods"]) * lines.samples_per_period,
            extra={"sideband_amplitude": (("mesh_harmonic", "shaft_order"), lines.sideband_amplitude),
                   "static_transmission_error_p2p": ((), lines.static_transmission_error_p2p), **face},
            extra_coords={"mesh_harmonic": ("mesh_harmonic", lines.mesh_harmonics),
                          "shaft_order": ("shaft_order", lines.shaft_orders)})
        ds.attrs.update(deviations=int(deviations_given),
                        samples_per_mesh_period=lines.samples_per_period,
                        output_rate=result.output_rate,
                        hunting_period=int(result.periods_recorded // int(deviations["hunting_periods"])))
        if deviations_given and accuracy is not None:
            ds.attrs.update(accuracy_grade=int(accuracy["accuracy_grade"]),
                            deviation_fraction=float(accuracy["deviation_fraction"]))
        ds.attrs["units_of_attributes"] += "; output_rate Hz"
    if with_deviations != deviations_given:
        raise ValueError(f"{where}: with_deviations = {with_deviations} but "
                         f"{'no ' if not deviations_given else ''}separations given")
    ds.attrs["model"] = model
    ds.attrs["profile_modification"] = int(relief is not None)
    return ds


def modification_of(mesh_ds: xr.Dataset, geometry: GearGeometry) -> PairSeparation | None:
    """The one-row separation of the tables' profile modification, or None if it removes
    nothing (the unmodified pair: the run is today's, bit for bit) or the tables have none
    (tables written before reliefs existed are of the unmodified pair)."""
    if "profile_modification" not in mesh_ds:
        return None
    e = mesh_ds["profile_modification"].values
    if not np.any(e > 0.0):
        return None
    return PairSeparation(position=mesh_ds["modification_position"].values, separation=e[None, :],
                          teeth_driving=geometry.driving.teeth, teeth_driven=geometry.driven.teeth)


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
        # the dynamic mesh force against the static one over the whole record (the stored
        # time series may be its first periods only)
        **{name: ((), getattr(metrics.factors, name)) for name in FACTOR_NAMES},
    })
    data.update(_bearing_data(metrics.bearing_force, result, keep, harmonics.size, frequency.size))
    data.update(extra or {})
    ds = describe(xr.Dataset(data, coords={
        "time": ("time", (result.time - result.time[0])[keep]),
        "frequency": ("frequency", frequency),
        "harmonic": ("harmonic", np.arange(1, harmonics.size + 1)),
        "bearing": ("bearing", np.array(BEARING_FORCE_NAMES)),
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


def _bearing_data(force: np.ndarray, result: Any, keep: slice, n_harmonics: int,
                  n_bins: int) -> dict[str, Any]:
    """The bearing forces of a run (:mod:`roughgear.dynamics.bearings`): the stored samples of
    the time series, and the RMS (mean removed), the mesh-harmonic amplitudes and the
    amplitude spectrum of the whole record (its bins those of the acceleration's)."""
    frequency, amplitude = bearing_force_spectra(force, result.output_rate, result.mesh_frequency)
    if frequency.size != n_bins:
        raise NumericalError(f"bearing force spectrum of {frequency.size} bins against the "
                             f"acceleration's {n_bins}")
    return {
        "bearing_force": (("time", "bearing"), force[keep]),
        "bearing_force_rms": ("bearing", bearing_force_rms(force)),
        "bearing_force_harmonic": (("harmonic", "bearing"), bearing_force_harmonics(
            force, result.output_rate, result.mesh_frequency, n_harmonics)),
        # single precision (7 digits, beyond the spectrum's own accuracy): a hunting record's
        # four spectra would otherwise be half of its file
        "bearing_force_amplitude": (("frequency", "bearing"), amplitude.astype(np.float32)),
    }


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

    Runs over hunting periods add their shaft-order lines and static transmission error.
    """
    hunting = "sideband_amplitude" in datasets[0]
    extra = ("sideband_amplitude", "static_transmission_error_p2p") if hunting else ()
    kind = "dynamics_hunting_summary" if hunting else "dynamics_summary"
    periods = {int(ds.attrs["periods_recorded"]) for ds in datasets}
    if len(periods) != 1:
        raise ValueError(f"runs recorded over different numbers of mesh periods: {sorted(periods)}")
    n_bins = min(ds.sizes["frequency"] for ds in datasets)
    order = np.arange(n_bins) / periods.pop()
    first = datasets[0]

    def one_run(ds: xr.Dataset) -> xr.Dataset:
        run = ds[list(SCALARS) + ["harmonic_amplitude", "bearing_force_rms", "bearing_force_harmonic",
                                  *extra]].reset_coords(drop=True)
        run["amplitude"] = xr.DataArray(ds["amplitude"].values[:n_bins], dims="order")
        run["bearing_force_amplitude"] = xr.DataArray(
            ds["bearing_force_amplitude"].values[:n_bins], dims=("order", "bearing"))
        run = run.assign_coords(order=order, harmonic=ds["harmonic"].values,
                                bearing=ds["bearing"].values)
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
    coordinates = ("harmonic", "surface", "seed", "operating_point", "torque", "speed", "order",
                   "bearing")
    coordinates += tuple(name for name in ds.coords if name not in coordinates)
    ds = ds.assign_coords(bearing=ds["bearing"].values.astype(str))
    ds = describe(xr.Dataset(
        {name: ds[name].variable for name in (*SCALARS, "harmonic_amplitude", "amplitude",
                                               "bearing_force_rms", "bearing_force_harmonic",
                                               "bearing_force_amplitude", *extra)},
        coords={name: ds[name].variable for name in coordinates}), kind)
    ds.attrs.update(
        provenance_attributes("gear dynamics of every surface, seed and operating point"))
    for key in ("contact_model", "coupling", "vertical_axis"):
        ds.attrs[key] = first.attrs[key]
    ds.attrs["teeth_driving"] = int(first.attrs["teeth_driving"])
    ds.attrs["model"] = str(first.attrs.get("model", "paper"))
    if hunting:
        ds.attrs["deviations"] = int(first.attrs["deviations"])
    return ds


#: Attributes of a run that differ between the realisations of one job, stored over ``run``
#: in the stacked file (the others are the file's own attributes).
RUN_ATTRIBUTES = ("seed", "time_step", "steps_per_mesh_period", "periods_discarded",
                  "periods_recorded", "steady_state_reached", "static_mesh_force", "mesh_damping",
                  "contact_loss_steps", "beyond_table_steps", "fraction_beyond_contact_curve",
                  "accuracy_grade", "deviation_fraction")

#: The per-run title's form (the stacked file's title says the model and operating point).
_RUN_TITLE = "gear dynamics of {surface} seed {seed} at {operating_point}"


def _kind_of(ds: xr.Dataset) -> str:
    """The catalogue kind of a run's (or a stack's) variables: the paper's record, the hunting
    record, the hunting record with per-tooth face laws."""
    if "sideband_amplitude" not in ds:
        return "dynamics"
    return "dynamics_hunting_face" if "face_gap_error" in ds else "dynamics_hunting"


def stack_runs(runs: Sequence[xr.Dataset]) -> xr.Dataset:
    """The runs of one (model, operating point) job in one dataset, stacked over ``run``.

    Every variable gains a leading ``run`` dimension; ``surface`` and ``seed`` become
    coordinates over ``run`` and the attributes of :data:`RUN_ATTRIBUTES` variables over it
    (prefixed ``run_``), so :func:`runs_of` gives back each run's dataset with its values
    and attributes unchanged.

    Raises
    ------
    ValueError
        If the runs do not share their time, frequency and harmonic coordinates (one job's
        runs have one record length and output rate) or their other attributes.
    """
    if not runs:
        raise ValueError("no runs to stack")
    first = runs[0]
    for ds in runs[1:]:
        if ds.sizes["time"] != first.sizes["time"]:
            raise ValueError("runs of one job differ in their record length")
        for coordinate in first.coords:
            if coordinate != "time" and not np.array_equal(ds[coordinate].values, first[coordinate].values):
                raise ValueError(f"runs of one job differ in coordinate {coordinate!r}")
        shared = {k: v for k, v in ds.attrs.items() if k not in (*RUN_ATTRIBUTES, "surface", "title")}
        if shared != {k: v for k, v in first.attrs.items() if k not in (*RUN_ATTRIBUTES, "surface", "title")}:
            raise ValueError("runs of one job differ in their attributes")
    # each run's record starts at its own instant, so its times since the start carry their
    # own rounding: kept per run as a coordinate over (run, sample)
    times = np.stack([ds["time"].values for ds in runs])
    bare = [ds.drop_vars("time").rename_dims(time="sample").drop_attrs() for ds in runs]
    stacked = xr.concat(bare, dim="run", data_vars="all", coords="minimal", compat="equals", join="exact")
    stacked = stacked.assign_coords(time=(("run", "sample"), times))
    for name in stacked.data_vars:
        stacked[name].attrs = dict(first[name].attrs)
    for name in first.coords:
        stacked[name].attrs = dict(first[name].attrs)
    kind = _kind_of(first)
    present = [key for key in RUN_ATTRIBUTES if key in first.attrs]
    extra = {f"run_{key}": ("run", np.array([ds.attrs[key] for ds in runs])) for key in present}
    stacked = stacked.assign(extra).assign_coords(
        surface=("run", np.array([str(ds.attrs["surface"]) for ds in runs])),
        seed=("run", np.array([int(ds.attrs["seed"]) for ds in runs], dtype=np.int64)))
    stacked = stacked.drop_vars("run_seed")
    out = describe(stacked, f"{kind}_graded_stack" if "accuracy_grade" in present else f"{kind}_stack")
    out.attrs = {k: v for k, v in first.attrs.items() if k not in (*RUN_ATTRIBUTES, "surface")}
    out.attrs["title"] = (f"gear dynamics of model {first.attrs.get('model', '')} at "
                          f"{first.attrs.get('operating_point', '')}, every realisation")
    out.attrs["run_attributes"] = " ".join(present)
    return out


def runs_of(stacked: xr.Dataset) -> list[xr.Dataset]:
    """The runs of a stacked dynamics file (:func:`stack_runs`), each as its own dataset
    with its attributes (the inverse of :func:`stack_runs`).

    Raises
    ------
    DataError
        If ``stacked`` is not such a file (no ``run`` dimension, no ``run_attributes``
        attribute, no ``surface`` or ``seed`` coordinate), naming the file.
    """
    missing = [name for name, there in (("dimension 'run'", "run" in stacked.dims),
                                        ("global attribute 'run_attributes'", "run_attributes" in stacked.attrs),
                                        ("coordinate 'surface'", "surface" in stacked.coords),
                                        ("coordinate 'seed'", "seed" in stacked.coords)) if not there]
    if missing:
        source = stacked.encoding.get("source", "a dataset")
        raise DataError(f"{source}: missing {', '.join(missing)}: not a stacked dynamics file; allowed: "
                        "a file the dynamics rule wrote (roughgear.stages.dynamics.stack_runs)")
    present = str(stacked.attrs["run_attributes"]).split()
    kind = _kind_of(stacked)
    shared = {k: v for k, v in stacked.attrs.items() if k not in ("run_attributes",)}
    out = []
    for index in range(stacked.sizes["run"]):
        one = stacked.isel(run=index)
        attrs = dict(shared)
        attrs["surface"] = str(one["surface"].values)
        for key in present:
            value = (one["seed"] if key == "seed" else one[f"run_{key}"]).values.item()
            attrs[key] = value
        attrs["title"] = _RUN_TITLE.format(surface=attrs["surface"], seed=attrs["seed"],
                                           operating_point=attrs.get("operating_point", ""))
        run = one.drop_vars(["surface", "seed", "run", "time", *[f"run_{k}" for k in present if k != "seed"]],
                            errors="ignore")
        run = run.rename_dims(sample="time").assign_coords(time=("time", one["time"].values))
        run = describe(run, kind)
        run.attrs = attrs
        out.append(run)
    return out
