"""Where the game's problems go: the "game" logger's one handler, one line per problem.

Every module logs to `logging.getLogger(__name__)` (a child of "game") and imports nothing from
here; an entry point (main.py, `python -m game.replay_export`) calls `setup()` once, which
writes each record to stderr as `shootout: MESSAGE`. Without it (a test, an embedding program)
records at WARNING and above reach Python's last-resort handler, the message alone on stderr.
A command's own result (a report, a table, JSON) is printed on stdout, not logged.
"""

from __future__ import annotations

import logging
import sys
from typing import TextIO

PREFIX = "shootout: "


class _CurrentStderr(logging.StreamHandler):
    """A StreamHandler on whatever sys.stderr is when a record comes (pytest swaps it)."""

    def __init__(self, stream: TextIO | None = None) -> None:
        super().__init__(stream)
        self._fixed = stream

    def emit(self, record: logging.LogRecord) -> None:
        self.stream = self._fixed or sys.stderr
        super().emit(record)


def setup(stream: TextIO | None = None, level: int = logging.INFO) -> logging.Logger:
    """The "game" logger with exactly one handler (calling it again replaces it)."""
    logger = logging.getLogger("game")
    for old in [h for h in logger.handlers if isinstance(h, _CurrentStderr)]:
        logger.removeHandler(old)
    handler = _CurrentStderr(stream)
    handler.setFormatter(logging.Formatter(PREFIX + "%(message)s"))
    logger.addHandler(handler)
    logger.setLevel(level)
    logger.propagate = False
    return logger
