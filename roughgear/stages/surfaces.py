"""Stage 1 job: a W-M surface realisation (paper Eq. 1) as a self-describing dataset."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import xarray as xr

from roughgear import surface
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = ["surface_job", "measured_surface_job"]


def surface_job(params: Mapping[str, Any], seed: int, base_seed: int, name: str = "") -> xr.Dataset:
    """Stage 1: one realisation of paper Eq. 1 as a dataset.

    Parameters
    ----------
    params : mapping
        Resolved surface parameters (:func:`roughgear.config.surface_parameters`).
    seed : int
        Realisation index.
    base_seed : int
        Config ``base_seed``.
    name : str
        Surface name, recorded as an attribute.

    Returns
    -------
    xarray.Dataset
        ``height(y, x)`` in m above the mean plane; attributes ``fractal_dimension``,
        ``fractal_roughness`` (m), ``sample_length`` (m), ``ridges``, ``gamma``, ``n_max``,
        ``seed``, ``Ra`` (m), ``Sq`` (m) and the other roughness parameters.
    """
    spec = surface.SurfaceSpec.from_parameters(params)
    z = surface.surface_height(spec, base_seed, seed)
    coords = surface.grid(spec.sample_length, spec.grid_points)
    stats = surface.roughness_parameters(z)
    ds = describe(xr.Dataset({"height": (("y", "x"), z)},
                             coords={"x": ("x", coords), "y": ("y", coords)}), "surface")
    ds.attrs.update(provenance_attributes(f"3D W-M rough surface {name} seed {seed}", dict(params)))
    ds.attrs.update(
        surface=name, seed=int(seed), base_seed=int(base_seed),
        fractal_dimension=spec.fractal_dimension, fractal_roughness=spec.fractal_roughness,
        sample_length=spec.sample_length, grid_spacing=spec.spacing, ridges=spec.ridges,
        gamma=spec.gamma, n_max=spec.n_max, cutoff_length=spec.cutoff_length,
        Ra_expected=surface.ra_closed_form(spec.fractal_dimension, spec.fractal_roughness,
                                           spec.sample_length, spec.gamma, spec.n_max),
        **stats,
    )
    ds.attrs["length_unit"] = ("m (fractal_roughness, sample_length, grid_spacing, cutoff_length, "
                               "Ra, Sq, Sp, Sv, Sz, Ra_expected)")
    check_finite(ds, f"surface {name} seed {seed}")
    return ds


def measured_surface_job(params: Mapping[str, Any], name: str = "") -> xr.Dataset:
    """Stage 1 for a measured surface: the scan on the asperity stage's grid, as a dataset.

    The same contract as :func:`surface_job` (one realisation, seed 0), so every later
    stage runs on it unchanged; D3 and G3 are fitted from the patch's power spectrum
    (:func:`roughgear.topography.measured_topography`), and ``gamma`` (which only the
    traditional comparator and the Eq. 6 scale use) comes from the config.

    Parameters
    ----------
    params : mapping
        ``topography`` (the config's file spec), ``grid_points`` and ``gamma``.
    name : str
        Surface name, recorded as an attribute.

    Returns
    -------
    xarray.Dataset
        ``height(y, x)`` in m above the mean plane; attributes as :func:`surface_job`
        without the W-M series' own (``ridges``, ``n_max``, ``Ra_expected``), plus
        ``source`` (file name and SHA-256 of its bytes), ``file_format``,
        ``scan_pixels_y``, ``scan_pixels_x``, ``scan_spacing_y``, ``scan_spacing_x`` (m),
        ``grid_mode``, ``detrend``, ``fit_wavenumber_min``, ``fit_wavenumber_max`` (rad/m).

    Raises
    ------
    roughgear.errors.DataError
        If the file cannot be used (see :func:`roughgear.topography.read_height_map`).
    """
    from roughgear.topography import measured_topography

    spec = dict(params["topography"])
    scan = measured_topography(spec, int(params["grid_points"]))
    coords = surface.grid(scan.sample_length, scan.height.shape[0])
    ds = describe(xr.Dataset({"height": (("y", "x"), scan.height)},
                             coords={"x": ("x", coords), "y": ("y", coords)}), "measured_surface")
    ds.attrs.update(provenance_attributes(f"measured rough surface {name}", dict(params)))
    ds.attrs.update(
        source=scan.source, surface=name, seed=0, measured=1, file_format=scan.file_format,
        fractal_dimension=scan.fractal_dimension, fractal_roughness=scan.fractal_roughness,
        sample_length=scan.sample_length, grid_spacing=scan.spacing, gamma=float(params["gamma"]),
        scan_pixels_y=scan.scan_shape[0], scan_pixels_x=scan.scan_shape[1],
        scan_spacing_y=scan.scan_spacing[0], scan_spacing_x=scan.scan_spacing[1],
        grid_mode=str(spec.get("grid", "crop")), detrend=str(spec.get("detrend", "plane")),
        fit_wavenumber_min=scan.fit_wavenumbers[0], fit_wavenumber_max=scan.fit_wavenumbers[1],
        **surface.roughness_parameters(scan.height),
    )
    ds.attrs["length_unit"] = ("m (fractal_roughness, sample_length, grid_spacing, scan_spacing_*, "
                               "Ra, Sq, Sp, Sv, Sz); rad/m (fit_wavenumber_*)")
    check_finite(ds, f"measured surface {name}")
    return ds
