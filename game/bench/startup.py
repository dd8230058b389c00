"""`python -m game.bench startup [--json] [--runs N] [--kernels]`: start to the title menu.

Runs the real game path (`python main.py --quit-at-title`) in a fresh process each time: first
cold (an empty NUMBA_CACHE_DIR, so no compiled kernels and no cached cloth rest shapes), then
`--runs` times warm (the same folder, filled by the cold run). In a window (DISPLAY set, or
under `xvfb-run` when it is installed) or, with neither, headless (`--headless`), and says
which. Each run reports the total from main.py's first line to the title's first frame
presented, its parts (imports, content, kernels, window, first frame: they add up to the total),
the process's CPU seconds by then, when the title's kernels were in (a window loads them
behind the title: `title_kernels_s`) and when every kernel a match needs was
(`kernels_ready_s`: a cold start is over then; two worker processes compile them,
game.states.kernel_workers). `--kernels` adds the compile seconds of every kernel a match
needs, cold, in one more fresh process (slow: every kernel compiles), in CPU seconds: with its
callees (`kernel_compile_s`), without them (`kernel_own_compile_s`: its own front end and LLVM
re-optimising all that is linked under it) and its signatures (`kernel_signatures`).

The machine is shared: wall times move with its load (reported, with the CPU seconds, which
move less). Compare builds by running them back to back, never against a number written down.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from game import display_env
from game.cli_args import count

ROOT = Path(__file__).resolve().parents[2]
PARTS = ("imports", "content", "kernels", "window", "first_frame")  # game.app.STARTUP_PARTS
WARM_TARGET_S = 1.5  # issue 19: start to the title with a warm cache
COLD_TARGET_S = 10.0  # issue 19: a cold first start
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24 -nolisten tcp"]
MAX_RUNS = 50
TIMEOUT_S = 900  # a cold start on a busy machine compiles for a minute or more

KERNELS = """
import json, sys, time
from game.states import loading
watch = loading.compile_watch()
watch.clock = time.process_time  # CPU seconds: the machine is shared
loading.warm_title_kernels("medium")
loading.warm_match_kernels("medium")
print(json.dumps([watch.seconds, watch.own_seconds, watch.signatures]))
"""


def route() -> tuple[str, list[str], dict[str, str]]:
    """(name, command prefix, environment) of the way this machine can run the game."""
    if display_env.has_display():
        return "window", [], {}
    if shutil.which("xvfb-run"):
        return "window (xvfb-run)", XVFB, {"SDL_VIDEODRIVER": "x11"}
    return "headless (no display, no xvfb-run)", [], {}


def start_once(cache: Path, prefix: list[str], extra: dict[str, str], headless: bool) -> dict:
    """One fresh `main.py --quit-at-title`: its startup report (game.app.App.startup_report)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), SDL_AUDIODRIVER="dummy", **extra)
    env.pop("PYOPENGL_PLATFORM", None)  # main.py picks it for the route
    if headless:
        env["SDL_VIDEODRIVER"] = "dummy"
    command = [*prefix, sys.executable, str(ROOT / "main.py"), "--quit-at-title",
               "--user-settings", str(cache / "no-user-settings.yaml")]
    if headless:
        command.append("--headless")
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=TIMEOUT_S)
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        raise RuntimeError(f"main.py --quit-at-title failed ({done.returncode}): "
                           f"{done.stderr.strip()[-800:]}")
    return json.loads(lines[-1])


def median_report(runs: list[dict]) -> dict:
    """Each number's median over the runs (the parts then need not add up exactly)."""
    out = {}
    for key, value in runs[0].items():
        values = [r[key] for r in runs if isinstance(r.get(key), (int, float))]
        out[key] = round(statistics.median(values), 3) if values and isinstance(
            value, (int, float)) else value
    return out


def kernel_compiles(cache: Path) -> tuple[dict[str, float], dict[str, float], dict[str, int]]:
    """Every kernel a match needs compiled cold in one fresh process: per kernel the CPU
    seconds with its callees, without them (its own front end, and LLVM re-optimising what is linked
    under it), and the signatures compiled; the first two slowest first."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache))
    done = subprocess.run([sys.executable, "-c", KERNELS], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=TIMEOUT_S, check=True)
    seconds, own, signatures = json.loads(done.stdout.splitlines()[-1])
    return (dict(sorted(seconds.items(), key=lambda kv: -kv[1])),
            dict(sorted(own.items(), key=lambda kv: -kv[1])), signatures)


def run(runs: int, headless: bool, kernels: bool) -> dict:
    name, prefix, extra = route()
    if headless or name.startswith("headless"):
        name, prefix, extra, headless = (name if name.startswith("headless") else "headless",
                                         [], {}, True)
    load_before = os.getloadavg()
    scratch = ROOT / ".pytest_tmp"
    with tempfile.TemporaryDirectory(prefix="startup-", dir=scratch if scratch.is_dir()
                                     else None) as folder:
        cache = Path(folder)
        cold = start_once(cache, prefix, extra, headless)  # empty: everything compiles
        warm_runs = [start_once(cache, prefix, extra, headless) for _ in range(runs)]
        result = {"route": name, "cold": cold, "warm": median_report(warm_runs),
                  "warm_runs": warm_runs}
        if kernels:
            with tempfile.TemporaryDirectory(dir=folder) as empty:
                (result["kernel_compile_s"], result["kernel_own_compile_s"],
                 result["kernel_signatures"]) = kernel_compiles(Path(empty))
    result["load_average"] = [round(v, 2) for v in (*load_before, *os.getloadavg())]
    warm = result["warm"]
    result["targets"] = {
        f"warm_total_s<={WARM_TARGET_S}": warm["total_s"] <= WARM_TARGET_S,
        f"cold_total_s<{COLD_TARGET_S:g}": cold["total_s"] < COLD_TARGET_S,
        # a cold start finishes once every kernel a match needs is in (issue 19)
        f"cold_kernels_ready_s<{COLD_TARGET_S:g}": (cold.get("kernels_ready_s") or 1e9)
        < COLD_TARGET_S,
    }
    return result


def report(result: dict) -> str:
    load = result["load_average"]
    lines = [f"start to the title menu, {result['route']} (load average {load[0]:.1f} before, "
             f"{load[3]:.1f} after; 2 shared cores: compare runs made back to back)", "",
             f"  {'':<6} {'total':>7} {'cpu':>6} " + " ".join(f"{p:>11}" for p in PARTS)
             + f" {'title kernels':>14} {'all kernels':>12} {'compiled':>9}"]
    for label in ("cold", "warm"):
        r = result[label]
        compiled = r.get("kernels_compiled")
        lines.append(f"  {label:<6} {r['total_s']:6.2f}s {r['cpu_s']:5.2f}s "
                     + " ".join(f"{r[p + '_s']:10.3f}s" for p in PARTS)
                     + f" {r['title_kernels_s']:13.2f}s {r.get('kernels_ready_s') or 0:11.2f}s"
                     + f" {'-' if compiled is None else compiled:>9}")
    lines.append(f"  (warm: median of {len(result['warm_runs'])} runs)")
    workers = result["cold"].get("worker_cpu_s") or {}
    if workers:  # on an idle machine each runs on a core of its own: its wall ~ CPU + wait
        lines.append("  cold start's workers (CPU s + s waiting on the other's locks): "
                     + ", ".join(f"{part} {cpu:.1f} + {wait:.1f}"
                                 for part, (cpu, wait) in workers.items()))
    slowest = result["cold"].get("slowest_compiles_s") or {}
    if slowest:
        lines.append("  slowest compiles of the cold start (s, callees included): " + ", ".join(
            f"{k} {v:.2f}" for k, v in slowest.items()))
    if "kernel_compile_s" in result:
        lines.append("  every kernel a match needs, cold in one process (CPU s: with its "
                     "callees, its own, signatures compiled), by its own:")
        own, signatures = result["kernel_own_compile_s"], result["kernel_signatures"]
        lines += [f"    {k:<28} {result['kernel_compile_s'][k]:7.2f} {v:7.2f} {signatures[k]:3d}"
                  for k, v in own.items()]
    lines.append("")
    lines += [f"  {'met' if ok else 'NOT met'}: {name}" for name, ok in result["targets"].items()]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m game.bench startup", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--runs", type=count(1, MAX_RUNS), default=3,
                   help=f"warm starts to take the median of (1 to {MAX_RUNS})")
    p.add_argument("--headless", action="store_true",
                   help="no window even where one could open (SDL's dummy driver, no GL)")
    p.add_argument("--kernels", action="store_true",
                   help="also compile every kernel a match needs, cold, and time each")
    args = p.parse_args(argv)
    result = run(args.runs, args.headless, args.kernels)
    print(json.dumps(result) if args.json else report(result))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
