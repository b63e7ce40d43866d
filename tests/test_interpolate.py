"""The fast interpolation helpers equal the plain forms they replace, bit for bit."""

import numpy as np
import pytest

from roughgear.interpolate import interp_last_axis, interp_rows, interp_rows_last_axis, interp_shared_grid
from .host import assert_same, unfused_interp


def _grid(rng, m, ties):
    xp = np.sort(rng.uniform(0.0, 10.0, m))
    return np.unique(np.round(xp, 1)) if ties else xp


@pytest.mark.parametrize("seed", range(40))
def test_interp_shared_grid_is_numpys_interp_row_by_row(seed):
    rng = np.random.default_rng(seed)
    xp = _grid(rng, int(rng.integers(2, 60)), ties=seed % 3 == 0)
    if xp.size < 2:
        xp = np.array([0.0, 1.0])
    fp = rng.normal(size=(6, xp.size)) * 10.0 ** rng.uniform(-9, 9)
    if seed % 4 == 0:  # infinite and NaN ordinates take numpy's fallbacks
        fp[1, xp.size // 2] = np.inf
        fp[2, 0] = -np.inf
        fp[3, -1] = np.nan
    x = np.concatenate([rng.uniform(-1.0, 11.0, 50), xp, [np.nan, -np.inf, np.inf]])
    expected = np.stack([np.interp(x, xp, row) for row in fp])
    finite = np.isfinite(expected)
    np.testing.assert_array_equal(np.isfinite(interp_shared_grid(x, xp, fp)), finite)
    # numpy's own C code, bit for bit where it keeps the multiply and the add apart
    assert_same(interp_shared_grid(x, xp, fp)[finite], expected[finite], unfused_interp())
    np.testing.assert_array_equal(interp_shared_grid(x, xp, fp)[~finite], expected[~finite])


@pytest.mark.parametrize("clamp", [True, False])
@pytest.mark.parametrize("seed", range(20))
def test_interp_rows_last_axis_is_the_two_step_form(seed, clamp):
    rng = np.random.default_rng(seed)
    grid = np.sort(rng.uniform(0.0, 1.0, int(rng.integers(2, 30))))
    last = _grid(rng, int(rng.integers(2, 40)), ties=False)
    rows = rng.normal(size=(grid.size, last.size))
    at = rng.uniform(-0.2, 1.2, (17, 3))  # beyond the grid at both ends (clamped)
    x = rng.uniform(-1.0, 11.0, (17, 3))  # and beyond the last grid (extrapolated unless clamped)
    expected = interp_last_axis(last, interp_rows(grid, rows, at), x, clamp)
    np.testing.assert_array_equal(interp_rows_last_axis(grid, rows, at, last, x, clamp), expected)
