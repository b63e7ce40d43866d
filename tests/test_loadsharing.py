"""The one load-sharing solve (roughgear.loadsharing): sum_j c_j F_j(s_j, delta - e_j) = F.

The three callers (mesh tables, quasi-static statics, loaded transmission error) pin their
own numbers in their tests; here the solver itself: its two roundings are the
per-position numpy forms they replaced, bit for bit; both node searches count alike; the
solve carries the force; separations shift the pairs and zero separations give the exact
solve to rounding.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from roughgear.gear.geometry import GearPair, gear_geometry, pair_positions
from roughgear.interpolate import interp_rows
from roughgear.loadsharing import (
    interp_rows_at,
    load_capacity,
    pair_curves,
    share_load,
    static_mesh_force,
)

from .host import assert_same, unfused_interp

GEOMETRY = gear_geometry(GearPair(35, 34, 4e-3, math.radians(25), 0.2565, 0.2596, 35e-3))


def hertz_like_table(n_s: int = 41, n_d: int = 300, *, zero_row: bool = False, exponent: float = 1.5):
    """F = c(s) delta^exponent, a smooth nonlinear law with a position-dependent stiffness
    (1.5: Hertz-like, stiffening; below 1: softening, as a rough layer in series)."""
    rng = np.random.default_rng(7)
    position = np.linspace(GEOMETRY.s_A, GEOMETRY.s_E, n_s)
    deflection = np.concatenate([[0.0], np.geomspace(1e-8, 3e-5, n_d - 1)])
    # the same force at the largest deflection for every exponent
    shape = 1.0 + 0.3 * np.sin(np.pi * (position - GEOMETRY.s_A) / (GEOMETRY.s_E - GEOMETRY.s_A))
    c = 2e16 * 3e-5 ** (1.5 - exponent) * shape
    force = c[:, None] * deflection[None, :] ** exponent * (1.0 + 1e-3 * rng.random((n_s, 1)))
    if zero_row:
        force[-1] = 0.0  # a relieved tip: the last row carries nothing
    return position, deflection, force


def curves_at(u, separation=None, dense=False, **table):
    position, deflection, force = hertz_like_table(**table)
    s, contact = pair_positions(GEOMETRY, u)
    curves = pair_curves(position, deflection, force, s, contact, separation=separation, dense=dense)
    return curves, (position, deflection, force, s, contact)


def test_static_mesh_force_is_torque_over_base_radius():
    assert static_mesh_force(250.0, 0.0634) == 250.0 / 0.0634
    torques = np.array([125.0, 250.0, 600.0])
    np.testing.assert_array_equal(static_mesh_force(torques, 0.0634), torques / 0.0634)


@pytest.mark.parametrize("dense", [False, True])
def test_interp_rounding_is_numpy_interp_per_position_and_pair(dense):
    """The mesh tables' form: numpy.interp(F, total_i, nodes) per position, then
    numpy.interp(delta, nodes, F_j) per pair, bit for bit (tests/host.py), whether the
    curves are formed first or read from the table."""
    u = np.linspace(0.0, GEOMETRY.base_pitch, 53, endpoint=False)
    curves, (position, deflection, force, s, contact) = curves_at(u, dense=dense)
    mesh_force = np.geomspace(1.0, 3e4, 40)
    shared = share_load(curves, mesh_force, rounding="interp")
    rows = [interp_rows(position, force, s[:, j]) for j in range(s.shape[1])]
    total = sum(np.where(contact[:, j, None], rows[j], 0.0) for j in range(s.shape[1]))
    exact = unfused_interp()
    for i in range(u.size):
        delta = np.interp(mesh_force, total[i], deflection)
        assert_same(shared.deflection[i], delta, exact)
        for j in range(s.shape[1]):
            expected = np.interp(delta, deflection, rows[j][i]) if contact[i, j] else np.zeros_like(delta)
            assert_same(shared.pair_force[i, :, j], expected, exact)
    np.testing.assert_allclose(shared.pair_force.sum(axis=-1), np.broadcast_to(mesh_force, (u.size, 40)),
                               rtol=1e-12)


def test_fraction_rounding_is_the_cell_inversion_of_the_whole_array():
    """The statics' form: delta_0 + (F - F_0) / (F_1 - F_0) (delta_1 - delta_0) in the cell
    F_0 < F <= F_1 of the summed curves, and the pairs read there."""
    u = np.linspace(0.0, GEOMETRY.base_pitch, 301, endpoint=False)
    curves, (position, deflection, force, s, contact) = curves_at(u, zero_row=True)
    f = 4000.0
    shared = share_load(curves, f)
    cols = interp_rows(position, force, s) * contact[..., None]
    total = cols.sum(axis=1)
    idx = np.clip((total < f).sum(axis=1) - 1, 0, deflection.size - 2)
    rows = np.arange(u.size)
    lo, hi = total[rows, idx], total[rows, idx + 1]
    d0, d1 = deflection[idx], deflection[idx + 1]
    lam = d0 + (f - lo) / np.where(hi > lo, hi - lo, 1.0) * (d1 - d0)
    np.testing.assert_array_equal(shared.deflection, lam)
    k = np.clip(np.searchsorted(deflection, lam, side="right") - 1, 0, deflection.size - 2)
    b = (lam - deflection[k]) / (deflection[k + 1] - deflection[k])
    below = np.take_along_axis(cols, k[:, None, None], axis=2)[..., 0]
    above = np.take_along_axis(cols, k[:, None, None] + 1, axis=2)[..., 0]
    np.testing.assert_array_equal(shared.pair_force, below + b[:, None] * (above - below))
    np.testing.assert_allclose(shared.pair_force.sum(axis=1), f, rtol=1e-12)


@pytest.mark.parametrize("rounding", ["fraction", "interp"])
def test_one_force_and_a_force_axis_search_alike(rounding):
    """The bisection over the nodes (one force per position) and the merge of every node
    with the forces (a force axis, in any order, with repeats) give the same deflections,
    to the bit, from the table or from the formed curves."""
    u = np.linspace(0.0, GEOMETRY.base_pitch, 37, endpoint=False)
    curves, _ = curves_at(u, zero_row=True)
    formed, _ = curves_at(u, zero_row=True, dense=True)
    forces = np.array([4000.0, 0.5, 10.0, 2.9e4, 999.0, 10.0])
    along = share_load(formed, forces, rounding=rounding)
    for k, f in enumerate(forces):
        one = share_load(curves, f, rounding=rounding)
        np.testing.assert_array_equal(along.deflection[:, k], one.deflection)
        np.testing.assert_array_equal(along.pair_force[:, k], one.pair_force)


def test_a_force_on_a_node_gives_the_node():
    """Where the mesh force equals the summed curves at a node, both roundings give that node."""
    u = np.array([0.1 * GEOMETRY.base_pitch])
    curves, _ = curves_at(u)
    node = 123
    f = float(mesh_force_at_node(curves, node))
    for rounding in ("fraction", "interp"):
        delta = share_load(curves, f, rounding=rounding).deflection[0]
        assert delta == pytest.approx(curves.deflection[node], rel=1e-15)
    assert share_load(curves, np.array([f]), rounding="interp").deflection[0, 0] == curves.deflection[node]


def mesh_force_at_node(curves, node):
    from roughgear.loadsharing import _node_force

    return _node_force(curves, np.array([node]), 0)[0]


def test_separations_shift_each_pair_and_zero_separations_give_the_exact_solve():
    u = np.linspace(0.0, GEOMETRY.base_pitch, 24, endpoint=False)
    exact, (position, deflection, force, s, contact) = curves_at(u)
    zero = pair_curves(position, deflection, force, s, contact, separation=np.zeros((3,) + s.shape))
    f = 5000.0
    plain = share_load(exact, f)
    shifted = share_load(zero, f)
    assert shifted.deflection.shape == (3, u.size)
    np.testing.assert_allclose(shifted.deflection, np.broadcast_to(plain.deflection, (3, u.size)), rtol=1e-12)
    # a separation of the second pair by much more than the deflection unloads it exactly
    e = np.zeros(s.shape)
    e[:, 1] = 1e-3
    apart = share_load(pair_curves(position, deflection, force, s, contact, separation=e), f)
    assert np.all(apart.pair_force[:, 1] == 0.0)
    single = contact[:, 0] & ~contact[:, 1]
    np.testing.assert_allclose(apart.deflection[single], plain.deflection[single], rtol=1e-12)
    np.testing.assert_allclose(apart.pair_force.sum(axis=-1), f, rtol=1e-12)
    # the capacity of the bracket: the pairs at their last node past the largest separation
    lifted = pair_curves(position, deflection, force, s, contact, separation=e)
    assert np.all(load_capacity(lifted) >= load_capacity(exact))


def test_interp_rows_at_is_numpy_interp_of_the_interpolated_rows():
    rng = np.random.default_rng(11)
    grid = np.linspace(0.0, 1.0, 30)
    xp = np.concatenate([[0.0], np.geomspace(1e-3, 10.0, 99)])
    rows = np.cumsum(rng.random((30, 100)), axis=1)
    at = rng.uniform(-0.1, 1.1, (7, 3))
    x = rng.uniform(-1.0, 12.0, (7, 3, 50))
    x[0, 0, :3] = xp[[0, 5, 99]]  # on nodes, at both ends
    got = interp_rows_at(x, xp, grid, rows, at)
    table = interp_rows(grid, rows, at)
    expected = np.stack([[np.interp(x[i, j], xp, table[i, j]) for j in range(3)] for i in range(7)])
    assert_same(got, expected, unfused_interp())


def test_a_solve_that_does_not_converge_is_an_error_not_a_result(monkeypatch):
    import roughgear.loadsharing as loadsharing
    from roughgear.errors import NumericalError

    def total(x, index):
        return 1e9 * x ** 3  # smooth, so the secant needs several evaluations

    target = np.array([5.0])
    lo, hi = np.zeros(1), np.full(1, 1e-2)
    assert loadsharing._regula_falsi(total, target, lo.copy(), hi.copy())[0] == pytest.approx(
        (5.0 / 1e9) ** (1 / 3), rel=1e-12)
    monkeypatch.setattr(loadsharing, "_MAX_ITERATIONS", 2)
    with pytest.raises(NumericalError, match="did not converge in 2 evaluations"):
        loadsharing._regula_falsi(total, target, lo.copy(), hi.copy())


def _illinois_every_element(curves, target, rounding):
    """The separations' solve with every element stepped to the last one (the form the
    solver replaced), its bookkeeping one element at a time in Python floats, written out
    from the docstring: the secant of the bracket, a bisection where the secant leaves it,
    Illinois halving of the residual of an end kept twice running, an element kept once its
    residual is within 1e-13 of its force or its bracket four doubles wide. Returns the
    deflections and the number of elements evaluated."""
    from roughgear.loadsharing import _MAX_ITERATIONS, _bracket, _mesh_force, _trailing

    extra = target.ndim
    shape = curves.shape + target.shape
    low, high = (np.broadcast_to(_trailing(v, extra), shape).reshape(-1) for v in _bracket(curves))
    goal = np.broadcast_to(target, shape).reshape(-1)

    def residuals(x):
        return (_mesh_force(curves, np.reshape(x, shape), extra, rounding).reshape(-1) - goal).tolist()

    state = []
    for lo, hi, r_lo, r_hi, g in zip(low.tolist(), high.tolist(), residuals(low), residuals(high), goal):
        wide = hi - lo > 4.0 * float(np.spacing(hi))
        state.append({"lo": lo, "hi": hi, "r_lo": r_lo, "r_hi": r_hi, "x": hi, "last": 0,
                      "open": abs(r_hi) > 1e-13 * abs(g) and wide})
    evaluations = 2 * len(state)
    for _ in range(_MAX_ITERATIONS):
        if not any(element["open"] for element in state):
            break
        trial = []
        for element in state:
            lo, hi, r_lo, r_hi = element["lo"], element["hi"], element["r_lo"], element["r_hi"]
            # (numpy's division by zero gives an infinity or NaN: the bisection, as here)
            x = lo - r_lo * (hi - lo) / (r_hi - r_lo) if element["open"] and r_hi != r_lo else math.nan
            trial.append(x if lo < x < hi else lo + 0.5 * (hi - lo))
        evaluations += len(state)
        for element, x, r, g in zip(state, trial, residuals(trial), goal):
            if not element["open"]:
                continue
            if abs(r) <= 1e-13 * abs(g):
                element.update(x=x, open=False)
                continue
            if r < 0.0:
                if element["last"] == -1:
                    element["r_hi"] *= 0.5
                element.update(lo=x, r_lo=r, last=-1)
            else:
                if element["last"] == 1:
                    element["r_lo"] *= 0.5
                element.update(hi=x, r_hi=r, last=1)
            element["x"] = element["hi"]
            element["open"] = element["hi"] - element["lo"] > 4.0 * float(np.spacing(element["hi"]))
    unresolved = sum(element["open"] and abs(element["r_hi"]) > 1e-9 * abs(g) for element, g in zip(state, goal))
    return np.reshape([element["x"] for element in state], shape), evaluations, unresolved


#: separations of the comparison: 30 mesh periods of each pair's own gaps, one row of them
#: for every position, one gap per position for all pairs
_GAPS = {
    "periods": lambda rng, s: rng.uniform(0.0, 6e-6, (30, 1, s.shape[-1])) * (1.0 + 0.2 * rng.random((30,) + s.shape)),
    "one row": lambda rng, s: rng.uniform(0.0, 6e-6, (1,) + s.shape),
    "per position": lambda rng, s: rng.uniform(0.0, 6e-6, (s.shape[0], 1)),
}


@pytest.mark.parametrize("rounding", ["fraction", "interp"])
@pytest.mark.parametrize("dense", [False, True])
@pytest.mark.parametrize("exponent", [1.5, 0.7])
@pytest.mark.parametrize("gaps", list(_GAPS))
def test_the_solve_with_separations_steps_only_the_open_solves_and_equals_stepping_all(rounding, dense, exponent,
                                                                                       gaps, monkeypatch):
    from roughgear import loadsharing

    u = np.linspace(0.0, GEOMETRY.base_pitch, 40, endpoint=False)
    s, _ = pair_positions(GEOMETRY, u)
    # gaps up to 6 um, so the kinks fall between the table's nodes
    curves, _ = curves_at(u, separation=_GAPS[gaps](np.random.default_rng(3), s), dense=dense, exponent=exponent)
    # the last force is the least capacity: that element is closed before the first step
    forces = np.array([800.0, 3000.0, 9000.0, float(load_capacity(curves, rounding=rounding).min())])
    evaluated = []
    solve = loadsharing._regula_falsi

    def counting(total, target, lo, hi):
        def counted(x, index):
            evaluated.append(index.size)
            return total(x, index)
        return solve(counted, target, lo, hi)

    monkeypatch.setattr(loadsharing, "_regula_falsi", counting)
    got = share_load(curves, forces, rounding=rounding).deflection
    want, every, _ = _illinois_every_element(curves, forces, rounding)
    np.testing.assert_array_equal(got, want)
    assert got.shape == curves.shape + forces.shape
    # the same steps on fewer elements: the open ones only
    assert sum(evaluated) < 0.8 * every, (sum(evaluated), every)
    # one force (no force axis)
    one = share_load(curves, 3000.0, rounding=rounding).deflection
    np.testing.assert_array_equal(one, _illinois_every_element(curves, np.asarray(3000.0), rounding)[0])


def test_the_solve_with_stacked_laws_and_too_few_evaluations_counts_the_open_solves(monkeypatch):
    """Two laws stacked on the table's position axis, each pair on its own (row_offset);
    with three evaluations allowed, the error counts what the reference leaves open."""
    from roughgear import loadsharing
    from roughgear.errors import NumericalError

    u = np.linspace(0.0, GEOMETRY.base_pitch, 24, endpoint=False)
    s, contact = pair_positions(GEOMETRY, u)
    position, deflection, force = hertz_like_table(exponent=0.7)
    stacked = np.concatenate([force, 1.3 * force])
    offset = np.where(np.arange(s.shape[-1]) % 2 == 1, position.size, 0)
    gaps = np.random.default_rng(5).uniform(0.0, 4e-6, (6, 1, s.shape[-1]))
    curves = pair_curves(position, deflection, stacked, s, contact, separation=gaps, row_offset=offset)
    forces = np.array([1500.0, 6000.0])
    np.testing.assert_array_equal(share_load(curves, forces).deflection,
                                  _illinois_every_element(curves, forces, "fraction")[0])
    # one candidate whose separation has three values (the pair axis broadcast): three pairs
    one = pair_curves(position, deflection, force, s[:, :1], contact[:, :1], separation=gaps[..., :3] + 1e-7)
    np.testing.assert_array_equal(share_load(one, forces).deflection,
                                  _illinois_every_element(one, forces, "fraction")[0])
    monkeypatch.setattr(loadsharing, "_MAX_ITERATIONS", 3)
    _, _, unresolved = _illinois_every_element(curves, forces, "fraction")
    assert unresolved > 0
    with pytest.raises(NumericalError, match=rf"load sharing: {unresolved} of {6 * u.size * 2} solves did not converge"):
        share_load(curves, forces)
