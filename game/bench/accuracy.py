"""`python -m game.bench accuracy [--quick] [--json] [--out DIR] [--only NAME] [--ladders]
[--play-checks] [--sensitivity [--rungs N]]`:
what accuracy costs in time.

One command regenerates the whole report: docs/ACCURACY.md, docs/accuracy.png (work-precision)
and docs/accuracy_reference.png (the references' own convergence), with a digest of the physics
sources they were made from (tests/accuracy/test_report_fresh.py fails once those change).

Per scenario (game.bench.scenarios) it first climbs a ladder of references, the seed's springs
on the game's 0.12 m mesh at more and more substeps, and shows that it settles (the top rung is
the time reference; the gap to the rung below is its own uncertainty); for the net shot it also
climbs XPBD's ladder (the two solvers' limits) and a ladder of finer meshes (the mesh
reference). A shot's depth is ill-conditioned in where the ball arrives, so each shot ladder's
top rung is run again with the aim moved a fraction of a millimetre (`sensitivity`): the spread
is the floor no time step resolves, and the shot ladders are judged against it
(`settles_within`). Then it sweeps the knobs that trade accuracy for time (substeps per frame,
constraint/collision iterations, net mesh spacing) one at a time around a base setting, under
both cloth solvers, each setting timed `repeats` times (median and spread). Substeps and
iterations are measured against the time reference and the mesh against the mesh reference:
one reference per axis. Substeps and bound rounds are reported as the world ran them, not as
asked. The shipped presets (game.physics.presets) are placed on the same plot. Without
matplotlib (the optional `[plot]` extra) the table is still written and the plots are skipped.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import re
import statistics
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

from game.bench import play_checks as P
from game.bench import scenarios as S
from game.physics.presets import DEFAULT_PRESET, PRESETS, PhysicsPreset

ROOT = Path(__file__).resolve().parents[2]
COMMAND = "python -m game.bench accuracy"  # regenerates docs/ACCURACY.md, both plots, the digest
# what the report's runs are made from: a change to any of these (or to FULL, the sweep's
# settings) makes it stale; the report's own drawing code is not in it (--replot redraws)
SOURCE_GLOBS = ("game/physics/*.py", "game/bench/scenarios.py", "game/bench/play_checks.py")
DIGEST_RE = re.compile(r"physics sources digest `([0-9a-f]{64})`")
KNOBS = ("substeps", "iterations", "mesh")
SOLVERS = ("springs", "xpbd")
PARETO_SCENARIO = "back_net_30"  # the match's everyday case: presets are chosen on it
# the base every knob line starts from: the default PhysicsPreset's numbers, not a shipped
# preset (the presets are chosen from this plot, so they cannot define it)
BASE = PhysicsPreset(name="sweep")


def source_files(root: Path = ROOT) -> list[Path]:
    """The files whose contents the report depends on, in a fixed order."""
    files = {p for pattern in SOURCE_GLOBS for p in root.glob(pattern)}
    return sorted(files, key=lambda p: p.relative_to(root).as_posix())


def source_digest(root: Path = ROOT) -> str:
    """sha256 over the physics sources (each file's path and bytes) and the full sweep's
    settings."""
    h = hashlib.sha256()
    for path in source_files(root):
        h.update(path.relative_to(root).as_posix().encode() + b"\0")
        h.update(path.read_bytes() + b"\0")
    h.update(repr(FULL).encode())
    return h.hexdigest()


def recorded_digest(text: str) -> str | None:
    """The digest a report says it was made from (None: it records none)."""
    found = DIGEST_RE.search(text)
    return found.group(1) if found else None


@dataclass(frozen=True)
class Sweep:
    """The knob values, the reference ladders, the repeats, and how long scenarios run."""

    substeps: tuple[int, ...]  # asked for; the world may run more (reported as run)
    iterations: tuple[int, ...]
    spacings: tuple[float, ...]  # net mesh spacing (m); flags scale with it
    ladder: tuple[int, ...]  # springs substeps on the base mesh; the top rung is the reference
    reference_iterations: int
    mesh_ladder: tuple[float, ...]  # meshes at mesh_reference_substeps; the finest is the reference
    mesh_reference_substeps: int
    xpbd_ladder: tuple[int, ...]  # XPBD at reference_iterations, for the solvers' common limit
    repeats: int = 5  # timings per swept setting (median drawn, min-max as error bars)
    quick: bool = False  # scenarios run for their quick_seconds
    scenarios: tuple[str, ...] = tuple(S.SCENARIOS)
    mesh_scenarios: tuple[str, ...] = ("back_net_30",)  # with a mesh line and mesh ladder
    xpbd_scenarios: tuple[str, ...] = ("back_net_30",)  # with an XPBD ladder
    # the impact's sensitivity (`sensitivity`): each shot ladder's top `sensitivity_rungs`
    # rungs are run again with the aim moved by `aim_offset` (m) in `aim_samples` directions;
    # 0 samples: not measured
    aim_offset: float = 1e-4
    aim_samples: int = 0
    sensitivity_rungs: int = 1

    def values(self, knob: str) -> tuple[float, ...]:
        return {"substeps": self.substeps, "iterations": self.iterations,
                "mesh": self.spacings}[knob]

    def knobs(self, scenario: str) -> tuple[str, ...]:
        return KNOBS if scenario in self.mesh_scenarios else KNOBS[:2]


# about 15 minutes on the shared 2-core machine (the ladders are most of it), and about 5 more
# for the impact's sensitivity: 3 moved aims at each shot ladder's top rung, 9 runs of 1 s at
# 0.5-0.75 s a frame (the springs' 256 substeps, XPBD's 128)
FULL = Sweep(substeps=(4, 8, 16, 32), iterations=(1, 2, 4, 8, 16), spacings=(0.18, 0.12, 0.09),
             ladder=(16, 32, 64, 128, 256), reference_iterations=16,
             mesh_ladder=(0.12, 0.09, 0.06), mesh_reference_substeps=128,
             xpbd_ladder=(16, 32, 64, 128), repeats=5, aim_samples=3)
QUICK = Sweep(substeps=(4, 8), iterations=(1, 4), spacings=(0.18, 0.12), ladder=(8, 16, 32),
              reference_iterations=8, mesh_ladder=(0.12, 0.09), mesh_reference_substeps=16,
              xpbd_ladder=(8, 16), repeats=2, quick=True, aim_samples=2)


def setting(knob: str, value: float, solver: str, base: PhysicsPreset = BASE) -> PhysicsPreset:
    """The base with one knob changed, under one solver."""
    preset = base.with_changes(solver=solver)
    if knob == "mesh":
        return S.mesh_preset(preset, float(value))
    if knob == "iterations":  # the net's rounds and the flags' together
        return preset.with_changes(iterations=int(value), flag_iterations=int(value))
    return preset.with_changes(substeps=int(value))


def reference_preset(sweep: Sweep, substeps: int | None = None, solver: str = "springs",
                     base: PhysicsPreset = BASE) -> PhysicsPreset:
    """A rung of the time ladder (default: its top, the time reference): the base mesh, many
    substeps and iterations. The substeps and iterations lines are measured against the top."""
    n = sweep.ladder[-1] if substeps is None else substeps
    # tolerances 0: every round runs, and the bound's extra rounds go on until no spring is
    # over its limit (or hit the caps). The game's tolerances (0.1%, 0.4% of a spring's rest
    # length) are decisions that do not shrink with the time step: with them, the net in wind
    # differed by 0.7 mm RMS between every two rungs (16 to 256 substeps), without them by
    # 0.71, 0.37, 0.22, 0.10 mm, halving with each doubling (first order)
    return base.with_changes(solver=solver, substeps=n, iterations=sweep.reference_iterations,
                             flag_iterations=sweep.reference_iterations,
                             constraint_tolerance=0.0, strain_tolerance=0.0,
                             max_substeps=max(base.max_substeps, 2 * n))


def mesh_reference_preset(sweep: Sweep, spacing: float | None = None,
                          base: PhysicsPreset = BASE) -> PhysicsPreset:
    """A rung of the mesh ladder (default: the finest, the mesh reference)."""
    preset = reference_preset(sweep, sweep.mesh_reference_substeps, base=base)
    return S.mesh_preset(preset, sweep.mesh_ladder[-1] if spacing is None else spacing)


def is_finest(sweep: Sweep) -> bool:
    """Each reference is at least as fine as every setting measured against it, on every knob."""
    return (sweep.ladder[-1] >= max(sweep.substeps)
            and sweep.reference_iterations >= max(sweep.iterations)
            and sweep.mesh_ladder[-1] <= min(sweep.spacings)
            and sweep.mesh_reference_substeps >= max(sweep.substeps)
            and list(sweep.ladder) == sorted(sweep.ladder)
            and list(sweep.mesh_ladder) == sorted(sweep.mesh_ladder, reverse=True))


def timed(name: str, preset: PhysicsPreset, seconds: float, repeats: int) -> dict:
    """Run a scenario `repeats` times: the first run's state, every run's ms per frame.

    The runs must agree bit for bit (physics is deterministic); `deterministic` says so."""
    first = S.run(name, preset, seconds)
    ms = [first.ms_per_frame]
    same = True
    for _ in range(repeats - 1):
        again = S.run(name, preset, seconds)
        ms.append(again.ms_per_frame)
        same = same and again.fingerprint == first.fingerprint
    return dict(run=first, ms=ms, deterministic=same)


def measured(got: dict, against: S.Run) -> dict:
    """A timed setting's errors against a reference, its median ms and the repeats' range."""
    ms = got["ms"]
    return dict(S.compare(got["run"], against), ms_per_frame=statistics.median(ms),
                ms_min=min(ms), ms_max=max(ms), ms_repeats=list(ms),
                deterministic=got["deterministic"])


# --- the impact's sensitivity -------------------------------------------------------------------

SHOT_QUANTITIES = ("ball_depth", "net_bulge")  # what a shot measures (S.Run attributes, m)


def aim_shifts(offset: float, samples: int) -> list[tuple[float, float]]:
    """`samples` moves of the aim on the goal plane, each exactly `offset` long, spread evenly
    round a circle (the first along +x): no direction is favoured, and every run is moved as
    far as the offset says."""
    return [(offset * math.cos(2.0 * math.pi * k / samples),
             offset * math.sin(2.0 * math.pi * k / samples)) for k in range(samples)]


def sensitivity(name: str, preset: PhysicsPreset, seconds: float, base: S.Run,
                sweep: Sweep, progress=None) -> dict:
    """One rung's sensitivity floor: the shot run again with its aim moved by sweep.aim_offset
    in sweep.aim_samples directions (aim_shifts); with the rung's own run (`base`, aim as
    given) that is aim_samples + 1 samples of each quantity. Their spread (max - min) is what
    no time step can resolve: the impact turns a 0.1 mm change in where the ball arrives into
    centimetres; their mean is the ensemble's."""
    say = progress or (lambda text: None)
    runs = [base]
    for k, shift in enumerate(aim_shifts(sweep.aim_offset, sweep.aim_samples)):
        say(f"{name}: sensitivity, {preset.solver} {preset.substeps} substeps, aim moved "
            f"{k + 1}/{sweep.aim_samples}")
        runs.append(S.run(name, preset, seconds, aim_shift=shift))
    out: dict = dict(substeps=preset.substeps, solver=preset.solver,
                     aim_offset_m=sweep.aim_offset, samples=len(runs),
                     tunnelled=any(r.tunnelled for r in runs))
    for q in SHOT_QUANTITIES:
        values = [float(getattr(r, q)) for r in runs]
        out[f"{q}_values_m"] = values
        out[f"{q}_floor_m"] = max(values) - min(values)
        out[f"{q}_mean_m"] = statistics.fmean(values)
        out[f"{q}_std_m"] = statistics.stdev(values) if len(values) > 1 else math.nan
    return out


def ladder_sensitivity(name: str, runs: dict, order: tuple, solver: str, sweep: Sweep,
                       seconds: float, progress=None) -> list[dict]:
    """The sensitivity of a shot ladder's top sweep.sensitivity_rungs rungs (lowest first,
    the top rung last); empty when the sweep measures none."""
    if sweep.aim_samples < 1 or S.SCENARIOS[name].shot is None:
        return []
    top = order[-max(1, sweep.sensitivity_rungs):]
    return [sensitivity(name, reference_preset(sweep, n, solver), seconds, runs[n], sweep,
                        progress) for n in top]


def run_sweep(sweep: Sweep, progress=None, include_presets: bool = True,
              knobs: bool = True) -> dict:
    """The reference ladders, every knob line under every solver for every scenario, and the
    shipped presets (`knobs=False`: the ladders alone, to study a reference)."""
    results: dict = {"scenarios": {}, "presets": {}}
    say = progress or (lambda text: None)
    cache: dict[tuple[str, PhysicsPreset], dict] = {}
    plain: dict[tuple[str, PhysicsPreset], S.Run] = {}

    def once(name: str, preset: PhysicsPreset, seconds: float) -> S.Run:
        if (name, preset) not in plain:
            plain[(name, preset)] = S.run(name, preset, seconds)
        return plain[(name, preset)]

    for name in sweep.scenarios:
        scenario = S.SCENARIOS[name]
        seconds = scenario.quick_seconds if sweep.quick else scenario.seconds
        key = scenario.error_key
        entry: dict = dict(title=scenario.title, seconds=seconds, error_key=key,
                           ladder=[], xpbd_ladder=[], mesh_ladder=[],
                           sensitivity={"springs": [], "xpbd": []})
        if name == "spring":  # the exact solution is the reference
            ref_run = mesh_ref_run = S.run(name, reference_preset(sweep), seconds)
            entry["reference_uncertainty"] = 0.0
        else:
            rungs = {}
            for n in sweep.ladder:
                say(f"{name}: reference ladder, springs {n} substeps")
                rungs[n] = once(name, reference_preset(sweep, n), seconds)
            ref_run = rungs[sweep.ladder[-1]]
            entry["ladder"] = ladder_rows(rungs, ref_run, sweep.ladder)
            entry["sensitivity"]["springs"] = ladder_sensitivity(
                name, rungs, sweep.ladder, "springs", sweep, seconds, say)
            if name in sweep.xpbd_scenarios:
                xr = {}
                for n in sweep.xpbd_ladder:
                    say(f"{name}: XPBD ladder, {n} substeps")
                    xr[n] = once(name, reference_preset(sweep, n, "xpbd"), seconds)
                entry["xpbd_ladder"] = ladder_rows(xr, ref_run, sweep.xpbd_ladder)
                entry["sensitivity"]["xpbd"] = ladder_sensitivity(
                    name, xr, sweep.xpbd_ladder, "xpbd", sweep, seconds, say)
            entry.update(uncertainty(entry))
            mesh_ref_run = ref_run
            if name in sweep.mesh_scenarios:
                mr = {}
                for h in sweep.mesh_ladder:
                    say(f"{name}: mesh ladder, h = {h:g} m")
                    mr[h] = once(name, mesh_reference_preset(sweep, h), seconds)
                mesh_ref_run = mr[sweep.mesh_ladder[-1]]
                entry["mesh_ladder"] = ladder_rows(mr, mesh_ref_run, sweep.mesh_ladder,
                                                   label="spacing")
                entry["mesh_error"] = entry["mesh_ladder"][0]["error"]
        entry["reference"] = S.compare(ref_run, ref_run)  # zeros (the spring's: vs exact)
        points = []
        for solver in SOLVERS if knobs else ():
            for knob in sweep.knobs(name):
                for value in sweep.values(knob):
                    preset = setting(knob, value, solver)
                    if (name, preset) not in cache:
                        say(f"{name}: {solver} {knob}={value} x{sweep.repeats}")
                        cache[(name, preset)] = timed(name, preset, seconds, sweep.repeats)
                    got = cache[(name, preset)]
                    against = mesh_ref_run if knob == "mesh" else ref_run
                    points.append(dict(solver=solver, knob=knob, value=value,
                                       **measured(got, against)))
        entry["points"] = points
        entry["presets"] = {}
        if include_presets and knobs:
            for pname, preset in PRESETS.items():
                say(f"{name}: preset {pname} x{sweep.repeats}")
                got = timed(name, preset, seconds, sweep.repeats)
                against = ref_run if preset.net_spacing == BASE.net_spacing else mesh_ref_run
                entry["presets"][pname] = measured(got, against)
        results["scenarios"][name] = entry
    results["presets"] = {n: dict(solver=p.solver, substeps=p.substeps,
                                  iterations=p.iterations, net_spacing=p.net_spacing,
                                  flag_cells=list(p.flag_cells), why=p.why)
                          for n, p in PRESETS.items()}
    if include_presets and knobs:
        results["play_checks"] = {}
        for label, preset in P.settings().items():
            say(f"play checks: {label}")
            results["play_checks"][label] = P.run_checks(preset)
    results["default_preset"] = DEFAULT_PRESET
    results["pareto"] = match_front(results)
    results["agreement"] = solver_agreement(results)
    return results


def run_sensitivity(sweep: Sweep, progress=None) -> dict:
    """The shots' sensitivity alone: each shot ladder's top sweep.sensitivity_rungs rungs, run
    as given and with the aim moved (no lower rungs, knobs or presets). Its `ladder` rows are
    those rungs only, so their gaps are the full ladder's last ones."""
    say = progress or (lambda text: None)
    results: dict = {"scenarios": {}, "sweep": asdict(sweep)}
    for name in sweep.scenarios:
        scenario = S.SCENARIOS[name]
        if scenario.shot is None:
            continue
        seconds = scenario.quick_seconds if sweep.quick else scenario.seconds
        entry: dict = dict(title=scenario.title, seconds=seconds, error_key=scenario.error_key,
                           sensitivity={})
        ladders = [("springs", sweep.ladder, "ladder")]
        if name in sweep.xpbd_scenarios:
            ladders.append(("xpbd", sweep.xpbd_ladder, "xpbd_ladder"))
        for solver, order, field in ladders:
            top = order[-max(1, sweep.sensitivity_rungs):]
            runs = {}
            for n in top:
                say(f"{name}: {solver} {n} substeps, aim as given")
                runs[n] = S.run(name, reference_preset(sweep, n, solver), seconds)
            entry[field] = ladder_rows(runs, runs[top[-1]], top)
            entry["sensitivity"][solver] = ladder_sensitivity(name, runs, top, solver, sweep,
                                                              seconds, say)
        results["scenarios"][name] = entry
    return results


def sensitivity_report(results: dict) -> list[str]:
    """--sensitivity's printout: per shot, the floors measured and each ladder's verdict."""
    lines: list[str] = []
    for name, sc in results["scenarios"].items():
        lines += ["", f"**{name}** ({sc['title']})"] + sensitivity_lines(sc)
        for solver, field in (("springs", "ladder"), ("xpbd", "xpbd_ladder")):
            rows = sc.get(field, [])
            if len(rows) >= 3:
                what = {"springs": "The springs' top rungs", "xpbd": "XPBD's top rungs"}
                lines += ["", shot_verdict(rows, sc["error_key"], what[solver],
                                           sc["sensitivity"][solver])]
            elif rows:
                lines += ["", f"{solver}: {len(rows)} rung(s): the verdict needs the last two "
                          "gaps (--rungs 3)."]
    return lines


def floor_of(sc: dict, solver: str, quantity: str) -> float:
    """A shot ladder's sensitivity floor for `quantity` ("ball_depth", "net_bulge", or an
    error key naming one): the spread measured at its top rung (NaN: not measured)."""
    rows = sc.get("sensitivity", {}).get(solver, [])
    q = quantity.removesuffix("_error_m")
    if not rows or f"{q}_floor_m" not in rows[-1]:
        return math.nan
    return rows[-1][f"{q}_floor_m"]


def uncertainty(sc: dict) -> dict:
    """The time reference's own uncertainty, drawn on the work-precision plot: its ladder's
    last gap, or for a shot the larger of that and the sensitivity floor at the top rung
    (below either the reference cannot tell errors apart)."""
    gap = sc["ladder"][-2]["step"][sc["error_key"]]
    floor = floor_of(sc, "springs", sc["error_key"])
    both = max(gap, floor) if math.isfinite(floor) else gap
    return dict(reference_uncertainty=both, reference_last_gap=gap,
                reference_floor=floor)


def ladder_rows(runs: dict, reference: S.Run, order: tuple, label: str = "substeps") -> list:
    """One row per rung: its errors against the top rung (`error`), against the next rung up
    (`step`: how much one refinement still changes it), and its own depth and bulge."""
    rows = []
    for k, value in enumerate(order):
        run = runs[value]
        nxt = runs[order[k + 1]] if k + 1 < len(order) else run
        rows.append({label: value, "error": S.compare(run, reference),
                     "step": S.compare(run, nxt), "ms_per_frame": run.ms_per_frame,
                     "substeps_mean": run.substeps_mean, "ball_depth_m": run.ball_depth,
                     "net_bulge_m": run.net_bulge, "bound_rounds": run.bound_rounds,
                     "tunnelled": run.tunnelled})
    return rows


def solver_agreement(results: dict) -> list[dict]:
    """Per scenario with an XPBD ladder: the two solvers' finest ball depth and bulge, their
    gaps, and the mesh error (0.12 m against the finest mesh) they are judged against."""
    out = []
    for name, sc in results["scenarios"].items():
        if not sc["xpbd_ladder"] or not sc["ladder"]:
            continue
        springs, xp = sc["ladder"][-1], sc["xpbd_ladder"][-1]
        mesh = sc.get("mesh_error", {})
        row = dict(scenario=name, springs_substeps=springs["substeps"],
                   xpbd_substeps=xp["substeps"])
        for q in SHOT_QUANTITIES:
            gap = abs(springs[f"{q}_m"] - xp[f"{q}_m"])
            bound = mesh.get(f"{q}_error_m", math.nan)
            step = sc["xpbd_ladder"][-2]["step"].get(f"{q}_error_m", math.nan)
            # the larger of the two finest rungs' floors: each solver's value is known to
            # no better than its own (NaN: not measured)
            floors = [floor_of(sc, solver, q) for solver in SOLVERS]
            floor = max(floors) if all(math.isfinite(f) for f in floors) else math.nan
            row.update({f"{q}_springs_m": springs[f"{q}_m"], f"{q}_xpbd_m": xp[f"{q}_m"],
                        f"{q}_gap_m": gap, f"{q}_mesh_error_m": bound,
                        f"{q}_xpbd_last_step_m": step,
                        f"{q}_within_mesh_error": bool(gap <= bound),
                        f"{q}_floor_m": floor,
                        f"{q}_within_floor": bool(gap <= floor) if math.isfinite(floor)
                        else math.nan})
        out.append(row)
    return out


def match_front(results: dict) -> list[dict]:
    """The Pareto front on the everyday shot over the time-step knobs (all against the time
    reference), leaving out any setting that let a ball through the net (or went non-finite)
    in any scenario. The mesh line is left out: it is measured against another reference, and
    coarser nets than the regulation 0.12 m may not ship (issue 3)."""
    unsafe = {(p["solver"], p["knob"], p["value"])
              for sc in results["scenarios"].values() for p in sc["points"]
              if p["tunnelled"] or not p["finite"]
              or (p["knob"] == "mesh" and p["value"] > BASE.net_spacing + 1e-9)}
    points = results["scenarios"].get(PARETO_SCENARIO, {}).get("points", [])
    # one reference per front too: the mesh line's errors are against the mesh reference
    safe = [p for p in points if (p["solver"], p["knob"], p["value"]) not in unsafe
            and p["knob"] != "mesh"]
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


def ms_text(e: dict) -> str:
    """Median ms per frame and the repeats' range."""
    if "ms_min" not in e:
        return fmt(e.get("ms_per_frame", math.nan))
    return f"{fmt(e['ms_per_frame'])} ({fmt(e['ms_min'])}-{fmt(e['ms_max'])})"


COLUMNS = [("substeps_mean", "substeps/frame as run"),
           ("bound_rounds", "bound rounds/substep as run"),
           ("cloth_rms_m", "RMS cloth (m)"), ("ball_depth_m", "ball depth (m)"),
           ("ball_depth_error_m", "depth error (m)"), ("net_bulge_m", "bulge (m)"),
           ("net_bulge_error_m", "bulge error (m)"), ("ball_position_error_m", "ball pos (m)"),
           ("excess_strain", "strain > 1.1"),
           ("spring_error_m", "spring vs exact (m)"), ("energy_drift", "energy drift"),
           ("tunnelled", "tunnelled")]


AXIS_LABELS = {"spring_error_m": "largest |x - exact| (m)",
               "cloth_rms_m": "RMS node displacement error (m)",
               "ball_depth_error_m": "error in how deep the ball went (m)"}


# what was found out about a ladder that stalls (measured in issue 15's ladder work; the
# table above each says what this run gives)
LADDER_NOTES = {
    "top_corner_40": (
        "Why a shot's ladder is judged against a floor of its own (issue 15). The impact's "
        "outcome is ill-conditioned in where the ball arrives: the ball meets a lattice of "
        "point masses 0.12 m apart under a hard contact and a hard strain limit, and which "
        "masses it meets in which round decides the outcome at the centimetre level, while the "
        "rungs' paths are only 0.2-0.5 mm apart just before the impact (falling at first "
        "order). No time step resolves a shot below that, so this report measures the floor "
        "at each shot ladder's top rung (the aim moved 0.1 mm: the verdicts above) and judges "
        "the shot ladders against it as well as by the rule. (The corner shot touches no post: "
        "it strikes the pinned masses along the rear stanchion, which has no tube of its "
        "own.) Until this report the contact also had a term not consistent in the time step, "
        "and neither shot's springs ladder settled: it put each mass it found inside the ball "
        "at r + delta (delta 4 mm, the seed's gap) in every round; the next Provot pass pulled "
        "the mass back and, with its velocity correction, gave it about delta / dt toward the "
        "ball, which the next round's impulse handed to the ball (on the back-net shot the "
        "ball sprang back out of the net at 0.8, 2.6 and 5.9 m/s at 64, 128 and 256 "
        "substeps), and the taut net's wall stop let the corner shot keep 12 m/s along the "
        "rear netting. The gap is now min(delta, 16 g dt^2) (kernels.CONTACT_SKIN), which "
        "vanishes with the step, and the wall stop's friction is Coulomb's (docs/PHYSICS.md, "
        "\"The net keeps the ball\"). On the old contact, measured the same way, the corner's "
        "depth spread 0.0055, 0.0201 and 0.0277 m at 64, 128 and 256 substeps and its gaps "
        "were 0.247, 0.183, 0.00554 and 0.0281 m; the verdicts above are this run's."),
    "back_net_30": (
        "The back-net shot's deepest point is its first impact (about frame 29). Its gaps are "
        "judged by the rule and against its own sensitivity floor, measured at each ladder's "
        "top rung (above and below); top_corner_40 below says why a shot has a floor, and what "
        "the contact changed in issue 15. On the old contact (the seed's fixed 4 mm gap) the "
        "springs' depth fell by about 1 cm a doubling from 64 to 256 substeps (ensemble means "
        "over 4 moved aims 2.001, 1.997, 1.987 m) while the impact itself spread only 1-2 mm "
        "there: a time-step drift, the gap's pump, not the impact."),
    "flag_gust": (
        "What the flag's ladder measures: the node-by-node path over the flag's first second "
        "(scenarios.Scenario.predictable), not over the whole run. A flag's flutter in a gust is "
        "chaotic: measured in issue 15 over 8 s at 16, 32, 64, 128, 256 and 512 substeps x 16, "
        "the gap between neighbouring rungs in 0.5 s windows halves with each doubling up to "
        "1 s (0-0.5 s: 3.7, 1.8, 0.9, 0.5, 0.2 mm; 0.5-1 s: 10.6, 5.0, 2.5, 1.4, 0.9 mm), slows "
        "down in 1-1.5 s (25, 13, 7.6, 4.9, 3.5 mm) and from 2 s on stays at 0.05-0.17 m at "
        "every time step, the size of the flutter itself (its RMS about the mean shape is "
        "0.11-0.12 m): a time-step change grows exponentially until the rungs are two "
        "different flutters. Over the whole run the pointwise gaps (0.035, 0.022, 0.022, "
        "0.030 m at 16-256 in the report before this one) measured that, not a time-step "
        "error. The flutter's statistics were tried too and do not settle within a run's "
        "length: the time-averaged shape and the RMS flutter amplitude over 1-8 s differ "
        "between rungs by 5-13 mm with no trend from 16 to 512 substeps (flutter RMS 0.112, "
        "0.121, 0.115, 0.118, 0.111, 0.107 m), which is a 7 s window's sampling noise, not "
        "the time step. Up to 1 s the path is a convergent quantity and is what this ladder "
        "and the flag's errors below measure; the max strain and the timings are still over "
        "the whole run."),
}
MESH_NOTE = (
    "The mesh rungs run at the same substeps; a finer mesh has a shorter stability bound "
    "(dt goes with h) and more nodes under the ball, and whether the finest mesh is converged "
    "in time at this many substeps was not measured (a rung there costs seconds a frame on "
    "this machine). So the mesh error below is an estimate from a ladder that does not settle.")
STALLED = 0.8  # a last gap above this share of the one before it has stopped falling
# a ladder whose last two gaps are both under this share of its cloth's mesh spacing has
# settled, whatever their order: the mesh resolves a node's place to no better than a share
# of h (the 0.12 m mesh against the finest misses the bulge by centimetres), so time steps
# that agree to 1% of h agree for every use the report makes of them
SETTLE_SHARE = 0.01


def settle_tolerance(name: str, base: PhysicsPreset = BASE) -> float:
    """The absolute floor under which a ladder's gaps count as settled (m): SETTLE_SHARE of
    the spacing of the cloth the scenario measures (the net's, or the flag's cells)."""
    scenario = S.SCENARIOS[name]
    if scenario.net:
        spacing = base.net_spacing
    else:
        spacing = min(base.flag_size[0] / base.flag_cells[0],
                      base.flag_size[1] / base.flag_cells[1])
    return SETTLE_SHARE * spacing


def settles(rows: list[dict], key: str, tolerance: float = 0.0) -> bool:
    """The ladder settles when its last gap (top two rungs) is smaller than every gap below it
    (still falling), or when its last two gaps are both under `tolerance` (converged below
    what the mesh resolves: gaps that small may come in any order, rounding and the solver's
    own early stops decide it)."""
    steps = [r["step"][key] for r in rows[:-1]]
    if len(steps) < 2:
        return False
    return (all(steps[-1] < s for s in steps[:-1])
            or all(s <= tolerance for s in steps[-2:]))


def settles_within(rows: list[dict], key: str, floor: float) -> bool:
    """A shot ladder settles within its sensitivity floor when its last two gaps (the top rung
    to the one below, and that to the one below it) are both at most `floor`, the spread a
    0.1 mm move of the aim gives at the top rung: the time step then changes the shot no more
    than where the ball arrives does, which no time step resolves. Two gaps, so that one
    rung that happens to land near its neighbour does not pass (as in `settles`)."""
    steps = [r["step"][key] for r in rows[:-1]]
    return (len(steps) >= 2 and math.isfinite(floor)
            and all(s <= floor for s in steps[-2:]))


def floor_text(row: dict, quantity: str = "ball_depth") -> str:
    """How a floor was measured, in words: the rung, the samples and the aim's moves."""
    values = ", ".join(f"{v:.4f}" for v in row[f"{quantity}_values_m"])
    return (f"{fmt(row[f'{quantity}_floor_m'])} m (max - min of {row['samples']} runs at "
            f"{row['substeps']} substeps: the aim as given and moved "
            f"{row['aim_offset_m'] * 1e3:g} mm in {row['samples'] - 1} directions "
            f"{360 / max(1, row['samples'] - 1):g} degrees apart; {values} m; standard "
            f"deviation {fmt(row[f'{quantity}_std_m'])} m)")


def shot_verdict(rows: list[dict], key: str, what: str, floor_rows: list[dict]) -> str:
    """A shot ladder's verdict against its measured sensitivity floor (the top rung's)."""
    if not floor_rows:
        return ""
    q = key.removesuffix("_error_m")
    floor = floor_rows[-1][f"{q}_floor_m"]
    last = [r["step"][key] for r in rows[:-1]][-2:]
    gaps = ", ".join(fmt(g) for g in last)
    head = (f"{what} against the impact's sensitivity: the floor is "
            f"{floor_text(floor_rows[-1], q)}.")
    std = floor_rows[-1][f"{q}_std_m"]
    if math.isfinite(std) and std > 0:  # how the gaps read as noise, beside the rule
        head += (" In standard deviations of the difference of two such runs (std x sqrt 2) "
                 "the last gaps are " + ", ".join(f"{g / (std * math.sqrt(2.0)):.1f}"
                                                  for g in last) + ".")
    if settles_within(rows, key, floor):
        moved = floor_rows[-1]["aim_offset_m"] * 1e3
        return (f"{head} Settles within the floor: **yes** (the last two gaps, {gaps} m, are "
                f"both within it: the time step changes the depth no more than a {moved:g} mm "
                "move of the aim does, so the top rung is converged as far as the impact can "
                f"be known, to about {fmt(max(floor, last[-1]))} m).")
    if len(last) < 2:
        return (f"{head} Settles within the floor: **no** (one gap, {gaps} m, is not two: the "
                "rule asks for the last two).")
    over = max(last) - floor
    return (f"{head} Settles within the floor: **no** (the last two gaps are {gaps} m; the "
            f"larger is over the floor by {fmt(over)} m, {over / floor:.0%} of it): the time "
            f"step still changes the depth by more than the {floor_rows[-1]['samples']} runs' "
            "spread.")


def ladder_verdict(rows: list[dict], key: str, what: str, tolerance: float = 0.0) -> str:
    steps = ", ".join(fmt(r["step"][key]) for r in rows[:-1])
    gaps = [r["step"][key] for r in rows[:-1]]
    if len(gaps) >= 2 and all(g <= tolerance for g in gaps[-2:]):
        return (f"{what} settles: yes, below the tolerance (gaps up the ladder {steps} m; the "
                f"last two are under {fmt(tolerance)} m, {SETTLE_SHARE:.0%} of the mesh "
                "spacing, so their order says nothing).")
    if settles(rows, key, tolerance):
        ratio = gaps[-1] / gaps[-2] if gaps[-2] > 0 else 0.0
        if ratio > STALLED:  # smaller than every gap before, but hardly smaller than the last
            return (f"{what} settles: yes by the rule, barely (gaps up the ladder {steps} m): "
                    f"the last gap is {ratio:.0%} of the one before, so the gaps have stopped "
                    "falling there and the top rung is known to about that last gap, not "
                    "better.")
        return f"{what} settles: yes (gaps up the ladder {steps} m)."
    return (f"{what} settles: **no** (gaps up the ladder {steps} m): its top rung is not shown "
            "converged; errors against it below those gaps are not resolved.")


def ladder_table(rows: list[dict], key: str, label: str, solver: str) -> list[str]:
    lines = [f"| {solver} {label} | ms/frame | substeps/frame as run | ball depth (m) | "
             f"bulge (m) | {key} vs top rung | {key} vs next rung |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        value = r[label]
        lines.append(f"| {value:g} | {fmt(r['ms_per_frame'])} | {fmt(r['substeps_mean'])} | "
                     f"{fmt(r['ball_depth_m'], 4)} | {fmt(r['net_bulge_m'], 4)} | "
                     f"{fmt(r['error'][key])} | "
                     f"{fmt(r['step'][key]) if r is not rows[-1] else '(top)'} |")
    return lines


def markdown(results: dict, sweep: Sweep, elapsed: float, plot_note: str,
             digest: str | None = None) -> str:
    """The Markdown report: how it was made, the references' convergence, the solvers'
    agreement, presets with reasons, one table per scenario."""
    ref = reference_preset(sweep)
    mref = mesh_reference_preset(sweep)
    digest = digest or source_digest()
    files = ", ".join(f"`{g}`" for g in SOURCE_GLOBS)
    lines = [
        "# What accuracy costs: the work-precision sweep",
        "",
        f"Written by `{COMMAND}`{' --quick' if sweep.quick else ''}{partial_note(results, sweep)} "
        "(do not edit by hand: rerun "
        f"it; it rewrites this file, `accuracy.png` and `accuracy_reference.png`). Made from "
        f"physics sources digest `{digest}` (sha256 of {files}); "
        "tests/accuracy/test_report_fresh.py fails once they differ, naming the command. "
        f"This run took {elapsed:.0f} s ({results.get('cpu_seconds', math.nan):.0f} s of CPU; "
        f"load average {results.get('load', '?')}) on a 2-core machine shared with other work, "
        "so the milliseconds are noisy: every swept setting and preset is timed "
        f"{sweep.repeats} times (the table gives the median and the range; the plot draws the "
        "range as error bars). The errors are deterministic (the repeats agree bit for bit: "
        "column `deterministic`).",
        "",
        "## How",
        "",
        f"**References, one per axis.** Substeps and iterations are measured against the time "
        f"reference: the seed's springs on the game's {ref.net_spacing:g} m mesh at "
        f"{ref.substeps} substeps x {ref.iterations} iterations, the top of a ladder of "
        f"{', '.join(str(n) for n in sweep.ladder)} substeps. The mesh line is measured against "
        f"the mesh reference: a {mref.net_spacing:g} m mesh of the same material (node mass "
        f"goes with h^2 and EA with h) at {mref.substeps} x {mref.iterations}, the finest of "
        f"{', '.join(f'{h:g}' for h in sweep.mesh_ladder)} m. A different mesh is a different "
        "discretisation of the net, so the mesh line and the time lines sit on different axes "
        "of the plot. The mass on a spring is compared with its exact solution.",
        "",
        "**One start, rounds to convergence.** Every setting of one mesh and material starts "
        "from one resting shape (scenarios.start_shapes: the world's hung net, relaxed under "
        f"the springs at {S.RELAX_SUBSTEPS} x {S.RELAX_ITERATIONS}), whatever its solver, "
        "substeps and iterations. A slack net has many resting shapes and each stepping "
        "relaxes into its own (the 64- and 128-substep rungs' nets differed by up to 0.06 m, "
        "RMS 0.013 m, in the folds at the bottom corners; hung only, the corners slid "
        "0.08-0.17 m in the first second with no ball): runs that start apart stay apart at "
        "any time step, and no ladder could settle. The reference rungs run with the game's "
        "tolerances at 0 (every round runs; the bound's extra rounds go on until no spring is "
        "over its limit, or hit their caps): those tolerances (0.1% and 0.4% of a spring's "
        "rest length) are decisions that do not shrink with the time step, and kept a 0.7 mm "
        "RMS floor under every gap of the net-in-wind ladder. The swept settings and the "
        "presets run the game's tolerances, so their errors include what stopping early costs.",
        "",
        "**As run, not as asked.** The world adds substeps beyond the knob (the springs' "
        "stability bound, and no more than half a ball radius of travel per substep near the "
        "goal) and rounds beyond the iterations (constraint-only rounds until Provot's 10% bound "
        "holds, kernels.hold_bound): `substeps/frame as run` and `bound rounds/substep as run` "
        "are counted from the run (XPBD keeps no count of its passes: `-`). The knob values "
        f"start at {min(sweep.substeps)} substeps, below which the world's floor overrides them "
        "(2, 3 and 4 all ran the same 4.7 substeps).",
        "",
        "**Errors.** For the shots: how deep the ball went behind the line and the net's bulge "
        "(largest node displacement from rest), against the reference (the ball's later path "
        "in the net is chaotic and does not converge); for the net and flag the RMS distance "
        "between a node's displacement and the reference's nearest node's, every 0.1 s (the "
        "flag's over its first second, where its chaotic flutter is still predictable: see "
        "flag_gust below); for "
        "the spring the largest error against its exact solution. `strain > 1.1`: the largest "
        "structural or shear strain beyond Provot's limit over the run; `energy drift`: "
        "(E_end - E_0) / E_0 of the undamped spring (XPBD's is backward Euler's "
        "(1 + h^2 w^2)^-N: an implicit step's damping, tests/accuracy/test_xpbd.py); "
        "`tunnelled`: the ball crossed into the goal and ended outside the net.",
        "",
        f"![work-precision plot](accuracy.png) {plot_note}",
        "",
        "## The references converge",
        "",
        "![the references' convergence](accuracy_reference.png)",
        "",
        "Each rung's error against the top rung, and against the next rung up (what one more "
        "doubling still changes): when that falls rung by rung the ladder settles, and the "
        "last gap is the reference's own uncertainty, drawn as the dotted grey line on the "
        "work-precision plot (errors below it are not resolved). One rule for every ladder "
        "(time and mesh, both solvers): it settles when its last gap is smaller than every gap "
        "before it (still falling), or when its last two gaps are both under "
        f"{SETTLE_SHARE:.0%} of the measured cloth's mesh spacing "
        f"({fmt(SETTLE_SHARE * BASE.net_spacing)} m on the net, "
        f"{fmt(settle_tolerance('flag_gust'))} m on the flag). Below that floor the gaps are "
        "rounding and the solvers' own stopping, "
        "and may come in any order, while the mesh itself resolves a node's place to no better "
        "than centimetres (the mesh error below); two gaps are asked for, so that one rung "
        "that happens to land near its neighbour does not pass. Where a ladder does not "
        "settle, the report says so.",
        "",
        "**The shots: judged against their own sensitivity, measured.** A shot's depth and "
        "bulge are ill-conditioned in where the ball arrives (top_corner_40 below says why), "
        "so no time step resolves them below a floor of their own, and a shot ladder's gaps "
        "below it measure the impact, not the time step. The report measures that floor: at "
        "each shot ladder's top rung the same shot is run again with its aim moved on the "
        f"goal plane by {sweep.aim_offset * 1e3:g} mm in {sweep.aim_samples} directions "
        f"{360 / max(1, sweep.aim_samples):g} degrees apart (accuracy.aim_shifts); with the "
        f"rung's own run that is {sweep.aim_samples + 1} samples, and the floor is their spread "
        f"(max - min; the standard deviation is given beside it). {sweep.aim_offset * 1e3:g} mm "
        "is less than the 0.2-0.5 mm the rungs' own paths are apart just before the impact, "
        "so the floor does not overstate what a time step's change does to the arrival; the "
        "sample count is what the budget allows (the springs' 256-substep rung costs 0.5-0.75 "
        "s a frame: the moved aims add about 5 minutes to this run). A shot ladder settles "
        "within the floor when its last two gaps are both at most the floor "
        "(accuracy.settles_within): the time step then changes the shot no more than a move "
        "of the aim too small to see does. The rule above is still applied to the shot "
        "ladders and its verdict printed beside the new one; the mesh ladder, whose finest "
        "rung costs seconds a frame, is judged by the rule above alone. For the shots the "
        "reference uncertainty drawn on the work-precision plot is the larger of the "
        "springs' last gap and their floor.",
    ]
    for name, sc in results["scenarios"].items():
        if not sc["ladder"]:
            continue
        key = sc["error_key"]
        floor = sc.get("reference_floor", math.nan)
        how = (f" ({key}: the larger of the last gap, {fmt(sc['reference_last_gap'])} m, and "
               f"the sensitivity floor at the top rung, {fmt(floor)} m)"
               if math.isfinite(floor) else f" ({key})")
        lines += ["", f"**{name}** ({sc['title']}): reference uncertainty "
                  f"{fmt(sc['reference_uncertainty'])}{how}.", ""]
        lines += ladder_table(sc["ladder"], key, "substeps", "springs")
        tol = settle_tolerance(name)
        sens = sc.get("sensitivity", {})
        lines += ["", ladder_verdict(sc["ladder"], key, "The springs' time ladder", tol)]
        if sens.get("springs"):
            lines += ["", shot_verdict(sc["ladder"], key, "The springs' time ladder",
                                       sens["springs"])]
        if name in LADDER_NOTES:
            lines += ["", LADDER_NOTES[name]]
        if sc["xpbd_ladder"]:
            lines += [""] + ladder_table(sc["xpbd_ladder"], key, "substeps", "xpbd")
            lines += ["", ladder_verdict(sc["xpbd_ladder"], key, "XPBD's time ladder", tol)]
            if sens.get("xpbd"):
                lines += ["", shot_verdict(sc["xpbd_ladder"], key, "XPBD's time ladder",
                                           sens["xpbd"])]
        lines += sensitivity_lines(sc)
        if sc["mesh_ladder"]:
            lines += ["", f"Mesh ladder at {mref.substeps} x {mref.iterations}, each against "
                      f"the {mref.net_spacing:g} m mesh:", ""]
            lines += ladder_table(sc["mesh_ladder"], key, "spacing", "springs")
            lines += ["", ladder_verdict(sc["mesh_ladder"], key, "The mesh ladder", tol)]
            if not settles(sc["mesh_ladder"], key, tol):
                lines += ["", MESH_NOTE]
    lines += agreement_lines(results)
    lines += ["", "## Presets (game/physics/presets.py)", "",
              f"Default: `{results.get('default_preset', DEFAULT_PRESET)}`. Costs here are the "
              f"sweep's median ms per frame on `{PARETO_SCENARIO}` (net and ball only); "
              "`python -m game.bench physics` times the whole match (net, two flags, ball, "
              "keeper) and is the figure the 1.0 ms target is about (quoted in each `why`).",
              "", "| preset | solver | substeps | iterations | net mesh | flag cells | "
              f"ms/frame on {PARETO_SCENARIO} | depth error (m) | bulge error (m) | why |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    pareto_sc = results["scenarios"].get(PARETO_SCENARIO, {"presets": {}})
    for name, p in results["presets"].items():
        e = pareto_sc["presets"].get(name, {})
        cells = "x".join(str(c) for c in p.get("flag_cells", ()))
        lines.append(f"| {name} | {p['solver']} | {p['substeps']} | {p['iterations']} | "
                     f"{p['net_spacing']:g} m | {cells} | {ms_text(e) if e else '-'} | "
                     f"{fmt(e.get('ball_depth_error_m', math.nan))} | "
                     f"{fmt(e.get('net_bulge_error_m', math.nan))} | {p['why']} |")
    front = results.get("pareto", [])
    if front:
        key = S.SCENARIOS[PARETO_SCENARIO].error_key
        lines += ["", f"Pareto front on `{PARETO_SCENARIO}` (median ms, cheapest first; the "
                  "time-step lines, all against the time reference; settings that let a ball "
                  "through the net in any scenario left out, and the mesh line, which is "
                  "measured against another reference): " + "; ".join(
                      f"{p['solver']} {knob_label(p['knob'], p['value'])} "
                      f"({fmt(p['ms_per_frame'])} ms, {fmt(p[key])} m)" for p in front) + "."]
    lines += play_check_lines(results)
    for name, sc in results["scenarios"].items():
        lines += ["", f"## {name}: {sc['title']} ({sc['seconds']:g} s)", ""]
        head = ("| solver | setting | ms/frame (range) | "
                + " | ".join(t for _, t in COLUMNS) + " | deterministic |")
        lines += [head, "|" + "---|" * (len(COLUMNS) + 4)]
        rows = [("reference", "time", sc["reference"])]
        rows += [(p["solver"], knob_label(p["knob"], p["value"]), p) for p in sc["points"]]
        rows += [(f"preset {n}", "", e) for n, e in sc["presets"].items()]
        for solver, label, e in rows:
            lines.append(f"| {solver} | {label} | {ms_text(e)} | "
                         + " | ".join(fmt(e.get(k, math.nan)) for k, _ in COLUMNS)
                         + f" | {fmt(e.get('deterministic', math.nan))} |")
    return "\n".join(lines) + "\n"


def play_check_lines(results: dict) -> list[str]:
    """The presets and the default's other rounds against the game's play checks."""
    rows = results.get("play_checks")
    if not rows:
        return []
    fewest = P.fewest_rounds_passing(rows)
    default = PRESETS[results.get("default_preset", DEFAULT_PRESET)]
    pick = ("none of them passes every check" if fewest is None else
            f"the fewest rounds that pass every check at {default.substeps} substeps: "
            f"**{fewest}** (the default runs {default.iterations})")
    def shot(s) -> str:
        return f"{s.speed:g} m/s at ({s.aim_x:g}, {s.aim_y:g})"

    shots = ", ".join(shot(s) for s in P.PLAY_SHOTS)
    return ["", "## The presets against the game's play checks (game/bench/play_checks.py)",
            "",
            "The front above ranks settings on one shot against the converged reference. A "
            "preset must also do what a player sees, on the net a match builds (the match "
            f"scene's world, its net relaxed as a match relaxes it, no keeper, no wind): the "
            f"middle shot ({shot(P.MIDDLE)}) bulges the net at least {P.MIN_BULGE:g} m "
            f"(`bulge`) and ends at least {P.MIN_DEPTH:g} m behind the line after "
            f"{P.SECONDS:g} s (`deep`), every shot ({shots}) is a goal still behind the line "
            f"between the posts after {P.SECONDS:g} s (`kept`), and no net node sinks "
            f"{P.MAX_PENETRATION:g} m into the ball (`held`). Where a ball ends after the "
            "net has taken it is sensitive to the impact (see back_net_30's ladder below), so "
            "one setting's pass is one sample of it. Result: " + pick + ".", ""] + P.table(rows)


def sensitivity_lines(sc: dict) -> list[str]:
    """The shot's measured sensitivity, rung by rung: each quantity's spread and mean over the
    moved aims (and, over two or more rungs, how much the ensemble mean still changes)."""
    sens = sc.get("sensitivity", {})
    if not any(sens.get(solver) for solver in SOLVERS):
        return []
    lines = ["", "The impact's sensitivity, measured (the aim moved on the goal plane; each "
             "row's runs are the rung's own and the moved ones):", "",
             "| solver | substeps | runs | aim moved (mm) | ball depth spread (m) | "
             "ball depth std (m) | ball depth ensemble mean (m) | mean vs next rung (m) | "
             "bulge spread (m) | bulge ensemble mean (m) |", "|" + "---|" * 10]
    for solver in SOLVERS:
        rows = sens.get(solver, [])
        for k, r in enumerate(rows):
            nxt = (fmt(abs(rows[k + 1]["ball_depth_mean_m"] - r["ball_depth_mean_m"]))
                   if k + 1 < len(rows) else "(top)")
            lines.append(
                f"| {solver} | {r['substeps']} | {r['samples']} | {r['aim_offset_m'] * 1e3:g} | "
                f"{fmt(r['ball_depth_floor_m'])} | {fmt(r['ball_depth_std_m'])} | "
                f"{fmt(r['ball_depth_mean_m'], 4)} | {nxt} | {fmt(r['net_bulge_floor_m'])} | "
                f"{fmt(r['net_bulge_mean_m'], 4)} |")
    return lines


def partial_note(results: dict, sweep: Sweep) -> str:
    """What a partial run (--only, --ladders) left out, for the report's first line."""
    left = [n for n in S.SCENARIOS if n not in results["scenarios"]]
    swept = any(sc["points"] for sc in results["scenarios"].values())
    parts = ([f"without {', '.join(left)}"] if left and sweep.scenarios != FULL.scenarios
             else []) + ([] if swept or not results["scenarios"] else ["the ladders alone"])
    return f" (a partial run: {'; '.join(parts)})" if parts else ""


def agreement_lines(results: dict) -> list[str]:
    rows = results.get("agreement", [])
    if not rows:
        return []
    lines = ["", "## Do XPBD and the springs converge to the same net?", "",
             "Each solver's finest rung (iterations as the references') against the other's, "
             "judged against the mesh error (the 0.12 m mesh against the finest mesh, both "
             "converged in time) and against the impact's sensitivity floor (the larger of the "
             "two finest rungs' spreads over moved aims, measured above): a gap within the "
             "mesh error means the two solvers agree as well as the mesh lets anything be "
             "known, and a gap within the floor that they agree as well as the impact can be "
             "known (no time step resolves a shot below it).", "",
             "| scenario | quantity | springs (m) | xpbd (m) | gap (m) | mesh error (m) | "
             "xpbd's last step (m) | within the mesh error | sensitivity floor (m) | "
             "within the floor |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        for q, title in (("ball_depth", "ball depth"), ("net_bulge", "net bulge")):
            lines.append(
                f"| {r['scenario']} | {title} ({r['springs_substeps']} / {r['xpbd_substeps']} "
                f"substeps) | {fmt(r[f'{q}_springs_m'], 4)} | {fmt(r[f'{q}_xpbd_m'], 4)} | "
                f"{fmt(r[f'{q}_gap_m'])} | {fmt(r[f'{q}_mesh_error_m'])} | "
                f"{fmt(r[f'{q}_xpbd_last_step_m'])} | {fmt(r[f'{q}_within_mesh_error'])} | "
                f"{fmt(r.get(f'{q}_floor_m', math.nan))} | "
                f"{fmt(r.get(f'{q}_within_floor', math.nan))} |")
    return lines


def _pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    return plt


COLOURS = {"substeps": "tab:blue", "iterations": "tab:orange", "mesh": "tab:green"}
STYLES = {"springs": "-", "xpbd": "--"}
MARKS = {"low": "v", "medium": "D", "high": "^"}


def as_run_label(p: dict) -> str:
    """What a point ran: substeps per frame, and the springs' rounds (asked + bound rounds)."""
    if p["knob"] == "iterations":
        extra = p.get("bound_rounds", math.nan)
        return f"{int(p['value'])}" + (f"+{extra:.1f}" if math.isfinite(extra) else "")
    if p["knob"] == "mesh":
        return f"{p['value']:g}"
    return f"{p['substeps_mean']:.1f}"


def plot(results: dict, path: Path) -> str:
    """The work-precision plot; returns a note (what was drawn, or why it was skipped)."""
    plt = _pyplot()
    if plt is None:
        return "(plot skipped: matplotlib is not installed; `pip install .[plot]`)"
    axes_spec = []  # (scenario, knobs on this axis, title)
    for name, sc in results["scenarios"].items():
        knobs = sorted({p["knob"] for p in sc["points"]} - {"mesh"}, key=KNOBS.index)
        axes_spec.append((name, knobs, f"{sc['title']}\n(time steps: vs the time reference)"))
        if any(p["knob"] == "mesh" for p in sc["points"]):
            axes_spec.append((name, ["mesh"], f"{sc['title']}\n(mesh: vs the mesh reference)"))
    cols = 3
    rows = math.ceil((len(axes_spec) + 1) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.4 * cols, 4.4 * rows), squeeze=False)
    flat = axes.ravel()
    for ax, (name, knobs, title) in zip(flat, axes_spec, strict=False):
        sc = results["scenarios"][name]
        key = sc["error_key"]
        for solver in SOLVERS:
            for knob in knobs:
                pts = [p for p in sc["points"] if p["solver"] == solver and p["knob"] == knob
                       and math.isfinite(p[key]) and p[key] > 0]
                if not pts:
                    continue
                xs = [p["ms_per_frame"] for p in pts]
                err = [[p["ms_per_frame"] - p.get("ms_min", p["ms_per_frame"]) for p in pts],
                       [p.get("ms_max", p["ms_per_frame"]) - p["ms_per_frame"] for p in pts]]
                ax.errorbar(xs, [p[key] for p in pts], xerr=err, fmt=STYLES[solver],
                            marker="o", ms=3, color=COLOURS[knob], capsize=2, elinewidth=0.8,
                            label=f"{knob} ({solver})")
                for p in pts:
                    ax.annotate(as_run_label(p), (p["ms_per_frame"], p[key]), fontsize=6,
                                xytext=(3, 3), textcoords="offset points")
                through = [p for p in pts if p["tunnelled"]]
                if through:
                    ax.plot([p["ms_per_frame"] for p in through], [p[key] for p in through],
                            "x", color="red", ms=8, mew=2)
        if "mesh" not in knobs:
            for pname, e in sc["presets"].items():
                if math.isfinite(e[key]) and e[key] > 0:
                    ax.errorbar(e["ms_per_frame"], e[key],
                                xerr=[[e["ms_per_frame"] - e["ms_min"]],
                                      [e["ms_max"] - e["ms_per_frame"]]],
                                fmt=MARKS.get(pname, "*"), color="black", ms=7, capsize=2,
                                label=f"preset {pname}")
            band = sc.get("reference_uncertainty", 0.0)
            if band and math.isfinite(band) and band > 0:
                ax.axhline(band, color="0.5", ls=":", lw=1.5, zorder=0,
                           label="reference uncertainty (errors below: unresolved)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("physics ms per 60 Hz frame (median, range of repeats)")
        ax.set_ylabel(AXIS_LABELS[key])
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = {}, {}
    for ax in flat[:len(axes_spec)]:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=False):
            handles.setdefault(lab, h)
    for ax in flat[len(axes_spec):]:
        ax.axis("off")
    flat[len(axes_spec)].legend(list(handles.values()), list(handles), loc="center",
                                fontsize=8)
    del labels
    fig.suptitle("Work-precision: error against physics time (solid springs, dashed XPBD; "
                 "point labels: substeps per frame as run, or iterations + bound rounds per "
                 "substep as run; red x: the ball went through the net)", fontsize=9)
    fig.tight_layout()
    save(fig, path, plt)
    return ""


def plot_reference(results: dict, path: Path) -> str:
    """The references' own convergence: depth and bulge up the ladders, and each scenario's
    self-convergence (error against the top rung and against the next rung)."""
    plt = _pyplot()
    if plt is None:
        return "(plot skipped: matplotlib is not installed)"
    shots = [(n, sc) for n, sc in results["scenarios"].items()
             if sc["ladder"] and math.isfinite(sc["ladder"][-1]["ball_depth_m"])]
    panels = [(n, sc, q) for n, sc in shots for q in ("ball_depth_m", "net_bulge_m")]
    cols = 3
    rows = math.ceil((len(panels) + 2) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.4 * cols, 4.2 * rows), squeeze=False)
    flat = axes.ravel()
    titles = {"ball_depth_m": "ball depth behind the line (m)",
              "net_bulge_m": "net bulge, largest displacement (m)"}
    for ax, (name, sc, q) in zip(flat, panels, strict=False):
        for rows_, label, style in ((sc["ladder"], "springs, 0.12 m", "o-"),
                                    (sc["xpbd_ladder"], "xpbd, 0.12 m", "s--")):
            if rows_:
                ax.plot([r["substeps"] for r in rows_], [r[q] for r in rows_], style, ms=4,
                        label=label)
        for solver, colour in (("springs", "0.2"), ("xpbd", "0.55")):
            rows_ = sc.get("sensitivity", {}).get(solver, [])
            if rows_:  # the spread over moved aims: what no time step resolves
                q_ = q.removesuffix("_m")
                lows = [min(r[f"{q_}_values_m"]) for r in rows_]
                highs = [max(r[f"{q_}_values_m"]) for r in rows_]
                means = [r[f"{q_}_mean_m"] for r in rows_]
                ax.errorbar([r["substeps"] for r in rows_], means,
                            yerr=[[m - lo for m, lo in zip(means, lows, strict=True)],
                                  [hi - m for m, hi in zip(means, highs, strict=True)]],
                            fmt="_", ms=10, color=colour, capsize=4,
                            label=f"{solver}: mean and spread over the aim moved "
                                  f"{rows_[0]['aim_offset_m'] * 1e3:g} mm")
        for r in sc["mesh_ladder"][1:]:
            ax.plot(r["substeps_mean"], r[q], "^", ms=7,
                    label=f"springs, {r['spacing']:g} m mesh")
        ax.set_xscale("log")
        ax.set_xlabel("substeps per frame (as run)")
        ax.set_ylabel(titles[q])
        ax.set_title(f"{name}: {titles[q]}", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    ax = flat[len(panels)]
    for name, sc in results["scenarios"].items():
        if not sc["ladder"]:
            continue
        key = sc["error_key"]
        ladder = sc["ladder"][:-1]
        xs = [r["substeps"] for r in ladder]
        line = ax.plot(xs, [max(r["step"][key], 1e-9) for r in ladder], "o-", ms=4,
                       label=f"{name}: vs next rung")
        ax.plot(xs, [max(r["error"][key], 1e-9) for r in ladder], ":",
                color=line[0].get_color(), label=f"{name}: vs top rung")
        floor = floor_of(sc, "springs", key)
        if math.isfinite(floor) and floor > 0:  # a shot's gaps under it measure the impact
            ax.axhline(floor, color=line[0].get_color(), ls="--", lw=0.8,
                       label=f"{name}: sensitivity floor at the top rung")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("springs substeps per frame (0.12 m mesh)")
    ax.set_ylabel("each scenario's plotted error (m)")
    ax.set_title("the time ladder settles: what one more doubling changes", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=6)
    ax = flat[len(panels) + 1]
    for name, sc in results["scenarios"].items():
        if not sc["mesh_ladder"]:
            continue
        for q, style in (("ball_depth_m", "o-"), ("net_bulge_m", "s--")):
            ax.plot([r["spacing"] for r in sc["mesh_ladder"]],
                    [r[q] for r in sc["mesh_ladder"]], style, label=f"{name}: {titles[q]}")
    ax.invert_xaxis()
    ax.set_xlabel("net mesh spacing h (m), finer to the right")
    ax.set_ylabel("m")
    mesh_substeps = results.get("mesh_reference", {}).get("substeps", "?")
    ax.set_title(f"the mesh ladder (springs, {mesh_substeps} substeps per frame)", fontsize=8)
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    for ax in flat[len(panels) + 2:]:
        ax.axis("off")
    fig.suptitle("The references' convergence (springs and XPBD ladders, mesh ladder)",
                 fontsize=9)
    fig.tight_layout()
    save(fig, path, plt)
    return ""


def save(fig, path: Path, plt) -> None:
    from matplotlib.ticker import NullFormatter

    for ax in fig.axes:  # log axes: the decades only (minor labels overlapped)
        if ax.get_xscale() == "log":
            ax.xaxis.set_minor_formatter(NullFormatter())
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)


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


def write_outputs(results: dict, sweep: Sweep, elapsed: float, out: Path,
                  digest: str | None = None) -> tuple[str, str]:
    """Both plots and the Markdown report into `out`; returns (report text, plot note)."""
    out.mkdir(parents=True, exist_ok=True)
    note = plot(results, out / "accuracy.png")
    plot_reference(results, out / "accuracy_reference.png")
    text = markdown(results, sweep, elapsed, note, digest)
    write_text(out / "ACCURACY.md", text)
    return text, note


def replot(path: Path, out: Path | None) -> int:
    """Redraw report and plots from a saved `--json` run (no simulation). The report keeps the
    digest of the sources that run was made from."""
    try:
        results = restore(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError) as exc:
        print(f"{path}: cannot read a saved accuracy run ({exc})", file=sys.stderr)
        return 2
    sweep = QUICK if results.get("quick") else FULL
    out = out or (ROOT / ("out/accuracy_quick" if results.get("quick") else "docs"))
    results["pareto"] = match_front(results)  # what is derived is derived again
    results["agreement"] = solver_agreement(results)
    _, note = write_outputs(results, sweep, float(results.get("seconds", 0.0)), out,
                            results.get("digest"))
    print(f"wrote {out / 'ACCURACY.md'}" + (f"; {note}" if note else " and the plots"))
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m game.bench accuracy",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="a smaller sweep, a few minutes")
    parser.add_argument("--json", action="store_true", help="print the results as one JSON object")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for ACCURACY.md and the plots "
                             "(default docs/, or out/accuracy_quick/ with --quick)")
    parser.add_argument("--replot", type=Path, metavar="JSON",
                        help="redraw report and plots from a saved --json run (no simulation)")
    parser.add_argument("--only", action="append", metavar="NAME", choices=list(S.SCENARIOS),
                        help="run only this scenario (repeatable; a partial report, written "
                             "to out/accuracy_only/ unless --out says otherwise)")
    parser.add_argument("--ladders", action="store_true",
                        help="the reference ladders alone, no knob sweep or presets (a partial "
                             "report, written to out/accuracy_only/ unless --out says otherwise)")
    parser.add_argument("--sensitivity", action="store_true",
                        help="only the shots' sensitivity floors: each shot ladder's top rungs "
                             "run with the aim moved, and the verdicts against the floors "
                             "(printed, no report written)")
    parser.add_argument("--rungs", type=int, default=None, metavar="N",
                        help="with --sensitivity: measure the top N rungs of each shot ladder "
                             "(default: the sweep's; 3 gives the last two gaps and the "
                             "ensemble mean's)")
    parser.add_argument("--play-checks", action="store_true",
                        help="only the presets' play checks on the match's net (printed, "
                             "no report written)")
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    if args.play_checks:
        rows = {label: P.run_checks(preset) for label, preset in P.settings().items()}
        if args.json:
            print(json.dumps(clean({"play_checks": rows})))
        else:
            print("\n".join(play_check_lines({"play_checks": rows})))
        return 0
    if args.replot:
        return replot(args.replot, args.out)
    sweep = QUICK if args.quick else FULL
    partial = bool(args.only) or args.ladders
    if args.only:
        sweep = replace(sweep, scenarios=tuple(n for n in sweep.scenarios if n in args.only))
    if args.sensitivity:
        if args.rungs is not None:
            if args.rungs < 1:
                print(f"--rungs {args.rungs}: must be at least 1", file=sys.stderr)
                return 2
            sweep = replace(sweep, sensitivity_rungs=args.rungs)
        started = time.perf_counter()
        results = run_sensitivity(sweep, lambda text: print(
            f"  [{time.perf_counter() - started:5.1f} s] {text}", file=sys.stderr, flush=True))
        if args.json:
            print(json.dumps(clean(results), default=str))
        else:
            print("\n".join(sensitivity_report(results)))
        return 0
    default = "out/accuracy_quick" if args.quick else "docs"
    out = args.out or (ROOT / ("out/accuracy_only" if partial else default))
    started = time.perf_counter()
    cpu_started = time.process_time()
    load_started = os.getloadavg()[0]
    digest = source_digest()  # the sources as they were when the run started

    def progress(text: str) -> None:  # on stderr: --json's object alone goes to stdout
        print(f"  [{time.perf_counter() - started:5.1f} s] {text}", file=sys.stderr, flush=True)

    # compile / load every kernel first (the match kernels too: a stale cache once put 128 ms
    # of compiling into the first XPBD shot's row)
    S.run("spring", BASE.with_changes(solver="xpbd"), 0.1)
    S.run(PARETO_SCENARIO, BASE.with_changes(solver="xpbd"), 0.05)
    S.run(PARETO_SCENARIO, BASE, 0.05)
    results = run_sweep(sweep, progress, knobs=not args.ladders)
    elapsed = time.perf_counter() - started
    results.update(cpu_seconds=time.process_time() - cpu_started,
                   load=f"{load_started:.1f} at the start, {os.getloadavg()[0]:.1f} at the end")
    if source_digest() != digest:
        print("the physics sources changed during the run: its report would not match "
              f"them; rerun `{COMMAND}`", file=sys.stderr)
        return 1
    results.update(quick=args.quick, seconds=elapsed, digest=digest,
                   reference=asdict(reference_preset(sweep)),
                   mesh_reference=asdict(mesh_reference_preset(sweep)))
    text, note = write_outputs(results, sweep, elapsed, out, digest)
    results.update(table=str(out / "ACCURACY.md"),
                   plot=None if note else str(out / "accuracy.png"), plot_note=note or None)
    if args.json:
        print(json.dumps(clean(results), default=str))
    else:
        print(f"wrote {out / 'ACCURACY.md'}" + ("" if note else
                                                f", {out / 'accuracy.png'} and "
                                                f"{out / 'accuracy_reference.png'}")
              + (f"; {note}" if note else ""))
    return 0
