"""Every bad argument is a usage message and exit 2, never a traceback; numbers have ranges."""

from __future__ import annotations

import pytest

from tests.hostile.helpers import run

BAD_COMMAND_LINES = [
    (["-m", "game.sim", "shot", "--speed", "30", "--aim", "0", "1", "--spin", "0", "1e300", "0"],
     "argument --spin: '1e300': must be a finite number from -200 to 200 rad/s"),
    (["-m", "game.sim", "shot", "--speed", "30", "--aim", "1e300", "1"],
     "argument --aim: '1e300': must be a finite number from -20 to 20 m"),
    (["-m", "game.sim", "shot", "--speed", "30", "--aim", "0", "1", "--wind", "1e300", "0", "0"],
     "argument --wind: '1e300': must be a finite number from -40 to 40 m/s"),
    (["-m", "game.sim", "shot", "--speed", "30", "--aim", "nan", "1"],
     "argument --aim: 'nan': must be a finite number"),
    (["-m", "game.content", "schema", "--output", "no/such/folder/x.json"],
     "--output no/such/folder/x.json: its folder no/such/folder does not exist"),
    (["-m", "game.content", "schema", "--output", "tests"], "--output tests: is a folder"),
    (["main.py", "--screenshot", "tests"], "--screenshot tests: is a folder; name a file"),
    (["main.py", "--screenshot", "x.png", "--frames", "1000000000000"],
     "argument --frames: 1000000000000: must be from 1 to 10000"),
    (["main.py", "--headless", "--autoplay", "--kicks", "100000000"],
     "argument --kicks: 100000000: must be from 1 to 10000"),
    (["main.py", "--headless", "--autoplay", "--seed", "9" * 5000],
     "argument --seed: '9999999999999999999999999999999999999999' is not a whole number"),
    (["main.py", "--size", "0x0", "--screenshot", "x.png"],
     "argument --size: size 0x0 is outside 320x240 .. 7680x4320"),
    (["-m", "game.bench", "render", "--size", "big"],
     "argument --size: size must look like 1280x720, not 'big'"),
    (["-m", "game.bench", "render", "--size", "1280"],
     "argument --size: size must look like 1280x720, not '1280'"),
    (["-m", "game.bench", "render", "--size", "0x0"],
     "argument --size: size 0x0 is outside 16x16 .. 7680x4320"),
    (["-m", "game.bench", "render", "--frames", "-5"],
     "argument --frames: -5: must be from 1 to 100000"),
    (["-m", "game.bench", "render", "--preset", "ultra"],
     "argument --preset: invalid choice: 'ultra'"),
    (["-m", "game.bench", "scenes", "--preset", "ultra"],
     "argument --preset: invalid choice: 'ultra'"),
]


@pytest.mark.parametrize(("args", "message"), BAD_COMMAND_LINES,
                         ids=[" ".join(a)[:60] for a, _ in BAD_COMMAND_LINES])
def test_a_bad_command_line_is_a_usage_message_and_exit_2(tmp_path, args, message):
    result = run(args, tmp_path, timeout=60)
    assert result.returncode == 2
    assert result.stdout == ""
    last = result.stderr.strip().splitlines()[-1]
    assert last.split("error: ", 1)[-1].startswith(message)
    assert result.stderr.startswith("usage: ")
