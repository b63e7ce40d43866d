"""Compiled fixed-step RK4 integration of the 6-DOF spur-gear model, and a plain reference.

This module works on arrays only; :mod:`roughgear.dynamics.simulation` builds them from a
:class:`~roughgear.dynamics.system.GearSystem` and calls :func:`integrate`.

State ``y = (X, Xd)`` with ``X = (x_p, y_p, theta_p, x_g, y_g, theta_g)`` (paper Eq. 14).
Equations of motion in force form (reference sheet Section 4.2, paper Eqs. 13, 15, 16)::

    M Xdd = T - C_b Xd - K_b X - b F_mesh
    lambda = b . X,   b = (cos a_w, sin a_w, -R_bp, -cos a_w, -sin a_w, -R_bg)
    F_mesh = max(sum_j F_j(s_j, lambda) + c_m lambdad, 0)  if lambda > 0,  else 0

with ``M``, ``K_b``, ``C_b`` diagonal (zero rotational bearing stiffness and damping). The
last line, paper Eq. 15 with contact loss, is :func:`dynamic_mesh_force`, shared by the
compiled kernel and the plain reference.

Time grid (reference sheet Sections 1.4 and 4.7). Each mesh period is split at the instant a
pair leaves at the driving tip (mesh position u_exit = (eps_alpha - floor(eps_alpha)) p_b)
into a multi-pair segment [0, t_exit) and a segment [t_exit, T_m) with one pair fewer; each
segment gets its own uniform step, so every switching instant (entry at A at u = 0, exit at
E) is a grid point and RK4 never steps across a jump of the mesh force. Within a segment
the right-hand side is continuous. Mesh positions follow the nominal kinematic rotation,
u = v tau with v = r_bp Omega = p_b f_m and tau the time since the period began; at a
switching instant the new configuration holds (right-continuous, as
:func:`roughgear.gear.geometry.contact_positions`).

Output: at each output instant the state is interpolated by cubic Hermite from the states
and derivatives at both ends of its step (fourth order, like RK4), and the equations of
motion are evaluated there (:func:`_evaluate`), so accelerations never come from
differencing and a jump of the mesh force appears at its true instant.

Implementation: the compiled loop holds the state in tuples of scalars and does its table
look-ups inline; numba emits reference-count operations whenever an array is passed into a
helper inside the loop, which cost several times the arithmetic. The kernels take their
inputs and outputs as named tuples (:class:`ModelArrays`, :class:`StepGrid` and private
ones for the run plan, the table look-up and the output arrays), unpacked once at entry. A
plain-Python right-hand side of the same model, :class:`ReferenceRightHandSide`, serves as
the benchmark baseline and as an independent check.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import NDArray

__all__ = [
    "COUPLING_TABLE",
    "COUPLING_UPDATE",
    "IntegrationResult",
    "ModelArrays",
    "ReferenceRightHandSide",
    "StepGrid",
    "compiled_rhs",
    "dynamic_mesh_force",
    "integrate",
]

COUPLING_TABLE = 0
COUPLING_UPDATE = 1

# Status codes returned by the compiled kernel.
_OK = 0
_NON_FINITE = 1


class ModelArrays(NamedTuple):
    """Arrays and scalars of the model, in the form the compiled kernel takes.

    A named tuple, so that it passes into the compiled kernels as it is (fields resolve at
    compile time). Arrays are float64 and C-contiguous, scalars Python floats: each
    combination of field types compiles a kernel of its own.

    Attributes
    ----------
    inverse_mass : numpy.ndarray, shape (6,)
        1 / diag(M) [1/kg, 1/(kg m^2)].
    bearing_stiffness : numpy.ndarray, shape (6,)
        diag(K_b) [N/m]; 0 for the rotations.
    bearing_damping : numpy.ndarray, shape (6,)
        diag(C_b) [N s/m]; 0 for the rotations.
    coupling : numpy.ndarray, shape (6,)
        b, the gradient of lambda (paper Eq. 16) [-, -, m, -, -, m].
    load : numpy.ndarray, shape (6,)
        T = (0, 0, -T_p, 0, 0, -T_g) [N m].
    mesh_damping : float
        c_m [N s/m].
    s_A, s_E, base_pitch : float
        Start and end of contact and base pitch [m].
    table_position, table_deflection : numpy.ndarray
        Grids of the pair force table [m].
    table_force, table_tangent : numpy.ndarray, shape (n_position, n_deflection)
        Pair force [N] and its tangent dF/d delta [N/m] on the grid.
    secant_position, secant_force : numpy.ndarray
        Grids of the secant-stiffness table [m], [N] (a 2-node dummy when unused).
    secant_stiffness : numpy.ndarray, shape (n_position, n_force)
        Pair secant stiffness [N/m].
    separation_position : numpy.ndarray, shape (n_e,)
        Position grid of the no-load separations [m] (a 2-node dummy without deviations).
    separation : numpy.ndarray, shape (H, n_e)
        No-load separation e of the pair that entered at A at the start of mesh period c
        of a hunting period (row c) [m] (:class:`roughgear.dynamics.deviations.PairSeparation`;
        a 1 x 2 dummy of zeros without deviations, never read then).
    """

    inverse_mass: NDArray[np.float64]
    bearing_stiffness: NDArray[np.float64]
    bearing_damping: NDArray[np.float64]
    coupling: NDArray[np.float64]
    load: NDArray[np.float64]
    mesh_damping: float
    s_A: float
    s_E: float
    base_pitch: float
    table_position: NDArray[np.float64]
    table_deflection: NDArray[np.float64]
    table_force: NDArray[np.float64]
    table_tangent: NDArray[np.float64]
    secant_position: NDArray[np.float64]
    secant_force: NDArray[np.float64]
    secant_stiffness: NDArray[np.float64]
    separation_position: NDArray[np.float64]
    separation: NDArray[np.float64]


class StepGrid(NamedTuple):
    """The time grid of one mesh period (identical for every period).

    A named tuple passed into the compiled kernel as it is (times and speed as floats,
    counts as ints).

    Attributes
    ----------
    mesh_period : float
        T_m [s].
    exit_time : float
        t_exit = u_exit / v, end of the multi-pair segment [s] (0 for an integer contact ratio).
    candidates : int
        floor(eps_alpha) + 1: pairs in contact in the first segment (one fewer in the second).
    steps_first, steps_second : int
        Steps in [0, t_exit) and [t_exit, T_m).
    mesh_speed : float
        v = p_b / T_m, speed of the contact points along the line of action [m/s].
    """

    mesh_period: float
    exit_time: float
    candidates: int
    steps_first: int
    steps_second: int
    mesh_speed: float

    @property
    def steps_per_period(self) -> int:
        """Steps in one mesh period."""
        return self.steps_first + self.steps_second

    @property
    def time_step(self) -> float:
        """Largest step of the two segments [s]."""
        first = self.exit_time / self.steps_first if self.steps_first else 0.0
        return max(first, (self.mesh_period - self.exit_time) / self.steps_second)


@dataclass(frozen=True)
class IntegrationResult:
    """What :func:`integrate` returns (arrays at the output instants, then step-grid scalars).

    Attributes
    ----------
    acceleration, displacement, velocity : numpy.ndarray, shape (n_out, 6)
        Xdd from the equations of motion at the output instant, X and Xd there.
    mesh_force, transmission_error, mesh_stiffness, mesh_stiffness_secant : numpy.ndarray
        F_mesh [N], lambda [m], tangent sum_j dF_j/d delta [N/m], sum_j F_j / lambda [N/m].
    pairs_in_contact : numpy.ndarray of int
        Pairs geometrically in contact.
    contact_lost : numpy.ndarray of bool
        F_mesh = 0 at that instant (lambda <= 0, or damping would pull).
    periods_discarded : int
        Mesh periods integrated before the recording began.
    steady_state_reached : bool
        Whether the steady-state criterion held when the recording began.
    contact_loss_steps : int
        Step-grid instants of the recording with F_mesh = 0.
    beyond_table_steps : int
        Step-grid instants of the whole run with lambda above the table's last deflection.
    discard_rms : numpy.ndarray, shape (periods_discarded, 2)
        Per-period RMS of xdd_p and ydd_p during the discarded transient [m/s^2].
    state_record_start, state_end : numpy.ndarray, shape (12,)
        Step-grid state at the start of the recording and at the end of the run.
    """

    acceleration: NDArray[np.float64]
    displacement: NDArray[np.float64]
    velocity: NDArray[np.float64]
    mesh_force: NDArray[np.float64]
    transmission_error: NDArray[np.float64]
    mesh_stiffness: NDArray[np.float64]
    mesh_stiffness_secant: NDArray[np.float64]
    pairs_in_contact: NDArray[np.int64]
    contact_lost: NDArray[np.bool_]
    periods_discarded: int
    steady_state_reached: bool
    contact_loss_steps: int
    beyond_table_steps: int
    discard_rms: NDArray[np.float64]
    state_record_start: NDArray[np.float64]
    state_end: NDArray[np.float64]


def _grid_info(grid: NDArray[np.float64]) -> tuple[bool, float]:
    """Whether a strictly increasing grid is uniform (to 1e-9 of a step), and 1 / step."""
    steps = np.diff(grid)
    mean = (grid[-1] - grid[0]) / (grid.size - 1)
    uniform = bool(np.all(np.abs(steps - mean) <= 1e-9 * mean))
    return uniform, 1.0 / mean


class _TableLookup(NamedTuple):
    """How the kernel finds the cell of a coordinate on each table grid.

    A uniform grid (to 1e-9 of a step) gives the cell directly from (x - x_0) / step; any
    other grid is searched (binary search). One (uniform, 1 / mean step) pair per grid.
    """

    position_uniform: bool
    position_inverse_step: float
    deflection_uniform: bool
    deflection_inverse_step: float
    secant_position_uniform: bool
    secant_position_inverse_step: float
    secant_force_uniform: bool
    secant_force_inverse_step: float
    separation_uniform: bool
    separation_inverse_step: float


def _table_lookup(model: ModelArrays) -> _TableLookup:
    return _TableLookup(
        *_grid_info(model.table_position),
        *_grid_info(model.table_deflection),
        *_grid_info(model.secant_position),
        *_grid_info(model.secant_force),
        *_grid_info(model.separation_position),
    )


class _RunPlan(NamedTuple):
    """What to integrate and record, besides the model and the step grid."""

    update: bool  # coupling == COUPLING_UPDATE
    min_discard: int
    max_discard: int
    record_periods: int
    n_output: int
    output_interval: float  # 1 / output rate [s]
    tolerance: float  # relative tolerance of the steady-state criterion
    separations: bool  # pairs have no-load separations (ModelArrays.separation is read)
    first_period: int  # mesh period of the hunting period at t = 0 (row offset)
    steady_lag: int  # periods between the two per-period RMS values compared (1, or H)
    # > 0: the output rate is that many samples per mesh period, and sample k of a period is
    # timed (k + 1/2) T_m / n from the period's start (none falls on a pair's entry at A)
    samples_per_period: int


class _Samples(NamedTuple):
    """The state at each output instant, written by :func:`_run`, read by :func:`_evaluate`."""

    displacement: NDArray[np.float64]  # (n, 6), cubic Hermite in the step
    velocity: NDArray[np.float64]  # (n, 6)
    mesh_position: NDArray[np.float64]  # (n,), u [m]
    pairs_in_contact: NDArray[np.int64]  # (n,)
    secant_stiffness_sum: NDArray[np.float64]  # (n,), lagged sum_j k_j; < 0: table coupling
    period: NDArray[np.int64]  # (n,), mesh period since t = 0 plus first_period


class _StepRecord(NamedTuple):
    """Step-grid records of the run, written by :func:`_run`."""

    discard_rms: NDArray[np.float64]  # (max(max_discard, 1), 2)
    state_record_start: NDArray[np.float64]  # (12,)
    state_end: NDArray[np.float64]  # (12,)


class _RunStatus(NamedTuple):
    """What :func:`_run` returns."""

    status: int  # _OK or _NON_FINITE
    periods_discarded: int
    steady_state_reached: bool
    contact_loss_steps: int
    beyond_table_steps: int
    failed_period: int  # -1 on success


class _Evaluation(NamedTuple):
    """The equations of motion at the output instants, written by :func:`_evaluate`."""

    acceleration: NDArray[np.float64]  # (n, 6)
    mesh_force: NDArray[np.float64]
    transmission_error: NDArray[np.float64]
    mesh_stiffness: NDArray[np.float64]  # tangent
    mesh_stiffness_secant: NDArray[np.float64]
    contact_lost: NDArray[np.bool_]


def _blocks(n: int, widths: tuple[int, ...]) -> list[NDArray[np.float64]]:
    """Zeroed float64 arrays of shapes (n, w) (w = 1: (n,)), views of one allocation.

    Memory the process has not touched before costs a page fault per 4 KiB page at its
    first write: about 2.6 ms of a 12 ms run of 50,000 samples. glibc's malloc keeps a
    freed block for reuse when it is no larger than the largest block freed so far (its
    mmap threshold adapts, up to 32 MiB) and trims its heap only beyond twice that: nine
    separate float64 arrays of up to 2.4 MB were trimmed away after every run and faulted
    in again by the next; one block of them (9.6 MB at 50,000 samples) stays in the heap
    from the third run of a process on (the first is mapped apart, the second grows the
    heap), so a map part, a Sobol batch or a dynamics job faults almost none after its
    first two runs (measured at 2000 rpm: 1745 -> 1 minor faults and 12.0 -> 9.2 ms per
    run once settled, 500-1000 faults in each of the first two; the values written are
    the same). Where transparent huge pages are enabled, numpy advises them for a block
    over 4 MiB, which saves some faults of a block mapped afresh. The views are
    contiguous; keeping one alive keeps the block (8 % of it is internal columns).
    """
    block = np.zeros(n * sum(widths))
    out, start = [], 0
    for width in widths:
        view = block[start:start + n * width]
        out.append(view.reshape(n, width) if width > 1 else view)
        start += n * width
    return out


def _evaluation(n: int, block: list[NDArray[np.float64]] | None = None) -> _Evaluation:
    acceleration, force, error, tangent, secant = block or _blocks(n, (6, 1, 1, 1, 1))
    return _Evaluation(acceleration, force, error, tangent, secant, np.zeros(n, dtype=np.bool_))


# --------------------------------------------------------------------------------------
# compiled kernels
# --------------------------------------------------------------------------------------


# error_model "numpy": no ZeroDivisionError checks (they defeat optimisation; a non-finite
# state is caught at the end of each mesh period instead); "contract" allows fused
# multiply-adds only (no reassociation, NaN and Inf semantics kept).
_JIT = {"cache": True, "error_model": "numpy", "fastmath": {"contract"}}

# The hot loop holds the state as tuples of scalars (kept in registers) and does its table
# look-ups inline: passing arrays into inlined helpers makes numba emit reference-count
# operations at every call, which cost several times the arithmetic. Helpers that take
# arrays are used only off the hot path (non-uniform grids, output instants).


@numba.njit(inline="always", **_JIT)
def _tuple6(a):
    return (a[0], a[1], a[2], a[3], a[4], a[5])


@numba.njit(inline="always", **_JIT)
def _diagonals(model):
    """diag(M)^-1, diag(K_b), diag(C_b), b and T of :class:`ModelArrays` as 6-tuples."""
    return (_tuple6(model.inverse_mass), _tuple6(model.bearing_stiffness),
            _tuple6(model.bearing_damping), _tuple6(model.coupling), _tuple6(model.load))


@numba.njit(inline="always", **_JIT)
def _axpy(x, a, y):
    """x + a y for 6-tuples."""
    return (x[0] + a * y[0], x[1] + a * y[1], x[2] + a * y[2], x[3] + a * y[3],
            x[4] + a * y[4], x[5] + a * y[5])


@numba.njit(inline="always", **_JIT)
def _dot(b, x):
    """b . x for 6-tuples."""
    return ((b[0] * x[0] + b[1] * x[1]) + (b[2] * x[2] + b[3] * x[3])) + (b[4] * x[4]
                                                                          + b[5] * x[5])


@numba.njit(inline="always", **_JIT)
def _accelerations(x, v, f, minv, kb, cb, b, load):
    """Xdd = M^-1 (T - C_b Xd - K_b X - b F_mesh) for diagonal M, K_b, C_b (6-tuples)."""
    return ((load[0] - cb[0] * v[0] - kb[0] * x[0] - b[0] * f) * minv[0],
            (load[1] - cb[1] * v[1] - kb[1] * x[1] - b[1] * f) * minv[1],
            (load[2] - cb[2] * v[2] - kb[2] * x[2] - b[2] * f) * minv[2],
            (load[3] - cb[3] * v[3] - kb[3] * x[3] - b[3] * f) * minv[3],
            (load[4] - cb[4] * v[4] - kb[4] * x[4] - b[4] * f) * minv[4],
            (load[5] - cb[5] * v[5] - kb[5] * x[5] - b[5] * f) * minv[5])


@numba.njit(inline="always", **_JIT)
def dynamic_mesh_force(elastic_force, deflection, deflection_rate, mesh_damping):
    """Dynamic mesh force of paper Eq. 15 with contact loss: F = k lambda + c lambdad >= 0.

    Parameters
    ----------
    elastic_force : float
        Sum of the elastic pair forces of the pairs in contact [N], the k lambda of Eq. 15
        (table coupling: sum_j F_j(s_j, lambda); update coupling: sum_j k_j lambda). Read
        only when ``deflection`` > 0.
    deflection : float
        Mesh deflection lambda along the line of action (paper Eq. 16) [m].
    deflection_rate : float
        d lambda / dt [m/s].
    mesh_damping : float
        c_m [N s/m].

    Returns
    -------
    float
        F_mesh = max(elastic_force + c_m lambdad, 0) if lambda > 0, else 0 [N].

    Notes
    -----
    Contact loss (sheet Section 4.2): at lambda <= 0 the teeth are apart and carry no force,
    damping included; while they touch, the damper may unload them but never pull them
    together (a tooth pair carries no tension). A NaN state gives 0 at a NaN lambda and a
    NaN force otherwise (the clip is a comparison, which keeps a NaN; max() might not).
    Compiled inline into the kernels; :class:`ReferenceRightHandSide` calls the same source
    as plain Python (``dynamic_mesh_force.py_func``).
    """
    force = 0.0
    if deflection > 0.0:
        force = elastic_force + mesh_damping * deflection_rate
        if force < 0.0:
            force = 0.0
    return force


@numba.njit(inline="always", **_JIT)
def _hermite(p0, d0, p1, d1, h00, h10, h01, h11):
    """Cubic Hermite combination of 6-tuples (h10, h11 already multiplied by the step)."""
    return (h00 * p0[0] + h10 * d0[0] + h01 * p1[0] + h11 * d1[0],
            h00 * p0[1] + h10 * d0[1] + h01 * p1[1] + h11 * d1[1],
            h00 * p0[2] + h10 * d0[2] + h01 * p1[2] + h11 * d1[2],
            h00 * p0[3] + h10 * d0[3] + h01 * p1[3] + h11 * d1[3],
            h00 * p0[4] + h10 * d0[4] + h01 * p1[4] + h11 * d1[4],
            h00 * p0[5] + h10 * d0[5] + h01 * p1[5] + h11 * d1[5])


@numba.njit(inline="always", **_JIT)
def _uniform_cell(f, n):
    """Cell index (0 <= i <= n-2) and unclamped fraction for the scaled coordinate f."""
    if f >= n - 2:
        i = n - 2
    elif f > 0.0:
        i = int(f)
    else:
        i = 0
    return i, f - i


@numba.njit(**_JIT)
def _search(grid, x):
    """Cell index and unclamped fraction of x on a non-uniform grid (binary search)."""
    lo = 0
    hi = grid.shape[0] - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if grid[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - grid[lo]) / (grid[lo + 1] - grid[lo])


@numba.njit(inline="always", **_JIT)
def _hunt(grid, x, start):
    """:func:`_search`'s cell and fraction, found by walking from cell ``start``.

    The cell is the number of interior nodes grid[1..n-2] at or below x, the binary
    search's answer (0 for a NaN x), reached from a guess: the previous stage's cell, one
    or two nodes away when the deflection moves by a fraction of a step. The fraction is
    the same expression as :func:`_search`'s, so both give the same numbers.
    """
    last = grid.shape[0] - 2
    lo = start
    if not x == x:
        lo = 0
    else:
        while lo < last and grid[lo + 1] <= x:
            lo += 1
        while lo > 0 and grid[lo] > x:
            lo -= 1
    return lo, (x - grid[lo]) / (grid[lo + 1] - grid[lo])


@numba.njit(inline="always", **_JIT)
def _grid_cell(grid, x, uniform, inverse_step):
    """Cell index and fraction, clamped to [0, 1], of x on a grid: direct on a uniform grid,
    searched otherwise (takes an array: off the hot path only)."""
    if uniform:
        i, a = _uniform_cell((x - grid[0]) * inverse_step, grid.shape[0])
    else:
        i, a = _search(grid, x)
    return i, min(max(a, 0.0), 1.0)


@numba.njit(inline="always", **_JIT)
def _force_and_tangent(tforce, ttan, ip, ap, jd, bd, bt):
    """Bilinear pair force and tangent of the tables at cell (ip, ap) x (jd, bd) (tangent
    fraction bt, held at 1 above the table); output evaluation only (off the hot path)."""
    f0 = tforce[ip, jd] + bd * (tforce[ip, jd + 1] - tforce[ip, jd])
    f1 = tforce[ip + 1, jd] + bd * (tforce[ip + 1, jd + 1] - tforce[ip + 1, jd])
    g0 = ttan[ip, jd] + bt * (ttan[ip, jd + 1] - ttan[ip, jd])
    g1 = ttan[ip + 1, jd] + bt * (ttan[ip + 1, jd + 1] - ttan[ip + 1, jd])
    return f0 + ap * (f1 - f0), g0 + ap * (g1 - g0)


@numba.njit(**_JIT)
def _secant_sum(u, n_pairs, fprev, model, lookup):
    """Sum over the pairs in contact of k_sec(s_j(u), F_j) (update coupling; off the hot path)."""
    spos = model.secant_position
    sfor = model.secant_force
    ssec = model.secant_stiffness
    k = 0.0
    for j in range(n_pairs):
        s = model.s_A + u + j * model.base_pitch
        i, a = _grid_cell(spos, s, lookup.secant_position_uniform,
                          lookup.secant_position_inverse_step)
        jf, bf = _grid_cell(sfor, fprev[j], lookup.secant_force_uniform,
                            lookup.secant_force_inverse_step)
        v0 = ssec[i, jf] + bf * (ssec[i, jf + 1] - ssec[i, jf])
        v1 = ssec[i + 1, jf] + bf * (ssec[i + 1, jf + 1] - ssec[i + 1, jf])
        k += v0 + a * (v1 - v0)
    return k


@numba.njit(**_JIT)
def _run(y0, force_prev0, model, lookup, grid, plan, samples, record):
    """Integrate discard + record mesh periods; fill ``samples`` and ``record`` in place.

    Parameters: the initial state (12,) and lagged pair forces (candidates,), then
    :class:`ModelArrays`, :class:`_TableLookup`, :class:`StepGrid`, :class:`_RunPlan`,
    :class:`_Samples` and :class:`_StepRecord`.

    At each output instant the state is interpolated by cubic Hermite from the values and
    derivatives at both ends of its step (displacement, velocity), with the mesh position,
    the pairs in contact and, for the update coupling, the lagged secant stiffness sum;
    :func:`_evaluate` then applies the equations of motion.

    Returns a :class:`_RunStatus`.
    """
    t_m = grid.mesh_period
    t_exit = grid.exit_time
    v_mesh = grid.mesh_speed
    out_dt = plan.output_interval
    per_period = plan.samples_per_period
    period_dt = t_m / per_period if per_period > 0 else 0.0
    tol = plan.tolerance
    n_cand = grid.candidates
    n1 = grid.steps_first
    n2 = grid.steps_second
    min_discard = plan.min_discard
    max_discard = plan.max_discard
    n_record = plan.record_periods
    n_out = plan.n_output
    dt1 = t_exit / n1 if n1 > 0 else 0.0
    dt2 = (t_m - t_exit) / n2
    update = plan.update
    separations = plan.separations
    first_period = plan.first_period
    lag = plan.steady_lag

    out_x = samples.displacement
    out_v = samples.velocity
    out_u = samples.mesh_position
    out_pairs = samples.pairs_in_contact
    out_kupd = samples.secant_stiffness_sum
    out_period = samples.period
    discard_rms = record.discard_rms
    y_record = record.state_record_start
    y_end = record.state_end
    tpos = model.table_position
    tdef = model.table_deflection
    tforce = model.table_force
    spos = model.secant_position
    sfor = model.secant_force
    ssec = model.secant_stiffness
    minv, kb, cb, b, load = _diagonals(model)
    s_a = model.s_A
    p_b = model.base_pitch
    c_m = model.mesh_damping
    t_pos_uniform = lookup.position_uniform
    t_pos_inv = lookup.position_inverse_step
    t_def_uniform = lookup.deflection_uniform
    t_def_inv = lookup.deflection_inverse_step
    s_pos_uniform = lookup.secant_position_uniform
    s_pos_inv = lookup.secant_position_inverse_step
    s_for_uniform = lookup.secant_force_uniform
    s_for_inv = lookup.secant_force_inverse_step
    n_tpos = tpos.shape[0]
    n_tdef = tdef.shape[0]
    n_spos = spos.shape[0]
    n_sfor = sfor.shape[0]
    tpos0 = tpos[0]
    spos0 = spos[0]
    sfor0 = sfor[0]
    sfor_last = sfor[n_sfor - 1]
    d_max = tdef[n_tdef - 1]
    epos = model.separation_position
    etab = model.separation
    n_epos = epos.shape[0]
    epos0 = epos[0]
    n_hunt = etab.shape[0]
    e_uniform = lookup.separation_uniform
    e_inv = lookup.separation_inverse_step
    zero = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    one = np.uintp(1)  # of the unsigned table indices (see the mesh force below)

    x = _tuple6(y0[:6])
    v = _tuple6(y0[6:])
    x_new = x
    v_new = v
    a1 = zero
    a_end = zero
    fprev = force_prev0.copy()
    kpair = np.zeros(n_cand)
    cell_i = np.zeros(n_cand, dtype=np.int64)
    cell_a = np.zeros(n_cand)
    # deflection cells of the last look-up (the mesh's, and each pair's with separations):
    # the start of the next search on a non-uniform deflection grid
    mesh_cell = 0
    pair_cell = np.zeros(n_cand, dtype=np.int64)
    hunt_row = np.zeros(n_cand, dtype=np.int64)
    sep = np.zeros(n_cand)  # e_j of the pairs at the current stage position
    e_min = 0.0  # smallest e_j in contact (0 without separations)
    e_min0 = 0.0
    lam_end = 0.0
    e_min_end = 0.0
    force_end = 0.0
    force0 = 0.0
    lam0 = 0.0

    discarded = 0
    converged_runs = 0
    loss_steps = 0
    beyond_steps = 0
    io = 0
    recorded = 0
    recording = max_discard == 0
    if recording:
        for i in range(6):
            y_record[i] = x[i]
            y_record[6 + i] = v[i]
    period = 0
    while period < max_discard + n_record:
        if period > 0 and update:
            # pair j of period k is pair j + 1 of period k + 1 (sheet Section 1.4)
            for j in range(n_cand - 1, 0, -1):
                fprev[j] = fprev[j - 1]
            fprev[0] = 0.0
        if separations:
            # the hunting-period row of each pair, fixed over the period (one integer
            # modulo per pair and period, not per stage)
            for j in range(n_cand):
                hunt_row[j] = (first_period + period - j) % n_hunt
        sum_x = 0.0
        sum_y = 0.0
        for seg in range(2):
            if seg == 0:
                n_steps = n1
                dt = dt1
                tau0 = 0.0
                n_pairs = n_cand
            else:
                n_steps = n2
                dt = dt2
                tau0 = t_exit
                n_pairs = n_cand - 1
            have_k1 = False
            for step in range(n_steps):
                tau = tau0 + step * dt
                tau_end = tau0 + (step + 1) * dt
                # stage sums of velocities (sx) and accelerations (sv), last stage (kx, kv)
                if have_k1:
                    a1 = a_end
                    force0 = force_end
                    lam0 = lam_end
                    e_min0 = e_min_end
                    kx = v
                    kv = a_end
                    sx = v
                    sv = a_end
                    first_stage = 1
                else:
                    kx = v
                    kv = zero
                    sx = zero
                    sv = zero
                    first_stage = 0
                for st in range(first_stage, 5):
                    if st == 0:
                        xs = x
                        vs = v
                        us = v_mesh * tau
                    elif st == 1 or st == 2:
                        xs = _axpy(x, 0.5 * dt, kx)
                        vs = _axpy(v, 0.5 * dt, kv)
                        us = v_mesh * (tau + 0.5 * dt)
                    elif st == 3:
                        xs = _axpy(x, dt, kx)
                        vs = _axpy(v, dt, kv)
                        us = v_mesh * tau_end
                    else:
                        xs = _axpy(x, dt / 6.0, sx)
                        vs = _axpy(v, dt / 6.0, sv)
                        us = v_mesh * tau_end
                    if not update and (st == 0 or st == 1 or st == 3):
                        # table cells of the pairs at this stage position (stages 2 and 4
                        # share the position of stages 1 and 3)
                        for j in range(n_pairs):
                            sj = s_a + us + j * p_b
                            if t_pos_uniform:
                                ip, ap = _uniform_cell((sj - tpos0) * t_pos_inv, n_tpos)
                            else:
                                ip, ap = _search(tpos, sj)
                            cell_i[j] = ip
                            cell_a[j] = min(max(ap, 0.0), 1.0)
                        if separations:
                            # e_j of the pair that entered at A j periods ago (row of the
                            # hunting period), linear in s on its grid, clamped at the ends
                            e_min = np.inf
                            for j in range(n_pairs):
                                sj = s_a + us + j * p_b
                                if e_uniform:
                                    ie, ae = _uniform_cell((sj - epos0) * e_inv, n_epos)
                                else:
                                    ie, ae = _search(epos, sj)
                                ae = min(max(ae, 0.0), 1.0)
                                row = np.uintp(hunt_row[j])
                                eu = np.uintp(ie)
                                ej = etab[row, eu] + ae * (etab[row, eu + one] - etab[row, eu])
                                sep[j] = ej
                                if ej < e_min:
                                    e_min = ej
                    lam = _dot(b, xs)
                    lamd = _dot(b, vs)
                    f_el = 0.0
                    k_upd = 0.0
                    if update:
                        for j in range(n_pairs):
                            sj = s_a + us + j * p_b
                            if s_pos_uniform:
                                ip, ap = _uniform_cell((sj - spos0) * s_pos_inv, n_spos)
                            else:
                                ip, ap = _search(spos, sj)
                            ap = min(max(ap, 0.0), 1.0)
                            fj = min(max(fprev[j], sfor0), sfor_last)
                            if s_for_uniform:
                                jf, bf = _uniform_cell((fj - sfor0) * s_for_inv, n_sfor)
                            else:
                                jf, bf = _search(sfor, fj)
                            bf = min(max(bf, 0.0), 1.0)
                            k0 = ssec[ip, jf] + bf * (ssec[ip, jf + 1] - ssec[ip, jf])
                            k1 = ssec[ip + 1, jf] + bf * (ssec[ip + 1, jf + 1] - ssec[ip + 1, jf])
                            kj = k0 + ap * (k1 - k0)
                            if st == 4:
                                kpair[j] = kj
                            k_upd += kj
                    if separations:
                        # pair j is compressed by lambda - e_j (sheet Section 3)
                        if lam > e_min:
                            for j in range(n_pairs):
                                dj = lam - sep[j]
                                if dj > 0.0:
                                    if t_def_uniform:
                                        jd, bd = _uniform_cell(dj * t_def_inv, n_tdef)
                                    else:
                                        jd, bd = _hunt(tdef, dj, pair_cell[j])
                                        pair_cell[j] = jd
                                    iu = np.uintp(cell_i[j])
                                    ju = np.uintp(jd)
                                    ap = cell_a[j]
                                    f0 = tforce[iu, ju] + bd * (tforce[iu, ju + one] - tforce[iu, ju])
                                    f1 = tforce[iu + one, ju] + bd * (tforce[iu + one, ju + one]
                                                                      - tforce[iu + one, ju])
                                    f_el += f0 + ap * (f1 - f0)
                    elif lam > 0.0:
                        if update:
                            f_el = k_upd * lam
                        else:
                            if t_def_uniform:
                                jd, bd = _uniform_cell(lam * t_def_inv, n_tdef)
                            else:
                                jd, bd = _hunt(tdef, lam, mesh_cell)
                                mesh_cell = jd
                            # unsigned indices: numba checks every signed index for
                            # wraparound (a negative index counts from the end), which
                            # costs instructions at each of these look-ups (7 % of a step's
                            # instructions under callgrind, 2-4 % of its time)
                            ju = np.uintp(jd)
                            for j in range(n_pairs):
                                iu = np.uintp(cell_i[j])
                                ap = cell_a[j]
                                f0 = tforce[iu, ju] + bd * (tforce[iu, ju + one] - tforce[iu, ju])
                                f1 = tforce[iu + one, ju] + bd * (tforce[iu + one, ju + one]
                                                                  - tforce[iu + one, ju])
                                f_el += f0 + ap * (f1 - f0)
                    # in contact while the first pair touches: lambda > min_j e_j
                    f = dynamic_mesh_force(f_el, lam - e_min, lamd, c_m)
                    acc = _accelerations(xs, vs, f, minv, kb, cb, b, load)
                    if st == 0:
                        a1 = acc
                        force0 = f
                        lam0 = lam
                        e_min0 = e_min
                    if st < 4:
                        w = 2.0 if (st == 1 or st == 2) else 1.0
                        sx = _axpy(sx, w, vs)
                        sv = _axpy(sv, w, acc)
                        kx = vs
                        kv = acc
                    else:
                        x_new = xs
                        v_new = vs
                        a_end = acc
                        force_end = f
                        lam_end = lam
                        e_min_end = e_min
                sum_x += a1[0] * a1[0] * dt
                sum_y += a1[1] * a1[1] * dt
                if lam0 - e_min0 > d_max:
                    beyond_steps += 1
                if recording:
                    if force0 <= 0.0:
                        loss_steps += 1
                    last = (recorded == n_record - 1) and (seg == 1) and (step == n_steps - 1)
                    while io < n_out:
                        if per_period > 0:
                            # period membership by integer arithmetic, and half a sample
                            # off the period's start: no sample sits on the jump of the
                            # mesh stiffness at a pair's entry, where a rounding of
                            # io / rate - recorded T_m picked either side of it
                            j_out = io - recorded * per_period
                            tau_out = (j_out + 0.5) * period_dt
                            if (j_out >= per_period or tau_out >= tau_end) and not last:
                                break
                        else:
                            tau_out = io * out_dt - recorded * t_m
                            if tau_out >= tau_end and not last:
                                break
                        th = (tau_out - tau) / dt
                        h00 = (1.0 + 2.0 * th) * (1.0 - th) * (1.0 - th)
                        h10 = th * (1.0 - th) * (1.0 - th) * dt
                        h01 = th * th * (3.0 - 2.0 * th)
                        h11 = th * th * (th - 1.0) * dt
                        xo = _hermite(x, v, x_new, v_new, h00, h10, h01, h11)
                        vo = _hermite(v, a1, v_new, a_end, h00, h10, h01, h11)
                        for i in range(6):
                            out_x[io, i] = xo[i]
                            out_v[io, i] = vo[i]
                        out_u[io] = v_mesh * tau_out
                        out_pairs[io] = n_pairs
                        out_period[io] = first_period + period
                        if update:
                            out_kupd[io] = _secant_sum(v_mesh * tau_out, n_pairs, fprev, model,
                                                       lookup)
                        else:
                            out_kupd[io] = -1.0
                        io += 1
                if update:
                    for j in range(n_cand):
                        if j < n_pairs and lam_end > 0.0:
                            fprev[j] = kpair[j] * lam_end
                        else:
                            fprev[j] = 0.0
                else:
                    have_k1 = True
                x = x_new
                v = v_new
        finite = True
        for i in range(6):
            if not (np.isfinite(x[i]) and np.isfinite(v[i])):
                finite = False
        if not finite:
            return _RunStatus(_NON_FINITE, discarded, False, loss_steps, beyond_steps, period)
        period += 1
        if recording:
            recorded += 1
            if recorded == n_record:
                break
            continue
        # steady-state bookkeeping of the discarded transient
        rms_x = math.sqrt(sum_x / t_m)
        rms_y = math.sqrt(sum_y / t_m)
        discard_rms[discarded, 0] = rms_x
        discard_rms[discarded, 1] = rms_y
        if discarded >= lag:
            # the same phase of the excitation ``lag`` periods earlier: the previous period
            # (mesh-periodic excitation) or the previous hunting period (deviations)
            rms_prev_x = discard_rms[discarded - lag, 0]
            rms_prev_y = discard_rms[discarded - lag, 1]
            ok_x = abs(rms_x - rms_prev_x) <= tol * rms_prev_x + 1e-12
            ok_y = abs(rms_y - rms_prev_y) <= tol * rms_prev_y + 1e-12
            if ok_x and ok_y:
                converged_runs += 1
            else:
                converged_runs = 0
        discarded += 1
        if (discarded >= min_discard and converged_runs >= 2) or discarded >= max_discard:
            recording = True
            for i in range(6):
                y_record[i] = x[i]
                y_record[6 + i] = v[i]
    for i in range(6):
        y_end[i] = x[i]
        y_end[6 + i] = v[i]
    return _RunStatus(_OK, discarded, converged_runs >= 2, loss_steps, beyond_steps, -1)


@numba.njit(**_JIT)
def _evaluate_separated(samples, model, lookup, out):
    """:func:`_evaluate` with each pair's no-load separation (table coupling only).

    Pair j is compressed by lambda - e_j; the tangent sums dF_j/d delta of the pairs with
    lambda > e_j, the secant is sum_j F_j / (lambda - min_j e_j) (the deflection since the
    first pair touched; sum_j F_j / lambda without separations).
    """
    tpos = model.table_position
    tdef = model.table_deflection
    tforce = model.table_force
    ttan = model.table_tangent
    epos = model.separation_position
    etab = model.separation
    minv, kb, cb, b, load = _diagonals(model)
    n_tdef = tdef.shape[0]
    n_hunt = etab.shape[0]
    n_cand = 1
    for io in range(samples.pairs_in_contact.shape[0]):
        n_cand = max(n_cand, samples.pairs_in_contact[io])
    cells = np.zeros(n_cand, dtype=np.int64)  # each pair's last deflection cell
    rows = np.zeros(n_cand, dtype=np.int64)  # each pair's hunting-period row in ``period``
    period = 0
    have_rows = False
    for io in range(samples.displacement.shape[0]):
        x = _tuple6(samples.displacement[io])
        v = _tuple6(samples.velocity[io])
        u = samples.mesh_position[io]
        lam = _dot(b, x)
        lamd = _dot(b, v)
        f_el = 0.0
        ktan = 0.0
        e_min = np.inf
        n_pairs = samples.pairs_in_contact[io]
        if not have_rows or samples.period[io] != period:  # one integer modulo per pair and period
            have_rows = True
            period = samples.period[io]
            for j in range(n_cand):
                rows[j] = (period - j) % n_hunt
        for j in range(n_pairs):
            sj = model.s_A + u + j * model.base_pitch
            ie, ae = _grid_cell(epos, sj, lookup.separation_uniform, lookup.separation_inverse_step)
            row = rows[j]
            ej = etab[row, ie] + ae * (etab[row, ie + 1] - etab[row, ie])
            e_min = min(e_min, ej)
            dj = lam - ej
            if dj > 0.0:
                if lookup.deflection_uniform:
                    jd, bd = _uniform_cell(dj * lookup.deflection_inverse_step, n_tdef)
                else:
                    jd, bd = _hunt(tdef, dj, cells[j])
                    cells[j] = jd
                bt = min(bd, 1.0)
                ip, ap = _grid_cell(tpos, sj, lookup.position_uniform, lookup.position_inverse_step)
                fj, kj = _force_and_tangent(tforce, ttan, ip, ap, jd, bd, bt)
                f_el += fj
                ktan += kj
        gap = lam - e_min
        f = dynamic_mesh_force(f_el, gap, lamd, model.mesh_damping)
        acc = _accelerations(x, v, f, minv, kb, cb, b, load)
        for i in range(6):
            out.acceleration[io, i] = acc[i]
        out.mesh_force[io] = f
        out.transmission_error[io] = lam
        out.mesh_stiffness[io] = ktan
        out.mesh_stiffness_secant[io] = f_el / gap if gap > 0.0 else 0.0
        out.contact_lost[io] = f <= 0.0


@numba.njit(**_JIT)
def _evaluate(samples, model, lookup, out):
    """Equations of motion at the sampled states: Xdd, F_mesh, lambda, k_tangent, k_secant.

    ``samples`` (:class:`_Samples`) in, ``out`` (:class:`_Evaluation`) filled in place. A
    secant stiffness sum < 0 selects the table coupling; otherwise it is the summed lagged
    secant stiffness (update coupling) and the elastic mesh force is that sum times lambda.
    Without separations only (:func:`_evaluate_separated` otherwise).
    """
    out_x = samples.displacement
    out_v = samples.velocity
    out_u = samples.mesh_position
    out_pairs = samples.pairs_in_contact
    out_kupd = samples.secant_stiffness_sum
    tpos = model.table_position
    tdef = model.table_deflection
    tforce = model.table_force
    ttan = model.table_tangent
    minv, kb, cb, b, load = _diagonals(model)
    s_a = model.s_A
    p_b = model.base_pitch
    c_m = model.mesh_damping
    n_tpos = tpos.shape[0]
    n_tdef = tdef.shape[0]
    cell = 0  # the last sample's deflection cell, the start of the next search
    for io in range(out_x.shape[0]):
        x = _tuple6(out_x[io])
        v = _tuple6(out_v[io])
        u = out_u[io]
        n_pairs = out_pairs[io]
        lam = _dot(b, x)
        lamd = _dot(b, v)
        f_el = 0.0
        ktan = 0.0
        ksec = 0.0
        if lam > 0.0:
            if lookup.deflection_uniform:
                jd, bd = _uniform_cell(lam * lookup.deflection_inverse_step, n_tdef)
            else:
                jd, bd = _hunt(tdef, lam, cell)
                cell = jd
            bt = min(bd, 1.0)  # tangent: held at the last node above the table
            for j in range(n_pairs):
                sj = s_a + u + j * p_b
                if lookup.position_uniform:
                    ip, ap = _uniform_cell((sj - tpos[0]) * lookup.position_inverse_step, n_tpos)
                else:
                    ip, ap = _search(tpos, sj)
                ap = min(max(ap, 0.0), 1.0)
                fj, kj = _force_and_tangent(tforce, ttan, ip, ap, jd, bd, bt)
                f_el += fj
                ktan += kj
            if out_kupd[io] >= 0.0:
                f_el = out_kupd[io] * lam
            ksec = f_el / lam
        f = dynamic_mesh_force(f_el, lam, lamd, c_m)
        acc = _accelerations(x, v, f, minv, kb, cb, b, load)
        for i in range(6):
            out.acceleration[io, i] = acc[i]
        out.mesh_force[io] = f
        out.transmission_error[io] = lam
        out.mesh_stiffness[io] = ktan
        out.mesh_stiffness_secant[io] = ksec
        out.contact_lost[io] = f <= 0.0


# --------------------------------------------------------------------------------------
# Python wrappers
# --------------------------------------------------------------------------------------


def compiled_rhs(
    model: ModelArrays,
    state: NDArray[np.float64],
    mesh_position: float,
    n_pairs: int,
    secant_stiffness_sum: float | None = None,
    *,
    period: int | None = None,
) -> tuple[NDArray[np.float64], float, float]:
    """Evaluate the compiled equations of motion once (for tests and checks).

    Parameters
    ----------
    model : ModelArrays
        Model arrays.
    state : numpy.ndarray, shape (12,)
        (X, Xd).
    mesh_position : float
        u in [0, p_b) [m]; pair j sits at s_A + u + j p_b.
    n_pairs : int
        Pairs in contact (j = 0 .. n_pairs - 1).
    secant_stiffness_sum : float or None, optional
        None for the table coupling; otherwise the summed secant stiffness of the update
        coupling [N/m].
    period : int or None, optional
        Mesh period of the hunting period (pair j entered at A in period ``period - j``):
        evaluate with the pairs' no-load separations of ``model``; None: without them.

    Returns
    -------
    derivative : numpy.ndarray, shape (12,)
        (Xd, Xdd).
    mesh_force, transmission_error : float
        F_mesh [N] and lambda [m].
    """
    y = np.ascontiguousarray(state, dtype=np.float64).reshape(1, 12)
    k_upd = -1.0 if secant_stiffness_sum is None else float(secant_stiffness_sum)
    samples = _Samples(
        displacement=np.ascontiguousarray(y[:, :6]),
        velocity=np.ascontiguousarray(y[:, 6:]),
        mesh_position=np.array([float(mesh_position)]),
        pairs_in_contact=np.array([int(n_pairs)], dtype=np.int64),
        secant_stiffness_sum=np.array([k_upd]),
        period=np.array([0 if period is None else int(period)], dtype=np.int64),
    )
    out = _evaluation(1)
    if period is None:
        _evaluate(samples, model, _table_lookup(model), out)
    else:
        _evaluate_separated(samples, model, _table_lookup(model), out)
    derivative = np.concatenate([y[0, 6:], out.acceleration[0]])
    return derivative, float(out.mesh_force[0]), float(out.transmission_error[0])


def integrate(
    model: ModelArrays,
    grid: StepGrid,
    initial_state: NDArray[np.float64],
    initial_pair_force: NDArray[np.float64],
    *,
    coupling: int,
    min_discard: int,
    max_discard: int,
    record_periods: int,
    output_rate: float,
    n_output: int,
    tolerance: float,
    separations: bool = False,
    first_period: int = 0,
    steady_lag: int = 1,
    samples_per_period: int = 0,
) -> tuple[int, int, IntegrationResult]:
    """Run the compiled RK4 integration (no checks; :func:`~roughgear.dynamics.simulate` checks).

    Parameters
    ----------
    model : ModelArrays
        Model arrays.
    grid : StepGrid
        Step grid of one mesh period.
    initial_state : numpy.ndarray, shape (12,)
        (X, Xd) at t = 0, when a pair enters at A (u = 0).
    initial_pair_force : numpy.ndarray, shape (candidates,)
        Pair forces at t = 0 [N] (the update coupling's first lagged forces).
    coupling : int
        COUPLING_TABLE or COUPLING_UPDATE.
    min_discard, max_discard : int
        Bounds on the discarded mesh periods.
    record_periods : int
        Mesh periods recorded.
    output_rate : float
        Output sampling rate [Hz].
    n_output : int
        Output samples (all inside the recorded periods).
    tolerance : float
        Relative tolerance of the steady-state criterion.
    separations : bool, optional
        Whether the pairs have the no-load separations of ``model`` (table coupling only).
    first_period : int, optional
        Mesh period of the hunting period at t = 0.
    steady_lag : int, optional
        Periods between the per-period RMS values the steady-state criterion compares: 1
        for a mesh-periodic excitation, the hunting period with separations.
    samples_per_period : int, optional
        n > 0 when ``output_rate`` is n f_m: each mesh period's samples are then timed
        (k + 1/2) T_m / n from its start, k = 0..n-1 (0: at i / ``output_rate`` from the
        record's start).

    Returns
    -------
    status : int
        0 on success, 1 if the state became non-finite.
    failed_period : int
        Mesh period in which it became non-finite (-1 on success).
    result : IntegrationResult
        Outputs.
    """
    lookup = _table_lookup(model)
    plan = _RunPlan(
        update=int(coupling) == COUPLING_UPDATE,
        min_discard=int(min_discard),
        max_discard=int(max_discard),
        record_periods=int(record_periods),
        n_output=int(n_output),
        output_interval=1.0 / output_rate,
        tolerance=float(tolerance),
        separations=bool(separations),
        first_period=int(first_period),
        steady_lag=int(steady_lag),
        samples_per_period=int(samples_per_period),
    )
    # every per-sample float64 array of the run in one block (see _blocks)
    (displacement, velocity, mesh_position, secant_sum, *evaluation) = _blocks(
        n_output, (6, 6, 1, 1, 6, 1, 1, 1, 1))
    samples = _Samples(
        displacement=displacement,
        velocity=velocity,
        mesh_position=mesh_position,
        pairs_in_contact=np.empty(n_output, dtype=np.int64),
        secant_stiffness_sum=secant_sum,
        period=np.empty(n_output, dtype=np.int64),
    )
    record = _StepRecord(
        discard_rms=np.zeros((max(max_discard, 1), 2)),
        state_record_start=np.zeros(12),
        state_end=np.zeros(12),
    )
    run = _run(
        np.ascontiguousarray(initial_state, dtype=np.float64),
        np.ascontiguousarray(initial_pair_force, dtype=np.float64),
        model, lookup, grid, plan, samples, record,
    )
    out = _evaluation(n_output, evaluation)
    if run.status == _OK:
        if separations:
            _evaluate_separated(samples, model, lookup, out)
        else:
            _evaluate(samples, model, lookup, out)
    discarded = int(run.periods_discarded)
    result = IntegrationResult(
        acceleration=out.acceleration,
        displacement=samples.displacement,
        velocity=samples.velocity,
        mesh_force=out.mesh_force,
        transmission_error=out.transmission_error,
        mesh_stiffness=out.mesh_stiffness,
        mesh_stiffness_secant=out.mesh_stiffness_secant,
        pairs_in_contact=samples.pairs_in_contact,
        contact_lost=out.contact_lost,
        periods_discarded=discarded,
        steady_state_reached=bool(run.steady_state_reached),
        contact_loss_steps=int(run.contact_loss_steps),
        beyond_table_steps=int(run.beyond_table_steps),
        discard_rms=record.discard_rms[:discarded].copy(),
        state_record_start=record.state_record_start,
        state_end=record.state_end,
    )
    return int(run.status), int(run.failed_period), result


# --------------------------------------------------------------------------------------
# plain-Python reference (benchmark baseline and cross-check of the compiled kernel)
# --------------------------------------------------------------------------------------


# The same source as plain Python: the reference must not run compiled code.
_dynamic_mesh_force_python = dynamic_mesh_force.py_func


class ReferenceRightHandSide:
    """Pure-Python right-hand side of the same model, ``f(t, y)`` for scipy's ``solve_ivp``.

    Table coupling only, with or without the pairs' no-load separations. The mesh position
    comes from the time as in the compiled kernel
    (u = p_b frac(t / T_m); pair j in contact for s_A <= s_j < s_E, right-continuous at the
    switching instants), interpolation is the same bilinear rule. Written with Python floats
    and lists, the fastest plain-Python form.

    Parameters
    ----------
    model : ModelArrays
        Model arrays.
    mesh_period : float
        T_m [s].
    separations : bool, optional
        Whether pair j is compressed by lambda - e_j with the no-load separations of
        ``model`` (the mesh then touches while lambda > min_j e_j).
    first_period : int, optional
        Mesh period of the hunting period at t = 0.
    """

    def __init__(self, model: ModelArrays, mesh_period: float, *, separations: bool = False,
                 first_period: int = 0) -> None:
        self._minv = [float(v) for v in model.inverse_mass]
        self._kb = [float(v) for v in model.bearing_stiffness]
        self._cb = [float(v) for v in model.bearing_damping]
        self._b = [float(v) for v in model.coupling]
        self._load = [float(v) for v in model.load]
        self._cm = float(model.mesh_damping)
        self._s_a, self._s_e = float(model.s_A), float(model.s_E)
        self._p_b = float(model.base_pitch)
        self._pos = [float(v) for v in model.table_position]
        self._dfl = [float(v) for v in model.table_deflection]
        self._force = [[float(v) for v in row] for row in model.table_force]
        self._t_m = float(mesh_period)
        self._n_cand = math.floor((self._s_e - self._s_a) / self._p_b) + 1
        self._separations = bool(separations)
        self._first_period = int(first_period)
        self._epos = [float(v) for v in model.separation_position]
        self._etab = [[float(v) for v in row] for row in model.separation]

    def separation(self, period: int, pair: int, s: float) -> float:
        """e of candidate pair ``pair`` in mesh period ``period`` at position s [m] (0 without)."""
        if not self._separations:
            return 0.0
        pos = self._epos
        row = self._etab[(period - pair) % len(self._etab)]
        i = min(max(bisect.bisect_right(pos, s) - 1, 0), len(pos) - 2)
        a = min(max((s - pos[i]) / (pos[i + 1] - pos[i]), 0.0), 1.0)
        return row[i] + a * (row[i + 1] - row[i])

    def pair_force(self, s: float, lam: float) -> float:
        """Bilinear pair force at position s [m] and deflection lam > 0 [m] [N]."""
        pos, dfl, force = self._pos, self._dfl, self._force
        i = min(max(bisect.bisect_right(pos, s) - 1, 0), len(pos) - 2)
        a = min(max((s - pos[i]) / (pos[i + 1] - pos[i]), 0.0), 1.0)
        j = min(max(bisect.bisect_right(dfl, lam) - 1, 0), len(dfl) - 2)
        b = (lam - dfl[j]) / (dfl[j + 1] - dfl[j])
        r0, r1 = force[i], force[i + 1]
        v0 = r0[j] + b * (r0[j + 1] - r0[j])
        v1 = r1[j] + b * (r1[j + 1] - r1[j])
        return v0 + a * (v1 - v0)

    def mesh_force(self, t: float, y: NDArray[np.float64] | list[float]) -> float:
        """Dynamic mesh force at time t [s] for state y [N] (:func:`dynamic_mesh_force`)."""
        b = self._b
        lam = b[0] * y[0] + b[1] * y[1] + b[2] * y[2] + b[3] * y[3] + b[4] * y[4] + b[5] * y[5]
        lamd = (b[0] * y[6] + b[1] * y[7] + b[2] * y[8] + b[3] * y[9] + b[4] * y[10]
                + b[5] * y[11])
        elastic = 0.0
        # mesh phase, snapped so that an instant within rounding of a period start counts
        # as that start (the pair entering at A is in contact there, as in the kernel)
        phase = t / self._t_m
        period = math.floor(phase + 1e-9)
        u = self._p_b * max(phase - period, 0.0)
        e_min = math.inf if self._separations else 0.0
        for j in range(self._n_cand):
            s = self._s_a + u + j * self._p_b
            if self._s_a <= s < self._s_e:
                e = self.separation(self._first_period + period, j, s)
                e_min = min(e_min, e)
                if lam - e > 0.0:
                    elastic += self.pair_force(s, lam - e)
        return _dynamic_mesh_force_python(elastic, lam - e_min, lamd, self._cm)

    def __call__(self, t: float, y: NDArray[np.float64]) -> list[float]:
        """State derivative (Xd, Xdd) at time t [s]."""
        yl = y.tolist()
        f = self.mesh_force(t, yl)
        out = yl[6:12]
        for i in range(6):
            out.append((self._load[i] - self._cb[i] * yl[6 + i] - self._kb[i] * yl[i]
                        - self._b[i] * f) * self._minv[i])
        return out
