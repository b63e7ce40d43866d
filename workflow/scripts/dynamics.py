"""Rule `dynamics`: 6-DOF response of every surface realisation at one operating point
-> results/dynamics/{surface}/seed{seed}/{operating_point}.nc (inputs and outputs in the
same realisation order)."""

from roughgear.io import read_netcdf, write_netcdf
from roughgear.scripting import script_logging
from roughgear.stages.dynamics import check_realisation, dynamics_job

with script_logging(snakemake.log[0]) as log:
    params = snakemake.params.dynamics
    name = snakemake.wildcards.operating_point
    beyond = {}
    for mesh, path in zip(snakemake.input.mesh, snakemake.output, strict=True):
        tables = read_netcdf(mesh, required=("pair_force",))
        realisation = check_realisation(tables, mesh, path)
        dataset = dynamics_job(tables, gear=params["gear"], dynamics=params["dynamics"],
                               operating_point=params["operating_point"], name=name)
        write_netcdf(dataset, path)
        if dataset.attrs["fraction_beyond_contact_curve"] > 0:
            beyond[realisation] = dataset.attrs["fraction_beyond_contact_curve"]
        log.info("%s: RMS %.4g m/s2, peak-to-peak %.4g m/s2, steady state %s after %d periods",
                 realisation, float(dataset["rms_acceleration"]),
                 float(dataset["peak_to_peak_acceleration"]),
                 bool(dataset.attrs["steady_state_reached"]), dataset.attrs["periods_discarded"])
    if beyond:
        log.warning("operating point %s: the contact law is extrapolated beyond its curve in %s "
                    "(largest share %.0f %% of a record); see docs/model.md", name,
                    ", ".join(sorted(beyond)), 100 * max(beyond.values()))
