"""One operating point of the gear dynamics: the system, the run and the record's metrics.

The 6-DOF system of paper Eqs. 13-14 is built from a stage-4 pair force table and the gear
pair's masses and inertias, run to steady state at one (torque, speed) (Eqs. 15-16,
:func:`roughgear.dynamics.simulate`), and its record summarised
(:func:`roughgear.dynamics.signals.record_metrics`). The dynamics stage and the in-process
chain (:mod:`roughgear.chain`) both run an operating point through :func:`operating_point`.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roughgear.dynamics.signals import RecordMetrics, record_metrics
from roughgear.dynamics.simulation import DynamicResult, StepRule, simulate
from roughgear.dynamics.system import DOF_NAMES, GearSystem
from roughgear.dynamics.tables import PairForceTable, secant_stiffness_table
from roughgear.gear.geometry import GearGeometry

__all__ = ["gear_system", "operating_point"]

log = logging.getLogger("roughgear")


def gear_system(pair_force: PairForceTable, table_forces: NDArray[np.float64],
                geometry: GearGeometry, *, gear: Mapping[str, Any], dynamics: Mapping[str, Any],
                torque: float) -> GearSystem:
    """The 6-DOF system (paper Eqs. 13-14) of a pair force table at ``torque`` N m.

    With ``dynamics["coupling"] == "update"`` the secant stiffness is tabulated over the
    mesh tables' forces ``table_forces`` (N) for the force-dependent update of Eq. 15.
    """
    stiffness_force = (secant_stiffness_table(pair_force, table_forces)
                       if dynamics["coupling"] == "update" else None)
    return GearSystem(
        geometry=geometry, pair_force=pair_force, torque_driving=float(torque),
        mass_driving=float(gear["mass_driving"]), inertia_driving=float(gear["inertia_driving"]),
        mass_driven=float(gear["mass_driven"]), inertia_driven=float(gear["inertia_driven"]),
        bearing_stiffness=float(dynamics["bearing_stiffness"]),
        bearing_damping_ratio=float(dynamics["bearing_damping_ratio"]),
        mesh_damping_ratio=float(dynamics["mesh_damping_ratio"]),
        stiffness_force=stiffness_force,
    )


def operating_point(pair_force: PairForceTable, table_forces: NDArray[np.float64],
                    geometry: GearGeometry, *, gear: Mapping[str, Any],
                    dynamics: Mapping[str, Any], torque: float, speed_rpm: float,
                    contact_law_limit: float = float("nan"),
                    where: str = "dynamics") -> tuple[DynamicResult, RecordMetrics]:
    """Steady-state dynamics at (``torque`` N m, ``speed_rpm``) and the record's metrics.

    Parameters
    ----------
    pair_force : PairForceTable
        The pair law of the contact model (stage 4).
    table_forces : ndarray
        Force grid of the mesh tables, N (for the secant-stiffness update).
    geometry : GearGeometry
    gear, dynamics : mapping
        The ``gear`` section and the simulation options of ``dynamics``.
    torque, speed_rpm : float
        Driving torque (N m) and speed (rpm).
    contact_law_limit : float
        Pair force beyond which the contact law is extrapolated, N (NaN: none).
    where : str
        What the run is, for messages.

    Returns
    -------
    DynamicResult, RecordMetrics
    """
    system = gear_system(pair_force, table_forces, geometry, gear=gear, dynamics=dynamics,
                         torque=torque)
    result = simulate(
        system, float(speed_rpm), coupling=dynamics["coupling"],
        mesh_periods_discard=(int(dynamics["min_discard_periods"]),
                              int(dynamics["max_discard_periods"])),
        mesh_periods_record=int(dynamics["record_periods"]),
        step_rule=StepRule(steps_per_mesh_period=int(dynamics["steps_per_mesh_period"]),
                           stability_factor=float(dynamics["stability_factor"])),
        output_rate=float(dynamics["output_rate"]),
        steady_state_tolerance=float(dynamics["steady_state_tolerance"]),
    )
    vertical = DOF_NAMES.index(f"{dynamics['vertical_axis']}_driving")
    metrics = record_metrics(
        result.acceleration[:, vertical], float(dynamics["output_rate"]), result.mesh_frequency,
        int(dynamics["harmonics"]), mesh_stiffness=result.mesh_stiffness,
        contact_lost=result.contact_lost, mesh_force=result.mesh_force,
        pairs_in_contact=result.pairs_in_contact, contact_law_limit=contact_law_limit,
        where=where)
    if metrics.fraction_beyond_contact_curve > 0:  # the job scripts summarise these per job
        log.info("%s: %.1f %% of the record loads a pair beyond the contact curve (%.4g N); the "
                 "contact law is extrapolated there", where,
                 100 * metrics.fraction_beyond_contact_curve, contact_law_limit)
    return result, metrics
