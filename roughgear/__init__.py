"""roughgear: how the finish of a tooth surface changes mesh stiffness and gear vibration.

The science of one paper (Zhang et al., rough-surface gear dynamics with truncated
asperities and force-dependent mesh stiffness), one module per pipeline stage:

- :mod:`roughgear.surface`: 3D Weierstrass-Mandelbrot surfaces (Eq. 1) and roughness statistics;
- :mod:`roughgear.asperity`: the hill-climbing asperity catalogue (Algorithm 1, Eqs. 4-6);
- :mod:`roughgear.contact`: single-asperity laws and rough-surface contact curves (Eqs. 3, 7-10);
- :mod:`roughgear.gear`: spur-gear geometry, tooth stiffness (potential energy) and ISO 6336;
- :mod:`roughgear.mesh`: force-dependent pair and mesh stiffness (Eqs. 11-12);
- :mod:`roughgear.dynamics`: the 6-DOF gear model and its compiled integrator (Eqs. 13-16);
- :mod:`roughgear.chain`: the whole chain in one process (surface to dynamics metrics), for
  the sensitivity maps and the global sensitivity analysis;
- :mod:`roughgear.stages`: one codec per pipeline stage (a config slice in, one call into the
  science, a self-describing dataset out, and its inverse reader);
- :mod:`roughgear.slices`: the config slice of every workflow rule; :mod:`roughgear.sources`:
  the package sources each workflow script imports (the rules' code inputs);
- :mod:`roughgear.database` and :mod:`roughgear.results`: the SQLite result database and its
  query helpers; :mod:`roughgear.config`, :mod:`roughgear.io`, :mod:`roughgear.plotting`.

All quantities are SI (m, N, Pa, s, rad) unless a name says otherwise.
"""

from __future__ import annotations

from roughgear.errors import ConfigError, DataError, NumericalError, RoughgearError

__version__ = "0.1.0"

__all__ = ["__version__", "ConfigError", "DataError", "NumericalError", "RoughgearError"]
