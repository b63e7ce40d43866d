# Simulated vibration against measured accelerometer records (config
# validation.measured_vibration). Defined only when measured files are configured, so
# without them neither the table nor the figure is a target.

from roughgear.vibration import measured_vibration_files

MEASURED_VIBRATION = measured_vibration_files(CFG)

if MEASURED_VIBRATION:

    rule vibration_comparison:
        input:
            summary="results/dynamics/summary.nc",
            measured=sorted(
                {
                    path
                    for files in MEASURED_VIBRATION.values()
                    for path in files.values()
                }
            ),
            code=script_code("vibration_comparison"),
        output:
            "results/validation/vibration.csv",
        log:
            "logs/validation/vibration.log",
        benchmark:
            "benchmarks/jobs/validation/vibration.tsv"
        conda:
            "../envs/roughgear.yaml"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        params:
            **rule_params("vibration_comparison"),
        script:
            "../scripts/vibration_comparison.py"

    rule vibration_figure:
        input:
            summary="results/dynamics/summary.nc",
            comparison="results/validation/vibration.csv",
            code=script_code("vibration_figure"),
        output:
            report_if_made(
                "results/figures/vibration_measured.png",
                caption="../report/vibration_measured.rst",
                category="Dynamics (paper Sec. 3.2)",
            ),
        log:
            "logs/figures/vibration_figure.log",
        benchmark:
            "benchmarks/jobs/figures/vibration_figure.tsv"
        conda:
            "../envs/roughgear.yaml"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        script:
            "../scripts/vibration_figure.py"

    EXTRA_TARGETS += [
        "results/validation/vibration.csv",
        "results/figures/vibration_measured.png",
    ]
