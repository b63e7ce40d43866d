"""6-DOF lumped-parameter spur-gear dynamics with a force-dependent mesh (paper Eqs. 13-16).

The mesh stage delivers the force of one tooth pair against (mesh position, pair deflection)
as a :class:`PairForceTable` (reference sheet Section 5.3) and, for the literal
"update k from the current force" scheme of sheet Section 5.4, a :class:`StiffnessForceTable`
of secant stiffness against force. :class:`GearSystem` adds masses, bearings, damping and
torque; :func:`simulate` integrates the equations of motion (compiled RK4 of
:mod:`roughgear.dynamics.integrator`) and returns a :class:`DynamicResult` sampled at the
experiment's rate.

Model (every choice is listed in :func:`simulate`'s Notes; sheet Sections 1.4, 4, 5):

- X = (x_p, y_p, theta_p, x_g, y_g, theta_g) (Eq. 14); translations of the gear centres in
  a fixed frame, theta vibratory rotations about the nominal rotation.
- lambda = (x_p - x_g) cos a_w + (y_p - y_g) sin a_w - R_bp theta_p - R_bg theta_g (Eq. 16)
  with a_w the operating pressure angle; b = d lambda / dX.
- M Xdd + C_b Xd + K_b X + b F_mesh = T (Eq. 13 in force form), T = (0, 0, -T_p, 0, 0, -T_g),
  T_g = T_p R_bg / R_bp, so the static mesh force is T_p / R_bp > 0 and the static
  deflection lambda > 0.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from roughgear.dynamics import integrator as _integ
from roughgear.errors import ConfigError, NumericalError
from roughgear.interpolate import interp_rows
from roughgear.gear.geometry import GearGeometry, candidate_pairs, mesh_frequency, pair_positions

__all__ = [
    "DOF_NAMES",
    "DynamicResult",
    "GearSystem",
    "PairForceTable",
    "QuasiStaticMesh",
    "StaticEquilibrium",
    "StepRule",
    "StiffnessForceTable",
    "linear_pair_force_table",
    "linearised_matrices",
    "mean_mesh_stiffness",
    "mesh_potential_energy",
    "natural_frequencies",
    "quasi_static_mesh",
    "secant_stiffness_table",
    "simulate",
    "static_equilibrium",
    "total_energy",
]

logger = logging.getLogger(__name__)

#: Order of the degrees of freedom in every (n, 6) array (paper Eq. 14).
DOF_NAMES = ("x_driving", "y_driving", "theta_driving", "x_driven", "y_driven", "theta_driven")

#: Table 1 of the paper: masses [kg] and moments of inertia [kg m^2].
TABLE1_MASS_DRIVING = 3.1791
TABLE1_INERTIA_DRIVING = 9.47e-3
TABLE1_MASS_DRIVEN = 2.9387
TABLE1_INERTIA_DRIVEN = 8.29e-3
#: Bearing radial stiffness [N/m], PHM-BGU default (sheet Section 4.3; the paper gives none).
DEFAULT_BEARING_STIFFNESS = 1.9e8

# Mesh positions used for period means of the quasi-static stiffness (midpoint rule).
_MEAN_SAMPLES = 512
# Output arrays larger than this are refused (memory guard).
_MAX_OUTPUT_SAMPLES = 20_000_000
# Largest number of steps in one run.
_MAX_STEPS = 2_000_000_000


# --------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------


def _is_number(value: object) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


def _positive(name: str, value: object) -> float:
    if not _is_number(value) or not math.isfinite(float(value)) or float(value) <= 0.0:
        raise ConfigError(f"{name}={value!r}; allowed: a finite number > 0")
    return float(value)


def _in_range(name: str, value: object, low: float, high: float) -> float:
    if not _is_number(value) or not low <= float(value) <= high:
        raise ConfigError(f"{name}={value!r}; allowed: {low} <= value <= {high}")
    return float(value)


def _count(name: str, value: object, low: int) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) or (
        value < low
    ):
        raise ConfigError(f"{name}={value!r}; allowed: an integer >= {low}")
    return int(value)


def _grid(name: str, values: ArrayLike) -> NDArray[np.float64]:
    arr = np.array(values, dtype=np.float64)
    if arr.ndim != 1 or arr.size < 2:
        raise ConfigError(f"{name} has shape {arr.shape}; allowed: a 1-D array of >= 2 values")
    if not np.all(np.isfinite(arr)):
        raise ConfigError(f"{name} holds non-finite values; allowed: finite values")
    if not np.all(np.diff(arr) > 0.0):
        raise ConfigError(f"{name} is not strictly increasing; allowed: strictly increasing")
    return arr


def _covers(name: str, grid: NDArray[np.float64], geometry: GearGeometry) -> None:
    slack = 1e-9 * geometry.base_pitch
    if grid[0] > geometry.s_A + slack or grid[-1] < geometry.s_E - slack:
        raise ConfigError(
            f"{name} spans [{grid[0]:.6g}, {grid[-1]:.6g}] m; allowed: a range covering the "
            f"path of contact [s_A, s_E] = [{geometry.s_A:.6g}, {geometry.s_E:.6g}] m"
        )


# --------------------------------------------------------------------------------------
# tables
# --------------------------------------------------------------------------------------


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
        carry the static load, which :func:`quasi_static_mesh` checks).

    Raises
    ------
    ConfigError
        If a grid is not 1-D, finite and strictly increasing, the deflection grid does not
        start at 0, or the force array has the wrong shape, is non-finite, is not 0 at zero
        deflection or decreases with deflection.

    Notes
    -----
    Sheet Section 5.3. Between nodes the force is interpolated bilinearly; above the last
    deflection it is extrapolated linearly with the last interval's slope (the run counts
    such instants, :attr:`DynamicResult.beyond_table_steps`); positions outside the grid
    are clamped. Arrays are copied (the table owns them).
    """

    position: NDArray[np.float64]
    deflection: NDArray[np.float64]
    force: NDArray[np.float64]

    def __post_init__(self) -> None:
        pos = _grid("PairForceTable.position", self.position)
        dfl = _grid("PairForceTable.deflection", self.deflection)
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
        stiffness (sheet Section 5.2: report the tangent stiffness the dynamics feels).
        """
        edge = 2 if self.deflection.size >= 3 else 1
        return np.gradient(self.force, self.deflection, axis=1, edge_order=edge)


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
    Sheet Section 5.4. Looked up bilinearly; forces outside [force[0], force[-1]] are
    clamped to the ends. The stiffness must be > 0: in the one-step-lagged scheme a pair
    with zero stiffness would never take load again. A pair entering contact (lagged force
    0) therefore starts at the stiffness of the smallest tabulated force.
    """

    position: NDArray[np.float64]
    force: NDArray[np.float64]
    secant_stiffness: NDArray[np.float64]

    def __post_init__(self) -> None:
        pos = _grid("StiffnessForceTable.position", self.position)
        force = _grid("StiffnessForceTable.force", self.force)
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
    d_max = _positive("max_deflection", max_deflection)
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
    f = _grid("force", force)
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


def _interp_columns(
    grid: NDArray[np.float64], rows: NDArray[np.float64], x: NDArray[np.float64], clamp: bool
) -> NDArray[np.float64]:
    """Piecewise-linear value of each row at x (same leading shape), extrapolated above."""
    idx = np.clip(np.searchsorted(grid, x, side="right") - 1, 0, grid.size - 2)
    b = np.maximum((x - grid[idx]) / (grid[idx + 1] - grid[idx]), 0.0)
    if clamp:
        b = np.minimum(b, 1.0)
    lo = np.take_along_axis(rows, idx[..., None], axis=-1)[..., 0]
    hi = np.take_along_axis(rows, idx[..., None] + 1, axis=-1)[..., 0]
    return lo + b * (hi - lo)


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


# --------------------------------------------------------------------------------------
# system
# --------------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class GearSystem:
    """Gear pair, masses, bearings, damping, load and mesh law of the 6-DOF model.

    Parameters
    ----------
    geometry : GearGeometry
        Pair geometry (:func:`roughgear.gear.geometry.gear_geometry`).
    pair_force : PairForceTable
        Force of one tooth pair against (mesh position, pair deflection).
    torque_driving : float
        Input torque T_p [N m], > 0 (loads the drive flanks).
    mass_driving, inertia_driving, mass_driven, inertia_driven : float, optional
        m_p [kg], I_p [kg m^2], m_g [kg], I_g [kg m^2]; default Table 1 (3.1791, 9.47e-3,
        2.9387, 8.29e-3).
    bearing_stiffness : float or sequence of 4 floats, optional
        Radial bearing stiffness [N/m]: one value for x and y of both gears, or
        (k_px, k_py, k_gx, k_gy). Default 1.9e8 (sheet Section 4.3).
    bearing_damping_ratio : float, optional
        zeta_b in [0, 1]; c = 2 zeta_b sqrt(k m) per translational DOF. Default 0.05.
    mesh_damping_ratio : float, optional
        zeta_m in [0, 1]; c_m = 2 zeta_m sqrt(k_mean m_e). Default 0.05.
    stiffness_force : StiffnessForceTable or None, optional
        Secant stiffness against force, needed only for ``coupling="update"``.

    Raises
    ------
    ConfigError
        If a value is out of range or a table does not cover the path of contact.

    Notes
    -----
    The driven-gear load torque balances the input exactly, T_g = T_p R_bg / R_bp (sheet
    Section 4.2), so the rigid-body rotation is not driven.
    """

    geometry: GearGeometry
    pair_force: PairForceTable
    torque_driving: float
    mass_driving: float = TABLE1_MASS_DRIVING
    inertia_driving: float = TABLE1_INERTIA_DRIVING
    mass_driven: float = TABLE1_MASS_DRIVEN
    inertia_driven: float = TABLE1_INERTIA_DRIVEN
    bearing_stiffness: float | tuple[float, float, float, float] = DEFAULT_BEARING_STIFFNESS
    bearing_damping_ratio: float = 0.05
    mesh_damping_ratio: float = 0.05
    stiffness_force: StiffnessForceTable | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.geometry, GearGeometry):
            raise ConfigError(
                f"GearSystem.geometry is a {type(self.geometry).__name__}; allowed: GearGeometry"
            )
        if not isinstance(self.pair_force, PairForceTable):
            raise ConfigError(
                f"GearSystem.pair_force is a {type(self.pair_force).__name__}; allowed: "
                "PairForceTable"
            )
        _covers("GearSystem.pair_force.position", self.pair_force.position, self.geometry)
        if self.stiffness_force is not None:
            if not isinstance(self.stiffness_force, StiffnessForceTable):
                raise ConfigError(
                    f"GearSystem.stiffness_force is a {type(self.stiffness_force).__name__}; "
                    "allowed: StiffnessForceTable or None"
                )
            _covers(
                "GearSystem.stiffness_force.position", self.stiffness_force.position, self.geometry
            )
        _positive("GearSystem.torque_driving", self.torque_driving)
        for name in ("mass_driving", "inertia_driving", "mass_driven", "inertia_driven"):
            _positive(f"GearSystem.{name}", getattr(self, name))
        kb = self.bearing_stiffness
        if isinstance(kb, (Sequence, np.ndarray)):
            if len(kb) != 4:
                raise ConfigError(
                    f"GearSystem.bearing_stiffness={kb!r}; allowed: one value or 4 values "
                    "(k_px, k_py, k_gx, k_gy)"
                )
            for i, value in enumerate(kb):
                _positive(f"GearSystem.bearing_stiffness[{i}]", value)
            object.__setattr__(self, "bearing_stiffness", tuple(float(v) for v in kb))
        else:
            _positive("GearSystem.bearing_stiffness", kb)
        _in_range("GearSystem.bearing_damping_ratio", self.bearing_damping_ratio, 0.0, 1.0)
        _in_range("GearSystem.mesh_damping_ratio", self.mesh_damping_ratio, 0.0, 1.0)

    @property
    def bearing_stiffness_dof(self) -> tuple[float, float, float, float]:
        """(k_px, k_py, k_gx, k_gy) [N/m]."""
        kb = self.bearing_stiffness
        if isinstance(kb, tuple):
            return kb
        return (float(kb),) * 4

    @property
    def torque_driven(self) -> float:
        """Load torque of the driven gear T_g = T_p R_bg / R_bp [N m]."""
        g = self.geometry
        return self.torque_driving * g.driven.base_radius / g.driving.base_radius

    @property
    def static_mesh_force(self) -> float:
        """Static mesh force F_0 = T_p / R_bp [N]."""
        return self.torque_driving / self.geometry.driving.base_radius

    @property
    def equivalent_mass(self) -> float:
        """m_e = I_p I_g / (I_p R_bg^2 + I_g R_bp^2) [kg] (sheet Section 4.3)."""
        rp, rg = self.geometry.driving.base_radius, self.geometry.driven.base_radius
        ip, ig = self.inertia_driving, self.inertia_driven
        return ip * ig / (ip * rg**2 + ig * rp**2)

    @property
    def mass_vector(self) -> NDArray[np.float64]:
        """diag(M) = (m_p, m_p, I_p, m_g, m_g, I_g)."""
        mp, ip, mg, ig = self.mass_driving, self.inertia_driving, self.mass_driven, self.inertia_driven
        return np.array([mp, mp, ip, mg, mg, ig])

    @property
    def coupling_vector(self) -> NDArray[np.float64]:
        """b = (cos a_w, sin a_w, -R_bp, -cos a_w, -sin a_w, -R_bg) (gradient of Eq. 16)."""
        g = self.geometry
        c, s = math.cos(g.operating_pressure_angle), math.sin(g.operating_pressure_angle)
        return np.array([c, s, -g.driving.base_radius, -c, -s, -g.driven.base_radius])

    @property
    def load_vector(self) -> NDArray[np.float64]:
        """T = (0, 0, -T_p, 0, 0, -T_g) [N m]."""
        return np.array([0.0, 0.0, -self.torque_driving, 0.0, 0.0, -self.torque_driven])

    @property
    def bearing_stiffness_vector(self) -> NDArray[np.float64]:
        """diag(K_b) = (k_px, k_py, 0, k_gx, k_gy, 0) [N/m]."""
        kpx, kpy, kgx, kgy = self.bearing_stiffness_dof
        return np.array([kpx, kpy, 0.0, kgx, kgy, 0.0])

    @property
    def bearing_damping_vector(self) -> NDArray[np.float64]:
        """diag(C_b), c_i = 2 zeta_b sqrt(k_i m_i), 0 for the rotations [N s/m]."""
        return 2.0 * self.bearing_damping_ratio * np.sqrt(
            self.bearing_stiffness_vector * self.mass_vector
        )

    @property
    def rigid_body_mode(self) -> NDArray[np.float64]:
        """Rigid-body rotation v = (0, 0, R_bg, 0, 0, -R_bp): b . v = 0, T . v = 0."""
        g = self.geometry
        return np.array([0.0, 0.0, g.driven.base_radius, 0.0, 0.0, -g.driving.base_radius])


# --------------------------------------------------------------------------------------
# statics and linearisation
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class QuasiStaticMesh:
    """Static load sharing at given mesh positions (sheet Sections 2.7 and 5.5).

    Attributes
    ----------
    mesh_position : numpy.ndarray, shape (n,)
        u in [0, p_b) [m]; candidate pair j sits at s_A + u + j p_b.
    transmission_error : numpy.ndarray, shape (n,)
        Static lambda solving sum_j F_j(s_j, lambda) = T_p / R_bp [m].
    mesh_stiffness : numpy.ndarray, shape (n,)
        Tangent sum_j dF_j/d delta at that lambda [N/m].
    mesh_stiffness_secant : numpy.ndarray, shape (n,)
        (T_p / R_bp) / lambda [N/m].
    pair_force : numpy.ndarray, shape (n, n_candidates)
        F_j [N] (0 for a pair out of contact).
    pairs_in_contact : numpy.ndarray of int, shape (n,)
    """

    mesh_position: NDArray[np.float64]
    transmission_error: NDArray[np.float64]
    mesh_stiffness: NDArray[np.float64]
    mesh_stiffness_secant: NDArray[np.float64]
    pair_force: NDArray[np.float64]
    pairs_in_contact: NDArray[np.int64]


def _exit_position(geometry: GearGeometry) -> float:
    """u at which the leading pair leaves at E: (eps - floor(eps)) p_b (0 if eps is integral)."""
    u = geometry.path_length - (candidate_pairs(geometry) - 1) * geometry.base_pitch
    return 0.0 if u < 1e-9 * geometry.base_pitch else u


def quasi_static_mesh(
    system: GearSystem, mesh_position: ArrayLike, mesh_force: float | None = None
) -> QuasiStaticMesh:
    """Solve the static load sharing between the pairs in contact.

    Parameters
    ----------
    system : GearSystem
        The system (its pair force table, geometry and torque).
    mesh_position : array_like
        u, driving roll r_bp theta_p modulo p_b since a pair entered at A [m]; wrapped
        into [0, p_b).
    mesh_force : float or None, optional
        Total mesh force to carry [N]; default T_p / R_bp.

    Returns
    -------
    QuasiStaticMesh
        Deflection, tangent and secant mesh stiffness, pair forces.

    Raises
    ------
    ConfigError
        If the table cannot carry the force within its last deflection at some position.

    Notes
    -----
    Sheet Section 2.7: all pairs share lambda (no profile errors). At a fixed position the
    bilinear table is piecewise linear in deflection on the table's own nodes, so the sum
    over pairs is too and the solution is exact (no iteration). Pair j is in contact for
    s_A <= s_j < s_E, as in the integrator.
    """
    g = system.geometry
    f_total = system.static_mesh_force if mesh_force is None else _positive("mesh_force", mesh_force)
    u = np.mod(np.atleast_1d(np.asarray(mesh_position, dtype=np.float64)), g.base_pitch)
    s, in_contact = pair_positions(g, u)
    table = system.pair_force
    cols = interp_rows(table.position, table.force, s) * in_contact[..., None]
    total = cols.sum(axis=1)
    if np.any(total[:, -1] < f_total):
        worst = int(np.argmin(total[:, -1]))
        raise ConfigError(
            f"PairForceTable.deflection ends at {table.deflection[-1]:.6g} m, where the pairs in "
            f"contact carry {total[worst, -1]:.6g} N < the static mesh force {f_total:.6g} N "
            f"(mesh position u = {u[worst]:.6g} m); allowed: a table reaching a larger deflection"
        )
    idx = np.clip((total < f_total).sum(axis=1) - 1, 0, table.deflection.size - 2)
    rows = np.arange(u.size)
    lo, hi = total[rows, idx], total[rows, idx + 1]
    d0, d1 = table.deflection[idx], table.deflection[idx + 1]
    # hi > lo wherever f_total lies in (lo, hi]; the guard only avoids 0/0 on flat cells
    lam = d0 + (f_total - lo) / np.where(hi > lo, hi - lo, 1.0) * (d1 - d0)
    tangent_cols = interp_rows(table.position, table.tangent_stiffness(), s)
    k_pairs = _interp_columns(table.deflection, tangent_cols, np.broadcast_to(lam[:, None], s.shape),
                              clamp=True)
    f_pairs = _interp_columns(table.deflection, cols, np.broadcast_to(lam[:, None], s.shape),
                              clamp=False)
    k = np.sum(k_pairs * in_contact, axis=1)
    return QuasiStaticMesh(
        mesh_position=u,
        transmission_error=lam,
        mesh_stiffness=k,
        mesh_stiffness_secant=f_total / lam,
        pair_force=f_pairs * in_contact,
        pairs_in_contact=in_contact.sum(axis=1).astype(np.int64),
    )


def mean_mesh_stiffness(system: GearSystem) -> float:
    """Period mean of the quasi-static tangent mesh stiffness at T_p / R_bp [N/m].

    Parameters
    ----------
    system : GearSystem
        The system.

    Returns
    -------
    float
        Midpoint rule over 512 mesh positions of one base pitch.
    """
    p_b = system.geometry.base_pitch
    u = (np.arange(_MEAN_SAMPLES) + 0.5) * p_b / _MEAN_SAMPLES
    return float(np.mean(quasi_static_mesh(system, u).mesh_stiffness))


@dataclass(frozen=True)
class StaticEquilibrium:
    """Static equilibrium of the 6-DOF model at one mesh position.

    Attributes
    ----------
    displacement : numpy.ndarray, shape (6,)
        X [m, m, rad, m, m, rad], rigid-body rotation component zero.
    transmission_error : float
        lambda = b . X [m].
    pair_force : numpy.ndarray, shape (n_candidates,)
        Pair forces [N].
    mesh_stiffness : float
        Tangent mesh stiffness there [N/m].
    """

    displacement: NDArray[np.float64]
    transmission_error: float
    pair_force: NDArray[np.float64]
    mesh_stiffness: float

    @property
    def state(self) -> NDArray[np.float64]:
        """(X, Xd) with Xd = 0, shape (12,)."""
        return np.concatenate([self.displacement, np.zeros(6)])


def static_equilibrium(system: GearSystem, mesh_position: float = 0.0) -> StaticEquilibrium:
    """Static equilibrium K_b X + b F = T with the table's load sharing.

    Parameters
    ----------
    system : GearSystem
        The system.
    mesh_position : float, optional
        u [m]; default 0, a pair just entering at A (the instant :func:`simulate` starts).

    Returns
    -------
    StaticEquilibrium
        Displacements, lambda, pair forces.

    Notes
    -----
    Sheet Section 4.2: F = T_p / R_bp, x_p = -F cos a_w / k_px, y_p = -F sin a_w / k_py,
    x_g = +F cos a_w / k_gx, y_g = +F sin a_w / k_gy; lambda from the load sharing
    (:func:`quasi_static_mesh`). The rotations carry the rest of lambda,
    q = lambda - (x_p - x_g) cos a_w - (y_p - y_g) sin a_w = -R_bp theta_p - R_bg theta_g,
    split with zero rigid-body component (v^T M theta = 0): theta_p = -q m_e R_bp / I_p,
    theta_g = -q m_e R_bg / I_g.
    """
    qs = quasi_static_mesh(system, [float(mesh_position)])
    f0 = system.static_mesh_force
    b = system.coupling_vector
    kb = system.bearing_stiffness_vector
    x = np.zeros(6)
    for i in (0, 1, 3, 4):
        x[i] = -f0 * b[i] / kb[i]
    lam = float(qs.transmission_error[0])
    q = lam - float(b[[0, 1, 3, 4]] @ x[[0, 1, 3, 4]])
    me = system.equivalent_mass
    g = system.geometry
    x[2] = -q * me * g.driving.base_radius / system.inertia_driving
    x[5] = -q * me * g.driven.base_radius / system.inertia_driven
    return StaticEquilibrium(
        displacement=x,
        transmission_error=lam,
        pair_force=qs.pair_force[0].copy(),
        mesh_stiffness=float(qs.mesh_stiffness[0]),
    )


def linearised_matrices(
    system: GearSystem, mesh_stiffness: float, mesh_damping: float | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Mass, damping and stiffness matrices of the model linearised at a mesh stiffness.

    Parameters
    ----------
    system : GearSystem
        The system.
    mesh_stiffness : float
        k [N/m] in K_m = k b b^T.
    mesh_damping : float or None, optional
        c_m [N s/m] in C_m = c_m b b^T; default 2 zeta_m sqrt(mesh_stiffness m_e).

    Returns
    -------
    M, C, K : numpy.ndarray, shape (6, 6)
        Paper Eq. (13): M, C_b + C_m, K_b + K_m.
    """
    k = _positive("mesh_stiffness", mesh_stiffness)
    if mesh_damping is None:
        mesh_damping = 2.0 * system.mesh_damping_ratio * math.sqrt(k * system.equivalent_mass)
    b = system.coupling_vector
    bb = np.outer(b, b)
    mass = np.diag(system.mass_vector)
    damping = np.diag(system.bearing_damping_vector) + mesh_damping * bb
    stiffness = np.diag(system.bearing_stiffness_vector) + k * bb
    return mass, damping, stiffness


def natural_frequencies(system: GearSystem, mesh_stiffness: float | None = None) -> NDArray[np.float64]:
    """Undamped natural frequencies of the linearised model [Hz], ascending.

    Parameters
    ----------
    system : GearSystem
        The system.
    mesh_stiffness : float or None, optional
        k [N/m]; default the period mean of the quasi-static tangent stiffness.

    Returns
    -------
    numpy.ndarray, shape (6,)
        sqrt(eig(K, M)) / (2 pi); the first is the rigid-body rotation (0 up to rounding).
    """
    k = mean_mesh_stiffness(system) if mesh_stiffness is None else mesh_stiffness
    mass, _, stiffness = linearised_matrices(system, k)
    eig = scipy.linalg.eigh(stiffness, mass, eigvals_only=True)
    return np.sqrt(np.clip(eig, 0.0, None)) / (2.0 * math.pi)


def total_energy(system: GearSystem, state: ArrayLike, mesh_position: float) -> float:
    """Kinetic + bearing + mesh potential + load potential energy of a state [J].

    Parameters
    ----------
    system : GearSystem
        The system.
    state : array_like, shape (12,)
        (X, Xd).
    mesh_position : float
        u in [0, p_b) [m].

    Returns
    -------
    float
        1/2 Xd^T M Xd + 1/2 X^T K_b X + sum_j U(s_j, lambda) - T^T X, with U the integral of
        the table force (:func:`mesh_potential_energy`). Conserved without damping when the
        table does not depend on position in a way that does work (see the tests).
    """
    y = np.asarray(state, dtype=np.float64)
    x, xd = y[:6], y[6:]
    g = system.geometry
    lam = float(system.coupling_vector @ x)
    s, in_contact = pair_positions(g, float(mesh_position))
    s = s[in_contact]
    mesh = float(np.sum(mesh_potential_energy(system.pair_force, s, lam)))
    kinetic = 0.5 * float(xd @ (system.mass_vector * xd))
    bearing = 0.5 * float(x @ (system.bearing_stiffness_vector * x))
    return kinetic + bearing + mesh - float(system.load_vector @ x)


# --------------------------------------------------------------------------------------
# simulation
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StepRule:
    """Fixed RK4 step: dt = min(T_m / steps_per_mesh_period, stability_factor / f_max).

    Parameters
    ----------
    steps_per_mesh_period : int, optional
        Least number of steps per mesh period, >= 10. Default 100.
    stability_factor : float, optional
        dt f_max, in (0, 0.4]. Default 0.05 (sheet Section 4.7), i.e. omega_max dt = 0.31,
        well inside RK4's stability limit 2 sqrt(2) (stability_factor 0.45).

    Raises
    ------
    ConfigError
        If a value is out of range.

    Notes
    -----
    f_max is the highest natural frequency of the model linearised at the period mean of
    the quasi-static tangent mesh stiffness. The mesh-period rule alone is unstable at low
    speed (sheet Section 4.7), the f_max rule alone would under-resolve the mesh cycle at
    high speed. Each of the two segments of a mesh period (multi-pair and one pair fewer)
    then gets ceil(segment length / dt) steps, so the step actually used is <= dt and a
    mesh period holds an integer number of steps.
    """

    steps_per_mesh_period: int = 100
    stability_factor: float = 0.05

    def __post_init__(self) -> None:
        _count("StepRule.steps_per_mesh_period", self.steps_per_mesh_period, 10)
        if not _is_number(self.stability_factor) or not 0.0 < self.stability_factor <= 0.4:
            raise ConfigError(
                f"StepRule.stability_factor={self.stability_factor!r}; allowed: 0 < value <= 0.4"
            )


@dataclass(frozen=True)
class DynamicResult:
    """Steady-state response of :func:`simulate`, sampled at the output rate.

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        Time since the start of the run [s]; the first sample is the start of the recording,
        an integer number of mesh periods in (a pair entering at A).
    acceleration : numpy.ndarray, shape (n, 6)
        Xdd from the equations of motion, columns :data:`DOF_NAMES` [m/s^2, m/s^2, rad/s^2, ...].
    displacement, velocity : numpy.ndarray, shape (n, 6)
        X and Xd (vibratory part) [m, rad], [m/s, rad/s].
    mesh_force : numpy.ndarray, shape (n,)
        Dynamic mesh force F_mesh, elastic plus damping, >= 0 [N] (paper Eq. 15).
    transmission_error : numpy.ndarray, shape (n,)
        lambda (paper Eq. 16) [m].
    mesh_stiffness : numpy.ndarray, shape (n,)
        Tangent mesh stiffness sum_j dF_j/d delta from the pair force table at lambda [N/m]
        (both couplings; 0 while contact is lost).
    mesh_stiffness_secant : numpy.ndarray, shape (n,)
        sum_j F_j / lambda, elastic pair forces over deflection [N/m]; for the update
        coupling this is the sum of the lagged secant stiffnesses actually used.
    pairs_in_contact : numpy.ndarray of int, shape (n,)
        Pairs geometrically in contact (s_A <= s_j < s_E).
    contact_lost : numpy.ndarray of bool, shape (n,)
        True where F_mesh = 0 although pairs are in geometric contact.
    contact_loss_steps : int
        Step-grid instants of the recording with F_mesh = 0.
    beyond_table_steps : int
        Step-grid instants of the run with lambda above the pair table's last deflection.
    mesh_frequency : float
        f_m [Hz].
    time_step : float
        Largest RK4 step used [s].
    steps_per_mesh_period : int
    periods_discarded : int
        Mesh periods discarded as transient.
    periods_recorded : int
    steady_state_reached : bool
        Whether the steady-state criterion of :func:`simulate` held.
    static_mesh_force : float
        T_p / R_bp [N].
    mean_mesh_stiffness : float
        Period mean of the quasi-static tangent stiffness [N/m].
    mesh_damping : float
        c_m [N s/m].
    highest_natural_frequency : float
        f_max of the step rule [Hz].
    speed_rpm : float
    coupling : str
    output_rate : float
        [Hz].
    discard_rms : numpy.ndarray, shape (periods_discarded, 2)
        Per-period RMS of xdd_p and ydd_p in the discarded transient [m/s^2].
    state_record_start, state_end : numpy.ndarray, shape (12,)
        Step-grid (X, Xd) at the start of the recording and at the end of the run (both
        at mesh position u = 0).
    """

    time: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    displacement: NDArray[np.float64]
    velocity: NDArray[np.float64]
    mesh_force: NDArray[np.float64]
    transmission_error: NDArray[np.float64]
    mesh_stiffness: NDArray[np.float64]
    mesh_stiffness_secant: NDArray[np.float64]
    pairs_in_contact: NDArray[np.int64]
    contact_lost: NDArray[np.bool_]
    contact_loss_steps: int
    beyond_table_steps: int
    mesh_frequency: float
    time_step: float
    steps_per_mesh_period: int
    periods_discarded: int
    periods_recorded: int
    steady_state_reached: bool
    static_mesh_force: float
    mean_mesh_stiffness: float
    mesh_damping: float
    highest_natural_frequency: float
    speed_rpm: float
    coupling: str
    output_rate: float
    discard_rms: NDArray[np.float64] = field(repr=False)
    state_record_start: NDArray[np.float64] = field(repr=False)
    state_end: NDArray[np.float64] = field(repr=False)

    def dof(self, name: str) -> NDArray[np.float64]:
        """Acceleration column of one degree of freedom, by name from :data:`DOF_NAMES`."""
        if name not in DOF_NAMES:
            raise ConfigError(f"dof={name!r}; allowed: one of {', '.join(DOF_NAMES)}")
        return self.acceleration[:, DOF_NAMES.index(name)]


def _model_arrays(system: GearSystem, mesh_damping: float) -> _integ.ModelArrays:
    g = system.geometry
    table = system.pair_force
    if system.stiffness_force is not None:
        sf = system.stiffness_force
        spos, sfor, ssec = sf.position, sf.force, sf.secant_stiffness
    else:  # dummy, never read by the table coupling
        spos, sfor, ssec = np.array([0.0, 1.0]), np.array([1.0, 2.0]), np.ones((2, 2))
    c = np.ascontiguousarray
    return _integ.ModelArrays(
        inverse_mass=1.0 / system.mass_vector,
        bearing_stiffness=system.bearing_stiffness_vector,
        bearing_damping=system.bearing_damping_vector,
        coupling=system.coupling_vector,
        load=system.load_vector,
        mesh_damping=float(mesh_damping),
        s_A=g.s_A,
        s_E=g.s_E,
        base_pitch=g.base_pitch,
        table_position=c(table.position),
        table_deflection=c(table.deflection),
        table_force=c(table.force),
        table_tangent=c(table.tangent_stiffness()),
        secant_position=c(spos),
        secant_force=c(sfor),
        secant_stiffness=c(ssec),
    )


def _discard_bounds(value: object) -> tuple[int, int]:
    if isinstance(value, (tuple, list)) and len(value) == 2:
        lo = _count("mesh_periods_discard[0]", value[0], 0)
        hi = _count("mesh_periods_discard[1]", value[1], 0)
        if hi < lo:
            raise ConfigError(
                f"mesh_periods_discard={tuple(value)!r}; allowed: (minimum, maximum) with "
                "0 <= minimum <= maximum"
            )
        return lo, hi
    n = _count("mesh_periods_discard", value, 0)
    return n, n


def simulate(
    system: GearSystem,
    speed_rpm: float,
    *,
    coupling: Literal["table", "update"] = "table",
    mesh_periods_discard: int | tuple[int, int] = (50, 2000),
    mesh_periods_record: int = 182,
    step_rule: StepRule = StepRule(),
    output_rate: float = 50_000.0,
    steady_state_tolerance: float = 1e-3,
    initial_state: ArrayLike | None = None,
) -> DynamicResult:
    """Integrate the 6-DOF gear model to steady state and record its response.

    Parameters
    ----------
    system : GearSystem
        Gears, bearings, damping, torque and mesh law.
    speed_rpm : float
        Driving-gear speed n_p [rev/min], > 0.
    coupling : {"table", "update"}, optional
        "table" (default): pair force from the :class:`PairForceTable` at the current
        deflection (sheet Section 5.3). "update": one-step-lagged secant stiffness from the
        :class:`StiffnessForceTable` at the previous step's pair force (sheet Section 5.4).
    mesh_periods_discard : int or (int, int), optional
        (minimum, maximum) mesh periods discarded as transient; an int n means exactly n.
        Default (50, 2000).
    mesh_periods_record : int, optional
        Mesh periods recorded, >= 1. Default 182 = 2 x 91, which holds an integer number of
        50 kHz samples at every Table 3 speed (f_m = 583.3, 758.3, 933.3, 1166.7 Hz), so the
        spectrum of the record has no leakage at k f_m.
    step_rule : StepRule, optional
        RK4 step rule.
    output_rate : float, optional
        Output sampling rate [Hz]; default 50 kHz, the experiment's (paper Sec. 3.2).
    steady_state_tolerance : float, optional
        Relative tolerance of the steady-state criterion, in (0, 0.1]. Default 1e-3.
    initial_state : array_like or None, optional
        (X, Xd), shape (12,), at t = 0 (a pair entering at A); default the static
        equilibrium there.

    Returns
    -------
    DynamicResult
        Time histories at ``output_rate`` over the recorded periods and run diagnostics.

    Raises
    ------
    ConfigError
        If an argument is out of range, ``coupling="update"`` lacks a StiffnessForceTable,
        the pair force table cannot carry the static mesh force, or the run would exceed
        the memory guard (2e7 output samples).
    NumericalError
        If the state becomes non-finite (names the mesh period and step).

    Notes
    -----
    Modelling choices (sheet Sections 1.4, 4 and 5; paper Eqs. 13-16):

    1. Coordinates, signs: X = (x_p, y_p, theta_p, x_g, y_g, theta_g); lambda = b . X,
       b = (cos a_w, sin a_w, -R_bp, -cos a_w, -sin a_w, -R_bg) with a_w the *operating*
       pressure angle; M Xdd + C_b Xd + K_b X + b F_mesh = T, T = (0, 0, -T_p, 0, 0, -T_g),
       T_g = T_p R_bg / R_bp. Static F = T_p / R_bp and lambda > 0.
    2. Mesh kinematics: nominal rotation; u = (r_bp Omega t) mod p_b, pair j at
       s_j = s_A + u + j p_b, in contact for s_A <= s_j < s_E; the run starts (t = 0) as a
       pair enters at A. All pairs share lambda (no profile errors, no backlash:
       drive flank only, sheet Section 4.5).
    3. Pair force: bilinear interpolation of the PairForceTable at (s_j, lambda), linear
       extrapolation above its last deflection (counted). Mesh force
       F_mesh = max(sum_j F_j + c_m lambdad, 0) while lambda > 0, else 0: contact loss gives
       zero force and the damper never pulls.
    4. Mesh stiffness output: tangent, sum_j of the bilinearly interpolated nodal
       dF/d delta of the same table (:meth:`PairForceTable.tangent_stiffness`).
    5. Damping: c_m = 2 zeta_m sqrt(k_mean m_e), constant, with k_mean the period mean of
       the quasi-static tangent stiffness at T_p / R_bp and m_e = I_p I_g / (I_p R_bg^2 +
       I_g R_bp^2); bearing c_i = 2 zeta_b sqrt(k_i m_i); no rotational damping to ground.
    6. Rigid-body rotation: both angles are integrated. K_b, C_b have no rotational
       entries, b . v = 0 and T . v = 0 for v = (0, 0, R_bg, 0, 0, -R_bp), so the momentum
       v^T M Xd is constant (zero from the static start) in the exact and in the RK4
       solution (RK4 preserves linear invariants); the static start has zero rigid
       component. The output accelerations are unaffected by the mode.
    7. Initial state: static equilibrium at u = 0 from the table's load sharing
       (:func:`static_equilibrium`), zero vibratory velocity.
    8. Integrator: fixed-step classical RK4, compiled with numba. Each mesh period is split
       at the exit instant of the leading pair; each segment has its own uniform step
       <= min(T_m / steps_per_mesh_period, stability_factor / f_max), so pair entry and exit
       fall on the grid and no step crosses a jump of the mesh force.
    9. Transient and steady state: the per-period RMS of xdd_p and of ydd_p (step grid,
       each step weighted by its length) is compared between consecutive periods; steady
       state is reached when both change by <= tolerance x previous RMS (+ 1e-12 m/s^2)
       in two consecutive comparisons. Discarding stops at the first period >= minimum
       where that holds, or at the maximum (then ``steady_state_reached`` is False and a
       warning is logged).
    10. Output: at t0 + i / output_rate over the recorded periods the state is
        interpolated by cubic Hermite from the step-grid states and state derivatives
        (fourth-order, like RK4), and the equations of motion are evaluated there: the
        accelerations, mesh force and stiffness come from the model at that instant, never
        from differencing, and a pair entry or exit between two samples appears at the
        right instant instead of being smeared over a step.
    11. Update coupling (sheet Section 5.4, one-step-lagged variant): in each step pair j
        uses k_j = k_sec(s_j, F_j^n) from the StiffnessForceTable, s_j at each RK stage and
        F_j^n its elastic force at the end of the previous step; F_mesh = sum_j k_j lambda +
        c_m lambdad (clipped at 0 as above); after the step F_j^{n+1} = k_j max(lambda, 0).
        A pair entering contact has F = 0 and starts at the smallest tabulated force.
        Labels move on at each period (pair j becomes j + 1, sheet Section 1.4). Only
        first-order consistent in time; meant as a comparison with the table scheme.
    """
    if not isinstance(system, GearSystem):
        raise ConfigError(f"system is a {type(system).__name__}; allowed: GearSystem")
    speed = _positive("speed_rpm", speed_rpm)
    if coupling not in ("table", "update"):
        raise ConfigError(f"coupling={coupling!r}; allowed: 'table' or 'update'")
    if coupling == "update" and system.stiffness_force is None:
        raise ConfigError(
            "coupling='update' needs GearSystem.stiffness_force; allowed: a StiffnessForceTable"
        )
    min_discard, max_discard = _discard_bounds(mesh_periods_discard)
    n_record = _count("mesh_periods_record", mesh_periods_record, 1)
    if not isinstance(step_rule, StepRule):
        raise ConfigError(f"step_rule is a {type(step_rule).__name__}; allowed: StepRule")
    rate = _positive("output_rate", output_rate)
    if not _is_number(steady_state_tolerance) or not 0.0 < steady_state_tolerance <= 0.1:
        raise ConfigError(
            f"steady_state_tolerance={steady_state_tolerance!r}; allowed: 0 < value <= 0.1"
        )
    g = system.geometry
    f_m = float(mesh_frequency(g.pair.teeth_driving, speed))
    t_m = 1.0 / f_m
    n_exact = n_record * rate / f_m
    n_out = math.ceil(n_exact - 1e-9)
    if n_out > _MAX_OUTPUT_SAMPLES:
        raise ConfigError(
            f"mesh_periods_record={n_record} at {speed:g} rpm and output_rate={rate:g} Hz gives "
            f"{n_out} samples; allowed: at most {_MAX_OUTPUT_SAMPLES} (fewer periods or a lower "
            "rate)"
        )

    k_mean = mean_mesh_stiffness(system)  # raises if the table cannot carry the load
    mesh_damping = 2.0 * system.mesh_damping_ratio * math.sqrt(k_mean * system.equivalent_mass)
    f_max = float(natural_frequencies(system, k_mean)[-1])
    dt_target = min(t_m / step_rule.steps_per_mesh_period, step_rule.stability_factor / f_max)
    mesh_speed = g.base_pitch * f_m
    t_exit = _exit_position(g) / mesh_speed
    n1 = max(1, math.ceil(t_exit / dt_target - 1e-9)) if t_exit > 0.0 else 0
    n2 = max(1, math.ceil((t_m - t_exit) / dt_target - 1e-9))
    if (n1 + n2) * (max_discard + n_record) > _MAX_STEPS:
        raise ConfigError(
            f"speed_rpm={speed:g} needs {n1 + n2} steps per mesh period x "
            f"{max_discard + n_record} periods; allowed: at most {_MAX_STEPS} steps (fewer "
            "periods or a higher speed)"
        )
    grid = _integ.StepGrid(
        mesh_period=t_m, exit_time=t_exit, candidates=candidate_pairs(g), steps_first=n1,
        steps_second=n2, mesh_speed=mesh_speed,
    )
    static = static_equilibrium(system, 0.0)
    if initial_state is None:
        y0 = static.state
    else:
        y0 = np.array(initial_state, dtype=np.float64)
        if y0.shape != (12,) or not np.all(np.isfinite(y0)):
            raise ConfigError(
                f"initial_state has shape {y0.shape}; allowed: 12 finite values (X, Xd)"
            )
    model = _model_arrays(system, mesh_damping)
    status, failed, raw = _integ.integrate(
        model, grid, y0, static.pair_force,
        coupling=_integ.COUPLING_TABLE if coupling == "table" else _integ.COUPLING_UPDATE,
        min_discard=min_discard, max_discard=max_discard, record_periods=n_record,
        output_rate=rate, n_output=n_out, tolerance=float(steady_state_tolerance),
    )
    if status != 0:
        raise NumericalError(
            f"simulate: the state became non-finite in mesh period {failed} (speed {speed:g} rpm, "
            f"step {grid.time_step:.3e} s, f_max {f_max:.4g} Hz, coupling {coupling!r})"
        )
    outputs = (raw.acceleration, raw.mesh_force, raw.transmission_error, raw.mesh_stiffness)
    if not all(np.all(np.isfinite(a)) for a in outputs):
        raise NumericalError(f"simulate: non-finite output at {speed:g} rpm (coupling {coupling!r})")
    if max_discard > 0 and not raw.steady_state_reached:
        logger.warning(
            "simulate: steady-state criterion (%.1e) not met after %d discarded mesh periods at "
            "%g rpm", steady_state_tolerance, raw.periods_discarded, speed,
        )
    if raw.contact_loss_steps:
        logger.warning(
            "simulate: contact lost at %d recorded steps at %g rpm", raw.contact_loss_steps, speed
        )
    if raw.beyond_table_steps:
        logger.warning(
            "simulate: deflection beyond the pair force table at %d steps (linear extrapolation)",
            raw.beyond_table_steps,
        )
    t0 = raw.periods_discarded * t_m
    return DynamicResult(
        time=t0 + np.arange(n_out) / rate,
        acceleration=raw.acceleration,
        displacement=raw.displacement,
        velocity=raw.velocity,
        mesh_force=raw.mesh_force,
        transmission_error=raw.transmission_error,
        mesh_stiffness=raw.mesh_stiffness,
        mesh_stiffness_secant=raw.mesh_stiffness_secant,
        pairs_in_contact=raw.pairs_in_contact,
        contact_lost=raw.contact_lost,
        contact_loss_steps=raw.contact_loss_steps,
        beyond_table_steps=raw.beyond_table_steps,
        mesh_frequency=f_m,
        time_step=grid.time_step,
        steps_per_mesh_period=grid.steps_per_period,
        periods_discarded=raw.periods_discarded,
        periods_recorded=n_record,
        steady_state_reached=raw.steady_state_reached,
        static_mesh_force=system.static_mesh_force,
        mean_mesh_stiffness=k_mean,
        mesh_damping=mesh_damping,
        highest_natural_frequency=f_max,
        speed_rpm=speed,
        coupling=coupling,
        output_rate=rate,
        discard_rms=raw.discard_rms,
        state_record_start=raw.state_record_start,
        state_end=raw.state_end,
    )
