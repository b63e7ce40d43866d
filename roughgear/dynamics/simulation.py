"""Time integration of the 6-DOF gear model: :func:`simulate` (paper Eqs. 13-16).

:func:`simulate` integrates the equations of motion of a
:class:`~roughgear.dynamics.system.GearSystem` (compiled RK4 of
:mod:`roughgear.dynamics.integrator`) to steady state and returns a :class:`DynamicResult`
sampled at the experiment's rate; :class:`StepRule` sets the time step.

Model (every choice is listed in "The run" below):

- X = (x_p, y_p, theta_p, x_g, y_g, theta_g) (Eq. 14); translations of the gear centres in
  a fixed frame, theta vibratory rotations about the nominal rotation.
- lambda = (x_p - x_g) cos a_w + (y_p - y_g) sin a_w - R_bp theta_p - R_bg theta_g (Eq. 16)
  with a_w the operating pressure angle; b = d lambda / dX.
- M Xdd + C_b Xd + K_b X + b F_mesh = T (Eq. 13 in force form), T = (0, 0, -T_p, 0, 0, -T_g),
  T_g = T_p R_bg / R_bp, so the static mesh force is T_p / R_bp > 0 and the static
  deflection lambda > 0.

The run (the choices :func:`simulate` makes, in the order of its code):

Modelling choices (paper Eqs. 13-16; ``docs/model.md``, Stage 5, '6-DOF dynamics' and
'Force-dependent stiffness in the dynamics'):

1. Coordinates, signs: X = (x_p, y_p, theta_p, x_g, y_g, theta_g); lambda = b . X,
   b = (cos a_w, sin a_w, -R_bp, -cos a_w, -sin a_w, -R_bg) with a_w the *operating*
   pressure angle; M Xdd + C_b Xd + K_b X + b F_mesh = T, T = (0, 0, -T_p, 0, 0, -T_g),
   T_g = T_p R_bg / R_bp. Static F = T_p / R_bp and lambda > 0.
2. Mesh kinematics: nominal rotation; u = (r_bp Omega t) mod p_b, pair j at
   s_j = s_A + u + j p_b, in contact for s_A <= s_j < s_E; the run starts (t = 0) as a
   pair enters at A. All pairs share lambda (no profile errors, no backlash:
   drive flank only).
3. Pair force: bilinear interpolation of the PairForceTable at (s_j, lambda), linear
   extrapolation above its last deflection (counted). Mesh force (paper Eq. 15,
   :func:`~roughgear.dynamics.integrator.dynamic_mesh_force`)
   F_mesh = max(sum_j F_j + c_m lambdad, 0) while lambda > 0, else 0: contact loss gives
   zero force and the damper never pulls.
4. Mesh stiffness output: tangent, sum_j of the bilinearly interpolated nodal
   dF/d delta of the same table
   (:meth:`~roughgear.dynamics.tables.PairForceTable.tangent_stiffness`).
5. Damping: c_m = 2 zeta_m sqrt(k_mean m_e), constant, with k_mean the period mean of
   the quasi-static tangent stiffness at T_p / R_bp and m_e = I_p I_g / (I_p R_bg^2 +
   I_g R_bp^2); bearing c_i = 2 zeta_b sqrt(k_i m_i); no rotational damping to ground.
6. Rigid-body rotation: both angles are integrated. K_b, C_b have no rotational
   entries, b . v = 0 and T . v = 0 for v = (0, 0, R_bg, 0, 0, -R_bp), so the momentum
   v^T M Xd is constant (zero from the static start) in the exact and in the RK4
   solution (RK4 preserves linear invariants); the static start has zero rigid
   component. The output accelerations are unaffected by the mode.
7. Initial state: static equilibrium at u = 0 from the table's load sharing
   (:func:`~roughgear.dynamics.statics.static_equilibrium`), zero vibratory velocity.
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
    right instant instead of being smeared over a step. When ``output_rate`` is a
    whole number n of samples per mesh period, sample k of each period is taken at
    (k + 1/2) T_m / n from its start: a sample at the start itself would sit on the
    jump of the mesh stiffness at a pair's entry, and the last bit of the geometry
    would pick its side (one sample in n, 1-4 % of the RMS and most of the shaft-order
    sidebands of a record without deviations); half a sample off, each sample stands
    for the interval around it, and the jump lies between two of them.
12. Flank deviations (``separation``; ``docs/model.md``, 'Flank deviations as mesh
    excitation'): pair j, which entered at A in mesh period c, is compressed by
    lambda - e_c(s_j) and carries F_j(s_j, lambda - e_c) while that is positive;
    F_mesh = max(sum_j F_j + c_m lambdad, 0) while lambda > min_j e_j (the mesh touches),
    else 0. All e = 0 gives the same numbers as no separation. The excitation then
    repeats after the hunting period H, not after one mesh period, so the steady-state
    criterion of note 9 compares each period with the same period one hunting period
    earlier (at least H + 2 discarded periods when the discard has a range; a fixed
    discard is taken as given). c_m, the step rule and the initial state are those of
    the mesh without deviations.
13. Extended contact (``extended_contact``, table coupling): a pair just outside the
    nominal path (the next one before A, the last one beyond E) touches once lambda
    exceeds its no-load gap g(s) from the exact tooth geometry (tip corner against the
    mating flank; :mod:`roughgear.gear.extended_contact`) plus its other separations, and
    then carries F(s_end, lambda - e), the pair law of the nearest end of the path. The
    gap joins the separation table (:func:`roughgear.separation.extended_contact_separation`)
    over the roll range the table's last deflection reaches; g = 0 at A and E, so a pair's
    force no longer jumps at entry and exit. Without deviations or relief the run then
    has a one-row separation (mesh-periodic).
11. Update coupling (the literal "update k from the current force", one-step-lagged
    form): in each step pair j
    uses k_j = k_sec(s_j, F_j^n) from the StiffnessForceTable, s_j at each RK stage and
    F_j^n its elastic force at the end of the previous step; F_mesh = sum_j k_j lambda +
    c_m lambdad (clipped at 0 as above); after the step F_j^{n+1} = k_j max(lambda, 0).
    A pair entering contact has F = 0 and starts at the smallest tabulated force.
    Labels move on at each period (pair j becomes j + 1). Only
    first-order consistent in time; meant as a comparison with the table scheme.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

import numpy as np
from numpy.typing import ArrayLike, NDArray

from roughgear import checks
from roughgear.dynamics import integrator as _integ
from roughgear.dynamics import limits
from roughgear.dynamics.deviations import PairSeparation
from roughgear.dynamics.statics import mean_mesh_stiffness, natural_frequencies, static_equilibrium
from roughgear.dynamics.system import DOF_NAMES, GearSystem
from roughgear.errors import TALLY, ConfigError, NumericalError
from roughgear.gear.geometry import GearGeometry, candidate_pairs, mesh_frequency
from roughgear.separation import extended_contact_separation

__all__ = [
    "Coupling",
    "DynamicResult",
    "StepRule",
    "model_arrays",
    "simulate",
]

logger = logging.getLogger(__name__)

#: How the mesh law enters the equations of motion (see :func:`simulate`).
Coupling = Literal["table", "update"]

@dataclass(frozen=True)
class StepRule:
    """Fixed RK4 step: dt = min(T_m / steps_per_mesh_period, stability_factor / f_max).

    Parameters
    ----------
    steps_per_mesh_period : int, optional
        Least number of steps per mesh period, >= 10. Default 100.
    stability_factor : float, optional
        dt f_max, in (0, 0.4]. Default 0.05 (docs/model.md, '6-DOF dynamics'), i.e.
        omega_max dt = 0.31, well inside RK4's stability limit 2 sqrt(2) (stability_factor
        0.45).

    Raises
    ------
    ConfigError
        If a value is out of range.

    Notes
    -----
    f_max is the highest natural frequency of the model linearised at the period mean of
    the quasi-static tangent mesh stiffness. The mesh-period rule alone is unstable at low
    speed (``docs/model.md``, '6-DOF dynamics', time step), the f_max rule alone would
    under-resolve the mesh cycle at high speed. Each of the two segments of a mesh period
    (multi-pair and one pair fewer) then gets ceil(segment length / dt) steps, so the step
    actually used is <= dt and a mesh period holds an integer number of steps.
    """

    steps_per_mesh_period: int = 100
    stability_factor: float = 0.05

    def __post_init__(self) -> None:
        checks.integer("StepRule.steps_per_mesh_period", self.steps_per_mesh_period, 10)
        checks.in_range(
            "StepRule.stability_factor", self.stability_factor, 0.0, limits.MAX_STABILITY_FACTOR,
            low_open=True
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
    hunting_period : int
        H = lcm(z_p, z_g) if the pairs had no-load separations (flank deviations), else 0.
    record_start_period : int
        Mesh period of the hunting period at the first recorded sample (0 without
        separations).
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
    hunting_period: int = 0
    record_start_period: int = 0

    def dof(self, name: str) -> NDArray[np.float64]:
        """Acceleration column of one degree of freedom, by name from :data:`DOF_NAMES`."""
        checks.choice("dof", name, DOF_NAMES)
        return self.acceleration[:, DOF_NAMES.index(name)]


def model_arrays(system: GearSystem, mesh_damping: float,
                 separation: PairSeparation | None = None,
                 contact_range: tuple[float, float] | None = None) -> _integ.ModelArrays:
    """The arrays the compiled kernel takes, from a system and its mesh damping c_m.

    Parameters
    ----------
    system : GearSystem
        The system.
    mesh_damping : float
        c_m [N s/m] (:func:`simulate` uses 2 zeta_m sqrt(k_mean m_e)).
    separation : PairSeparation or None, optional
        No-load separation of every pair of a hunting period (flank deviations).
    contact_range : (float, float) or None, optional
        Roll range [m] in which a pair may touch (extended contact, with ``separation``
        holding the gaps); None: the nominal path [s_A, s_E].

    Returns
    -------
    roughgear.dynamics.integrator.ModelArrays
        Diagonals of M^-1, K_b, C_b, the vectors b and T, the contact path and both tables
        (a 2-node dummy secant table when the system has none, a 1 x 2 table of zero
        separations without deviations); with the separation's face laws
        (:attr:`PairSeparation.face`) the tables stack the classes' laws, each pair's row
        offset in ``separation_row_offset``.
    """
    g = system.geometry
    table = system.pair_force
    # per-tooth face laws (helix deviations): one law per class, stacked along the position axis
    face = None if separation is None else separation.face
    if face is not None and face.force.shape[1:] != table.force.shape:
        raise ConfigError(f"the separation's face laws have shape {face.force.shape[1:]}; allowed: "
                          f"that of the pair force table, {table.force.shape}")
    if system.stiffness_force is not None:
        sf = system.stiffness_force
        spos, sfor, ssec = sf.position, sf.force, sf.secant_stiffness
    else:  # dummy, never read by the table coupling
        spos, sfor, ssec = np.array([0.0, 1.0]), np.array([1.0, 2.0]), np.ones((2, 2))
    def c(array: ArrayLike) -> NDArray[np.float64]:
        # float64, C-contiguous and writeable: a read-only array (one read from netCDF, say)
        # is another numba type, and would compile the kernel again in every fresh checkout
        return np.require(array, dtype=np.float64, requirements=("C", "W"))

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
        table_force=c(table.force if face is None else face.stacked_force),
        table_tangent=c(table.tangent_stiffness() if face is None else face.stacked_tangent(table.deflection)),
        secant_position=c(spos),
        secant_force=c(sfor),
        secant_stiffness=c(ssec),
        separation_position=c(np.array([0.0, 1.0]) if separation is None else separation.position),
        separation=c(np.zeros((1, 2)) if separation is None else separation.separation),
        contact_low=float(g.s_A if contact_range is None else contact_range[0]),
        contact_high=float(g.s_E if contact_range is None else contact_range[1]),
        separation_row_offset=np.require(
            np.zeros(1 if separation is None else separation.hunting_period, dtype=np.int64) if face is None
            else face.row_offset, dtype=np.int64, requirements=("C", "W")),
    )


def _exit_position(geometry: GearGeometry) -> float:
    """u at which the leading pair leaves at E: (eps - floor(eps)) p_b (0 if eps is integral)."""
    u = geometry.path_length - (candidate_pairs(geometry) - 1) * geometry.base_pitch
    return 0.0 if u < 1e-9 * geometry.base_pitch else u


def _discard_bounds(value: object) -> tuple[int, int]:
    if isinstance(value, (tuple, list)) and len(value) == 2:
        lo = checks.integer("mesh_periods_discard[0]", value[0], 0)
        hi = checks.integer("mesh_periods_discard[1]", value[1], 0)
        if hi < lo:
            raise ConfigError(
                f"mesh_periods_discard={tuple(value)!r}; allowed: (minimum, maximum) with "
                "0 <= minimum <= maximum"
            )
        return lo, hi
    n = checks.integer("mesh_periods_discard", value, 0)
    return n, n


@dataclass(frozen=True)
class SimulationPlan:
    """What :func:`simulate` checks and derives before it integrates (:func:`plan_simulation`).

    Attributes
    ----------
    speed_rpm : float
    min_discard, max_discard : int
        Bounds on the discarded mesh periods.
    hunting_period : int
        Mesh periods of the hunting period with separations (0 without).
    record_periods : int
    output_rate : float
        Hz.
    tolerance : float
        Of the steady-state criterion.
    mesh_frequency : float
        Hz.
    output_samples : int
    samples_per_period : int
        n when the output rate is n f_m (0 otherwise).
    mean_mesh_stiffness : float
        N/m, the period mean of the quasi-static tangent stiffness.
    mesh_damping : float
        N s/m.
    highest_natural_frequency : float
        Hz, at the mean stiffness.
    grid : StepGrid
        The RK4 step grid of one mesh period.
    separation : PairSeparation or None
        The separations the run integrates with: the argument's, with the no-load gap of the
        pairs just outside the path added under extended contact (note 13).
    contact_range : tuple of float or None
        (low, high) roll range in which a pair may touch under extended contact [m]; None:
        confined to the nominal path.
    """

    speed_rpm: float
    min_discard: int
    max_discard: int
    hunting_period: int
    record_periods: int
    output_rate: float
    tolerance: float
    mesh_frequency: float
    output_samples: int
    samples_per_period: int
    mean_mesh_stiffness: float
    mesh_damping: float
    highest_natural_frequency: float
    grid: _integ.StepGrid
    separation: PairSeparation | None = None
    contact_range: tuple[float, float] | None = None


def plan_simulation(
    system: GearSystem,
    speed_rpm: float,
    *,
    coupling: Coupling = "table",
    mesh_periods_discard: int | tuple[int, int] = (50, 2000),
    mesh_periods_record: int = 182,
    step_rule: StepRule = StepRule(),
    output_rate: float = 50_000.0,
    steady_state_tolerance: float = 1e-3,
    separation: PairSeparation | None = None,
    extended_contact: bool = False,
) -> SimulationPlan:
    """Every check :func:`simulate` makes before it integrates, and the step grid it derives.

    The arguments are those of :func:`simulate`; a run whose plan this returns starts
    integrating (what validation and the config property test rely on). It costs the
    quasi-static mean stiffness and the natural frequencies, not the integration.

    Raises
    ------
    ConfigError
        As :func:`simulate`: an argument out of range, an update coupling without its
        table, a table that cannot carry the static force, too many output samples or RK4
        steps (:mod:`roughgear.dynamics.limits`).
    """
    checks.instance("system", system, GearSystem)
    speed = checks.positive("speed_rpm", speed_rpm)
    checks.choice("coupling", coupling, get_args(Coupling))
    if extended_contact and coupling != "table":
        raise ConfigError(f"extended_contact with coupling={coupling!r}; allowed: the 'table' coupling")
    if coupling == "update" and system.stiffness_force is None:
        raise ConfigError(
            "coupling='update' needs GearSystem.stiffness_force; allowed: a StiffnessForceTable"
        )
    min_discard, max_discard = _discard_bounds(mesh_periods_discard)
    hunting = 0
    if separation is not None:
        checks.instance("separation", separation, PairSeparation)
        g = system.geometry
        if (separation.teeth_driving, separation.teeth_driven) != (g.driving.teeth, g.driven.teeth):
            raise ConfigError(
                f"separation is for {separation.teeth_driving}/{separation.teeth_driven} teeth; "
                f"allowed: the system's {g.driving.teeth}/{g.driven.teeth}"
            )
        if coupling != "table":
            raise ConfigError(
                f"coupling={coupling!r} with flank deviations; allowed: 'table' (the update "
                "coupling has no separations)"
            )
        hunting = separation.hunting_period
    contact_range = None
    if extended_contact:
        separation, low, high = extended_contact_separation(
            system.geometry, separation, float(system.pair_force.deflection[-1]))
        hunting = separation.hunting_period
        contact_range = (low, high)
    if separation is not None and min_discard < max_discard < hunting + 2:
        raise ConfigError(
            f"mesh_periods_discard={(min_discard, max_discard)!r} with flank deviations; "
            f"allowed: a maximum >= {hunting + 2} (the steady-state criterion compares "
            f"periods one hunting period of {hunting} apart), or a fixed number"
        )
    n_record = checks.integer("mesh_periods_record", mesh_periods_record, 1)
    checks.instance("step_rule", step_rule, StepRule)
    rate = checks.positive("output_rate", output_rate, unit="Hz")
    tolerance = checks.in_range(
        "steady_state_tolerance", steady_state_tolerance, 0.0, 0.1, low_open=True
    )
    g = system.geometry
    f_m = float(mesh_frequency(g.pair.teeth_driving, speed))
    t_m = 1.0 / f_m
    n_out = limits.output_samples(n_record, rate, f_m)
    # whole samples per mesh period (the hunting-period records): each period's samples are
    # timed from its start, half a sample off it, so none falls on a pair's entry (10. below)
    per_period = round(rate / f_m)
    if not (per_period >= 1 and abs(rate / f_m - per_period) <= 1e-9 * per_period):
        per_period = 0
    if n_out > limits.MAX_OUTPUT_SAMPLES:
        raise ConfigError(
            f"mesh_periods_record={n_record} at {speed:g} rpm and output_rate={rate:g} Hz gives "
            f"{n_out} samples; allowed: at most {limits.MAX_OUTPUT_SAMPLES} (fewer periods or a lower "
            "rate)"
        )

    k_mean = mean_mesh_stiffness(system)  # raises if the table cannot carry the load
    mesh_damping = 2.0 * system.mesh_damping_ratio * math.sqrt(k_mean * system.equivalent_mass)
    f_max = float(natural_frequencies(system, k_mean)[-1])
    dt_target = min(t_m / step_rule.steps_per_mesh_period, step_rule.stability_factor / f_max)
    mesh_speed = g.base_pitch * f_m
    t_exit = _exit_position(g) / mesh_speed
    n1, n2 = limits.segment_steps(t_m, t_exit, dt_target)
    if (n1 + n2) * (max_discard + n_record) > limits.MAX_STEPS:
        raise ConfigError(
            f"speed_rpm={speed:g} needs {min(n1 + n2, limits.SATURATED)} steps per mesh period x "
            f"{max_discard + n_record} periods; allowed: at most {limits.MAX_STEPS} steps (fewer "
            "periods or a higher speed)"
        )
    grid = _integ.StepGrid(
        mesh_period=t_m, exit_time=t_exit, candidates=candidate_pairs(g), steps_first=n1,
        steps_second=n2, mesh_speed=mesh_speed,
    )
    return SimulationPlan(
        speed_rpm=speed, min_discard=min_discard, max_discard=max_discard, hunting_period=hunting,
        record_periods=n_record, output_rate=rate, tolerance=tolerance, mesh_frequency=f_m,
        output_samples=n_out, samples_per_period=per_period, mean_mesh_stiffness=k_mean,
        mesh_damping=mesh_damping, highest_natural_frequency=f_max, grid=grid,
        separation=separation, contact_range=contact_range)


def _check_run(status: int, failed: int, raw: Any, *, speed: float, coupling: str, time_step: float,
               f_max: float, tolerance: float, discarding: bool) -> None:
    """Refuse a run whose state or outputs are not finite; warn where it did not reach the
    steady state, lost contact or read beyond the pair force table (:func:`simulate`)."""
    if status != 0:
        raise NumericalError(
            f"simulate: the state became non-finite in mesh period {failed} (speed {speed:g} rpm, "
            f"step {time_step:.3e} s, f_max {f_max:.4g} Hz, coupling {coupling!r})"
        )
    outputs = (raw.acceleration, raw.mesh_force, raw.transmission_error, raw.mesh_stiffness)
    if not all(np.all(np.isfinite(a)) for a in outputs):
        raise NumericalError(
            f"simulate: non-finite output at {speed:g} rpm (coupling {coupling!r})"
        )
    if discarding and not raw.steady_state_reached:
        logger.warning(
            "simulate: steady-state criterion (%.1e) not met after %d discarded mesh periods at "
            "%g rpm", tolerance, raw.periods_discarded, speed,
        )
    if raw.contact_loss_steps:
        # a regime, not a fault (the teeth separate and impact; the record holds it as
        # fraction_mesh_out_of_contact): the run's log line, and one count per job
        logger.info(
            "simulate: contact lost at %d recorded steps at %g rpm", raw.contact_loss_steps, speed,
            extra={TALLY: "contact lost (the teeth separated) at some recorded steps"},
        )
    if raw.beyond_table_steps:
        logger.warning(
            "simulate: deflection beyond the pair force table at %d steps (linear extrapolation)",
            raw.beyond_table_steps,
        )


def simulate(
    system: GearSystem,
    speed_rpm: float,
    *,
    coupling: Coupling = "table",
    mesh_periods_discard: int | tuple[int, int] = (50, 2000),
    mesh_periods_record: int = 182,
    step_rule: StepRule = StepRule(),
    output_rate: float = 50_000.0,
    steady_state_tolerance: float = 1e-3,
    initial_state: ArrayLike | None = None,
    separation: PairSeparation | None = None,
    extended_contact: bool = False,
) -> DynamicResult:
    """Integrate the 6-DOF gear model to steady state and record its response.

    Parameters
    ----------
    system : GearSystem
        Gears, bearings, damping, torque and mesh law.
    speed_rpm : float
        Driving-gear speed n_p [rev/min], > 0.
    coupling : {"table", "update"}, optional
        "table" (default): pair force from the
        :class:`~roughgear.dynamics.tables.PairForceTable` at the current
        deflection (the table scheme). "update": one-step-lagged secant stiffness from the
        :class:`~roughgear.dynamics.tables.StiffnessForceTable` at the previous step's pair
        force (``docs/model.md``, 'Force-dependent stiffness in the dynamics').
    mesh_periods_discard : int or (int, int), optional
        (minimum, maximum) mesh periods discarded as transient; an int n means exactly n.
        Default (50, 2000).
    mesh_periods_record : int, optional
        Mesh periods recorded, >= 1. Default 182 = 2 x 91: a whole number of 50 kHz samples
        at every Table 3 speed, so the record's spectrum has no leakage at k f_m.
    step_rule : StepRule, optional
        RK4 step rule.
    output_rate : float, optional
        Output sampling rate [Hz]; default 50 kHz, the experiment's (paper Sec. 3.2).
    steady_state_tolerance : float, optional
        Relative tolerance of the steady-state criterion, in (0, 0.1]. Default 1e-3.
    initial_state : array_like or None, optional
        (X, Xd), shape (12,), at t = 0 (a pair entering at A); default the static equilibrium.
    separation : PairSeparation or None, optional
        No-load separation e_j of every pair of a hunting period, from the flank deviations
        of both gears (:func:`~roughgear.dynamics.deviations.pair_separation`); t = 0 is the
        start of its mesh period 0. Table coupling only. None (default): no deviations.
    extended_contact : bool, optional
        Let the pairs just outside the nominal path touch where the deflection exceeds their
        no-load gap (note 13; table coupling only). Default False: contact confined to
        [s_A, s_E), today's model.

    Returns
    -------
    DynamicResult
        Time histories at ``output_rate`` over the recorded periods and run diagnostics.

    Raises
    ------
    ConfigError
        If an argument is out of range, ``coupling="update"`` lacks a StiffnessForceTable, the
        table cannot carry the static mesh force, or the run exceeds 2e7 output samples.
    NumericalError
        If the state becomes non-finite (names the mesh period and step).

    Notes
    -----
    Every choice of the model and the run is a numbered note of the module docstring.
    """
    plan = plan_simulation(system, speed_rpm, coupling=coupling,
                           mesh_periods_discard=mesh_periods_discard,
                           mesh_periods_record=mesh_periods_record, step_rule=step_rule,
                           output_rate=output_rate, steady_state_tolerance=steady_state_tolerance,
                           separation=separation, extended_contact=extended_contact)
    separation, contact_range = plan.separation, plan.contact_range
    speed, grid, rate, f_m = plan.speed_rpm, plan.grid, plan.output_rate, plan.mesh_frequency
    min_discard, max_discard, n_record = plan.min_discard, plan.max_discard, plan.record_periods
    n_out, per_period, tolerance, hunting = (plan.output_samples, plan.samples_per_period,
                                             plan.tolerance, plan.hunting_period)
    k_mean, mesh_damping, f_max = (plan.mean_mesh_stiffness, plan.mesh_damping,
                                   plan.highest_natural_frequency)
    t_m = 1.0 / f_m
    static = static_equilibrium(system, 0.0)
    if initial_state is None:
        y0 = static.state
    else:
        y0 = np.array(initial_state, dtype=np.float64)
        if y0.shape != (12,) or not np.all(np.isfinite(y0)):
            raise ConfigError(
                f"initial_state has shape {y0.shape}; allowed: 12 finite values (X, Xd)"
            )
    model = model_arrays(system, mesh_damping, separation, contact_range)
    status, failed, raw = _integ.integrate(
        model, grid, y0, static.pair_force,
        coupling=_integ.COUPLING_TABLE if coupling == "table" else _integ.COUPLING_UPDATE,
        min_discard=min_discard, max_discard=max_discard, record_periods=n_record,
        output_rate=rate, n_output=n_out, tolerance=tolerance,
        separations=separation is not None, steady_lag=hunting if hunting else 1,
        samples_per_period=per_period,
    )
    _check_run(status, failed, raw, speed=speed, coupling=coupling, time_step=grid.time_step,
               f_max=f_max, tolerance=tolerance, discarding=max_discard > 0)
    t0 = raw.periods_discarded * t_m
    return DynamicResult(
        time=t0 + (np.arange(n_out) + (0.5 if per_period else 0.0)) / rate,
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
        hunting_period=hunting,
        record_start_period=raw.periods_discarded % hunting if hunting else 0,
    )
