"""The work-precision sweep's machinery on tiny settings: errors fall, the reference is finest."""

import math

import numpy as np
import pytest

from game.bench import accuracy as A
from game.bench import scenarios as S
from game.physics.presets import PRESETS, PhysicsPreset

TINY = PhysicsPreset(name="tiny", flag_cells=(6, 4))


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
    coarse = A.Sweep(substeps=(5, 80), iterations=(2,), spacings=(0.12,),
                     reference_substeps=40, reference_iterations=2, reference_spacing=0.12,
                     mesh_reference_substeps=80)
    assert not A.is_finest(coarse)
    coarse_mesh = A.Sweep(substeps=(5, 10), iterations=(2,), spacings=(0.09, 0.12),
                          reference_substeps=40, reference_iterations=2,
                          reference_spacing=0.12, mesh_reference_substeps=10)
    assert not A.is_finest(coarse_mesh)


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


def test_the_match_front_leaves_out_nets_coarser_than_regulation_and_tunnelling_settings():
    def point(knob, value, ms, err, tunnelled=False):
        return dict(solver="xpbd", knob=knob, value=value, ms_per_frame=ms,
                    ball_depth_error_m=err, finite=True, tunnelled=tunnelled)
    back = [point("mesh", 0.18, 1.0, 0.03), point("mesh", 0.09, 4.0, 0.2),
            point("iterations", 1, 2.0, 0.4), point("substeps", 40, 9.0, 0.1)]
    corner = [dict(p, tunnelled=p["knob"] == "substeps") for p in back]
    results = {"scenarios": {A.PARETO_SCENARIO: {"points": back},
                             "top_corner_40": {"points": corner}}}
    front = [(p["knob"], p["value"]) for p in A.match_front(results)]
    assert front == [("iterations", 1), ("mesh", 0.09)]


def test_a_spring_only_sweep_gives_a_table_and_falling_errors():
    sweep = A.Sweep(substeps=(2, 10), iterations=(1,), spacings=(0.12,),
                    reference_substeps=20, reference_iterations=1, reference_spacing=0.12,
                    mesh_reference_substeps=10, quick=True, scenarios=("spring",))
    results = A.run_sweep(sweep, include_presets=False)
    pts = [p for p in results["scenarios"]["spring"]["points"]
           if p["solver"] == "springs" and p["knob"] == "substeps"]
    assert pts[0]["spring_error_m"] > pts[1]["spring_error_m"]
    text = A.markdown(results, sweep, 1.0, "")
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

    sweep = A.Sweep(substeps=(2,), iterations=(1,), spacings=(0.12,), reference_substeps=10,
                    reference_iterations=1, reference_spacing=0.12, mesh_reference_substeps=2,
                    quick=True, scenarios=("spring",))
    results = A.run_sweep(sweep, include_presets=False)
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib now fails
    text, note = A.write_outputs(results, sweep, 1.0, tmp_path)
    assert "plot skipped" in note and "matplotlib" in note
    assert not (tmp_path / "accuracy.png").exists()
    assert (tmp_path / "ACCURACY.md").read_text() == text
    assert note in text


@pytest.mark.slow
def test_a_ball_in_a_fold_of_the_back_net_is_inside_and_one_through_a_coarse_net_is_not():
    # XPBD at 40 substeps rolls the corner shot down onto the ground behind the back net's
    # rest plane, the net wrapped behind it: the nearest node's normal there points down
    held = S.run("top_corner_40", A.setting("substeps", 40, "xpbd"), 1.0)
    assert held.ball_position[2] < -A.BASE.net_depth  # deeper than the rest shape's back
    assert not held.tunnelled
    through = S.run("top_corner_40", A.setting("mesh", 0.24, "springs"), 1.0)
    assert through.ball_position[2] < -A.BASE.net_depth - 3.0 and through.tunnelled
