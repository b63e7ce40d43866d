"""Stage codecs: a config slice in, one call into the science, a self-describing dataset out.

One module per pipeline stage, each a codec around the science (the second of three
floors: science below, the workflow above): it reads its slice (``roughgear.slices``),
makes one call into the science modules, and builds the dataset with units and long names;
where a later stage reads its files it also has the inverse reader
(``asperities.catalogue_from_dataset``). A stage never imports another stage; the maps and
the global sensitivity analysis reach the science through :mod:`roughgear.chain`. The
Snakemake scripts in ``workflow/scripts/`` only unpack ``snakemake.*`` and call one function
here, so every stage also runs without Snakemake::

    from roughgear import slices
    from roughgear.config import load_config
    from roughgear.stages.surfaces import surface_job
    cfg = load_config("config/config.yaml")
    ds = surface_job(slices.surface_shape(cfg, "grade5"), seed=0, base_seed=cfg["base_seed"])
"""
