"""Limits of one dynamics run, in one place.

:func:`roughgear.dynamics.simulate` refuses a run beyond them, and the config check
(:mod:`roughgear.config`) refuses a config whose operating points, map speeds or
sensitivity bounds would reach them, before any job runs. Constants only, so that the
config check at every Snakefile parse imports neither numba nor scipy.
"""

from __future__ import annotations

__all__ = ["MAX_OUTPUT_SAMPLES", "MAX_STEPS", "MAX_STABILITY_FACTOR"]

#: Output samples of one record (time series of 6 accelerations and the mesh quantities).
MAX_OUTPUT_SAMPLES = 20_000_000
#: RK4 steps of one run, discarded and recorded periods together.
MAX_STEPS = 2_000_000_000
#: Largest step cap dt <= factor / f_max (RK4 is stable to 2 sqrt(2) / (2 pi); 0.4 keeps the
#: highest mode's amplitude error small).
MAX_STABILITY_FACTOR = 0.4
