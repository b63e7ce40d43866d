"""End-to-end tests of the Snakemake workflow on config/test."""

import shutil

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

from roughgear.config import load_config, surface_seeds

from ..test_config import REFUSALS_BY_ID
from .conftest import TEST_CONFIG, copy_project, planned_outputs, refused_run, snakemake

pytestmark = pytest.mark.workflow

#: The test profile's run and its models' folders (roughgear.layout).
RUN = "results/test"
PAPER = f"{RUN}/paper"


def test_end_to_end_writes_every_surface_catalogue_and_table2(completed_run):
    config = load_config(TEST_CONFIG)
    for name in config["surfaces"]:
        for seed in surface_seeds(config, name):
            surface = xr.open_dataset(completed_run / f"{PAPER}/surfaces/{name}/seed{seed}.nc")
            assert surface["height"].attrs["units"] == "m"
            assert surface.attrs["fractal_dimension"] == config["surfaces"][name]["fractal_dimension"]
            assert abs(float(surface["height"].mean())) < 1e-20
            catalogue = xr.open_dataset(completed_run / f"{PAPER}/asperities/{name}/seed{seed}.nc")
            assert catalogue.sizes["asperity"] == catalogue.attrs["n_asperities"] > 0
            assert int(catalogue["basin_size"].sum()) + catalogue.attrs["n_unlabelled"] == surface["height"].size
            for var in catalogue.variables.values():
                assert "units" in var.attrs and "long_name" in var.attrs
    table = pd.read_csv(completed_run / f"{RUN}/validation/table2.csv")
    assert list(table.columns) == ["surface", "fractal_dimension", "fractal_roughness_m", "Ra_measured_m",
                                   "Ra_simulated_mean_m", "Ra_simulated_sd_m", "relative_error"]
    assert set(table["surface"]) == {"grade5", "grade6", "grade7"}
    # Table 2 holds: the simulated Ra is within the seed scatter (~11 %) of the measured one
    assert np.all(np.abs(table["relative_error"]) < 0.2)


def test_contact_curves_summaries_validation_and_figures(completed_run):
    config = load_config(TEST_CONFIG)
    for name in list(config["surfaces"]) + list(config["specimens"]["cases"]):
        for seed in surface_seeds(config, name) if name in config["surfaces"] else [0]:
            curves = xr.open_dataset(completed_run / f"{PAPER}/contact/{name}/seed{seed}.nc")
            assert list(curves["model"].values) == ["proposed", "traditional"]
            assert curves.sizes["level"] == config["contact"]["levels"]
            proposed = curves.sel(model="proposed")
            assert np.all(np.diff(proposed["n_contacts"].values) >= 0)
            assert np.all(proposed["stiffness"].values[proposed["n_contacts"].values > 0] > 0)
            assert curves["stiffness"].attrs["units"] == "N m-1"
            assert curves.attrs["nominal_area"] > 0
        summary = xr.open_dataset(completed_run / f"{PAPER}/contact/{name}/summary.nc")
        assert set(summary["stiffness_mean"].dims) == {"model", "load"}
    table = pd.read_csv(completed_run / f"{PAPER}/validation/contact_specimens.csv")
    assert set(table["specimen"]) == set(config["specimens"]["cases"])
    assert table["mean_relative_error"].isna().all()  # no measured data shipped, none invented
    assert table["status"].str.startswith("not available").all()
    for figure in ("fig09_contact_stiffness", "fig10_asperity_scales", "fig11_relative_error",
                   "contact_stiffness_grades"):
        png = completed_run / f"{PAPER}/figures/{figure}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bem_cross_check_curves_comparison_and_figure(completed_run):
    pytest.importorskip("ContactMechanics")
    config = load_config(TEST_CONFIG)
    assert config["bem"]["enabled"] == "auto"  # auto with the library installed: the outputs are targets
    assert config["bem"]["surfaces"] == ["grade6"]  # the profile solves one grade (seed 0)
    for name in config["bem"]["surfaces"]:
        bem = xr.open_dataset(completed_run / f"{PAPER}/contact/{name}/seed0_bem.nc")
        assert bem.sizes["level"] == config["bem"]["levels"]
        for var in bem.variables.values():
            assert "units" in var.attrs and "long_name" in var.attrs
        assert np.all(np.diff(bem["load"].values) > 0) and np.all(bem["stiffness"].values >= 0)
        assert bem["stiffness"].values[-1] > 0
        assert not (completed_run / f"{PAPER}/contact/{name}/seed1_bem.nc").exists()
        elastic = xr.open_dataset(completed_run / f"{PAPER}/contact/{name}/seed0_bem_elastic.nc")
        assert elastic.attrs["plasticity"] == 0 and elastic.sizes["contact_level"] == config["contact"]["levels"]
    assert not (completed_run / f"{PAPER}/contact/grade5/seed0_bem.nc").exists()
    table = pd.read_csv(completed_run / f"{PAPER}/validation/bem_comparison.csv")
    assert set(table["surface"]) == set(config["bem"]["surfaces"])
    assert set(table["hardness"]) == {"default", "elastic"}
    assert set(table.loc[table["hardness"] == "elastic", "model"]) == {"proposed"}
    assert set(table["model"]) == {"proposed", "traditional"}
    assert np.all(np.isfinite(table.loc[table["model"] == "proposed", "mean_relative_difference"]))
    np.testing.assert_allclose(table["load_high_N"], 10 * table["load_low_N"], rtol=1e-9)
    png = completed_run / f"{PAPER}/figures/contact_bem.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_mesh_tables_and_quasi_static_for_every_grade(completed_run):
    config = load_config(TEST_CONFIG)
    for name in config["surfaces"]:
        for seed in surface_seeds(config, name):
            tables = xr.open_dataset(completed_run / f"{PAPER}/mesh/{name}/seed{seed}.nc")
            assert list(tables["contact_model"].values) == ["proposed", "traditional", "hertz"]
            assert tables["mesh_stiffness"].dims == ("contact_model", "cycle_position", "force")
            assert tables["pair_force"].dims == ("contact_model", "position", "deflection")
            assert "roll_angle" in tables.coords and tables.attrs["contact_ratio"] > 1
            assert np.all(tables["mesh_stiffness"].values > 0)
        quasi = xr.open_dataset(completed_run / f"{PAPER}/mesh/{name}/quasi_static.nc")
        torques = sorted({op["torque"] for op in config["operating_points"].values()})
        assert list(quasi["torque"].values) == torques
    png = completed_run / f"{RUN}/figures/fig14_mesh_cycle.png"
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_changing_one_grade_reruns_its_chain_the_dynamics_and_the_gathers(completed_run, tmp_path):
    workdir = copy_project(tmp_path)
    shutil.copytree(completed_run / "results", workdir / "results")
    shutil.copytree(completed_run / ".snakemake", workdir / ".snakemake")
    study = yaml.safe_load(TEST_CONFIG.read_text())
    (workdir / "study.yaml").write_text(yaml.safe_dump(study))
    unchanged = snakemake(workdir, "-n", "--configfile", "study.yaml")
    assert planned_outputs(unchanged.stdout) == set(), unchanged.stdout
    study["surfaces"]["grade6"]["fractal_roughness"] = 9.0e-10
    (workdir / "study.yaml").write_text(yaml.safe_dump(study))
    changed = snakemake(workdir, "-n", "--configfile", "study.yaml")
    seeds = range(study["surface_defaults"]["realisations"])
    expected = {f"{PAPER}/surfaces/grade6/seed{s}.nc" for s in seeds}
    expected |= {f"{PAPER}/asperities/grade6/seed{s}.nc" for s in seeds}
    expected |= {f"{PAPER}/contact/grade6/seed{s}.nc" for s in seeds}
    expected |= {f"{PAPER}/contact/grade6/summary.nc"}
    expected |= {f"{PAPER}/mesh/grade6/seed{s}.nc" for s in seeds} | {f"{PAPER}/mesh/grade6/quasi_static.nc"}
    # the gathers that read grade 6: the Table 2 check and the figures of all grades; the
    # paper model's dynamics: one job per operating point runs every realisation into one
    # file, so each point's job reruns (the other grades' numbers unchanged:
    # test_same_config_gives_bit_identical_files_at_every_stage pins that a job's files
    # depend on its inputs only); the complete models do not run grade 6 in the profile
    config = load_config(TEST_CONFIG)
    expected |= {f"{PAPER}/dynamics/{p}.nc" for p in config["operating_points"]}
    expected |= {f"{RUN}/validation/table2.csv", f"{PAPER}/figures/contact_stiffness_grades.png",
                 f"{RUN}/figures/fig14_mesh_cycle.png", f"{RUN}/figures/static_te_mesh_cycle.png",
                 f"{PAPER}/dynamics/summary.nc",
                 f"{RUN}/roughgear.sqlite"}
    expected |= {f"{PAPER}/figures/fig{n}_{name}.png" for n, name in
                 ((15, "acceleration"), (18, "spectra_speed"), (19, "spectra_load"))}
    expected |= {f"{RUN}/figures/fig16_rms_load.png", f"{RUN}/figures/fig17_rms_speed.png"}
    # the grade effect and the dynamic factor read the paper model's summary; its
    # lubrication check reads the grade's flanks
    expected |= {f"{RUN}/validation/grade_effect.csv", f"{RUN}/validation/grade_change.csv",
                 f"{RUN}/figures/grade_effect.png", f"{RUN}/figures/grade_split.png",
                 f"{RUN}/validation/dynamic_factor.csv",
                 f"{RUN}/validation/modes.csv", f"{RUN}/figures/dynamic_factor.png",
                 f"{PAPER}/dynamics/lubrication.nc"}
    # the face-load check reads every mesh table of the paper's model
    expected |= {f"{PAPER}/validation/face_load.nc", f"{PAPER}/figures/face_load.png"}
    # the maps mark every grade at its (D3, G3): their figures redraw (the maps do not rerun)
    expected |= {f"{PAPER}/figures/fig{n}_{name}.png" for n, name in
                 ((20, "mesh_stiffness_factors"), (21, "max_mesh_stiffness_maps"), (22, "vibration_maps"))}
    from roughgear.contact.bem import bem_available

    if bem_available():  # the BEM cross-check solves grade 6 seed 0 and gathers it
        expected |= {f"{PAPER}/contact/grade6/seed0_bem.nc", f"{PAPER}/contact/grade6/seed0_bem_elastic.nc",
                     f"{PAPER}/validation/bem_comparison.csv",
                     f"{PAPER}/figures/contact_bem.png"}
    assert planned_outputs(changed.stdout) == expected


# one output of each stage that computes numbers from a seed (the gathers only copy them)
RERUN_PATTERNS = ("test/paper/surfaces/grade5/seed1.nc", "test/paper/asperities/grade6/seed0.nc",
                  "test/paper/contact/grade7/seed1.nc", "test/paper/mesh/grade5/seed0.nc",
                  "test/paper/dynamics/op2.nc", "test/paper/maps/parts/D1/seed1.nc",
                  "test/paper/maps/sensitivity/batch0.nc", "test/validation/table2.csv",
                  # the complete model's two-flank surface, the deviations and runs with them
                  "test/complete/two_flank/grade7/seed0.nc", "test/complete_deviations/deviations/grade5/seed0.nc",
                  "test/complete_deviations/dynamics/op1.nc")


@pytest.mark.after_run_long
def test_same_config_gives_bit_identical_files_at_every_stage(completed_run, tmp_path):
    """Rerun one job of each computing stage from the session run's inputs: same files, bit for bit.

    With the session run itself a killed-and-resumed one (conftest.py), this is the check
    that the same config and seed give the same numbers: each job here starts afresh in a
    new process, from the same inputs, and must write exactly the file the session wrote.
    """
    workdir = tmp_path / "run"
    shutil.copytree(completed_run, workdir, symlinks=True)
    matches = {pattern: sorted((workdir / "results").glob(pattern)) for pattern in RERUN_PATTERNS}
    assert all(matches.values()), [pattern for pattern, found in matches.items() if not found]
    targets = sorted(str(path.relative_to(workdir)) for found in matches.values() for path in found)
    for target in targets:
        (workdir / target).unlink()
    snakemake(workdir, *targets, "--cores", "2", "--configfile", "study.yaml")  # deleted: so rewritten
    for target in targets:
        if target.endswith(".nc"):
            with xr.open_dataset(completed_run / target) as first, xr.open_dataset(workdir / target) as second:
                xr.testing.assert_identical(first.load(), second.load())
        else:
            assert (completed_run / target).read_bytes() == (workdir / target).read_bytes()


# Three refusals run through `snakemake` itself: a schema error, a cross-key error and a
# malformed data file. Every refusal case, these three included, is checked in process
# against the Snakefile's validation calls in tests/test_config.py (REFUSALS).
END_TO_END = ("surfaces.grade5.fractal_dimension=3.2", "mesh.max_force=10.0", "measured_stiffness: NaN in a data row")


@pytest.mark.parametrize("case", [REFUSALS_BY_ID[name] for name in END_TO_END], ids=END_TO_END)
def test_refused_study_stops_before_any_job_and_writes_nothing(tmp_path, case):
    workdir = copy_project(tmp_path)
    last = refused_run(workdir, case.build(workdir))
    assert case.matches(last), last


def test_a_key_given_twice_in_the_config_file_is_refused_before_any_job(tmp_path):
    """Snakemake's reader keeps the last of two equal keys; the workflow refuses the file."""
    workdir = copy_project(tmp_path)
    (workdir / "study.yaml").write_text(TEST_CONFIG.read_text() + "base_seed: 8\n")
    result = snakemake(workdir, "--cores", "1", "--configfile", "study.yaml", check=False)
    assert result.returncode != 0 and not (workdir / "results").exists()
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("roughgear config error: config file") and "key 'base_seed' appears twice" in last, last


def test_an_unknown_target_is_refused_in_one_line_before_any_job(tmp_path):
    """A target the rules' patterns accept but the study does not have (roughgear.targets;
    the other cases in-process in tests/test_targets.py)."""
    workdir = copy_project(tmp_path)
    shutil.copy2(TEST_CONFIG, workdir / "study.yaml")
    target = "results/test/paper/maps/parts/D99/seed0.nc"
    result = snakemake(workdir, target, "--cores", "1", "--configfile", "study.yaml", check=False)
    assert result.returncode != 0 and not (workdir / "results").exists()
    last = result.stderr.strip().splitlines()[-1]
    assert last == (f"roughgear target error: target {target!r}: dimension index 99 is beyond the maps grid "
                    "(config maps.fractal_dimension has 2 values: D0 to D1)"), last
    assert "Traceback" not in result.stderr


def _rerun_plan(completed_run, tmp_path, change):
    """Planned outputs of `snakemake -n` after `change(workdir, study)` on a copy of a finished run."""
    workdir = copy_project(tmp_path)
    shutil.copytree(completed_run / "results", workdir / "results")
    shutil.copytree(completed_run / ".snakemake", workdir / ".snakemake")
    study = yaml.safe_load(TEST_CONFIG.read_text())
    change(workdir, study)
    (workdir / "study.yaml").write_text(yaml.safe_dump(study, sort_keys=False))
    return planned_outputs(snakemake(workdir, "-n", "--configfile", "study.yaml").stdout)


def test_changing_one_operating_point_reruns_only_what_depends_on_it(completed_run, tmp_path):
    def change(workdir, study):
        study["operating_points"] = load_config(TEST_CONFIG)["operating_points"]
        study["operating_points"]["op2"]["torque"] = 275.0

    planned = _rerun_plan(completed_run, tmp_path, change)
    assert planned, "a torque change must rerun something"
    # each model's op2 dynamics (one job per operating point runs every realisation), the
    # quasi-static tables (they list the torques), and the gathers and figures that read them
    models = ("paper", "complete", "complete_deviations", "complete_face")
    # (the face-load and transmission-error checks list the operating points too)
    allowed = tuple(f"{RUN}/{m}/{part}" for m in models
                    for part in ("dynamics/", "mesh/grade", "figures/", "validation/face_load.nc",
                                 "validation/transmission_error.nc"))
    # (each model's lubrication check lists the operating points; the dynamic factor and
    # the modes read the summaries)
    allowed += (f"{RUN}/figures/", f"{RUN}/roughgear.sqlite", f"{RUN}/validation/grade_",
                f"{RUN}/validation/dynamic_factor.csv", f"{RUN}/validation/modes.csv")
    assert all(path.startswith(allowed) for path in planned), sorted(planned)
    assert {f"{RUN}/{m}/dynamics/lubrication.nc" for m in models} <= planned
    assert all("quasi_static" in path for path in planned if "/mesh/" in path)
    runs = [path for path in planned if "/dynamics/op" in path]  # not the lubrication files
    assert {f"{RUN}/{m}/dynamics/op2.nc" for m in models} == set(runs), sorted(runs)
    assert not any(f"/{stage}/" in path for stage in ("surfaces", "two_flank", "asperities", "contact", "maps")
                   for path in planned)


def test_editing_a_dynamics_module_reruns_dynamics_not_surfaces(completed_run, tmp_path):
    def change(workdir, study):
        module = workdir / "roughgear" / "dynamics" / "signals.py"
        module.write_text(module.read_text() + "\n# an edit\n")

    planned = _rerun_plan(completed_run, tmp_path, change)
    assert f"{PAPER}/dynamics/op1.nc" in planned
    assert not any(f"/{stage}/" in path for stage in ("surfaces", "two_flank", "asperities", "contact", "mesh")
                   for path in planned), sorted(planned)


def test_map_datasets_and_conclusions(completed_run):
    config = load_config(TEST_CONFIG)
    fig21 = xr.open_dataset(completed_run / f"{PAPER}/maps/fig21.nc")
    assert set(fig21["max_mesh_stiffness_G_D"].dims) == {"fractal_roughness", "fractal_dimension"}
    assert fig21.sizes["seed"] == config["maps"]["realisations"]
    assert fig21["torque"].attrs["units"] == "N m" and fig21["fractal_roughness"].attrs["units"] == "m"
    fig22 = xr.open_dataset(completed_run / f"{PAPER}/maps/fig22.nc")
    assert np.all(fig22["rms_acceleration"].values > 0)
    sensitivity = pd.read_csv(completed_run / f"{PAPER}/validation/sensitivity.csv")
    assert set(sensitivity["parameter"]) == {"torque", "speed", "fractal_dimension", "fractal_roughness"}
    recommendation = pd.read_csv(completed_run / f"{PAPER}/validation/recommendation.csv")
    assert recommendation["recommended_fractal_dimension"].iloc[0] in config["maps"]["fractal_dimension"]


def test_global_sensitivity_dataset_figure_and_database_table(completed_run):
    from roughgear import results

    config = load_config(TEST_CONFIG)["sensitivity"]
    indices = xr.open_dataset(completed_run / f"{PAPER}/maps/sobol.nc")
    assert set(indices["output"].values) == {"max_mesh_stiffness", "rms_acceleration"}
    assert set(indices["parameter"].values) == {"torque", "speed", "fractal_dimension", "fractal_roughness"}
    assert indices.attrs["n_sobol"] == 6 * config["base_samples"]
    assert indices.attrs["n_morris"] == 5 * config["morris"]["trajectories"]
    for name in ("S1", "S1_conf", "ST", "ST_conf", "morris_mu_star", "morris_mu_star_conf"):
        assert np.all(np.isfinite(indices[name].values)), name
        assert indices[name].attrs["units"] == "1"
    assert np.all(indices["ST_conf"].values >= 0) and np.all(indices["morris_mu_star"].values >= 0)
    ranking = pd.read_csv(completed_run / f"{PAPER}/validation/sensitivity_ranking.csv")
    assert len(ranking) == 8 and set(ranking["rank_oat"]) <= {1, 2, 3, 4}
    png = completed_run / f"{PAPER}/figures/sobol_indices.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = results.read("sensitivity_indices", completed_run / f"{RUN}/roughgear.sqlite")
    assert len(table) == 2 * 4 * 5
    assert np.all(np.isfinite(table["value"]))
    st = table[(table["index"] == "ST") & (table["output"] == "rms_acceleration") & (table["parameter"] == "torque")]
    assert float(st["value"].iloc[0]) == float(indices["ST"].sel(output="rms_acceleration", parameter="torque"))


def test_result_database_holds_every_table_and_answers_queries(completed_run):
    from roughgear import results

    database = completed_run / f"{RUN}/roughgear.sqlite"
    config = load_config(TEST_CONFIG)
    assert set(results.tables(database)) >= {"surfaces", "contact", "mesh", "dynamics", "maps", "validation"}
    surfaces = results.read("surfaces", database)
    n_realisations = sum(len(surface_seeds(config, n)) for n in config["surfaces"]) + len(config["specimens"]["cases"])
    assert len(surfaces[surfaces["model"] == "paper"]) == n_realisations
    # the complete models run two grades at seed 0 in the profile, on two flanks
    assert len(surfaces[surfaces["model"] == "complete"]) == 2
    dynamics = results.read("dynamics", database, surface="grade6", model="paper")
    assert len(dynamics) == len(surface_seeds(config, "grade6")) * len(config["operating_points"])
    from roughgear.stages.dynamics import runs_of

    run = next(r for r in runs_of(xr.open_dataset(completed_run / f"{PAPER}/dynamics/op2.nc"))
               if r.attrs["surface"] == "grade6" and r.attrs["seed"] == 1)
    row = dynamics[(dynamics["seed"] == 1) & (dynamics["operating_point"] == "op2")]
    assert float(row["rms_acceleration_m_s2"].iloc[0]) == float(run["rms_acceleration"])
    assert {"harmonic_1_m_s2", "harmonic_5_m_s2", "mesh_frequency_Hz"} <= set(dynamics.columns)
    counts = results.query("select model, contact_model, count(*) as n from contact group by model, contact_model",
                           database)
    assert set(counts["contact_model"]) == {"proposed", "traditional"}
    models = {"paper", "complete", "complete_deviations", "complete_face"}
    assert set(counts["model"]) == models
    assert set(results.read("dynamics", database)["model"]) == models
    # the study's answer: every model's rows, one model selected by a filter
    change = results.read("grade_change", database, model="complete_face", metric="rms_acceleration")
    assert set(change["model"]) == {"complete_face"} and len(change) == len(config["operating_points"])
    assert set(results.read("dynamic_factor", database)["model"]) == models
    assert len(results.read("maps", database)) > 0
    assert set(results.read("validation", database)["check_name"]) == {"table2", "contact_specimens"}


def test_report_builds_offline_with_every_figure(completed_run):
    snakemake(completed_run, "--configfile", "study.yaml", "--report", f"{RUN}/report.html")
    html = (completed_run / f"{RUN}/report.html").read_text(errors="replace")
    for figure in ("fig09_contact_stiffness", "fig14_mesh_cycle", "fig15_acceleration", "fig19_spectra_load",
                   "fig20_mesh_stiffness_factors", "fig21_max_mesh_stiffness_maps", "fig22_vibration_maps",
                   "sobol_indices"):
        assert figure in html, figure


def test_figure_settings_rerun_only_their_figures(completed_run, tmp_path):
    def change(workdir, study):
        study.setdefault("dynamics", {})["figure_mesh_periods"] = 3
        study.setdefault("asperities", {})["figure_level_fraction"] = 0.25
        study.setdefault("contact", {})["summary_loads"] = 150  # the ensemble summaries only

    planned = _rerun_plan(completed_run, tmp_path, change)
    assert {f"{PAPER}/figures/fig15_acceleration.png", f"{PAPER}/figures/fig10_asperity_scales.png"} <= planned
    assert not any(f"/{stage}/" in path for stage in ("surfaces", "two_flank", "asperities", "mesh", "dynamics",
                                                      "maps") for path in planned), sorted(planned)
    assert not any("/contact/" in path and not path.endswith("summary.nc") for path in planned)


def test_report_builds_when_an_optional_stage_has_not_run_yet(completed_run, tmp_path):
    """The README's order: the run, then the test command (which installs the BEM extra and
    so adds the BEM rules to the DAG), then the report: the BEM figure does not exist yet."""
    workdir = copy_project(tmp_path)
    shutil.copytree(completed_run / "results", workdir / "results")
    shutil.copytree(completed_run / ".snakemake", workdir / ".snakemake")
    shutil.copy2(completed_run / "study.yaml", workdir / "study.yaml")
    (workdir / f"{PAPER}/figures/contact_bem.png").unlink(missing_ok=True)
    snakemake(workdir, "--configfile", "study.yaml", "--report", f"{RUN}/report.html")
    html = (workdir / f"{RUN}/report.html").read_text(errors="replace")
    # a figure of the report is an entry "path": {"name": ...} (rule metadata names outputs too)
    assert f'"{RUN}/figures/fig14_mesh_cycle.png": {{"name"' in html
    assert f'"{PAPER}/figures/contact_bem.png": {{"name"' not in html


def test_installing_the_bem_extra_adds_no_job_to_a_finished_run_and_says_how_to_ask(completed_run, tmp_path):
    """bem.enabled auto: a run finished without the cross-check (its BEM files absent) does
    not get its jobs silently once the library is there; one line names them."""
    workdir = tmp_path / "run"
    shutil.copytree(completed_run, workdir, symlinks=True)
    bem = sorted(p for p in (workdir / RUN).rglob("*") if p.is_file() and "bem" in p.name and not p.name.startswith("."))
    assert bem, "the test profile runs the BEM cross-check"
    for path in bem:
        path.unlink()
    dry = snakemake(workdir, "-n", "--configfile", "study.yaml")
    assert planned_outputs(dry.stdout) == set(), dry.stdout
    (line,) = [l for l in dry.stderr.splitlines() if "BEM cross-check would add" in l]
    assert "would add 4 jobs to this finished run" in line and "or set bem.enabled: true" in line, line
    asked = line.split("`snakemake -j2 ", 1)[1].split("`", 1)[0].split()
    planned = planned_outputs(snakemake(workdir, "-n", *asked, "--configfile", "study.yaml").stdout)
    assert set(asked) <= planned and any(p.endswith("_bem.nc") for p in planned), sorted(planned)
