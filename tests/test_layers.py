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
                 "roughgear.plotting")  # plotting_microgeometry and plotting_validation too (prefix)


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


#: the declarative catalogue of every variable and file (issue 25's one exception by size)
_LONG_FILES = {"roughgear/variables.py"}
#: the compiled RK4 kernel: one loop the compiler sees whole (its helpers are inlined)
_LONG_FUNCTIONS = {("roughgear/dynamics/integrator/kernel.py", "_run")}


def test_no_module_over_700_lines_and_no_function_over_150():
    """The house's size rule: a module that grows past 700 lines splits where its sections
    are (plotting -> plotting_microgeometry, plotting_validation), a function past 150 lines
    hands a step to a helper; the exceptions are named above."""
    import ast

    long_files, long_functions = [], []
    for path in sorted([*PACKAGE.rglob("*.py"), *(ROOT / "workflow").rglob("*.py")]):
        name = path.relative_to(ROOT).as_posix()
        text = path.read_text(encoding="utf-8")
        if len(text.splitlines()) > 700 and name not in _LONG_FILES:
            long_files.append((name, len(text.splitlines())))
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > 150 and (name, node.name) not in _LONG_FUNCTIONS:
                    long_functions.append((name, node.name, length))
    assert not long_files, long_files
    assert not long_functions, long_functions
