"""Micro-geometry jobs: the transmission error of a model with a profile modification (the
Harris map, the loaded transmission error with and without the relief) and the face load of
every model under a shaft misalignment (:func:`face_load_job`).

For every realisation of the model, from its stage-4 tables (the unmodified pair law
``pair_force`` and the relief the tables were built with) and, for a model with
deviations, its ISO 1328-1 deviations:

- the Harris map (Harris 1958): the peak-to-peak of the loaded static transmission error
  over one mesh period against the mesh torque, for the model's relief scaled by each
  amount ratio (0 = unmodified, 1 = the model's relief), and the ratio of least
  peak-to-peak at each torque (a parabola through the grid's least point and its
  neighbours);
- the loaded static transmission error over a hunting period at each operating torque and
  the design torque, with the deviations alone and with the deviations and the relief
  (peak-to-peak, and the first mesh periods at the design torque as a trace), with contact
  confined to the nominal path and with extended contact beyond A and E
  (:mod:`roughgear.gear.extended_contact`): its peak-to-peak and the largest share of the
  mesh force the pairs outside the nominal path carry.

All from :func:`roughgear.dynamics.deviations.static_transmission_error` (the one load
sharing of :mod:`roughgear.loadsharing`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from roughgear.dynamics.deviations import (
    PairSeparation,
    combine_separations,
    modification_separation,
    static_transmission_error,
)
from roughgear.dynamics.tables import PairForceTable
from roughgear.errors import DataError
from roughgear.face_laws import helix_from_dataset, tables_helix_laws
from roughgear.gear.face_load import lead_separation, mesh_misalignment, slice_centres
from roughgear.gear.geometry import GearGeometry, GearPair, gear_geometry
from roughgear.gear.iso6336_face_load import iso6336_k_hbeta
from roughgear.gear.modification import ProfileModification, Relief
from roughgear.io import check_finite, provenance_attributes
from roughgear.loadsharing import static_mesh_force
from roughgear.mesh_face import mesh_face_load
from roughgear.variables import describe

__all__ = ["face_load_job", "modification_from_attributes", "optimal_ratio",
           "transmission_error_job"]

_RELIEFS = ("tip_driving", "root_driving", "tip_driven", "root_driven")


def modification_from_attributes(mesh_ds: xr.Dataset) -> ProfileModification:
    """The :class:`~roughgear.gear.modification.ProfileModification` a mesh file was built with."""
    try:
        return ProfileModification(**{name: Relief(float(mesh_ds.attrs[f"{name}_relief"]),
                                                   float(mesh_ds.attrs[f"{name}_relief_length"]),
                                                   int(mesh_ds.attrs[f"{name}_relief_exponent"]))
                                      for name in _RELIEFS})
    except KeyError as missing:
        raise DataError(f"mesh file of {mesh_ds.attrs.get('surface', '?')} seed {mesh_ds.attrs.get('seed', '?')} "
                        f"has no attribute {missing}; allowed: a mesh file of this version") from None


def optimal_ratio(ratios: Sequence[float], peak_to_peak: np.ndarray) -> np.ndarray:
    """Amount ratio of least peak-to-peak along the first axis of ``peak_to_peak``.

    The vertex of the parabola through the least grid point and its two neighbours (the
    grid point itself where the three are collinear); NaN where the least is at an end of
    the grid (the optimum is not inside it).
    """
    r = np.asarray(ratios, dtype=np.float64)
    y = np.asarray(peak_to_peak, dtype=np.float64)
    best = np.argmin(y, axis=0)
    out = r[best].astype(np.float64)
    # least at an end of the grid: the optimum lies outside it (or at 0), not a measured one
    out[(best == 0) | (best == r.size - 1)] = np.nan
    inner = (best > 0) & (best < r.size - 1)
    for idx in zip(*np.nonzero(inner)):
        i = best[idx]
        x0, x1, x2 = r[i - 1], r[i], r[i + 1]
        y0, y1, y2 = (y[(i + k,) + idx] for k in (-1, 0, 1))
        denominator = (x0 - x1) * (x0 - x2) * (x1 - x2)
        a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denominator
        b = (x2 ** 2 * (y0 - y1) + x1 ** 2 * (y2 - y0) + x0 ** 2 * (y1 - y2)) / denominator
        if a > 0.0:
            out[idx] = float(np.clip(-b / (2.0 * a), x0, x2))
    return out


def transmission_error_job(realisations: Sequence[tuple[xr.Dataset, xr.Dataset | None]], *,
                           gear: Mapping[str, Any], contact_model: str, torques: Sequence[float],
                           harris_torques: Sequence[float], amount_ratios: Sequence[float],
                           samples_per_period: int, trace_periods: int, model: str = "",
                           face_classes: int | None = None) -> xr.Dataset:
    """The Harris map and the loaded transmission error of a model's realisations (module docstring).

    Parameters
    ----------
    realisations : sequence of (xarray.Dataset, xarray.Dataset or None)
        Each realisation's stage-4 tables and its deviations file (None without deviations).
    gear : mapping
        The model's ``gear`` section.
    contact_model : str
        Which table drives the dynamics (``dynamics.contact_model``).
    torques : sequence of float
        Driving torques of the hunting-period transmission error [N m] (the operating
        points'; the design torque is added).
    harris_torques : sequence of float
        Torque axis of the Harris map [N m].
    amount_ratios : sequence of float
        Amount axis of the Harris map, as multiples of the model's relief (>= 0).
    samples_per_period : int
        Positions per mesh period.
    trace_periods : int
        Mesh periods of the stored trace at the design torque.
    model : str
        Model name, recorded.
    face_classes : int, optional
        A model with helix deviations (its deviations files hold them): the pairs' face
        laws, as its dynamics reads them (:func:`roughgear.face_laws.tables_helix_laws`).

    Returns
    -------
    xarray.Dataset
        ``docs/results.md``, "transmission_error".

    Raises
    ------
    DataError
        If the tables carry no profile modification, or the realisations' tables differ in
        their modification or design torque.
    """
    geometry = gear_geometry(GearPair.from_section(gear))
    first = realisations[0][0]
    modification = modification_from_attributes(first)
    if modification.is_zero:
        raise DataError(f"model {model}: its mesh tables carry no profile modification; allowed: a model "
                        "that sets mesh.profile_modification")
    design_torque = float(first.attrs["design_torque"])
    axis = np.unique(np.concatenate([np.asarray(torques, dtype=np.float64), [design_torque]]))
    harris = np.asarray(harris_torques, dtype=np.float64)
    ratios = np.asarray(amount_ratios, dtype=np.float64)
    r_b = geometry.driving.base_radius
    n = int(samples_per_period)
    harris_pp, te_pp, traces, surfaces, seeds, deviations_flag = [], [], [], [], [], []
    te_ext_pp, shares = [], []
    grid = first.sizes["position"]
    relieved = {ratio: modification_separation(geometry, modification.scaled(float(ratio)), positions=grid)
                for ratio in ratios}
    designed = modification_separation(geometry, modification, positions=grid)
    for mesh_ds, deviations_ds in realisations:
        where = f"model {model} {mesh_ds.attrs.get('surface', '')} seed {mesh_ds.attrs.get('seed', '')}"
        if modification_from_attributes(mesh_ds) != modification:
            raise DataError(f"{where}: its tables carry another profile modification than the first "
                            "realisation's; allowed: one modification per model")
        table = _pair_table(mesh_ds, contact_model)
        harris_pp.append([np.ptp(static_transmission_error(
            table, geometry, relieved[ratio], static_mesh_force(harris, r_b), samples_per_period=n), axis=(0, 1))
            for ratio in ratios])
        deviations = None if deviations_ds is None else _separation(deviations_ds, geometry)
        forces = static_mesh_force(axis, r_b)
        rows, extended = [], []
        cases = [deviations, combine_separations(deviations, designed)]
        helix = None if deviations_ds is None else helix_from_dataset(deviations_ds)
        if helix is not None:  # each pair's face law, as the model's dynamics reads it
            if face_classes is None:
                raise DataError(f"{where}: its deviations hold helix deviations; allowed: with face_classes")
            from roughgear.separation import with_face_laws

            # one set of laws for both cases (they differ by the relief, a separation)
            laws = tables_helix_laws(mesh_ds, contact_model, geometry, helix, int(face_classes))
            cases = [with_face_laws(case, laws) for case in cases]
        for separation in cases:
            te = static_transmission_error(table, geometry, separation, forces, samples_per_period=n)
            rows.append((np.ptp(te, axis=(0, 1)), te[..., int(np.argmin(np.abs(axis - design_torque)))]))
            te_ext, pair_force, outside = static_transmission_error(
                table, geometry, separation, forces, samples_per_period=n, extended_contact=True,
                with_pair_force=True)
            share = np.where(outside[None, :, None, :], pair_force, 0.0).sum(axis=-1) / forces
            extended.append((np.ptp(te_ext, axis=(0, 1)), share.max(axis=(0, 1))))
        te_pp.append([pp for pp, _ in rows])
        te_ext_pp.append([pp for pp, _ in extended])
        shares.append([share for _, share in extended])
        traces.append([_trace(te_design, trace_periods) for _, te_design in rows])
        surfaces.append(str(mesh_ds.attrs.get("surface", "")))
        seeds.append(int(mesh_ds.attrs.get("seed", 0)))
        deviations_flag.append(int(deviations_ds is not None))
    harris_pp = np.asarray(harris_pp)  # (realisation, ratio, torque)
    trace_len = min(len(t[0]) for t in traces)
    ds = describe(xr.Dataset(
        {
            "harris_peak_to_peak": (("realisation", "amount_ratio", "harris_torque"), harris_pp),
            "optimal_amount_ratio": (("realisation", "harris_torque"),
                                     np.stack([optimal_ratio(ratios, pp) for pp in harris_pp])),
            "loaded_te_peak_to_peak": (("realisation", "relief", "torque"), np.asarray(te_pp)),
            "loaded_te_peak_to_peak_extended": (("realisation", "relief", "torque"), np.asarray(te_ext_pp)),
            "extended_contact_share": (("realisation", "relief", "torque"), np.asarray(shares)),
            "loaded_te_trace": (("realisation", "relief", "trace_position"),
                                np.asarray([[t[:trace_len] for t in pair] for pair in traces])),
        },
        coords={
            "realisation": ("realisation", np.arange(len(surfaces))),
            "surface": ("realisation", surfaces),
            "seed": ("realisation", seeds),
            "amount_ratio": ("amount_ratio", ratios),
            "harris_torque": ("harris_torque", harris),
            "relief": ("relief", ["without", "with"]),
            "torque": ("torque", axis),
            "trace_position": ("trace_position", np.arange(trace_len) / n),
        }), "transmission_error")
    ds.attrs.update(provenance_attributes(f"Harris map and loaded transmission error of model {model}", {
        "gear": dict(gear), "contact_model": contact_model, "torques": axis.tolist(),
        "harris_torques": harris.tolist(), "amount_ratios": ratios.tolist(),
        "samples_per_period": n, "trace_periods": int(trace_periods)}))
    ds.attrs.update(model=model, contact_model=contact_model, design_torque=design_torque,
                    design_relief=float(first.attrs["design_relief"]),
                    deviations=int(max(deviations_flag)),
                    **{f"{name}_relief": relief.amount for name, relief in modification.reliefs.items()},
                    **{f"{name}_relief_length": relief.length for name, relief in modification.reliefs.items()})
    ds.attrs["units_of_attributes"] = "design_torque N m; design_relief, *_relief, *_relief_length m"
    check_finite(ds, f"transmission error of model {model}")
    return ds


def _pair_table(mesh_ds: xr.Dataset, contact_model: str, variable: str = "pair_force") -> PairForceTable:
    models = [str(m) for m in mesh_ds["contact_model"].values]
    if contact_model not in models:
        raise DataError(f"mesh file of {mesh_ds.attrs.get('surface', '')}: no contact model "
                        f"{contact_model!r}; allowed: {', '.join(models)}")
    return PairForceTable(position=mesh_ds["position"].values, deflection=mesh_ds["deflection"].values,
                          force=mesh_ds[variable].sel(contact_model=contact_model).values)


def _has_face_lead(mesh_ds: xr.Dataset) -> bool:
    """Whether the tables were built with a face lead (their pair law is the lead law); tables
    without the variable were made before face leads existed, with a uniform face."""
    return "lead_separation" in mesh_ds and bool(np.any(mesh_ds["lead_separation"].values != 0.0))


def _separation(deviations_ds: xr.Dataset, geometry: GearGeometry) -> PairSeparation:
    return PairSeparation(position=deviations_ds["position"].values,
                          separation=deviations_ds["separation"].values,
                          teeth_driving=geometry.driving.teeth, teeth_driven=geometry.driven.teeth)


def _trace(te: np.ndarray, periods: int) -> np.ndarray:
    """The first ``periods`` mesh periods of a (rows, n) transmission error in time order
    (a one-row, mesh-periodic one repeated)."""
    rows = te.shape[0]
    chosen = np.arange(int(periods)) % rows
    return te[chosen].reshape(-1)


def face_load_job(realisations: Sequence[xr.Dataset], grades: Mapping[str, int | None], *,
                  gear: Mapping[str, Any], contact_model: str,
                  operating_points: Mapping[str, Mapping[str, float]],
                  face_load: Mapping[str, Any], iso: Mapping[str, Any], edition: str = "2013",
                  model: str = "") -> xr.Dataset:
    """Face load of every realisation of a model under a mesh misalignment (and crowning).

    The lead separation of slice k, e_k = f_ma z_k / b + C_beta (2 z_k / b)^2, on the tables'
    slices (:func:`roughgear.mesh_face.mesh_face_load`, with the tables' profile
    modification), at the static mesh force of each operating point over a mesh period; beside it
    ISO 6336-1 Method C (:func:`roughgear.gear.iso6336_face_load.iso6336_k_hbeta`) for the
    same misalignment, F_betax = f_ma (rigid shafts, f_sh = 0; no lead correction, B_2 = 1),
    with the standard's running-in allowance and without it (the model has no running-in).
    Tables built with a face lead (``mesh.face_lead``, their ``lead_separation`` not all 0)
    are distributed with the model's own lead on the uniform face's law
    (``uniform_pair_force``): the load across the face its dynamics carries;
    ``face_load``'s misalignment and crowning are then not used.

    Parameters
    ----------
    realisations : sequence of xarray.Dataset
        The model's stage-4 tables.
    grades : mapping
        Surface name -> its accuracy grade (None without).
    gear : mapping
        The model's ``gear`` section.
    contact_model : str
        The table the dynamics reads.
    operating_points : mapping
        Name -> ``torque`` [N m] and ``speed_rpm`` (the pitch-line velocity of ISO's
        running-in limits).
    face_load : mapping
        ``misalignment`` (m, or None: :func:`roughgear.gear.face_load.mesh_misalignment`), ``crowning`` (m),
        ``samples_per_period``.
    iso : mapping
        ``validation.iso6336``: ``material``, ``allowable_contact_stress`` (Pa),
        ``application_factor``.
    edition : str
        ISO 1328-1 edition of the tolerances.
    model : str
        Recorded.

    Returns
    -------
    xarray.Dataset
        ``docs/results.md``, "face_load".
    """
    geometry = gear_geometry(GearPair.from_section(gear))
    b = geometry.pair.face_width
    names = list(operating_points)
    axis = np.asarray([float(operating_points[p]["torque"]) for p in names])
    speeds = np.asarray([float(operating_points[p]["speed_rpm"]) for p in names])
    forces = static_mesh_force(axis, geometry.driving.base_radius)
    n = int(face_load["samples_per_period"])
    crowning = float(face_load["crowning"])
    factor, line, iso_run, iso_plain, misalignments, surfaces, seeds = [], [], [], [], [], [], []
    z, own_lead = None, False
    given = face_load["misalignment"]
    used = [ds for ds in realisations if given is not None or grades.get(str(ds.attrs.get("surface", "")))]
    if not used:
        raise DataError(f"face load of model {model}: no realisation has an accuracy_grade to take the "
                        "misalignment from; allowed: set validation.face_load.misalignment")
    for mesh_ds in used:
        surface = str(mesh_ds.attrs.get("surface", ""))
        # the grade's total helix tolerance F_beta (0 without a grade): ISO's f_ma and F_betax,min
        helix = mesh_misalignment(gear, grades.get(surface), None, edition=edition) if grades.get(surface) else 0.0
        slices = int(mesh_ds.attrs["n_slices"])
        z = slice_centres(b, slices)
        if _has_face_lead(mesh_ds):
            # the model's own lead (mesh.face_lead), on the uniform face's law: the load
            # distribution its dynamics carries, not a second lead on top of it
            f_ma, crowning_k = float(mesh_ds.attrs["lead_misalignment"]), float(mesh_ds.attrs["lead_crowning"])
            table = _pair_table(mesh_ds, contact_model, "uniform_pair_force")
            own_lead = True
        else:
            f_ma = float(given) if given is not None else helix
            crowning_k = crowning
            table = _pair_table(mesh_ds, contact_model)
        lead = lead_separation(z, b, misalignment=f_ma, crowning=crowning_k)
        modification = modification_from_attributes(mesh_ds)
        relief = None if modification.is_zero else modification_separation(
            geometry, modification, positions=mesh_ds.sizes["position"])
        result = mesh_face_load(table, geometry, lead, forces,
                                samples_per_period=n, modification=relief)
        pitch = round((geometry.s_C - geometry.s_A) % geometry.base_pitch / geometry.base_pitch * n) % n
        factor.append(result.face_load_factor.T)  # (torque, cycle)
        line.append(result.line_load[pitch] / (forces[:, None] / b))
        iso_run.append([_iso_k(f_ma, helix, mesh_ds, geometry, T, S, iso, None) for T, S in zip(axis, speeds)])
        iso_plain.append([_iso_k(f_ma, helix, mesh_ds, geometry, T, S, iso, 0.0) for T, S in zip(axis, speeds)])
        misalignments.append(f_ma)
        surfaces.append(surface)
        seeds.append(int(mesh_ds.attrs.get("seed", 0)))
    factor = np.asarray(factor)
    ds = describe(xr.Dataset(
        {
            "face_load_factor": (("realisation", "operating_point", "cycle_position"), factor),
            "face_load_factor_max": (("realisation", "operating_point"), factor.max(axis=2)),
            "face_load_factor_pitch": (("realisation", "operating_point"), factor[:, :, pitch]),
            "line_load_ratio": (("realisation", "operating_point", "face_position"), np.asarray(line)),
            "iso_face_load_factor": (("realisation", "operating_point"), np.asarray(iso_run)),
            "iso_face_load_factor_no_running_in": (("realisation", "operating_point"), np.asarray(iso_plain)),
            "misalignment": ("realisation", np.asarray(misalignments)),
        },
        coords={
            "realisation": ("realisation", np.arange(len(surfaces))),
            "surface": ("realisation", surfaces),
            "seed": ("realisation", seeds),
            "operating_point": ("operating_point", names),
            "torque": ("operating_point", axis),
            "speed": ("operating_point", speeds),
            "cycle_position": ("cycle_position", np.arange(n) * (geometry.base_pitch / n)),
            "face_position": ("face_position", z),
        }), "face_load")
    ds.attrs.update(provenance_attributes(f"face load under a shaft misalignment, model {model}", {
        "gear": dict(gear), "contact_model": contact_model,
        "operating_points": {p: dict(v) for p, v in operating_points.items()},
        "face_load": dict(face_load), "iso": dict(iso), "grades": dict(grades), "edition": edition}))
    rule = ("the model's mesh.face_lead" if own_lead else "given" if face_load["misalignment"] is not None
            else "ISO 6336-1 f_ma = 1.0 F_betaT (no adjustment)")
    ds.attrs.update(model=model, contact_model=contact_model, crowning=crowning_k,
                    pitch_cycle_position=float(ds["cycle_position"].values[pitch]),
                    misalignment_rule=rule)
    ds.attrs["units_of_attributes"] = "crowning, pitch_cycle_position m"
    check_finite(ds, f"face load of model {model}")
    return ds


def _iso_k(f_ma: float, helix: float, mesh_ds: xr.Dataset, geometry: GearGeometry, torque: float,
           speed_rpm: float, iso: Mapping[str, Any], running_in: float | None) -> float:
    """ISO 6336-1 Method C K_Hbeta: F_t = T / r_p at the reference circle, K_v = 1 (static), and
    F_betax = max(f_ma, F_betax,min), F_betax,min = max(0.005 F_m/b [um, F_m/b in N/mm],
    0.5 F_beta) with F_beta the grade's total helix tolerance ``helix`` [m] (0 without a grade)."""
    reference_radius = geometry.driving.reference_radius
    line_load = float(iso["application_factor"]) * torque / reference_radius / geometry.pair.face_width
    pitch_velocity = 2.0 * math.pi * speed_rpm / 60.0 * reference_radius
    material = str(iso["material"])
    lowest = max(0.005 * line_load * 1e-3, 0.5 * helix * 1e6)  # um
    return iso6336_k_hbeta(
        max(f_ma * 1e6, lowest), float(mesh_ds.attrs["iso_mesh_stiffness_N_per_mm_um"]), line_load * 1e-3,
        material=material, pitch_line_velocity_m_per_s=pitch_velocity,
        allowable_contact_stress_N_per_mm2=float(iso["allowable_contact_stress"]) * 1e-6,
        running_in_allowance_um=running_in).face_load_factor
