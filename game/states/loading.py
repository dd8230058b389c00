"""The first screen: a progress bar while numba compiles (or loads from its cache) the kernels.

One task per fixed step, so the bar moves between tasks. The time from start to the menu is
measured (`App.startup_s`), reported in the headless summary, not asserted anywhere.
"""

from __future__ import annotations

from game.frame import Frame, MenuView
from game.states.base import State


class LoadingState(State):
    name = "loading"

    def __init__(self, app):
        super().__init__(app)
        self.tasks = [
            ("physics kernels", self._warm_physics),
            ("characters", self.app.load_roster),
            ("sounds", self.app.audio.load),
        ]
        self.done = 0

    def _warm_physics(self) -> None:
        """Build a world and kick once: every kernel compiles (or loads) now, not mid-kick."""
        from game.match.kick import KickSetup
        from game.match.session import DEFAULT_KEEPER, make_world
        from game.match.world import physics

        api = physics()
        world = make_world(KickSetup(index=0, kicker=0, seed=0, keeper=dict(DEFAULT_KEEPER),
                                     preset=self.app.settings["physics.preset"]))
        world.reset()
        world.kick(api.Shot(speed=25.0, aim_x=1.0, aim_y=1.0, spin=(0.0, 5.0, 0.0)))
        world.keeper_dive("left")
        for _ in range(3):
            world.step()
        self.app.physics_source = api.source

    def update(self, controls, system) -> None:
        super().update(controls, system)
        if self.done < len(self.tasks):
            _, task = self.tasks[self.done]
            task()
            self.done += 1
            return
        self.app.after_loading()

    def view(self) -> Frame:
        label = self.tasks[self.done][0] if self.done < len(self.tasks) else "ready"
        return Frame(scene="loading", menu=MenuView(
            title="Shootout", subtitle=f"Loading {label}...",
            progress=self.done / len(self.tasks)))
