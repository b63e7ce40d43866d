"""Per-tooth helix deviations: the draw, the pairs' face gaps, their classes' laws, the dynamics."""

from __future__ import annotations

import numpy as np
import pytest

from roughgear.face_laws import face_laws, helix_gaps
from roughgear.gear.iso1328 import HelixDeviations, draw_helix, flank_tolerances, pair_helix, profile_range
from roughgear.separation import with_face_laws


def _uniform_law(n_s: int = 7, n_d: int = 41, step: float = 0.25e-6):
    """A monotone uniform-face law F(s, d) = k(s) d^1.5 on a uniform deflection grid."""
    d = np.arange(n_d) * step
    k = np.linspace(3e12, 5e12, n_s)
    return d, k[:, None] * d[None, :] ** 1.5


def _direct(d, force, gaps):
    """(1/N) sum_k F(s, d - e_k) at the grid nodes, each gap a multiple of the grid step."""
    step = d[1] - d[0]
    total = np.zeros_like(force)
    for e in gaps:
        shift = int(round(e / step))
        total[:, shift:] += force[:, : d.size - shift]
    return total / gaps.size


def test_with_a_class_per_shape_every_pair_reads_its_own_law_exactly():
    """Gaps on the grid: each pair's class law, shifted by its common gap, is the mean of its
    slices' shifted laws at every node (no class error)."""
    d, force = _uniform_law()
    step = d[1] - d[0]
    rng = np.random.default_rng(3)
    gaps = rng.integers(0, 8, size=(12, 5)) * step  # 12 pairs, 5 slices
    laws = face_laws(d, force, gaps, classes=64)
    assert laws.gap_error == 0.0
    for c in range(gaps.shape[0]):
        shift = int(round(laws.shift[c] / step))
        assert laws.shift[c] == pytest.approx(gaps[c].min(), abs=1e-18)
        expected = _direct(d, force, gaps[c])
        got = np.zeros_like(force)
        got[:, shift:] = laws.force[laws.row_class[c]][:, : d.size - shift]
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-9)
    # the slices' order across the face does not matter: a pair and its mirror share a class
    mirrored = face_laws(d, force, np.vstack([gaps[:1], gaps[:1, ::-1]]), classes=1)
    assert mirrored.classes == 1 and mirrored.gap_error == 0.0


def test_fewer_classes_than_shapes_bound_every_slice_gap_by_the_reported_error():
    d, force = _uniform_law()
    rng = np.random.default_rng(4)
    gaps = rng.uniform(0.0, 3e-6, size=(200, 11))
    laws = face_laws(d, force, gaps, classes=8)
    assert laws.classes == 8 and laws.row_class.shape == (200,) and laws.shape.shape == (8, 11)
    matched = np.sort(gaps, axis=1) - (laws.shift[:, None] + laws.shape[laws.row_class])
    assert np.abs(matched).max() == pytest.approx(laws.gap_error, rel=1e-12)
    assert np.sqrt(np.mean(matched**2)) == pytest.approx(laws.gap_rms, rel=1e-12)
    # each pair keeps its mean gap; each class law is that of its own shape
    np.testing.assert_allclose(matched.mean(axis=1), 0.0, atol=1e-20)
    np.testing.assert_allclose(laws.force[3], face_laws(d, force, laws.shape[3:4], classes=1).force[0], rtol=1e-15)
    assert 0.0 < laws.gap_error < 1.5e-6  # below the 3 um spread of the gaps
    again = face_laws(d, force, gaps, classes=8)  # deterministic: the same classes
    np.testing.assert_array_equal(again.row_class, laws.row_class)
    finer = face_laws(d, force, gaps, classes=64)
    assert finer.gap_error < laws.gap_error and finer.gap_rms < laws.gap_rms


def _interpolated_means(d, force, shapes):
    """(1/N) sum_i F(s, d - Q_ki) by one numpy.interp per position and slice (0 below 0)."""
    out = np.zeros((shapes.shape[0],) + force.shape)
    for k, q in enumerate(shapes):
        for row in range(force.shape[0]):
            for gap in q:
                x = d - gap
                out[k, row] += np.where(x > 0.0, np.interp(x, d, force[row]), 0.0)
        out[k] /= q.size
    return out


def _direct_classes(d, force, shapes):
    """:func:`_direct` (whole-step shifts of the table) for every class."""
    return np.stack([_direct(d, force, q) for q in shapes])


def test_the_compiled_forming_of_the_class_laws_is_a_mean_of_interpolated_slices():
    """Off-grid gaps on a non-uniform grid, gaps that land on nodes, gaps beyond the grid,
    one gap at 0 and a uniform class: the compiled walk (roughgear._face_compiled) against
    numpy.interp per slice, to 1e-15 of the largest force; the uniform class is the table."""
    from roughgear.face_laws import _shifted_means

    rng = np.random.default_rng(11)
    d = np.concatenate([[0.0], np.geomspace(5e-8, 4e-5, 120)])
    force = np.geomspace(2e12, 4e12, 9)[:, None] * d[None, :] ** 1.5
    shapes = np.sort(rng.uniform(0.0, 3e-5, (6, 13)), axis=1)
    shapes[:, 0] = 0.0
    shapes[1, 4:7] = d[[30, 31, 60]]      # gaps equal to nodes (x = d_j - Q is not a node here:
                                         # the dyadic grid below puts every x on one)
    shapes[2, -1] = 5e-5                 # a slice never in contact on this grid
    shapes[3] = 0.0                      # a uniform face
    shapes = np.sort(shapes, axis=1)
    got = _shifted_means(d, force, shapes)
    expected = _interpolated_means(d, force, shapes)
    np.testing.assert_allclose(got, expected, rtol=0.0, atol=1e-15 * force.max())
    np.testing.assert_array_equal(got[3], force)
    with pytest.raises(ValueError, match="sorted ascending"):
        _shifted_means(d, force, shapes[:, ::-1])
    # gaps that are multiples of a dyadic grid's step: every d_j - Q on a node (the exact branch)
    h = 2.0**-23
    uniform = np.arange(80) * h
    law = np.geomspace(1.0, 3.0, 5)[:, None] * (uniform[None, :] / h) ** 1.5
    on_nodes = np.sort(rng.integers(0, 30, (4, 9)), axis=1) * h
    got = _shifted_means(uniform, law, on_nodes)
    np.testing.assert_allclose(got, _interpolated_means(uniform, law, on_nodes), rtol=0.0, atol=1e-15 * law.max())
    np.testing.assert_allclose(got, _direct_classes(uniform, law, on_nodes), rtol=1e-15, atol=0.0)


@pytest.mark.parametrize("grid", ["geometric", "uniform", "three nodes"])
def test_the_compiled_tangent_is_numpys_gradient_bit_for_bit(grid):
    """FaceLaws.stacked_tangent's kernel evaluates numpy.gradient's expressions (second order
    inside and at both ends, numpy's own uniform-grid branch): the same bits."""
    from roughgear._face_compiled import gradient_coefficients, gradient_rows

    rng = np.random.default_rng(12)
    # a dyadic step: every difference of the grid equal, so numpy takes its uniform branch
    x = {"geometric": np.concatenate([[0.0], np.geomspace(1e-8, 1e-4, 299)]),
         "uniform": np.arange(64) * 2.0**-22, "three nodes": np.array([0.0, 1e-6, 3e-6])}[grid]
    rows = rng.normal(size=(50, x.size)) * 1e4
    a, b, c, step = gradient_coefficients(x)
    assert (step > 0.0) == (grid == "uniform")
    got = np.empty_like(rows)
    gradient_rows(rows, a, b, c, step, got)
    np.testing.assert_array_equal(got, np.gradient(rows, x, axis=-1, edge_order=2))
    laws = face_laws(x, np.abs(rows[:7]).cumsum(axis=1), rng.uniform(0.0, 1e-6, (5, 4)), classes=3)
    np.testing.assert_array_equal(laws.stacked_tangent(x),
                                  np.gradient(laws.stacked_force, x, axis=-1, edge_order=2))


def test_the_helix_draw_keeps_each_part_and_the_total_within_its_share():
    tolerances = flank_tolerances(0.105, 3e-3, 0.035, 7)
    helix = draw_helix(np.random.default_rng(0), 400, tolerances, fraction=0.6)
    assert np.abs(helix.slope).max() <= 0.6 * tolerances.helix_slope
    assert helix.form.max() <= 0.6 * tolerances.helix_form and helix.form.min() >= 0.0
    total = profile_range(helix.slope, helix.form, helix.form_phase, helix.form_waves)
    assert total.max() <= 0.6 * tolerances.total_helix * (1 + 1e-12)
    assert total.max() > 0.5 * tolerances.total_helix  # the share is used, not a fraction of it
    # across the face: the slope part runs from -f_Hbeta/2 to +f_Hbeta/2
    flat = HelixDeviations(slope=np.array([2e-6, 0, 0]), form=np.zeros(3), form_phase=np.zeros(3), form_waves=2)
    np.testing.assert_allclose(flat.deviation(np.array([0, 0]), np.array([0.0, 1.0])), [-1e-6, 1e-6])
    # its own stream: the pitch and profile draw of a model without helix deviations is unchanged
    a, b = pair_helix(35, 34, 3e-3, 0.035, 6, 0.5, 0, 0)
    c, _ = pair_helix(35, 34, 3e-3, 0.035, 6, 0.5, 0, 1)
    assert a.slope.shape == (35,) and b.slope.shape == (34,) and not np.allclose(a.slope, c.slope)


def test_a_pairs_gaps_are_both_teeth_helix_deviations_and_the_common_lead():
    from tests.dynamics.test_deviations import GEOMETRY, Z_G, Z_P

    rng = np.random.default_rng(2)
    p = HelixDeviations(rng.normal(0, 2e-6, Z_P), rng.uniform(0, 1e-6, Z_P), rng.uniform(0, 6, Z_P), 2)
    g = HelixDeviations(rng.normal(0, 2e-6, Z_G), rng.uniform(0, 1e-6, Z_G), rng.uniform(0, 6, Z_G), 2)
    b = GEOMETRY.pair.face_width
    z = (np.arange(5) + 0.5) * b / 5 - 0.5 * b
    lead = np.linspace(0.0, 4e-6, 5)
    gaps = helix_gaps(GEOMETRY, p, g, z, lead)
    assert gaps.shape == (Z_P * Z_G, 5)  # lcm(35, 34) tooth pairs
    zeta = z / b + 0.5
    # mesh period 36 enters with driving tooth 1 and driven tooth 2
    np.testing.assert_allclose(gaps[36], p.deviation(1, zeta) + g.deviation(2, zeta) + lead, rtol=1e-15)


def _face_separation(sep, table, spread):
    """``sep`` with face laws from seeded gaps of up to ``spread`` m across 5 slices."""
    from tests.dynamics.test_deviations import Z_G, Z_P

    gaps = np.random.default_rng(8).uniform(0.0, spread, size=(Z_P * Z_G, 5))
    return with_face_laws(sep, face_laws(table.deflection, table.force, gaps, classes=6))


def test_the_compiled_dynamics_with_face_laws_match_an_independent_scipy_integration():
    """Each pair's class law read in the kernel and in the reference right-hand side alike,
    and the face laws move the transmission error (the test can tell them apart)."""
    from roughgear.dynamics import StepRule, simulate
    from roughgear.dynamics import integrator as integ
    from roughgear.dynamics import simulation
    from tests.dynamics.test_deviations import drawn_separation, scipy_reference, varying_system

    sys_, plain_sep = varying_system(), drawn_separation()
    sep = _face_separation(plain_sep, sys_.pair_force, 6e-6)
    assert sep.face.classes == 6
    periods = 4
    args = {"mesh_periods_discard": 0, "mesh_periods_record": periods, "output_rate": 2e5,
            "step_rule": StepRule(steps_per_mesh_period=800)}
    r = simulate(sys_, 2000.0, separation=sep, **args)
    arrays = simulation.model_arrays(sys_, r.mesh_damping, sep)
    assert arrays.table_force.shape[0] == 6 * sys_.pair_force.position.size
    ref, _, lam_ref = scipy_reference(sys_, arrays, r.mesh_frequency, r.time, periods)
    np.testing.assert_allclose(r.transmission_error, lam_ref, rtol=0, atol=1e-5 * np.abs(lam_ref).max())
    without = simulate(sys_, 2000.0, separation=plain_sep, **args)
    assert np.max(np.abs(r.transmission_error - without.transmission_error)) > 1e-2 * np.abs(lam_ref).max()
    k = 123
    period = int(np.floor(r.time[k] * r.mesh_frequency + 1e-9))
    u = (r.time[k] * r.mesh_frequency - period) * sys_.geometry.base_pitch
    state = np.concatenate([r.displacement[k], r.velocity[k]])
    _, force, _ = integ.compiled_rhs(arrays, state, u, int(r.pairs_in_contact[k]), period=period)
    assert force == pytest.approx(ref.mesh_force(r.time[k], state), rel=1e-12)


def test_zero_gaps_give_the_run_without_face_laws_bit_for_bit():
    from roughgear.dynamics import simulate
    from tests.dynamics.test_deviations import drawn_separation, varying_system

    sys_, sep = varying_system(), drawn_separation()
    flat = _face_separation(sep, sys_.pair_force, 0.0)
    assert flat.face.classes == 1 and flat.face.gap_error == 0.0
    args = {"mesh_periods_discard": 3, "mesh_periods_record": 3}
    np.testing.assert_array_equal(simulate(sys_, 2000.0, separation=flat, **args).transmission_error,
                                  simulate(sys_, 2000.0, separation=sep, **args).transmission_error)
