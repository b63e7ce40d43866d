# roughgear: full reproduction of the paper (Zhang et al.), every value with its unit.
# Keys, units, defaults and the rules they affect: config/README.md.
# Lengths in m, forces in N, moduli in Pa (SI) unless the key name says otherwise.

base_seed: 20240615

# Shared by every surface below unless a surface overrides a key.
surface_defaults:
  sample_length: 6.4e-4       # m; reference A.3: one L reproduces Table 2's Ra for all grades
  grid_points: 512            # nodes per side (dx = 1.25 um)
  ridges: 10                  # M of Eq. 1
  gamma: 1.5                  # paper, after ref. [28]
  cutoff_length: 3.258e-9     # m; L_s = six lattice distances (6 x 0.543 nm), paper ref. [27]
  cap_n_max_at_nyquist: true  # n_max = min(30, 13) at N = 512
  realisations: 3             # seeds 0, 1, 2 per surface

# Paper Table 2: D3, G3 fitted by the authors and the measured Ra of each precision grade.
surfaces:
# accuracy_grade: the ISO 1328-1 flank tolerance class of the gears with that finish (the
# variants with deviations draw their pitch and profile deviations from it, beyond the paper);
# deviation_fraction: the share of each tolerance a typical gear uses.
  grade5:
    fractal_dimension: 2.5395
    fractal_roughness: 1.0191e-9    # m
    Ra_measured: 3.164e-7           # m (0.3164 um)
    accuracy_grade: 5
    deviation_fraction: 0.5
  grade6:
    fractal_dimension: 2.5068
    fractal_roughness: 8.2493e-10   # m
    Ra_measured: 4.059e-7           # m (0.4059 um)
    accuracy_grade: 6
    deviation_fraction: 0.5
  grade7:
    fractal_dimension: 2.4516
    fractal_roughness: 2.9945e-10   # m
    Ra_measured: 5.111e-7           # m (0.5111 um)
    accuracy_grade: 7
    deviation_fraction: 0.5

# Model variants beside the paper's model (which is the rest of this file, unchanged): each
# runs for every grade, seed and operating point in results/variants/<name>/ (docs/model.md,
# "Model variants"). `complete`: both flanks rough, case-hardened flanks, the rough layer in
# series with the bulk Hertz contact under the Hertz strip's pressure; `complete_deviations`:
# the same contact, and the grade's ISO 1328-1 pitch and profile deviations in the dynamics.
# Both record one hunting-tooth period (1190 mesh periods for 35/34).
variants:
  complete:
    flanks: 2
    material: case_hardened_steel   # H = 6.84 GPa (60 HRC); the paper's soft steel is gear_steel
    contact_law: series
    rough_pressure_area: hertz_strip
  complete_deviations:
    contact_of: complete             # the same surfaces, contact curves and mesh tables
    deviations: true

asperities:
  eq5_factor: 1                     # l = pi r_t / arccos(d/A) (geometric); 2 = as printed
  catalogue_levels: [0.9, 0.75, 0.5, 0.25]   # flat heights / highest peak for the listed l_i, G_i, n_i

validation:
  table2_realisations: 100          # seeds per grade for the Table 2 Ra check

# Global sensitivity (Sobol, Morris) over the extents of the maps grids; one model run at the
# 256 x 256 map surface takes 0.2-0.4 s, so 6 x 256 + 5 x 20 = 1636 runs cost ~4-6 min on 2 cores.
sensitivity:
  base_samples: 256                 # N (power of two): 6 N Saltelli runs
  morris: {trajectories: 20, levels: 4}
  batch_size: 200                   # runs per batch job (9 jobs)
  num_resamples: 1000               # bootstrap resamples of the confidence intervals
  conf_level: 0.95
  seed: 20240615                    # scrambling, trajectories, bootstrap
  realisation_seed: 0               # one surface realisation for every sample (common random numbers)
  bounds: {}                        # null per key (default) = the extent of that maps grid

# FFT-BEM cross-check of the contact stage (needs the extra roughgear[bem]; auto = run only
# when ContactMechanics is installed). 24 of the 300 levels, 3 solves each, on 512 x 512:
# ~2-3 min per grade on one core.
bem:
  enabled: auto                     # auto | true (required) | false (off)
  surfaces: null                    # null = every grade
  seeds: [0]
  levels: 24
  plasticity: true                  # pressure capped at the hardness
  tolerance: 1.0e-6
