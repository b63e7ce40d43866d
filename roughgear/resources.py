"""Memory and run time of each job, from the size of what it computes.

A cluster run (Snakemake's SLURM executor) asks for each job's ``mem_mb`` and ``runtime``
(minutes): a constant either kills a large job for memory or queues a small one for hours
it does not need. Each function below gives both from the job's size: grid nodes, table
points, output samples and RK4 steps of its records, model runs of a batch. The constants
are measurements (``benchmarks/bench_resources.py`` prints them against a measured run at
two sizes; ``tests/workflow/test_resources.py`` checks every sized job of the test
profile's run against its measured peak), with a margin, so a job is never short of memory:

- :data:`BASE_MB`: the interpreter with numpy, scipy, xarray, netCDF4 and numba loaded and
  the job's small arrays (80-330 MB measured on the test profile);
- a dynamics record holds about :data:`BYTES_PER_SAMPLE` bytes per output sample (state,
  accelerations, mesh quantities, the spectrum and the dataset's copies: measured 360 B
  between 7800 and 780,000 samples; a 1 rpm record of 15.6 million samples peaked at
  5.6 GB; a 1 rpm job of two realisations, held and written stacked, 15518 MB, 490 B per
  sample, against the 13890 MB that 450 B asked: ``benchmarks/bench_resources.py``);
- a mesh table job about :data:`BYTES_PER_TABLE_POINT` bytes per (model, position, force or
  deflection) point (measured 185 B between 201 and 700 points a side; 2000 points a side
  peaked at 4.2 GB);
- a hunting record also solves the loaded static transmission error over a hunting period
  and holds the pairs' separation (:func:`hunting_static`: a 1000/999-tooth run peaked at
  12366 MB where its record alone asked 6788 MB);
- RK4 runs at about :data:`SECONDS_PER_STEP` per step (16.4 ms per simulated second at
  2000 rpm, 100 steps per mesh period, at first; 9.3-10 ms now), the runtime asked for at
  twice it, counted at the step cap of the config check
  (:func:`roughgear.config.run_cost`).

Plain arithmetic on the config (no numba, no xarray), called at every Snakefile parse.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

__all__ = ["BASE_MB", "BYTES_PER_SAMPLE", "BYTES_PER_TABLE_POINT", "SECONDS_PER_STEP", "deviations_job", "gather_job",
           "hunting_static", "job_resources", "separation_bytes", "plan_estimate", "ANNOUNCE_JOBS", "ANNOUNCE_CPU_SECONDS"]

#: A plan above this many jobs, or this much estimated CPU time (s), is announced with its
#: numbers when the Snakefile is parsed, before anything runs.
ANNOUNCE_JOBS = 3000
ANNOUNCE_CPU_SECONDS = 3600.0
#: Seconds of a gather or summary job and of a figure job (:func:`plan_estimate`): the test
#: profile's 62 such jobs took 2.5 s on average on the project's 2-core machine (figures
#: 2.7-3.7 s, summaries 1.2-1.8 s; the database 3.3 s), most of it start-up.
_GATHER_SECONDS = 2.0
_FIGURE_SECONDS = 3.5
#: The study's own gathers and figures (no model wildcard): Table 2, the database, Figs. 14
#: and 16-17, the grade effect and the dynamic factor with their figures.
_STUDY_GATHERS, _STUDY_FIGURES = 4, 4

BASE_MB = 500
BYTES_PER_SAMPLE = 550.0  # 490 B measured at two 1 rpm records held (12 % margin)
BYTES_PER_TABLE_POINT = 220.0
#: RK4 seconds per step of the estimate (16.4 ms per simulated second at 2000 rpm measured
#: at first, 1.4e-7 s a step; 9.3-10 ms, 8-9e-8 s, with the kernel of 2026-12-18), and the
#: runtime asked for counts twice it: 3e-7 s a step, which made the estimate of the default
#: study's Sobol batches 3-4 x their time
SECONDS_PER_STEP = 1.5e-7
_RUNTIME_STEP_FACTOR = 2.0
#: Seconds per grid node (and per sweep level, for the contact sweep and the BEM) of the grid
#: jobs (the default run on 512^2: surface 1.2 s, catalogue 2.6 s, 300-level sweep 5.3 s;
#: a BEM level of three solves about 6 s).
_SECONDS_PER_NODE = {"surface": 4e-6, "asperities": 8e-6, "contact": 5e-8, "bem": 3e-5}
#: Bytes per grid node of the grid jobs.
_BYTES_PER_NODE = {"surface": 40, "asperities": 400, "contact": 300, "bem": 3000}
#: Seconds of one chain model run besides its dynamics (surface, catalogue, curve, tables on
#: the 256^2 map surface: a whole run of the paper model's 200-run Sobol batch took 33 ms in
#: the default run of 2026-12-25, its dynamics included; 0.3 s before made the plan's
#: estimate of the default study's batches 7-13 x their time), and per node of the
#: map surface for its synthesis and catalogue (0.43 s and 1.38 s at 4096^2, 1.1e-7 s a
#: node, measured 2026-12-25; 2.5e-7 with the margin; a map part builds one catalogue and
#: scales it to every G, a Sobol row builds its own).
_CHAIN_SECONDS = 0.03
_CHAIN_SECONDS_PER_NODE = 2.5e-7
#: Start-up of a job: the interpreter, the imports, the numba cache, the files.
_START_SECONDS = 3.0


def _minutes(seconds: float) -> int:
    """Runtime asked for: three times the estimate, in whole minutes, at least 5."""
    return max(5, math.ceil(3.0 * seconds / 60.0))


def _megabytes(nbytes: float) -> int:
    return int(BASE_MB + math.ceil(nbytes / 2**20))


def grid_job(kind: str, grid_points: int, levels: int = 1) -> dict[str, int]:
    """A job over one surface grid of ``grid_points`` a side (``levels`` sweep levels)."""
    nodes = float(grid_points) ** 2
    seconds = _START_SECONDS + nodes * _SECONDS_PER_NODE[kind] * max(1, levels)
    return {"mem_mb": _megabytes(nodes * _BYTES_PER_NODE[kind]), "runtime": _minutes(seconds),
            "seconds": seconds}


def mesh_job(mesh: Mapping[str, Any], models: int = 3) -> dict[str, int]:
    """The mesh tables: pair tables over positions x (forces, deflections) and the mesh
    tables over cycle positions x forces, for ``models`` contact models."""
    points = models * (int(mesh["positions"]) * max(int(mesh["forces"]), int(mesh["deflections"]))
                       + int(mesh["cycle_positions"]) * int(mesh["forces"]))
    seconds = _START_SECONDS + points * 3e-6
    return {"mem_mb": _megabytes(points * BYTES_PER_TABLE_POINT), "runtime": _minutes(seconds),
            "seconds": seconds}


#: Bytes per element of the separation over a hunting period, all copies of a deviations job
#: (the table itself is 8; the draw, the pair positions and the netCDF encoding hold about
#: three more: 2110 MB measured at 1000/999 teeth and 65 positions, 519 MB of table)
_BYTES_PER_SEPARATION = 40


def deviations_job(gear: Mapping[str, Any], deviations: Mapping[str, Any]) -> dict[str, int]:
    """The flank deviations of one realisation: the no-load separation of every pair of a
    hunting period, lcm(z_p, z_g) mesh periods x ``deviations.positions`` positions."""
    from roughgear.gear.geometry import hunting_period

    elements = hunting_period(int(gear["teeth_driving"]), int(gear["teeth_driven"])) * int(deviations["positions"])
    # 3.1e-7 s per element measured at 1000/999 teeth on an idle machine, 6.6e-7 beside a test run
    seconds = _START_SECONDS + elements * 5e-7
    return {"mem_mb": _megabytes(elements * _BYTES_PER_SEPARATION), "runtime": _minutes(seconds),
            "seconds": seconds}


#: Memory of a gather per MB of its (compressed netCDF) inputs, loaded whole and reduced;
#: and the least it asks (the former fixed request). At the test profile's 10 MB of
#: operating-point files the summary used 144 MB; of the 2570 MB file of a 1 rpm job of two
#: realisations 5278 MB, 2.05 MB per input MB (benchmarks/bench_resources.py): four asks
#: twice that (ten asked 26703 MB, five times it).
_GATHER_MB_PER_INPUT_MB = 4.0
_GATHER_MIN_MB = 2000


def gather_job(input_mb: float) -> dict[str, int]:
    """A gather that loads its inputs whole (the dynamics summary): 1000 MB and four times its
    inputs' size, at least 2000 MB."""
    return {"mem_mb": int(max(_GATHER_MIN_MB, 1000 + _GATHER_MB_PER_INPUT_MB * float(input_mb)))}


#: A hunting record's loaded static transmission error: the load sharing at every one of
#: lcm(z_p, z_g) x ``deviations.static_samples_per_period`` positions of a hunting period,
#: each candidate pair's curve formed where it is read. Bytes and seconds per (position,
#: candidate): 111 B and 2.1 us measured at 300/299 teeth (89,700 mesh periods, 32 positions,
#: 2 candidates: 1394 MB and 18.0 s against 773 MB and 6.2 s at 1 position); the run also
#: holds its separation, :data:`_BYTES_PER_SEPARATION` a (mesh period, position) element.
#: Besides, a hunting run's analysis of its record (sidebands, the steady-state test over
#: hunting periods) takes 0.2-1.3 s more than the paper's record: the default study's
#: hunting jobs of nine runs took 6-8 s against 4.1 s estimated without it, the test
#: profile's of two (beside the unit tests) 4.9-7.2 s against 3.3-4.5 s.
_BYTES_PER_STATIC_CANDIDATE = 140.0
_SECONDS_PER_STATIC_CANDIDATE = 3.0e-6
_HUNTING_RUN_SECONDS = 0.5


def separation_bytes(config: Mapping[str, Any], geometry: Any) -> float:
    """Bytes of the pairs' separation over a hunting period a run with deviations holds
    (0 without deviations)."""
    from roughgear.gear.geometry import hunting_period

    if not config["deviations"]["enabled"]:
        return 0.0
    rows = hunting_period(geometry.driving.teeth, geometry.driven.teeth)
    return rows * int(config["deviations"]["positions"]) * float(_BYTES_PER_SEPARATION)


def hunting_static(config: Mapping[str, Any], geometry: Any) -> tuple[float, float]:
    """Bytes and seconds a hunting run of the dynamics stage adds to its record: the loaded
    static transmission error over a hunting period, the pairs' separation and the record's
    analysis (the constants above). The maps' and the Sobol batches' chain runs solve no
    static problem (:func:`separation_bytes` is theirs)."""
    from roughgear.gear.geometry import candidate_pairs, hunting_period

    # without deviations the excitation is mesh-periodic: one mesh period's load sharing
    deviations = bool(config["deviations"]["enabled"])
    rows = hunting_period(geometry.driving.teeth, geometry.driven.teeth) if deviations else 1
    # the extended contact adds the pair before A and the one beyond E
    candidates = candidate_pairs(geometry) + (2 if config["dynamics"].get("extended_contact") else 0)
    elements = rows * int(config["deviations"]["static_samples_per_period"]) * candidates
    # per-tooth helix deviations: the classes' laws, force and tangent on the mesh table grid
    # (formed in place: roughgear._face_compiled)
    n_d, classes = int(config["mesh"]["deflections"]), int(config["deviations"]["face_classes"])
    faces = (8.0 * classes * n_d * 2 * int(config["mesh"]["positions"])
             if deviations and config["deviations"].get("helix") else 0.0)
    return (elements * _BYTES_PER_STATIC_CANDIDATE + separation_bytes(config, geometry) + faces,
            _HUNTING_RUN_SECONDS + elements * _SECONDS_PER_STATIC_CANDIDATE)


#: Seconds per output sample of a dynamics job (the state interpolated, the model evaluated,
#: the spectrum, the dataset written) and of a chain run of the maps and the Sobol batches
#: (the metrics only: the default study's batches of 200 `complete` runs took 25.5 s, about
#: 6e-7 s a sample beside their steps and chains).
_SECONDS_PER_SAMPLE = 2e-6
_CHAIN_SECONDS_PER_SAMPLE = 6e-7


def dynamics_job(runs: list[tuple[int, int, int]], extra_seconds: float = 0.0, *,
                 held: bool = False, per_run: tuple[float, float] = (0.0, 0.0),
                 per_sample: float = _SECONDS_PER_SAMPLE) -> dict[str, int]:
    """A job of sequential dynamics runs, each (output samples, RK4 steps at most, RK4 steps
    expected): the memory of the largest record, or with ``held`` of every record (a job
    that keeps each run until it writes them stacked, as the dynamics stage does), plus the
    bytes of ``per_run`` (bytes, seconds: what one run holds while it runs and frees
    before the next, a hunting run's static transmission error, :func:`hunting_static`);
    the time of the expected steps and every run's ``per_run`` seconds as the estimate, and
    the runtime asked for covers the most steps too."""
    records = [s for s, _, _ in runs]
    samples = (sum(records) if held else max(records)) if records else 0
    output = sum(s for s, _, _ in runs) * per_sample
    extra = extra_seconds + len(runs) * per_run[1]
    seconds = _START_SECONDS + extra + sum(n for _, _, n in runs) * SECONDS_PER_STEP + output
    longest = (_START_SECONDS + extra + sum(n for _, n, _ in runs) * SECONDS_PER_STEP * _RUNTIME_STEP_FACTOR
               + output)
    return {"mem_mb": _megabytes(samples * BYTES_PER_SAMPLE + (per_run[0] if runs else 0.0)),
            "runtime": max(_minutes(seconds), math.ceil(1.5 * longest / 60.0)), "seconds": seconds}


def _runs(config: Mapping[str, Any], speeds: list[float], hunting: bool, geometry: Any) -> list[tuple[int, int, int]]:
    from roughgear import config as cfg

    out = []
    for speed in speeds:
        samples, most = cfg.run_cost(config, speed, hunting=hunting, geometry=geometry)
        out.append((samples, most, cfg.run_cost(config, speed, hunting=hunting, geometry=geometry,
                                                expected=True)[1]))
    return out


def job_resources(rule: str, study: Any, **wildcards: str) -> dict[str, int]:
    """``mem_mb``, ``runtime`` (minutes, three times the estimate, at least 5) and ``seconds`` (the
    estimate) of a job of ``rule`` with ``wildcards`` in ``study`` (a
    :class:`~roughgear.study.Study`; the ``model`` wildcard picks its model's config, the
    study's reference model without it)."""
    from roughgear import config as cfg

    model = wildcards.get("model", study.reference)
    config = study.model_config(model)
    geometry = cfg.feasible_gear(config) if rule in ("dynamics", "map_part", "sensitivity_batch") else None
    if rule in ("surface", "two_flank", "asperities", "contact", "contact_bem", "contact_bem_elastic"):
        kind = {"two_flank": "surface", "contact_bem_elastic": "bem", "contact_bem": "bem"}.get(rule, rule)
        grid = int(cfg.surface_parameters(config, wildcards["surface"])["grid_points"])  # the BEM's too
        levels = int(config["contact"]["levels"]) if kind == "contact" else int(config["bem"]["levels"])
        return grid_job(kind, grid, levels if kind in ("contact", "bem") else 1)
    if rule == "mesh":
        return mesh_job(config["mesh"])
    if rule == "deviations":
        return deviations_job(config["gear"], config["deviations"])
    hunting = config["dynamics"]["record"] == "hunting"  # whole hunting periods per run
    if rule == "dynamics":
        # one operating point, every realisation of the model
        speed = [float(config["operating_points"][wildcards["operating_point"]]["speed_rpm"])]
        # every realisation's record is held until the stacked file is written
        n = len(study.realisations(model))
        if not hunting:
            return dynamics_job(_runs(config, speed, False, geometry) * n, held=True)
        # the hunting record, and its static transmission error over a hunting period
        return dynamics_job(_runs(config, speed, True, geometry) * n, held=True,
                            per_run=hunting_static(config, geometry))
    if rule == "map_part":
        maps = config["maps"]
        n_g = len(maps["fractal_roughness"])
        # every G at the base point; the sweeps at the base G, and at every G of the base D
        # (the part of the base D as the chain finds it: numpy.isclose)
        base = "dimension" not in wildcards or math.isclose(
            float(maps["fractal_dimension"][int(wildcards["dimension"])]),
            float(maps["base"]["fractal_dimension"]), rel_tol=1e-5, abs_tol=1e-8)
        sweeps = [float(s) for s in maps["speed_rpm"]] + [float(maps["base"]["speed_rpm"])] * len(maps["torque"])
        runs = _runs(config, [float(maps["base"]["speed_rpm"])], hunting, geometry) * n_g
        runs += _runs(config, sweeps, hunting, geometry) * (n_g if base else 1)
        grid = int(cfg.map_surface_parameters(config)["grid_points"])
        chain = n_g * _CHAIN_SECONDS + grid**2 * _CHAIN_SECONDS_PER_NODE
        # a part draws the deviations once and holds their separation (no static problem)
        out = dynamics_job(runs, extra_seconds=chain, per_run=(separation_bytes(config, geometry), 0.0),
                           per_sample=_CHAIN_SECONDS_PER_SAMPLE)
        # a chain point holds its map surface and its tables (the map grid, not the stages')
        out["mem_mb"] = max(out["mem_mb"], mesh_job(config["mesh"], models=1)["mem_mb"],
                            grid_job("surface", grid)["mem_mb"])
        return out
    if rule == "sensitivity_batch":
        bounds = config["sensitivity"]["bounds"]
        # the rows' speeds spread over the bounds: memory and the runtime asked at the slowest
        # (the longest record, the most steps), the estimate at the mean over the range
        low, high = float(min(bounds["speed_rpm"])), float(max(bounds["speed_rpm"]))
        spread = _runs(config, [low + (high - low) * k / 8.0 for k in range(9)], hunting, geometry)
        worst = (spread[0][0], spread[0][1], sum(n for _, _, n in spread) / len(spread))
        batch = int(config["sensitivity"]["batch_size"])
        grid = int(cfg.map_surface_parameters(config)["grid_points"])
        out = dynamics_job([worst] * batch, extra_seconds=batch * (_CHAIN_SECONDS + grid**2 * _CHAIN_SECONDS_PER_NODE),
                           per_run=(separation_bytes(config, geometry), 0.0), per_sample=_CHAIN_SECONDS_PER_SAMPLE)
        out["mem_mb"] = max(out["mem_mb"], mesh_job(config["mesh"], models=1)["mem_mb"],
                            grid_job("surface", grid)["mem_mb"])
        return out
    raise KeyError(f"no resource model for rule {rule!r}")


def _model_gathers(study: Any, model: str) -> tuple[int, int]:
    """The gather/summary jobs and the figure jobs ``model`` runs besides its per-realisation,
    per-point and per-part jobs (the workflow's rules; a stage another model serves is no
    job of this one): (gathers, figures)."""
    surfaces = study.surfaces(model)
    contact = [name for name in surfaces + study.specimens(model)
               if study.aggregate_home("contact", model, name) == model]
    mesh = [name for name in surfaces if study.aggregate_home("mesh", model, name) == model]
    gathers = len(contact) + len(mesh) + 2  # contact summaries, quasi-static tables, dynamics summary, lubrication
    figures = 1  # the dynamics figures
    if study.owns("contact", model):
        figures += 1  # the grade's contact figure
        if study.specimens(model):
            gathers, figures = gathers + 1, figures + 1  # Figs. 9-11 of the specimens
    if study.owns("mesh", model):
        gathers, figures = gathers + 1, figures + 1  # the face load
    if study.with_modification(model):
        gathers, figures = gathers + 1, figures + 1  # the transmission error and its Harris map
    if study.with_maps(model):
        gathers, figures = gathers + 1, figures + 1
    if study.with_sensitivity(model):
        gathers, figures = gathers + 2, figures + 1  # the samples, the indices
    return gathers, figures


def plan_estimate(study: Any) -> dict[str, float]:
    """The jobs of a study and their estimated CPU time, from the config alone.

    Counts, per model, the per-realisation jobs it writes itself (surfaces to mesh tables,
    the deviations), the dynamics jobs (one per operating point), the map parts and the
    sensitivity batches, then the BEM solves, each with its estimated seconds
    (:func:`job_resources`), and the gathers and figures of each model and of the study
    (:func:`_model_gathers`; :data:`_GATHER_SECONDS`, :data:`_FIGURE_SECONDS` each). Returns
    ``jobs``, ``cpu_seconds`` and, per family, ``jobs_<family>``.

    The per-job seconds are those the runtime requests start from, with their margins (the
    start-up, the step time): for the test profile the estimate is 350 s against the 244 s
    its 117 jobs took alone on the project's 2-core machine (1.4 x), for the default study
    3054 s against the 2165 s of its 306 jobs (1.4 x; both 2026-12-25, the default run
    beside other work: the Sobol batches had been estimated at 7-13 x their time); the counts
    are the plan's (117 and 306
    jobs for the test profile and the default study, as ``snakemake -n`` plans them besides
    its ``all`` job; tests/workflow/test_resources.py).
    """
    from roughgear import config as cfg
    from roughgear.sensitivity import batch_count

    counts: dict[str, float] = {}
    seconds = 0.0

    def add(family: str, n: int, rule: str, **wildcards: str) -> None:
        nonlocal seconds
        if n <= 0:
            return
        counts[f"jobs_{family}"] = counts.get(f"jobs_{family}", 0) + n
        seconds += n * job_resources(rule, study, **wildcards)["seconds"]

    gathers, figures = _STUDY_GATHERS, _STUDY_FIGURES
    for model in study.names:
        config = study.model_config(model)
        for rule in ("surface", "two_flank", "asperities", "contact", "mesh"):
            for surface, _ in study.owns(rule, model):
                add("surfaces" if rule != "mesh" else "mesh_dynamics", 1, rule, model=model, surface=surface)
        if study.with_deviations(model):
            for surface in study.surfaces(model):
                add("mesh_dynamics", len(study.seeds(model, surface)), "deviations", model=model, surface=surface)
        for point in config["operating_points"]:
            add("mesh_dynamics", 1, "dynamics", model=model, operating_point=point)
        if study.with_maps(model):
            seeds = int(config["maps"]["realisations"])
            for index in range(len(config["maps"]["fractal_dimension"])):
                add("maps", seeds, "map_part", model=model, dimension=str(index))
        if study.with_sensitivity(model):
            sens = config["sensitivity"]
            add("sensitivity", batch_count(sens["base_samples"], sens["morris"]["trajectories"],
                                           sens["batch_size"]), "sensitivity_batch", model=model)
        model_gathers, model_figures = _model_gathers(study, model)
        gathers, figures = gathers + model_gathers, figures + model_figures
    config = study.config
    if cfg.bem_enabled(config):
        for name in cfg.bem_surfaces(config):
            add("bem", 2 * len(config["bem"]["seeds"]), "contact_bem", surface=name)
        gathers, figures = gathers + 1, figures + 1
    counts["jobs_gathers"], counts["jobs_figures"] = gathers, figures
    jobs = sum(counts.values())
    return {"jobs": jobs, "cpu_seconds": seconds + gathers * _GATHER_SECONDS + figures * _FIGURE_SECONDS,
            **counts}
