"""Validation jobs: checks against the paper's tables."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import pandas as pd

from roughgear import surface

__all__ = ["table2_job"]


def table2_job(surfaces: Mapping[str, Mapping[str, Any]], realisations: int,
               base_seed: int) -> pd.DataFrame:
    """Paper Table 2 check: simulated Ra over many realisations against the measured Ra.

    Parameters
    ----------
    surfaces : mapping
        Surface name to resolved parameters; only surfaces with ``Ra_measured`` are listed.
    realisations : int
        Seeds 0 .. realisations-1 per surface (the first ones are the pipeline's surfaces).
    base_seed : int
        Config ``base_seed``.

    Returns
    -------
    pandas.DataFrame
        Columns ``surface, fractal_dimension, fractal_roughness_m, Ra_measured_m,
        Ra_simulated_mean_m, Ra_simulated_sd_m, relative_error`` with relative_error =
        (mean simulated - measured) / measured.
    """
    rows = []
    for name, params in surfaces.items():
        if params.get("Ra_measured") is None:
            continue
        spec = surface.SurfaceSpec.from_parameters(params)
        ra = surface.realisation_ra(spec, base_seed, range(realisations))
        measured = float(params["Ra_measured"])
        rows.append({
            "surface": name,
            "fractal_dimension": spec.fractal_dimension,
            "fractal_roughness_m": spec.fractal_roughness,
            "Ra_measured_m": measured,
            "Ra_simulated_mean_m": float(ra.mean()),
            "Ra_simulated_sd_m": float(ra.std(ddof=1)),
            "relative_error": float((ra.mean() - measured) / measured),
        })
    return pd.DataFrame(rows, columns=[
        "surface", "fractal_dimension", "fractal_roughness_m", "Ra_measured_m",
        "Ra_simulated_mean_m", "Ra_simulated_sd_m", "relative_error",
    ])
