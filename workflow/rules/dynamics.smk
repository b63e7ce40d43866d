# Stage 5: 6-DOF gear dynamics with force-dependent mesh stiffness (paper Eqs. 13-16).


# One job per operating point runs every surface realisation: each run takes milliseconds to
# a second, so a job per run would be dominated by interpreter start-up, and a job per
# realisation would rerun every operating point when one point's torque or speed changes.
rule dynamics:
    input:
        mesh=[
            f"results/mesh/{name}/seed{seed}.nc"
            for name, seed in dynamics_realisations()
        ],
        code=script_code("dynamics"),
    output:
        [
            f"results/dynamics/{name}/seed{seed}/{{operating_point}}.nc"
            for name, seed in dynamics_realisations()
        ],
    log:
        "logs/dynamics/points/{operating_point}.log",
    benchmark:
        "benchmarks/jobs/dynamics/points/{operating_point}.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=sized("dynamics", "mem_mb"),
        runtime=sized("dynamics", "runtime"),
    params:
        **rule_params("dynamics"),
    script:
        "../scripts/dynamics.py"


rule dynamics_summary:
    input:
        runs=dynamics_targets(),
        code=script_code("dynamics_summary"),
    output:
        "results/dynamics/summary.nc",
    log:
        "logs/dynamics/summary.log",
    benchmark:
        "benchmarks/jobs/dynamics/summary.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "../scripts/dynamics_summary.py"
