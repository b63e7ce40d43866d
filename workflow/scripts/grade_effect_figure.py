"""Rule `grade_effect_figure`: the grade-effect tables as figures -> results/{run}/figures/
grade_effect.png (per grade and model) and grade_split.png (the change's roughness and
deviation parts)."""

from roughgear import plotting_validation
from roughgear.io import read_csv
from roughgear.scripting import script_logging

with script_logging(snakemake.log[0]):
    change = read_csv(snakemake.input.change)
    plotting_validation.grade_effect_figure(read_csv(snakemake.input.effect), change, snakemake.output.effect)
    plotting_validation.grade_split_figure(change, snakemake.output.split)
