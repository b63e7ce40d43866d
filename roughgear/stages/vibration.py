"""Validation job: simulated vibration against measured accelerometer records.

Per operating point, grade and metric (RMS, peak-to-peak, amplitude at k f_m) the measured
value of the configured CSV, the simulated mean over seeds from the dynamics summary and the
relative error (simulated - measured) / measured.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd
import xarray as xr

from roughgear.errors import DataError
from roughgear.vibration import metric_names, read_measured_vibration, vibration_metrics

__all__ = ["COMPARISON_COLUMNS", "vibration_comparison_job"]

#: Columns of ``results/validation/vibration.csv``; units are in the names (``_m_s2`` m s-2,
#: ``relative_error`` and ``measured_periods`` dimensionless).
COMPARISON_COLUMNS = (
    "operating_point", "grade", "torque_N_m", "speed_rpm", "mesh_frequency_Hz", "metric",
    "measured_m_s2", "simulated_m_s2", "simulated_sd_m_s2", "relative_error", "seeds",
    "measured_periods", "sampling_rate_Hz", "measured_file",
)

_SIMULATED = {"rms": "rms_acceleration", "peak_to_peak": "peak_to_peak_acceleration"}


def vibration_comparison_job(summary: xr.Dataset, files: Mapping[str, Mapping[str, str]]) -> pd.DataFrame:
    """Compare measured records with the simulated vibration of every configured grade.

    Parameters
    ----------
    summary : xarray.Dataset
        ``results/dynamics/summary.nc`` (``rms_acceleration``, ``peak_to_peak_acceleration``,
        ``harmonic_amplitude`` and ``mesh_frequency`` over surface, seed, operating_point).
    files : mapping
        Operating point -> grade -> CSV path (:func:`roughgear.vibration.measured_vibration_files`).

    Returns
    -------
    pandas.DataFrame
        One row per (operating point, grade, metric), columns :data:`COMPARISON_COLUMNS`,
        sorted by point and grade, metrics in the order rms, peak_to_peak, harmonic_1 ...

    Raises
    ------
    DataError
        If a point or grade is not in the summary, or a file is malformed.

    Notes
    -----
    The measured record is analysed at the mesh frequency the simulation used (the
    summary's ``mesh_frequency``, z_p n / 60) with the summary's number of harmonics. The
    simulated value is the mean over seeds, its spread the sample standard deviation
    (ddof = 1; 0 for one seed). A measured value of zero gives a NaN relative error.
    """
    n_harmonics = int(summary.sizes["harmonic"])
    surfaces = [str(s) for s in summary["surface"].values]
    points = [str(p) for p in summary["operating_point"].values]
    rows = []
    measured_of: dict[tuple[str, str], dict[str, float]] = {}  # one file may serve every grade
    for point in sorted(files):
        if point not in points:
            raise DataError(f"operating point {point!r} is not in the dynamics summary; known: {', '.join(points)}")
        for grade in sorted(files[point]):
            if grade not in surfaces:
                raise DataError(f"grade {grade!r} is not in the dynamics summary; known: {', '.join(surfaces)}")
            run = summary.sel(surface=grade, operating_point=point)
            f_m = float(run["mesh_frequency"].mean("seed"))
            key = (point, files[point][grade])
            if key not in measured_of:
                record = read_measured_vibration(files[point][grade], f_m, n_harmonics)
                measured_of[key] = {**vibration_metrics(record.acceleration, record.rate, f_m, n_harmonics),
                                    "rate": record.rate, "path": record.path}
            measured = measured_of[key]
            simulated = {name: run[variable] for name, variable in _SIMULATED.items()}
            simulated.update({f"harmonic_{k}": run["harmonic_amplitude"].sel(harmonic=k)
                              for k in range(1, n_harmonics + 1)})
            for metric in metric_names(n_harmonics):
                values = simulated[metric].values
                values = values[np.isfinite(values)]  # the summary pads surfaces with fewer seeds with NaN
                if values.size == 0:
                    raise DataError(f"no finite simulated {metric} for grade {grade!r} at {point!r} in the dynamics summary")
                mean = float(np.mean(values))
                spread = float(np.std(values, ddof=1)) if values.size > 1 else 0.0
                rows.append({
                    "operating_point": point, "grade": grade,
                    "torque_N_m": float(run["torque"]), "speed_rpm": float(run["speed"]),
                    "mesh_frequency_Hz": f_m, "metric": metric,
                    "measured_m_s2": measured[metric], "simulated_m_s2": mean, "simulated_sd_m_s2": spread,
                    "relative_error": (mean - measured[metric]) / measured[metric] if measured[metric] != 0 else np.nan,
                    "seeds": int(values.size), "measured_periods": measured["periods"],
                    "sampling_rate_Hz": measured["rate"], "measured_file": measured["path"],
                })
    return pd.DataFrame(rows, columns=list(COMPARISON_COLUMNS))
