"""A shot's depth is ill-conditioned in where the ball arrives: the report measures that floor
(the shot again with its aim moved by a fraction of a millimetre) and judges the shot ladders
against it (game.bench.accuracy.sensitivity, settles_within)."""

import math

import numpy as np
import pytest

from game.bench import accuracy as A
from game.bench import scenarios as S


def _rows(gaps, key="ball_depth_error_m"):
    return [{"step": {key: g}} for g in gaps] + [{"step": {key: 0.0}}]


def _floor_row(values, substeps=256, offset=1e-4):
    return {"substeps": substeps, "solver": "springs", "aim_offset_m": offset,
            "samples": len(values), "ball_depth_values_m": list(values),
            "ball_depth_floor_m": max(values) - min(values),
            "ball_depth_std_m": float(np.std(values, ddof=1)),
            "ball_depth_mean_m": float(np.mean(values))}


def test_every_moved_aim_is_moved_by_the_offset_and_no_direction_is_favoured():
    for samples in (1, 2, 3, 5):
        shifts = A.aim_shifts(1e-4, samples)
        assert len(shifts) == samples
        for dx, dy in shifts:
            assert math.hypot(dx, dy) == pytest.approx(1e-4, rel=1e-12)
        if samples > 1:  # evenly round the circle: they sum to nothing
            assert np.abs(np.sum(shifts, axis=0)).max() < 1e-18
    assert A.aim_shifts(1e-4, 1) == [(1e-4, 0.0)]
    assert len({(round(dx, 12), round(dy, 12)) for dx, dy in A.aim_shifts(1e-4, 3)}) == 3


def test_a_moved_aim_moves_where_the_ball_crosses_the_line_by_that_much():
    # the full report's own offset and directions, on the everyday shot up to just past the
    # line (0.37 s of flight): the crossing moves with the aim, the flight does not amplify it
    base = S.run("back_net_30", A.BASE, 0.45)
    shot = S.SCENARIOS["back_net_30"].shot
    assert base.crossing is not None
    # the aim is where a spinless ball in still air crosses z = 0 (within one substep's travel)
    assert math.hypot(base.crossing[0] - shot.aim_x, base.crossing[1] - shot.aim_y) < 0.05
    for shift in A.aim_shifts(A.FULL.aim_offset, A.FULL.aim_samples):
        moved = S.run("back_net_30", A.BASE, 0.45, aim_shift=shift)
        got = np.subtract(moved.crossing, base.crossing)
        assert np.abs(got - shift).max() < 0.05 * A.FULL.aim_offset, (shift, got)


def test_the_floor_is_the_spread_of_the_rungs_own_run_and_the_moved_ones(monkeypatch):
    asked = []

    def fake_run(name, preset, seconds=None, aim_shift=(0.0, 0.0)):
        asked.append(aim_shift)
        out = S.Run(name, 1.0, 60, float(preset.substeps))
        out.ball_depth = 2.0 + 100.0 * aim_shift[0]  # 0.1 mm along x: 1 cm deeper
        out.net_bulge = 0.5 + 10.0 * aim_shift[1]
        return out

    monkeypatch.setattr(S, "run", fake_run)
    sweep = A.Sweep(substeps=(4,), iterations=(1,), spacings=(0.12,), ladder=(8, 16),
                    reference_iterations=2, mesh_ladder=(0.12,), mesh_reference_substeps=8,
                    xpbd_ladder=(8,), aim_offset=1e-4, aim_samples=4)
    base = S.Run("back_net_30", 1.0, 60, 16.0)
    base.ball_depth, base.net_bulge = 2.0, 0.5
    row = A.sensitivity("back_net_30", A.reference_preset(sweep, 16), 1.0, base, sweep)
    assert asked == A.aim_shifts(1e-4, 4)
    assert row["samples"] == 5 and row["substeps"] == 16
    depths = [2.0, 2.01, 2.0, 1.99, 2.0]
    assert row["ball_depth_values_m"] == pytest.approx(depths)
    assert row["ball_depth_floor_m"] == pytest.approx(0.02)
    assert row["ball_depth_mean_m"] == pytest.approx(2.0)
    assert row["net_bulge_floor_m"] == pytest.approx(0.002)
    # only the top rungs are measured, and only for a shot
    runs = {8: base, 16: base}
    assert [r["substeps"] for r in A.ladder_sensitivity("back_net_30", runs, (8, 16),
                                                        "springs", sweep, 1.0)] == [16]
    assert A.ladder_sensitivity("net_wind", runs, (8, 16), "springs", sweep, 1.0) == []


def test_a_shot_ladder_settles_within_its_floor_and_not_when_a_last_gap_exceeds_it():
    key = "ball_depth_error_m"
    corner = _rows([0.247, 0.183, 0.00554, 0.0281])  # the springs' corner shot, last report
    assert not A.settles(corner, key, A.settle_tolerance("top_corner_40"))  # the old rule
    assert A.settles_within(corner, key, 0.03)
    assert not A.settles_within(corner, key, 0.02)  # the last gap over the floor
    assert not A.settles_within(_rows([0.1, 0.05, 0.01]), key, 0.02)  # the one before over it
    assert A.settles_within(_rows([0.1, 0.02, 0.02]), key, 0.02)  # at the floor counts
    assert not A.settles_within(_rows([0.001]), key, 0.02)  # one gap is not two
    assert not A.settles_within(corner, key, math.nan)  # no floor measured: no
    xpbd = _rows([0.0143, 0.0155, 0.0149])
    floor = _floor_row([1.977, 1.960, 1.985, 1.970])  # spread 0.025
    verdict = A.shot_verdict(xpbd, key, "L", [floor])
    assert "**yes**" in verdict and "0.025 m" in verdict and "4 runs at 256 substeps" in verdict
    verdict = A.shot_verdict(xpbd, key, "L", [_floor_row([1.977, 1.970])])
    assert "**no**" in verdict and "0.0155, 0.0149 m" in verdict
    verdict = A.shot_verdict(_rows([0.001]), key, "L", [floor])  # within, but only one gap
    assert "**no**" in verdict and "one gap" in verdict


def test_the_plotted_uncertainty_of_a_shot_is_the_larger_of_its_last_gap_and_its_floor():
    sc = dict(error_key="ball_depth_error_m", ladder=_rows([0.02, 0.009]),
              sensitivity={"springs": [_floor_row([1.99, 2.03, 2.01])]})
    got = A.uncertainty(sc)
    assert got["reference_last_gap"] == 0.009
    assert got["reference_floor"] == pytest.approx(0.04)
    assert got["reference_uncertainty"] == pytest.approx(0.04)
    sc["sensitivity"] = {"springs": [_floor_row([1.99, 1.992])]}  # the gap is the larger
    assert A.uncertainty(sc)["reference_uncertainty"] == 0.009
    sc = dict(error_key="cloth_rms_m", ladder=_rows([2e-4, 4e-5], "cloth_rms_m"),
              sensitivity={"springs": []})  # not a shot: the last gap
    assert A.uncertainty(sc)["reference_uncertainty"] == 4e-5
    assert math.isnan(A.uncertainty(sc)["reference_floor"])


def test_the_solvers_agree_within_the_floor_when_their_gap_is_under_the_larger_floor():
    def rung(n, depth, bulge):
        return {"substeps": n, "ball_depth_m": depth, "net_bulge_m": bulge,
                "step": {"ball_depth_error_m": 0.01, "net_bulge_error_m": 0.02}}

    def floors(depths, bulges):
        row = _floor_row(depths)
        row.update(net_bulge_floor_m=max(bulges) - min(bulges))
        return [row]

    sc = dict(ladder=[rung(128, 1.99, 0.52), rung(256, 1.988, 0.521)],
              xpbd_ladder=[rung(64, 1.99, 0.53), rung(128, 1.977, 0.51)],
              mesh_error={"ball_depth_error_m": 0.0194, "net_bulge_error_m": 0.0888},
              sensitivity={"springs": floors([1.98, 1.995], [0.52, 0.525]),
                           "xpbd": floors([1.97, 1.98], [0.50, 0.51])})
    (row,) = A.solver_agreement({"scenarios": {"back_net_30": sc}})
    assert row["ball_depth_gap_m"] == pytest.approx(0.011)
    assert row["ball_depth_floor_m"] == pytest.approx(0.015)  # the springs' spread, the larger
    assert row["ball_depth_within_floor"] is True
    assert row["net_bulge_gap_m"] == pytest.approx(0.011)
    assert row["net_bulge_floor_m"] == pytest.approx(0.01)
    assert row["net_bulge_within_floor"] is False
    sc["sensitivity"] = {"springs": [], "xpbd": []}  # not measured: not judged
    (row,) = A.solver_agreement({"scenarios": {"back_net_30": sc}})
    assert math.isnan(row["ball_depth_floor_m"]) and math.isnan(row["ball_depth_within_floor"])


def test_the_sensitivity_option_refuses_a_ladder_of_no_rungs(capsys):
    assert A.main(["--sensitivity", "--rungs", "0"]) == 2
    assert "--rungs 0" in capsys.readouterr().err
