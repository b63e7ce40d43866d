"""Rule `dynamic_factor_figure`: the simulated dynamic factor beside ISO 6336-1's K_v ->
results/{run}/figures/dynamic_factor.png."""

from roughgear import plotting_validation
from roughgear.io import read_csv
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    plotting_validation.dynamic_factor_figure(read_csv(snakemake.input.factor), snakemake.output[0])
