"""Stage 'dynamics': 6-DOF spur-gear vibration with a force-dependent mesh (paper Eqs. 13-16).

- :mod:`roughgear.dynamics.tables`: pair force and secant-stiffness tables of one tooth pair
  (reference sheet Section 5);
- :mod:`roughgear.dynamics.system`: :class:`GearSystem`, the masses, bearings, damping, load
  and mesh law of the model (sheet Section 4);
- :mod:`roughgear.dynamics.statics`: quasi-static load sharing, static equilibrium,
  linearisation, natural frequencies and energy;
- :mod:`roughgear.dynamics.simulation`: :func:`simulate`, its :class:`StepRule` and
  :class:`DynamicResult`;
- :mod:`roughgear.dynamics.integrator`: the compiled fixed-step RK4 kernel and a plain-Python
  reference right-hand side;
- :mod:`roughgear.dynamics.signals`: RMS, peak-to-peak, amplitude spectrum, mesh harmonics,
  and the :class:`~roughgear.dynamics.signals.RecordMetrics` of a record;
- :mod:`roughgear.dynamics.run`: one operating point (system, run and record metrics), as the
  dynamics stage and :mod:`roughgear.chain` run it.

All quantities are SI (m, N, Pa, s, rad) unless a name says otherwise.
"""

from __future__ import annotations

from roughgear.dynamics.signals import (
    amplitude_spectrum,
    harmonic_amplitudes,
    peak_to_peak,
    rms,
    whole_period_samples,
)
from roughgear.dynamics.simulation import DynamicResult, StepRule, simulate
from roughgear.dynamics.statics import (
    QuasiStaticMesh,
    StaticEquilibrium,
    linearised_matrices,
    mean_mesh_stiffness,
    natural_frequencies,
    quasi_static_mesh,
    static_equilibrium,
    total_energy,
)
from roughgear.dynamics.system import DOF_NAMES, GearSystem
from roughgear.dynamics.tables import (
    PairForceTable,
    StiffnessForceTable,
    linear_pair_force_table,
    mesh_potential_energy,
    secant_stiffness_table,
)

__all__ = [
    "DOF_NAMES",
    "DynamicResult",
    "GearSystem",
    "PairForceTable",
    "QuasiStaticMesh",
    "StaticEquilibrium",
    "StepRule",
    "StiffnessForceTable",
    "amplitude_spectrum",
    "harmonic_amplitudes",
    "linear_pair_force_table",
    "linearised_matrices",
    "mean_mesh_stiffness",
    "mesh_potential_energy",
    "natural_frequencies",
    "peak_to_peak",
    "quasi_static_mesh",
    "rms",
    "secant_stiffness_table",
    "simulate",
    "static_equilibrium",
    "total_energy",
    "whole_period_samples",
]
