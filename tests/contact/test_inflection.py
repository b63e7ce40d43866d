"""Tests of the inflection-point detector (paper Sec. 3.1: "the curvature changes direction")."""

from __future__ import annotations

import numpy as np
import pytest

from roughgear.contact.inflection import inflection_points, log_curvature
from roughgear.contact.laws import Material
from roughgear.contact.traditional import critical_spot_area, traditional_t1
from roughgear.errors import ConfigError

# 5 decades of load at 50 points per decade, as a swept contact curve might be sampled.
LOG_LOAD = np.linspace(-1.5, 3.5, 251)
LOAD = 10.0**LOG_LOAD
SMOOTHING = 0.5  # decades, the default


def designed_curve(x: np.ndarray) -> np.ndarray:
    """log10 K whose curvature 0.15 x (x - 2) reverses exactly at log10 P = 0 and 2.

    The slope 0.7 + 0.15 (x^3/3 - x^2) stays within [0.19, 1.0]: K rises with P throughout.
    """
    return 8.0 + 0.7 * x + 0.15 * (x**4 / 12 - x**3 / 3)


def test_pure_power_law_has_none():
    assert inflection_points(LOAD, 3e8 * LOAD**0.7).size == 0


@pytest.mark.parametrize("seed", range(10))
def test_power_law_with_noise_has_none(seed):
    # 1 % multiplicative noise: curvature noise ~0.09/decade (above the lobe threshold of a
    # pointwise rule) but slope noise ~0.006, far below min_slope_change = 0.05.
    rng = np.random.default_rng(seed)
    stiffness = 3e8 * LOAD**0.7 * (1 + 0.01 * rng.standard_normal(LOAD.size))
    assert inflection_points(LOAD, stiffness).size == 0


def test_slope_kink_is_not_an_inflection():
    # A corner in log-log (one curvature lobe of one sign) is not a change of direction.
    stiffness = 10 ** (8 + 0.7 * LOG_LOAD + 0.3 * np.maximum(LOG_LOAD - 1, 0))
    assert inflection_points(LOAD, stiffness).size == 0


def test_designed_reversals_found_at_the_right_loads():
    found = np.log10(inflection_points(LOAD, 10 ** designed_curve(LOG_LOAD)))
    # Noise-free: the cubic Savitzky-Golay bias on the quartic term shifts the zeros by
    # ~0.005 decades; 0.05 is a tenth of the smoothing width.
    np.testing.assert_allclose(found, [0.0, 2.0], atol=0.05)


@pytest.mark.parametrize("seed", range(10))
def test_designed_reversals_survive_noise(seed):
    rng = np.random.default_rng(100 + seed)
    stiffness = 10 ** designed_curve(LOG_LOAD) * (1 + 0.01 * rng.standard_normal(LOAD.size))
    found = np.log10(inflection_points(LOAD, stiffness))
    assert found.size == 2
    np.testing.assert_allclose(found, [0.0, 2.0], atol=SMOOTHING)  # within the smoothing width


def test_order_and_duplicates_do_not_matter():
    stiffness = 10 ** designed_curve(LOG_LOAD)
    order = np.random.default_rng(3).permutation(LOAD.size)
    shuffled = inflection_points(
        np.concatenate([LOAD[order], LOAD[:20]]), np.concatenate([stiffness[order], stiffness[:20]])
    )
    np.testing.assert_allclose(shuffled, inflection_points(LOAD, stiffness), rtol=1e-12)


def test_log_curvature_of_a_parabola():
    # log10 K = 0.2 (log10 P)^2 has curvature 0.4 everywhere (a cubic filter is exact on it).
    grid, curvature = log_curvature(LOAD, 10 ** (0.2 * LOG_LOAD**2))
    np.testing.assert_allclose(curvature, 0.4, atol=1e-9)
    assert grid[0] == pytest.approx(-1.5) and grid[-1] == pytest.approx(3.5)


def test_one_step_in_stiffness_is_one_inflection():
    # A 12 % jump in K at P = 10 N is an S-shape: one change of curvature direction there.
    stiffness = 10 ** (8 + 0.7 * LOG_LOAD + 0.05 * (LOG_LOAD > 1.0))
    found = np.log10(inflection_points(LOAD, stiffness))
    assert found.size == 1 and abs(found[0] - 1.0) < 0.05


@pytest.mark.parametrize("dimension, roughness", [(1.4058, 2.2826e-10), (1.2183, 5.9036e-14)])
@pytest.mark.parametrize("plastic_stiffness", ["derivative", "zero"])
@pytest.mark.parametrize("elastic_stiffness", ["hertz", "jiang"])
def test_traditional_t1_curve_has_none(dimension, roughness, plastic_stiffness, elastic_stiffness):
    # Paper Sec. 3.1: the traditional analytical curves have no inflection points. Fig. 9
    # surfaces, cast iron, a_L from 1e-4 a_c (all spots plastic) to 1e-4 m^2.
    iron = Material.from_bodies(130e9, 0.27, 130e9, 0.27, 2.2e9)
    a_c = critical_spot_area(dimension, roughness, iron)
    response = traditional_t1(
        np.geomspace(1e-4 * a_c, 1e-4, 400),
        fractal_dimension_profile=dimension,
        fractal_roughness=roughness,
        material=iron,
        plastic_stiffness=plastic_stiffness,
        elastic_stiffness=elastic_stiffness,
        smallest_area=1e-18,
    )
    assert inflection_points(response.load, response.stiffness).size == 0


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        (dict(load=LOAD, stiffness=-LOAD), "stiffness"),
        (dict(load=LOAD[:4], stiffness=LOAD[:4]), "load"),
        (dict(load=LOAD, stiffness=LOAD[:-1]), "shape"),
        (dict(load=LOAD, stiffness=LOAD, smoothing=3.0), "smoothing"),
        (dict(load=LOAD, stiffness=LOAD, min_slope_change=-1.0), "min_slope_change"),
    ],
)
def test_user_errors(kwargs, name):
    with pytest.raises(ConfigError, match=name):
        inflection_points(**kwargs)


@pytest.mark.parametrize("seed", range(12))
def test_the_numpy_savitzky_golay_filter_is_scipys(seed):
    """savgol_second_derivative replaces scipy.signal.savgol_filter (cubic, second
    derivative, mode="interp") to rounding, edges included."""
    from scipy.signal import savgol_filter

    from roughgear.contact.inflection import savgol_second_derivative

    rng = np.random.default_rng(seed)
    n = int(rng.integers(9, 400))
    window = min(2 * int(rng.integers(2, 40)) + 1, n - (1 - n % 2))
    values = np.cumsum(rng.normal(size=n)) * 10.0 ** rng.uniform(-3, 3)
    step = 10.0 ** rng.uniform(-3, 0)
    expected = savgol_filter(values, window, polyorder=3, deriv=2, delta=step, mode="interp")
    got = savgol_second_derivative(values, window, step)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * np.max(np.abs(expected)))
    with pytest.raises(ValueError, match="odd length"):
        savgol_second_derivative(values, 4, step)
