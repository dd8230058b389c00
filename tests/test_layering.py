"""The layering in docs/ARCHITECTURE.md, checked: the "may import" column is the rule.

Two checks per package: its files' `game.*` imports (lazy ones too) are ones its row names, and
importing all of its modules in a fresh process loads neither pygame (where the row says
"no pygame") nor OpenGL (anywhere but game.render).
"""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GAME = ROOT / "game"
DOC = ROOT / "docs" / "ARCHITECTURE.md"
LOGIC = ("game.anim", "game.physics", "game.content", "game.match", "game.scene_files")  # no
# pygame, no OpenGL


def doc_rows() -> dict[str, str]:
    """Package ("game.match", "game.scene_files") -> its "may import" cell."""
    rows = {}
    for line in DOC.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3:
            continue
        for path in re.findall(r"`(game/[\w/]+?)(?:/|\.py)?`", cells[0]):
            rows[path.replace("/", ".")] = cells[2]
    return rows


def allowed(cell: str) -> set[str] | None:
    """The game packages a cell names; None for "everything" (not checked)."""
    if cell.startswith("everything"):
        return None
    return set(re.findall(r"`(game(?:\.\w+)+)`", cell))


def modules_of(package: str) -> list[Path]:
    base = ROOT / package.replace(".", "/")
    return sorted(base.rglob("*.py")) if base.is_dir() else [base.with_suffix(".py")]


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _type_checking(node: ast.AST) -> bool:
    test = getattr(node, "test", None)
    return isinstance(node, ast.If) and (
        (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING")
        or (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"))


def game_imports(path: Path) -> list[tuple[int, str]]:
    """(line, module) for every import of a game module in a file, lazy ones too, outside
    `if TYPE_CHECKING:` blocks."""
    found = []

    def visit(node: ast.AST) -> None:
        if _type_checking(node):
            return
        if isinstance(node, ast.Import):
            found.extend((node.lineno, a.name) for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "game":
                found.extend((node.lineno, f"game.{a.name}") for a in node.names)
            else:
                found.append((node.lineno, node.module))
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(ast.parse(path.read_text(), filename=str(path)))
    return [(line, name) for line, name in found if name == "game" or name.startswith("game.")]


def covered(name: str, permits: set[str]) -> bool:
    return any(name == p or name.startswith(p + ".") for p in permits)


def packages() -> list[str]:
    """Every package and top-level module of game/ (what the table must have a row for)."""
    names = [p.stem for p in GAME.glob("*.py") if p.stem != "__init__"]
    names += [p.name for p in GAME.iterdir() if (p / "__init__.py").exists()]
    return sorted(f"game.{n}" for n in names)


def test_every_package_has_a_row():
    rows = doc_rows()
    assert [p for p in packages() if p not in rows] == []
    assert [p for p in LOGIC if "no pygame" not in rows[p] or "no OpenGL" not in rows[p]] == []


CHECKED = [p for p in packages() if allowed(doc_rows().get(p, "")) is not None]


@pytest.mark.parametrize("package", CHECKED)
def test_imports_are_the_ones_its_row_names(package):
    permits = allowed(doc_rows()[package])
    offenders = []
    for path in modules_of(package):
        for line, name in game_imports(path):
            if not covered(name, permits | {package}):
                offenders.append(f"{path.relative_to(ROOT)}:{line}: {name}")
    assert offenders == []


def loaded_after_import(modules: list[str]) -> dict[str, bool]:
    code = ("import json, sys\n"
            f"for name in {modules!r}:\n"
            "    __import__(name)\n"
            "print(json.dumps({k: k in sys.modules for k in ('pygame', 'OpenGL')}))\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "DISPLAY")}
    env.update(SDL_VIDEODRIVER="dummy", PYGAME_HIDE_SUPPORT_PROMPT="1")
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    return json.loads(result.stdout.strip().splitlines()[-1])


RUNTIME = [p for p in packages() if p not in ("game.render", "game.bench")]


@pytest.mark.parametrize("package", RUNTIME)
def test_importing_a_package_loads_what_its_row_allows(package):
    modules = [module_name(p) for p in modules_of(package) if p.stem != "__main__"]
    loaded = loaded_after_import(modules)
    assert loaded["OpenGL"] is False
    if "no pygame" in doc_rows()[package]:
        assert loaded["pygame"] is False


def test_the_import_check_sees_pygame():
    assert loaded_after_import(["game.input.hub"]) == {"pygame": True, "OpenGL": False}


def test_the_import_scan_sees_lazy_imports_and_skips_type_checking(tmp_path):
    sample = tmp_path / "m.py"
    sample.write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
                      "    from game.app import App\n"
                      "def f():\n    from game import replay\n    import game.render.gl\n")
    assert game_imports(sample) == [(5, "game.replay"), (6, "game.render.gl")]


def test_only_tests_bench_and_tools_import_the_testing_package():
    offenders = []
    for package in packages():
        if package in ("game.testing", "game.bench"):
            continue
        for path in modules_of(package):
            offenders += [f"{path.relative_to(ROOT)}:{line}" for line, name in game_imports(path)
                          if covered(name, {"game.testing"})]
    offenders += [f"main.py:{line}" for line, name in game_imports(ROOT / "main.py")
                  if covered(name, {"game.testing"})]
    assert offenders == []
