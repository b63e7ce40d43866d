# Stage 1: 3D Weierstrass-Mandelbrot surfaces (paper Eq. 1), one file per surface and seed,
# or a measured topography file on the same grid contract (seed 0 only).


rule surface:
    input:
        code=lambda wc: package_sources(
            "surface",
            "stages/surfaces",
            *(["topography"] if wc.surface in MEASURED else []),
        ),
        topography=topography_file,
    output:
        "results/surfaces/{surface}/seed{seed}.nc",
    log:
        "logs/surfaces/{surface}/seed{seed}.log",
    benchmark:
        "benchmarks/jobs/surfaces/{surface}/seed{seed}.tsv"
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=lambda wc: 500
        + surface_parameters(CFG, wc.surface)["grid_points"] ** 2 * 40 // 1_000_000,
        runtime=5,
    params:
        surface=lambda wc: surface_shape(wc.surface),
        base_seed=CFG["base_seed"],
    script:
        "../scripts/surface.py"
