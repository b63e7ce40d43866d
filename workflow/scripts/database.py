"""Rule `database`: every per-job result -> results/roughgear.sqlite (atomic replace)."""

from roughgear.database import build_tables, variant_files, write_database
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]) as log:
    inputs = snakemake.input
    tables = build_tables(
        variants=variant_files(inputs.variants),
        surfaces=inputs.surfaces, asperities=inputs.asperities, contact=inputs.contact,
        quasi_static=inputs.quasi_static, dynamics=inputs.dynamics,
        maps={"fig20": inputs.fig20, "fig21": inputs.fig21, "fig22": inputs.fig22},
        table2=inputs.table2, specimens=inputs.specimens, sensitivity=inputs.sensitivity,
    )
    write_database(tables, snakemake.output[0])
    log.info("tables: %s", {name: len(frame) for name, frame in tables.items()})
