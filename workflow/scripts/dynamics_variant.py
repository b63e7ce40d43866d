"""Rules `dynamics_variant_<variant>`: a model variant's response of every surface realisation it
runs at one operating point, over whole hunting periods
-> results/variants/{variant}/dynamics/{surface}/seed{seed}/{operating_point}.nc (inputs and
outputs in the same realisation order)."""

from roughgear.io import read_netcdf, write_netcdf
from roughgear.scripting import script_logging
from roughgear.stages.deviations import separation_from_dataset
from roughgear.stages.dynamics import check_realisation, variant_dynamics_job

with script_logging(snakemake.log[0]) as log:
    params = snakemake.params.dynamics
    variant = snakemake.params.variant
    name = snakemake.wildcards.operating_point
    deviation_files = snakemake.input.deviations or [None] * len(snakemake.output)
    beyond = {}
    for mesh, deviation_file, path in zip(snakemake.input.mesh, deviation_files, snakemake.output,
                                          strict=True):
        tables = read_netcdf(mesh, required=("pair_force",))
        realisation = check_realisation(tables, mesh, path)
        deviations = (None if deviation_file is None
                      else read_netcdf(deviation_file, required=("separation",)))
        if deviations is not None:
            check_realisation(deviations, deviation_file, path)
        separation = None if deviations is None else separation_from_dataset(deviations)
        dataset = variant_dynamics_job(tables, separation, gear=params["gear"], dynamics=params["dynamics"],
                                       deviations=params["deviations"],
                                       operating_point=params["operating_point"], name=name,
                                       variant=variant,
                                       accuracy=None if deviations is None else deviations.attrs)
        write_netcdf(dataset, path)
        if dataset.attrs["fraction_beyond_contact_curve"] > 0:
            beyond[realisation] = dataset.attrs["fraction_beyond_contact_curve"]
        log.info("%s: RMS %.4g m/s2, peak-to-peak %.4g m/s2, static TE %.4g m peak-to-peak, steady state "
                 "%s after %d periods", realisation, float(dataset["rms_acceleration"]),
                 float(dataset["peak_to_peak_acceleration"]), float(dataset["static_transmission_error_p2p"]),
                 bool(dataset.attrs["steady_state_reached"]), dataset.attrs["periods_discarded"])
    for realisation, share in sorted(beyond.items()):
        log.warning("variant %s, %s, operating point %s: %.1f %% of the record loads a pair beyond "
                    "the contact curve (extrapolated); see docs/model.md", variant, realisation, name,
                    100 * share)
