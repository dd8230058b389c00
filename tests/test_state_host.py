"""States reach the app only through `game.states.host.StateHost`: every member a state module
uses of its app is one the interface lists, and App has every member the interface lists."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from game.states.host import StateHost

ROOT = Path(__file__).resolve().parent.parent
STATES = ROOT / "game" / "states"
APP = ROOT / "game" / "app.py"
REFLECTION = ("getattr", "hasattr", "setattr", "delattr")


def interface() -> set[str]:
    """The members StateHost declares: its annotated attributes, methods and properties."""
    return set(StateHost.__annotations__) | {
        name for name in vars(StateHost) if not name.startswith("_")}


def _is_app(node: ast.AST) -> bool:
    return (isinstance(node, ast.Name) and node.id == "app") or (
        isinstance(node, ast.Attribute) and node.attr == "app")


def app_uses(source: str) -> tuple[set[str], list[str]]:
    """The app members a module's code uses (`app.x`, `self.app.x`, getattr(app, "x")), and
    the names it binds the app to other than `app` (which would hide its uses)."""
    uses: set[str] = set()
    aliases: list[str] = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Attribute) and _is_app(node.value):
            uses.add(node.attr)
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
              and node.func.id in REFLECTION and len(node.args) >= 2 and _is_app(node.args[0])):
            name = node.args[1]
            uses.add(name.value if isinstance(name, ast.Constant) else "<computed name>")
        elif isinstance(node, (ast.Assign, ast.AnnAssign)) and node.value is not None \
                and _is_app(node.value):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            aliases += [ast.unparse(t) for t in targets
                        if not (isinstance(t, ast.Attribute) and t.attr == "app")]
    return uses, aliases


def app_members() -> set[str]:
    """What App defines: its methods and properties, and every `self.x = ...` in its body."""
    tree = ast.parse(APP.read_text())
    app = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "App")
    members = set()
    for node in ast.walk(app):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node in app.body:
            members.add(node.name)
        targets = (node.targets if isinstance(node, ast.Assign)
                   else [node.target] if isinstance(node, ast.AnnAssign) else [])
        for t in targets:
            if isinstance(t, ast.Attribute) and isinstance(t.value, ast.Name) \
                    and t.value.id == "self":
                members.add(t.attr)
    return members


@pytest.mark.parametrize("path", sorted(STATES.glob("*.py")), ids=lambda p: p.name)
def test_a_state_uses_only_what_the_interface_lists(path):
    uses, aliases = app_uses(path.read_text())
    outside = sorted(uses - interface())
    assert not outside, f"{path.name} reaches App members outside StateHost: {outside}"
    assert not aliases, f"{path.name} binds its app to {aliases}: use it as app / self.app"


def test_the_check_sees_a_member_outside_the_interface():
    uses, aliases = app_uses(
        "def f(self, app):\n"
        "    self.app.window.toggle_fullscreen()\n"
        "    getattr(app, 'stack', None)\n"
        "    host = self.app\n")
    assert uses - interface() == {"window", "stack"}
    assert aliases == ["host"]


def test_the_interface_is_what_the_states_use():
    """No member listed that no state needs (the list stays exact, not a copy of App)."""
    used = set().union(*(app_uses(p.read_text())[0] for p in STATES.glob("*.py")))
    assert interface() - used == set()


def test_app_has_every_member_of_the_interface():
    missing = sorted(interface() - app_members())
    assert not missing, f"game.app.App lacks StateHost members: {missing}"
