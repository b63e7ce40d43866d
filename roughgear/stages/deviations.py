"""Deviations job: the ISO 1328-1 pitch and profile deviations of both gears of a realisation.

For one surface (its ``accuracy_grade`` and ``deviation_fraction``) and seed: the
tolerances of both gears, the seeded deviation of every tooth
(:func:`roughgear.gear.iso1328.pair_deviations`) and the no-load separation of every pair
of a hunting period (:func:`roughgear.dynamics.deviations.pair_separation`), which the
models with deviations feed to the dynamics (:func:`separation_from_dataset`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

from roughgear.dynamics.deviations import PairSeparation, pair_separation
from roughgear.gear.geometry import GearPair, gear_geometry
from roughgear.gear.iso1328 import pair_deviations, pair_helix
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = ["deviations_job", "separation_from_dataset"]

_TOLERANCES = ("single_pitch", "total_cumulative_pitch", "total_profile", "profile_form",
               "profile_slope")
_PER_TOOTH = ("single_pitch", "cumulative_pitch", "profile_slope", "profile_form", "form_phase")
_PER_TOOTH_HELIX = ("slope", "form", "form_phase")


def deviations_job(*, gear: Mapping[str, Any], grade: int, fraction: float, settings: Mapping[str, Any],
                   base_seed: int, seed: int, name: str = "") -> xr.Dataset:
    """The flank deviations of realisation ``seed`` of a gear pair of one precision grade.

    Parameters
    ----------
    gear : mapping
        The config's ``gear`` section.
    grade : int
        ISO 1328-1 flank tolerance class.
    fraction : float
        Share of each tolerance the gears use.
    settings : mapping
        The config's ``deviations`` section (edition, eccentricity share, form waves,
        positions).
    base_seed, seed : int
        Config ``base_seed`` and the realisation.
    name : str
        Surface name, recorded as an attribute.

    Returns
    -------
    xarray.Dataset
        Per tooth of each gear (``tooth_driving``, ``tooth_driven``): single and cumulative
        pitch, profile slope and form deviations (m) and the form phase (rad); the
        tolerances of each gear over ``gear`` (m); ``separation`` over (``mesh_period``,
        ``position``): the no-load separation e of the pair entering in each mesh period of
        a hunting period along the path of contact (m).
    """
    geometry = gear_geometry(GearPair.from_section(gear))
    drawn = pair_deviations(int(gear["teeth_driving"]), int(gear["teeth_driven"]), float(gear["module"]),
                            float(gear["face_width"]), int(grade), float(fraction), int(base_seed),
                            int(seed), edition=str(settings["edition"]),
                            eccentricity_share=float(settings["eccentricity_share"]),
                            form_waves=int(settings["form_waves"]))
    separation = pair_separation(geometry, drawn.driving, drawn.driven,
                                 positions=int(settings["positions"]))
    data: dict[str, Any] = {}
    for side, deviations in (("driving", drawn.driving), ("driven", drawn.driven)):
        for quantity in _PER_TOOTH:
            data[f"{quantity}_{side}"] = (f"tooth_{side}", getattr(deviations, quantity))
    for quantity in _TOLERANCES:
        data[f"{quantity}_tolerance"] = ("gear", [getattr(drawn.tolerances_driving, quantity),
                                                  getattr(drawn.tolerances_driven, quantity)])
    helix = None
    if settings.get("helix"):  # the helix slope and form deviations of every tooth, their own stream
        helix = pair_helix(int(gear["teeth_driving"]), int(gear["teeth_driven"]), float(gear["module"]),
                           float(gear["face_width"]), int(grade), float(fraction), int(base_seed), int(seed),
                           edition=str(settings["edition"]), form_waves=int(settings["form_waves"]))
        for side, deviations in zip(("driving", "driven"), helix):
            for quantity in _PER_TOOTH_HELIX:
                data[f"helix_{quantity}_{side}"] = (f"tooth_{side}", getattr(deviations, quantity))
        for quantity in ("total_helix", "helix_slope", "helix_form"):
            data[f"{quantity}_tolerance"] = ("gear", [getattr(drawn.tolerances_driving, quantity),
                                                      getattr(drawn.tolerances_driven, quantity)])
    data["separation"] = (("mesh_period", "position"), separation.separation)
    ds = describe(xr.Dataset(data, coords={
        "gear": ("gear", ["driving", "driven"]),
        "tooth_driving": ("tooth_driving", np.arange(geometry.driving.teeth)),
        "tooth_driven": ("tooth_driven", np.arange(geometry.driven.teeth)),
        "mesh_period": ("mesh_period", np.arange(separation.hunting_period)),
        "position": ("position", separation.position),
    }), "deviations" if helix is None else "deviations_helix")
    ds.attrs.update(provenance_attributes(
        f"ISO 1328-1 flank deviations of {name} seed {seed}",
        {"gear": dict(gear), "grade": int(grade), "fraction": float(fraction),
         "settings": dict(settings)}))
    ds.attrs.update(
        surface=name, seed=int(seed), base_seed=int(base_seed), accuracy_grade=int(grade),
        deviation_fraction=float(fraction), edition=str(settings["edition"]),
        eccentricity_share=float(settings["eccentricity_share"]),
        form_waves=int(settings["form_waves"]), hunting_period=separation.hunting_period,
        teeth_driving=geometry.driving.teeth, teeth_driven=geometry.driven.teeth,
        eccentricity_driving=drawn.driving.eccentricity, eccentricity_driven=drawn.driven.eccentricity,
        separation_range=float(np.ptp(separation.separation)), helix=int(helix is not None),
    )
    ds.attrs["length_unit"] = "m (eccentricity_driving, eccentricity_driven, separation_range)"
    check_finite(ds, f"deviations {name} seed {seed}")
    return ds


def separation_from_dataset(ds: xr.Dataset) -> PairSeparation:
    """The :class:`~roughgear.dynamics.deviations.PairSeparation` a deviations dataset holds."""
    return PairSeparation(position=ds["position"].values, separation=ds["separation"].values,
                          teeth_driving=int(ds.attrs["teeth_driving"]),
                          teeth_driven=int(ds.attrs["teeth_driven"]))
