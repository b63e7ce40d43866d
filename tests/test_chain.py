"""The in-process chain and the per-file stages give the same numbers at one point.

The stages go surface -> file -> catalogue -> file -> contact curve -> file -> mesh tables
-> dynamics; the chain (``roughgear.chain``, used by the maps and the global sensitivity
analysis) goes the same way on domain objects. netCDF stores float64 exactly, so both
must agree bit for bit.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from roughgear import chain, slices
from roughgear.config import load_config, surface_parameters
from roughgear.stages.asperities import catalogue_from_dataset, catalogue_job
from roughgear.stages.contact import contact_job
from roughgear.stages.dynamics import dynamics_job
from roughgear.stages.mesh import mesh_job
from roughgear.stages.surfaces import surface_job

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def config():
    config = load_config(ROOT / "config" / "test" / "config.yaml")
    # the chain's surfaces are the map surfaces; use the same grid for the stage path
    config["maps"]["surface"]["grid_points"] = config["surface_defaults"]["grid_points"]
    return config


@pytest.mark.parametrize("model", ["proposed", "traditional"])
def test_chain_point_equals_the_per_file_stages(config, model):
    name, seed = "grade6", 1
    settings = chain.ChainSettings.from_slice(slices.chain_slice(config))
    settings = chain.ChainSettings(**{**settings.__dict__,
                                      "dynamics": {**settings.dynamics, "contact_model": model}})
    params = surface_parameters(config, name)
    spec = settings.spec(params["fractal_dimension"], params["fractal_roughness"])

    # the stages, each reading what the one before returned
    surface = surface_job(slices.surface_shape(config, name), seed, config["base_seed"], name)
    catalogue_ds = catalogue_job(surface, config["asperities"]["eq5_factor"],
                                 config["asperities"]["catalogue_levels"])
    contact = contact_job(catalogue_from_dataset(catalogue_ds), catalogue_ds.attrs,
                          **slices.contact_parameters(config, name))
    mesh_ds = mesh_job(contact, **slices.mesh_parameters(config, name), models=(model,))
    point = next(iter(config["operating_points"].values()))
    dynamics = {**slices.dynamics_options(config), "contact_model": model}
    run = dynamics_job(mesh_ds, gear=config["gear"], dynamics=dynamics, operating_point=point)

    # the chain
    catalogue = chain.catalogue_of(spec, settings.base_seed, seed)
    np.testing.assert_array_equal(catalogue.height, catalogue_from_dataset(catalogue_ds).height)
    tables = chain.point_tables(catalogue, spec, settings, model)
    np.testing.assert_array_equal(tables.pair_force[0], mesh_ds["pair_force"].sel(contact_model=model))
    np.testing.assert_array_equal(tables.mesh[model].tangent_stiffness,
                                  mesh_ds["mesh_stiffness"].sel(contact_model=model))
    result, metrics = chain._point_run(tables, settings, model, point["torque"], point["speed_rpm"],
                                       "chain test")
    np.testing.assert_array_equal(result.mesh_stiffness, run["mesh_stiffness"].values)
    assert metrics.rms_acceleration == float(run["rms_acceleration"])
    assert metrics.max_mesh_stiffness == float(run["max_mesh_stiffness"])
    np.testing.assert_array_equal(metrics.harmonic_amplitude, run["harmonic_amplitude"].values)
    assert metrics.fraction_beyond_contact_curve == run.attrs["fraction_beyond_contact_curve"]
