"""Tests of roughgear.asperity: Algorithm 1 (peaks, basins) and Eqs. 5-6."""

import numpy as np
import pytest

from roughgear.asperity import (
    asperity_fractal_roughness,
    asperity_scales,
    base_diameter,
    build_catalogue,
    frequency_index,
    strict_peaks,
    truncated_counts,
    truncated_radius,
)
from roughgear.asperity import _NEIGHBOUR_COLS, _NEIGHBOUR_ROWS
from roughgear.surface import surface_height
from roughgear.surface import SurfaceSpec

PERIOD = 20  # nodes per bump cell


def bump_field(cells: int = 3):
    """Cells of separable cosine bumps, zero on the cell borders, peak heights all distinct."""
    n = cells * PERIOD + 1
    index = np.arange(n)
    profile = (1 - np.cos(2 * np.pi * index / PERIOD)) / 2  # 0 on borders, 1 at cell centres
    heights = 1e-6 * (1 + np.arange(cells * cells).reshape(cells, cells) / 7)
    amplitude = np.kron(heights, np.ones((PERIOD, PERIOD)))
    amplitude = np.pad(amplitude, ((0, 1), (0, 1)), mode="edge")
    return amplitude * np.outer(profile, profile), heights


def test_cosine_bumps_give_exactly_their_peaks_and_basins_partition_the_grid():
    z, heights = bump_field()
    cat = build_catalogue(z, 1e-6)
    centres = PERIOD // 2 + PERIOD * np.arange(3)
    expected = {(r, c) for r in centres for c in centres}
    assert cat.n_asperities == 9
    assert set(zip(cat.row.tolist(), cat.col.tolist())) == expected
    # sorted highest first, heights above the mean plane
    assert np.all(np.diff(cat.height) < 0)
    np.testing.assert_allclose(np.sort(cat.height)[::-1], np.sort(heights.ravel())[::-1] - z.mean(), rtol=1e-12)
    # basins partition the grid: every node in exactly one basin
    assert cat.n_unlabelled == 0
    assert cat.basin_size.sum() == z.size
    assert np.array_equal(cat.basin_start, np.concatenate(([0], np.cumsum(cat.basin_size)[:-1])))
    # each basin holds its whole cell interior (border nodes go to a neighbouring cell)
    assert np.all(cat.basin_size >= (PERIOD - 1) ** 2)
    # the highest node of every basin is its peak
    label = cat.node_label
    np.testing.assert_array_equal(np.maximum.reduceat(cat.node_height, cat.basin_start), cat.height)
    assert label.size == z.size


def test_boundary_maxima_and_plateaus_are_not_asperities():
    z = np.zeros((9, 9))
    z[0, 4] = 1.0  # a maximum on the boundary ring
    z[4, 4] = 0.5  # a strict interior peak
    z[6:8, 1:3] = 0.2  # a plateau of equal heights
    peaks = strict_peaks(z)
    assert peaks.sum() == 1 and peaks[4, 4]
    cat = build_catalogue(z, 1.0)
    assert cat.n_asperities == 1
    assert cat.n_unlabelled > 0  # nodes that climb to the boundary or the plateau


def single_cosine_asperity(base: float, height: float, n: int, dx: float):
    """One axisymmetric cosine asperity (paper Eq. 4) with its base on the mean plane."""
    coords = (np.arange(n) - n // 2) * dx
    r = np.hypot(*np.meshgrid(coords, coords))
    inside = r < base / 2
    z = np.where(inside, height * np.cos(np.pi * r / base), 0.0)
    slope = 1e-3 * height / base  # a gentle fall outside so no node sits on a plateau
    outside = ~inside
    z[outside] = -slope * (r[outside] - base / 2)
    z[outside] -= z.sum() / outside.sum()  # shift the outside so the mean plane is z = 0
    return z


@pytest.mark.parametrize("fraction", [0.1, 0.3, 0.5, 0.7, 0.9])
def test_eq5_round_trips_the_base_diameter_of_a_cosine_bump(fraction):
    base, height, dx = 200e-6, 1e-6, 1e-6
    z = single_cosine_asperity(base, height, 301, dx)
    cat = build_catalogue(z, dx)
    assert cat.n_asperities == 1
    d = np.array([fraction * cat.height[0]])
    count = truncated_counts(cat, d)
    r_t = truncated_radius(count, dx, dx)
    l_geometric = base_diameter(r_t, cat.height[0], d, eq5_factor=1)
    # grid error: the truncated disc of radius >= 29 nodes is counted to about 1/r in area
    assert l_geometric[0, 0] == pytest.approx(base, rel=0.02)
    # eq5_factor=2 is the formula as printed, l = 2 pi r_t / arccos(d / A), evaluated by hand
    # here; on the bump it gives twice the true base (the reason it is not the default)
    l_printed = base_diameter(r_t, cat.height[0], d, eq5_factor=2)
    by_hand = 2 * np.pi * r_t[0, 0] / np.arccos(d[0] / cat.height[0])
    assert l_printed[0, 0] == pytest.approx(by_hand, rel=1e-12)
    assert l_printed[0, 0] == pytest.approx(2 * base, rel=0.02)


def test_truncated_counts_match_a_brute_force_count_and_grow_as_the_flat_descends():
    spec = SurfaceSpec(2.5, 1e-9, 6.4e-4, 96)
    z = surface_height(spec, 4, 0)
    cat = build_catalogue(z, spec.spacing)
    levels = np.linspace(cat.height[0], 0.0, 37)[::-1]  # ascending input order on purpose
    counts = truncated_counts(cat, levels)
    label = cat.node_label
    brute = np.zeros_like(counts)
    for k, level in enumerate(levels):
        brute[:, k] = np.bincount(label[cat.node_height > level], minlength=cat.n_asperities)
    np.testing.assert_array_equal(counts, brute)
    assert np.all(np.diff(counts.sum(axis=0)) <= 0)  # ascending levels: fewer nodes above


def test_every_basin_node_climbs_to_its_own_peak():
    # independent check of the vectorised labels: a plain steepest-ascent walk per node
    spec = SurfaceSpec(2.5, 1e-9, 6.4e-4, 40)
    z = surface_height(spec, 4, 1)
    cat = build_catalogue(z, spec.spacing)
    peak_of = {(r, c): i for i, (r, c) in enumerate(zip(cat.row.tolist(), cat.col.tolist()))}
    walked = []
    for j in range(z.shape[0]):
        for k in range(z.shape[1]):
            r, c = j, k
            while True:
                window = [(z[rr, cc], rr, cc) for rr in range(max(r - 1, 0), min(r + 2, 40))
                          for cc in range(max(c - 1, 0), min(c + 2, 40)) if (rr, cc) != (r, c)]
                top = max(window)
                if top[0] <= z[r, c]:
                    break
                r, c = top[1], top[2]
            walked.append(peak_of.get((r, c), -1))
    walked = np.array(walked)
    assert np.count_nonzero(walked < 0) == cat.n_unlabelled
    for i in range(cat.n_asperities):
        assert np.count_nonzero(walked == i) == cat.basin_size[i]


def test_scaled_catalogue_equals_catalogue_of_scaled_surface():
    spec = SurfaceSpec(2.5, 1e-9, 6.4e-4, 64)
    z = surface_height(spec, 4, 2)
    direct = build_catalogue(3.7 * z, spec.spacing)
    scaled = build_catalogue(z, spec.spacing).scaled(3.7)
    np.testing.assert_array_equal(direct.row, scaled.row)
    np.testing.assert_array_equal(direct.basin_size, scaled.basin_size)
    np.testing.assert_allclose(direct.node_height, scaled.node_height, rtol=1e-12, atol=1e-24)


def test_eq5_fractal_roughness_and_frequency_index():
    # G_i = (A / l^(2 - D))^(1/(D - 1)) inverts the cosine amplitude h = G^(D-1) l^(2-D) (Eq. 4)
    d_profile, g, l = 1.5, 1e-10, 50e-6
    h = g ** (d_profile - 1) * l ** (2 - d_profile)
    assert asperity_fractal_roughness(h, l, d_profile) == pytest.approx(g, rel=1e-12)
    assert frequency_index(1.5**-20, 1.5) == pytest.approx(20.0, rel=1e-12)


def test_base_diameter_is_nan_where_the_flat_does_not_truncate():
    result = base_diameter(np.array([1e-6, 1e-6]), np.array([1e-6, 1e-6]), np.array([2e-6, -1e-7]))
    assert np.all(np.isnan(result))


@pytest.mark.parametrize("surface", ["fractal", "fractal-odd", "plateaus", "flat", "integers"])
def test_compiled_and_numpy_catalogues_are_identical(surface):
    """The numba kernels (ascent, pointer-jumping sweeps, counting sort) give the numpy path's catalogue,
    field for field and bit for bit, also where ties and plateaus decide."""
    rng = np.random.default_rng(3)
    spec = SurfaceSpec(2.45, 5e-10, 6.4e-4, 160)
    z = {"fractal": lambda: surface_height(spec, 7, 1),
         "fractal-odd": lambda: surface_height(spec, 7, 2)[:97, :131],
         "plateaus": lambda: np.round(rng.normal(size=(61, 83)), 1),
         "flat": lambda: np.zeros((9, 12)),
         "integers": lambda: np.round(rng.normal(size=(120, 40)) * 3)}[surface]()
    numpy_cat = build_catalogue(z, 1e-6, 1.3e-6, engine="numpy")
    compiled = build_catalogue(z, 1e-6, 1.3e-6, engine="compiled")
    for field in numpy_cat.__dataclass_fields__:
        expected, got = getattr(numpy_cat, field), getattr(compiled, field)
        if isinstance(expected, np.ndarray):
            assert got.dtype == expected.dtype, field
        np.testing.assert_array_equal(got, expected, err_msg=field)
    with pytest.raises(ValueError, match="engine must be"):
        build_catalogue(z, 1e-6, engine="gpu")


@pytest.mark.parametrize("engine", ["numpy", "compiled"])
def test_ties_between_neighbours_go_to_the_first_in_neighbour_order(engine):
    """The centre of a 5 x 5 grid climbs to the first of its highest neighbours in
    ``_NEIGHBOURS`` order, for every set of tied neighbours that starts at each position
    (the compiled ascent writes the order out; this checks it against the numpy path's)."""
    from roughgear import _catalogue_compiled
    from roughgear.asperity import _NEIGHBOURS, steepest_ascent_parent

    assert _catalogue_compiled.NEIGHBOURS == _NEIGHBOURS
    for first, (dr, dc) in enumerate(_NEIGHBOURS):
        z = np.zeros((5, 5))
        for later_r, later_c in _NEIGHBOURS[first:]:
            z[2 + later_r, 2 + later_c] = 1.0  # the tied maxima
        z[0, :] = z[-1, :] = z[:, 0] = z[:, -1] = -1.0
        if engine == "numpy":
            parent = steepest_ascent_parent(z)
        else:
            parent = np.empty(z.size, dtype=np.int32)
            _catalogue_compiled.ascent(z, 0.0, _NEIGHBOUR_ROWS, _NEIGHBOUR_COLS, parent)
        assert parent[2 * 5 + 2] == (2 + dr) * 5 + 2 + dc, (first, engine)


def _walked_codes(parent):
    """Root code of every node by a plain walk (the reference for the sweeps)."""
    out = parent.copy()
    for i in range(parent.size):
        node = i
        while parent[node] >= 0:
            node = parent[node]
        out[i] = parent[node]
    return out


@pytest.mark.parametrize("dtype", [np.int32, np.int64])
@pytest.mark.parametrize("layout", ["random", "zigzag"])
def test_sweeps_settle_every_node_on_its_roots_code(dtype, layout):
    """Pointer jumping in alternate sweeps and over the list of unsettled nodes (both list
    directions) gives every node its root's code, for forests whose paths run both ways."""
    from roughgear._catalogue_compiled import basin_labels, settle

    rng = np.random.default_rng(11)
    n = 4001
    if layout == "random":
        # a random forest: each node points to one ranked higher, in random grid positions
        rank = rng.permutation(n)
        by_rank = np.argsort(rank)
        parent = np.empty(n, dtype=dtype)
        for r, node in enumerate(by_rank):
            parent[node] = by_rank[rng.integers(r + 1, min(r + 4, n))] if r < n - 1 else -2
        roots = rng.choice(n, 40, replace=False)
        parent[roots] = -2 - np.arange(40)
    else:
        # one path 0 -> n-1 -> 1 -> n-2 -> ... : every step reverses the direction
        order = np.empty(n, dtype=np.int64)
        order[0::2] = np.arange((n + 1) // 2)
        order[1::2] = n - 1 - np.arange(n // 2)
        parent = np.empty(n, dtype=dtype)
        parent[order[:-1]] = order[1:]
        parent[order[-1]] = -2
    expected = _walked_codes(parent)
    settled = parent.copy()
    sweeps = settle(settled)
    np.testing.assert_array_equal(settled, expected)
    if layout == "random":
        assert sweeps >= 4  # two full sweeps, then the list read in both directions
    n_asperities = int(-2 - expected.min()) + 1
    count = basin_labels(parent.copy(), n_asperities)
    label = -2 - expected
    m = n // 4  # quarters [0, m), [m, 2m), [2m, 3m), [3m, n)
    for q, part in enumerate(np.split(label, [m, 2 * m, 3 * m])):
        np.testing.assert_array_equal(count[q], np.bincount(part + 1, minlength=n_asperities + 1))


def test_compiled_kernels_give_the_same_catalogue_with_int64_indices():
    """build_catalogue takes int64 indices only beyond 2^31 nodes: the kernels run here on
    int64 arrays of a small grid and must give what they give on int32."""
    from roughgear import _catalogue_compiled as kernel
    from roughgear.asperity import _descending

    spec = SurfaceSpec(2.45, 5e-10, 6.4e-4, 128)
    z = np.ascontiguousarray(surface_height(spec, 7, 3)[:101, :117])
    mean = z.sum() / z.size
    results = []
    for dtype in (np.int32, np.int64):
        parent = np.empty(z.size, dtype=dtype)
        n_peaks = kernel.ascent(z, mean, _NEIGHBOUR_ROWS, _NEIGHBOUR_COLS, parent)
        peaks = kernel.peak_nodes(parent, n_peaks)
        peaks = peaks[_descending(z.ravel()[peaks] - mean)]
        parent[peaks] = kernel.PEAK - np.arange(peaks.size)
        count = kernel.basin_labels(parent, peaks.size)
        heights = np.empty(z.size - int(count[:, 0].sum()))
        sizes = kernel.grouped_heights(parent, count, z.ravel(), mean, heights)
        results.append((peaks, parent.astype(np.int64), heights, sizes))
    for got, expected in zip(results[1], results[0]):
        np.testing.assert_array_equal(got, expected)
    catalogue = build_catalogue(z, 1e-6, engine="compiled")
    np.testing.assert_array_equal(results[1][2], catalogue.node_height)


def test_descending_order_is_the_stable_sort_of_the_negated_heights():
    from roughgear.asperity import _descending

    rng = np.random.default_rng(5)
    ties = np.round(rng.normal(size=500), 1)
    signed_zeros = rng.choice([0.0, -0.0, 1.0], 1000)
    for values in (rng.normal(size=500), ties, signed_zeros, np.zeros(7)):
        np.testing.assert_array_equal(_descending(values), np.argsort(-values, kind="stable"))
    for values in (ties, signed_zeros):  # where the fast sort alone would order ties otherwise
        assert not np.array_equal(np.argsort(-values), np.argsort(-values, kind="stable"))


@pytest.mark.parametrize("levels", [
    "catalogue", "ascending", "repeated", "all above", "below zero", "with nan", "none"])
def test_compiled_and_numpy_truncated_counts_are_identical(levels):
    spec = SurfaceSpec(2.45, 5e-10, 6.4e-4, 160)
    cat = build_catalogue(surface_height(spec, 7, 1), spec.spacing)
    top = cat.height[0]
    flats = {"catalogue": np.array([0.9, 0.75, 0.5, 0.25]) * top,
             "ascending": np.linspace(-0.5, 1.0, 23) * top,
             "repeated": np.array([0.3, 0.3, 0.6, 0.3]) * top,
             "all above": np.array([1.0, 1.5]) * top,
             "below zero": np.array([-0.2, -3.0]) * top,
             "with nan": np.array([0.5, np.nan, 0.2]) * top,
             "none": np.array([])}[levels]
    numpy_counts = truncated_counts(cat, flats, engine="numpy")
    np.testing.assert_array_equal(truncated_counts(cat, flats, engine="compiled"), numpy_counts)
    label = cat.node_label
    for k, level in enumerate(flats):  # and both are the plain count
        expected = np.bincount(label[cat.node_height > level], minlength=cat.n_asperities)
        np.testing.assert_array_equal(numpy_counts[:, k], expected)


def test_asperity_scales_do_not_depend_on_a_nan_level_beside_them():
    """A NaN flat height truncates nothing; the other levels' scales are those they have
    without it (and the compiled counts are the numpy ones)."""
    spec = SurfaceSpec(2.45, 5e-10, 6.4e-4, 128)
    cat = build_catalogue(surface_height(spec, 7, 4), spec.spacing)
    levels = np.array([0.5, 0.8]) * cat.height[0]
    alone = asperity_scales(cat, levels, 1.45, engine="numpy")
    for engine in ("numpy", "compiled"):
        with_nan = asperity_scales(cat, np.array([levels[0], np.nan, levels[1]]), 1.45, engine=engine)
        for field in alone.__dataclass_fields__:
            np.testing.assert_array_equal(getattr(with_nan, field)[:, [0, 2]], getattr(alone, field), err_msg=field)
        assert np.all(with_nan.node_count[:, 1] == 0) and np.all(np.isnan(with_nan.base_diameter[:, 1]))
    assert alone.truncated_area.sum() > 0
