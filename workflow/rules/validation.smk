# Checks against the paper's tables.


rule table2:
    input:
        code=package_sources("surface", "stages/surfaces", "stages/validation"),
    output:
        "results/validation/table2.csv",
    log:
        "logs/validation/table2.log",
    benchmark:
        "benchmarks/jobs/validation/table2.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        surfaces=lambda wc: canonical(
            {
                name: {
                    **surface_shape(name),
                    "Ra_measured": CFG["surfaces"][name].get("Ra_measured"),
                }
                for name in SYNTHETIC
            }
        ),
        realisations=CFG["validation"]["table2_realisations"],
        base_seed=CFG["base_seed"],
    script:
        "../scripts/table2.py"
