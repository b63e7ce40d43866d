# Software of the BEM cross-check rules: roughgear with its optional extra `bem`
# (ContactMechanics). Used only with `snakemake --sdm conda`.
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - pip
  - pip:
      - -e ../..[bem]
