# roughgear: how tooth-surface finish changes gear mesh stiffness and vibration.
#
# Results path scheme (one producing job per file):
#   results/surfaces/{surface}/seed{seed}.nc      stage 1, W-M surface (paper Eq. 1)
#   results/asperities/{surface}/seed{seed}.nc    stage 2, asperity catalogue (Algorithm 1, Eqs. 5-6)
#   results/contact/{surface}/seed{seed}.nc       stage 3, contact curves (Eqs. 3, 7-10)
#   results/contact/{surface}/summary.nc          ensemble of a surface's seeds
#   results/contact/{surface}/seed{seed}_bem.nc   FFT-BEM cross-check of stage 3 (only with bem enabled)
#   results/mesh/{surface}/seed{seed}.nc          stage 4, force-dependent mesh stiffness (Eqs. 11-12)
#   results/mesh/{surface}/quasi_static.nc        the tables at each operating torque (Fig. 14)
#   results/dynamics/{surface}/seed{seed}/{operating_point}.nc   stage 5, 6-DOF dynamics (Eqs. 13-16)
#   results/dynamics/summary.nc                   scalars and spectra of every run
#   results/deviations/{surface}/seed{seed}.nc    ISO 1328-1 flank deviations of both gears (variants)
#   results/variants/{variant}/...                a model variant's surfaces (two flanks), asperities,
#                                                 contact, mesh and dynamics in the layout above
#                                                 (config `variants`; docs/model.md "Model variants")
#   results/maps/parts/D{dimension}/seed{seed}.nc one D of the sensitivity maps, every G
#   results/maps/fig20.nc, fig21.nc, fig22.nc     sensitivity maps (Sec. 4), mean and spread over seeds
#   results/validation/sensitivity.csv, recommendation.csv   computed conclusions of Sec. 4
#   results/maps/sensitivity/samples.nc, batch{batch}.nc   SALib designs and their model runs
#   results/maps/sobol.nc                         Sobol indices and Morris screening (global sensitivity)
#   results/validation/sensitivity_ranking.csv    Sobol/Morris ranking beside the one-at-a-time one
#   results/roughgear.sqlite                      the result database (one gather job), query with roughgear.results
#   results/validation/table2.csv                 Table 2 check (simulated vs measured Ra)
#   results/validation/contact_specimens.csv      Fig. 11 metric of the Fig. 9 specimens
#   results/validation/bem_comparison.csv         proposed and traditional K(P) against the BEM per load decade
#   results/validation/vibration.csv              measured vs simulated vibration (only with validation.measured_vibration)
#   results/figures/vibration_measured.png        Figs. 16-17 with the measured RMS (only with measured files)
#   results/figures/*.png                         figures, registered with the report
# Logs mirror outputs under logs/, job benchmarks under benchmarks/jobs/ (a dynamics job, one
# operating point over every realisation: logs/.../dynamics/points/{operating_point}.log).
from snakemake.utils import min_version

min_version("9.0")


report: "workflow/report/workflow.rst"


# The study is config/config.yaml unless --configfile names another file, which then
# replaces it whole (a study is one file); --config KEY=VALUE overrides single keys.


include: "workflow/rules/common.smk"
include: "workflow/rules/surfaces.smk"
include: "workflow/rules/asperities.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/contact.smk"
include: "workflow/rules/bem.smk"
include: "workflow/rules/mesh.smk"
include: "workflow/rules/dynamics.smk"
include: "workflow/rules/variants.smk"
include: "workflow/rules/maps.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/database.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/vibration.smk"


rule all:
    default_target: True
    input:
        all_targets(),
