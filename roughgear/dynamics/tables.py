"""Mesh-law tables of one tooth pair, the interface between the mesh and dynamics stages.

The mesh stage delivers the force of one tooth pair against (mesh position, pair
deflection) as a :class:`PairForceTable` (the force form of paper Eq. 15) and, for the literal
"update k from the current force" scheme (``docs/model.md``, 'Force-dependent stiffness in
the dynamics'), a :class:`StiffnessForceTable` of secant stiffness against force.
:func:`mesh_potential_energy` integrates a pair table over deflection (energy checks).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from roughgear import checks
from roughgear.errors import ConfigError
from roughgear.interpolate import interp_rows

__all__ = [
    "PairForceTable",
    "StiffnessForceTable",
    "linear_pair_force_table",
    "mesh_potential_energy",
    "secant_stiffness_table",
]


def nodal_tangent(force: NDArray[np.float64], deflection: NDArray[np.float64]) -> NDArray[np.float64]:
    """dF/d delta at the nodes of ``force`` along its last axis, on ``deflection`` [N/m]:
    numpy.gradient, second order inside and one-sided second order at the ends (first order
    with two nodes); :meth:`PairForceTable.tangent_stiffness` takes it, the per-tooth face
    laws (:meth:`roughgear.face_laws.FaceLaws.stacked_tangent`) its compiled twin of the same
    bits on three nodes or more."""
    return np.gradient(force, deflection, axis=-1, edge_order=2 if deflection.size >= 3 else 1)


@dataclass(frozen=True)
class PairForceTable:
    """Force of one tooth pair against mesh position and pair deflection.

    Parameters
    ----------
    position : array_like, shape (n_position,)
        Mesh positions s on the line of action, from the driving base-circle tangent point
        N_p [m], strictly increasing, covering [s_A, s_E] of the pair it is used with.
    deflection : array_like, shape (n_deflection,)
        Pair deflection (approach along the line of action) [m], strictly increasing,
        starting at 0.
    force : array_like, shape (n_position, n_deflection)
        Pair force [N]: 0 at deflection 0, non-decreasing in deflection (a row may be all
        zero, e.g. a relieved tip at the end of the path; the pairs in contact together must
        carry the static load, which :func:`~roughgear.dynamics.statics.quasi_static_mesh`
        checks).

    Raises
    ------
    ConfigError
        If a grid is not 1-D, finite and strictly increasing, the deflection grid does not
        start at 0, or the force array has the wrong shape, is non-finite, is not 0 at zero
        deflection or decreases with deflection.

    Notes
    -----
    The table scheme (``docs/model.md``, 'Force-dependent stiffness in the dynamics').
    Between nodes the force is interpolated bilinearly; above the last deflection it is
    extrapolated linearly with the last interval's slope (the run counts such instants,
    :attr:`~roughgear.dynamics.simulation.DynamicResult.beyond_table_steps`); positions
    outside the grid are clamped. Arrays are copied (the table owns them).
    """

    position: NDArray[np.float64]
    deflection: NDArray[np.float64]
    force: NDArray[np.float64]

    def __post_init__(self) -> None:
        pos = checks.increasing_grid("PairForceTable.position", self.position)
        dfl = checks.increasing_grid("PairForceTable.deflection", self.deflection)
        if dfl[0] != 0.0:
            raise ConfigError(
                f"PairForceTable.deflection[0]={dfl[0]!r}; allowed: 0 (the table starts unloaded)"
            )
        force = np.array(self.force, dtype=np.float64)
        if force.shape != (pos.size, dfl.size):
            raise ConfigError(
                f"PairForceTable.force has shape {force.shape}; allowed: (n_position, "
                f"n_deflection) = ({pos.size}, {dfl.size})"
            )
        if not np.all(np.isfinite(force)):
            raise ConfigError("PairForceTable.force holds non-finite values; allowed: finite")
        if np.any(force[:, 0] != 0.0):
            raise ConfigError(
                f"PairForceTable.force[:, 0] has max |value| {np.max(np.abs(force[:, 0])):.3g} N;"
                " allowed: 0 at zero deflection"
            )
        if not np.all(np.diff(force, axis=1) >= 0.0):
            raise ConfigError(
                "PairForceTable.force decreases with deflection at some position; allowed: "
                "non-decreasing in deflection"
            )
        object.__setattr__(self, "position", pos)
        object.__setattr__(self, "deflection", dfl)
        object.__setattr__(self, "force", force)

    def tangent_stiffness(self) -> NDArray[np.float64]:
        """Nodal tangent stiffness dF/d delta of the table [N/m], shape of :attr:`force`.

        Returns
        -------
        numpy.ndarray
            Second-order finite differences along the deflection axis (numpy.gradient,
            one-sided second order at the ends; first order if there are only two nodes).

        Notes
        -----
        The derivative of the bilinear force interpolant itself is piecewise constant in
        deflection and jumps at every node; interpolating these nodal derivatives instead
        gives a continuous k(t) that converges at second order to the law's tangent
        stiffness (the tangent stiffness is what the dynamics feels).
        """
        cached = self.__dict__.get("_tangent")
        if cached is None:  # computed once per table (the statics and the run each read it)
            cached = nodal_tangent(self.force, self.deflection)
            cached.setflags(write=False)
            object.__setattr__(self, "_tangent", cached)
        return cached


@dataclass(frozen=True)
class StiffnessForceTable:
    """Secant stiffness of one tooth pair against mesh position and pair force.

    Parameters
    ----------
    position : array_like, shape (n_position,)
        Mesh positions s from N_p [m], strictly increasing, covering [s_A, s_E].
    force : array_like, shape (n_force,)
        Pair force [N], strictly increasing, > 0.
    secant_stiffness : array_like, shape (n_position, n_force)
        Pair secant stiffness F / delta(F) at that force [N/m], finite and > 0.

    Raises
    ------
    ConfigError
        If a grid is invalid, a force is <= 0, or a stiffness is non-finite or <= 0.

    Notes
    -----
    The literal update scheme (``docs/model.md``, 'Force-dependent stiffness in the
    dynamics'). Looked up bilinearly; forces outside [force[0], force[-1]] are clamped to
    the ends. The stiffness must be > 0: in the one-step-lagged scheme a pair with zero
    stiffness would never take load again. A pair entering contact (lagged force 0)
    therefore starts at the stiffness of the smallest tabulated force.
    """

    position: NDArray[np.float64]
    force: NDArray[np.float64]
    secant_stiffness: NDArray[np.float64]

    def __post_init__(self) -> None:
        pos = checks.increasing_grid("StiffnessForceTable.position", self.position)
        force = checks.increasing_grid("StiffnessForceTable.force", self.force)
        if force[0] <= 0.0:
            raise ConfigError(f"StiffnessForceTable.force[0]={force[0]!r}; allowed: > 0 N")
        k = np.array(self.secant_stiffness, dtype=np.float64)
        if k.shape != (pos.size, force.size):
            raise ConfigError(
                f"StiffnessForceTable.secant_stiffness has shape {k.shape}; allowed: "
                f"(n_position, n_force) = ({pos.size}, {force.size})"
            )
        if not np.all(np.isfinite(k)) or not np.all(k > 0.0):
            raise ConfigError(
                "StiffnessForceTable.secant_stiffness has non-finite or non-positive values; "
                "allowed: finite values > 0 N/m"
            )
        object.__setattr__(self, "position", pos)
        object.__setattr__(self, "force", force)
        object.__setattr__(self, "secant_stiffness", k)


def linear_pair_force_table(
    position: ArrayLike, pair_stiffness: ArrayLike, max_deflection: float
) -> PairForceTable:
    """Pair force table of a linear law F = k(s) delta.

    Parameters
    ----------
    position : array_like, shape (n,)
        Mesh positions s [m], strictly increasing.
    pair_stiffness : array_like, shape (n,)
        Pair stiffness k(s) [N/m], > 0 (e.g. from
        :func:`roughgear.gear.tooth_stiffness.pair_stiffness_linear`).
    max_deflection : float
        Last deflection node [m] (the law is exact, and extrapolated, beyond it).

    Returns
    -------
    PairForceTable
        Three deflection nodes 0, max/2, max.

    Raises
    ------
    ConfigError
        If the stiffness is not finite and > 0, or the shapes disagree.
    """
    k = np.asarray(pair_stiffness, dtype=np.float64)
    pos = np.asarray(position, dtype=np.float64)
    if k.shape != pos.shape or not np.all(np.isfinite(k)) or not np.all(k > 0.0):
        raise ConfigError(
            f"pair_stiffness has shape {k.shape} (position {pos.shape}) or values <= 0; allowed: "
            "finite values > 0 N/m, one per position"
        )
    d_max = checks.positive("max_deflection", max_deflection)
    dfl = np.array([0.0, 0.5 * d_max, d_max])
    return PairForceTable(position=pos, deflection=dfl, force=k[:, None] * dfl[None, :])


def secant_stiffness_table(table: PairForceTable, force: ArrayLike) -> StiffnessForceTable:
    """Secant-stiffness table of the same law as a pair force table.

    Parameters
    ----------
    table : PairForceTable
        Force-deflection law, strictly increasing in deflection at every position.
    force : array_like
        Pair forces [N], strictly increasing, > 0.

    Returns
    -------
    StiffnessForceTable
        k_sec(s, F) = F / delta(s, F), delta from inverting the table's piecewise-linear
        F(delta) at each tabulated position exactly; above the table's last force the
        inversion follows the last interval's slope, as the integrator extrapolates.

    Raises
    ------
    ConfigError
        If a force grid value is <= 0 or the grid is not increasing, or a table row is not
        strictly increasing (its inverse is not unique).
    """
    f = checks.increasing_grid("force", force)
    if f[0] <= 0.0:
        raise ConfigError(f"force[0]={f[0]!r} N; allowed: > 0")
    rows = table.force
    flat = np.nonzero(~np.all(np.diff(rows, axis=1) > 0.0, axis=1))[0]
    if flat.size:
        raise ConfigError(
            f"PairForceTable.force is not strictly increasing at position "
            f"{table.position[flat[0]]:.6g} m; allowed: strictly increasing rows for a secant table"
        )
    d = table.deflection
    slope = (rows[:, -1] - rows[:, -2]) / (d[-1] - d[-2])
    delta = np.stack([np.interp(f, row, d) for row in rows])
    above = f[None, :] > rows[:, -1:]
    delta = np.where(above, d[-1] + (f[None, :] - rows[:, -1:]) / slope[:, None], delta)
    return StiffnessForceTable(
        position=table.position, force=f, secant_stiffness=f[None, :] / delta
    )


def mesh_potential_energy(
    table: PairForceTable, position: ArrayLike, deflection: ArrayLike
) -> NDArray[np.float64]:
    """Potential energy of one pair, the integral of the table force over deflection.

    Parameters
    ----------
    table : PairForceTable
        Force law.
    position : array_like
        Mesh positions s [m].
    deflection : array_like
        Pair deflection lambda [m], broadcast with ``position``; <= 0 gives 0.

    Returns
    -------
    numpy.ndarray
        U(s, lambda) = integral_0^lambda F(s, delta) d delta [J] of exactly the bilinear
        (and linearly extrapolated) interpolant the integrator uses.
    """
    s, lam = np.broadcast_arrays(
        np.asarray(position, dtype=np.float64), np.asarray(deflection, dtype=np.float64)
    )
    dfl = table.deflection
    cum = np.concatenate(
        [np.zeros((table.force.shape[0], 1)),
         np.cumsum(0.5 * (table.force[:, 1:] + table.force[:, :-1]) * np.diff(dfl), axis=1)],
        axis=1,
    )
    rows_f = interp_rows(table.position, table.force, s)
    rows_u = interp_rows(table.position, cum, s)
    x = np.maximum(lam, 0.0)
    idx = np.clip(np.searchsorted(dfl, x, side="right") - 1, 0, dfl.size - 2)
    h = dfl[idx + 1] - dfl[idx]
    d = x - dfl[idx]
    f0 = np.take_along_axis(rows_f, idx[..., None], axis=-1)[..., 0]
    f1 = np.take_along_axis(rows_f, idx[..., None] + 1, axis=-1)[..., 0]
    u0 = np.take_along_axis(rows_u, idx[..., None], axis=-1)[..., 0]
    return u0 + f0 * d + 0.5 * (f1 - f0) / h * d * d

