"""Rule `bem_figure`: BEM K(P) beside the proposed and traditional curves -> results/{run}/{model}/figures/contact_bem.png."""

from roughgear import plotting_validation
from roughgear.io import read_netcdf
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    pairs = {label: (read_netcdf(b), read_netcdf(c))
             for label, b, c in zip(snakemake.params.labels, snakemake.input.bem, snakemake.input.contact)}
    plotting_validation.bem_contact_figure(pairs, snakemake.output[0])
