"""The work-precision scenarios: each runs at one preset and measures cost and state.

A scenario is a short, fixed piece of play (a shot into the net, a net in steady wind, a flag in
a gust, a lone mass on a spring). `run(name, preset, seconds)` plays it and returns a `Run`: the
physics milliseconds per 60 Hz frame, the cloth's displacement from its rest shape sampled
every 0.1 s, the ball's final state, the largest strain and whether the ball went through the
net. `compare(run, reference)` turns two runs into errors in physical units. Meshes of different
spacing are compared node by node through each node's nearest neighbour in the reference's rest
shape (displacements are smooth, positions of different meshes are not comparable).
"""

from __future__ import annotations

import hashlib
import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from game.physics import kernels as K
from game.physics import xpbd
from game.physics.cloth import springs_cloth
from game.physics.constants import (
    BALL_RADIUS,
    FRAME_DT,
    GOAL_HALF_WIDTH,
    GOAL_HEIGHT,
    NET_FRONT_Z,
)
from game.physics.presets import PhysicsPreset
from game.physics.world import MatchWorld, Shot, relaxed_cloth, step_cloth, substeps_for

SAMPLE_EVERY = 6  # frames (0.1 s) between cloth samples


@dataclass(frozen=True)
class Scenario:
    """One piece of play to measure, `seconds` long (`quick_seconds` in a --quick sweep)."""

    name: str
    title: str
    seconds: float
    quick_seconds: float
    shot: Shot | None = None
    wind: tuple[float, float, float] = (0.0, 0.0, 0.0)
    gust: float = 0.0
    net: bool = True
    flags: int = 0
    error_key: str = "cloth_rms_m"  # the error drawn on the work-precision plot
    # s: the cloth's node-by-node path is compared up to here (its predictable horizon)
    predictable: float = math.inf


SCENARIOS: dict[str, Scenario] = {s.name: s for s in (
    # shots: the kick, 0.37 s of flight, then the impact; the path of a ball rolling about in
    # the net afterwards is chaotic (two runs at 80 and 160 substeps ended 1-2 m apart after
    # 2 s), so the plotted error is how deep the ball went, which converges
    Scenario("back_net_30", "30 m/s into the back of the net", 1.0, 0.7,
             shot=Shot(30.0, 1.8, 1.0), error_key="ball_depth_error_m"),
    Scenario("top_corner_40", "40 m/s into the top corner", 1.0, 0.7,
             shot=Shot(40.0, 3.2, 2.1), error_key="ball_depth_error_m"),
    Scenario("net_wind", "net at rest in a steady 10 m/s wind", 1.0, 0.6,
             wind=(0.0, 0.0, -10.0)),
    # a flag's flutter is chaotic: two time steps' flags part exponentially, and from about
    # 2 s their node-by-node gap is the flutter's own size at every time step (16-512
    # substeps, issue 15), while up to 1 s it falls at first order; so the path is compared
    # over its first second, where it is predictable (docs/ACCURACY.md, flag_gust)
    Scenario("flag_gust", "flag in a gusting 8 m/s wind", 2.0, 0.6, wind=(-8.0, 0.0, 0.0),
             gust=0.6, net=False, flags=1, predictable=1.0),
    Scenario("spring", "a mass on a spring (exact solution)", 1.0, 0.4, net=False,
             error_key="spring_error_m"),
)}


@dataclass
class Run:
    """What one scenario run measured (numbers in SI units)."""

    scenario: str
    ms_per_frame: float  # CPU time of this process (other work on the machine disturbs it less)
    frames: int
    substeps_mean: float  # ball + net (or the lone cloth) per frame, as the world chose them
    rest: np.ndarray | None = None  # (N, 3) the cloth's rest shape (for mesh matching)
    samples: list[np.ndarray] = field(default_factory=list)  # displacements every 0.1 s
    ball_position: np.ndarray | None = None
    # (x, y) where the ball's centre first crossed the goal plane z = 0 (as the world tracks
    # it: its first position past the plane), None before it does
    crossing: tuple[float, float] | None = None
    ball_speed: float = 0.0
    ball_depth: float = math.nan  # m: how far behind the goal line the ball went (-min z)
    net_bulge: float = math.nan  # m: largest net node displacement from rest over the run
    # extra constraint-only rounds per substep the springs took to hold Provot's bound
    # (kernels.hold_bound, as run; XPBD's passes keep no count: NaN)
    bound_rounds: float = math.nan
    fingerprint: str = ""  # digest of the final state: repeats must match it bit for bit
    max_strain: float = 1.0  # largest structural / shear L / l0 of any cloth over the run
    tunnelled: bool = False
    finite: bool = True
    spring_error_m: float = math.nan  # mass on a spring: largest |x - exact| over the run
    energy_drift: float = math.nan  # mass on a spring: (E_end - E_0) / E_0


def mesh_preset(preset: PhysicsPreset, spacing: float) -> PhysicsPreset:
    """The mesh knob: the same net and flags, cut into cells of h (flags 0.05 m at h = 0.12).

    The world's own scaling is a different net at each spacing (twine per node, so a finer
    mesh is heavier and stiffer per square metre). Here the material stays the same: node mass
    goes with h^2 and EA with h, so mass per area and membrane stiffness EA / h do not change
    and only the discretisation does.
    """
    ratio = spacing / preset.net_spacing
    cells = (max(2, round(preset.flag_cells[0] / ratio)),
             max(2, round(preset.flag_cells[1] / ratio)))
    flag_ratio = preset.flag_cells[0] / cells[0]
    return preset.with_changes(
        net_spacing=spacing, net_node_mass=preset.net_node_mass * ratio,
        net_ea_structural=preset.net_ea_structural * ratio,
        net_ea_shear=preset.net_ea_shear * ratio, net_ea_flexion=preset.net_ea_flexion * ratio,
        flag_cells=cells, flag_ea_structural=preset.flag_ea_structural * flag_ratio,
        flag_ea_shear=preset.flag_ea_shear * flag_ratio,
        flag_ea_flexion=preset.flag_ea_flexion * flag_ratio)


# the stepping every cloth's start shape is relaxed with, whatever the knobs measured
RELAX_SUBSTEPS = 32
RELAX_ITERATIONS = 16
_START: dict[tuple, list[np.ndarray]] = {}


def start_shapes(scenario: Scenario, preset: PhysicsPreset) -> list[np.ndarray]:
    """The shapes a scenario's cloths start from: at rest, and the same for every setting of
    the same cloth (mesh and material), whatever its solver, substeps and iterations.

    A scene relaxes its cloths before play (game.physics.scene_world.compose_world), but at its own
    stepping: a slack net has many resting shapes, and the one it settles into depends on the
    substeps (the 64- and 128-substep rungs' relaxed nets differed by up to 0.06 m, RMS 0.013 m,
    at the bottom corners where the net lies in folds near the ground; hung only, as the world
    leaves it, the corners still slid 0.08-0.17 m in the first second with no ball). Runs
    started from different shapes differ by that much at any time step, so no ladder could
    settle. Every setting of one mesh and material therefore starts from one shape: the
    world's hung-then-relaxed shape under springs at RELAX_SUBSTEPS x RELAX_ITERATIONS
    (cached, on disk too: game.physics.rest_cache)."""
    plain = PhysicsPreset(name="relax")  # the stepping's other knobs as the game's defaults
    relax = preset.with_changes(name="relax", solver="springs", substeps=RELAX_SUBSTEPS,
                                iterations=RELAX_ITERATIONS, flag_iterations=RELAX_ITERATIONS,
                                max_substeps=plain.max_substeps,
                                constraint_tolerance=plain.constraint_tolerance,
                                strain_tolerance=plain.strain_tolerance)
    key = (relax, scenario.net, scenario.flags)
    if key not in _START:
        world = MatchWorld(relax, net=scenario.net, flags=scenario.flags)
        for c in world.cloths:
            relaxed_cloth(c, relax, RELAX_ITERATIONS)
        _START[key] = [c.rest_positions.copy() for c in world.cloths]
    return _START[key]


def aimed(shot: Shot, aim_shift: tuple[float, float]) -> Shot:
    """The same kick aimed `aim_shift` (dx, dy in m) away on the goal plane."""
    return replace(shot, aim_x=shot.aim_x + aim_shift[0], aim_y=shot.aim_y + aim_shift[1])


def run(name: str, preset: PhysicsPreset, seconds: float | None = None,
        aim_shift: tuple[float, float] = (0.0, 0.0)) -> Run:
    """Play scenario `name` at `preset` for `seconds` (default: the scenario's length), its
    shot's aim moved by `aim_shift` (m on the goal plane: the impact's sensitivity, see
    game.bench.accuracy.sensitivity)."""
    scenario = SCENARIOS[name]
    seconds = scenario.seconds if seconds is None else seconds
    if name == "spring":
        return run_spring(preset, seconds)
    world = MatchWorld(preset, wind=scenario.wind, net=scenario.net, flags=scenario.flags)
    for c, shape in zip(world.cloths, start_shapes(scenario, preset), strict=True):
        c.positions[:] = shape
        c.settle_here()
    world.reset()
    world.set_wind(scenario.wind, scenario.gust)
    cloth = world.net if world.net is not None else world.flags[0]
    rest = cloth.rest_positions.copy()
    if scenario.shot is not None:
        world.kick(aimed(scenario.shot, aim_shift))
    frames = round(seconds / FRAME_DT)
    out = Run(name, 0.0, frames, 0.0, rest=rest)
    spent = 0.0
    substeps = 0
    rounds = 0.0
    strain = 1.0
    deepest = math.inf
    bulge = 0.0
    for frame in range(frames):
        started = time.process_time()
        world.step()
        spent += time.process_time() - started
        substeps += world.last_substeps
        rounds += world.frame_stats["bound_rounds"]
        strain = max(strain, float(world.debug_stats()["max_strain"]))
        deepest = min(deepest, float(world.ball_position[2]))
        if world.net is not None:
            moved = world.net.positions - world.net.rest_positions
            bulge = max(bulge, float(np.sqrt((moved * moved).sum(axis=1)).max()))
        if (frame + 1) % SAMPLE_EVERY == 0:
            out.samples.append(cloth.positions - rest)
    if world.net is None:
        substeps = cloth.substeps
    out.ms_per_frame = spent * 1e3 / frames
    out.substeps_mean = substeps / frames
    if world.net is not None:
        out.net_bulge = bulge
        if preset.solver == "springs" and substeps:
            out.bound_rounds = rounds / substeps
    if scenario.shot is not None:
        out.ball_position = world.ball_position
        out.crossing = world.crossing
        out.ball_speed = float(np.linalg.norm(world.ball_velocity))
        out.ball_depth = -deepest
    out.fingerprint = hashlib.sha256(b"".join(
        np.ascontiguousarray(a).tobytes() for a in [world.ball_position]
        + [c.positions for c in world.cloths])).hexdigest()
    out.max_strain = strain
    out.finite = bool(world.finite and world.nonfinite_frames == 0)
    out.tunnelled = bool(scenario.shot is not None and went_through(world))
    return out


def went_through(world: MatchWorld) -> bool:
    """The ball crossed the line inside the mouth and its centre ended outside the net.

    Outside means outside the box of the rest shape and beyond the nearest net node along
    that node's outward normal in the rest shape (the normal pointing away from the middle of
    the goal), with no net further out along that line: a ball the net holds in a deep bulge
    or a fold is still inside; one that slipped between nodes is not.
    """
    if not world.finite:
        return True
    if world.crossing is None or world.net is None:
        return False
    x, y = world.crossing
    if abs(x) >= GOAL_HALF_WIDTH or y >= GOAL_HEIGHT:
        return False
    net = world.net
    rest = net.rest_positions
    tri = net.triangles
    # triangle normals turned away from the middle of the goal (patches are wound either way),
    # summed onto their corners
    faces = np.cross(rest[tri[:, 1]] - rest[tri[:, 0]], rest[tri[:, 2]] - rest[tri[:, 0]])
    middle = np.array([0.0, 0.5 * GOAL_HEIGHT, NET_FRONT_Z - 0.5 * world.preset.net_depth])
    centres = rest[tri].mean(axis=1)
    faces[((centres - middle) * faces).sum(axis=1) < 0.0] *= -1.0
    normals = np.zeros_like(rest)
    for corner in range(3):
        np.add.at(normals, tri[:, corner], faces)
    p = world.ball_position
    # a centre inside the box of the rest shape has not gone through: the net's nodes swing
    # past a ball falling inside the goal (the nearest one's normal then says "beyond")
    if bool(((p > rest.min(axis=0)) & (p < rest.max(axis=0))).all()):
        return False
    nearest = int(np.argmin(((net.positions - p) ** 2).sum(axis=1)))
    n = normals[nearest] / max(float(np.linalg.norm(normals[nearest])), 1e-12)
    if float((p - net.positions[nearest]) @ n) <= 0.0:
        return False
    # beyond that node, but a fold of net may still lie further out, wrapped behind the ball
    # (a ball resting on the ground in the back net's crease, where the normals turn down):
    # it is inside while some net node is further out along n within a radius of its line
    rel = net.positions - p
    out = rel @ n
    side = np.linalg.norm(rel - out[:, None] * n[None, :], axis=1)
    return not bool(np.any((out > 0.0) & (side < BALL_RADIUS)))


# --- a mass on a spring ----------------------------------------------------------------------

SPRING_K = 40.0  # N/m: the net's structural spring at 0.12 m
SPRING_MASS = 0.0025  # kg: one net node
SPRING_REST = 0.12  # m
SPRING_STRETCH = 0.03  # m: the start, released from rest


def spring_exact(t: float) -> float:
    """Length of the undamped spring at time t: l0 + A cos(w t)."""
    omega = math.sqrt(SPRING_K / SPRING_MASS)
    return SPRING_REST + SPRING_STRETCH * math.cos(omega * t)


def spring_energy(cloth) -> float:
    v2 = float((cloth.velocities[1] ** 2).sum())
    stretch = float(np.linalg.norm(cloth.positions[1] - cloth.positions[0])) - SPRING_REST
    return 0.5 * SPRING_MASS * v2 + 0.5 * SPRING_K * stretch**2


def run_spring(preset: PhysicsPreset, seconds: float) -> Run:
    """One free mass on one spring to a pinned anchor, no gravity, no damping."""
    pos = np.array([[0.0, 0.0, 0.0], [SPRING_REST + SPRING_STRETCH, 0.0, 0.0]])
    cloth = springs_cloth("spring", pos, np.full(2, SPRING_MASS), np.array([True, False]),
                          np.array([[0, 1]]), np.array([SPRING_K]), np.array([SPRING_REST]))
    prm = np.zeros(K.N_PARAMS)
    prm[K.P_ITERATIONS] = preset.iterations
    stats = np.zeros(K.N_STATS)
    n_sub = substeps_for(cloth, preset, FRAME_DT)
    dt = FRAME_DT / n_sub
    arrays = xpbd.prepare(cloth, preset.compliance) if preset.solver == "xpbd" else None
    cloth.positions[:, 1] = 1.0  # above the ground pass
    e0 = spring_energy(cloth)
    frames = round(seconds / FRAME_DT)
    worst = 0.0
    spent = 0.0
    for frame in range(frames):
        started = time.process_time()
        step_cloth(cloth, arrays, prm, n_sub, dt, preset.iterations, stats)
        spent += time.process_time() - started
        length = float(np.linalg.norm(cloth.positions[1] - cloth.positions[0]))
        worst = max(worst, abs(length - spring_exact((frame + 1) * FRAME_DT)))
    finite = bool(np.isfinite(cloth.positions).all())
    out = Run("spring", spent * 1e3 / frames, frames, float(n_sub))
    out.finite = finite
    out.spring_error_m = worst if finite else math.inf
    out.energy_drift = (spring_energy(cloth) - e0) / e0 if finite else math.inf
    return out


# --- errors against a reference ---------------------------------------------------------------

def nearest_rest(rest: np.ndarray, reference_rest: np.ndarray) -> np.ndarray:
    """For each node of `rest`, the index of the nearest node of `reference_rest` (chunked)."""
    out = np.empty(len(rest), dtype=np.int64)
    ref_sq = (reference_rest**2).sum(axis=1)
    for start in range(0, len(rest), 512):
        block = rest[start:start + 512]
        d2 = ref_sq[None, :] - 2.0 * block @ reference_rest.T
        out[start:start + 512] = np.argmin(d2, axis=1)
    return out


def compare(run: Run, reference: Run, tau: float = 0.10) -> dict[str, float | bool]:
    """Errors of `run` against `reference` in physical units (NaN where they do not apply).

    The cloth's RMS is over the samples up to the scenario's predictable horizon."""
    errors: dict[str, float | bool] = {
        "ms_per_frame": run.ms_per_frame,
        "substeps_mean": run.substeps_mean,
        "finite": run.finite,
        "excess_strain": max(0.0, run.max_strain - (1.0 + tau)),
        "tunnelled": run.tunnelled,
        "cloth_rms_m": math.nan,
        "ball_position_error_m": math.nan,
        "ball_speed_error_m_s": math.nan,
        "ball_depth_error_m": math.nan,
        "net_bulge_error_m": math.nan,
        "ball_depth_m": run.ball_depth,  # the values themselves, for the convergence plots
        "net_bulge_m": run.net_bulge,
        "bound_rounds": run.bound_rounds,
        "spring_error_m": run.spring_error_m,
        "energy_drift": run.energy_drift,
    }
    if run.samples and reference.samples and run.finite:
        match = nearest_rest(run.rest, reference.rest)
        count = min(len(run.samples), len(reference.samples))
        horizon = SCENARIOS[run.scenario].predictable
        if math.isfinite(horizon):
            count = min(count, max(1, round(horizon / (SAMPLE_EVERY * FRAME_DT))))
        sq = [((run.samples[k] - reference.samples[k][match]) ** 2).sum(axis=1).mean()
              for k in range(count)]
        errors["cloth_rms_m"] = float(math.sqrt(sum(sq) / count))
    elif run.samples and not run.finite:
        errors["cloth_rms_m"] = math.inf
    if run.ball_position is not None and reference.ball_position is not None:
        errors["ball_position_error_m"] = float(np.linalg.norm(run.ball_position
                                                               - reference.ball_position))
        errors["ball_speed_error_m_s"] = abs(run.ball_speed - reference.ball_speed)
        errors["ball_depth_error_m"] = abs(run.ball_depth - reference.ball_depth)
    if math.isfinite(run.net_bulge) and math.isfinite(reference.net_bulge):
        errors["net_bulge_error_m"] = abs(run.net_bulge - reference.net_bulge)
    return errors
