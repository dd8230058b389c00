"""The scenes benchmark's work figures (counts, not times: times are never asserted)."""

from __future__ import annotations

import json

from game.bench.scene_costs import report_lines, scene_costs


def test_the_benchmark_reports_every_scene_and_what_sleeping_saves():
    result = scene_costs(frames=20, batches=1)
    json.dumps(result)  # one JSON object
    scenes = result["scenes"]
    assert scenes["settings"]["node_substeps_per_frame"] == 0
    assert scenes["menu"]["node_substeps_per_frame"] > 0
    assert scenes["results"]["asleep"] == ["flag_left", "flag_right", "net"]
    rest = result["match_sleeping"]["rest"]
    assert rest["on"]["node_substeps_per_frame"] * 100 < rest["off"]["node_substeps_per_frame"]
    flight = result["match_sleeping"]["flight"]
    assert flight["on"]["outcome"] == flight["off"]["outcome"] == "goal"
    assert flight["on"]["node_substeps_per_frame"] < flight["off"]["node_substeps_per_frame"]
    text = "\n".join(report_lines(result))
    assert "menu" in text and "saves" in text
