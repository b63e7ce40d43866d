"""Stage 2 job: the asperity catalogue of a surface (Algorithm 1, Eqs. 5-6) as a dataset."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from roughgear import asperity
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = ["catalogue_job", "catalogue_from_dataset"]


def catalogue_job(surface_ds: xr.Dataset, eq5_factor: int,
                  catalogue_levels: Sequence[float]) -> xr.Dataset:
    """Stage 2: the asperity catalogue of a surface dataset (Algorithm 1, Eqs. 5-6).

    Parameters
    ----------
    surface_ds : xarray.Dataset
        From :func:`surface_job` (``height(y, x)`` in m, attributes ``fractal_dimension``,
        ``gamma``).
    eq5_factor : {1, 2}
        Factor of Eq. 5 (see :func:`roughgear.asperity.base_diameter`).
    catalogue_levels : sequence of float
        Flat heights as fractions of the highest peak at which l_i, G_i, n_i are listed.

    Returns
    -------
    xarray.Dataset
        Dimension ``asperity`` (highest first): ``x``, ``y``, ``height`` (m), ``row``,
        ``col``, ``basin_size``, ``basin_start``; dimension ``node``: ``node_height`` (m),
        the basins as a contiguous ragged array (CF ``sample_dimension``); dimension
        ``level``: ``flat_height`` (m) and per (level, asperity) ``truncated_node_count``,
        ``truncated_area`` (m2), ``truncated_radius`` (m, Eq. 6), ``base_diameter`` (m,
        Eq. 5), ``asperity_fractal_roughness`` (m), ``frequency_index``.
    """
    z = surface_ds["height"].values
    dx = float(surface_ds["x"].values[1] - surface_ds["x"].values[0])
    dy = float(surface_ds["y"].values[1] - surface_ds["y"].values[0])
    cat = asperity.build_catalogue(z, dx, dy)
    profile_dimension = float(surface_ds.attrs["fractal_dimension"]) - 1.0
    gamma = float(surface_ds.attrs["gamma"])
    fractions = np.asarray(sorted(catalogue_levels, reverse=True), dtype=np.float64)
    flat = fractions * (cat.height[0] if cat.n_asperities else 0.0)
    scales = asperity.asperity_scales(cat, flat, profile_dimension, gamma, eq5_factor)
    per_level = ("level", "asperity")
    ds = describe(xr.Dataset(
        {
            "x": ("asperity", cat.x),
            "y": ("asperity", cat.y),
            "height": ("asperity", cat.height),
            "row": ("asperity", cat.row),
            "col": ("asperity", cat.col),
            "basin_size": ("asperity", cat.basin_size),
            "basin_start": ("asperity", cat.basin_start),
            "node_height": ("node", cat.node_height),
            "flat_height": ("level", flat),
            "truncated_node_count": (per_level, scales.node_count.T),
            "truncated_area": (per_level, scales.truncated_area.T),
            "truncated_radius": (per_level, scales.truncated_radius.T),
            "base_diameter": (per_level, scales.base_diameter.T),
            "asperity_fractal_roughness": (per_level, scales.fractal_roughness.T),
            "frequency_index": (per_level, scales.frequency_index.T),
        },
        coords={"level_fraction": ("level", fractions)},
    ), "asperities")
    ds.attrs.update(provenance_attributes(
        f"asperity catalogue of surface {surface_ds.attrs.get('surface', '')} "
        f"seed {surface_ds.attrs.get('seed', '')}",
        {"eq5_factor": eq5_factor, "catalogue_levels": list(map(float, catalogue_levels))},
    ))
    ds.attrs.update(
        surface=surface_ds.attrs.get("surface", ""), seed=int(surface_ds.attrs.get("seed", 0)),
        fractal_dimension=float(surface_ds.attrs["fractal_dimension"]),
        fractal_roughness=float(surface_ds.attrs["fractal_roughness"]),
        asperity_fractal_dimension=profile_dimension, gamma=gamma, eq5_factor=int(eq5_factor),
        spacing_x=dx, spacing_y=dy, grid_ny=int(z.shape[0]), grid_nx=int(z.shape[1]),
        n_asperities=cat.n_asperities, n_unlabelled=cat.n_unlabelled, patch_area=cat.patch_area,
    )
    check_finite(ds, f"asperities {ds.attrs['surface']} seed {ds.attrs['seed']}")
    return ds


def catalogue_from_dataset(ds: xr.Dataset) -> asperity.AsperityCatalogue:
    """The :class:`~roughgear.asperity.AsperityCatalogue` of a :func:`catalogue_job` dataset."""
    return asperity.AsperityCatalogue(
        row=ds["row"].values.astype(np.int64), col=ds["col"].values.astype(np.int64),
        x=ds["x"].values, y=ds["y"].values, height=ds["height"].values,
        basin_start=ds["basin_start"].values.astype(np.int64),
        basin_size=ds["basin_size"].values.astype(np.int64),
        node_height=ds["node_height"].values,
        spacing_x=float(ds.attrs["spacing_x"]), spacing_y=float(ds.attrs["spacing_y"]),
        n_unlabelled=int(ds.attrs["n_unlabelled"]),
        grid_shape=(int(ds.attrs["grid_ny"]), int(ds.attrs["grid_nx"])),
    )
