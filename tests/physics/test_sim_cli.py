"""`python -m game.sim shot ... --json`: the keys the tools read, and exit 2 on bad arguments."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from game.physics import PRESETS, get_preset
from game.settings import PRESETS as SETTING_PRESETS
from game.sim.__main__ import main

ROOT = Path(__file__).resolve().parents[2]
KEYS = {"outcome", "finite", "ball_escaped", "max_strain_structural", "max_strain_shear",
        "max_strain_flags", "ball_final_position", "frames", "substeps_per_frame",
        "sim_ms_per_frame", "net_bulge", "ball_depth"}


def run_json(capsys, *args: str) -> dict:
    assert main(["shot", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_a_top_corner_shot_reports_a_goal_that_stayed_in(capsys):
    result = run_json(capsys, "--speed", "40", "--aim", "3.2", "2.1", "--seconds", "2")
    assert KEYS <= set(result)
    assert result["outcome"] == "goal"
    assert result["finite"] is True and result["ball_escaped"] is False
    assert result["frames"] == 120
    assert 1.0 < result["max_strain_structural"] <= 1.105
    assert 1.0 < result["max_strain_flags"] <= 1.105
    # the net was pushed back and the ball went in behind the line (numbers: docs/PHYSICS.md)
    assert result["net_bulge"] > 0.05 and result["ball_depth"] > 0.2
    # where the ball's energy went (issue 15): the parts add up to its kinetic loss
    energy = result["energy"]
    # (to the net's peak, 2 frames after the first touch: about 20 J of the ball's 344 J since
    # the contact's skin shrinks with the step, 200 J before, when the seed's 4 mm gap's push
    # and the wall stop took it at once)
    assert energy["ball_kinetic_lost"] > 10.0
    parts = (energy["net_kinetic_elastic_peak"] + energy["gravitational_gained"]
             + energy["dissipated_damping"] + energy["dissipated_constraint"]
             + energy["dissipated_contact"] + energy["other"])
    assert parts == pytest.approx(energy["ball_kinetic_lost"], rel=0.02)
    assert result["substeps_per_frame"] > get_preset().substeps  # more near the goal
    assert len(result["ball_final_position"]) == 3
    assert result["events"][0]["kind"] == "kick"


def test_spin_wind_dive_and_preset_flags_are_used(capsys):
    saved = run_json(capsys, "--speed", "22", "--aim", "2.0", "1.2", "--dive", "right",
                     "--preset", "low")
    assert saved["outcome"] == "saved" and saved["preset"] == "low"
    # aimed 2 m left of the keeper: a ball aimed at him meets his hands before the line
    curled = run_json(capsys, "--speed", "30", "--aim", "-2.0", "1.5", "--spin", "0", "60", "0",
                      "--wind", "0", "0", "0", "--seconds", "0.5")
    assert curled["crossing"][0] < -2.0 - 0.6


@pytest.mark.parametrize("args", [
    [],
    ["shot"],
    ["shot", "--speed", "30"],
    ["shot", "--speed", "fast", "--aim", "0", "1"],
    ["shot", "--speed", "30", "--aim", "0"],
    ["shot", "--speed", "-3", "--aim", "0", "1"],
    ["shot", "--speed", "30", "--aim", "0", "1", "--dive", "sideways"],
    ["shot", "--speed", "30", "--aim", "0", "1", "--preset", "ultra"],
    ["shot", "--speed", "30", "--aim", "nan", "1"],
    ["shot", "--speed", "30", "--aim", "0", "1", "--seconds", "0"],
])
def test_bad_arguments_print_the_usage_and_exit_2(capsys, args):
    with pytest.raises(SystemExit) as exit_info:
        main(args)
    assert exit_info.value.code == 2
    assert "usage: python -m game.sim" in capsys.readouterr().err


@pytest.mark.slow
def test_the_command_runs_as_a_module():
    done = subprocess.run([sys.executable, "-m", "game.sim", "shot", "--speed", "30", "--aim",
                           "1", "1", "--seconds", "0.5", "--json"], cwd=ROOT,
                          capture_output=True, text=True, check=True)
    assert json.loads(done.stdout)["frames"] == 30


def test_presets_match_the_settings_and_reject_unknown_knobs():
    assert tuple(PRESETS) == SETTING_PRESETS
    assert get_preset("high", iterations=9).iterations == 9
    with pytest.raises(ValueError, match="unknown preset field"):
        get_preset("low", substep=3)
    with pytest.raises(ValueError, match="unknown physics preset"):
        get_preset("ultra")


def test_a_scenario_runs_at_any_preset_variant():
    from game.physics import Shot
    from game.sim.__main__ import run_shot

    coarse = run_shot(Shot(40.0, 2.5, 1.5), preset=get_preset("low"), seconds=1.0)
    fine = run_shot(Shot(40.0, 2.5, 1.5), preset=get_preset("medium", iterations=6, substeps=8),
                    seconds=1.0)
    assert coarse["finite"] and fine["finite"]
    assert fine["substeps_per_frame"] >= 8 > coarse["substeps_per_frame"]
    # the bound holds at either setting (issue 15: the rounds stop being what holds it)
    assert max(fine["max_strain_structural"], coarse["max_strain_structural"]) <= 1.105
