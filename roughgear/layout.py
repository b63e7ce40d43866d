"""The results layout: the one place that says where each output file of a study lives.

Every file of a study is under ``results/{run}/``: a model's files under
``results/{run}/{model}/``, the files that compare models (the grade effect, Figs. 14,
16 and 17, the result database) and the study's own checks (Table 2) beside them. The
workflow's rules, the result database's file discovery, the variable catalogue
(:mod:`roughgear.variables`) and ``docs/results.md`` all take their paths from
:data:`PATTERNS`; nothing parses a path back.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

__all__ = ["RESULTS", "PATTERNS", "FIGURES", "RUN_FIGURES", "path", "pattern", "relative"]

#: The folder every study's results go under.
RESULTS = "results"

#: The figures of one model (Figs. 9-11, 15, 18-22 and the global sensitivity), file names.
FIGURES: Mapping[str, str] = MappingProxyType({
    "fig09": "fig09_contact_stiffness.png",
    "fig10": "fig10_asperity_scales.png",
    "fig11": "fig11_relative_error.png",
    "grades_contact": "contact_stiffness_grades.png",
    "fig15": "fig15_acceleration.png",
    "fig18": "fig18_spectra_speed.png",
    "fig19": "fig19_spectra_load.png",
    "fig20": "fig20_mesh_stiffness_factors.png",
    "fig21": "fig21_max_mesh_stiffness_maps.png",
    "fig22": "fig22_vibration_maps.png",
    "sobol": "sobol_indices.png",
    "contact_bem": "contact_bem.png",
    "harris_map": "harris_map.png",
    "loaded_te": "loaded_transmission_error.png",
    "face_load": "face_load.png",
    "vibration_measured": "vibration_measured.png",
})

#: The figures that set the models of a study side by side, file names.
RUN_FIGURES: Mapping[str, str] = MappingProxyType({
    "fig14": "fig14_mesh_cycle.png",
    "static_te": "static_te_mesh_cycle.png",
    "fig16": "fig16_rms_load.png",
    "fig17": "fig17_rms_speed.png",
    "grade_effect": "grade_effect.png",
    "grade_split": "grade_split.png",
    "dynamic_factor": "dynamic_factor.png",
    "robustness": "robustness.png",
})

#: Kind of output -> its path under ``results/{run}/`` (fields in braces).
PATTERNS: Mapping[str, str] = MappingProxyType({
    # stages 1-4, one file per realisation (a model may read another model's: roughgear.study)
    "surface": "{model}/surfaces/{surface}/seed{seed}.nc",
    "two_flank": "{model}/two_flank/{surface}/seed{seed}.nc",
    "asperities": "{model}/asperities/{surface}/seed{seed}.nc",
    "contact": "{model}/contact/{surface}/seed{seed}.nc",
    "contact_summary": "{model}/contact/{surface}/summary.nc",
    "contact_bem": "{model}/contact/{surface}/seed{seed}_bem.nc",
    "contact_bem_elastic": "{model}/contact/{surface}/seed{seed}_bem_elastic.nc",
    "mesh": "{model}/mesh/{surface}/seed{seed}.nc",
    "quasi_static": "{model}/mesh/{surface}/quasi_static.nc",
    "transmission_error": "{model}/validation/transmission_error.nc",
    "face_load": "{model}/validation/face_load.nc",
    "deviations": "{model}/deviations/{surface}/seed{seed}.nc",
    # stage 5: one file per operating point, every realisation of the model stacked
    "dynamics": "{model}/dynamics/{operating_point}.nc",
    "dynamics_summary": "{model}/dynamics/summary.nc",
    "lubrication": "{model}/dynamics/lubrication.nc",
    # sensitivity maps and global sensitivity
    "map_part": "{model}/maps/parts/D{dimension}/seed{seed}.nc",
    "fig20": "{model}/maps/fig20.nc",
    "fig21": "{model}/maps/fig21.nc",
    "fig22": "{model}/maps/fig22.nc",
    "sensitivity": "{model}/validation/sensitivity.csv",
    "recommendation": "{model}/validation/recommendation.csv",
    "sensitivity_samples": "{model}/maps/sensitivity/samples.nc",
    "sensitivity_batch": "{model}/maps/sensitivity/batch{batch}.nc",
    "sobol": "{model}/maps/sobol.nc",
    "sensitivity_ranking": "{model}/validation/sensitivity_ranking.csv",
    # checks of one model
    "contact_specimens": "{model}/validation/contact_specimens.csv",
    "bem_comparison": "{model}/validation/bem_comparison.csv",
    "vibration": "{model}/validation/vibration.csv",
    "figure": "{model}/figures/{figure}",
    # the study's own and the models side by side
    "table2": "validation/table2.csv",
    "grade_effect": "validation/grade_effect.csv",
    "grade_change": "validation/grade_change.csv",
    "dynamic_factor": "validation/dynamic_factor.csv",
    "modes": "validation/modes.csv",
    "robustness": "validation/robustness.csv",
    "robustness_verdict": "validation/robustness_verdict.csv",
    "run_figure": "figures/{figure}",
    "database": "roughgear.sqlite",
})


def relative(kind: str) -> str:
    """The pattern of ``kind`` under the run folder, fields in braces."""
    return PATTERNS[kind]


def pattern(kind: str, run: str) -> str:
    """The path pattern of ``kind`` in run ``run``, its other fields as ``{name}`` wildcards."""
    return f"{RESULTS}/{run}/{PATTERNS[kind]}"


def path(kind: str, run: str, **fields: object) -> str:
    """The path of one file of ``kind`` in run ``run``.

    Raises
    ------
    KeyError
        If ``kind`` is unknown or a field of its pattern is missing.
    """
    return pattern(kind, run).format(**fields)


def figure(run: str, model: str, name: str) -> str:
    """The path of figure ``name`` (a key of :data:`FIGURES`) of ``model``."""
    return path("figure", run, model=model, figure=FIGURES[name])


def run_figure(run: str, name: str) -> str:
    """The path of figure ``name`` (a key of :data:`RUN_FIGURES`) of the whole run."""
    return path("run_figure", run, figure=RUN_FIGURES[name])
