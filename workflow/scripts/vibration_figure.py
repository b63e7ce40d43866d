"""Rule `vibration_figure`: Figs. 16-17 with the measured RMS -> results/{run}/{model}/figures/vibration_measured.png."""

from roughgear import plotting_validation
from roughgear.io import read_netcdf, read_csv
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    summary = read_netcdf(snakemake.input.summary, required=("rms_acceleration",))
    comparison = read_csv(snakemake.input.comparison)
    plotting_validation.measured_vibration_figure(summary, comparison, snakemake.output[0])
