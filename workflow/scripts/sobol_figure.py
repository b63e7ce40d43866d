"""Rule `sobol_figure`: bar chart of the Sobol indices and Morris mu* -> results/{run}/{model}/figures/sobol_indices.png."""

from roughgear.io import read_netcdf, read_csv
from roughgear.plotting_validation import sobol_indices_figure
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    sobol_indices_figure(read_netcdf(snakemake.input.sobol), read_csv(snakemake.input.ranking), snakemake.output[0])
