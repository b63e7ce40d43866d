"""Global sensitivity analysis of the map metrics with SALib (Sobol indices, Morris screening).

The paper ranks torque, speed, D3 and G3 by eye from one-at-a-time maps (Sec. 4). This
module states the same four parameters as a SALib problem and estimates, for the maximum
mesh stiffness and the RMS acceleration,

- the first-order and total Sobol indices S1 and ST with bootstrap confidence intervals,
  from Saltelli's extension of the (scrambled) Sobol sequence
  (:func:`SALib.sample.sobol.sample`, :func:`SALib.analyze.sobol.analyze`, no second order);
- the Morris elementary-effect statistics mu, mu*, sigma and the bootstrap interval of mu*
  (:func:`SALib.sample.morris.sample`, :func:`SALib.analyze.morris.analyze`).

Parameters are sampled uniformly between their bounds except the fractal roughness G3,
which spans decades: it is sampled **log-uniformly**, i.e. the SALib problem variable is
log10(G3 / 1 m), uniform between log10 of the bounds. Everything here is pure (no I/O);
the model runs are :func:`roughgear.chain.evaluate_rows`.

References
----------
Saltelli, A. et al. (2010). Variance based sensitivity analysis of model output. Computer
Physics Communications 181, 259-270. Morris, M. D. (1991). Factorial sampling plans for
preliminary computational experiments. Technometrics 33, 161-174.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from typing import TYPE_CHECKING

import numpy as np

from roughgear.variables import describe, variable

if TYPE_CHECKING:  # imported where used: the workflow reads design_sizes at every parse
    import xarray as xr

__all__ = [
    "PARAMETERS",
    "OUTPUTS",
    "PARAMETER_UNITS",
    "OUTPUT_UNITS",
    "problem_from_bounds",
    "to_physical",
    "sobol_design",
    "morris_design",
    "design_sizes",
    "batch_count",
    "sobol_indices",
    "morris_indices",
    "indices_dataset",
]

#: Parameter names (the order of the SALib problem and of the ``parameter`` dimension).
PARAMETERS: tuple[str, ...] = ("torque", "speed", "fractal_dimension", "fractal_roughness")
#: Units of each parameter's physical value (G3 is sampled as log10 of it in m), as the
#: design file writes them (:mod:`roughgear.variables`).
PARAMETER_UNITS: dict[str, str] = {name: variable("sensitivity_samples", name).units
                                   for name in PARAMETERS}
#: Model outputs (the ``output`` dimension) and their units, as the batch files write them.
OUTPUTS: tuple[str, ...] = ("max_mesh_stiffness", "rms_acceleration")
OUTPUT_UNITS: dict[str, str] = {name: variable("sensitivity_batch", name).units
                                for name in OUTPUTS}


def problem_from_bounds(bounds: Mapping[str, Sequence[float]]) -> dict[str, Any]:
    """The SALib problem over (torque, speed, D3, log10 G3).

    Parameters
    ----------
    bounds : mapping
        ``torque`` [low, high] in N m, ``speed_rpm`` [low, high] in rpm,
        ``fractal_dimension`` [low, high] (2 < D3 < 3), ``fractal_roughness`` [low, high]
        in m (> 0).

    Returns
    -------
    dict
        ``num_vars`` 4, ``names`` :data:`PARAMETERS`, ``bounds`` with the fractal
        roughness as log10(G3 / 1 m), so that G3 is sampled log-uniformly.

    Raises
    ------
    ValueError
        If a lower bound is not below its upper bound or G3 <= 0 (the config validation
        reports the same with the key path before any job).
    """
    keys = ("torque", "speed_rpm", "fractal_dimension", "fractal_roughness")
    rows = []
    for key in keys:
        low, high = (float(v) for v in bounds[key])
        if not low < high:
            raise ValueError(f"bounds {key} = {[low, high]}: lower bound must be below the upper "
                             "bound")
        if key == "fractal_roughness":
            if low <= 0:
                raise ValueError(f"bounds fractal_roughness = {[low, high]}: must be > 0 m")
            low, high = float(np.log10(low)), float(np.log10(high))
        rows.append([low, high])
    return {"num_vars": len(PARAMETERS), "names": list(PARAMETERS), "bounds": rows}


def to_physical(design: np.ndarray) -> dict[str, np.ndarray]:
    """Columns of a design in problem space -> physical values (G3 = 10**column, m).

    Parameters
    ----------
    design : numpy.ndarray
        (n, 4) rows of (torque N m, speed rpm, D3, log10 G3).

    Returns
    -------
    dict of str to numpy.ndarray
        One array per name of :data:`PARAMETERS`, in its :data:`PARAMETER_UNITS`.
    """
    design = np.asarray(design, dtype=np.float64)
    out = {name: design[:, i].copy() for i, name in enumerate(PARAMETERS)}
    out["fractal_roughness"] = 10.0 ** design[:, 3]
    return out


def sobol_design(problem: Mapping[str, Any], base_samples: int, seed: int) -> np.ndarray:
    """Saltelli design (scrambled Sobol sequence, no second order) of ``base_samples`` N.

    Parameters
    ----------
    problem : mapping
        :func:`problem_from_bounds`.
    base_samples : int
        N, a power of two (the Sobol sequence's balance properties need it).
    seed : int
        Seed of the scrambling.

    Returns
    -------
    numpy.ndarray
        (N (k + 2), k) rows in problem space (k = 4 parameters).
    """
    from SALib.sample import sobol as sobol_sample  # SALib (with scipy.stats) costs 0.9 s to import

    return np.asarray(sobol_sample.sample(dict(problem), int(base_samples), calc_second_order=False,
                                          scramble=True, seed=int(seed)), dtype=np.float64)


def morris_design(problem: Mapping[str, Any], trajectories: int, levels: int,
                  seed: int) -> np.ndarray:
    """Morris one-at-a-time trajectories (plain Morris 1991, no trajectory optimisation).

    Returns
    -------
    numpy.ndarray
        (trajectories (k + 1), k) rows in problem space.
    """
    from SALib.sample import morris as morris_sample

    return np.asarray(morris_sample.sample(dict(problem), int(trajectories), num_levels=int(levels),
                                           optimal_trajectories=None, local_optimization=False,
                                           seed=int(seed)), dtype=np.float64)


def design_sizes(base_samples: int, trajectories: int,
                 n_parameters: int = len(PARAMETERS)) -> tuple[int, int]:
    """Rows of the Sobol (N (k + 2)) and the Morris (r (k + 1)) designs, known before sampling."""
    return int(base_samples) * (n_parameters + 2), int(trajectories) * (n_parameters + 1)


def batch_count(base_samples: int, trajectories: int, batch_size: int) -> int:
    """Batch jobs of one study: ceil((Sobol rows + Morris rows) / batch_size).

    Light on imports (numpy only), since the workflow reads it at every Snakefile parse.
    """
    n_sobol, n_morris = design_sizes(base_samples, trajectories)
    return -(-(n_sobol + n_morris) // int(batch_size))


def sobol_indices(problem: Mapping[str, Any], outputs: np.ndarray, *, num_resamples: int,
                  conf_level: float, seed: int) -> dict[str, np.ndarray]:
    """First-order and total Sobol indices and their bootstrap confidence half-widths.

    Parameters
    ----------
    problem : mapping
        :func:`problem_from_bounds`.
    outputs : numpy.ndarray
        Model outputs at the rows of :func:`sobol_design`, in its order.
    num_resamples : int
        Bootstrap resamples.
    conf_level : float
        Confidence level of the interval (e.g. 0.95).
    seed : int
        Seed of the bootstrap (>= 1: SALib ignores a seed of 0).

    Returns
    -------
    dict
        ``S1``, ``S1_conf``, ``ST``, ``ST_conf`` (arrays over the parameters, units 1).
    """
    from SALib.analyze import sobol as sobol_analyze

    result = sobol_analyze.analyze(dict(problem), np.asarray(outputs, dtype=np.float64),
                                   calc_second_order=False, num_resamples=int(num_resamples),
                                   conf_level=float(conf_level), print_to_console=False,
                                   seed=int(seed))
    return {key: np.asarray(result[key], dtype=np.float64)
            for key in ("S1", "S1_conf", "ST", "ST_conf")}


def morris_indices(problem: Mapping[str, Any], design: np.ndarray, outputs: np.ndarray, *,
                   levels: int, num_resamples: int, conf_level: float,
                   seed: int) -> dict[str, np.ndarray]:
    """Morris statistics of the elementary effects.

    Returns
    -------
    dict
        ``mu``, ``mu_star``, ``sigma``, ``mu_star_conf`` over the parameters, in units of
        the output (an elementary effect is the output change per step Delta of the unit
        hypercube, divided by Delta: the change over the whole range if linear).
    """
    from SALib.analyze import morris as morris_analyze

    result = morris_analyze.analyze(dict(problem), np.asarray(design, dtype=np.float64),
                                    np.asarray(outputs, dtype=np.float64),
                                    num_resamples=int(num_resamples), conf_level=float(conf_level),
                                    num_levels=int(levels), seed=int(seed))
    return {key: np.asarray(result[key], dtype=np.float64)
            for key in ("mu", "mu_star", "sigma", "mu_star_conf")}


def indices_dataset(sobol: Mapping[str, Mapping[str, np.ndarray]],
                    morris: Mapping[str, Mapping[str, np.ndarray]],
                    morris_scale: Mapping[str, float], *, conf_level: float) -> xr.Dataset:
    """Sobol and Morris indices of every output as one dataset over (output, parameter).

    Parameters
    ----------
    sobol : mapping
        Output name -> :func:`sobol_indices`.
    morris : mapping
        Output name -> :func:`morris_indices` (in the output's units).
    morris_scale : mapping
        Output name -> the mean of the output over the Morris design (its units); the
        Morris statistics are stored divided by it (relative, units 1), so that both
        outputs share a variable and mu* compares with the one-at-a-time relative change
        (max - min) / mean of ``results/validation/sensitivity.csv``.
    conf_level : float
        Confidence level of the intervals, recorded as an attribute.

    Returns
    -------
    xarray.Dataset
        ``S1``, ``S1_conf``, ``ST``, ``ST_conf``, ``morris_mu``, ``morris_mu_star``,
        ``morris_sigma``, ``morris_mu_star_conf`` over (output, parameter), units 1, and
        ``morris_scale_<output>`` (0-d, the output's units).
    """
    import xarray as xr

    outputs = list(sobol)
    data: dict[str, Any] = {}
    for key in ("S1", "S1_conf", "ST", "ST_conf"):
        data[key] = (("output", "parameter"),
                     np.array([sobol[o][key] for o in outputs], dtype=np.float64))
    for key in ("mu", "mu_star", "sigma", "mu_star_conf"):
        data[f"morris_{key}"] = (("output", "parameter"), np.array(
            [np.asarray(morris[o][key], dtype=np.float64) / float(morris_scale[o])
             for o in outputs]))
    for o in outputs:
        data[f"morris_scale_{o}"] = ((), float(morris_scale[o]))
    sampling = ["log10-uniform" if p == "fractal_roughness" else "uniform" for p in PARAMETERS]
    ds = describe(xr.Dataset(data, coords={
        "output": ("output", outputs),
        "parameter": ("parameter", list(PARAMETERS)),
        "parameter_units": ("parameter", [PARAMETER_UNITS[p] for p in PARAMETERS]),
        "sampling": ("parameter", sampling),
    }), "sobol")
    ds.attrs.update(conf_level=float(conf_level))
    return ds
