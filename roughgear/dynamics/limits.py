"""Limits of one dynamics run, in one place.

:func:`roughgear.dynamics.simulate` refuses a run beyond them, and the config check
(:mod:`roughgear.config`) refuses a config whose operating points, map speeds or
sensitivity bounds would reach them, before any job runs. Constants and three lines of
arithmetic only, so that the config check at every Snakefile parse imports neither numba
nor scipy.
"""

from __future__ import annotations

import math

__all__ = ["MAX_OUTPUT_SAMPLES", "MAX_STEPS", "MAX_STABILITY_FACTOR", "output_samples",
           "samples_per_period", "below_nyquist"]

#: Output samples of one record (time series of 6 accelerations and the mesh quantities).
MAX_OUTPUT_SAMPLES = 20_000_000
#: RK4 steps of one run, discarded and recorded periods together.
MAX_STEPS = 2_000_000_000
#: Largest step cap dt <= factor / f_max (RK4 is stable to 2 sqrt(2) / (2 pi); 0.4 keeps the
#: highest mode's amplitude error small).
MAX_STABILITY_FACTOR = 0.4


def output_samples(mesh_periods: int, rate: float, mesh_frequency: float) -> int:
    """Output samples of a record of ``mesh_periods`` at ``rate`` [Hz] (the last partial one
    counted, a rounding of a whole number not)."""
    return math.ceil(mesh_periods * rate / mesh_frequency - 1e-9)


def samples_per_period(rate: float, mesh_frequency: float) -> int:
    """Whole samples per mesh period at least ``rate`` gives: n = ceil(rate / f_m) (the
    hunting records, sampled at n f_m)."""
    return output_samples(1, rate, mesh_frequency)


def below_nyquist(harmonics: int, mesh_frequency: float, rate: float) -> bool:
    """Whether the highest reported mesh harmonic lies below the Nyquist frequency rate / 2."""
    return harmonics * mesh_frequency < 0.5 * rate
