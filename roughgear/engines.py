"""Which path a stage takes: its vectorised numpy code or its compiled (numba) kernel.

The kernels (:mod:`roughgear.contact._compiled`, :mod:`roughgear._catalogue_compiled`,
:mod:`roughgear._mesh_compiled`) give the numpy paths' numbers; they differ in cost only.
Importing numba costs about 0.3 s, more than a stage job of the default size spends in the
numpy path, so ``"auto"`` compiles where numba is already loaded in the process (the
in-process chain, which runs the dynamics) or where the problem is large enough to repay
the import.
"""

from __future__ import annotations

import sys
from typing import Literal

Engine = Literal["auto", "numpy", "compiled"]
ENGINES: tuple[str, ...] = ("auto", "numpy", "compiled")


def check_engine(engine: str) -> None:
    """Refuse an engine that is not one of :data:`ENGINES`."""
    if engine not in ENGINES:
        raise ValueError(f"engine must be 'auto', 'numpy' or 'compiled', got {engine!r}")


def use_compiled(engine: str, size: int = 0, threshold: int | None = None) -> bool:
    """Whether ``engine`` runs the compiled kernel for a problem of ``size``.

    ``"auto"``: when numba is already imported, or ``size`` exceeds ``threshold`` (never
    for ``threshold`` None).
    """
    check_engine(engine)
    if engine != "auto":
        return engine == "compiled"
    return "numba" in sys.modules or (threshold is not None and size > threshold)
