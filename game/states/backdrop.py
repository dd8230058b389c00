"""What a screen simulates, from its scene file: the backdrop world of menus, the match's camera.

A screen that is not the match (title menu, character select, results) gets a `Backdrop`: the
physics world its scene declares (data/scenes/NAME.yaml via game.scene_files), stepped once per
fixed step, with its cloths handed to the frame and the crowd's own animation clock advanced only
when the scene animates the crowd. A screen whose scene declares no physics builds no world at all.
`watch(world, camera, app)` tells a world which camera draws it this frame, so cloths out of view
are culled (game.physics.sleep).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from game.frame import Camera, ClothView, Frame
from game.scene_files import default_scenes
from game.timestep import FRAME_DT

if TYPE_CHECKING:
    from game.states.host import StateHost

BACKDROP_CAMERA = Camera(eye=(-9.0, 1.6, 6.0), target=(-6.0, 1.4, 0.0), fov_y_deg=40.0)


def aspect_of(app: StateHost) -> float:
    """The window's width / height (16:9 when the settings do not say)."""
    try:
        return float(app.settings["window.width"]) / float(app.settings["window.height"])
    except (KeyError, TypeError, ValueError, ZeroDivisionError, AttributeError):
        return 16.0 / 9.0


def watch(world, camera: Camera, app: StateHost | None = None) -> None:
    """Give the world the camera that draws it (plain numbers), for culling."""
    schedule = getattr(world, "schedule", None)
    if schedule is None:
        return
    from game.physics.sleep import CameraView

    view = CameraView(eye=tuple(camera.eye), target=tuple(camera.target),
                      fov_y_deg=float(camera.fov_y_deg),
                      aspect=aspect_of(app) if app is not None else 16.0 / 9.0,
                      up=tuple(camera.up))
    if view != schedule.camera:  # keep the one whose frustum is already worked out
        schedule.camera = view


class Backdrop:
    """The physics behind a non-match screen, composed from its scene's declaration."""

    def __init__(self, scene: str, preset: str = "medium", seed: int = 0,
                 camera: Camera = BACKDROP_CAMERA, build: bool = True) -> None:
        """build=False: the scene without its world (the title's until a window's kernels are
        loaded, game.states.loading.Warmup); `follow` hands the clock to the one built."""
        self.effects = default_scenes().get(scene)
        self.camera = camera
        self.world = None
        self.crowd_time = 0.0  # the crowd's animation clock: runs only if the scene animates it
        self.crowd_steps = 0
        if build and self.effects.has_physics:
            from game.physics.scene_world import compose_world

            self.world = compose_world(self.effects, preset=preset, seed=seed)
            # nothing reads a backdrop's diagnostics; with them its net's frames would compile
            # a match frame of their own, with the energy ledger (driver.NO_LEDGER)
            self.world.diagnostics = False

    def follow(self, before: Backdrop) -> Backdrop:
        """This backdrop in place of `before` on screen: the crowd's clock goes on from it."""
        self.crowd_time, self.crowd_steps = before.crowd_time, before.crowd_steps
        return self

    def step(self, app: StateHost | None = None) -> None:
        """One fixed step of whatever the scene declares (nothing else)."""
        if self.world is not None:
            watch(self.world, self.camera, app)
            self.world.step()
        if self.effects.crowd != "still":
            self.crowd_time += FRAME_DT
            self.crowd_steps += 1

    def cloth_views(self, textures: tuple[str, str] | None = None) -> list[ClothView]:
        """The backdrop's cloths as views of the physics arrays (none without a world).

        textures: the two flags' pictures (game.states.pitch.flag_textures); default flags
        when the screen has no keepers to fly them for.
        """
        if self.world is None:
            return []
        from game.states.pitch import DEFAULT_FLAG, cloth_views

        return cloth_views(self.world, textures or (DEFAULT_FLAG, DEFAULT_FLAG))

    def dress(self, frame: Frame, textures: tuple[str, str] | None = None) -> Frame:
        """Put the backdrop into a screen's frame: its cloths, its crowd, and the crowd's own
        clock as the frame's time (stopped while the crowd is still)."""
        frame.cloths = self.cloth_views(textures)
        frame.crowd = self.effects.crowd
        frame.time = self.crowd_time
        return frame
