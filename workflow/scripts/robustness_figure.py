"""Rule `robustness_figure`: the grade effect over the assumed values ->
results/{run}/figures/robustness.png."""

from roughgear import plotting_validation
from roughgear.io import read_csv
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    plotting_validation.robustness_figure(read_csv(snakemake.input.settings),
                                          read_csv(snakemake.input.verdict), snakemake.output[0])
