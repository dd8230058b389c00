"""Hand-built Frames for every scene, so the renderer's tests and its benchmark have
something true to draw before (and besides) the game's real states.

The net, the flags, the keeper's capsules and the ball in the replay come from a real
game.physics MatchWorld (settled, then a shot into the top corner), computed once per process.
This module is development data for the renderer (its tests and benchmark; the README's
screenshots come from the real states): the renderer itself never imports physics, and nothing
here imports OpenGL.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import lru_cache

import numpy as np

from game.frame import (
    BallView,
    BodyView,
    Camera,
    ClothView,
    Frame,
    HudView,
    KickerView,
    MenuView,
    PlayerPick,
    PowerBadge,
    StatBar,
)
from game.physics import KeeperSpec, MatchWorld, Shot

SCENES = ("menu", "select", "match", "replay", "results", "pause", "settings")

KEEPER_COLOURS = {  # primary (shirt), secondary (gloves, shorts) for sample characters
    "titan": ((0.95, 0.55, 0.05), (0.1, 0.1, 0.1)),
    "blitz": ((0.95, 0.85, 0.1), (0.1, 0.1, 0.5)),
    "frost": ((0.35, 0.75, 0.95), (0.95, 0.95, 1.0)),
    "gale": ((0.2, 0.75, 0.35), (0.95, 0.95, 0.95)),
    "velcro": ((0.6, 0.2, 0.75), (0.95, 0.55, 0.1)),
}

def grid_triangles(columns: int, rows: int) -> np.ndarray:
    """Two triangles per cell of a columns x rows node grid (row-major node order)."""
    i, j = np.meshgrid(np.arange(rows - 1), np.arange(columns - 1), indexing="ij")
    a = (i * columns + j).ravel()
    b, c, d = a + 1, a + columns, a + columns + 1
    return np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)]).astype(np.int32)


def net_cloth(struck: bool = False) -> ClothView:
    """The net at rest, or struck by a shot into its top corner (physics' arrays)."""
    snap = physics_snapshot()
    pos = snap["net_hit" if struck else "net_rest"].copy()
    return ClothView(name="net", positions=pos, triangles=snap["net_triangles"])


FLAG_COLUMNS, FLAG_ROWS = 16, 11


def flag_cloth(name: str, flag_id: str, pole_x: float, pole_z: float, t: float,
               wind: float = 1.0, sign: float = 1.0) -> ClothView:
    """A flag pinned to a pole along its left edge, waving in the wind along +-x."""
    u = np.linspace(0.0, 1.0, FLAG_COLUMNS)
    v = np.linspace(0.0, 1.0, FLAG_ROWS)
    uu, vv = np.meshgrid(u, v)  # rows of columns
    length, height, top = 1.5, 1.0, 3.4
    wave = 0.16 * uu * np.sin(7.0 * uu - 5.0 * t + 0.8 * vv) * wind
    x = pole_x + sign * length * uu * (1.0 - 0.05 * uu)
    y = top - height + height * vv - 0.12 * uu * uu * (1.1 - wind)
    z = pole_z + wave
    pos = np.stack([x, y, z], -1).reshape(-1, 3).astype(np.float64)
    uvs = np.stack([uu, 1.0 - vv], -1).reshape(-1, 2).astype(np.float32)  # v = 0 at the top
    return ClothView(name=name, positions=pos, triangles=grid_triangles(FLAG_COLUMNS, FLAG_ROWS),
                     uvs=uvs, texture=f"textures/flag_{flag_id}.png")


def waving_flags(t: float) -> list[ClothView]:
    """Two flags waved by a formula, not physics (`game.bench render --no-physics`)."""
    return [flag_cloth("flag_left", "titan", -9.5, -3.0, t, sign=-1.0),
            flag_cloth("flag_right", "frost", 9.5, -3.0, t + 1.3, sign=1.0)]


@lru_cache(maxsize=1)
def physics_snapshot() -> dict:
    """Arrays from one real kick: the net at rest and struck, flags in the wind, keeper poses."""
    world = MatchWorld(preset="medium", keeper=KeeperSpec(),
                       wind=(3.0, 0.0, 0.6), seed=3)
    for _ in range(45):
        world.step()
    snap = {
        "net_triangles": world.net.triangles.copy(),
        "net_rest": world.net.positions.copy(),
        "flags": [(f.name, f.positions.copy(), f.triangles.copy(), f.uvs.copy())
                  for f in world.flags],
        "keeper_stand": world.keeper_capsules.copy(),
        "keeper_names": tuple(world.keeper_part_names),
    }
    world.reset()
    world.keeper_dive("left")
    world.kick(Shot(29.0, 2.6, 1.7, spin=(0.0, 0.0, 0.0)))
    deepest = 0.0
    for _ in range(120):  # on until the net has caught the ball at its deepest
        world.step()
        z = float(world.ball_position[2])
        if z < -0.3 and z > deepest + 0.01:
            break
        deepest = min(deepest, z)
    snap["net_hit"] = world.net.positions.copy()
    snap["ball_hit"] = world.ball_position.copy()
    snap["keeper_dive"] = world.keeper_capsules.copy()
    snap["keeper_dive_state"] = world.keeper_state
    return snap


def _ball(position, angle: float = 0.3) -> BallView:
    c, s = math.cos(angle), math.sin(angle)
    rot = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) @ np.array(
        [[1, 0, 0], [0, c, -s], [0, s, c]])
    return BallView(position=np.array(position, dtype=np.float64), orientation=rot)


def keeper_view(character: str, x: float = 0.0, state: str = "stand") -> BodyView:
    """A keeper in a character's colours, physics' own capsules: standing, or diving ("dive")."""
    snap = physics_snapshot()
    caps = snap["keeper_stand" if state == "stand" else "keeper_dive"].copy()
    caps[:, [0, 3]] += x
    names = snap["keeper_names"]
    state = "stand" if state == "stand" else snap["keeper_dive_state"]
    primary, secondary = KEEPER_COLOURS.get(character, ((0.9, 0.9, 0.2), (0.1, 0.1, 0.1)))
    return BodyView(capsules=caps, names=names, primary=primary, secondary=secondary,
                    state=state, label=character)


MATCH_CAMERA = Camera(eye=(0.0, 2.7, 20.0), target=(0.0, 2.0, 0.0), fov_y_deg=44.0)


def _flags() -> list[ClothView]:
    ids = {"flag_left": "titan", "flag_right": "frost"}
    return [ClothView(name=name, positions=pos.copy(), triangles=tri, uvs=uv,
                      texture=f"textures/flag_{ids.get(name, 'default')}.png")
            for name, pos, tri, uv in physics_snapshot()["flags"]]


def _replay_ball() -> tuple[float, float, float]:
    return tuple(physics_snapshot()["ball_hit"])


def _replay_keeper() -> BodyView:
    return keeper_view("titan", state="dive")


def _hud(**kw) -> HudView:
    base = dict(score=(2, 1), kicks=(("goal", "goal", "miss"), ("goal", "miss")),
                turn="Player 2 to kick", names=("Titan", "Frost"))
    base.update(kw)
    return HudView(**base)


def sample_frame(scene: str, t: float = 0.0) -> Frame:
    """A representative Frame for `scene` (one of SCENES) at time t seconds."""
    if scene == "match":
        return Frame(
            scene="match", camera=replace(MATCH_CAMERA), time=t,
            ball=_ball((0.0, 0.11, 11.0)),
            keepers=[keeper_view("titan", x=0.2)],
            kicker=KickerView(position=(-0.9, 0.0, 13.4), facing=0.3, run_up=0.55,
                              primary=KEEPER_COLOURS["frost"][0]),
            cloths=[net_cloth(), *_flags()],
            hud=_hud(power=0.68, spin=-0.3),
        )
    if scene == "replay":
        return Frame(
            scene="replay", time=t,
            camera=Camera(eye=(10.5, 1.6, 7.5), target=(0.5, 1.2, -0.2), fov_y_deg=38.0),
            ball=_ball(_replay_ball(), 1.1),
            keepers=[_replay_keeper()],
            kicker=KickerView(position=(-0.25, 0.0, 11.3), facing=0.1, run_up=1.25,
                              primary=KEEPER_COLOURS["frost"][0]),
            cloths=[net_cloth(struck=True), *_flags()],
            hud=_hud(score=(2, 2), kicks=(("goal", "goal", "miss"), ("goal", "miss", "goal")),
                     turn="", message="GOAL!", aim=(2.0, 1.5)),
        )
    if scene == "pause":
        f = sample_frame("match", t)
        f.overlay = MenuView(title="Paused", items=("Resume", "Settings", "Quit to menu"),
                             selected=0, footer="Esc to resume")
        return f
    if scene == "menu":
        return Frame(
            scene="menu", time=t,
            camera=Camera(eye=(-16.0 * math.cos(t * 0.05), 7.0, 24.0), target=(-11.0, 2.5, 3.0),
                          fov_y_deg=45.0),
            ball=_ball((0.0, 0.11, 11.0)), keepers=[keeper_view("frost")],
            cloths=[net_cloth(), *_flags()],
            menu=MenuView(title="SHOOTOUT", subtitle="A penalty shootout for two",
                          items=("Play", "Settings", "Quit"), selected=0,
                          footer="Arrows or W/S to choose, Enter to confirm"),
        )
    if scene == "settings":
        return Frame(
            scene="settings", time=t,
            camera=Camera(eye=(14.0, 6.0, 24.0), target=(0.0, 1.5, 0.0), fov_y_deg=45.0),
            cloths=[net_cloth(), *_flags()],
            menu=MenuView(title="Settings", items=("Fullscreen: off", "V-sync: on",
                                                  "Master volume: 80%", "Physics: medium",
                                                  "Controls", "Back"), selected=3,
                          footer="Left/Right to change"),
        )
    if scene == "select":
        names = ("Titan", "Blitz", "Frost", "Gale", "Velcro")
        players = tuple(PlayerPick(
            tag=f"P{i + 1}", who=who, cursor=c, character=names[c].lower(), name=names[c],
            locked=i == 1, height=1.88,
            stats=tuple(StatBar(label, v, f"{v:.2f} {unit}", f)
                        for label, v, unit, f in (("Height", 1.88, "m", 0.56),
                                                  ("Reach", 0.8, "m", 0.45),
                                                  ("Speed", 4.6, "m/s", 0.51),
                                                  ("Dive", 5.4, "m/s", 0.49),
                                                  ("Reaction", 0.2, "s", 0.73))),
            power="Cold Snap", power_text="The ball moves at 40% speed for 0.75 seconds.",
            power_limit="2 uses a match", hint="A/D: choose   Left Shift: lock")
            for i, (who, c) in enumerate((("Player 1", 2), ("CPU normal", 0))))
        return Frame(
            scene="select", time=t,
            camera=Camera(eye=(6.0, 3.0, 20.0), target=(0.0, 1.5, 0.0), fov_y_deg=45.0),
            cloths=[net_cloth(), *_flags()],
            keepers=[keeper_view("frost"), keeper_view("titan")],
            menu=MenuView(title="Choose your keeper", items=names, selected=2, preview="frost",
                          picks=("frost", "titan"), players=players,
                          hints="Esc: back   F5: reload characters"),
        )
    if scene == "results":
        return Frame(
            scene="results", time=t,
            camera=Camera(eye=(4.0, 3.5, 20.0), target=(0.0, 1.3, 0.0), fov_y_deg=42.0),
            ball=_ball((1.2, 0.11, -1.7)), keepers=[keeper_view("titan", x=-0.5)],
            cloths=[net_cloth(), *_flags()],
            hud=_hud(score=(4, 3), kicks=(("goal", "goal", "miss", "goal", "goal"),
                                          ("goal", "miss", "goal", "goal", "miss")), turn=""),
            menu=MenuView(title="Titan wins!", subtitle="4 - 3 on penalties",
                          items=("Rematch", "Main menu"), selected=0),
        )
    raise ValueError(f"no sample frame for scene {scene!r}; one of {', '.join(SCENES)}")


EFFECTS = ("slow_ball", "gust", "sticky_gloves", "grow", "shrink", "speed_burst")


def moment_frame(t: float = 1.0, banner_age: float | None = 1.0,
                 effects: tuple[str, ...] = EFFECTS,
                 names: tuple[str, str] = ("Titan", "Frost")) -> Frame:
    """The decisive moment with every new HUD field set: a result banner, both power badges
    (one just refused), a power-up toast, an idle countdown, and the effects' visuals.
    (The toast gives way to the banner on screen; banner_age=None leaves the banner out.)"""
    frame = sample_frame("match", t)
    frame.ball = _ball((1.2, 1.1, 5.5), 0.8)
    frame.hud = _hud(
        names=names, power=None, turn="Player 2 to kick",
        banner="GOAL!" if banner_age is not None else "",
        banner_detail=f"{names[0]} scores - top corner", banner_kind="goal",
        banner_age=banner_age or 0.0,
        badges=(PowerBadge("Colossus", 2, "cooling", cooldown=2.4, flash="refused",
                           flash_age=0.2, reason="cooling down 2.4 s"),
                PowerBadge("Cold Snap", 1, "on", flash="used", flash_age=0.3)),
        toast=f"Big Gloves for {names[1]} (keeper)", countdown=2.4)
    frame.effects = tuple(effects)
    frame.effect_dir = -0.8
    return frame
