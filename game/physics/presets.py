"""Physics presets: every accuracy and cost knob of the simulation, defined in one place.

A preset is a frozen dataclass; `get_preset(name, **overrides)` returns one with some knobs
changed, which is how tests, `python -m game.sim --preset` and work-precision sweeps run a
scenario at a given setting (solver, substeps, iterations, mesh spacing, stiffness...).
The names match `game.settings.PRESETS` (tests/physics/test_presets.py checks it).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Literal, get_args

# the cloth solvers: "springs", the seed's mass-spring + Provot; "xpbd", game.physics.xpbd
Solver = Literal["springs", "xpbd"]
SOLVERS: tuple[Solver, ...] = get_args(Solver)


@dataclass(frozen=True)
class PhysicsPreset:
    """All numbers the world is built from. Stiffness is given as EA (N): k = EA / rest length."""

    name: str
    solver: Solver = "springs"
    # substeps per 60 Hz frame: at least `substeps`, more when the spring stability bound or the
    # ball's speed near the goal asks for it, never more than `max_substeps` (then a warning).
    substeps: int = 4
    max_substeps: int = 200
    stability_safety: float = 0.95  # dt <= safety * sqrt(2 m / sum k)
    ball_travel: float = 0.5  # most ball travel per substep near the goal, in ball radii
    iterations: int = 2  # constraint + collision rounds per substep (seed: "until both hold")
    constraint_tolerance: float = 1e-3  # "holds": no spring over its limit by more than 0.1%
    # after the rounds, constraint-only rounds until it holds, at most this many per substep
    # (Provot's 10% bound held on every cloth: docs/PHYSICS.md)
    strain_rounds: int = 64
    strain_rounds_end: int = 512  # at a frame's last substep: the shape drawn and measured
    strain_tolerance: float = 4e-3  # those stop once no spring is over by more than 0.4%
    # Provot's critical deformation rate per family (None: unconstrained)
    tau_structural: float | None = 0.10
    tau_shear: float | None = 0.10
    tau_flexion: float | None = None
    provot_velocity: bool = True  # v += dx/dt for the correction (PHYSICS.md: needed on big grids)
    # net
    net: bool = True
    net_spacing: float = 0.12  # m; regulation nets are no coarser than 0.12 m
    net_node_mass: float = 0.002  # kg per node at 0.12 m (scaled with spacing)
    net_depth: float = 1.5  # m behind the goal line (box net: roof, back, sides)
    net_slack: float = 0.02  # rest lengths 2% longer than the frame distances: the net hangs
    net_ea_structural: float = 4.8  # N  (k = 40 N/m at 0.12 m)
    net_ea_shear: float = 1.0
    net_ea_flexion: float = 0.5
    # 1/s: C_dis = damping * node mass. The twine's own air drag, linearised at the speeds a
    # shot gives the net: a 3 mm cord (drag coefficient ~1.2, Re ~1e3; Hoerner, Fluid-Dynamic
    # Drag, ch. 3) of polyethylene (6.7 g/m) slows at 0.5 rho C_d d v / mu = 0.32 v per
    # second, 1.6-3.2 /s at 5-10 m/s (issue 15: at 1 /s the bulged net stayed a ramp the
    # ball slid down and rolled out over the line)
    net_damping: float = 3.0
    net_wind: float = 0.3  # C_vi per unit area (N s/m^3); twine: mostly holes
    # the seed's delta: the springs put masses at r + min(delta, 16 g dt^2) (the skin vanishes
    # with the step: kernels.net_ball_collide; XPBD at r: docs/PHYSICS.md, "XPBD and the taut
    # rule")
    net_contact_gap: float = 0.004
    # Coulomb coefficient of the ball on the twine in the momentum-exchanging contact (issue 15):
    # chosen, not measured (rubber/PU on polyethylene cord is usually quoted at 0.3-0.6)
    net_twine_friction: float = 0.5
    net_friction: float = 0.05  # share of the ball's sliding speed lost per taut-net contact
    net_push_slack: float = 0.001  # m the reaction may move the ball beyond undoing its motion
    # a mass the constraint holds inside the ball is taut to the frame (the reaction stops the
    # ball like a wall) once it is this share of a tether's length from its pin; before that
    # the held masses take the ball's impulse themselves (docs/PHYSICS.md, issue 15)
    net_taut: float = 0.99
    # ...and so once one is held deeper than this inside the ball (the masses cannot keep
    # ahead of it: a 45 m/s ball into the top corner left one 2.3 cm deep without this, 1.9 cm
    # with it; at 1 cm the 30 m/s shot into the middle bulged the net 0.486-0.536 m)
    net_hold_depth: float = 0.015
    # flags (polyester, 110-155 g/m^2)
    flags: int = 2
    flag_size: tuple[float, float] = (0.9, 0.6)  # m along, m down
    flag_cells: tuple[int, int] = (12, 8)
    flag_density: float = 0.13  # kg/m^2
    # 4x the seed's 0.5 / 0.15 / 0.05 N: at those the flag hung 11.8% stretched under its own
    # weight, so Provot's pass worked every substep just to hold it up (issue 15)
    flag_ea_structural: float = 2.0
    flag_ea_shear: float = 0.6
    flag_ea_flexion: float = 0.2
    flag_damping: float = 0.3
    flag_iterations: int = 4  # constraint rounds per flag substep (flags are small: cheap)
    flag_wind: float = 3.0
    # skin friction of each side, turbulent flat plate C_f = 0.074 Re_L^-1/5 (Prandtl;
    # Schlichting, Boundary-Layer Theory, ch. 21) at 10 m/s over the 0.9 m flag (Re 6e5)
    flag_skin_friction: float = 0.0052
    # ball
    drag_coefficient: float = 0.25
    lift_slope: float = 1.0  # C_L = min(lift_max, lift_slope * r |w| / |v|)
    lift_max: float = 0.3
    spin_decay_time: float = 4.0  # s
    ground_restitution: float = 0.65
    ground_friction: float = 0.5
    rolling_resistance: float = 0.6  # m/s^2 on grass
    post_restitution: float = 0.7
    keeper_restitution: float = 0.35
    keeper_friction: float = 0.3
    catch_speed: float = 12.0  # m/s relative to the hands: slower balls are held
    # s after the kick: decided whatever happens (the slowest kick from the mark that reaches
    # the line, 6.28 m/s, comes to rest over it 6.7 s after the kick; with settle_after it
    # stays within game.match.kick's 8 s FLIGHT_TIMEOUT)
    kick_timeout: float = 7.0
    settle_after: float = 1.0  # s after the outcome: the kick is settled
    # XPBD (solver "xpbd"): compliance alpha (m/N) of every cloth distance constraint;
    # None: 1/k from the material's EA, the same stiffness the springs have
    compliance: float | None = None
    why: str = ""  # one line: where this preset sits on the work-precision front (docs/ACCURACY.md)

    def with_changes(self, **changes: object) -> PhysicsPreset:
        """This preset with some knobs changed (unknown names are a clear error)."""
        known = {f.name for f in fields(self)}
        unknown = sorted(set(changes) - known)
        if unknown:
            raise ValueError(f"unknown preset field(s): {', '.join(unknown)}")
        return replace(self, **changes)


# Chosen from the work-precision front in docs/ACCURACY.md (`python -m game.bench accuracy`),
# issue 15, on the 30 m/s shot into the back net against the converged reference. The errors
# each preset makes there are written in one place only: the report's Presets table (columns
# "depth error" and "bulge error", beside each `why`), measured by the run that wrote it; the
# `why` texts say where a preset sits and why, not those numbers, so they cannot go stale when
# the report is regenerated. Costs are `python -m game.bench physics` figures, with the load
# they were measured at. `why` is shown in the report and in config.yaml's comment. All keep the
# regulation 0.12 m net (issue 3): with the springs, at 0.18 m and coarser a 40 m/s shot went
# through it. Below 4 x 1 nothing is cheaper: the net's stability bound runs 4.4 substeps a
# frame whatever is asked, and the net is about 80% of a frame. The front is not the whole
# pick: each preset must pass the game's play checks on the match's net (game.bench.play_checks;
# the report's table "The presets against the game's play checks"). With the contact's skin and
# the wall stop's Coulomb friction (docs/PHYSICS.md, "The net keeps the ball") every setting
# from 3 rounds up passes them, and 4 x 4 sits on the front where 4 x 8 no longer does (8
# rounds were the fewest that passed before, when 3, 4, 6 and 16 each failed one). Stopping
# the rounds at 0.25% over-stretch instead of 0.1% was cheaper still, but XPBD stops its passes
# by the same number and then bulged the net 0.475 m (under 0.5 m), so the default keeps 0.1%.
ERRORS_AT = "depth and bulge errors: docs/ACCURACY.md, Presets"
PRESETS: dict[str, PhysicsPreset] = {
    "low": PhysicsPreset(
        name="low", substeps=4, iterations=1, flag_cells=(6, 4), flag_iterations=2,
        why="4 substeps x 1 round, 6 x 4 flag cells: the cheapest (0.91 ms a frame in "
            "game.bench physics at load 1.0, with the net's grid path); it fails the game's "
            f"play checks: its middle shot bulges the net under 0.5 m ({ERRORS_AT})"),
    "medium": PhysicsPreset(
        name="medium", iterations=4, flag_cells=(6, 4), flag_iterations=2,
        why="4 substeps x 4 rounds, 6 x 4 flag cells (0.79-0.85 ms a frame in game.bench "
            "physics at load 1.6-2.0; 4 x 8 0.84-0.85 ms back to back): on the front (4 x 8 "
            "no longer is) and it passes every play check; the front's cheaper 4 x 1 and 4 x 2 "
            "bulge the net under 0.5 m and 8 x 2 runs twice the substeps every frame, calm or "
            f"not ({ERRORS_AT})"),
    "high": PhysicsPreset(
        name="high", substeps=40, iterations=2, flag_cells=(24, 16),
        why="substeps, not rounds (as Macklin et al. 2019 found): 40 x 2 and 24 x 16 flag "
            "cells, the closest of the three to the references on the corner shot, the net in "
            "wind, the flag and the spring; on the back-net shot the three are about alike "
            f"({ERRORS_AT}); about 5x medium's time (game.bench physics at load 1.0: 4.50 ms a "
            "frame with the net's grid path); it passes the play checks"),
}
DEFAULT_PRESET = "medium"


def get_preset(name: str | PhysicsPreset = DEFAULT_PRESET, **changes: object) -> PhysicsPreset:
    """A preset by name (or an existing one), with optional knob changes."""
    if isinstance(name, PhysicsPreset):
        preset = name
    else:
        if name not in PRESETS:
            raise ValueError(f"unknown physics preset {name!r}: one of {', '.join(PRESETS)}")
        preset = PRESETS[name]
    return preset.with_changes(**changes) if changes else preset
