"""Rule `fig14`: contact and mesh stiffness over a mesh cycle, proposed vs traditional (paper
Fig. 14) in the study's reference model (first in the params), and every other model's mesh
stiffness beside it and smooth Hertz; and the loaded static transmission error over the
cycle of every model (static_te_mesh_cycle.png)."""

from roughgear import plotting
from roughgear.io import read_netcdf
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    models = {model: {surface: read_netcdf(path) for surface, path in files.items()}
              for model, files in snakemake.params.models.items()}
    first = next(iter(models))
    others = {model: tables for model, tables in models.items() if model != first}
    plotting.mesh_cycle_figure(models[first], snakemake.output.fig14, others, first=first)
    plotting.static_te_cycle_figure(models, snakemake.output.static_te, first=first)
