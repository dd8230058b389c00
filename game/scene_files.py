"""Scene declarations: which effects each screen simulates, read from data/scenes/*.yaml.

Each screen (menu, select, match, replay, results, settings, pause, loading) names the effects
it needs: the net, how many flags, the wind (off, steady or gusting), the ball, the keeper's
body and the crowd's animation, and whether its cloths may sleep and be culled. Files are read
with the content package's safe YAML reader and checked with its `Checker`, so a problem is
`file:line: field: message` exactly like a character file's; a broken or missing file falls back
to `FALLBACK` for that scene (the match keeps everything, other screens get nothing) and the
game goes on. The format is in docs/SCENES.md.

Owns: the scene file format and its checks. May import game.content (YAML reading, field
checks) and game.physics.scene_world (the declaration it produces); no pygame, no OpenGL.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

from game.content.fields import Checker, Field, Problem, shown_path
from game.content.safe_yaml import ContentFileError, Document, read_document
from game.physics.scene_world import CROWD_MODES, WIND_MODES, SceneEffects, WindSpec

SCENES_DIR = Path(__file__).resolve().parent.parent / "data" / "scenes"
FORMAT_VERSION = 1
SCENE_NAMES = ("loading", "menu", "select", "match", "replay", "results", "settings", "pause")
# a replay re-simulates the kick bit for bit, so these must be as the match declares them
REPLAY_MUST_MATCH = ("net", "ball", "keeper")
# screens that never run a world: loading (kernels compiling), settings, pause (the match below
# is frozen); physics declared there is reported and ignored
NO_WORLD = ("loading", "settings", "pause")

_MATCH = SceneEffects("match", net=True, flags=2, wind=WindSpec("steady"), ball=True,
                      keeper=True, crowd="idle")
FALLBACK: dict[str, SceneEffects] = {
    "match": _MATCH,
    "replay": _MATCH.with_changes(name="replay"),
}


def _choice(name: str, help: str, choices: tuple[str, ...], example: str) -> Field:
    return Field(name, "choice", help, required=False, choices=choices, example=example)


WIND_FIELDS = (
    _choice("mode", "off: calm (only a power can bring wind); steady; gusting", WIND_MODES,
            "steady"),
    Field("velocity", "vector", "Mean wind (x along the goal line, y up, z toward the mark); "
          "a match replaces it with each kick's wind", required=False, minimum=-40.0,
          maximum=40.0, unit="m/s", example=[3.0, 0.0, 0.0]),
    Field("gust", "number", "Gusting: the share the wind swings by", required=False,
          minimum=0.0, maximum=1.0, example=0.4),
)
EFFECT_FIELDS = (
    Field("net", "flag", "The goal net (a cloth of ~2600 nodes)", required=False,
          example=True),
    Field("flags", "int", "Corner flags", required=False, minimum=0, maximum=2, example=2),
    Field("wind", "object", "The wind the cloths and the ball feel", required=False,
          fields=WIND_FIELDS),
    Field("ball", "flag", "The ball (it can be kicked)", required=False, example=True),
    Field("keeper", "flag", "The keeper's collision body", required=False, example=True),
    _choice("crowd", "The crowd's animation (drawn by the renderer)", CROWD_MODES, "idle"),
)
SCENE_FIELDS = (
    Field("format", "int", "Scene file format version", minimum=1, maximum=FORMAT_VERSION,
          example=FORMAT_VERSION),
    Field("effects", "object", "What this scene simulates; anything not named is off",
          fields=EFFECT_FIELDS),
    Field("sleeping", "flag", "Cloths at rest fall asleep (docs/SCENES.md)", required=False,
          example=True),
    Field("culling", "flag", "Cloths the camera cannot see step at a lower rate",
          required=False, example=True),
)


@dataclass
class Scenes:
    """Every scene's effects, and what was wrong with the files."""

    effects: dict[str, SceneEffects] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)

    def get(self, name: str) -> SceneEffects:
        """The scene's declaration; its fallback when its file was missing or broken."""
        if name in self.effects:
            return self.effects[name]
        return FALLBACK.get(name, SceneEffects(name))


def check_scene_file(path: Path) -> tuple[SceneEffects | None, list[Problem]]:
    """Read and check one scene file: its effects (None if broken) and its problems."""
    scene, problems, _ = _check(path)
    return scene, problems


def _check(path: Path) -> tuple[SceneEffects | None, list[Problem], Document | None]:
    shown = shown_path(path)
    try:
        document = read_document(path)
    except ContentFileError as exc:
        return None, [Problem(shown, max(exc.line, 1), "", exc.message)], None
    checker = Checker(document, shown, path.parent)
    data = checker.check_object(SCENE_FIELDS, document.data, ())
    if checker.broken:
        return None, checker.problems, document
    effects = data.get("effects", {})
    wind = effects.get("wind", {})
    mode = wind.get("mode", "off")
    gust = float(wind.get("gust", 0.0))
    if mode == "gusting" and gust == 0.0:
        checker.fail(("effects", "wind", "gust"), "a gusting wind needs a gust above 0")
    if mode != "gusting" and "gust" in wind:
        checker.fail(("effects", "wind", "gust"), f"gust is only used by a gusting wind "
                     f"(this one is {mode})")
    if checker.broken:
        return None, checker.problems, document
    scene = SceneEffects(
        name=path.stem, net=effects.get("net", False), flags=effects.get("flags", 0),
        wind=WindSpec(mode, tuple(wind.get("velocity", (0.0, 0.0, 0.0))), gust),
        ball=effects.get("ball", False), keeper=effects.get("keeper", False),
        crowd=effects.get("crowd", "still"), sleeping=data.get("sleeping", True),
        culling=data.get("culling", True), source=shown)
    return scene, checker.problems, document


def load_scenes(folder: Path = SCENES_DIR) -> Scenes:
    """Every scene file in the folder; never raises (problems are collected, fallbacks used)."""
    scenes = Scenes()
    documents = {}
    if not folder.is_dir():
        scenes.problems.append(f"{shown_path(folder)}: scene folder not found; every scene "
                               "uses its built-in fallback")
        return scenes
    for path in sorted(folder.glob("*.yaml")):
        if path.stem not in SCENE_NAMES:
            scenes.problems.append(f"{shown_path(path)}:1: no screen is called '{path.stem}' "
                                   f"(scenes: {', '.join(SCENE_NAMES)}); skipped")
            continue
        scene, problems, document = _check(path)
        scenes.problems += [str(p) for p in problems]
        if scene is None:
            scenes.problems.append(f"{shown_path(path)}: scene skipped, its built-in fallback "
                                   "is used: fix the problems above")
            continue
        if scene.name in NO_WORLD and scene.has_physics:
            line = document.line(("effects",))
            scenes.problems.append(f"{scene.source}:{line}: effects: the {scene.name} screen "
                                   "runs no physics world; only its crowd is used")
            scene = SceneEffects(scene.name, crowd=scene.crowd, source=scene.source)
        scenes.effects[scene.name] = scene
        documents[scene.name] = document
    match, replay = scenes.effects.get("match"), scenes.effects.get("replay")
    if match is not None and replay is not None:
        for name in REPLAY_MUST_MATCH:
            if getattr(match, name) != getattr(replay, name):
                line = documents["replay"].line(("effects", name))
                scenes.problems.append(
                    f"{replay.source}:{line}: effects.{name}: must be {getattr(match, name)} as in "
                    f"{match.source} (a replay re-simulates the kick bit for bit); the "
                    "match's value is used")
                scenes.effects["replay"] = scenes.effects["replay"].with_changes(
                    **{name: getattr(match, name)})
    for name in SCENE_NAMES:
        if name not in scenes.effects and name in FALLBACK:
            scenes.problems.append(f"{shown_path(folder / (name + '.yaml'))}: missing; the "
                                   f"built-in {name} scene (everything on) is used")
    return scenes


_DEFAULT: Scenes | None = None


def default_scenes() -> Scenes:
    """The game's scenes, read once per run; their problems are logged once."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = load_scenes()
        for problem in _DEFAULT.problems:
            logging.getLogger(__name__).warning(problem)
    return _DEFAULT
