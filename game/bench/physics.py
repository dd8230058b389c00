"""`python -m game.bench physics [--json] [--quick]`: what the physics costs on this machine.

Prints, per preset, milliseconds of physics per 60 Hz frame for the match (net, two flags, ball,
keeper) over a scripted set of kicks; the cloth substep of a 64x64 cloth with the three spring
families in numba and in well-vectorised numpy (slices), with the ratio; how far the numba
substep is from this machine's floor (its flops and bytes against dot-product and saxpy rates
measured here); and the first-start compile time of the kernels (cold cache vs. warm cache).
Numbers are printed, never asserted. The machine is shared, so each figure is the fastest of
several tries of the same work (a frame from the same state, a short batch of substeps); the
plain one-run figures are printed beside them.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from game.bench.scenes import report_lines as scene_report_lines
from game.bench.scenes import scene_costs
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
def _saxpy(alpha, x, y):
    for i in range(x.shape[0]):
        y[i] += alpha * x[i]


def machine_rates(working_set_bytes: int, batches: int) -> dict:
    """Flop rate (dot product) and bandwidth (saxpy) on arrays the size of the cloth's data."""
    n = max(1024, working_set_bytes // 16)  # two float64 arrays
    a = np.random.default_rng(1).random(n)
    b = np.random.default_rng(2).random(n)
    dot_s, _ = best_and_median(time_batches(lambda: _dot(a, b), 5, 60 * batches))
    saxpy_s, _ = best_and_median(time_batches(lambda: _saxpy(1.0001, a, b), 5, 60 * batches))
    return {"flops_per_s": 2 * n / dot_s, "bytes_per_s": 24 * n / saxpy_s, "elements": n}


def cloth_costs(batches: int) -> dict:
    cloth, ref = bench_cloth()
    wind = np.array([3.0, 0.0, 1.0])
    dt = 0.5 * cloth.stable_dt()

    def numba_substep() -> None:
        K.vertex_normals(cloth.positions, cloth.triangles, cloth.triangle_runs, cloth.normals,
                         cloth.force)
        numba_forces()

    def numba_forces() -> None:
        K.cloth_forces_integrate(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
                                 cloth.springs, cloth.spring_runs, cloth.stiffness,
                                 cloth.rest_length, cloth.wind_coefficient, cloth.skin_coefficient,
                                 cloth.damping,
                                 wind[0], wind[1], wind[2], GRAVITY, dt, cloth.force, cloth.normals)

    def numba_constraint() -> None:
        K.provot_pass(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.springs,
                      cloth.rest_length, cloth.max_length, cloth.n_constrained, 1.0 / dt, True)

    def numpy_substep() -> None:
        ref.update_normals()
        ref.substep(wind, GRAVITY, dt)

    def numpy_forces() -> None:
        ref.substep(wind, GRAVITY, dt)

    nb, nb_med = best_and_median(time_batches(numba_substep, 3, 60 * batches))
    nf, _ = best_and_median(time_batches(numba_forces, 3, 60 * batches))
    nc, _ = best_and_median(time_batches(numba_constraint, 3, 60 * batches))
    npy, npy_med = best_and_median(time_batches(numpy_substep, 1, 20 * batches))
    npf, _ = best_and_median(time_batches(numpy_forces, 1, 20 * batches))
    nodes = len(cloth.positions)
    springs = len(cloth.springs)
    tris = len(cloth.triangles)
    # work of forces + integration, per the kernel's source: per spring 3 sub, 3 mul + 2 add,
    # sqrt, div, sub, mul, 3 mul, 6 add (20 + sqrt + div); per node wind/damping/gravity 21,
    # integration 9; per triangle normal 6 sub + 9 cross + 9 add, per node normalise 9
    flops = 22 * springs + 30 * nodes + 24 * tris + 9 * nodes
    # every array the substep touches, once: positions, velocities, forces, normals (24 B per
    # node each), masses, inverse masses, wind and damping coefficients (8 B per node each),
    # springs (2 int32 + stiffness + rest length = 24 B each), triangles (12 B each)
    data = 4 * 24 * nodes + 4 * 8 * nodes + 24 * springs + 12 * tris
    rates = machine_rates(data, batches)
    floor = max(flops / rates["flops_per_s"], data / rates["bytes_per_s"])
    return {
        "nodes": nodes,
        "springs": springs,
        "numba_substep_us": 1e6 * nb,
        "numba_substep_us_median": 1e6 * nb_med,
        "numba_forces_integrate_us": 1e6 * nf,
        "numba_normals_us": 1e6 * (nb - nf),
        "numba_constraint_pass_us": 1e6 * nc,
        "numpy_substep_us": 1e6 * npy,
        "numpy_substep_us_median": 1e6 * npy_med,
        "numpy_forces_integrate_us": 1e6 * npf,
        "numba_speedup": npy / nb,
        "numba_speedup_forces_integrate": npf / nf,
        "flops_per_substep": flops,
        "bytes_per_substep": data,
        "measured_gflops": rates["flops_per_s"] / 1e9,
        "measured_gbytes_per_s": rates["bytes_per_s"] / 1e9,
        "floor_us": 1e6 * floor,
        "substep_over_floor": nb / floor,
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
    lines += ["", f"cloth substep, 64x64 = {c['nodes']} nodes, {c['springs']} springs "
                  "(normals + forces + symplectic Euler):",
              f"  numba  {c['numba_substep_us']:8.1f} us "
              f"(median {c['numba_substep_us_median']:.1f}; normals {c['numba_normals_us']:.1f}, "
              "forces+integrate "
              f"{c['numba_forces_integrate_us']:.1f}; one constraint pass "
              f"{c['numba_constraint_pass_us']:.1f})",
              f"  numpy  {c['numpy_substep_us']:8.1f} us "
              f"(median {c['numpy_substep_us_median']:.1f})",
              f"  numba is {c['numba_speedup']:.1f}x faster (forces + integration alone: "
              f"{c['numba_speedup_forces_integrate']:.1f}x)",
              f"  floor: {c['flops_per_substep'] / 1e6:.2f} Mflop and "
              f"{c['bytes_per_substep'] / 1e6:.2f} MB per substep at "
              f"{c['measured_gflops']:.2f} GFLOP/s (dot) and {c['measured_gbytes_per_s']:.1f} GB/s "
              f"(saxpy) = {c['floor_us']:.1f} us; the substep is {c['substep_over_floor']:.1f}x it"]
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

