# Model variants beside the paper's model (config `variants`, docs/model.md "Model variants"):
# the same stages on the variant's contact (two flanks, its material, its contact law), in
# results/variants/{variant}/ with the layout of results/, and the grade's ISO 1328-1 flank
# deviations (results/deviations/) in the dynamics of the variants that ask for them. The
# stage rules are those of the paper's model with the variant's inputs, outputs and params.


rule surface_variant:
    input:
        flank="results/surfaces/{surface}/seed{seed}.nc",
        code=script_code("surface_variant"),
    output:
        "results/variants/{variant}/surfaces/{surface}/seed{seed}.nc",
    log:
        "logs/variants/{variant}/surfaces/{surface}/seed{seed}.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/surfaces/{surface}/seed{seed}.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=sized("surface_variant", "mem_mb"),
        runtime=sized("surface_variant", "runtime"),
    params:
        **rule_params("surface_variant"),
    script:
        "../scripts/surface_variant.py"


use rule asperities as asperities_variant with:
    input:
        surface=variant_flank,
        code=script_code("asperities"),
    output:
        "results/variants/{variant}/asperities/{surface}/seed{seed}.nc",
    log:
        "logs/variants/{variant}/asperities/{surface}/seed{seed}.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/asperities/{surface}/seed{seed}.tsv"


use rule contact as contact_variant with:
    input:
        catalogue="results/variants/{variant}/asperities/{surface}/seed{seed}.nc",
        code=script_code("contact"),
    output:
        "results/variants/{variant}/contact/{surface}/seed{seed}.nc",
    log:
        "logs/variants/{variant}/contact/{surface}/seed{seed}.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/contact/{surface}/seed{seed}.tsv"
    params:
        **rule_params("contact_variant"),


use rule contact_summary as contact_summary_variant with:
    input:
        curves=variant_seeds_of(
            "results/variants/{variant}/contact/{surface}/seed{seed}.nc"
        ),
        code=script_code("contact_summary"),
    output:
        "results/variants/{variant}/contact/{surface}/summary.nc",
    log:
        "logs/variants/{variant}/contact/{surface}/summary.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/contact/{surface}/summary.tsv"


use rule mesh as mesh_variant with:
    input:
        contact="results/variants/{variant}/contact/{surface}/seed{seed}.nc",
        code=script_code("mesh"),
    output:
        "results/variants/{variant}/mesh/{surface}/seed{seed}.nc",
    log:
        "logs/variants/{variant}/mesh/{surface}/seed{seed}.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/mesh/{surface}/seed{seed}.tsv"
    params:
        **rule_params("mesh_variant"),


use rule quasi_static as quasi_static_variant with:
    input:
        tables=variant_seeds_of(
            "results/variants/{variant}/mesh/{surface}/seed{seed}.nc"
        ),
        code=script_code("quasi_static"),
    output:
        "results/variants/{variant}/mesh/{surface}/quasi_static.nc",
    log:
        "logs/variants/{variant}/mesh/{surface}/quasi_static.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/mesh/{surface}/quasi_static.tsv"


rule deviations:
    input:
        code=script_code("deviations"),
    output:
        "results/deviations/{surface}/seed{seed}.nc",
    log:
        "logs/deviations/{surface}/seed{seed}.log",
    benchmark:
        "benchmarks/jobs/deviations/{surface}/seed{seed}.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        **rule_params("deviations"),
    script:
        "../scripts/deviations.py"


# A variant's dynamics: one job per operating point runs every realisation the variant runs
# (a rule per variant, since the realisations, the job's outputs, are the variant's).
for _variant in VARIANTS:

    rule:
        name:
            f"dynamics_variant_{_variant}"
        input:
            mesh=[
                variant_mesh(_variant, name, seed)
                for name, seed in variant_pairs(_variant)
            ],
            deviations=[
                path
                for name, seed in variant_pairs(_variant)
                for path in variant_deviations(_variant, name, seed)
            ],
            code=script_code("dynamics_variant"),
        output:
            [
                f"results/variants/{_variant}/dynamics/{name}/seed{seed}/{{operating_point}}.nc"
                for name, seed in variant_pairs(_variant)
            ],
        log:
            f"logs/variants/{_variant}/dynamics/points/{{operating_point}}.log",
        benchmark:
            f"benchmarks/jobs/variants/{_variant}/dynamics/points/{{operating_point}}.tsv"
        conda:
            "../envs/roughgear.yaml"
        threads: 1
        resources:
            mem_mb=sized("dynamics_variant", "mem_mb", variant=_variant),
            runtime=sized("dynamics_variant", "runtime", variant=_variant),
        params:
            **rule_params("dynamics_variant", variant=_variant),
            variant=_variant,
        script:
            "../scripts/dynamics_variant.py"


rule dynamics_summary_variant:
    input:
        runs=variant_runs,
        code=script_code("dynamics_summary_variant"),
    output:
        "results/variants/{variant}/dynamics/summary.nc",
    log:
        "logs/variants/{variant}/dynamics/summary.log",
    benchmark:
        "benchmarks/jobs/variants/{variant}/dynamics/summary.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "../scripts/dynamics_summary_variant.py"


rule grade_effect:
    input:
        paper="results/dynamics/summary.nc",
        variants=expand(
            "results/variants/{variant}/dynamics/summary.nc", variant=VARIANTS
        ),
        code=script_code("grade_effect"),
    output:
        effect=report(
            "results/validation/grade_effect.csv",
            caption="../report/grade_effect.rst",
            category="Grade effect",
        ),
        change=report(
            "results/validation/grade_change.csv",
            caption="../report/grade_change.rst",
            category="Grade effect",
        ),
    log:
        "logs/validation/grade_effect.log",
    benchmark:
        "benchmarks/jobs/validation/grade_effect.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        **rule_params("grade_effect"),
    script:
        "../scripts/grade_effect.py"


rule grade_effect_figure:
    input:
        effect="results/validation/grade_effect.csv",
        change="results/validation/grade_change.csv",
        code=script_code("grade_effect_figure"),
    output:
        report(
            "results/figures/grade_effect.png",
            caption="../report/grade_effect_figure.rst",
            category="Grade effect",
        ),
    log:
        "logs/figures/grade_effect.log",
    benchmark:
        "benchmarks/jobs/figures/grade_effect.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/grade_effect_figure.py"
