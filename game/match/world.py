"""The one place the match reaches for a physics world, so every use goes through the contract.

`physics()` returns game.physics's MatchWorld, KeeperSpec, Shot and FRAME_DT when that package is
there, else the ballistic stand-in (game.match.standin) so the game runs before physics lands.
"""

from __future__ import annotations

from functools import cache
from types import SimpleNamespace


@cache
def physics() -> SimpleNamespace:
    try:
        from game.physics import FRAME_DT, KeeperSpec, MatchWorld, Shot
        source = "game.physics"
    except ImportError:
        from game.match.standin import FRAME_DT, KeeperSpec, MatchWorld, Shot
        source = "game.match.standin"
    return SimpleNamespace(MatchWorld=MatchWorld, KeeperSpec=KeeperSpec, Shot=Shot,
                           FRAME_DT=FRAME_DT, source=source)
