"""The results layout (:mod:`roughgear.layout`): every file of a study under results/{run}/,
a model's under results/{run}/{model}/, and one path per kind and fields."""

from __future__ import annotations

import re
import string
from pathlib import Path

import pytest

from roughgear import layout

ROOT = Path(__file__).resolve().parents[1]


def test_a_path_is_the_pattern_of_its_kind_in_its_run_with_its_fields():
    assert layout.path("mesh", "test", model="complete", surface="grade6", seed=1) == (
        "results/test/complete/mesh/grade6/seed1.nc")
    assert layout.path("dynamics", "default", model="paper", operating_point="op2") == (
        "results/default/paper/dynamics/op2.nc")
    assert layout.path("map_part", "test", model="paper", dimension=3, seed=0) == (
        "results/test/paper/maps/parts/D3/seed0.nc")
    assert layout.path("sensitivity_batch", "test", model="complete", batch=12) == (
        "results/test/complete/maps/sensitivity/batch12.nc")
    # the study's own files and those that set the models side by side: beside the models
    assert layout.path("table2", "test") == "results/test/validation/table2.csv"
    assert layout.path("database", "test") == "results/test/roughgear.sqlite"
    assert layout.pattern("contact", "test") == "results/test/{model}/contact/{surface}/seed{seed}.nc"
    assert layout.relative("contact") == "{model}/contact/{surface}/seed{seed}.nc"
    assert layout.figure("test", "complete", "fig15") == "results/test/complete/figures/fig15_acceleration.png"
    assert layout.run_figure("test", "fig14") == "results/test/figures/fig14_mesh_cycle.png"


def test_a_missing_field_or_an_unknown_kind_is_a_key_error():
    with pytest.raises(KeyError, match="seed"):
        layout.path("mesh", "test", model="paper", surface="grade6")
    with pytest.raises(KeyError):
        layout.path("no_such_kind", "test")
    with pytest.raises(KeyError):
        layout.figure("test", "paper", "fig99")


def _fields(kind: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(layout.PATTERNS[kind]) if name}


def test_every_model_file_is_under_its_model_and_no_two_kinds_share_a_path():
    model_fields = {"model"}
    paths = {}
    for kind, pattern in layout.PATTERNS.items():
        assert not pattern.startswith("/") and ".." not in pattern.split("/"), kind
        if "model" in _fields(kind):
            # a model's files are under its own folder: two models never share a path
            assert pattern.startswith("{model}/"), kind
        else:
            assert _fields(kind) <= {"figure"}, kind  # the run's own files have no model
        values = {name: f"<{name}>" for name in _fields(kind) | model_fields}
        paths.setdefault(layout.path(kind, "r", **values), []).append(kind)
    assert {path: kinds for path, kinds in paths.items() if len(kinds) > 1} == {}
    # the figure kinds put the figures of a model and of the run in two folders
    assert set(layout.FIGURES).isdisjoint(layout.RUN_FIGURES)
    for name in (*layout.FIGURES.values(), *layout.RUN_FIGURES.values()):
        assert re.fullmatch(r"[a-z0-9_]+\.png", name), name


def test_two_runs_never_share_a_file():
    for kind in layout.PATTERNS:
        values = {name: "x" for name in _fields(kind)}
        one, other = layout.path(kind, "one", **values), layout.path(kind, "other", **values)
        assert one.startswith("results/one/") and other.startswith("results/other/") and one != other


#: the documents a user reads for where the files are
DOCS = ("README.md", "config/README.md", *(f"docs/{p.name}" for p in sorted((ROOT / "docs").glob("*.md"))))


def _documented_result_paths():
    """(document, line number, path) of every ``results/...`` path the documents name, but
    the old column of docs/results.md's table of the paths before the one-tree layout."""
    found = []
    for name in DOCS:
        old = ""  # "" outside the old layout's paragraph and table, "text", then "table"
        for number, line in enumerate((ROOT / name).read_text(encoding="utf-8").splitlines(), start=1):
            if line.startswith("Before the one-tree layout"):
                old = "text"
            elif old and line.startswith("|"):
                old = "table"
            elif old == "table":
                old = ""
            if old == "text":
                continue
            text = line.split("|")[2] if old == "table" and line.count("|") >= 3 else line
            found += [(name, number, path) for path in re.findall(r"results/(?:\{[^{}\s]*\}|[^\s`'\")\],;{])+", text)]
    return found


_PLACEHOLDER = re.compile(r"\{[^{}]*\}|<[^<>]*>|\*|\.\.\.")


def _segment_matches(documented: str, pattern: str) -> bool:
    """A documented path segment (its placeholders ``{x}``, ``<x>``, ``*``, ``...``) against
    a pattern's segment (its fields ``{x}``): either read as a regular expression matches
    the other with its placeholders made one letter."""
    def regex(text: str) -> str:
        return ".+".join(re.escape(part) for part in _PLACEHOLDER.split(text))

    return bool(re.fullmatch(regex(pattern), _PLACEHOLDER.sub("X", documented))
                or re.fullmatch(regex(documented), _PLACEHOLDER.sub("X", pattern)))


def _in_layout(rest: list[str], patterns: list[list[str]]) -> bool:
    """Whether segments ``rest`` are a pattern's (or, ending in "", a folder of one)."""
    folder = bool(rest) and rest[-1] == ""
    rest = rest[:-1] if folder else rest
    for pattern in patterns:
        if len(rest) > len(pattern) or (not folder and len(rest) != len(pattern)):
            continue
        if all(_segment_matches(a, b) for a, b in zip(rest, pattern)):
            return True
    return not rest  # the run's or the model's folder itself


def _expanded(path: str) -> list[str]:
    """``a/{b,c}/d`` -> ``a/b/d``, ``a/c/d`` (a brace list, not a field)."""
    match = re.search(r"\{([^{}]*,[^{}]*)\}", path)
    if not match:
        return [path]
    return [expanded for option in match.group(1).split(",")
            for expanded in _expanded(path[:match.start()] + option.strip() + path[match.end():])]


def test_every_result_path_the_documents_name_is_in_the_layout():
    """Each documented path starts in a run (a placeholder or a run the project's configs
    name), then is a model's file or folder of :data:`roughgear.layout.PATTERNS` (after a
    placeholder or a model of config/config.yaml) or one of the study's own: the layout
    before the one tree (``results/surfaces/...``, ``results/variants/...``) and a model's
    file put in the study's folder (``results/{run}/validation/sensitivity.csv``) fail."""
    import yaml

    studies = [ROOT / "config/config.yaml", ROOT / "config/test/config.yaml",
               *sorted((ROOT / "config/examples").glob("*.yaml"))]
    runs = {"{run}", "<run>", "<name>"} | {yaml.safe_load(path.read_text()).get("run") for path in studies}
    models = {"{model}", "<model>", "<name>", "*", *yaml.safe_load(studies[0].read_text())["models"]}
    # the robustness target's variations are models named after their base (docs/results.md)
    variation = re.compile(r"\{model\}_(damping|share)")
    model_patterns = [p.split("/")[1:] for p in layout.PATTERNS.values() if p.startswith("{model}/")]
    study_patterns = [p.split("/") for p in layout.PATTERNS.values() if not p.startswith("{model}/")]
    study_patterns.append(["report.html"])
    paths = _documented_result_paths()
    assert len(paths) > 50  # the documents do name them
    wrong = []
    for name, number, documented in paths:
        for path in _expanded(documented.rstrip(".:")):
            parts = path.split("/")
            if len(parts) < 3:
                continue  # results/ itself
            if parts[1] not in runs:
                wrong.append(f"{name}:{number}: {documented} (run {parts[1]!r})")
            elif parts[2] in models or variation.match(parts[2]):
                if not _in_layout(parts[3:], model_patterns):
                    wrong.append(f"{name}:{number}: {documented} (no model file or folder of the layout)")
            elif not _in_layout(parts[2:], study_patterns):
                wrong.append(f"{name}:{number}: {documented} (neither a model's nor the study's own)")
    assert not wrong, "\n".join(wrong)
