"""Time integration of the 6-DOF gear model: closed forms, conservation, limits, convergence.

Runs are short (tens of mesh periods) so that the whole file, numba compilation included,
stays within a few seconds once the kernel is cached. Tolerances are justified next to each
assertion.
"""

from __future__ import annotations

import logging
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from roughgear.dynamics import (
    GearSystem,
    StepRule,
    harmonic_amplitudes,
    linear_pair_force_table,
    natural_frequencies,
    quasi_static_mesh,
    rms,
    secant_stiffness_table,
    simulate,
    static_equilibrium,
    total_energy,
)
from roughgear.dynamics import integrator as integ
from roughgear.dynamics import simulation
from roughgear.errors import NumericalError

from .test_model import (
    GEOMETRY,
    TORQUE,
    analytic_quasi_static,
    hertz_table,
    pair_stiffness_profile,
    profile_linear_table,
    ramp_linear_table,
    system,
)

F0 = TORQUE / GEOMETRY.driving.base_radius


def undamped(table, **kw) -> GearSystem:
    return system(table, bearing_damping_ratio=0.0, mesh_damping_ratio=0.0, **kw)


def time_since_switch(result) -> np.ndarray:
    """Time since the last pair entry (u = 0) or exit (u = u_exit) at each sample [s]."""
    phase = (result.time - result.time[0]) * result.mesh_frequency
    phase = phase - np.floor(phase + 1e-9)
    exit_phase = GEOMETRY.contact_ratio - math.floor(GEOMETRY.contact_ratio)
    since = np.where(phase >= exit_phase, phase - exit_phase, phase)
    return np.maximum(since, 0.0) / result.mesh_frequency


def distance_to_switch(result) -> np.ndarray:
    """Time to the nearest pair entry or exit, before or after each sample [s]."""
    phase = (result.time - result.time[0]) * result.mesh_frequency
    phase = phase - np.floor(phase + 1e-9)
    exit_phase = GEOMETRY.contact_ratio - math.floor(GEOMETRY.contact_ratio)
    d = np.minimum.reduce([np.abs(phase - p) for p in (0.0, exit_phase, 1.0)])
    return d / result.mesh_frequency


def test_static_state_is_preserved_at_constant_total_stiffness():
    # total stiffness constant in time: starting from the static equilibrium nothing moves
    k = 8e8
    sys_ = system(ramp_linear_table(k))
    r = simulate(sys_, 2000.0, mesh_periods_discard=0, mesh_periods_record=10)
    a_w = GEOMETRY.operating_pressure_angle
    # 1e-9: only rounding acts (the RHS residual at the start is 1e-15 of the forces)
    np.testing.assert_allclose(r.transmission_error, F0 / k, rtol=1e-9)
    np.testing.assert_allclose(r.mesh_force, F0, rtol=1e-9)
    np.testing.assert_allclose(r.mesh_stiffness, k, rtol=1e-9)
    np.testing.assert_allclose(r.displacement[:, 0], -F0 * math.cos(a_w) / 1.9e8, rtol=1e-9)
    np.testing.assert_allclose(r.displacement[:, 4], F0 * math.sin(a_w) / 1.9e8, rtol=1e-9)
    assert np.max(np.abs(r.acceleration[:, :2])) < 1e-6  # vs ~1e3 m/s^2 of the forces / mass


def test_torsional_mode_frequency_with_rigid_bearings():
    k = 8e8
    sys_ = undamped(ramp_linear_table(k), bearing_stiffness=1e13)
    st = static_equilibrium(sys_)
    y0 = st.state.copy()
    me, dq = sys_.equivalent_mass, 1e-7  # perturb along the torsional mode only
    y0[2] -= dq * me * GEOMETRY.driving.base_radius / sys_.inertia_driving
    y0[5] -= dq * me * GEOMETRY.driven.base_radius / sys_.inertia_driven
    r = simulate(sys_, 2000.0, mesh_periods_discard=0, mesh_periods_record=24,
                 output_rate=1e6, initial_state=y0)
    x = r.transmission_error - st.transmission_error
    i = np.nonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))[0]
    crossing = r.time[i] - x[i] * (r.time[i + 1] - r.time[i]) / (x[i + 1] - x[i])
    measured = (crossing.size - 1) / (crossing[-1] - crossing[0])
    expected = math.sqrt(k / me) / (2.0 * math.pi)
    # 0.5 % (brief); bearings at 1e13 N/m shift it by ~k/k_b = 1e-4, zero-crossing timing by
    # linear interpolation at 1 MHz is good to ~1e-5 over ~90 cycles
    assert crossing.size > 80
    assert measured == pytest.approx(expected, rel=5e-3)
    assert measured == pytest.approx(expected, rel=3e-4)  # what it actually achieves


def test_energy_is_conserved_without_damping_and_not_with_time_varying_stiffness():
    k = 8e8
    sys_ = undamped(ramp_linear_table(k))
    st = static_equilibrium(sys_)
    y0 = st.state.copy()
    y0[6:] = [2e-3, -3e-3, 0.05, 2.5e-3, 1.5e-3, -0.04]  # a few % of the static deflection
    rule = StepRule(steps_per_mesh_period=2000)  # RK4 energy error per step ~ (w dt)^6 / 72
    r = simulate(sys_, 2000.0, mesh_periods_discard=0, mesh_periods_record=100,
                 step_rule=rule, initial_state=y0)
    assert not r.contact_lost.any()
    e_static = total_energy(sys_, st.state, 0.0)
    e_start = total_energy(sys_, r.state_record_start, 0.0)
    e_end = total_energy(sys_, r.state_end, 0.0)
    vibration = e_start - e_static
    assert vibration > 0.0
    # 1e-6 of the vibrational energy (brief); RK4 with w_max dt = 0.018 loses ~1e-8
    assert abs(e_end - e_start) < 1e-6 * vibration
    # the rigid-body momentum v^T M Xd is an invariant of both the model and RK4
    v = sys_.rigid_body_mode
    p0 = float(v @ (sys_.mass_vector * y0[6:]))
    p_out = r.velocity @ (sys_.mass_vector * v)
    assert np.max(np.abs(p_out - p0)) < 1e-9 * abs(p0)
    # control: with a time-varying mesh stiffness (1 <-> 2 pairs) the mesh does work and
    # the same check fails by orders of magnitude, so the test above can fail
    pos = np.linspace(GEOMETRY.s_A, GEOMETRY.s_E, 11)
    tv = undamped(linear_pair_force_table(pos, np.full(pos.size, k / 1.5), 40e-6))
    st_tv = static_equilibrium(tv)
    y_tv = st_tv.state.copy()
    y_tv[6:] = y0[6:]
    r_tv = simulate(tv, 2000.0, mesh_periods_discard=0, mesh_periods_record=5,
                    step_rule=rule, initial_state=y_tv)
    e0 = total_energy(tv, r_tv.state_record_start, 0.0)
    e1 = total_energy(tv, r_tv.state_end, 0.0)
    assert abs(e1 - e0) > 1e-2 * (e0 - total_energy(tv, st_tv.state, 0.0))


def test_rigid_body_momentum_stays_zero_from_the_static_start():
    sys_ = system(hertz_table())
    r = simulate(sys_, 1600.0, mesh_periods_discard=(10, 10), mesh_periods_record=20)
    v = sys_.rigid_body_mode
    momentum = r.velocity @ (sys_.mass_vector * v)
    # against the momentum scale of the vibration itself, I_p |theta_p dot| R_bg
    scale = np.max(np.abs(r.velocity[:, 2])) * sys_.inertia_driving * GEOMETRY.driven.base_radius
    assert np.max(np.abs(momentum)) < 1e-10 * scale


def test_quasi_static_limit_at_10_rpm():
    sys_ = system(hertz_table())
    r = simulate(sys_, 10.0, mesh_periods_discard=(2, 10), mesh_periods_record=1)
    assert r.steady_state_reached
    # exclude four decay times 1/(zeta 2 pi f) of the slowest elastic mode after each pair
    # entry and exit: there the stiffness jumps and the response rings (a real transient,
    # not a quasi-static state); that leaves ~85 % of the mesh period
    f_low = natural_frequencies(sys_)[1]
    window = 4.0 / (0.05 * 2.0 * math.pi * f_low)
    keep = time_since_switch(r) > window
    assert keep.mean() > 0.8
    idx = np.nonzero(keep)[0][::40]  # ~180 samples spread over the period
    phase = (r.time[idx] - r.time[0]) * r.mesh_frequency
    u = (phase - np.floor(phase + 1e-9)) * GEOMETRY.base_pitch
    expected = np.array([analytic_quasi_static(ui, F0)[1] for ui in u])
    # 0.5 % (the quasi-static test of docs/model.md); the table (0.05 um deflection grid)
    # is good to ~1e-4
    np.testing.assert_allclose(r.mesh_stiffness[idx], expected, rtol=5e-3)
    np.testing.assert_allclose(r.mesh_stiffness[idx], expected, rtol=1e-3)
    # and the model's own quasi-static solution
    qs = quasi_static_mesh(sys_, u)
    np.testing.assert_allclose(r.mesh_stiffness[idx], qs.mesh_stiffness, rtol=1e-3)
    np.testing.assert_allclose(r.mesh_force[keep], F0, rtol=1e-3)


def test_halving_the_step_changes_the_rms_by_less_than_half_a_percent():
    sys_ = system(hertz_table())
    runs = [
        simulate(sys_, 2000.0, mesh_periods_discard=40, mesh_periods_record=14, step_rule=rule)
        for rule in (StepRule(), StepRule(steps_per_mesh_period=200, stability_factor=0.025))
    ]
    assert runs[1].steps_per_mesh_period > 1.9 * runs[0].steps_per_mesh_period
    for name in ("x_driving", "y_driving", "theta_driving"):
        coarse, fine = rms(runs[0].dof(name)), rms(runs[1].dof(name))
        assert fine == pytest.approx(coarse, rel=5e-3)  # brief: < 0.5 % (achieved ~2e-4)
    fluct = [rms(r.mesh_force - r.mesh_force.mean()) for r in runs]
    assert fluct[1] == pytest.approx(fluct[0], rel=5e-3)


@pytest.mark.parametrize("speed", [1000.0, 1300.0, 1600.0, 2000.0])
def test_outputs_finite_and_consistent(speed):
    sys_ = system(hertz_table())
    r = simulate(sys_, speed, mesh_periods_discard=(20, 200), mesh_periods_record=14)
    for arr in (r.acceleration, r.displacement, r.velocity, r.mesh_force, r.transmission_error,
                r.mesh_stiffness, r.mesh_stiffness_secant):
        assert np.all(np.isfinite(arr))
    t_m = 1.0 / r.mesh_frequency
    assert r.mesh_frequency == pytest.approx(35 * speed / 60.0, rel=1e-14)
    assert r.time[0] == pytest.approx(r.periods_discarded * t_m, rel=1e-12)
    assert r.time.size == math.ceil(14 * r.output_rate / r.mesh_frequency - 1e-9)
    assert np.allclose(np.diff(r.time), 1.0 / r.output_rate)
    assert r.time_step <= min(t_m / 100, 0.05 / r.highest_natural_frequency) * (1 + 1e-12)
    assert r.steps_per_mesh_period * r.time_step >= t_m * (1 - 1e-12)
    assert set(np.unique(r.pairs_in_contact)) == {1, 2}
    assert not r.contact_lost.any() and r.contact_loss_steps == 0
    # the mean of the dynamic mesh force is the static one (the torques balance)
    assert r.mesh_force.mean() == pytest.approx(F0, rel=2e-3)
    # the accelerations obey the equations of motion at each sample (the evaluation is the
    # same compiled code as compiled_rhs)
    arrays = simulation.model_arrays(sys_, r.mesh_damping)
    for i in (0, r.time.size // 3, r.time.size - 1):
        phase = r.time[i] * r.mesh_frequency
        u = (phase - math.floor(phase + 1e-9)) * GEOMETRY.base_pitch
        d, f, _ = integ.compiled_rhs(arrays, np.concatenate([r.displacement[i], r.velocity[i]]),
                                       u, int(r.pairs_in_contact[i]))
        np.testing.assert_allclose(d[6:], r.acceleration[i], rtol=1e-9, atol=1e-9)
        assert f == pytest.approx(r.mesh_force[i], rel=1e-12)


def test_accelerations_match_the_derivative_of_the_velocity():
    # the output accelerations come from the equations of motion; the output velocities from
    # the Hermite interpolant; both must agree where the motion is smooth
    sys_ = system(hertz_table())
    r = simulate(sys_, 2000.0, mesh_periods_discard=30, mesh_periods_record=4, output_rate=2e6)
    dt = 1.0 / r.output_rate
    numeric = (r.velocity[2:, 0] - r.velocity[:-2, 0]) / (2 * dt)
    keep = distance_to_switch(r)[1:-1] > 3 * dt
    scale = np.max(np.abs(r.acceleration[:, 0]))
    # the Hermite velocity is the integral of a cubic fit of the acceleration over an 8.5 us
    # step: its derivative is good to ~(w dt)^2 / 12 ~ 1 % of the amplitude at 5.7 kHz
    assert np.max(np.abs(numeric[keep] - r.acceleration[1:-1, 0][keep])) < 0.03 * scale
    assert np.sqrt(np.mean((numeric[keep] - r.acceleration[1:-1, 0][keep]) ** 2)) < 0.01 * scale


def test_compiled_rhs_matches_the_python_reference():
    sys_ = system(hertz_table())
    arrays = simulation.model_arrays(sys_, 3000.0)
    t_m = 60.0 / (35 * 1000.0)
    ref = integ.ReferenceRightHandSide(arrays, t_m)
    st = static_equilibrium(sys_).state
    rng = np.random.default_rng(7)
    n_exit = GEOMETRY.contact_ratio - 1.0
    for _ in range(30):
        phase = rng.uniform(0.0, 1.0)
        y = st * (1.0 + 0.3 * rng.normal(size=12))
        y[6:] = rng.normal(size=6) * [1e-3, 1e-3, 2e-2, 1e-3, 1e-3, 2e-2]
        pairs = 2 if phase < n_exit else 1
        d, _, _ = integ.compiled_rhs(arrays, y, phase * GEOMETRY.base_pitch, pairs)
        d_ref = np.array(ref(phase * t_m, y))
        np.testing.assert_allclose(d, d_ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(d_ref)))


def test_simulation_matches_an_independent_scipy_integration():
    sys_ = system(hertz_table())
    r = simulate(sys_, 2000.0, mesh_periods_discard=0, mesh_periods_record=3, output_rate=2e5,
                 step_rule=StepRule(steps_per_mesh_period=800))
    arrays = simulation.model_arrays(sys_, r.mesh_damping)
    t_m = 1.0 / r.mesh_frequency
    ref = integ.ReferenceRightHandSide(arrays, t_m)
    y0 = static_equilibrium(sys_).state
    scale = np.concatenate([np.abs(y0[:6]), np.abs(y0[:6]) * 3e4])
    sol = solve_ivp(ref, (0.0, 3 * t_m), y0, method="DOP853", t_eval=r.time, rtol=1e-11,
                    atol=1e-11 * scale, max_step=t_m / 100)
    lam_ref = sys_.coupling_vector @ sol.y[:6]
    # 1e-5 of the deflection: both integrations are converged far below that
    np.testing.assert_allclose(r.transmission_error, lam_ref, rtol=0, atol=1e-5 * lam_ref.max())
    np.testing.assert_allclose(r.displacement[:, 0], sol.y[0], rtol=0,
                               atol=1e-5 * np.max(np.abs(sol.y[0])))


def test_update_coupling_equals_table_coupling_for_a_linear_law():
    table = profile_linear_table()
    sec = secant_stiffness_table(table, np.geomspace(1.0, 1.2e4, 30))
    sys_ = system(table, stiffness_force=sec)
    args = {"mesh_periods_discard": 3, "mesh_periods_record": 2}
    a = simulate(sys_, 100.0, coupling="table", **args)
    b = simulate(sys_, 100.0, coupling="update", **args)
    assert b.coupling == "update"
    # a linear law has a force-independent secant: the lag changes nothing, only rounding
    np.testing.assert_allclose(b.transmission_error, a.transmission_error, rtol=1e-9)
    np.testing.assert_allclose(b.mesh_force, a.mesh_force, rtol=1e-9)
    np.testing.assert_allclose(b.mesh_stiffness_secant, a.mesh_stiffness_secant, rtol=1e-9)
    assert rms(b.dof("x_driving")) == pytest.approx(rms(a.dof("x_driving")), rel=1e-6)


def test_update_coupling_approaches_table_coupling_for_a_hertz_law_at_low_speed():
    table = hertz_table()
    sec = secant_stiffness_table(table, np.geomspace(1.0, 1.1e4, 400))
    sys_ = system(table, stiffness_force=sec)
    args = {"mesh_periods_discard": 3, "mesh_periods_record": 1}
    a = simulate(sys_, 10.0, coupling="table", **args)
    b = simulate(sys_, 10.0, coupling="update", **args)
    # away from the pair entry (where the lagged scheme restarts the entering pair at the
    # smallest tabulated force) the lag is ~1 step of a slow quasi-static change: the
    # secant stiffness agrees to the secant table's interpolation error (~1e-4)
    keep = time_since_switch(a) > 5e-3
    np.testing.assert_allclose(b.mesh_stiffness_secant[keep], a.mesh_stiffness_secant[keep],
                               rtol=1e-3)
    np.testing.assert_allclose(b.transmission_error[keep], a.transmission_error[keep], rtol=1e-3)


def test_contact_loss_gives_zero_force_and_is_counted():
    # light load at the main resonance (f_m at the mesh mode): the teeth separate
    sys_ = GearSystem(geometry=GEOMETRY, pair_force=profile_linear_table(), torque_driving=50.0)
    speed = natural_frequencies(sys_)[-1] * 60.0 / 35.0
    r = simulate(sys_, speed, mesh_periods_discard=(50, 300), mesh_periods_record=20)
    assert r.contact_loss_steps > 0 and r.contact_lost.any()
    assert np.all(r.mesh_force >= 0.0)
    assert np.all(r.mesh_force[r.contact_lost] == 0.0)
    lost_geometrically = r.transmission_error <= 0.0
    assert np.all(r.contact_lost[lost_geometrically])
    assert np.all(r.mesh_stiffness[lost_geometrically] == 0.0)


def test_contact_loss_is_a_line_of_the_run_s_log_and_one_count_of_the_job_s(tmp_path, capsys):
    """Contact loss is a regime (the teeth separate), not a fault: each run says it at INFO in
    the job's log, and a job of many runs (a map part has hundreds) says on the terminal
    once how many runs it happened in, beside the warnings that are faults."""
    from roughgear.scripting import script_logging

    sys_ = GearSystem(geometry=GEOMETRY, pair_force=profile_linear_table(), torque_driving=50.0)
    speed = natural_frequencies(sys_)[-1] * 60.0 / 35.0
    log = tmp_path / "job.log"
    root = logging.getLogger()
    before = (root.handlers[:], root.level)
    with script_logging(str(log)):
        for _ in range(2):
            assert simulate(sys_, speed, mesh_periods_discard=(50, 300), mesh_periods_record=20).contact_loss_steps
        simulate(sys_, 2000.0, mesh_periods_discard=(1, 2), mesh_periods_record=1)  # a fault: no steady state
    # the caller's logging as it was: its own handlers (pytest's), open, and its level
    assert (root.handlers, root.level) == before
    terminal = capsys.readouterr().err.splitlines()
    assert not [line for line in terminal if " INFO " in line or "simulate: contact lost" in line], terminal
    terminal = [line for line in terminal if " WARNING " in line]
    assert len(terminal) == 2, terminal
    assert "steady-state" in terminal[0]
    assert terminal[1].endswith(f"contact lost (the teeth separated) at some recorded steps in 2 runs of this "
                                f"job (each run in {log})")
    lines = log.read_text().splitlines()
    assert sum(" INFO simulate: contact lost at " in line for line in lines) == 2
    assert lines[-1] == next(line for line in lines if " WARNING contact lost" in line)


def test_a_failed_job_still_says_its_tally_and_leaves_the_caller_s_handlers_open(tmp_path, capsys):
    from roughgear.errors import TALLY
    from roughgear.scripting import script_logging

    mine = logging.FileHandler(tmp_path / "caller.log", mode="w")
    root = logging.getLogger()
    root.addHandler(mine)
    try:
        with pytest.raises(RuntimeError), script_logging(str(tmp_path / "job.log")) as log:
            log.info("a run", extra={TALLY: "something of a run"})
            raise RuntimeError("the job failed")
        logging.getLogger("roughgear").warning("after the job")
    finally:
        root.removeHandler(mine)
        mine.close()
    terminal = capsys.readouterr().err
    assert "job failed" in terminal and "something of a run in 1 run of this job" in terminal
    assert "after the job" in (tmp_path / "caller.log").read_text()


def test_steady_state_criterion():
    sys_ = system(hertz_table())
    r = simulate(sys_, 2000.0, mesh_periods_discard=(50, 2000), mesh_periods_record=7)
    assert r.steady_state_reached and 50 <= r.periods_discarded < 2000
    change = np.abs(np.diff(r.discard_rms, axis=0)) / r.discard_rms[:-1]
    assert np.all(change[-2:] <= 1e-3 + 1e-9)
    # the criterion can fail: three periods are not enough after the start-up transient
    r3 = simulate(sys_, 2000.0, mesh_periods_discard=(0, 3), mesh_periods_record=7)
    assert not r3.steady_state_reached and r3.periods_discarded == 3


def test_steady_state_failure_is_logged(caplog):
    sys_ = system(hertz_table())
    with caplog.at_level(logging.WARNING, logger="roughgear.dynamics.simulation"):
        simulate(sys_, 2000.0, mesh_periods_discard=(1, 2), mesh_periods_record=1)
    assert any("steady-state" in rec.getMessage() for rec in caplog.records)


def test_record_window_gives_leakage_free_harmonics():
    sys_ = system(hertz_table())
    r = simulate(sys_, 2000.0, mesh_periods_discard=(50, 2000))  # default 182 periods
    assert r.time.size == 7800  # 182 T_m at 50 kHz exactly
    a = r.dof("x_driving")
    amp = harmonic_amplitudes(a, r.output_rate, r.mesh_frequency)
    # steady state is T_m-periodic: the first and the second half give the same harmonics
    half = r.time.size // 2
    amp1 = harmonic_amplitudes(a[:half], r.output_rate, r.mesh_frequency)
    amp2 = harmonic_amplitudes(a[half:], r.output_rate, r.mesh_frequency)
    np.testing.assert_allclose(amp1, amp2, rtol=2e-3)
    np.testing.assert_allclose(amp, amp1, rtol=2e-3)
    assert amp[0] > 0.0


def test_unstable_step_raises_numerical_error(monkeypatch):
    sys_ = system(profile_linear_table(), bearing_stiffness=1e10)
    # pretend the system had no high modes: the step becomes ~T_m / 11 = 160 us at 1000 rpm,
    # and the 9 kHz bearing modes have omega dt = 9 > 2.83, far outside RK4's stability
    # region (the mesh alone would not overflow: contact loss bounds its force)
    monkeypatch.setattr(simulation, "natural_frequencies", lambda s, k=None: np.array([0.0, 1.0]))
    with pytest.raises(NumericalError, match="non-finite"):
        simulate(sys_, 1000.0, mesh_periods_discard=0, mesh_periods_record=200,
                 step_rule=StepRule(steps_per_mesh_period=10))


def test_non_uniform_table_grids_give_the_same_result():
    # the same law on a non-uniform deflection grid (uniform plus one extra node): the
    # binary-search path must give the uniform path's answer to interpolation accuracy
    table = profile_linear_table()
    pos = table.position
    dfl = np.array([0.0, 1e-6, 20e-6, 40e-6])
    other = linear_pair_force_table(pos, pair_stiffness_profile(pos), 40e-6)
    nonuni = type(table)(pos, dfl, pair_stiffness_profile(pos)[:, None] * dfl[None, :])
    a = simulate(system(other), 1600.0, mesh_periods_discard=20, mesh_periods_record=7)
    b = simulate(system(nonuni), 1600.0, mesh_periods_discard=20, mesh_periods_record=7)
    np.testing.assert_allclose(b.acceleration, a.acceleration, rtol=1e-9,
                               atol=1e-9 * np.max(np.abs(a.acceleration)))


def test_dynamic_factor_is_one_without_mesh_stiffness_variation_or_deviations():
    # constant total stiffness, no separations: the mesh force stays the static one, so the
    # largest and the least dynamic force over the static are 1 (only rounding acts)
    from roughgear.dynamics.run import unloaded_pair_samples
    from roughgear.dynamics.signals import mesh_force_factors

    sys_ = system(ramp_linear_table(8e8))
    r = simulate(sys_, 2000.0, mesh_periods_discard=0, mesh_periods_record=10)
    factors = mesh_force_factors(r.mesh_force, sys_.static_mesh_force, r.contact_lost,
                                 unloaded_pair_samples(r, GEOMETRY, None))
    for value in (factors.dynamic_factor, factors.dynamic_factor_p99, factors.minimum_force_ratio):
        assert abs(value - 1.0) < 1e-6
    assert factors.fraction_mesh_out_of_contact == 0.0 == factors.fraction_pair_out_of_contact
    # the parametric excitation of a varying stiffness lifts it above 1
    varying = simulate(system(profile_linear_table()), 2000.0, mesh_periods_discard=(20, 40),
                       mesh_periods_record=10)
    assert mesh_force_factors(varying.mesh_force, sys_.static_mesh_force,
                              varying.contact_lost).dynamic_factor > 1.01


def test_unloaded_pairs_are_the_pairs_of_the_separated_tooth():
    # one tooth pair (the one entering at A in mesh period 3) stands off by 2 lambda: it is
    # unloaded wherever it is on the path, in period 3 and in period 4 until it leaves at E
    import dataclasses

    from roughgear.dynamics.deviations import PairSeparation
    from roughgear.gear.mesh_cycle import hunting_period
    from roughgear.dynamics.run import unloaded_pair_samples

    sys_ = system(ramp_linear_table(8e8))
    r = simulate(sys_, 2000.0, mesh_periods_discard=0, mesh_periods_record=10)
    lam = float(np.mean(r.transmission_error))
    h = hunting_period(GEOMETRY.driving.teeth, GEOMETRY.driven.teeth)
    position = np.linspace(GEOMETRY.s_A, GEOMETRY.s_E, 5)
    separation = np.zeros((h, position.size))
    separation[3] = 2 * lam
    pairs = PairSeparation(position, separation, GEOMETRY.driving.teeth, GEOMETRY.driven.teeth)
    record = dataclasses.replace(r, transmission_error=np.full_like(r.transmission_error, lam))
    phase = record.time * record.mesh_frequency
    period, fraction = np.floor(phase + 1e-9), phase - np.floor(phase + 1e-9)
    expected = (period == 3) | ((period == 4) & (fraction < GEOMETRY.contact_ratio - 1))
    got = unloaded_pair_samples(record, GEOMETRY, pairs)
    # samples within 1e-9 of a period to the exit instant may fall either side
    near = np.abs(fraction - (GEOMETRY.contact_ratio - 1)) < 1e-6
    np.testing.assert_array_equal(got[~near], expected[~near])
    assert got.sum() > 0.1 * got.size  # periods 3 and 4 of 10
    assert not np.any(unloaded_pair_samples(record, GEOMETRY, None))
