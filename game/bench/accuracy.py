"""`python -m game.bench accuracy [--quick] [--json] [--out DIR]`: what accuracy costs in time.

One run sweeps the knobs that trade accuracy for time (substeps per frame, constraint/collision
iterations, net mesh spacing) one at a time around a base setting, under both cloth solvers
(the seed's springs + Provot, and XPBD), over the scenarios in game.bench.scenarios. Every
setting is measured in physics milliseconds per 60 Hz frame and compared with a reference run
of the same scenario at a setting finer than every swept one. It writes a Markdown table and a
work-precision plot (log error against log time, one line per knob and solver) to DIR
(default: docs/ for the full sweep, out/accuracy_quick/ for --quick), and places the shipped
presets (game.physics.presets, with their one-line reasons) on the same plot. Without
matplotlib (the optional `[plot]` extra) the table is still written and the plot is skipped.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from game.bench import scenarios as S
from game.physics.presets import PRESETS, PhysicsPreset

ROOT = Path(__file__).resolve().parents[2]
KNOBS = ("substeps", "iterations", "mesh")
SOLVERS = ("springs", "xpbd")
PARETO_SCENARIO = "back_net_30"  # the match's everyday case: presets are chosen on it
# the base every knob line starts from: the default PhysicsPreset's numbers, not a shipped
# preset (the presets are chosen from this plot, so they cannot define it)
BASE = PhysicsPreset(name="sweep")


@dataclass(frozen=True)
class Sweep:
    """The values each knob takes, the reference setting, and how long scenarios run."""

    substeps: tuple[int, ...]
    iterations: tuple[int, ...]
    spacings: tuple[float, ...]  # net mesh spacing (m); flags scale with it
    reference_substeps: int  # the time reference: the base mesh, finest in time
    reference_iterations: int
    reference_spacing: float  # the mesh reference: finest mesh, and no coarser in time
    mesh_reference_substeps: int
    quick: bool = False  # scenarios run for their quick_seconds
    scenarios: tuple[str, ...] = tuple(S.SCENARIOS)

    def values(self, knob: str) -> tuple[float, ...]:
        return {"substeps": self.substeps, "iterations": self.iterations,
                "mesh": self.spacings}[knob]


FULL = Sweep(substeps=(2, 3, 4, 10, 20, 40), iterations=(1, 2, 4, 8, 16),
             spacings=(0.24, 0.18, 0.12, 0.09), reference_substeps=120,
             reference_iterations=16, reference_spacing=0.06, mesh_reference_substeps=40)
QUICK = Sweep(substeps=(2, 4, 10), iterations=(1, 4), spacings=(0.24, 0.12),
              reference_substeps=20, reference_iterations=8, reference_spacing=0.09,
              mesh_reference_substeps=10,
              quick=True)


def setting(knob: str, value: float, solver: str, base: PhysicsPreset = BASE) -> PhysicsPreset:
    """The base with one knob changed, under one solver."""
    preset = base.with_changes(solver=solver)
    if knob == "mesh":
        return S.mesh_preset(preset, float(value))
    if knob == "iterations":  # the net's rounds and the flags' together
        return preset.with_changes(iterations=int(value), flag_iterations=int(value))
    return preset.with_changes(substeps=int(value))


def reference_preset(sweep: Sweep, base: PhysicsPreset = BASE) -> PhysicsPreset:
    """The time reference: the seed's springs on the base mesh, most substeps and iterations.

    The substeps and iterations lines are measured against it: on a different mesh the net is
    a different discretisation, and its difference (measured: ~0.4 m in how deep a 30 m/s
    ball goes between 0.12 m and 0.06 m meshes) would hide every time-stepping error.
    """
    return base.with_changes(solver="springs", substeps=sweep.reference_substeps,
                             iterations=sweep.reference_iterations,
                             flag_iterations=sweep.reference_iterations)


def mesh_reference_preset(sweep: Sweep, base: PhysicsPreset = BASE) -> PhysicsPreset:
    """The mesh reference: the finest mesh, and as many substeps as any swept setting."""
    preset = base.with_changes(solver="springs", substeps=sweep.mesh_reference_substeps,
                               iterations=sweep.reference_iterations,
                               flag_iterations=sweep.reference_iterations)
    return S.mesh_preset(preset, sweep.reference_spacing)


def is_finest(sweep: Sweep) -> bool:
    """Each reference is at least as fine as every setting measured against it, on every knob."""
    return (sweep.reference_substeps >= max(sweep.substeps)
            and sweep.reference_iterations >= max(sweep.iterations)
            and sweep.reference_spacing <= min(sweep.spacings)
            and sweep.mesh_reference_substeps >= max(sweep.substeps))


def run_sweep(sweep: Sweep, progress=None, include_presets: bool = True) -> dict:
    """Every knob line under every solver for every scenario, plus the shipped presets."""
    results: dict = {"scenarios": {}, "presets": {}}
    say = progress or (lambda text: None)
    cache: dict[tuple[str, PhysicsPreset], dict] = {}
    reference = reference_preset(sweep)
    mesh_reference = mesh_reference_preset(sweep)
    for name in sweep.scenarios:
        scenario = S.SCENARIOS[name]
        seconds = scenario.quick_seconds if sweep.quick else scenario.seconds
        say(f"{name}: reference")
        ref_run = S.run(name, reference, seconds)
        ref_errors = S.compare(ref_run, ref_run)  # zeros, but the spring's is against exact
        mesh_ref_run = ref_run
        if name != "spring":
            say(f"{name}: mesh reference")
            mesh_ref_run = S.run(name, mesh_reference, seconds)
        mesh_ref_errors = S.compare(mesh_ref_run, ref_run)
        points = []
        for solver in SOLVERS:
            for knob in KNOBS:
                if knob == "mesh" and name == "spring":
                    continue
                for value in sweep.values(knob):
                    preset = setting(knob, value, solver)
                    key = (name, preset)
                    if key not in cache:
                        say(f"{name}: {solver} {knob}={value}")
                        against = mesh_ref_run if knob == "mesh" else ref_run
                        cache[key] = S.compare(S.run(name, preset, seconds), against)
                    points.append(dict(solver=solver, knob=knob, value=value, **cache[key]))
        preset_points = {}
        if include_presets:
            for pname, preset in PRESETS.items():
                say(f"{name}: preset {pname}")
                against = ref_run if preset.net_spacing == BASE.net_spacing else mesh_ref_run
                preset_points[pname] = S.compare(S.run(name, preset, seconds), against)
        results["scenarios"][name] = dict(title=scenario.title, seconds=seconds,
                                          error_key=scenario.error_key, reference=ref_errors,
                                          mesh_reference=mesh_ref_errors,
                                          points=points, presets=preset_points)
    results["presets"] = {n: dict(solver=p.solver, substeps=p.substeps,
                                  iterations=p.iterations, net_spacing=p.net_spacing,
                                  why=p.why) for n, p in PRESETS.items()}
    results["pareto"] = match_front(results)
    return results


def match_front(results: dict) -> list[dict]:
    """The Pareto front on the everyday shot, leaving out any setting that let a ball through
    the net (or went non-finite) in any scenario, and nets coarser than the regulation 0.12 m
    (issue 3): no preset may ship one, whatever it costs (XPBD holds a 0.18 m net now)."""
    unsafe = {(p["solver"], p["knob"], p["value"])
              for sc in results["scenarios"].values() for p in sc["points"]
              if p["tunnelled"] or not p["finite"]
              or (p["knob"] == "mesh" and p["value"] > BASE.net_spacing + 1e-9)}
    points = results["scenarios"].get(PARETO_SCENARIO, {}).get("points", [])
    safe = [p for p in points if (p["solver"], p["knob"], p["value"]) not in unsafe]
    return pareto(safe, S.SCENARIOS[PARETO_SCENARIO].error_key)


def pareto(points: list[dict], error_key: str) -> list[dict]:
    """Settings no other setting beats on both time and error (tunnelled ones excluded)."""
    ok = [p for p in points if p["finite"] and not p["tunnelled"]
          and math.isfinite(p[error_key])]
    front = [p for p in ok if not any(
        q["ms_per_frame"] <= p["ms_per_frame"] and q[error_key] <= p[error_key]
        and (q["ms_per_frame"] < p["ms_per_frame"] or q[error_key] < p[error_key])
        for q in ok)]
    return sorted(front, key=lambda p: p["ms_per_frame"])


# --- output -----------------------------------------------------------------------------------

def fmt(value: float | bool, digits: int = 3) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    if value == 0:
        return "0"
    return f"{value:.{digits}g}"


def knob_label(knob: str, value: float) -> str:
    return f"h = {value:g} m" if knob == "mesh" else f"{knob} = {int(value)}"


COLUMNS = [("ms_per_frame", "ms/frame"), ("substeps_mean", "substeps/frame"),
           ("cloth_rms_m", "RMS cloth (m)"), ("ball_position_error_m", "ball pos (m)"),
           ("ball_speed_error_m_s", "ball speed (m/s)"), ("ball_depth_error_m", "ball depth (m)"),
           ("excess_strain", "strain > 1.1"),
           ("spring_error_m", "spring vs exact (m)"), ("energy_drift", "energy drift"),
           ("tunnelled", "tunnelled")]


AXIS_LABELS = {"spring_error_m": "largest |x - exact| (m)",
               "cloth_rms_m": "RMS node displacement error (m)",
               "ball_depth_error_m": "error in how deep the ball went (m)"}


def markdown(results: dict, sweep: Sweep, elapsed: float, plot_note: str) -> str:
    """The Markdown report: method, presets with reasons, one table per scenario."""
    ref = reference_preset(sweep)
    mref = mesh_reference_preset(sweep)
    lines = [
        "# What accuracy costs: the work-precision sweep",
        "",
        "Written by `python -m game.bench accuracy` (do not edit by hand; rerun it). "
        f"This run took {elapsed:.0f} s on a 2-core machine shared with other work, so the "
        "milliseconds are noisy (compare shapes and ratios, not the last digit).",
        "",
        f"Each knob is varied alone around the base setting (substeps {BASE.substeps}, "
        f"iterations {BASE.iterations}, net mesh {BASE.net_spacing:g} m: the default "
        "PhysicsPreset) under both cloth solvers: `springs` (the seed's mass-spring cloth, "
        "symplectic Euler, Provot's 10% limit) and `xpbd` (compliant distance constraints, "
        "alpha = 1/k, with the same 10% limit as a hard constraint; like the springs' rounds, "
        "its passes stop once they hold). The world may add "
        "substeps beyond the knob (the springs' stability bound, and no more than half a ball "
        "radius of travel per substep near the goal): `substeps/frame` is what it took. "
        f"References (springs, finer than every setting measured against them): the "
        f"substeps and iterations lines against {ref.substeps} substeps x {ref.iterations} "
        f"iterations on the same {ref.net_spacing:g} m mesh; the mesh lines against a "
        f"{mref.net_spacing:g} m mesh at {mref.substeps} x {mref.iterations} (same material: "
        "node mass goes with h^2 and EA with h). A different mesh is a different "
        "discretisation of the net, and that difference alone (the `mesh` reference row, "
        "against the time reference) is larger than any time-stepping error here. The mass on "
        "a spring is compared with its exact solution.",
        "",
        "The plot draws, per scenario, the error named in its axis: for the shots how deep the "
        "ball went behind the line (the ball's later path in the net is chaotic and does not "
        "converge), for the net and flag the RMS node error, for the spring the error against "
        "its exact solution. "
        "Errors: `RMS cloth` is the root-mean-square distance between a cloth node's "
        "displacement and the reference's nearest node's, over samples every 0.1 s (m); `ball "
        "pos` / `ball speed`: where the ball is and how fast it moves at the end, against the "
        "reference; `ball depth`: how far behind the goal line it went, against the "
        "reference; `strain > 1.1`: the largest structural or shear strain beyond the critical "
        "rate over the run; `energy drift`: (E_end - E_0) / E_0 of the undamped "
        "spring (XPBD's is backward Euler's (1 + h^2 w^2)^-N, to 1e-10: the damping of an "
        "implicit step, not a bug; tests/accuracy/test_xpbd.py); `tunnelled`: the ball "
        "crossed into the goal and ended outside the net.",
        "",
        f"![work-precision plot](accuracy.png) {plot_note}",
        "",
        "## Presets (game/physics/presets.py)",
        "",
        "| preset | solver | substeps | iterations | net mesh | why |",
        "|---|---|---|---|---|---|",
    ]
    for name, p in results["presets"].items():
        lines.append(f"| {name} | {p['solver']} | {p['substeps']} | {p['iterations']} | "
                     f"{p['net_spacing']:g} m | {p['why']} |")
    front = results.get("pareto", [])
    if front:
        key = S.SCENARIOS[PARETO_SCENARIO].error_key
        lines += ["", f"Pareto front on `{PARETO_SCENARIO}` (cheapest first; settings that let "
                  "a ball through the net in any scenario, and nets coarser than the "
                  f"regulation {BASE.net_spacing:g} m, left out): " + "; ".join(
            f"{p['solver']} {knob_label(p['knob'], p['value'])} "
            f"({fmt(p['ms_per_frame'])} ms, {fmt(p[key])} m)" for p in front) + "."]
    for name, sc in results["scenarios"].items():
        lines += ["", f"## {name}: {sc['title']} ({sc['seconds']:g} s)", ""]
        head = "| solver | setting | " + " | ".join(t for _, t in COLUMNS) + " |"
        lines += [head, "|" + "---|" * (len(COLUMNS) + 2)]
        rows = [("reference", "time", sc["reference"]),
                ("reference", "mesh (vs time ref.)", sc["mesh_reference"])]
        rows += [(p["solver"], knob_label(p["knob"], p["value"]), p) for p in sc["points"]]
        rows += [(f"preset {n}", "", e) for n, e in sc["presets"].items()]
        for solver, label, e in rows:
            lines.append(f"| {solver} | {label} | "
                         + " | ".join(fmt(e.get(k, math.nan)) for k, _ in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def plot(results: dict, path: Path) -> str:
    """The work-precision plot; returns a note (what was drawn, or why it was skipped)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "(plot skipped: matplotlib is not installed; `pip install .[plot]`)"
    names = list(results["scenarios"])
    cols = 3
    rows = math.ceil(len(names) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    colours = {"substeps": "tab:blue", "iterations": "tab:orange", "mesh": "tab:green"}
    styles = {"springs": "-", "xpbd": "--"}
    marks = {"low": "v", "medium": "D", "high": "^"}
    for ax, name in zip(axes.ravel(), names, strict=False):
        sc = results["scenarios"][name]
        key = sc["error_key"]
        for solver in SOLVERS:
            for knob in KNOBS:
                pts = [p for p in sc["points"] if p["solver"] == solver and p["knob"] == knob
                       and math.isfinite(p[key]) and p[key] > 0]
                if not pts:
                    continue
                ax.plot([p["ms_per_frame"] for p in pts], [p[key] for p in pts],
                        styles[solver], marker="o", ms=3, color=colours[knob],
                        label=f"{knob} ({solver})")
                ax.annotate(knob_label(knob, pts[-1]["value"]).split(" = ")[-1],
                            (pts[-1]["ms_per_frame"], pts[-1][key]), fontsize=6)
                through = [p for p in pts if p["tunnelled"]]
                if through:
                    ax.plot([p["ms_per_frame"] for p in through], [p[key] for p in through],
                            "x", color="red", ms=8, mew=2)
        for pname, e in sc["presets"].items():
            if math.isfinite(e[key]) and e[key] > 0:
                ax.plot(e["ms_per_frame"], e[key], marks.get(pname, "*"), color="black",
                        ms=7, label=f"preset {pname}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(sc["title"], fontsize=9)
        ax.set_xlabel("physics ms per 60 Hz frame")
        ax.set_ylabel(AXIS_LABELS[key])
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes.ravel()[len(names):]:
        ax.axis("off")
    handles, labels = axes.ravel()[0].get_legend_handles_labels()
    spare = axes.ravel()[-1] if len(names) < rows * cols else axes.ravel()[0]
    spare.legend(handles, labels, loc="center" if spare is not axes.ravel()[0] else "best",
                 fontsize=8)
    fig.suptitle("Work-precision: error against physics time (solid springs, dashed XPBD; "
                 "red x: the ball went through the net)")
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return ""


def write_text(path: Path, text: str) -> None:
    """Write whole or not at all (temp file, then os.replace)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def clean(value):
    """JSON-safe numbers: NaN and inf become null."""
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [clean(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def restore(value):
    """Undo `clean` for numbers read back from JSON: null becomes NaN."""
    if isinstance(value, dict):
        return {k: (math.nan if v is None and k not in ("plot", "plot_note") else restore(v))
                for k, v in value.items()}
    if isinstance(value, list):
        return [restore(v) for v in value]
    return value


def write_outputs(results: dict, sweep: Sweep, elapsed: float, out: Path) -> tuple[str, str]:
    """The plot and the Markdown table into `out`; returns (table text, plot note)."""
    out.mkdir(parents=True, exist_ok=True)
    note = plot(results, out / "accuracy.png")
    text = markdown(results, sweep, elapsed, note)
    write_text(out / "ACCURACY.md", text)
    return text, note


def replot(path: Path, out: Path | None) -> int:
    """Redraw table and plot from a saved `--json` run, with the presets' current reasons."""
    try:
        results = restore(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError) as exc:
        print(f"{path}: cannot read a saved accuracy run ({exc})", file=sys.stderr)
        return 2
    for name, saved in results["presets"].items():
        preset = PRESETS.get(name)
        same = preset is not None and (preset.solver, preset.substeps, preset.iterations,
                                       preset.net_spacing) == (
            saved["solver"], saved["substeps"], saved["iterations"], saved["net_spacing"])
        if not same:
            print(f"{path}: preset {name!r} changed since that run; rerun the sweep",
                  file=sys.stderr)
            return 2
        saved["why"] = preset.why
    results["pareto"] = match_front(results)
    sweep = QUICK if results.get("quick") else FULL
    out = out or (ROOT / ("out/accuracy_quick" if results.get("quick") else "docs"))
    _, note = write_outputs(results, sweep, float(results.get("seconds", 0.0)), out)
    plotted = f"; {note}" if note else f" and {out / 'accuracy.png'}"
    print(f"wrote {out / 'ACCURACY.md'}{plotted}")
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m game.bench accuracy",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="a smaller sweep, under a minute")
    parser.add_argument("--json", action="store_true", help="print the results as one JSON object")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for ACCURACY.md and accuracy.png "
                             "(default docs/, or out/accuracy_quick/ with --quick)")
    parser.add_argument("--replot", type=Path, metavar="JSON",
                        help="redraw table and plot from a saved --json run (no simulation)")
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    if args.replot:
        return replot(args.replot, args.out)
    sweep = QUICK if args.quick else FULL
    out = args.out or (ROOT / ("out/accuracy_quick" if args.quick else "docs"))
    started = time.perf_counter()

    def progress(text: str) -> None:
        if not args.json:
            print(f"  [{time.perf_counter() - started:5.1f} s] {text}", file=sys.stderr)

    # compile / load every kernel first (the match kernels too: a stale cache once put 128 ms
    # of compiling into the first XPBD shot's row)
    S.run("spring", BASE.with_changes(solver="xpbd"), 0.1)
    S.run(PARETO_SCENARIO, BASE.with_changes(solver="xpbd"), 0.05)
    S.run(PARETO_SCENARIO, BASE, 0.05)
    results = run_sweep(sweep, progress)
    elapsed = time.perf_counter() - started
    text, note = write_outputs(results, sweep, elapsed, out)
    results.update(quick=args.quick, seconds=elapsed, table=str(out / "ACCURACY.md"),
                   plot=None if note else str(out / "accuracy.png"), plot_note=note or None,
                   reference=asdict(reference_preset(sweep)),
                   mesh_reference=asdict(mesh_reference_preset(sweep)))
    if args.json:
        print(json.dumps(clean(results), default=str))
    else:
        print(text)
        print(f"wrote {out / 'ACCURACY.md'}" + ("" if note else f" and {out / 'accuracy.png'}")
              + (f"; {note}" if note else ""))
    return 0
