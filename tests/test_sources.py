"""roughgear.sources: the import closure the rules list as their code inputs.

The closure walks statements only (an import is a statement); these tests hold it to the
imports a full :func:`ast.walk` of the same files finds, so the shortcut cannot drop one.
"""

from __future__ import annotations

import ast
import textwrap
from pathlib import Path

import pytest

from roughgear.sources import _statements, imported_modules, script_sources

ROOT = Path(__file__).resolve().parents[1]
FILES = sorted([*ROOT.joinpath("roughgear").rglob("*.py"), *ROOT.joinpath("workflow", "scripts").glob("*.py")])


def _all_imports(tree: ast.AST) -> list[ast.AST]:
    return [node for node in ast.walk(tree) if isinstance(node, (ast.Import, ast.ImportFrom))]


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(ROOT)) for p in FILES])
def test_the_statement_walk_finds_every_import_a_full_walk_finds(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    walked = [node for node in _statements(tree.body) if isinstance(node, (ast.Import, ast.ImportFrom))]
    assert sorted(map(id, walked)) == sorted(map(id, _all_imports(tree)))


NESTED = textwrap.dedent('''
    import roughgear.errors
    def f():
        from roughgear import io
        class C:
            def g(self):
                with open("x"):
                    import roughgear.layout
    for _ in ():
        pass
    else:
        import roughgear.variables
    while False:
        import roughgear.scripting
    try:
        import roughgear.surface
    except ImportError:
        import roughgear.topography
    else:
        import roughgear.interpolate
    finally:
        import roughgear.separation
    if True:
        pass
    elif False:
        import roughgear.loadsharing
    match 1:
        case 1:
            import roughgear.checks
    async def h():
        async with x:
            import roughgear.mesh
''')


def test_imports_in_every_kind_of_block_count(tmp_path):
    path = tmp_path / "nested.py"
    path.write_text(NESTED)
    found = imported_modules(path, ROOT)
    expected = {"roughgear", "roughgear.errors", "roughgear.io", "roughgear.layout", "roughgear.variables",
                "roughgear.scripting", "roughgear.surface", "roughgear.topography", "roughgear.interpolate",
                "roughgear.separation", "roughgear.loadsharing", "roughgear.checks", "roughgear.mesh"}
    assert found == expected
    assert len(_all_imports(ast.parse(NESTED))) == len(expected) - 1  # the package itself is implied


def test_a_script_s_sources_hold_its_modules_and_their_packages():
    sources = script_sources(ROOT / "workflow" / "scripts" / "surface.py", ROOT)
    assert {"roughgear/__init__.py", "roughgear/surface.py", "roughgear/stages/__init__.py",
            "roughgear/stages/surfaces.py"} <= set(sources)
    assert "roughgear/dynamics/kernel.py" not in sources


def _tiny_project(root, script_source):
    """A package ``roughgear`` with ``__init__.py`` and ``a.py`` under ``root``, and a job
    script ``job.py`` of ``script_source``: (the package directory, the script)."""
    package = root / "roughgear"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("x = 1\n")
    script = root / "job.py"
    script.write_text(script_source)
    return package, script


def test_a_code_stamp_changes_exactly_when_a_source_does(tmp_path):
    import os

    from roughgear.sources import code_stamp

    package, script = _tiny_project(tmp_path, "import roughgear.a\n")
    os.utime(package / "a.py", ns=(10**18, 10**18))
    os.utime(package / "__init__.py", ns=(9 * 10**17, 9 * 10**17))
    os.utime(script, ns=(8 * 10**17, 8 * 10**17))
    stamps = tmp_path / "stamps"
    path = Path(code_stamp(script, tmp_path, stamps))
    assert path == stamps / "job.txt"
    lines = path.read_text().splitlines()
    assert [line.split("  ")[1] for line in lines] == ["job.py", "roughgear/__init__.py", "roughgear/a.py"]
    assert path.stat().st_mtime_ns == 10**18  # the newest source's time: the module list's rule
    # touched with the same content: the stamp is not rewritten (a checkout plans nothing)
    os.utime(package / "a.py", ns=(2 * 10**18, 2 * 10**18))
    code_stamp(script, tmp_path, stamps)
    assert path.stat().st_mtime_ns == 10**18 and path.read_text().splitlines() == lines
    # edited: a new digest, and the edit's time
    (package / "a.py").write_text("x = 2\n")
    os.utime(package / "a.py", ns=(3 * 10**18, 3 * 10**18))
    code_stamp(script, tmp_path, stamps)
    assert path.read_text().splitlines()[2] != lines[2] and path.stat().st_mtime_ns == 3 * 10**18
    assert not list(stamps.glob("*.tmp"))


def test_the_stamps_index_serves_a_parse_only_while_no_package_file_changed(tmp_path, monkeypatch):
    """code_stamp keeps each script's text in index.json under the state of the package's
    files: a second parse reads it without walking the imports; an edited import, a new
    module that an existing import now names, and a touched file each walk them again."""
    import os

    from roughgear import sources

    package, script = _tiny_project(tmp_path, "from roughgear import b\nimport roughgear.a\n")
    stamps = tmp_path / "stamps"
    walks = []
    real = sources.script_sources
    monkeypatch.setattr(sources, "script_sources", lambda *args: walks.append(args) or real(*args))

    def listed():
        path = Path(sources.code_stamp(script, tmp_path, stamps))
        return [line.split("  ")[1] for line in path.read_text().splitlines()]

    assert listed() == ["job.py", "roughgear/__init__.py", "roughgear/a.py"] and len(walks) == 1
    assert listed() == ["job.py", "roughgear/__init__.py", "roughgear/a.py"] and len(walks) == 1  # the index
    # `from roughgear import b` names a module once roughgear/b.py exists
    (package / "b.py").write_text("y = 1\n")
    assert listed() == ["job.py", "roughgear/__init__.py", "roughgear/a.py", "roughgear/b.py"]
    assert len(walks) == 2
    # a.py now imports c.py, same size, same modification time as before but for the edit
    (package / "c.py").write_text("")
    (package / "a.py").write_text("import roughgear.c\n")
    assert listed()[-1] == "roughgear/c.py" and len(walks) == 3
    stat = (package / "a.py").stat()
    os.utime(package / "a.py", ns=(stat.st_atime_ns, stat.st_mtime_ns + 1))
    listed()
    assert len(walks) == 4  # touched: walked again (its text is the same)
    assert not list(stamps.glob("*.tmp")) and (stamps / sources.INDEX).is_file()
