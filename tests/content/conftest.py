"""Fixtures for the content tests (helpers live in content_helpers.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
from content_helpers import FakeWorld, make_content_folder


@pytest.fixture
def world() -> FakeWorld:
    return FakeWorld()


@pytest.fixture
def content_folder(tmp_path: Path) -> Path:
    return make_content_folder(tmp_path / "data")
