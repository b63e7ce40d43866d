"""Measured topographies: file round trips, units, squaring, detrending and the PSD fit."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

from roughgear.errors import DataError
from roughgear.stages.surfaces import measured_surface_job
from roughgear.surface import surface_height
from roughgear.surface import SurfaceSpec, fit_fractal_parameters
from roughgear.topography import (
    detrend,
    file_checksum,
    measured_topography,
    read_height_map,
    square_patch,
)

SPACING = 1.25e-6  # m, the default grid's dx


def wm_patch(dimension=2.5, roughness=1e-9, n=128, seed=0):
    spec = SurfaceSpec(dimension, roughness, (n - 1) * SPACING, n)
    return surface_height(spec, 11, seed)


def write_x3p(path, height_yx, spacing):
    """A height map (y, x) in m written as ISO 25178-72 x3p by SurfaceTopography's writer."""
    from SurfaceTopography import Topography

    ny, nx = height_yx.shape
    Topography(height_yx.T, (nx * spacing, ny * spacing), unit="m", periodic=False).to_x3p(str(path))


def write_asc(path, height_yx, spacing_um, value_unit="um", scale=1e6, header=True):
    """A plain-text matrix with a Gwyddion-style unit header, written by hand (not by the reader's
    library), rows along y: the layout of SurfaceTopography's `asc` reader."""
    ny, nx = height_yx.shape
    with open(path, "w") as handle:
        if header:
            handle.write(f"# Width: {nx * spacing_um} um\n# Height: {ny * spacing_um} um\n")
            handle.write(f"# Value units: {value_unit}\n")
        np.savetxt(handle, height_yx * scale, fmt="%.9e")


def test_x3p_round_trip_is_exact_in_float64(tmp_path):
    z = wm_patch(n=64) + 3e-7  # an offset the reader must keep
    write_x3p(tmp_path / "scan.x3p", z, SPACING)
    height, spacing, file_format = read_height_map(tmp_path / "scan.x3p")
    assert file_format == "x3p"
    assert spacing == pytest.approx((SPACING, SPACING), rel=1e-12)
    np.testing.assert_array_equal(height, z)  # x3p 'D' stores IEEE float64


def test_x3p_float32_round_trip_to_float32_precision(tmp_path):
    from SurfaceTopography import Topography

    z = wm_patch(n=48)
    Topography(z.T, (48 * SPACING, 48 * SPACING), unit="m").to_x3p(str(tmp_path / "f.x3p"), dtype="F")
    height, _, _ = read_height_map(tmp_path / "f.x3p")
    np.testing.assert_allclose(height, z, rtol=2**-23, atol=0)  # one float32 rounding


def test_plain_text_in_micrometres_is_converted_to_metres_and_keeps_orientation(tmp_path):
    ny, nx = 40, 56
    z = np.random.default_rng(3).normal(size=(ny, nx)) * 2e-7
    z[0, -1] = 5e-6  # a marker at (y = 0, x = last): a transposed read would move it
    write_asc(tmp_path / "scan.txt", z, spacing_um=0.5)
    height, spacing, file_format = read_height_map(tmp_path / "scan.txt")
    assert file_format == "asc"
    assert height.shape == (ny, nx)
    assert spacing == pytest.approx((0.5e-6, 0.5e-6), rel=1e-12)
    np.testing.assert_allclose(height, z, rtol=1e-9, atol=0)  # 10 significant digits in the file
    assert np.unravel_index(np.argmax(height), height.shape) == (0, nx - 1)


def test_unitless_file_is_refused_unless_unit_and_size_are_given(tmp_path):
    z = wm_patch(n=32)
    write_asc(tmp_path / "bare.txt", z, 1.25, header=False)
    with pytest.raises(DataError, match=r"bare\.txt.*no length unit.*topography\.unit"):
        read_height_map(tmp_path / "bare.txt")
    with pytest.raises(DataError, match=r"bare\.txt.*no scan size.*physical_size"):
        read_height_map(tmp_path / "bare.txt", unit="um")
    height, spacing, _ = read_height_map(tmp_path / "bare.txt", unit="um", physical_size=(40.0, 40.0))
    assert spacing == pytest.approx((1.25e-6, 1.25e-6))
    np.testing.assert_allclose(height, z, rtol=1e-9)


def test_file_with_its_own_unit_refuses_a_second_one(tmp_path):
    write_asc(tmp_path / "scan.txt", wm_patch(n=32), 1.25)
    with pytest.raises(DataError, match=r"states its own unit.*remove topography\.unit"):
        read_height_map(tmp_path / "scan.txt", unit="nm")


@pytest.mark.parametrize("content", [b"", b"PK\x03\x04 not a zip", b"\x00\x01\x02" * 50])
def test_malformed_file_is_one_clear_error(tmp_path, content):
    path = tmp_path / "broken.x3p"
    path.write_bytes(content)
    with pytest.raises(DataError) as info:
        read_height_map(path)
    message = str(info.value)
    assert "broken.x3p" in message and "cannot be read as a topography" in message
    assert "\n" not in message


def test_truncated_x3p_is_refused(tmp_path):
    write_x3p(tmp_path / "scan.x3p", wm_patch(n=32), SPACING)
    with zipfile.ZipFile(tmp_path / "scan.x3p") as archive:
        names = archive.namelist()
        with zipfile.ZipFile(tmp_path / "cut.x3p", "w") as cut:  # drop the binary height data
            for name in names:
                if not name.startswith("bindata"):
                    cut.writestr(name, archive.read(name))
    with pytest.raises(DataError, match="cut.x3p"):
        read_height_map(tmp_path / "cut.x3p")


def test_missing_points_error_or_interpolate(tmp_path):
    z = wm_patch(n=32)
    z_missing = z.copy()
    z_missing[10, 12] = np.nan
    write_asc(tmp_path / "holes.txt", z_missing, 1.25)
    with pytest.raises(DataError, match=r"1 missing .*undefined_data: interpolate"):
        read_height_map(tmp_path / "holes.txt")
    filled, _, _ = read_height_map(tmp_path / "holes.txt", undefined_data="interpolate")
    assert np.all(np.isfinite(filled))
    neighbours = z[9:12, 11:14]
    assert neighbours.min() - 1e-12 <= filled[10, 12] <= neighbours.max() + 1e-12  # harmonic: a mean


def test_missing_file_is_named():
    with pytest.raises(DataError, match="nowhere.x3p.*no such file"):
        read_height_map("nowhere.x3p")


def test_crop_takes_the_centred_window_and_resample_keeps_the_physical_square():
    ny, nx = 50, 70
    yy, xx = np.mgrid[0:ny, 0:nx]
    z = 1e-6 * (0.3 * xx + 0.2 * yy) / nx  # a plane: cubic interpolation reproduces it exactly
    patch, dx = square_patch(z, (1e-6, 1e-6), 32, "crop")
    np.testing.assert_array_equal(patch, z[9:41, 19:51])
    assert dx == 1e-6
    resampled, d_new = square_patch(z, (1e-6, 1e-6), 25, "resample")
    assert d_new == pytest.approx(49e-6 / 24)
    nodes = np.arange(25) * d_new / 1e-6
    expected = 1e-6 * (0.3 * (nodes[None, :] + 10.0) + 0.2 * nodes[:, None]) / nx
    # the spline's boundary extension bends a plane slightly at the edges (4e-12 of 1e-7 seen);
    # a one-pixel shift of the window would be 4e-9
    np.testing.assert_allclose(resampled, expected, rtol=0, atol=1e-10)


def test_crop_refuses_a_small_scan_and_rectangular_pixels():
    with pytest.raises(DataError, match="fewer than grid_points = 64"):
        square_patch(np.zeros((40, 80)), (1e-6, 1e-6), 64, "crop", "scan")
    with pytest.raises(DataError, match="not square.*resample"):
        square_patch(np.zeros((80, 80)), (1e-6, 2e-6), 64, "crop", "scan")


def test_detrend_removes_a_plane_or_a_quadric_and_nothing_else():
    z = wm_patch(n=64)
    z = z - z.mean()
    yy, xx = np.mgrid[0:64, 0:64] * SPACING
    tilted = z + 2e-3 * xx - 1e-3 * yy + 4e-7
    curved = tilted + 300.0 * (xx - 3e-5) ** 2 + 150.0 * xx * yy
    from roughgear.surface import _detrend_plane

    np.testing.assert_allclose(detrend(tilted, SPACING, "plane"), _detrend_plane(z), atol=1e-18)
    flat = detrend(curved, SPACING, "curvature")
    assert abs(flat.mean()) < 1e-20
    # least squares is linear: the added quadric goes entirely, z's own quadric part as well
    np.testing.assert_allclose(flat, detrend(z, SPACING, "curvature"), atol=1e-15)
    residual = detrend(curved, SPACING, "plane") - detrend(z, SPACING, "plane")
    assert np.std(residual) > 0.5 * np.std(z)  # a plane cannot remove the curvature


@pytest.mark.parametrize("dimension", [2.3, 2.5, 2.7])
def test_psd_fit_recovers_d_of_a_wm_surface_through_a_file(tmp_path, dimension):
    """Issue 8: the fit of a scan read back from x3p recovers D3 of the W-M surface within 0.05."""
    estimates, roughness = [], []
    for seed in range(4):
        z = wm_patch(dimension, 1e-9, n=256, seed=seed)
        yy, xx = np.mgrid[0:256, 0:256] * SPACING
        write_x3p(tmp_path / "scan.x3p", z + 1e-3 * xx + 5e-7, SPACING)  # tilted and offset
        scan = measured_topography({"file": str(tmp_path / "scan.x3p")}, 256)
        estimates.append(scan.fractal_dimension)
        roughness.append(scan.fractal_roughness)
    assert np.mean(estimates) == pytest.approx(dimension, abs=0.05)
    # G3 inherits D3's error amplified by 1/(2(D3-2)); its geometric mean stays within 2.5x
    assert 1e-9 / 2.5 < np.exp(np.mean(np.log(roughness))) < 1e-9 * 2.5


def test_roughness_fit_with_the_true_dimension_is_close():
    """The level of the band power sets G3: with D3 fixed at the truth it is within 35 %."""
    from roughgear.surface import radial_band_power

    z = wm_patch(2.5, 1e-9, n=256, seed=1)
    dimension, roughness, (q_low, q_high) = fit_fractal_parameters(z, SPACING)
    centres, power = radial_band_power(z, SPACING)
    keep = (centres >= q_low) & (centres <= q_high)
    variance = power[keep] / z.size
    level = np.mean(np.log(variance) - 2 * (2.5 - 3) * np.log(centres[keep] / (2 * np.pi)))
    g_true_d = np.exp((level - np.log(np.log(2) / 4)) / (2 * 0.5))
    assert 1e-9 < g_true_d < 1.35e-9
    assert 2.45 < dimension < 2.55


def test_small_grid_is_refused_for_the_default_fit_range(tmp_path):
    """At 64 x 64 the default range holds two bands: the fit would be biased (D3 0.1-0.2 low)."""
    write_x3p(tmp_path / "small.x3p", wm_patch(n=64), SPACING)
    with pytest.raises(DataError, match=r"small\.x3p.*fewer than 3 wavenumber bands.*grid_points >= 128"):
        measured_topography({"file": str(tmp_path / "small.x3p")}, 64)
    scan = measured_topography({"file": str(tmp_path / "small.x3p"), "fit_wavelengths": [4 * SPACING, 20 * SPACING]}, 64)
    assert 2.0 < scan.fractal_dimension < 3.0


def test_white_noise_is_not_fitted_as_self_affine():
    z = np.random.default_rng(0).normal(size=(128, 128)) * 1e-7
    with pytest.raises(ValueError, match="outside"):
        fit_fractal_parameters(z, SPACING)


def test_measured_surface_job_keeps_the_surface_contract(tmp_path):
    z = wm_patch(2.5, 1e-9, n=160, seed=2)
    write_x3p(tmp_path / "flank.x3p", z, SPACING)
    params = {"topography": {"file": str(tmp_path / "flank.x3p"), "grid": "crop", "detrend": "plane"},
              "grid_points": 128, "gamma": 1.5}
    ds = measured_surface_job(params, name="flank")
    assert ds["height"].shape == (128, 128)
    assert ds["height"].attrs["units"] == "m" and ds["x"].attrs["units"] == "m"
    assert ds.attrs["seed"] == 0 and ds.attrs["surface"] == "flank"
    assert ds.attrs["source"] == f"flank.x3p sha256:{file_checksum(tmp_path / 'flank.x3p')}"
    assert ds.attrs["sample_length"] == pytest.approx(127 * SPACING)
    assert float(ds["x"][1] - ds["x"][0]) == pytest.approx(SPACING)
    assert abs(float(ds["height"].mean())) < 1e-20
    from roughgear.surface import _detrend_plane

    np.testing.assert_allclose(ds["height"].values, _detrend_plane(z[16:144, 16:144]), atol=1e-18)
    for key in ("fractal_dimension", "fractal_roughness", "gamma", "Ra", "Sq", "grid_spacing"):
        assert np.isfinite(ds.attrs[key])
    # the asperity stage runs on it unchanged
    from roughgear.stages.asperities import catalogue_job

    catalogue = catalogue_job(ds, eq5_factor=1, catalogue_levels=[0.5])
    assert catalogue.attrs["n_asperities"] > 0
