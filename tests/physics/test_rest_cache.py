"""Cloth rest shapes on disk (game.physics.rest_cache): a second process loads the shape the
first one settled, bit for bit; a corrupt, foreign or misshapen file is logged (one line) and
settled again, never trusted; writes are atomic; other inputs mean another file."""

from __future__ import annotations

import numpy as np
import pytest

from game.physics import get_preset, rest_cache, world
from game.physics.goal import build_flags


@pytest.fixture
def cache_folder(tmp_path, monkeypatch):
    place = tmp_path / "rest"
    monkeypatch.setattr(rest_cache, "folder", lambda: place)
    monkeypatch.setattr(world, "_REST_CACHE", {})  # a fresh process's memory
    rest_cache._SAID.clear()
    return place


def _flag():
    return build_flags(get_preset("low"), 1)[0]


def _settle(cloth, calls: list) -> None:
    """What settled_cloth does, counted: the shape a key settles to (here: a fixed sag)."""
    calls.append(1)
    cloth.positions[:, 1] -= 0.01 * np.arange(len(cloth.positions)) / len(cloth.positions)


def test_a_second_start_loads_the_settled_shape_bit_for_bit(cache_folder):
    calls: list = []
    first = _flag()
    world.settled_cloth(first, get_preset("low"), 2)
    files = list(cache_folder.glob("*.npz"))
    assert len(files) == 1
    assert not list(cache_folder.glob("*.tmp"))  # the temporary file was renamed into place
    world._REST_CACHE.clear()  # the next process
    second = _flag()
    world._cached_rest(second, ("hung", get_preset("low"), second.name, 2),
                       lambda: _settle(second, calls))
    assert calls == []  # loaded, not settled
    assert np.array_equal(second.positions, first.positions)
    assert np.array_equal(second.rest_positions, first.rest_positions)
    assert not np.array_equal(second.positions, _flag().positions)  # it did hang


@pytest.mark.parametrize("damage", ["garbage", "truncated", "foreign", "shape", "nan"])
def test_a_bad_file_is_said_and_settled_again(cache_folder, caplog, damage):
    calls: list = []
    cloth = _flag()
    key = ("hung", get_preset("low"), cloth.name, 2)
    digest = rest_cache.shape_digest(cloth, key)
    good = cloth.positions + 1.0
    path = rest_cache.store(digest, good)
    if damage == "garbage":
        path.write_bytes(b"not a shape at all")
    elif damage == "truncated":
        path.write_bytes(path.read_bytes()[:100])
    elif damage == "foreign":
        rest_cache.store("0" * 64, good)
        (cache_folder / f"{'0' * 64}.npz").replace(path)
    elif damage == "shape":
        rest_cache.store(digest, good[:-1])
    else:
        bad = good.copy()
        bad[3, 1] = np.nan
        rest_cache.store(digest, bad)
    world._cached_rest(cloth, key, lambda: _settle(cloth, calls))
    assert calls == [1]  # not trusted: settled again
    err = caplog.text
    assert "cloth rest shape" in err and str(path) in err and "settling again" in err
    # and rewritten: the next process loads the settled shape
    assert np.array_equal(rest_cache.load(digest, cloth.positions.shape), cloth.positions)


def test_other_inputs_have_another_digest():
    cloth = _flag()
    key = ("hung", get_preset("low"), cloth.name, 2)
    digest = rest_cache.shape_digest(cloth, key)
    assert digest == rest_cache.shape_digest(_flag(), key)
    assert digest != rest_cache.shape_digest(cloth, ("hung", get_preset("low"), cloth.name, 3))
    assert digest != rest_cache.shape_digest(cloth, ("hung", get_preset("medium"), cloth.name,
                                                     2))
    other = _flag()
    other.stiffness[0] *= 1.001
    assert digest != rest_cache.shape_digest(other, key)


def test_an_unwritable_folder_is_said_and_the_game_goes_on(tmp_path, caplog, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the folder should be")
    place = blocker / "rest"
    monkeypatch.setattr(rest_cache, "folder", lambda: place)
    monkeypatch.setattr(world, "_REST_CACHE", {})
    rest_cache._SAID.clear()
    cloth = _flag()
    world.settled_cloth(cloth, get_preset("low"), 2)
    assert "cannot keep cloth rest shapes" in caplog.text
    assert not np.array_equal(cloth.positions, _flag().positions)  # settled all the same
