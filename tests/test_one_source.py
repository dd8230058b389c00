"""One fact in one place: the fixed step, the default keeper, the key rule."""

from __future__ import annotations

import ast
from dataclasses import asdict
from pathlib import Path

from game.settings import DECLARATIONS, bound_elsewhere, defaults, is_menu_key, load_all

ROOT = Path(__file__).resolve().parent.parent


def sixtieths(path: Path, root: Path = ROOT) -> list[str]:
    """Where a file writes the step itself: `FRAME_DT = ...` or a literal 1 / 60."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        targets = node.targets if isinstance(node, ast.Assign) else (
            [node.target] if isinstance(node, ast.AnnAssign) else [])
        if any(isinstance(t, ast.Name) and t.id in ("FRAME_DT", "STEP_SECONDS", "DT")
               for t in targets):
            found.append(f"{path.relative_to(root)}:{node.lineno}")
        if (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div)
                and isinstance(node.left, ast.Constant) and node.left.value == 1
                and isinstance(node.right, ast.Constant) and node.right.value == 60):
            found.append(f"{path.relative_to(root)}:{node.lineno}")
    return sorted(set(found))


def test_the_fixed_step_is_written_once():
    places = [p for path in sorted((ROOT / "game").rglob("*.py")) for p in sixtieths(path)]
    places += sixtieths(ROOT / "main.py")
    assert places == ["game/timestep.py:7"]


def test_the_step_scan_sees_a_copy(tmp_path):
    copy = tmp_path / "copy.py"
    copy.write_text("x = 2\nFRAME_DT = 1.0 / 60.0\ny = t + 1 / 60\nz = 1 / 30\n")
    assert sixtieths(copy, tmp_path) == ["copy.py:2", "copy.py:3"]


def test_the_default_keeper_is_physics_own():
    from game.match.session import Side, default_keeper
    from game.physics import KeeperSpec
    from game.states.roster import built_in
    from game.testing import standin

    spec = asdict(KeeperSpec())
    assert default_keeper() == spec
    assert Side("A").keeper == spec
    assert [pick.keeper for pick in built_in()] == [spec, spec]
    assert standin.KeeperSpec is KeeperSpec
    assert spec["reach"] == 0.80 and spec["dive"] == 6.0  # physics' numbers (keeper.py)


def test_the_key_rule_is_one_function_each():
    values = {s.key: s.default for s in DECLARATIONS}
    assert is_menu_key("escape") and is_menu_key("f9") and not is_menu_key("left shift")
    holder = bound_elsewhere(values, "controls.player2.shoot", values["controls.player1.shoot"])
    assert holder is not None and holder.key == "controls.player1.shoot"
    assert bound_elsewhere(values, "controls.player1.shoot", "left shift") is None


def test_the_settings_screen_refuses_what_a_file_refuses():
    from game.states.settings_menu import binding_clash

    values = {s.key: s.default for s in DECLARATIONS}
    assert "menu key" in binding_clash(values, "controls.player1.shoot", "escape")
    assert "already bound" in binding_clash(values, "controls.player1.shoot", "right shift")
    assert binding_clash(values, "controls.player1.shoot", "z") is None


def test_config_yaml_cannot_give_a_player_action_a_menu_key(tmp_path):
    text = (ROOT / "config.yaml").read_text()
    assert "    shoot: left shift" in text
    config = tmp_path / "config.yaml"
    config.write_text(text.replace("    shoot: left shift", "    shoot: escape", 1))
    line = config.read_text().splitlines().index(
        next(li for li in config.read_text().splitlines() if "shoot: escape" in li)) + 1
    settings, base, messages = load_all(config, tmp_path / "absent.yaml")
    assert settings["controls.player1.shoot"] == defaults()["controls.player1.shoot"]
    assert base["controls.player1.shoot"] == "left shift"
    assert [m for m in messages if "menu key" in m] == [
        f"{config}:{line}: controls.player1.shoot: 'escape' is a menu key (Esc, P, Return, F3, "
        "F5, F9, F11 stay with the menus); expected another key; using the default "
        "'left shift'"]


def test_closed_vocabularies_are_declared_once():
    from typing import get_args

    from game.match.kick import Kick, KickPhase
    from game.physics.scene_world import CROWD_MODES, SceneEffects
    from game.settings import SETTING_KINDS

    assert {s.kind for s in DECLARATIONS} == set(SETTING_KINDS)  # every kind is used
    assert CROWD_MODES == ("still", "idle", "cheering")
    assert SceneEffects("x").crowd in CROWD_MODES
    assert get_args(KickPhase)[0] == Kick.__dataclass_fields__["phase"].default == "aim"
