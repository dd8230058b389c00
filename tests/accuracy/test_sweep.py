"""The work-precision sweep's machinery on tiny settings: errors fall, the reference is finest."""

import math
from dataclasses import replace

import numpy as np
import pytest

from game.bench import accuracy as A
from game.bench import scenarios as S
from game.physics.presets import PRESETS, PhysicsPreset

TINY = PhysicsPreset(name="tiny", flag_cells=(6, 4))
TINY_SWEEP = A.Sweep(substeps=(2, 10), iterations=(1,), spacings=(0.12,), ladder=(10, 20),
                     reference_iterations=1, mesh_ladder=(0.12,), mesh_reference_substeps=10,
                     xpbd_ladder=(10,), repeats=2, quick=True, scenarios=("spring",))


def _spring_results() -> dict:
    return A.run_sweep(TINY_SWEEP, include_presets=False)


def test_spring_error_against_the_exact_solution_falls_as_substeps_rise():
    errors = [S.run("spring", TINY.with_changes(substeps=n), 0.5).spring_error_m
              for n in (2, 5, 20)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.1 * errors[0]  # first order: 10x the substeps, ~10x less error


@pytest.mark.slow
def test_springs_keep_energy_and_xpbd_loses_it_on_a_stiff_light_spring():
    springs = S.run("spring", TINY.with_changes(substeps=20), 0.5)
    xpbd = S.run("spring", TINY.with_changes(substeps=20, solver="xpbd"), 0.5)
    assert abs(springs.energy_drift) < 0.05
    assert xpbd.energy_drift < -0.5  # implicit-Euler-like damping of omega^2 dt per second


def test_flag_error_against_a_fine_reference_falls_as_substeps_rise():
    fine = TINY.with_changes(iterations=8, flag_iterations=8)
    reference = S.run("flag_gust", fine.with_changes(substeps=40), 0.5)
    errors = [S.compare(S.run("flag_gust", fine.with_changes(substeps=n, solver="xpbd"), 0.5),
                        reference)["cloth_rms_m"] for n in (2, 8, 32)]
    assert errors[0] > errors[1] > errors[2]


def test_the_reference_run_is_the_finest_setting():
    for sweep in (A.FULL, A.QUICK):
        assert A.is_finest(sweep)
        time_ref = A.reference_preset(sweep)
        mesh_ref = A.mesh_reference_preset(sweep)
        for solver in A.SOLVERS:
            for knob in A.KNOBS:
                for value in sweep.values(knob):
                    p = A.setting(knob, value, solver)
                    ref = mesh_ref if knob == "mesh" else time_ref
                    assert ref.solver == "springs"
                    assert ref.substeps >= p.substeps
                    assert ref.iterations >= p.iterations
                    assert ref.flag_iterations >= p.flag_iterations
                    assert ref.net_spacing <= p.net_spacing
                    assert ref.flag_cells[0] >= p.flag_cells[0]
                    if knob != "mesh":  # the same mesh: only the time stepping differs
                        assert ref.net_spacing == p.net_spacing
        # the time reference is the top of its ladder, the mesh reference the finest mesh
        assert time_ref.substeps == max(sweep.ladder)
        assert mesh_ref.net_spacing == min(sweep.mesh_ladder)
    coarse = replace(TINY_SWEEP, substeps=(5, 80))
    assert not A.is_finest(coarse)
    coarse_mesh = replace(TINY_SWEEP, spacings=(0.06, 0.12))
    assert not A.is_finest(coarse_mesh)
    unsorted = replace(TINY_SWEEP, ladder=(16, 8))
    assert not A.is_finest(unsorted)


def test_a_timed_setting_gives_its_median_and_the_repeats_range():
    run = S.run("spring", TINY.with_changes(substeps=5), 0.2)
    got = dict(run=run, ms=[3.0, 1.0, 2.0, 5.0, 4.0], deterministic=True)
    e = A.measured(got, run)
    assert (e["ms_per_frame"], e["ms_min"], e["ms_max"]) == (3.0, 1.0, 5.0)
    assert e["ms_repeats"] == [3.0, 1.0, 2.0, 5.0, 4.0] and e["deterministic"]
    again = A.timed("spring", TINY.with_changes(substeps=5), 0.2, 3)
    assert len(again["ms"]) == 3 and again["deterministic"]
    assert again["run"].fingerprint == run.fingerprint


def test_the_digest_follows_every_physics_source(tmp_path):
    for rel in ("game/physics/kernels.py", "game/physics/world.py",
                "game/bench/scenarios.py", "game/bench/accuracy.py", "game/bench/render.py"):
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"# {rel}\n")
    before = A.source_digest(tmp_path)
    assert [p.name for p in A.source_files(tmp_path)] == ["scenarios.py", "kernels.py",
                                                          "world.py"]
    for rel in ("game/bench/render.py", "game/bench/accuracy.py"):  # drawing, not physics
        (tmp_path / rel).write_text("# changed\n")
    assert A.source_digest(tmp_path) == before
    (tmp_path / "game/physics/kernels.py").write_text("# changed\n")
    changed = A.source_digest(tmp_path)
    assert changed != before
    (tmp_path / "game/physics/new.py").write_text("")  # a new physics file counts too
    assert A.source_digest(tmp_path) != changed
    text = A.markdown(_spring_results(), TINY_SWEEP, 1.0, "", digest=changed)
    assert A.recorded_digest(text) == changed
    assert A.recorded_digest("no digest here") is None


def test_the_mesh_knob_keeps_the_material_and_changes_only_the_cells():
    coarse = S.mesh_preset(TINY, 0.24)
    fine = S.mesh_preset(TINY, 0.06)
    for p in (coarse, fine):
        # mass per area and membrane stiffness EA / h are the base's
        assert math.isclose(p.net_node_mass * p.net_spacing / 0.12 / p.net_spacing**2,
                            TINY.net_node_mass / 0.12**2)
        assert math.isclose(p.net_ea_structural / p.net_spacing,
                            TINY.net_ea_structural / TINY.net_spacing)
    assert fine.flag_cells == (12, 8) and coarse.flag_cells == (3, 2)


def test_a_pareto_front_keeps_only_settings_nothing_beats():
    def point(ms, err, tunnelled=False):
        return dict(ms_per_frame=ms, e=err, finite=True, tunnelled=tunnelled)
    points = [point(1, 10), point(2, 5), point(3, 6), point(4, 1), point(0.5, 0.1, True)]
    front = A.pareto(points, "e")
    assert [(p["ms_per_frame"], p["e"]) for p in front] == [(1, 10), (2, 5), (4, 1)]


def test_the_match_front_leaves_out_the_mesh_line_and_tunnelling_settings():
    def point(knob, value, ms, err, tunnelled=False):
        return dict(solver="xpbd", knob=knob, value=value, ms_per_frame=ms,
                    ball_depth_error_m=err, finite=True, tunnelled=tunnelled)
    back = [point("mesh", 0.18, 1.0, 0.03), point("mesh", 0.09, 4.0, 0.2),
            point("iterations", 1, 2.0, 0.4), point("substeps", 8, 3.0, 0.25),
            point("substeps", 40, 9.0, 0.1)]
    corner = [dict(p, tunnelled=p["value"] == 40) for p in back]
    results = {"scenarios": {A.PARETO_SCENARIO: {"points": back},
                             "top_corner_40": {"points": corner}}}
    front = [(p["knob"], p["value"]) for p in A.match_front(results)]
    # the mesh line is against another reference (and 0.18 m is coarser than regulation);
    # 40 substeps let the corner shot through
    assert front == [("iterations", 1), ("substeps", 8)]


def test_a_spring_only_sweep_gives_a_table_and_falling_errors():
    results = _spring_results()
    pts = [p for p in results["scenarios"]["spring"]["points"]
           if p["solver"] == "springs" and p["knob"] == "substeps"]
    assert pts[0]["spring_error_m"] > pts[1]["spring_error_m"]
    assert all(len(p["ms_repeats"]) == 2 and p["ms_min"] <= p["ms_per_frame"] <= p["ms_max"]
               for p in pts)
    text = A.markdown(results, TINY_SWEEP, 1.0, "")
    assert "## spring: a mass on a spring" in text
    assert "| springs | substeps = 10 |" in text
    for name in PRESETS:
        assert f"| {name} |" in text


def test_every_preset_says_why_and_config_yaml_shows_it():
    from game import settings

    lines = settings.render_config_yaml().splitlines()
    comment = " ".join(line.lstrip("# ") for line in lines[:lines.index("physics:")]
                       if line.startswith("#   "))
    for name, preset in PRESETS.items():
        assert len(preset.why) > 20, name
        assert f"{name}: {preset.why}" in comment
    assert np.all([n in settings.PRESETS for n in PRESETS])


def test_without_matplotlib_the_table_is_written_and_the_plot_skipped(tmp_path, monkeypatch):
    import sys

    results = _spring_results()
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib now fails
    text, note = A.write_outputs(results, TINY_SWEEP, 1.0, tmp_path)
    assert "plot skipped" in note and "matplotlib" in note
    assert not (tmp_path / "accuracy.png").exists()
    assert not (tmp_path / "accuracy_reference.png").exists()
    assert (tmp_path / "ACCURACY.md").read_text() == text
    assert note in text


@pytest.mark.slow
def test_a_ball_in_a_fold_of_the_back_net_is_inside_and_one_through_a_coarse_net_is_not():
    # the springs at 40 substeps carry the back-net shot behind the back net's rest plane
    # (z -1.64 after 1 s, measured), the net wrapped round it
    held = S.run("back_net_30", A.setting("substeps", 40, "springs"), 1.0)
    assert held.ball_position[2] < -A.BASE.net_depth  # deeper than the rest shape's back
    assert not held.tunnelled
    # ...and through a 0.24 m mesh it flies on out of the back (z -13.1 after 1 s, measured)
    through = S.run("back_net_30", A.setting("mesh", 0.24, "springs"), 1.0)
    assert through.ball_position[2] < -A.BASE.net_depth - 3.0 and through.tunnelled


@pytest.mark.slow
def test_a_shot_sweep_climbs_its_ladders_reports_settings_as_run_and_compares_the_solvers():
    sweep = A.Sweep(substeps=(2, 4), iterations=(1,), spacings=(0.12,), ladder=(6, 12),
                    reference_iterations=2, mesh_ladder=(0.12,), mesh_reference_substeps=6,
                    xpbd_ladder=(6, 12), repeats=2, quick=True, scenarios=("back_net_30",),
                    aim_samples=2)
    results = A.run_sweep(sweep, include_presets=False)
    sc = results["scenarios"]["back_net_30"]
    assert [r["substeps"] for r in sc["ladder"]] == [6, 12]
    assert sc["ladder"][-1]["error"]["ball_depth_error_m"] == 0.0  # the top rung is the reference
    gap = sc["ladder"][0]["step"]["ball_depth_error_m"]
    assert sc["reference_last_gap"] == gap > 0.0
    # each shot ladder's top rung, run as given and with the aim moved twice
    for solver in A.SOLVERS:
        (floor,) = sc["sensitivity"][solver]
        assert floor["substeps"] == 12 and floor["samples"] == 3
        top = sc["ladder" if solver == "springs" else "xpbd_ladder"][-1]
        assert floor["ball_depth_values_m"][0] == top["ball_depth_m"]
        assert floor["ball_depth_floor_m"] == (max(floor["ball_depth_values_m"])
                                               - min(floor["ball_depth_values_m"]))
    assert sc["reference_floor"] == sc["sensitivity"]["springs"][0]["ball_depth_floor_m"]
    assert sc["reference_uncertainty"] == max(gap, sc["reference_floor"])
    springs = {p["value"]: p for p in sc["points"]
               if p["solver"] == "springs" and p["knob"] == "substeps"}
    # 2 and 4 substeps ask for different things and run the same: the report says what ran
    assert springs[2]["substeps_mean"] == springs[4]["substeps_mean"] > 4.0
    assert springs[2]["ball_depth_m"] == springs[4]["ball_depth_m"]
    assert all(p["deterministic"] and len(p["ms_repeats"]) == 2 for p in sc["points"])
    assert math.isfinite(springs[4]["bound_rounds"])
    assert math.isnan(next(p for p in sc["points"] if p["solver"] == "xpbd")["bound_rounds"])
    (row,) = results["agreement"]
    assert row["ball_depth_springs_m"] == sc["ladder"][-1]["ball_depth_m"]
    assert row["ball_depth_xpbd_m"] == sc["xpbd_ladder"][-1]["ball_depth_m"]
    assert row["ball_depth_gap_m"] == abs(row["ball_depth_springs_m"] - row["ball_depth_xpbd_m"])
    assert row["ball_depth_floor_m"] == max(sc["sensitivity"][s][0]["ball_depth_floor_m"]
                                            for s in A.SOLVERS)
    text = A.markdown(results, sweep, 1.0, "")
    assert "## Do XPBD and the springs converge to the same net?" in text
    assert "The impact's sensitivity, measured" in text
    assert text.count("against the impact's sensitivity: the floor is") == 2
    assert "| within the floor |" in text
    assert "| springs substeps |" in text and "| xpbd substeps |" in text
