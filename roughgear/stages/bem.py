"""BEM cross-check jobs: FFT-BEM contact curves of a surface and their comparison with the models.

One file per surface and seed, ``results/contact/{surface}/seed{seed}_bem.nc``, solved at
a subset of the contact stage's own flat positions (so both see the same approaches), a
table of the relative difference of the proposed and the traditional model from the BEM
per load decade, and the figure. The solver is :mod:`roughgear.contact.bem`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd
import xarray as xr

from roughgear.asperity import AsperityCatalogue
from roughgear.contact.bem import BEM_LIBRARY, bem_contact_curve
from roughgear.contact.laws import Material
from roughgear.contact.proposed import proposed_curve
from roughgear.contact.comparator import CURVE_MODELS as MODELS
from roughgear.errors import NumericalError
from roughgear.interpolate import interpolate_loglog
from roughgear.io import check_finite, provenance_attributes
from roughgear.variables import describe

__all__ = ["bem_level_indices", "bem_job", "bem_elastic_job", "bem_comparison_table"]


def bem_level_indices(n_levels: int, count: int | None) -> np.ndarray:
    """Indices of ``count`` contact-stage levels evenly spread over ``n_levels`` (first, last kept).

    The contact stage's approaches are log-spaced, so an even spread in index is an even
    spread in log(approach). ``count`` None (or >= ``n_levels``) keeps every level.
    """
    if count is None or count >= n_levels:
        return np.arange(n_levels)
    if count < 2:
        raise ValueError(f"count = {count!r}: need at least 2 levels")
    return np.unique(np.round(np.linspace(0, n_levels - 1, count)).astype(np.int64))


def bem_job(surface_ds: xr.Dataset, contact_ds: xr.Dataset, *, levels: int | None, plasticity: bool,
            tolerance: float, stiffness_step: float = 0.01) -> xr.Dataset:
    """BEM load, real area and stiffness of one surface at the contact stage's approaches.

    Parameters
    ----------
    surface_ds : xarray.Dataset
        Stage-1 surface (``height(y, x)`` in m, coordinates ``x``, ``y`` in m).
    contact_ds : xarray.Dataset
        Stage-3 contact curves of the same surface and seed: the flat heights, the material
        (attributes ``effective_modulus``, ``hardness``) and the nominal-area scaling
        (``nominal_area``, ``patch_area``) are taken from it, so the BEM sees exactly the
        contact stage's problem.
    levels : int or None
        How many of the contact stage's levels to solve (:func:`bem_level_indices`); None = all.
    plasticity : bool
        Cap the pressure at the hardness (elastic-perfectly-plastic) or solve elastically.
    tolerance : float
        Relative solver tolerance (:func:`roughgear.contact.bem.bem_contact_curve`).
    stiffness_step : float
        Half-width of the centred stiffness difference as a fraction of the approach.

    Returns
    -------
    xarray.Dataset
        Dimension ``level`` (the contact stage's level indices); variables ``load`` (N),
        ``stiffness_interfacial`` (N m-1, -dP/d(mean gap): the roughness layer, compared
        with the models), ``stiffness`` (N m-1, dP/d(approach) of the flat: with the
        patch's elastic sinking), ``real_area`` and ``plastic_area`` (m2), all scaled to
        the nominal area like the contact stage (parallel springs), ``mean_gap``,
        ``approach`` and ``flat_height`` (m), ``stiffness_step`` (m) and ``iterations``.
    """
    where = f"BEM {contact_ds.attrs.get('surface', '')} seed {contact_ds.attrs.get('seed', '')}"
    height = surface_ds["height"].values
    x = surface_ds["x"].values
    y = surface_ds["y"].values
    spacing = float(x[1] - x[0])
    if not math.isclose(spacing, float(y[1] - y[0]), rel_tol=1e-9):
        raise NumericalError(f"{where}: the BEM needs a square grid (dx = dy)")
    index = bem_level_indices(contact_ds.sizes["level"], levels)
    flats = contact_ds["flat_height"].values[index]
    approach = contact_ds["approach"].values[index]
    modulus = float(contact_ds.attrs["effective_modulus"])
    hardness = float(contact_ds.attrs["hardness"]) if plasticity else None
    curve = bem_contact_curve(height, spacing, modulus, flats, approach, hardness=hardness,
                              tolerance=tolerance, stiffness_step=stiffness_step)
    patch_area = height.size * spacing**2
    if not math.isclose(patch_area, float(contact_ds.attrs["patch_area"]), rel_tol=1e-9):
        raise NumericalError(f"{where}: surface patch {patch_area:.6g} m2 differs from the contact "
                             f"stage's {float(contact_ds.attrs['patch_area']):.6g} m2")
    scale = float(contact_ds.attrs["nominal_area"]) / patch_area
    # a deeper flat never carries less load; the slack allows the solver's relative tolerance
    if curve.load[-1] <= 0 or np.any(np.diff(curve.load) < -10.0 * tolerance * curve.load[1:]):
        raise NumericalError(f"{where}: BEM load is not positive and non-decreasing with approach")
    ds = describe(xr.Dataset({
        "load": ("level", curve.load * scale),
        "stiffness": ("level", curve.stiffness * scale),
        "stiffness_interfacial": ("level", curve.interfacial_stiffness * scale),
        "mean_gap": ("level", curve.mean_gap),
        "real_area": ("level", curve.real_area * scale),
        "plastic_area": ("level", curve.plastic_area * scale),
        "approach": ("level", approach),
        "flat_height": ("level", flats),
        "stiffness_step": ("level", curve.stiffness_step),
        "iterations": ("level", curve.iterations),
    }, coords={"level": ("level", index)}), "contact_bem")
    params = {"levels": levels, "plasticity": plasticity, "tolerance": tolerance,
              "stiffness_step": stiffness_step}
    ds.attrs.update(provenance_attributes(
        f"FFT-BEM contact curve of {contact_ds.attrs.get('surface', '')} "
        f"seed {contact_ds.attrs.get('seed', '')}", params))
    ds.attrs.update(
        surface=contact_ds.attrs.get("surface", ""), seed=int(contact_ds.attrs.get("seed", 0)),
        solver=f"{BEM_LIBRARY} FreeFFTElasticHalfSpace (non-periodic), "
               "constrained conjugate gradients",
        plasticity=int(bool(plasticity)), effective_modulus=modulus,
        hardness=float(contact_ds.attrs["hardness"]),
        nominal_area=float(contact_ds.attrs["nominal_area"]),
        patch_area=patch_area, tolerance=tolerance, stiffness_step_fraction=stiffness_step,
        units_of_attributes="effective_modulus, hardness: Pa; nominal_area, patch_area: m2",
    )
    check_finite(ds, where)
    return ds


def bem_elastic_job(surface_ds: xr.Dataset, contact_ds: xr.Dataset, catalogue: AsperityCatalogue, *,
                    eq5_factor: int, levels: int | None, tolerance: float,
                    stiffness_step: float = 0.01) -> xr.Dataset:
    """The elastic reference of the BEM check: an elastic BEM solve and the proposed model
    with an elastic hardness (H = inf) on the same asperities.

    The default comparison pits the proposed model against a BEM capped at the same
    hardness; this one leaves plasticity out of both, so that what differs is the
    asperity picture itself (independent Hertz spots on truncated peaks against the
    elastic half-space with all its interaction).

    Parameters
    ----------
    surface_ds, contact_ds : xarray.Dataset
        As for :func:`bem_job` (the contact file gives E*, nu, the sweep, the nominal area
        and the plastic-stiffness convention).
    catalogue : AsperityCatalogue
        The asperities of the same surface and seed (stage 2).
    eq5_factor : int
        Factor of Eq. 5 the catalogue was made with.
    levels, tolerance, stiffness_step
        As for :func:`bem_job` (``plasticity`` is False).

    Returns
    -------
    xarray.Dataset
        :func:`bem_job`'s variables of the elastic solve (without ``plastic_area``) over
        ``level``, and ``proposed_load`` (N), ``proposed_stiffness`` (N m-1) over
        ``contact_level``, every level of the contact stage's sweep.
    """
    bem = bem_job(surface_ds, contact_ds, levels=levels, plasticity=False, tolerance=tolerance,
                  stiffness_step=stiffness_step)
    elastic = Material(effective_modulus=float(contact_ds.attrs["effective_modulus"]), hardness=math.inf,
                       poisson_ratio=float(contact_ds.attrs["poisson_ratio"]))
    curve = proposed_curve(catalogue, elastic, contact_ds["flat_height"].values,
                           nominal_area=float(contact_ds.attrs["nominal_area"]), eq5_factor=int(eq5_factor),
                           plastic_stiffness=str(contact_ds.attrs["plastic_stiffness"]))
    levels_all = np.arange(contact_ds.sizes["level"])
    ds = describe(bem.drop_vars("plastic_area").assign(
        proposed_load=("contact_level", curve.load), proposed_stiffness=("contact_level", curve.stiffness),
    ).assign_coords(contact_level=("contact_level", levels_all)), "contact_bem_elastic")  # keeps bem's attrs
    ds.attrs["title"] = (f"elastic FFT-BEM contact curve and proposed model with H = inf of "
                         f"{contact_ds.attrs.get('surface', '')} seed {contact_ds.attrs.get('seed', '')}")
    ds.attrs["hardness"] = math.inf
    check_finite(ds, f"elastic BEM {contact_ds.attrs.get('surface', '')}")
    return ds


def bem_comparison_table(pairs: Sequence[tuple[xr.Dataset, xr.Dataset]],
                         elastic: Sequence[xr.Dataset] = ()) -> pd.DataFrame:
    """Relative difference of each model's K(P) from the BEM's, per load decade and reference.

    Parameters
    ----------
    pairs : sequence of (bem, contact) datasets
        :func:`bem_job` output and the contact-stage file it was solved for (rows with
        ``hardness = default``: both sides with the material's hardness, or both elastic
        when ``bem.plasticity`` is false).
    elastic : sequence of datasets, optional
        :func:`bem_elastic_job` outputs: rows with ``hardness = elastic``, the proposed
        model with H = inf against the elastic BEM.

    Returns
    -------
    pandas.DataFrame
        One row per surface, seed, hardness (``default`` or ``elastic``), BEM reference
        (``bem_stiffness``: ``interfacial``, the
        -dP/d(mean gap) the asperity models describe, or ``total``, the flat's
        dP/d(approach) with the patch's elastic sinking), model and load decade
        [10^k, 10^(k+1)) N that holds BEM points: ``surface, seed, hardness, bem_stiffness,
        model, load_low_N, load_high_N, n_points,
        n_zero_bem_stiffness`` (BEM levels of the decade left out because K_BEM = 0),
        ``mean_relative_difference`` (mean of (K_model - K_BEM)/K_BEM, signed),
        ``mean_abs_relative_difference``, ``max_abs_relative_difference``.

    Notes
    -----
    Both are compared at the same load, not at the same approach: each model's K(P) is
    interpolated in log-log at the BEM loads (the mesh stage uses K as a function of the
    force). BEM points outside a model's load range, or where the model is undefined,
    are left out of that model's rows, and so are BEM levels with K_BEM = 0: with
    plasticity, a level where every contact node sits at the hardness cap and no node
    enters contact between d + h and d - h has exactly zero incremental stiffness.
    """
    cases = [(bem, "default", {model: (contact["load"].sel(model=model).values,
                                       contact["stiffness"].sel(model=model).values) for model in MODELS})
             for bem, contact in pairs]
    cases += [(bem, "elastic", {"proposed": (bem["proposed_load"].values, bem["proposed_stiffness"].values)})
              for bem in elastic]
    rows = []
    for bem, hardness, curves in cases:
        for reference, name in (("interfacial", "stiffness_interfacial"), ("total", "stiffness")):
            load = bem["load"].values
            k_bem = bem[name].values
            ok = (load > 0) & (k_bem > 0)
            decade = np.floor(np.log10(np.where(ok, load, 1.0))).astype(np.int64)
            for model, (model_load, model_stiffness) in curves.items():
                k_model = interpolate_loglog(model_load, model_stiffness, load)
                difference = np.full(load.shape, np.nan)
                difference[ok] = (k_model[ok] - k_bem[ok]) / k_bem[ok]
                valid = np.isfinite(difference)
                # levels with load but zero BEM stiffness (fully plastic contact), per decade
                flat = (load > 0) & (k_bem <= 0)
                flat_decade = np.floor(np.log10(np.where(flat, load, 1.0))).astype(np.int64)
                for k in np.unique(decade[valid]):
                    chosen = difference[valid & (decade == k)]
                    zero_stiffness = int(np.count_nonzero(flat & (flat_decade == k)))
                    rows.append(dict(surface=bem.attrs["surface"], seed=int(bem.attrs["seed"]),
                                     hardness=hardness, bem_stiffness=reference, model=model,
                                     load_low_N=10.0**k,
                                     load_high_N=10.0 ** (k + 1),
                                     n_points=int(chosen.size), n_zero_bem_stiffness=zero_stiffness,
                                     mean_relative_difference=float(chosen.mean()),
                                     mean_abs_relative_difference=float(np.abs(chosen).mean()),
                                     max_abs_relative_difference=float(np.abs(chosen).max())))
    columns = ["surface", "seed", "hardness", "bem_stiffness", "model", "load_low_N", "load_high_N", "n_points",
               "n_zero_bem_stiffness", "mean_relative_difference",
               "mean_abs_relative_difference", "max_abs_relative_difference"]
    return pd.DataFrame(rows, columns=columns)
