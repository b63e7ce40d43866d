# Figures (PNG) registered with the report: each model's (Figs. 9-11, 15, 18-22) and those
# that set the models side by side (Figs. 14, 16, 17).


rule contact_figures:
    input:
        summaries=lambda wc: [
            shared_summary("contact", "contact_summary", wc.model, name)
            for name in STUDY.specimens(wc.model)
        ],
        catalogues=lambda wc: [
            shared("asperities", wc.model, name, 0)
            for name in STUDY.specimens(wc.model)
        ],
        measured=list(slices.measured_stiffness_files(CFG).values()),
        code=script_code("contact_figures"),
    output:
        fig09=report(
            model_figure("fig09"),
            caption="../report/fig09.rst",
            category="Contact (paper Sec. 3.1)",
            subcategory="{model}",
        ),
        fig10=report(
            model_figure("fig10"),
            caption="../report/fig10.rst",
            category="Contact (paper Sec. 3.1)",
            subcategory="{model}",
        ),
        fig11=report(
            model_figure("fig11"),
            caption="../report/fig11.rst",
            category="Contact (paper Sec. 3.1)",
            subcategory="{model}",
        ),
    log:
        log_of("figure", figure="contact_figures.png"),
    benchmark:
        bench_of("figure", figure="contact_figures.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        **rule_params("contact_figures"),
    script:
        "../scripts/contact_figures.py"


rule grade_contact_figure:
    input:
        summaries=lambda wc: [
            shared_summary("contact", "contact_summary", wc.model, name)
            for name in STUDY.surfaces(wc.model)
        ],
        code=script_code("grade_contact_figure"),
    output:
        report(
            model_figure("grades_contact"),
            caption="../report/grades_contact.rst",
            category="Contact (paper Sec. 3.1)",
            subcategory="{model}",
        ),
    log:
        log_of("figure", figure="grade_contact_figure.png"),
    benchmark:
        bench_of("figure", figure="grade_contact_figure.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        grades=lambda wc: STUDY.surfaces(wc.model),
    script:
        "../scripts/grade_contact_figure.py"


rule fig14:
    input:
        quasi_static=[path for model in MODELS for path in _quasi_static_of(model)],
        code=script_code("fig14"),
    output:
        fig14=report(
            layout.run_figure(RUN, "fig14"),
            caption="../report/fig14.rst",
            category="Mesh stiffness (paper Sec. 2.3, 3.2)",
        ),
        static_te=report(
            layout.run_figure(RUN, "static_te"),
            caption="../report/static_te.rst",
            category="Mesh stiffness (paper Sec. 2.3, 3.2)",
        ),
    log:
        log_of("run_figure", figure="fig14.png"),
    benchmark:
        bench_of("run_figure", figure="fig14.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        # model -> surface -> its quasi-static file
        models={
            model: dict(zip(STUDY.surfaces(model), _quasi_static_of(model)))
            for model in BY_REFERENCE
        },
    script:
        "../scripts/fig14.py"


rule dynamics_figures:
    input:
        summary=out("dynamics_summary"),
        runs=lambda wc: at(
            "dynamics",
            model=wc.model,
            operating_point=slices.figure_operating_point(
                STUDY.model_config(wc.model)
            ),
        ),
        code=script_code("dynamics_figures"),
    output:
        fig15=report(
            model_figure("fig15"),
            caption="../report/fig15.rst",
            category="Dynamics (paper Sec. 3.2)",
            subcategory="{model}",
        ),
        fig18=report(
            model_figure("fig18"),
            caption="../report/fig18.rst",
            category="Dynamics (paper Sec. 3.2)",
            subcategory="{model}",
        ),
        fig19=report(
            model_figure("fig19"),
            caption="../report/fig19.rst",
            category="Dynamics (paper Sec. 3.2)",
            subcategory="{model}",
        ),
    log:
        log_of("figure", figure="dynamics_figures.png"),
    benchmark:
        bench_of("figure", figure="dynamics_figures.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=5,
    params:
        **rule_params("dynamics_figures"),
        grades=lambda wc: STUDY.surfaces(wc.model),
    script:
        "../scripts/dynamics_figures.py"


rule rms_figures:
    input:
        summaries=[at("dynamics_summary", model=model) for model in BY_REFERENCE],
        code=script_code("rms_figures"),
    output:
        fig16=report(
            layout.run_figure(RUN, "fig16"),
            caption="../report/fig16.rst",
            category="Dynamics (paper Sec. 3.2)",
        ),
        fig17=report(
            layout.run_figure(RUN, "fig17"),
            caption="../report/fig17.rst",
            category="Dynamics (paper Sec. 3.2)",
        ),
    log:
        log_of("run_figure", figure="rms_figures.png"),
    benchmark:
        bench_of("run_figure", figure="rms_figures.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=5,
    params:
        models=BY_REFERENCE,
    script:
        "../scripts/rms_figures.py"


rule map_figures:
    input:
        fig20=out("fig20"),
        fig21=out("fig21"),
        fig22=out("fig22"),
        recommendation=out("recommendation"),
        code=script_code("map_figures"),
    output:
        fig20=report(
            model_figure("fig20"),
            caption="../report/fig20.rst",
            category="Sensitivity (paper Sec. 4)",
            subcategory="{model}",
        ),
        fig21=report(
            model_figure("fig21"),
            caption="../report/fig21.rst",
            category="Sensitivity (paper Sec. 4)",
            subcategory="{model}",
        ),
        fig22=report(
            model_figure("fig22"),
            caption="../report/fig22.rst",
            category="Sensitivity (paper Sec. 4)",
            subcategory="{model}",
        ),
    log:
        log_of("figure", figure="map_figures.png"),
    benchmark:
        bench_of("figure", figure="map_figures.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=5,
    params:
        **rule_params("map_figures"),
    script:
        "../scripts/map_figures.py"


rule grade_effect_figure:
    input:
        effect=at("grade_effect"),
        change=at("grade_change"),
        code=script_code("grade_effect_figure"),
    output:
        effect=report(
            layout.run_figure(RUN, "grade_effect"),
            caption="../report/grade_effect_figure.rst",
            category="Grade effect",
        ),
        split=report(
            layout.run_figure(RUN, "grade_split"),
            caption="../report/grade_split_figure.rst",
            category="Grade effect",
        ),
    log:
        log_of("run_figure", figure="grade_effect.png"),
    benchmark:
        bench_of("run_figure", figure="grade_effect.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/grade_effect_figure.py"


rule dynamic_factor_figure:
    input:
        factor=at("dynamic_factor"),
        code=script_code("dynamic_factor_figure"),
    output:
        report(
            layout.run_figure(RUN, "dynamic_factor"),
            caption="../report/dynamic_factor_figure.rst",
            category="Validation",
        ),
    log:
        log_of("run_figure", figure="dynamic_factor.png"),
    benchmark:
        bench_of("run_figure", figure="dynamic_factor.png")
    conda:
        "../envs/roughgear.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/dynamic_factor_figure.py"
