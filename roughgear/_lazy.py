"""Lazy re-exports for the package ``__init__`` files (PEP 562).

``from roughgear.gear import GearPair`` should not import the tooth-stiffness quadrature
(and with it ``scipy.integrate``) into a job that only needs the geometry: every workflow
job is a fresh interpreter, and eager re-exports made each pay for every submodule of the
packages it touched. A package lists its re-exports once, as a literal dict
``_LAZY_EXPORTS = {"roughgear.pkg.module": ("Name", ...), ...}``; :func:`lazy_exports`
turns it into the module's ``__getattr__``, ``__dir__`` and ``__all__``. A name is imported
on first use and then cached in the package namespace.

:mod:`roughgear.sources` reads the same dict (it must stay a literal): a rule whose script
imports the package lists every module named there, as it did for the eager imports.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping, Sequence
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str, exports: Mapping[str, Sequence[str]]
) -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """``__getattr__``, ``__dir__`` and ``__all__`` of a package with lazy re-exports.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : mapping
        Submodule (dotted name) -> the names it re-exports through the package.

    Returns
    -------
    tuple
        ``(__getattr__, __dir__, __all__)`` to assign in the package ``__init__``.
    """
    owner = {name: module for module, names in exports.items() for name in names}
    if len(owner) != sum(len(names) for names in exports.values()):
        raise ValueError(f"{package}: a name is re-exported from two modules")

    def __getattr__(name: str) -> Any:
        module = owner.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(owner))

    return __getattr__, __dir__, sorted(owner)
