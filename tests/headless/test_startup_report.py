"""`main.py --quit-at-title` (what `python -m game.bench startup` runs) and the bench's own
arithmetic: the report's keys, parts that add up to the total, the median of several runs."""

from __future__ import annotations

import pytest

from game.app import STARTUP_PARTS
from game.bench import startup as bench

from .conftest import run_headless


def test_quit_at_title_prints_the_startup_report_and_quits(tmp_path):
    report, result = run_headless("--quit-at-title", home=tmp_path)
    assert result.returncode == 0, result.stderr
    assert set(report) >= {"total_s", "cpu_s", "title_kernels_s"} | {
        f"{p}_s" for p in STARTUP_PARTS}
    assert all(report[f"{p}_s"] >= 0 for p in STARTUP_PARTS) and report["kernels_s"] > 0
    assert sum(report[f"{p}_s"] for p in STARTUP_PARTS) == pytest.approx(report["total_s"],
                                                                         abs=0.005)
    assert report["title_kernels_s"] == report["total_s"]  # headless: before the title
    assert "startup:" not in result.stderr  # headless logs it at DEBUG: stderr stays quiet


def test_quit_at_title_goes_with_no_run_of_its_own(tmp_path):
    _, result = run_headless("--quit-at-title", "--autoplay", home=tmp_path)
    assert result.returncode == 2 and "--quit-at-title goes with nothing but" in result.stderr


def test_the_bench_takes_each_numbers_median_and_says_which_targets_are_met(monkeypatch):
    runs = iter([{"total_s": t, "cpu_s": t / 2, "kernels_compiled": k, **{
        f"{p}_s": t / len(STARTUP_PARTS) for p in STARTUP_PARTS}, "title_kernels_s": t + 1,
        "kernels_ready_s": 4 * t, "slowest_compiles_s": {}}
        for t, k in ((9.0, 12), (1.0, 0), (3.0, 0), (2.0, 0))])
    monkeypatch.setattr(bench, "start_once", lambda *a: next(runs))
    monkeypatch.setattr(bench, "route", lambda: ("window", [], {}))
    result = bench.run(3, headless=False, kernels=False)
    assert result["cold"]["total_s"] == 9.0 and result["warm"]["total_s"] == 2.0
    assert result["warm"]["window_s"] == pytest.approx(2.0 / len(STARTUP_PARTS), abs=1e-3)
    assert result["targets"] == {"warm_total_s<=1.5": False, "cold_total_s<10": True,
                                 "cold_kernels_ready_s<10": False}  # 36 s: not finished
    text = bench.report(result)
    assert "NOT met: warm_total_s<=1.5" in text and "met: cold_total_s<10" in text
    assert "NOT met: cold_kernels_ready_s<10" in text and "36.00s" in text
    assert len(result["load_average"]) == 6
    result["kernel_compile_s"] = {"cloth_frame": 9.0, "vertex_normals": 3.0}
    result["kernel_own_compile_s"] = {"vertex_normals": 3.0, "cloth_frame": 2.5}
    result["kernel_signatures"] = {"cloth_frame": 1, "vertex_normals": 2}
    rows = [line.split() for line in bench.report(result).splitlines()
            if line.startswith("    ") and line.split()[0] in result["kernel_signatures"]]
    assert rows == [["vertex_normals", "3.00", "3.00", "2"], ["cloth_frame", "9.00", "2.50",
                                                               "1"]]  # by its own seconds


def test_the_bench_falls_back_on_headless_without_a_display_or_xvfb(monkeypatch):
    monkeypatch.setattr(bench.display_env, "has_display", lambda: False)
    monkeypatch.setattr(bench.shutil, "which", lambda name: None)
    assert bench.route()[0].startswith("headless")
    monkeypatch.setattr(bench.shutil, "which", lambda name: "/usr/bin/" + name)
    name, prefix, env = bench.route()
    assert name == "window (xvfb-run)" and prefix[0] == "xvfb-run" and env["SDL_VIDEODRIVER"] \
        == "x11"
