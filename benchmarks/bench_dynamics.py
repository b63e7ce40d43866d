"""Benchmark of the dynamics stage: compiled RK4 (numba) against scipy solve_ivp (RK45).

One operating point of Table 3: the Table 1 pair at 2000 rpm and 250 N m, bearings
1.9e8 N/m, damping ratios 0.05, with a linear pair force table F = k(s) delta built from
roughgear.gear.tooth_stiffness.pair_stiffness_linear (bores 33.7 / 33.4 mm, E = 210 GPa,
nu = 0.3). Both integrate one second of simulated time from the static equilibrium
(50 discarded mesh periods, then 1117 recorded, 1167 T_m = 1.0003 s) and sample the
driving-gear accelerations at 50 kHz over the recorded periods.

The baseline is scipy.integrate.solve_ivp (RK45) on a pure-Python right-hand side of the
same model (roughgear.dynamics.integrator.ReferenceRightHandSide, Python floats and lists),
max_step = T_m, rtol = 1e-5 and atol = 1e-5 x the static displacement scale (velocities:
x 2 pi 5 kHz); its accelerations come from the same right-hand side at the output instants.
Tolerance sweep, RMS of xdd_p relative to the converged solution (compiled, 1628 steps per
T_m: 409.750 m/s^2), development machine: compiled default step -3.2e-4; RK45 rtol 1e-4
+9.2e-3 (fails 0.5 % against the compiled result), 5e-5 +2.6e-3 (passes, ratio ~240x),
3e-5 +1.2e-4 (~275x; the error changes sign near here), 1e-5 -7.0e-4 (~330x). 1e-5 is used:
the loosest decade whose error is of the compiled default's size, not a lucky cancellation.
The fast path is the best of 5 runs in one process, as the dynamics, map and Sobol jobs
run several each; the first two or three runs of a process also pay page faults for their
output arrays (measured 500-1000 faults and 10.4-11.6 ms for the first two, against 1 fault
and 9.2 ms once the allocator keeps the block; benchmarks/full_reproduction.md, "2026-12-24").
Per-tooth face laws (the helix model): the same second with the grade-6 pitch and profile
deviations of a hunting period, once with one pair law for every tooth pair and once with
each pair reading one of 64 class laws of its 55 face slices' gaps (a grade-6 helix draw,
share 0.5; roughgear.face_laws); the kernel's time per simulated second of both, in the same
run, and the forming of the 64 laws (compiled, roughgear._face_compiled) against the dense
matrix product of the interpolation weights it replaced.
Run: python benchmarks/bench_dynamics.py
"""

import math
import sys
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from roughgear.dynamics import (  # noqa: E402
    GearSystem,
    linear_pair_force_table,
    mean_mesh_stiffness,
    rms,
    simulate,
    static_equilibrium,
)
from roughgear.dynamics.integrator import ReferenceRightHandSide  # noqa: E402
from roughgear.dynamics.simulation import model_arrays  # noqa: E402
from roughgear.gear.geometry import GearPair, gear_geometry  # noqa: E402
from roughgear.gear.tooth_stiffness import pair_stiffness_linear  # noqa: E402

SPEED_RPM = 2000.0
TORQUE = 250.0
DISCARD, RECORD = 50, 1117
RATE = 50_000.0
RTOL, ATOL_SCALE = 1e-5, 1e-5


def build_system() -> GearSystem:
    geometry = gear_geometry(GearPair(35, 34, 4e-3, math.radians(25), 0.2565, 0.2596, 35e-3))
    positions = np.linspace(geometry.s_A, geometry.s_E, 201)
    stiffness = pair_stiffness_linear(
        geometry, positions, youngs_modulus=210e9, poisson_ratio=0.3,
        bore_radius_driving=33.7e-3, bore_radius_driven=33.4e-3,
    )
    table = linear_pair_force_table(positions, stiffness, 40e-6)
    return GearSystem(geometry=geometry, pair_force=table, torque_driving=TORQUE)


def compiled(system: GearSystem):
    return simulate(system, SPEED_RPM, mesh_periods_discard=DISCARD, mesh_periods_record=RECORD,
                    output_rate=RATE)


def baseline(system: GearSystem, result) -> tuple[float, float]:
    """RK45 over the same second; RMS of xdd_p and ydd_p at the same output instants."""
    k_mean = mean_mesh_stiffness(system)
    c_m = 2.0 * system.mesh_damping_ratio * math.sqrt(k_mean * system.equivalent_mass)
    rhs = ReferenceRightHandSide(model_arrays(system, c_m), 1.0 / result.mesh_frequency)
    t_m = 1.0 / result.mesh_frequency
    y0 = static_equilibrium(system).state
    scale = np.abs(y0[:6]) + 1e-12
    atol = ATOL_SCALE * np.concatenate([scale, scale * 2.0 * math.pi * 5e3])
    sol = solve_ivp(rhs, (0.0, (DISCARD + RECORD) * t_m), y0, method="RK45", t_eval=result.time,
                    rtol=RTOL, atol=atol, max_step=t_m)
    acc = np.array([rhs(t, y)[6:8] for t, y in zip(sol.t, sol.y.T)])
    return rms(acc[:, 0]), rms(acc[:, 1])


def dense_class_laws(deflection: np.ndarray, force: np.ndarray, shapes: np.ndarray) -> np.ndarray:
    """The plain baseline of the face laws' forming: (1/N) sum_i F(s, d - Q_ki) as one dense
    matrix product F [M_1 ... M_K] with the linear-interpolation weights (the numpy code
    before the compiled walk)."""
    n_d = deflection.size
    k, n = shapes.shape
    x = deflection[None, None, :] - shapes[:, :, None]
    inside = x > 0.0
    idx = np.clip(np.searchsorted(deflection, x, side="right") - 1, 0, n_d - 2)
    w = np.where(inside, (x - deflection[idx]) / (deflection[idx + 1] - deflection[idx]), 0.0)
    exact = inside & (x == deflection[idx])
    column = np.broadcast_to(np.arange(n_d)[None, None, :] + (np.arange(k) * n_d)[:, None, None], x.shape)
    share = np.where(inside, 1.0 / n, 0.0)
    rows = np.concatenate([idx[inside], idx[inside & ~exact] + 1])
    cols = np.concatenate([column[inside], column[inside & ~exact]])
    weights = np.concatenate([np.where(exact, share, share * (1.0 - w))[inside], (share * w)[inside & ~exact]])
    matrix = np.bincount(rows * (k * n_d) + cols, weights=weights, minlength=n_d * k * n_d).reshape(n_d, k * n_d)
    laws = (force @ matrix).reshape(force.shape[0], k, n_d).transpose(1, 0, 2)
    return np.ascontiguousarray(laws)


def face_law_case(system: GearSystem) -> None:
    """The kernel with and without per-tooth face laws, and the laws' forming (docstring)."""
    from roughgear.dynamics.deviations import pair_separation
    from roughgear.face_laws import face_laws, helix_gaps
    from roughgear.gear.face_load import slice_centres
    from roughgear.gear.iso1328 import draw_deviations, flank_tolerances, pair_helix
    from roughgear.separation import with_face_laws

    from dataclasses import replace

    from roughgear.dynamics import PairForceTable

    # the linear law tabulated on the mesh stage's grid (0, then 399 geometric nodes, as the
    # default study's tables): the face laws have as many nodes as the tables they come from
    base = system.pair_force
    grid = np.concatenate([[0.0], np.geomspace(8.6e-8, 8e-5, 399)])
    table = PairForceTable(position=base.position, deflection=grid,
                           force=base.force[:, -1:] / base.deflection[-1] * grid[None, :])
    system = replace(system, pair_force=table)
    geometry = system.geometry
    rng = np.random.default_rng(5)
    teeth = (geometry.driving.teeth, geometry.driven.teeth)
    drawn = [draw_deviations(rng, z, flank_tolerances(z * 4e-3, 4e-3, 35e-3, 6), fraction=0.5) for z in teeth]
    plain = pair_separation(geometry, *drawn)
    helix = pair_helix(*teeth, 4e-3, 35e-3, 6, 0.5, 0, 0)
    gaps = helix_gaps(geometry, *helix, slice_centres(geometry.pair.face_width, 55))
    laws = face_laws(table.deflection, table.force, gaps, 64)
    face = with_face_laws(plain, laws)
    shapes = laws.shape

    def run(separation):
        return simulate(system, SPEED_RPM, mesh_periods_discard=DISCARD, mesh_periods_record=RECORD,
                        output_rate=RATE, separation=separation)

    for separation in (plain, face):
        run(separation)  # compile, fault in
    simulated = (DISCARD + RECORD) / run(plain).mesh_frequency
    t_plain = best_time(lambda: run(plain), repeat=5)
    t_face = best_time(lambda: run(face), repeat=5)
    print(f"kernel with the deviations of a hunting period: one pair law {t_plain / simulated * 1e3:.1f} ms, "
          f"64 face-class laws {t_face / simulated * 1e3:.1f} ms per simulated s "
          f"({t_face / t_plain:.2f}x; table {table.force.shape} -> {laws.stacked_force.shape}, "
          f"gap error {laws.gap_error * 1e6:.2f} um)")
    d, force = table.deflection, np.asarray(table.force)
    compiled_laws = face_laws(d, force, gaps, 64).force
    dense = dense_class_laws(d, force, shapes)
    assert np.abs(compiled_laws - dense).max() <= 1e-14 * np.abs(dense).max()
    fast = best_time(lambda: face_laws(d, force, gaps, 64).stacked_tangent(d), repeat=5)
    slow = best_time(lambda: np.gradient(dense_class_laws(d, force, shapes), d, axis=-1), repeat=3)
    report("face laws, 64 classes x 55 slices", fast, slow,
           f"(classes, laws and tangents; baseline: the dense product and numpy.gradient; table {force.shape})")


def main() -> None:
    system = build_system()
    result = compiled(system)  # compile (or load the cache) before timing
    fast = best_time(lambda: compiled(system), repeat=5)
    holder = {}
    slow = best_time(lambda: holder.update(rms=baseline(system, result)), repeat=1)
    rms_fast = (rms(result.dof("x_driving")), rms(result.dof("y_driving")))
    rms_slow = holder["rms"]
    simulated = (DISCARD + RECORD) / result.mesh_frequency
    report(
        f"dynamics 6-DOF, {SPEED_RPM:g} rpm, {simulated:.4f} s simulated", fast, slow,
        note=f"({fast / simulated * 1e3:.1f} ms per simulated s, "
        f"{result.steps_per_mesh_period} steps/T_m)",
    )
    print(f"RMS xdd_p  compiled {rms_fast[0]:.4f} m/s^2   solve_ivp {rms_slow[0]:.4f} m/s^2   "
          f"rel. diff {rms_slow[0] / rms_fast[0] - 1:+.2e}")
    print(f"RMS ydd_p  compiled {rms_fast[1]:.4f} m/s^2   solve_ivp {rms_slow[1]:.4f} m/s^2   "
          f"rel. diff {rms_slow[1] / rms_fast[1] - 1:+.2e}")
    face_law_case(system)


if __name__ == "__main__":
    main()
