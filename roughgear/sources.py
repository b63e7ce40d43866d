"""The package modules a workflow script runs: the transitive closure of its imports.

Snakemake does not track imported code, so a rule lists the roughgear source files its
script imports as inputs: an edited module then reruns exactly the rules that can run it.
The list is derived here from the import statements (an AST walk), never kept by hand.
A rule takes it as one input, the script's *code stamp* (:func:`code_stamp`): a small file
listing each source with its SHA-256, rewritten only when one of them changed, so that
the job listings name one file instead of forty and a finished run copied with
``.snakemake/`` into a fresh checkout of the same commit plans nothing.

Every ``import`` and ``from ... import`` in a file counts, including those inside functions
(lazy imports run too), and importing ``roughgear.a.b`` also runs the packages
``roughgear/__init__.py`` and ``roughgear/a/__init__.py``, and a package's lazy re-exports
(its ``_LAZY_EXPORTS`` literal, :mod:`roughgear._lazy`) count as imports of the package. ``from roughgear.a import b``
counts ``roughgear.a.b`` when that is a module. Relative imports are resolved against the
importing module. The closure is an over-approximation (a lazy import on a branch a job
does not take still counts): a superfluous rerun is safe, a missing one leaves a stale file.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import os
from collections.abc import Iterable
from pathlib import Path

__all__ = ["CodeStamps", "code_stamp", "file_digest", "imported_modules", "module_closure", "module_file",
           "script_sources"]

PACKAGE = "roughgear"


def module_file(module: str, root: Path) -> Path | None:
    """The file of ``module`` (dotted name in the package) under ``root``, or None.

    ``root`` is the directory that holds the ``roughgear`` package directory.
    """
    base = root.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _package_chain(module: str) -> list[str]:
    parts = module.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


def imported_modules(path: Path, root: Path, module: str | None = None) -> set[str]:
    """Package modules ``path`` imports directly (with the packages they sit in).

    Parameters
    ----------
    path : Path
        A Python file (a package module or a workflow script).
    root : Path
        Directory that holds the ``roughgear`` package directory.
    module : str, optional
        Dotted name of ``path`` when it is a package module (resolves relative imports).
    """
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    candidates: set[str] = set()
    for node in _statements(tree.body):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level and module:
                is_package = path.name == "__init__.py"
                anchor = module.split(".")[: len(module.split(".")) - node.level + is_package]
                base = ".".join(anchor + ([base] if base else []))
            names = [base] + [f"{base}.{alias.name}" for alias in node.names]
        names.extend(_lazy_export_modules(node))
        for name in names:
            if name.split(".")[0] == PACKAGE:
                candidates.update(_package_chain(name))
    # one file lookup per dotted name (a module imports the same packages many times)
    return {name for name in candidates if module_file(name, root) is not None}


#: the fields of a statement, handler or match case that hold nested statements
_BODIES = ("body", "orelse", "finalbody", "handlers", "cases")


def _statements(body: list[ast.stmt]) -> Iterable[ast.AST]:
    """Every statement of ``body`` and of the blocks nested in it (functions, classes,
    branches, loops, ``with``, ``try`` and its handlers, ``match`` cases), depth first.

    An import is a statement, so it sits in one of these lists and never inside an
    expression: walking the statements alone finds every import that :func:`ast.walk`
    finds, without visiting the expression nodes that make up most of a tree.
    """
    todo = list(reversed(body))
    while todo:
        node = todo.pop()
        yield node
        for field in _BODIES:
            nested = getattr(node, field, None)
            if nested:
                todo.extend(reversed(nested))


def _lazy_export_modules(node: ast.AST) -> list[str]:
    """The submodules of a package's ``_LAZY_EXPORTS = {...}`` literal (roughgear/_lazy.py)."""
    if not (isinstance(node, ast.Assign) and len(node.targets) == 1
            and isinstance(node.targets[0], ast.Name) and node.targets[0].id == "_LAZY_EXPORTS"):
        return []
    return [str(module) for module in ast.literal_eval(node.value)]


def _direct_imports(path: Path, root: Path, module: str) -> frozenset[str]:
    stat = path.stat()
    return _parsed_imports(str(path), str(root), module, stat.st_mtime_ns, stat.st_size)


@functools.cache
def _parsed_imports(path: str, root: str, module: str, mtime_ns: int, size: int) -> frozenset[str]:
    # one parse per file state and process: every rule's closure walks the same modules
    # (a workflow parse asks for some 27 scripts), and an edited file is read again
    return frozenset(imported_modules(Path(path), Path(root), module))


def _closure(entries: tuple[str, ...], root: Path) -> tuple[str, ...]:
    seen: set[str] = set()
    todo = list(entries)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        path = module_file(name, root)
        if path is not None:
            todo.extend(_direct_imports(path, root, name) - seen)
    return tuple(sorted(seen))


def module_closure(modules: Iterable[str], root: Path) -> list[str]:
    """Every package module the given modules import, transitively, themselves included."""
    return list(_closure(tuple(sorted(set(modules))), Path(root)))


def script_sources(script: str | Path, root: str | Path) -> list[str]:
    """Source files (relative to ``root``) of every package module ``script`` runs.

    Parameters
    ----------
    script : str or Path
        A workflow script (``workflow/scripts/<rule>.py``).
    root : str or Path
        The project root (the directory holding ``roughgear/``).

    Returns
    -------
    list of str
        Sorted paths such as ``roughgear/mesh.py``, relative to ``root``.
    """
    root = Path(root)
    modules = module_closure(imported_modules(Path(script), root), root)
    files = {module_file(name, root) for name in modules}
    return sorted(str(path.relative_to(root)) for path in files if path is not None)


@functools.cache
def file_digest(path: str, mtime_ns: int, size: int) -> str:
    """The SHA-256 of the file at ``path``, read once per file state (``mtime_ns``, ``size``)
    and process: the scripts' closures share most modules."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def code_stamp(script: str | Path, root: str | Path, directory: str | Path) -> str:
    """The code stamp of ``script``: a file that changes exactly when its sources do.

    ``directory/<script stem>.txt`` lists the script and every source file of
    :func:`script_sources` with its SHA-256 (``<digest>  <path>`` per line, sorted by path). It is written only
    when that text differs from the file's, and then with the modification time of the
    newest of those sources, so that under Snakemake's modification-time rule the stamp as
    an input reruns a job exactly when the module list would have: when a source is newer
    than the job's output. Beyond that list, a source touched or checked out again with the
    same content reruns nothing (the text is unchanged), and so does a finished run copied
    with its stamps into a fresh checkout of the same commit.

    The text is kept in ``directory/index.json`` with the state (path, modification time,
    size) of every package file and of the script: while that state holds, a Snakefile parse
    reads the text there instead of walking the imports of some forty scripts again (0.6 s
    of every ``snakemake`` call on this project's 2-core machine).

    Parameters
    ----------
    script : str or Path
        A workflow script.
    root : str or Path
        The project root (the directory holding ``roughgear/``).
    directory : str or Path
        Where the stamps live (the workflow's ``.snakemake/roughgear/code``).

    Returns
    -------
    str
        The stamp's path, as ``directory`` gives it.
    """
    return CodeStamps(root, directory).stamp(script)


#: The stamps' index beside them: each script's stamp text under the state of the package's
#: files it was computed for (:meth:`CodeStamps.stamp`).
INDEX = "index.json"


class CodeStamps:
    """The code stamps of one Snakefile parse (:func:`code_stamp` for each script).

    The state of the package's files (path, modification time and size of every ``.py``
    file) is read once, when the first stamp asks for it, and the index once: a parse
    asks for some forty scripts' stamps while no file changes. Make a new object to see
    files changed since.

    Parameters
    ----------
    root : str or Path
        The project root (the directory holding ``roughgear/``).
    directory : str or Path
        Where the stamps live (the workflow's ``.snakemake/roughgear/code``).
    """

    def __init__(self, root: str | Path, directory: str | Path) -> None:
        self.root = Path(root)
        self.directory = Path(directory)
        self._package: str | None = None
        self._index: dict[str, dict[str, str]] | None = None

    def stamp(self, script: str | Path) -> str:
        """The stamp of ``script`` (:func:`code_stamp`), written if its text changed."""
        root = self.root
        # the script itself first (Snakemake's own trigger for it, by its modification time, is
        # switched off in the workflow profiles: the stamp covers it by content)
        own = Path(script).resolve().relative_to(root.resolve()).as_posix()
        state = self._state(own)
        entry = self._read_index().get(own)
        if isinstance(entry, dict) and entry.get("state") == state and isinstance(entry.get("text"), str):
            text = entry["text"]
        else:
            sources = [own, *script_sources(script, root)]
            text = "".join(f"{file_digest(str(root / name), st.st_mtime_ns, st.st_size)}  {name}\n"
                           for name, st in ((name, (root / name).stat()) for name in sources))
            self._remember(own, state, text)
        path = self.directory / f"{Path(script).stem}.txt"
        try:
            if path.read_text(encoding="utf-8") == text:
                return str(path)
        except FileNotFoundError:
            pass
        newest = max(((root / line.split("  ", 1)[1]).stat().st_mtime_ns for line in text.splitlines()),
                     default=0)
        _write_atomically(path, text, mtime_ns=newest)
        return str(path)

    def _state(self, own: str) -> str:
        """A digest of the package's files' state (read once) and the script's: equal exactly
        when no source was edited, added, removed or touched since (the closure's AST walk
        and the digests are then what they were)."""
        if self._package is None:
            digest = hashlib.sha256()
            for directory, subdirectories, names in os.walk(self.root / PACKAGE):
                subdirectories[:] = sorted(name for name in subdirectories if name != "__pycache__")
                for name in sorted(names):
                    if name.endswith(".py"):
                        path = os.path.join(directory, name)
                        st = os.stat(path)
                        digest.update(f"{os.path.relpath(path, self.root)}\0{st.st_mtime_ns}\0{st.st_size}\n"
                                      .encode())
            self._package = digest.hexdigest()
        st = (self.root / own).stat()
        return hashlib.sha256(f"{self._package}\0{own}\0{st.st_mtime_ns}\0{st.st_size}".encode()).hexdigest()

    def _read_index(self) -> dict[str, dict[str, str]]:
        if self._index is None:
            try:
                index = json.loads((self.directory / INDEX).read_text(encoding="utf-8"))
            except (OSError, ValueError):
                index = {}
            self._index = index if isinstance(index, dict) else {}
        return self._index

    def _remember(self, own: str, state: str, text: str) -> None:
        """Put ``own``'s stamp text into the index (atomic: a parallel parse reads the old
        index or the new one; the last writer wins, and a lost entry is computed again)."""
        index = self._read_index()
        index[own] = {"state": state, "text": text}
        _write_atomically(self.directory / INDEX, json.dumps(index, sort_keys=True))


def _write_atomically(path: Path, text: str, mtime_ns: int | None = None) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename, so that a parallel
    parse reads the old file or the new one (with ``mtime_ns``, the file's modification time)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    temporary.write_text(text, encoding="utf-8")
    if mtime_ns is not None:
        os.utime(temporary, ns=(mtime_ns, mtime_ns))
    os.replace(temporary, path)
