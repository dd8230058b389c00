"""The one place the match reaches for a physics world, so every use goes through the contract.

`physics()` returns game.physics's MatchWorld, KeeperSpec, Shot and FRAME_DT, and `source`, the
name a replay file records for the world that played it.
"""

from __future__ import annotations

from functools import cache
from types import SimpleNamespace

SOURCE = "game.physics"  # what a replay records as the physics that played it


@cache
def physics() -> SimpleNamespace:
    from game.physics import FRAME_DT, KeeperSpec, MatchWorld, Shot

    return SimpleNamespace(MatchWorld=MatchWorld, KeeperSpec=KeeperSpec, Shot=Shot,
                           FRAME_DT=FRAME_DT, source=SOURCE)
