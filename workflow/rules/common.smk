# The study, its models, wildcard constraints, parameter slices and targets shared by all rules.
import functools
import sys
from pathlib import Path

from roughgear import layout, slices
from roughgear.config import is_measured, workflow_study
from roughgear.errors import ConfigError, DataError
from roughgear.resources import (
    ANNOUNCE_CPU_SECONDS,
    ANNOUNCE_JOBS,
    gather_job,
    job_resources,
    plan_estimate,
)
from roughgear.sensitivity import batch_count
from roughgear.sources import CodeStamps
from roughgear.integrity import verify_tree
from roughgear.points import contact_reach, reach_warnings
from roughgear.targets import check_targets, command_line_targets, plans_jobs

DEFAULT_CONFIGFILE = Path(workflow.basedir) / "config/config.yaml"
# the code stamps of the scripts (roughgear.sources.code_stamp), beside Snakemake's own records
CODE_STAMPS = Path(".snakemake") / "roughgear" / "code"
# one per parse: the package's file state is read once for every rule's stamp
CODE = CodeStamps(workflow.basedir, CODE_STAMPS)

try:
    STUDY = workflow_study(
        config,
        configfile_given=bool(workflow.config_settings.configfiles),
        configfiles=workflow.config_settings.configfiles,
        default_configfile=DEFAULT_CONFIGFILE,
        schema_path=Path(workflow.basedir) / "workflow/schemas/config.schema.yaml",
        # data files are parsed once per content, not on every dry run (roughgear.io)
        cache_dir=Path(".snakemake") / "roughgear",
    )
except ConfigError as error:
    # one line, before any job runs; nothing is written to results/
    sys.exit(f"roughgear config error: {error}")
except DataError as error:
    sys.exit(f"roughgear data error: {error}")

CFG = STUDY.config
RUN = STUDY.run
# the models in an order that does not depend on the study file's (roughgear.study: the
# smallest overlay first, ties by name), so that no param or input list moves when a file
# lists its models in another order; the first is the reference model the figures of
# several models are drawn against (the paper's in the default study)
MODELS = STUDY.precedence
REFERENCE = STUDY.reference
BY_REFERENCE = MODELS

# a large plan is announced with its numbers before anything runs (roughgear.resources)
PLAN = plan_estimate(STUDY)
# once, by the process that plans (not again by each cluster job that parses the workflow)
if workflow.is_main_process and (
    PLAN["jobs"] > ANNOUNCE_JOBS or PLAN["cpu_seconds"] > ANNOUNCE_CPU_SECONDS
):
    print(
        f"roughgear: this study plans about {PLAN['jobs']:.0f} jobs ("
        + ", ".join(
            f"{key[5:]} {value:.0f}"
            for key, value in PLAN.items()
            if key.startswith("jobs_")
        )
        + f") and about {PLAN['cpu_seconds'] / 3600:.1f} h of CPU time, estimated from the job "
        "sizes; `snakemake -n` lists the jobs, and a cluster profile runs them in parallel "
        "(docs/usage.md, On a SLURM cluster)",
        file=sys.stderr,
    )

# a target under results/ must be a file of this study (roughgear.targets): one line, not
# an IndexError deep in the plan or jobs the study never asked for
if workflow.is_main_process:
    try:
        check_targets(STUDY, command_line_targets(sys.argv[1:]))
    except ConfigError as error:
        sys.exit(f"roughgear target error: {error}")

# every result file of the run against the checksum recorded when it was written
# (roughgear.integrity): a damaged one is moved aside, so this plan remakes it
if workflow.is_main_process:
    for line in verify_tree(
        Path(layout.RESULTS) / RUN, Path(".snakemake") / "roughgear" / "verified.json"
    ):
        print(f"roughgear: {line}", file=sys.stderr)

# how far each operating point loads the contact curves (roughgear.points; seed 0 of every
# surface, kept per settings and code in .snakemake/roughgear): a warning per point beyond
if (
    workflow.is_main_process
    and CFG["validation"]["contact_reach"]
    and plans_jobs(sys.argv[1:])
):
    for line in reach_warnings(contact_reach(STUDY, getattr(CFG.cache, "data", None))):
        print(f"roughgear: warning: {line}", file=sys.stderr)

GRADES = slices.grades(CFG)


wildcard_constraints:
    model="|".join(STUDY.search_order),
    surface="|".join(
        sorted({s for m in MODELS for s in STUDY.surfaces(m, specimens=True)})
    ),
    seed=r"\d+",
    dimension=r"\d+",
    batch=r"\d+",
    operating_point="|".join(CFG["operating_points"]),


def out(kind, **fields):
    """The rule pattern of output `kind` (roughgear.layout), in this study's run."""
    return layout.pattern(kind, RUN).format(
        **{
            name: fields.get(name, f"{{{name}}}")
            for name in (
                "model",
                "surface",
                "seed",
                "operating_point",
                "dimension",
                "batch",
                "figure",
            )
        }
    )


def at(kind, **fields):
    """One file of output `kind` in this study's run."""
    return layout.path(kind, RUN, **fields)


def _mirrored(kind, fields):
    """Output `kind`'s pattern under the results folder, without its suffix."""
    return out(kind, **fields).removeprefix(f"{layout.RESULTS}/").rsplit(".", 1)[0]


def log_of(kind, **fields):
    """The log path mirroring output `kind` (logs/{run}/...)."""
    return f"logs/{_mirrored(kind, fields)}.log"


def bench_of(kind, **fields):
    """The job-benchmark path mirroring output `kind` (benchmarks/jobs/{run}/...)."""
    return f"benchmarks/jobs/{_mirrored(kind, fields)}.tsv"


def script_code(script):
    """Input: the code stamp of `workflow/scripts/<script>.py`, one file listing the roughgear
    sources it imports, transitively, with their checksums (roughgear.sources.CodeStamps:
    rewritten when one changes, so an edited module reruns exactly its rules)."""
    path = Path(workflow.basedir) / "workflow" / "scripts" / f"{script}.py"
    return CODE.stamp(path)


def model_config(wc):
    """The config of the wildcards' model (the study's own for a rule without one)."""
    return STUDY.model_config(wc.model) if "model" in wc.keys() else CFG


def rule_params(name):
    """The params of the rule called `name`, its config slice (roughgear.slices.RULE_SLICES) from the
    wildcards' model's config, one entry per key, so the scripts read
    `snakemake.params.<key>`; every key is an input function of the wildcards."""
    keys = slices.rule_slice(
        name,
        STUDY.model_config(STUDY.reference),
        model=STUDY.reference,
        surface=STUDY.surfaces(STUDY.reference, specimens=True)[0],
        operating_point=next(iter(CFG["operating_points"])),
    )

    def value(wc, key):
        return slices.rule_slice(name, model_config(wc), **dict(wc.items()))[key]

    return {key: (lambda wc, key=key: value(wc, key)) for key in keys}


@functools.cache
def _job_resources(name, wildcards):
    return job_resources(name, STUDY, **dict(wildcards))


def sized(name, key):
    """Resource `key` (mem_mb, runtime) of a job of the rule called `name`, from the job's
    size (grid, table points, record samples and RK4 steps, batch runs; roughgear.resources);
    each job's pair computed once."""

    def value(wc):
        return _job_resources(name, tuple(sorted(dict(wc.items()).items())))[key]

    return value


def gather_mb(input_mb):
    """Memory of a gather that loads its inputs whole (roughgear.resources.gather_job)."""
    return gather_job(input_mb)["mem_mb"]


def shared(stage, model, surface, seed):
    """The file of `stage` that serves (model, surface, seed): its own, or that of the first
    model with the same parameters (roughgear.study.Study.home)."""
    home = STUDY.home(stage, model, surface, int(seed))
    return at(stage, model=home, surface=surface, seed=seed)


def shared_summary(stage, kind, model, surface):
    """The per-surface gather `kind` of `stage` that serves (model, surface)."""
    return at(kind, model=STUDY.aggregate_home(stage, model, surface), surface=surface)


def topography_file(wc):
    """Input function: the topography file of a measured surface (none for Eq. 1)."""
    cfg = STUDY.model_config(wc.model)
    if wc.surface in cfg["surfaces"] and is_measured(cfg, wc.surface):
        return [cfg["surfaces"][wc.surface]["topography"]["file"]]
    return []


def seed_files(stage):
    """Input function: the `stage` files of every seed the wildcards' model runs for its
    surface (the model's own or shared ones)."""
    return lambda wc: [
        shared(stage, wc.model, wc.surface, seed)
        for seed in STUDY.seeds(wc.model, wc.surface)
    ]


def owned(stage, model):
    """The `stage` files `model` writes itself (roughgear.study.Study.owns)."""
    return [
        at(stage, model=model, surface=surface, seed=seed)
        for surface, seed in STUDY.owns(stage, model)
    ]


def owned_summaries(stage, kind, model, surfaces):
    return [
        at(kind, model=model, surface=surface)
        for surface in surfaces
        if STUDY.aggregate_home(stage, model, surface) == model
    ]


def dynamics_files(model):
    return [
        at("dynamics", model=model, operating_point=point)
        for point in CFG["operating_points"]
    ]


def map_part_files(model):
    cfg = STUDY.model_config(model)
    return [
        at("map_part", model=model, dimension=index, seed=seed)
        for index in range(len(cfg["maps"]["fractal_dimension"]))
        for seed in range(cfg["maps"]["realisations"])
    ]


def model_figure(name):
    """The output pattern of a model's figure `name` (roughgear.layout.FIGURES)."""
    return out("figure", figure=layout.FIGURES[name])


def report_if_made(path, caption, category, subcategory=None):
    """`path` marked for the report only once it exists: an optional stage (an extra, or one
    switched on by a config key) that has not run yet leaves no hole that fails
    `snakemake --report` (Snakemake checks every marked output of the DAG)."""
    if Path(path).exists():
        return report(path, caption=caption, category=category, subcategory=subcategory)
    return path


def sensitivity_batches(model):
    settings = STUDY.model_config(model)["sensitivity"]
    return batch_count(
        settings["base_samples"],
        settings["morris"]["trajectories"],
        settings["batch_size"],
    )


def database_files():
    """Model -> its files for roughgear.database.build_tables: those that serve it (its own
    or another model's it shares), from the same layout the rules write."""
    found = {}
    for model in MODELS:
        pairs = STUDY.realisations(model, specimens=True)
        flank = STUDY.flank_stage(model)
        files = {
            "surfaces": [shared(flank, model, s, seed) for s, seed in pairs],
            "asperities": [shared("asperities", model, s, seed) for s, seed in pairs],
            "contact": [shared("contact", model, s, seed) for s, seed in pairs],
            "quasi_static": [
                shared_summary("mesh", "quasi_static", model, s)
                for s in STUDY.surfaces(model)
            ],
            "dynamics": dynamics_files(model),
            "lubrication": [at("lubrication", model=model)],
        }
        if STUDY.with_maps(model):
            files["maps"] = {k: at(k, model=model) for k in ("fig20", "fig21", "fig22")}
        if STUDY.with_sensitivity(model):
            files["sobol"] = at("sobol", model=model)
        if STUDY.own_contact(model) and STUDY.specimens(model):
            files["specimens"] = at("contact_specimens", model=model)
        found[model] = files
    return found


def _flat(value):
    if isinstance(value, dict):
        return [path for item in value.values() for path in _flat(item)]
    if isinstance(value, list):
        return [path for item in value for path in _flat(item)]
    return [value]


def _quasi_static_of(model):
    return [
        shared_summary("mesh", "quasi_static", model, name)
        for name in STUDY.surfaces(model)
    ]


# Rule files of optional or later stages append their final outputs here (read by
# `rule all`, which the Snakefile defines after every include).
EXTRA_TARGETS = []


def model_targets(model):
    """Every file `model` writes itself."""
    cfg = STUDY.model_config(model)
    grades = STUDY.surfaces(model)
    contact_surfaces = grades + STUDY.specimens(model)
    files = (
        owned("surface", model)
        + owned("two_flank", model)
        + owned("asperities", model)
        + owned("contact", model)
        + owned_summaries("contact", "contact_summary", model, contact_surfaces)
        + owned("mesh", model)
        + owned_summaries("mesh", "quasi_static", model, grades)
        + dynamics_files(model)
        + [at("dynamics_summary", model=model), at("lubrication", model=model)]
        + [
            at("figure", model=model, figure=layout.FIGURES[name])
            for name in ("fig15", "fig18", "fig19")
        ]
    )
    own_contact = STUDY.own_contact(
        model
    )  # else its contact figures are another model's
    if own_contact:
        files += [at("figure", model=model, figure=layout.FIGURES["grades_contact"])]
    if STUDY.with_deviations(model):
        files += [
            at("deviations", model=model, surface=surface, seed=seed)
            for surface, seed in STUDY.realisations(model)
        ]
    if own_contact and STUDY.specimens(model):
        files += [at("contact_specimens", model=model)] + [
            at("figure", model=model, figure=layout.FIGURES[name])
            for name in ("fig09", "fig10", "fig11")
        ]
    cfg = STUDY.model_config(model)
    # the face-load check needs a misalignment: given, or from a surface's accuracy grade
    graded = cfg["validation"]["face_load"]["misalignment"] is not None or any(
        cfg["surfaces"].get(s, {}).get("accuracy_grade") is not None
        for s in STUDY.surfaces(model)
    )
    if STUDY.owns("mesh", model) and graded:
        files += [
            at("face_load", model=model),
            at("figure", model=model, figure=layout.FIGURES["face_load"]),
        ]
    if STUDY.with_modification(model):
        files += [at("transmission_error", model=model)] + [
            at("figure", model=model, figure=layout.FIGURES[name])
            for name in ("harris_map", "loaded_te")
        ]
    if STUDY.with_maps(model):
        files += [
            at(kind, model=model)
            for kind in ("fig20", "fig21", "fig22", "sensitivity", "recommendation")
        ]
        files += [
            at("figure", model=model, figure=layout.FIGURES[name])
            for name in ("fig20", "fig21", "fig22")
        ]
    if STUDY.with_sensitivity(model):
        files += [at("sobol", model=model), at("sensitivity_ranking", model=model)]
        files += [at("figure", model=model, figure=layout.FIGURES["sobol"])]
    return files


def grade_effect_targets():
    if len(slices.grade_effect_parameters(STUDY)["grades"]) >= 2:
        return [
            at("grade_effect"),
            at("grade_change"),
            layout.run_figure(RUN, "grade_effect"),
            layout.run_figure(RUN, "grade_split"),
            at("dynamic_factor"),
            at("modes"),
            layout.run_figure(RUN, "dynamic_factor"),
        ]
    return []


def all_targets():
    return (
        [path for model in MODELS for path in model_targets(model)]
        + [at("table2"), at("database")]
        + [
            layout.run_figure(RUN, name)
            for name in ("fig14", "static_te", "fig16", "fig17")
        ]
        + grade_effect_targets()
        + EXTRA_TARGETS
    )
