"""`python -m game.bench physics [--json] [--quick]`: what the physics costs on this machine.

Prints, per preset, milliseconds of physics per 60 Hz frame for the match (net, two flags, ball,
keeper) over a scripted set of kicks; the cloth substep of a 64x64 cloth with the three spring
families (normals, forces, integration and one Provot pass, one njit call) in this tree's
kernels (the grid path a flag takes: kernels.cloth_forces and constraint_pass over
Cloth.spring_grid) and, back to back from the same state, in the frozen kernels from before
issue 19 (game.bench.reference_cloth), and in well-vectorised numpy (slices); how far the
substep is from this machine's floor (its flops, square roots, divisions and bytes against an
in-L1 flop rate and sqrt, division and saxpy rates measured here; the streaming dot product's
flop rate is reported beside it); and the first-start compile time of the kernels (cold vs.
warm cache). Numbers are printed, never asserted. The machine is shared, so each figure is the
fastest of several tries of the same work (a frame from the same state, a short batch of
substeps); the plain one-run figures are printed beside them.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from game.bench.scene_costs import report_lines as scene_report_lines
from game.bench.scene_costs import scene_costs
from game.physics import PRESETS, MatchWorld, Shot, get_preset
from game.physics import kernels as K
from game.physics.cloth import ClothMaterial, grid_cloth
from game.physics.constants import GRAVITY
from game.physics.numpy_cloth import NumpyCloth

ROOT = Path(__file__).resolve().parents[2]
KICKS = (  # (shot, dive): a goal in the top corner, a save, the post, a miss, a hard low shot
    (Shot(35.0, 3.2, 2.1), "left"),
    (Shot(22.0, 2.0, 1.2), "right"),
    (Shot(28.0, 3.72, 1.0), "none"),
    (Shot(28.0, 5.0, 1.0), "none"),
    (Shot(45.0, -1.0, 0.4), "none"),
)
IDLE_FRAMES = 30  # before each kick: keeper walking, nets and flags moving in the wind


def best_and_median(samples: list[float]) -> tuple[float, float]:
    return min(samples), statistics.median(samples)


def match_cost(preset: str, repeats: int) -> dict:
    """ms of physics per frame over the scripted kicks (each run to settled).

    Every frame is timed `repeats` times from the same state (a copy of the world) and its
    fastest time kept: on a shared machine that is the frame's cost when it has a core to
    itself. The plain wall-clock and CPU times of one straight run are reported beside it.
    """
    world = MatchWorld(preset=preset, wind=(4.0, 0.0, 1.0), diagnostics=False)  # as a match
    world.set_wind((4.0, 0.0, 1.0), gust=0.3)
    wall, cpu, best, worst, frames, substeps = 0.0, 0.0, 0.0, 0.0, 0, 0
    for shot, dive in KICKS:
        world.reset()
        for step in range(IDLE_FRAMES + 600):
            if step == IDLE_FRAMES:
                world.kick(shot)
                world.keeper_dive(dive)
            if step < IDLE_FRAMES:
                world.keeper_move(0.5 if step < IDLE_FRAMES // 2 else -0.5)
            fastest = float("inf")
            for _ in range(repeats - 1):
                twin = copy.deepcopy(world)
                t0 = time.perf_counter()
                twin.step()
                fastest = min(fastest, time.perf_counter() - t0)
            t0, c0 = time.perf_counter(), time.process_time()
            world.step()
            dt_wall = time.perf_counter() - t0
            wall += dt_wall
            cpu += time.process_time() - c0
            best += min(fastest, dt_wall)
            worst = max(worst, min(fastest, dt_wall))
            frames += 1
            substeps += world.last_substeps
            if world.settled:
                break
    return {
        "ms_per_frame": 1000 * best / frames,
        "wall_ms_per_frame": 1000 * wall / frames,
        "cpu_ms_per_frame": 1000 * cpu / frames,
        "worst_frame_ms": 1000 * worst,
        "frames": frames,
        "substeps_per_frame": substeps / frames,
        "net_nodes": len(world.net.positions) if world.net is not None else 0,
        "net_springs": len(world.net.springs) if world.net is not None else 0,
        "flag_nodes": [len(f.positions) for f in world.flags],
    }


def bench_cloth(n: int = 64) -> tuple:
    """A 64x64 cloth with the three families, pinned along one edge, mid-swing."""
    material = ClothMaterial(ea=(32.0, 10.0, 5.0), tau=(0.1, 0.1, None), damping=0.2, wind=0.5)
    cloth = grid_cloth("bench", (0.0, 3.0, 0.0), (3.0, 0.0, 0.0), (0.0, -3.0, 0.5),
                       (n - 1, n - 1), 0.1, material)
    rng = np.random.default_rng(0)
    cloth.positions += rng.normal(0.0, 0.002, cloth.positions.shape) * (~cloth.pinned)[:, None]
    return cloth, NumpyCloth(cloth, (n, n))


def time_batches(fn, inner: int, batches: int) -> list[float]:
    """Seconds per call of fn, one sample per short batch of `inner` calls.

    The machine is shared: many short batches and their minimum see through the other
    processes' time slices far better than one long average does.
    """
    fn()
    out = []
    for _ in range(batches):
        t0 = time.perf_counter()
        for _ in range(inner):
            fn()
        out.append((time.perf_counter() - t0) / inner)
    return out


@njit(cache=True, fastmath=True)
def _dot(a, b):
    """Rate probe (not physics): fastmath lets LLVM vectorise the reduction."""
    s = 0.0
    for i in range(a.shape[0]):
        s += a[i] * b[i]
    return s


@njit(cache=True)
def _poly(x, y):
    """Rate probe: 16 multiplies and adds per element of an array that stays in L1, in short
    independent chains (no fastmath, as the kernels compile): what the adders and
    multipliers do when no load waits on memory (the dot product above streams two arrays,
    which measures the memory as much as the arithmetic)."""
    for i in range(x.shape[0]):
        v = x[i]
        p1 = v * 0.5 + 0.25
        p2 = v * 0.125 + 0.0625
        p3 = v * 0.03125 + 0.015625
        p4 = v * 0.0078125 + 0.00390625
        q1 = p1 * p2 + p3 * p4
        q2 = p3 * p1 + p2 * p4
        y[i] = q1 * q2 + v


@njit(cache=True)
def _saxpy(alpha, x, y):
    for i in range(x.shape[0]):
        y[i] += alpha * x[i]


@njit(cache=True, error_model="numpy")
def _sqrt_all(x, y):
    """Rate probe: square roots one after another, vectorised as the kernels' are."""
    for i in range(x.shape[0]):
        y[i] = math.sqrt(x[i])


@njit(cache=True, error_model="numpy")
def _div_all(x, y):
    """Rate probe: divisions, vectorised as the kernels' are."""
    for i in range(x.shape[0]):
        y[i] = 1.0 / x[i]


def machine_rates(working_set_bytes: int, batches: int) -> dict:
    """Flop rate (dot product), bandwidth (saxpy), and square root and division throughput
    (vectorised loops of nothing else) on arrays the size of the cloth's data."""
    n = max(1024, working_set_bytes // 16)  # two float64 arrays
    a = np.random.default_rng(1).random(n) + 0.5
    b = np.random.default_rng(2).random(n)
    dot_s, _ = best_and_median(time_batches(lambda: _dot(a, b), 5, 60 * batches))
    saxpy_s, _ = best_and_median(time_batches(lambda: _saxpy(1.0001, a, b), 5, 60 * batches))
    m = 4096  # one value per cloth mass: stays in L1, so the divider is all that is timed
    x, y = a[:m].copy(), np.zeros(m)
    sqrt_s, _ = best_and_median(time_batches(lambda: _sqrt_all(x, y), 5, 60 * batches))
    div_s, _ = best_and_median(time_batches(lambda: _div_all(x, y), 5, 60 * batches))
    poly_s, _ = best_and_median(time_batches(lambda: _poly(x, y), 5, 60 * batches))
    return {"flops_per_s": 2 * n / dot_s, "bytes_per_s": 24 * n / saxpy_s, "elements": n,
            "sqrt_per_s": m / sqrt_s, "div_per_s": m / div_s, "l1_flops_per_s": 16 * m / poly_s}


def substep_kernels(reference: bool):
    """(normals, forces + integration, constraint pass) of this tree, or the frozen ones from
    before issue 19 (game.bench.reference_cloth) with reference=True."""
    if reference:
        from game.bench import reference_cloth as R

        return R.old_vertex_normals, R.old_forces_integrate_grid, R.old_constraint_pass
    return K.vertex_normals, K.cloth_forces, K.constraint_pass


def substep_call(normals_k, forces_k, provot_k):
    """One njit function running a whole substep (normals, forces + integration, one Provot
    pass), as the game's frame kernels run them: a single call from Python, so the figure is
    the kernels' and not three trips through numba's argument unboxing (about 1.5 us each
    here, with twenty arrays). Compiled at first use (it closes over the kernels given)."""

    @njit
    def substep(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, max_len,
                n_constrained, tri, tri_runs, nv, grid, c_wind, c_skin, c_damp, wx, wy, wz,
                gravity, dt, work, normals):
        normals_k(pos, tri, tri_runs, normals, work)
        forces_k(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, nv, grid,
                 c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals)
        return provot_k(pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                        n_constrained, nv, grid, 1.0 / dt, True)

    return substep


WARM_SUBSTEPS = 200  # full substeps before timing: the cloth swings, some springs over limit


def cloth_costs(batches: int) -> dict:
    """The 64x64 bench cloth's substep (normals + forces + symplectic Euler + one Provot pass),
    this tree's kernels and the frozen ones from before issue 19 back to back on the same state.

    The cloth first takes WARM_SUBSTEPS full substeps; that state is the snapshot every timed
    batch starts from (restored outside the timing), so both sets of kernels do the same work
    with the same springs over their limit. Each part is also timed alone from the snapshot.
    """
    cloth, ref = bench_cloth()
    wind = np.array([3.0, 0.0, 1.0])
    dt = 0.5 * cloth.stable_dt()
    nv, grid = cloth.spring_grid  # the bench cloth is one grid patch: its springs gathered

    def calls(reference: bool):
        normals_k, forces_k, provot_k = substep_kernels(reference)

        def normals() -> None:
            normals_k(cloth.positions, cloth.triangles, cloth.triangle_runs, cloth.normals,
                      cloth.force)

        def forces() -> None:
            forces_k(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
                     cloth.springs, cloth.spring_runs, cloth.stiffness, cloth.rest_length,
                     nv, grid, cloth.wind_coefficient, cloth.skin_coefficient, cloth.damping,
                     wind[0], wind[1], wind[2], GRAVITY, dt, cloth.force, cloth.normals)

        def constraint() -> None:
            provot_k(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.springs,
                     cloth.spring_runs, cloth.rest_length, cloth.max_length,
                     cloth.n_constrained, nv, grid, 1.0 / dt, True)

        one_call = substep_call(normals_k, forces_k, provot_k)

        def substep() -> None:
            one_call(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
                     cloth.springs, cloth.spring_runs, cloth.stiffness, cloth.rest_length,
                     cloth.max_length, cloth.n_constrained, cloth.triangles,
                     cloth.triangle_runs, nv, grid, cloth.wind_coefficient, cloth.skin_coefficient,
                     cloth.damping, wind[0], wind[1], wind[2], GRAVITY, dt, cloth.force,
                     cloth.normals)

        def three_calls() -> None:
            normals()
            forces()
            constraint()

        return {"substep": substep, "three_calls": three_calls, "normals": normals,
                "forces": forces, "constraint": constraint}

    new, old = calls(False), calls(True)
    for _ in range(WARM_SUBSTEPS):
        new["substep"]()
    snapshot = (cloth.positions.copy(), cloth.velocities.copy(), cloth.normals.copy())
    new["normals"]()
    new["forces"]()  # the springs the constraint pass finds over their limit
    d = np.linalg.norm(cloth.positions[cloth.springs[:cloth.n_constrained, 0]]
                       - cloth.positions[cloth.springs[:cloth.n_constrained, 1]], axis=1)
    over = int((d > cloth.max_length[:cloth.n_constrained]).sum())

    def from_snapshot(fn, inner: int = 3) -> list[float]:
        out = []
        for _ in range(60 * batches):
            cloth.positions[:], cloth.velocities[:], cloth.normals[:] = snapshot
            t0 = time.perf_counter()
            for _ in range(inner):
                fn()
            out.append((time.perf_counter() - t0) / inner)
        return out

    timed = {}
    for rnd in range(2):  # old, new, old, new: each figure the best of its two rounds
        for label, kernels in (("old", old), ("new", new)):
            for part, fn in kernels.items():
                samples = from_snapshot(fn)
                key = f"{label}_{part}"
                if rnd == 0:
                    fn()  # compiled before the first timing
                    samples = from_snapshot(fn)
                timed[key] = min(timed.get(key, float("inf")), min(samples))
                timed[key + "_median"] = statistics.median(samples)
    cloth.positions[:], cloth.velocities[:], cloth.normals[:] = snapshot

    def numpy_substep() -> None:
        ref.update_normals()
        ref.substep(wind, GRAVITY, dt)

    def numpy_forces() -> None:
        ref.substep(wind, GRAVITY, dt)

    npy, npy_med = best_and_median(time_batches(numpy_substep, 1, 20 * batches))
    npf, _ = best_and_median(time_batches(numpy_forces, 1, 20 * batches))
    nodes = len(cloth.positions)
    springs = len(cloth.springs)
    tris = len(cloth.triangles)
    constrained = cloth.n_constrained
    # work of the substep, per the kernels' source. Flops (add, sub, mul) only: per spring 3
    # sub, 3 mul + 2 add, sub, mul, 3 mul, 6 add (19); per node wind/damping/gravity 21,
    # integration 9; per triangle normal 6 sub + 9 cross + 9 add, per node normalise 9; per
    # constrained spring the squared-length check 8, per one over its limit the correction 30.
    flops = (19 * springs + 30 * nodes + 24 * tris + 9 * nodes + 8 * constrained + 30 * over)
    # square roots: one per spring, per node (normal length, skin friction), per spring over
    # its limit; divisions: one per spring, per node (normal), four per spring over its limit
    sqrts = springs + 2 * nodes + over
    divs = springs + nodes + 4 * over
    # every array the substep touches, once: positions, velocities, forces, normals (24 B per
    # node each), masses, inverse masses, wind, skin and damping coefficients (8 B per node
    # each), springs (2 int32 + stiffness + rest + max length = 32 B each), triangles (12 B)
    data = 4 * 24 * nodes + 5 * 8 * nodes + 32 * springs + 12 * tris
    rates = machine_rates(data, batches)
    # the divider (square roots and divisions) works beside the adders and multipliers, so
    # the floor is the slowest of the three resources, not their sum
    divider = sqrts / rates["sqrt_per_s"] + divs / rates["div_per_s"]
    # the flops at the in-L1 rate (the dot product's rate is the memory's as much as the
    # arithmetic's: issue 19 found it 3x below what the adders and multipliers do)
    floor = max(flops / rates["l1_flops_per_s"], divider, data / rates["bytes_per_s"])
    us = {key: 1e6 * value for key, value in timed.items()}
    return {
        "nodes": nodes,
        "springs": springs,
        "constrained_springs": constrained,
        "springs_over_limit": over,
        "substep_us": us["new_substep"],
        "substep_us_median": us["new_substep_median"],
        "reference_substep_us": us["old_substep"],
        "reference_substep_us_median": us["old_substep_median"],
        # the same three kernels called one by one from Python (numba's unboxing each time)
        "substep_three_calls_us": us["new_three_calls"],
        "reference_substep_three_calls_us": us["old_three_calls"],
        "speedup_vs_reference": us["old_substep"] / us["new_substep"],
        "parts_us": {part: us[f"new_{part}"] for part in ("normals", "forces", "constraint")},
        "reference_parts_us": {part: us[f"old_{part}"]
                               for part in ("normals", "forces", "constraint")},
        # the old keys: normals + forces + integration (no constraint pass)
        "numba_substep_us": us["new_normals"] + us["new_forces"],
        "numba_forces_integrate_us": us["new_forces"],
        "numba_normals_us": us["new_normals"],
        "numba_constraint_pass_us": us["new_constraint"],
        "numpy_substep_us": 1e6 * npy,
        "numpy_substep_us_median": 1e6 * npy_med,
        "numpy_forces_integrate_us": 1e6 * npf,
        "numba_speedup": npy / (timed["new_normals"] + timed["new_forces"]),
        "numba_speedup_forces_integrate": npf / timed["new_forces"],
        "flops_per_substep": flops,
        "sqrts_per_substep": sqrts,
        "divs_per_substep": divs,
        "bytes_per_substep": data,
        "measured_gflops": rates["flops_per_s"] / 1e9,
        "measured_l1_gflops": rates["l1_flops_per_s"] / 1e9,
        "measured_gbytes_per_s": rates["bytes_per_s"] / 1e9,
        "measured_msqrt_per_s": rates["sqrt_per_s"] / 1e6,
        "measured_mdiv_per_s": rates["div_per_s"] / 1e6,
        "floor_sqrt_div_us": 1e6 * divider,
        "floor_flops_us": 1e6 * flops / rates["l1_flops_per_s"],
        "floor_flops_streaming_us": 1e6 * flops / rates["flops_per_s"],
        "floor_bytes_us": 1e6 * data / rates["bytes_per_s"],
        "floor_us": 1e6 * floor,
        "substep_over_floor": timed["new_substep"] / floor,
    }


STARTUP = """
import time
t0 = time.perf_counter()
from game.physics import MatchWorld, Shot
t1 = time.perf_counter()
w = MatchWorld()
w.kick(Shot(30.0, 1.0, 1.0))
w.step()
t2 = time.perf_counter()
print(t1 - t0, t2 - t1, time.process_time())
"""


def startup_seconds(cache_dir: str) -> tuple[float, float, float]:
    """(import s, build + first step s, CPU s of the whole process) in a fresh process."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", STARTUP], cwd=ROOT, env=env, check=True,
                         capture_output=True, text=True).stdout.split()
    return float(out[0]), float(out[1]), float(out[2])


def compile_times() -> dict:
    """A fresh numba cache (cold: everything compiles), then the same cache again (warm)."""
    with tempfile.TemporaryDirectory(dir=ROOT / ".pytest_tmp" if (ROOT / ".pytest_tmp").exists()
                                     else None) as cold:
        cold_import, cold_first, cold_cpu = startup_seconds(cold)
        warm_import, warm_first, warm_cpu = startup_seconds(cold)  # now cached there
    return {"cold_start_s": cold_import + cold_first, "cold_first_step_s": cold_first,
            "cold_start_cpu_s": cold_cpu,
            "warm_start_s": warm_import + warm_first, "warm_first_step_s": warm_first,
            "warm_start_cpu_s": warm_cpu}


BOUND_WINDS = (0.0, 10.0, 20.0, 40.0)  # m/s, blowing (0.6, 0, 0.8): across the net and flags


def bound_costs(frames: int) -> dict:
    """What holding Provot's bound costs (medium preset, no ball): ms per frame and the
    largest strain on the net and on the flags in calm and in 10 / 20 / 40 m/s wind, with the
    hold (tethers and constraint-only rounds, kernels.hold_bound) and without it
    (strain_rounds = 0). Straight runs of `frames` frames from rest."""
    out = {}
    for wind in BOUND_WINDS:
        for label, changes in (("held", {}),
                               ("unheld", {"strain_rounds": 0, "strain_rounds_end": 0})):
            world = MatchWorld(preset=get_preset("medium", **changes))
            world.set_wind((0.6 * wind, 0.0, 0.8 * wind))
            net = 1.0
            spent = 0.0
            rounds = 0.0
            for _ in range(frames):
                t0 = time.perf_counter()
                world.step()
                spent += time.perf_counter() - t0
                stats = world.frame_stats
                net = max(net, stats["strain_structural"], stats["strain_shear"])
                rounds += stats["bound_rounds"]
            out[f"{label}_{wind:g}"] = {"ms_per_frame": 1000 * spent / frames,
                                        "max_strain_net": net,
                                        "max_strain_flags": world.max_strain_flags,
                                        "net_bound_rounds_per_frame": rounds / frames}
    return out


def run(quick: bool) -> dict:
    repeats = 2 if quick else 5
    batches = 3 if quick else 7
    result = {"machine": f"{os.cpu_count()} cores (shared: timings are noisy)",
              "presets": {}}
    for name in PRESETS:
        result["presets"][name] = match_cost(name, repeats)
    result["cloth_64x64"] = cloth_costs(batches)
    result["bound"] = bound_costs(60 if quick else 240)
    result["compile"] = compile_times()
    result["scenes"] = scene_costs(quick)  # per scene, and the match with sleeping on/off
    default = result["presets"]["medium"]["ms_per_frame"]
    cloth = result["cloth_64x64"]
    result["targets"] = {
        "default_preset_ms_per_frame<=1.0": default <= 1.0,
        "numba_speedup>=6": cloth["numba_speedup"] >= 6.0,
        "substep_within_3x_floor": cloth["substep_over_floor"] <= 3.0,
        # issue 19: normals + forces + integration + one constraint pass
        "cloth_substep_us<=100": cloth["substep_us"] <= 100.0,
    }
    return result


def report(result: dict) -> str:
    lines = [f"physics benchmark ({result['machine']})", "",
             "match (net + 2 flags + ball + keeper), scripted kicks to settled:"]
    for name, p in result["presets"].items():
        lines.append(
            f"  {name:<7} {p['ms_per_frame']:6.3f} ms/frame "
            f"(one straight run: wall {p['wall_ms_per_frame']:.3f}, "
            f"cpu {p['cpu_ms_per_frame']:.3f};"
            f" worst frame {p['worst_frame_ms']:.2f}) "
            f"{p['substeps_per_frame']:.1f} substeps/frame, net {p['net_nodes']} nodes / "
            f"{p['net_springs']} springs, {p['frames']} frames")
    c = result["cloth_64x64"]
    cp, rp = c["parts_us"], c["reference_parts_us"]
    lines += ["", f"cloth substep, 64x64 = {c['nodes']} nodes, {c['springs']} springs, "
                  f"{c['constrained_springs']} constrained ({c['springs_over_limit']} over their"
                  " limit): normals + forces + symplectic Euler + one Provot pass, from one "
                  "state, back to back, in one njit call (the parts: one Python call each):",
              f"  this tree  {c['substep_us']:7.1f} us (median {c['substep_us_median']:.1f}; "
              f"three Python calls {c['substep_three_calls_us']:.1f}: normals "
              f"{cp['normals']:.1f}, forces+integrate {cp['forces']:.1f}, constraint "
              f"{cp['constraint']:.1f})",
              f"  before 19  {c['reference_substep_us']:7.1f} us (median "
              f"{c['reference_substep_us_median']:.1f}; three Python calls "
              f"{c['reference_substep_three_calls_us']:.1f}: normals {rp['normals']:.1f}, "
              f"forces+integrate {rp['forces']:.1f}, constraint {rp['constraint']:.1f}): "
              f"{c['speedup_vs_reference']:.2f}x",
              f"  numpy (normals + forces + integrate) {c['numpy_substep_us']:8.1f} us: numba "
              f"is {c['numba_speedup']:.1f}x faster (forces + integration alone: "
              f"{c['numba_speedup_forces_integrate']:.1f}x)",
              f"  floor: {c['flops_per_substep'] / 1e6:.2f} Mflop, "
              f"{c['sqrts_per_substep']} sqrt, {c['divs_per_substep']} div and "
              f"{c['bytes_per_substep'] / 1e6:.2f} MB per substep at "
              f"{c['measured_l1_gflops']:.1f} GFLOP/s (in L1; a streaming dot product: "
              f"{c['measured_gflops']:.1f}), {c['measured_msqrt_per_s']:.0f} M "
              f"sqrt/s, {c['measured_mdiv_per_s']:.0f} M div/s (vectorised loops) and "
              f"{c['measured_gbytes_per_s']:.1f} GB/s (saxpy) = {c['floor_us']:.1f} us "
              f"(the slowest of flops {c['floor_flops_us']:.1f}, sqrt+div "
              f"{c['floor_sqrt_div_us']:.1f}, bytes {c['floor_bytes_us']:.1f}); the substep is "
              f"{c['substep_over_floor']:.1f}x it"]
    lines += ["", "Provot's 10% bound (medium, no ball, straight runs from rest): wind m/s, "
                  "ms/frame and largest l/l0 held vs. without the hold"]
    b = result["bound"]
    for wind in BOUND_WINDS:
        held, unheld = b[f"held_{wind:g}"], b[f"unheld_{wind:g}"]
        lines.append(
            f"  {wind:4.0f}: held {held['ms_per_frame']:6.2f} ms, net {held['max_strain_net']:.3f},"
            f" flags {held['max_strain_flags']:.3f} ({held['net_bound_rounds_per_frame']:.1f} "
            f"extra net rounds/frame) | unheld {unheld['ms_per_frame']:6.2f} ms, net "
            f"{unheld['max_strain_net']:.3f}, flags {unheld['max_strain_flags']:.3f}")
    k = result["compile"]
    lines += ["", "first start (import + build + first step): cold cache "
                  f"{k['cold_start_s']:.2f} s wall, {k['cold_start_cpu_s']:.2f} s CPU (compiling);"
                  f" warm cache {k['warm_start_s']:.2f} s wall, {k['warm_start_cpu_s']:.2f} s CPU",
              "",
              *scene_report_lines(result["scenes"]), "",
              "targets: " + ", ".join(f"{key}: {'yes' if ok else 'NO'}"
                                      for key, ok in result["targets"].items())]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m game.bench physics")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quick", action="store_true", help="fewer repeats (a rough number, fast)")
    args = p.parse_args(argv)
    result = run(args.quick)
    print(json.dumps(result) if args.json else report(result))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

