"""Rule `dynamics_variant`: a model variant's response at every operating point of one surface
realisation, over whole hunting periods -> results/variants/{variant}/dynamics/{surface}/seed{seed}/{operating_point}.nc."""

from pathlib import Path

from roughgear.io import read_netcdf, write_netcdf
from roughgear.scripting import script_logging
from roughgear.stages.deviations import separation_from_dataset
from roughgear.stages.dynamics import variant_dynamics_job

with script_logging(snakemake.log[0]) as log:
    tables = read_netcdf(snakemake.input.mesh, required=("pair_force",))
    deviations = (read_netcdf(snakemake.input.deviations[0], required=("separation",))
                  if snakemake.input.deviations else None)
    separation = None if deviations is None else separation_from_dataset(deviations)
    params = snakemake.params.dynamics
    beyond, static_p2p = {}, {}  # static TE by torque: shared by the operating points of a torque
    for path in snakemake.output:
        name = Path(path).stem
        dataset = variant_dynamics_job(tables, separation, gear=params["gear"], dynamics=params["dynamics"],
                                       deviations=params["deviations"],
                                       operating_point=params["operating_points"][name], name=name,
                                       variant=snakemake.wildcards.variant, static_p2p=static_p2p,
                                       accuracy=None if deviations is None else deviations.attrs)
        write_netcdf(dataset, path)
        if dataset.attrs["fraction_beyond_contact_curve"] > 0:
            beyond[name] = dataset.attrs["fraction_beyond_contact_curve"]
        log.info("%s: RMS %.4g m/s2, peak-to-peak %.4g m/s2, static TE %.4g m peak-to-peak, steady state "
                 "%s after %d periods", name, float(dataset["rms_acceleration"]),
                 float(dataset["peak_to_peak_acceleration"]), float(dataset["static_transmission_error_p2p"]),
                 bool(dataset.attrs["steady_state_reached"]), dataset.attrs["periods_discarded"])
    for name, share in sorted(beyond.items()):
        log.warning("variant %s, %s seed %s, operating point %s: %.1f %% of the record loads a pair beyond "
                    "the contact curve (extrapolated); see docs/model.md", snakemake.wildcards.variant,
                    snakemake.wildcards.surface, snakemake.wildcards.seed, name, 100 * share)
