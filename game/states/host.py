"""What a screen may use of the app it lives in: `StateHost`, the one interface between states and
game.app.App (Arcade's View sees its Window the same way: through a few named members).

A state is handed its host when it is made (`State(app)`) and keeps it as `self.app`; it may
use exactly the members below and nothing else of App (tests/test_state_host.py reads every
state module and fails on a member outside this list, and checks that App has each one). Tests
hand states small fakes that have the members a screen needs. The members, by job:

- the stack: `push`, `pop`, `replace`, `pop_to_menu`, `quit`, `after_loading` (the loading
  screen's way out: the menu, or a replay file's playback);
- what every screen shares: `settings` (and `apply_settings`, `preview_window` for the
  settings screen), `input` (its bindings, rebound there), `audio`, the characters (`roster`,
  `roster_problems`, `load_roster`, `content`, `power_of`, `powerups`), `next_match_seed`,
  the F3 overlay (`debug`, `debug_numbers`);
- how this run was started: `autoplay`, `headless`, `physics_source` (the name a replay file
  records);
- what the run did: `record` (game.run_record.RunRecord: the summary's kicks and matches, the
  bad input met), `end_match` (the record, and the match's replay file saved),
  `finish_replay_file` (a replay file ran out: the menu, or the end of a headless run), the
  startup marks (`mark_startup`, `mark_menu_reached`) and the work that outlives a screen
  (`warmup`: a window's kernels loading on a thread; `clip_export`: F9's background export).

Only typing here: no game module is imported at run time.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from game.audio import Audio
    from game.content import Content, Power, PowerUp
    from game.input.hub import InputHub
    from game.match.session import MatchSession
    from game.media.background_export import BackgroundExport
    from game.run_record import RunRecord
    from game.settings import Settings
    from game.states.base import State
    from game.states.loading import Warmup
    from game.states.roster import Pick


class StateHost(Protocol):
    """The members of game.app.App that a state may use (see the module's docstring)."""

    # the stack
    def push(self, state: State) -> None: ...
    def pop(self) -> None: ...
    def replace(self, state: State) -> None: ...
    def pop_to_menu(self) -> None: ...
    def quit(self) -> None: ...
    def after_loading(self) -> None: ...

    # what every screen shares
    settings: Settings
    input: InputHub
    audio: Audio
    roster: tuple[Pick, ...]
    roster_problems: list[str]
    content: Content | None
    debug: bool

    def apply_settings(self, values: dict[str, Any]) -> None: ...
    def preview_window(self, values: dict[str, Any]) -> None: ...
    def load_roster(self) -> None: ...
    def power_of(self, character_id: str) -> Power | None: ...
    @property
    def powerups(self) -> dict[str, PowerUp]: ...
    def next_match_seed(self, peek: bool = False) -> int: ...
    def debug_numbers(self) -> dict[str, float]: ...

    # how this run was started
    autoplay: bool
    headless: bool
    physics_source: str

    # what the run did
    record: RunRecord
    warmup: Warmup | None
    clip_export: BackgroundExport | None

    def end_match(self, session: MatchSession) -> None: ...
    def finish_replay_file(self) -> None: ...
    def mark_startup(self, part: str) -> None: ...
    def mark_menu_reached(self) -> None: ...
