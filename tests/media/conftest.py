"""Fixtures for the media tests (helpers live in media_helpers.py, imported by name)."""

from __future__ import annotations

from pathlib import Path

import pytest
from media_helpers import FakeClock, write_clip


@pytest.fixture
def clock() -> FakeClock:
    return FakeClock()


@pytest.fixture(scope="session")
def numbered_clip(tmp_path_factory) -> Path:
    """One second of numbered frames at 30 fps (frames 0..29)."""
    return write_clip(tmp_path_factory.mktemp("clips") / "numbered.mp4")
