"""The shipped intros: one per character, named by its YAML, short, small and playable, made by
tools/make_intros.py with the game's own renderer from a real kick in which the keeper uses his
power (the same effect names the match hands the renderer)."""

from __future__ import annotations

import av
import numpy as np
import pytest

from game.content import load_content
from game.media import VideoPlayer, open_video
from tools.make_intros import FPS, LEAD, SECONDS, intro_kick, intro_path, script_for

SHIPPED = ("blitz", "frost", "gale", "titan", "velcro")
LIMIT = 500 * 1024  # bytes: each intro ships under half a megabyte


@pytest.fixture(scope="module")
def content():
    return load_content()


@pytest.fixture(scope="module")
def characters(content):
    return content.characters


@pytest.mark.parametrize("cid", SHIPPED)
def test_each_character_names_an_intro_that_is_about_3s_small_and_h264(characters, cid):
    path = characters[cid].video
    assert path is not None and path.name == f"{cid}.mp4"
    assert path.is_file(), f"{path} missing: run python tools/make_intros.py"
    assert path.stat().st_size < LIMIT
    container, stream, info = open_video(path)
    try:
        assert info.frames / info.fps == pytest.approx(SECONDS, abs=0.05)
        assert info.codec == "h264"
        assert (info.width, info.height) == (640, 360)
        decoded = [f.to_ndarray(format="rgb24") for f in container.decode(stream)]
    finally:
        container.close()
    assert len(decoded) == info.frames == round(SECONDS * FPS)
    assert decoded[0].mean() > 40  # the pitch, lit, from the first frame
    assert decoded[-1].mean() < 20  # faded to black for the cut to the match


@pytest.mark.parametrize("cid", SHIPPED)
def test_each_intro_kick_shows_the_keepers_power_from_the_strike(content, cid):
    """The intro's scripted kick: the keeper presses his special as the ball is struck, his
    power starts that step, and the effect the renderer draws for it runs in the pictures
    after the strike (game.states.hud.effects, as in the match)."""
    from game.states import hud

    character = content.characters[cid]
    kick, _, steps = intro_kick(character, content)
    seen: set[str] = set()
    for _ in steps:
        since = kick.since_strike
        if since is not None:
            seen.update(hud.effects(kick.world)[0])
            if since > SECONDS - LEAD:
                break
    assert kick.activations == [(kick.strike_step + 1, 1)]
    kind = character.power.effects[0].kind
    shown = {"grow": "grow"}.get(kind, kind)
    assert shown in seen, (cid, seen)
    assert kick.dived


def test_the_intro_kicks_end_as_each_power_tells_it(content):
    """Blitz reaches a hard one, Frost, Titan and Velcro keep a low ball out (Velcro's sticks),
    and Gale's gust blows the shot wide: what each intro shows of its power."""
    outcomes = {}
    for cid in SHIPPED:
        kick, _, steps = intro_kick(content.characters[cid], content)
        for _ in steps:
            if kick.decided:
                break
        outcomes[cid] = (kick.outcome.kind, kick.outcome.detail)
    assert outcomes["gale"][0] == "wide"
    assert outcomes["velcro"] == ("saved", "caught")
    for cid in ("blitz", "frost", "titan"):
        assert outcomes[cid][0] == "saved", (cid, outcomes[cid])


def test_a_power_without_its_own_script_gets_the_default_kick(characters):
    from dataclasses import replace

    from tools.make_intros import DEFAULT_SCRIPT, SCRIPTS

    assert script_for(characters["blitz"]) == SCRIPTS["speed_burst"]
    assert script_for(replace(characters["titan"], power=None)) == DEFAULT_SCRIPT


def test_an_intro_plays_through_without_falling_back(characters, clock):
    messages: list[str] = []
    frames = round(SECONDS * FPS)
    with VideoPlayer(characters["titan"].video, title="Titan", clock=clock,
                     report=messages.append) as player:
        for n in range(frames + 1):  # every frame of 3 s at 30 fps, then one past the end
            clock.now = n / FPS
            player.update(wait=5.0)
        assert player.finished and not player.fallback
        assert player.index == frames - 1
        assert messages == []


def test_intros_go_where_the_yaml_says(characters):
    assert intro_path(characters["velcro"], characters["velcro"].source.parent.parent) == \
        characters["velcro"].video


@pytest.mark.gl
def test_the_committed_intro_is_what_the_tool_renders(content, gl_window):
    """The shipped file's first pictures against the game's renderer drawing them now, within
    x264's loss (another Mesa may round a few pixels differently, so not bytes here; the tool's
    --check compares bytes on the machine that built them)."""
    from tools.make_intros import intro_frames, renderer_draw

    drawn = intro_frames(content.characters["blitz"], content, renderer_draw())  # lazily
    with av.open(str(content.characters["blitz"].video)) as container:
        shipped = [f.to_ndarray(format="rgb24") for _, f in zip(
            range(6), container.decode(video=0), strict=False)]
    for ours, theirs in zip(drawn, shipped, strict=False):  # the first six
        # 8x8 block means: x264 at CRF 33 smears the crowd's detail, not what stands where
        # (here the worst block was off by 24 of 255; Titan's pictures, by 200, where he stands)
        ours_b, theirs_b = (a.reshape(45, 8, 80, 8, 3).mean(axis=(1, 3)) for a in (ours, theirs))
        assert np.abs(ours_b - theirs_b).max() < 40
        assert np.abs(ours_b - theirs_b).mean() < 4.0


@pytest.mark.gl
def test_a_rebuilt_intro_is_the_same_bytes(content, gl_window, tmp_path):
    """Two builds of the same (shortened) intro, each with a fresh renderer: byte for byte the
    same file (one-thread x264, fixed options, the kick scripted step by step). 1.2 s is the
    stance, the strike and the power's first frames."""
    from tools.make_intros import make_intro, renderer_draw

    titan = content.characters["titan"]
    first = make_intro(titan, tmp_path / "a.mp4", content, renderer_draw(), seconds=1.2)
    second = make_intro(titan, tmp_path / "b.mp4", content, renderer_draw(), seconds=1.2)
    assert first.stat().st_size > 10_000
    assert first.read_bytes() == second.read_bytes()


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
