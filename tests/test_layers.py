"""The floors of the house: the science imports no codec or config, a codec no other codec.

``roughgear.sources.imported_modules`` lists every package import of a module (lazy ones
inside functions too), so these hold for every code path, not just the import-time one.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from roughgear.sources import imported_modules

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "roughgear"

SCIENCE = ["surface", "asperity", "contact", "gear", "mesh", "mesh_slice", "mesh_pair", "mesh_face", "separation",
           "loadsharing", "dynamics",
           "interpolate", "checks", "lubrication", "face_laws", "_face_compiled", "_mesh_compiled",
           "_catalogue_compiled"]
# what the science may not import: the codecs, the chain, the config and workflow helpers
ABOVE_SCIENCE = ("roughgear.stages", "roughgear.chain", "roughgear.config", "roughgear.slices",
                 "roughgear.sources", "roughgear.database", "roughgear.results",
                 "roughgear.plotting")


def _modules(*prefixes: str) -> list[tuple[str, Path]]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        name = ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
        if any(name == f"roughgear.{p}" or name.startswith(f"roughgear.{p}.") for p in prefixes):
            out.append((name, path))
    return out


@pytest.mark.parametrize("name, path", _modules(*SCIENCE), ids=lambda v: str(v))
def test_the_science_imports_nothing_above_it(name, path):
    above = {m for m in imported_modules(path, ROOT, name) if m.startswith(ABOVE_SCIENCE)}
    assert not above, f"{name} imports {sorted(above)}"


@pytest.mark.parametrize("name, path", [m for m in _modules("stages") if m[0] != "roughgear.stages"],
                         ids=lambda v: str(v))
def test_a_stage_codec_imports_no_other_stage(name, path):
    stages = {m for m in imported_modules(path, ROOT, name)
              if m.startswith("roughgear.stages.") and m != name}
    assert not stages, f"{name} imports {sorted(stages)}"


def test_the_chain_climbs_no_floor():
    path = PACKAGE / "chain.py"
    above = {m for m in imported_modules(path, ROOT, "roughgear.chain")
             if m.startswith(("roughgear.stages", "roughgear.config", "roughgear.slices"))}
    assert not above, sorted(above)


def test_the_results_layout_imports_nothing_of_the_package():
    """roughgear.layout is the one list of paths: the rules, the database and the catalogue
    read it, so it may depend on none of them."""
    path = PACKAGE / "layout.py"
    assert not {m for m in imported_modules(path, ROOT, "roughgear.layout") if m.startswith("roughgear.")}


@pytest.mark.parametrize("name, path", _modules("study", "config"), ids=lambda v: str(v))
def test_the_study_and_config_resolve_without_a_stage_codec(name, path):
    """Resolving a study (its models, scopes, shared files) needs the config and the rules'
    slices, never a stage codec, the chain or the database."""
    above = {m for m in imported_modules(path, ROOT, name)
             if m.startswith(("roughgear.stages", "roughgear.chain", "roughgear.database", "roughgear.plotting"))}
    assert not above, f"{name} imports {sorted(above)}"
