# Checks against the paper's tables.


rule table2:
    input:
        code=script_code("table2"),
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
        **rule_params("table2"),
    script:
        "../scripts/table2.py"
