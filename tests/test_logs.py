"""The game's problems are logged, one line each, through the handler main.py sets up."""

from __future__ import annotations

import ast
import io
import logging
from pathlib import Path

import pytest

from game import logs

ROOT = Path(__file__).resolve().parent.parent
# command lines whose stderr lines are their result or usage, not the game's problems
COMMANDS = ("game/content/__main__.py", "game/bench", "game/sim", "main.py")


def stderr_prints(path: Path) -> list[int]:
    lines = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id == "print"
                and any(k.arg == "file" and ast.unparse(k.value) == "sys.stderr"
                        for k in node.keywords)):
            lines.append(node.lineno)
    return lines


@pytest.fixture
def game_logger():
    """The "game" logger restored after the test, as the rest of the suite had it."""
    logger = logging.getLogger("game")
    saved = (list(logger.handlers), logger.level, logger.propagate)
    yield logger
    logger.handlers[:], logger.level, logger.propagate = saved[0], saved[1], saved[2]


def test_game_code_logs_instead_of_printing_to_stderr():
    offenders = []
    for path in sorted((ROOT / "game").rglob("*.py")):
        rel = str(path.relative_to(ROOT))
        if any(rel == c or rel.startswith(c + "/") for c in COMMANDS):
            continue
        offenders += [f"{rel}:{n}" for n in stderr_prints(path)]
    assert offenders == []


def test_the_scan_sees_a_print_to_stderr(tmp_path):
    sample = tmp_path / "m.py"
    sample.write_text("import sys\nprint('x')\nprint('y', file=sys.stderr)\n")
    assert stderr_prints(sample) == [3]


def test_setup_writes_one_prefixed_line_per_problem_and_once_only(game_logger):
    stream = io.StringIO()
    logs.setup(stream)
    logs.setup(stream)  # a second call replaces the handler, it does not add one
    logging.getLogger("game.scene_files").warning("data/scenes/x.yaml:3: wind: not a mode")
    logging.getLogger("game.media.player").info("video v.mp4: ok")
    logging.getLogger("other").warning("not the game's")
    assert stream.getvalue().splitlines() == [
        "shootout: data/scenes/x.yaml:3: wind: not a mode", "shootout: video v.mp4: ok"]


def test_the_audio_problems_reach_the_log(tmp_path, game_logger):
    from game.audio import Audio
    from game.settings import defaults

    stream = io.StringIO()
    logs.setup(stream)
    audio = Audio(defaults(), sounds_dir=tmp_path)
    audio.report("mixer: no device; playing silently")
    assert stream.getvalue() == "shootout: mixer: no device; playing silently\n"
