"""The architecture's one hard rule: nothing outside game/render imports OpenGL."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ALLOWED = {ROOT / "game" / "render"}


def opengl_imports(path: Path) -> list[int]:
    tree = ast.parse(path.read_text(), filename=str(path))
    lines = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            names = [node.module or ""]
        else:
            continue
        if any(n == "OpenGL" or n.startswith("OpenGL.") for n in names):
            lines.append(node.lineno)
    return lines


def test_only_the_render_package_imports_opengl():
    offenders = []
    for path in sorted((ROOT / "game").rglob("*.py")):
        if any(parent in ALLOWED for parent in path.parents):
            continue
        offenders += [f"{path.relative_to(ROOT)}:{n}" for n in opengl_imports(path)]
    offenders += [f"main.py:{n}" for n in opengl_imports(ROOT / "main.py")]
    assert offenders == []


def test_the_checker_sees_an_opengl_import(tmp_path):
    sample = tmp_path / "bad.py"
    sample.write_text("import os\nfrom OpenGL import GL\n")
    assert opengl_imports(sample) == [2]
