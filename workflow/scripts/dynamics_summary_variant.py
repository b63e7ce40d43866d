"""Rule `dynamics_summary_variant`: scalars, spectra and shaft-order lines of every run of a
variant -> results/variants/{variant}/dynamics/summary.nc."""

from roughgear.io import read_netcdf, write_netcdf
from roughgear.scripting import script_logging
from roughgear.stages.dynamics import variant_dynamics_summary_job

with script_logging(snakemake.log[0]):
    runs = [read_netcdf(path, required=("rms_acceleration", "sideband_amplitude")) for path in snakemake.input.runs]
    write_netcdf(variant_dynamics_summary_job(runs), snakemake.output[0])
