"""The shipped intros: one per character, named by its YAML, short, small, and playable."""

from __future__ import annotations

import av
import numpy as np
import pytest

from game.content import load_content
from game.media import VideoPlayer, open_video
from tools.make_intros import FPS, SECONDS, IntroPainter, intro_path

SHIPPED = ("blitz", "frost", "gale", "titan", "velcro")


@pytest.fixture(scope="module")
def characters():
    return load_content().characters


@pytest.mark.parametrize("cid", SHIPPED)
def test_each_character_names_an_intro_that_is_short_small_and_h264(characters, cid):
    path = characters[cid].video
    assert path is not None and path.name == f"{cid}.mp4"
    assert path.is_file(), f"{path} missing: run python tools/make_intros.py"
    assert path.stat().st_size <= 300 * 1024
    container, stream, info = open_video(path)
    try:
        seconds = info.frames / info.fps
        assert 2.0 <= seconds <= 4.0
        assert info.codec == "h264"
        assert (info.width, info.height) == (640, 360)
        assert sum(1 for _ in container.decode(stream)) == info.frames
    finally:
        container.close()


def test_an_intro_plays_through_without_falling_back(characters, clock):
    messages: list[str] = []
    with VideoPlayer(characters["titan"].video, title="Titan", clock=clock,
                     report=messages.append) as player:
        for n in range(91):  # every frame of 3 s at 30 fps, then one past the end
            clock.now = n / FPS
            player.update(wait=5.0)
        assert player.finished and not player.fallback
        assert player.index == 89
        assert messages == []


def test_the_painter_draws_in_the_characters_colours(characters):
    titan = IntroPainter(characters["titan"]).frame(round(2.0 * FPS))
    frost = IntroPainter(characters["frost"]).frame(round(2.0 * FPS))
    assert titan.shape == (360, 640, 3) and titan.dtype == np.uint8
    shirt = np.array([round(c * 255) for c in characters["titan"].colours["shirt"]])
    assert np.any(np.all(titan == shirt, axis=-1))  # the shirt-coloured stripes
    assert not np.array_equal(titan, frost)
    last = IntroPainter(characters["gale"]).frame(round(SECONDS * FPS) - 1)
    assert last.mean() < 20  # faded to black for the cut to the match


def test_intros_go_where_the_yaml_says(characters):
    assert intro_path(characters["velcro"], characters["velcro"].source.parent.parent) == \
        characters["velcro"].video


def test_the_committed_intro_is_what_the_tool_makes(characters):
    # Decoded first frame of the shipped file against the painter's frame 0, within x264's loss.
    painted = IntroPainter(characters["blitz"]).frame(0).astype(np.int16)
    with av.open(str(characters["blitz"].video)) as container:
        first = next(container.decode(video=0)).to_ndarray(format="rgb24").astype(np.int16)
    assert np.abs(first - painted).mean() < 6.0


def test_a_player_for_a_character_uses_its_video_name_and_colours(characters, clock):
    with VideoPlayer.for_character(characters["frost"], loop=True, clock=clock) as player:
        assert player.path == characters["frost"].video
        assert player.title == "Frost" and player.loop
        assert player.colours == (characters["frost"].colours["shirt"],
                                  characters["frost"].colours["gloves"])
        assert player.update(wait=5.0) and not player.fallback


def test_a_character_without_a_video_gets_its_card(characters, clock):
    from dataclasses import replace

    from game.media import title_card

    silent = replace(characters["gale"], video=None)
    messages: list[str] = []
    with VideoPlayer.for_character(silent, clock=clock, report=messages.append) as player:
        assert player.fallback
        assert "gale.yaml (names no video)" in messages[0]
        shirt, gloves = silent.colours["shirt"], silent.colours["gloves"]
        assert np.array_equal(player.image, title_card("Gale", (640, 360), primary=shirt,
                                                       secondary=gloves))
