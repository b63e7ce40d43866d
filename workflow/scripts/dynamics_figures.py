"""Rule `dynamics_figures`: the paper's Figs. 15-19 (16-17 with the model variants)."""

from roughgear import plotting
from roughgear.io import read_netcdf
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    summary = read_netcdf(snakemake.input.summary)
    variants = {}
    for path in snakemake.input.variants:
        other = read_netcdf(path)
        variants[str(other.attrs["variant"])] = other
    runs = {name: read_netcdf(path) for name, path in zip(snakemake.params.grades, snakemake.input.runs)}
    at_speed, at_torque = plotting.operating_point_groups(summary)
    out = snakemake.output
    plotting.acceleration_figure(runs, snakemake.params.mesh_periods, out.fig15)
    plotting.rms_figure(summary, at_speed, "torque", out.fig16, variants)
    plotting.rms_figure(summary, at_torque, "speed", out.fig17, variants)
    plotting.spectrum_cascade_figure(summary, at_torque, "speed", snakemake.params.harmonics, out.fig18)
    plotting.spectrum_cascade_figure(summary, at_speed, "torque", snakemake.params.harmonics, out.fig19)
