"""Rule `fig14`: contact and mesh stiffness over a mesh cycle, proposed vs traditional (paper
Fig. 14), and the mesh stiffness of every model variant beside the paper's and smooth Hertz."""

from pathlib import Path

from roughgear import plotting
from roughgear.io import read_netcdf
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    quasi = {n: read_netcdf(p) for n, p in zip(snakemake.params.grades, snakemake.input.quasi_static)}
    variants = {}
    for path in snakemake.input.variants:  # results/variants/<variant>/mesh/<surface>/quasi_static.nc
        parts = Path(path).parts
        variants.setdefault(parts[-4], {})[parts[-2]] = read_netcdf(path)
    plotting.mesh_cycle_figure(quasi, snakemake.output[0], variants)
