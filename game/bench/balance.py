"""The duel's balance in numbers (a benchmark, never asserted): `python -m game.bench balance`.

Seeded kicks over zone x power x dive timing x read for every shipped keeper, with and without
its power, on the real physics (low preset, no net: a kick is decided at the line, so the net
changes nothing counted here), and CPU-versus-CPU round-robin matches. docs/BALANCE.md explains
the model and quotes these numbers.

- A kick: the aim model's shot (game.match.kick.shot_aim) for the zone, held the way the README
  teaches (the direction pressed as the power is locked, so held through the run-up), struck at
  a power, in the match's seeded crosswind (up to 3 m/s). The same seeds for every keeper and for
  power on and off, so differences are paired.
- A read: "right" dives to the shot's zone (the high diagonal dive for the top row, a jump for
  the top middle, standing still for the other middle zones), "wrong" to the other side (a
  plain side dive, for a middle-column shot), each launched `lead` s before the strike; "none"
  does not guess: it waits, sees the ball and dives after the strike (no sooner than the
  keeper's reaction time).
- A power "used well": started at the strike (a keeper who waits starts it as he dives, at the
  strike too), holding the way back across the goal (against his dive: a `held` gust then
  blows a shot he read back into his dive, and one he misread on wide). Its gain counts every
  kick kept out (saved, off the frame, wide or over: a gust that blows a shot wide stopped it).
- The round robin: CPU normal against normal, every pair of keepers, in mirrored twos (one match
  seed, each side kicking first once), so both keepers face the same seeded CPU kicks.
- The CPU levels (`cpu_levels`): each level against the normal one on the same seeded kicks, the
  keeper's save rate and the kicker's goal and on-target rates.
- The mixed-read population weighs the reads READ_WEIGHTS (real keepers dive about 94% of the
  time and pick the side of a side shot a bit under half of the time), all timings and powers
  alike, every zone alike.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from dataclasses import dataclass

import numpy as np

# stdout carries only the result: pygame (imported through game.settings) stays quiet
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

from game.match.kick import OVERHIT, RUNUP_TIME, shot_aim, zone_of  # noqa: E402
from game.match.session import MAX_WIND  # noqa: E402

ZONES = [(col, row) for row in (1, 0, -1) for col in (-1, 0, 1)]  # table order: top row first
READS = ("right", "wrong", "none")
# Real keepers dive left 49%, right 44% and stay 6% of the time (Bar-Eli et al. 2007, 286
# penalties): so against a side shot they pick its side a bit under half of the time, against a
# central one they rarely stay. "none" stands for the keeper who waits for the ball.
READ_WEIGHTS = {"side": {"right": 0.45, "wrong": 0.4, "none": 0.15},
                "centre": {"right": 0.1, "wrong": 0.75, "none": 0.15}}
README_HOLD = RUNUP_TIME  # s: the README's way, direction pressed as the meter is locked
CPU_LEVEL = "normal"
ROBIN_SEED = 7  # the round robin's match seeds come from it (--robin-seed)
# the keeper's body the CPU levels are compared with: a middling one (as tests/match/
# test_cpu_balance.py's matches use), so only the levels' choices differ
LEVEL_KEEPER = {"height": 1.88, "reach": 0.75, "speed": 4.0, "dive": 5.5, "reaction": 0.2}
MAX_FLIGHT = 3.0  # s after the strike before a kick that is still undecided counts as a goal


@dataclass(frozen=True)
class Plan:
    powers: tuple[float, ...]
    leads: tuple[float, ...]  # s before the strike that a guessing keeper's dive starts
    reps: int  # seeds per cell
    on_target_kicks: int  # keeper-less kicks per zone and power (power <= OVERHIT)
    round_robin_matches: int  # per pair of keepers (even: mirrored twos, each side first once)
    cpu_level_kicks: int = 0  # seeded kicks per pair of CPU levels compared


QUICK = Plan(powers=(0.6, 0.8, 0.95), leads=(0.4, 0.25, 0.1), reps=2, on_target_kicks=40,
             round_robin_matches=4, cpu_level_kicks=80)
FULL = Plan(powers=(0.5, 0.65, 0.8, 0.9, 0.97), leads=(0.5, 0.4, 0.3, 0.2, 0.1, 0.0), reps=4,
            on_target_kicks=120, round_robin_matches=10, cpu_level_kicks=240)


def kick_seed(*parts: int) -> int:
    return int(np.random.SeedSequence([14, *(p + 1 for p in parts)]).generate_state(1)[0])


def wind_for(seed: int) -> tuple[float, float, float]:
    return (float(np.random.default_rng([seed, 0]).uniform(-MAX_WIND, MAX_WIND)), 0.0, 0.0)


def guess_dive(zone: tuple[int, int], read: str, seed: int) -> str:
    """The dive of a keeper who guessed: to the shot's zone (right) or away from it (wrong)."""
    col, row = zone
    if read == "right":
        if col == 0:
            return "up" if row == 1 else "none"
        side = "left" if col < 0 else "right"
        return f"high_{side}" if row == 1 else side
    if col == 0:  # he guessed a side: the plain dive, as most guesses are
        return ("left", "right")[seed % 2]
    side = "right" if col < 0 else "left"
    return f"high_{side}" if row == 1 else side


def seen_dive(world) -> str:
    """The dive of a keeper who waits and reads the struck ball (where it will cross)."""
    from game.physics.keeper import crossing_point

    cross = crossing_point(world.ball_position, world.ball_velocity, 0.0)
    if cross is None:
        return "none"
    x, y = cross
    if abs(x) < 0.5:
        return "up" if y > 1.7 else "none"
    side = "left" if x < 0 else "right"
    return f"high_{side}" if y > 1.5 else side


def play(world, zone, power: float, read: str, lead: float, seed: int, keeper_power=None
         ) -> str:
    """One kick against a keeper; returns the outcome kind."""
    from game.content import PowerState, end_effects
    from game.physics import FRAME_DT, Shot

    end_effects(world)
    world.reset()
    world.set_wind(wind_for(seed))
    aim = shot_aim(zone, (README_HOLD, README_HOLD), power, 0.0, seed)
    state = PowerState(keeper_power) if keeper_power is not None else None
    kind = None
    if read != "none":
        kind = guess_dive(zone, read, seed)
        world.keeper_dive(kind)
        for _ in range(round(lead / FRAME_DT)):
            state and state.update(world)
            world.step()
    world.kick(Shot(aim.speed, aim.launch[0], aim.launch[1]))
    if read == "none":
        kind = seen_dive(world)
        world.keeper_dive(kind)
    if state is not None:
        state.use(world, direction=-direction_of(kind))
    end = world.time + MAX_FLIGHT
    while world.outcome is None and world.time < end:
        state and state.update(world)
        world.step()
    return world.outcome.kind if world.outcome is not None else "goal"


def direction_of(kind: str | None) -> float:
    return -1.0 if kind and kind.endswith("left") else 1.0 if kind and kind.endswith("right") \
        else 0.0


def cells(plan: Plan):
    """(zone index, power index, read, lead index, rep) of every kick against one keeper."""
    for z in range(len(ZONES)):
        for p in range(len(plan.powers)):
            for rep in range(plan.reps):
                for read in READS:
                    leads = range(len(plan.leads)) if read != "none" else (-1,)
                    for lead in leads:
                        yield z, p, read, lead, rep


def keeper_table(world, plan: Plan, keeper_power) -> dict:
    """Outcomes of every cell against one keeper: {(z, p, read, lead, rep): kind}."""
    out = {}
    for z, p, read, lead, rep in cells(plan):
        seed = kick_seed(z, p, READS.index(read), lead, rep)
        out[(z, p, read, lead, rep)] = play(
            world, ZONES[z], plan.powers[p], read, plan.leads[lead] if lead >= 0 else 0.0,
            seed, keeper_power)
    return out


def mixed_rate(table: dict, plan: Plan, kinds: tuple[str, ...], zone: int | None = None
               ) -> float:
    """Share of kicks ending in `kinds`, weighing the reads READ_WEIGHTS (timings, powers and
    seeds alike within a read); one zone, or all zones alike."""
    if zone is None:
        return float(np.mean([mixed_rate(table, plan, kinds, z) for z in range(len(ZONES))]))
    weights = READ_WEIGHTS["centre" if ZONES[zone][0] == 0 else "side"]
    total = 0.0
    for read, weight in weights.items():
        hits = [kind in kinds for (z, _, r, _, _), kind in table.items()
                if r == read and z == zone]
        total += weight * float(np.mean(hits))
    return total


def grid(values: list[float]) -> list[list[float]]:
    return [[round(values[3 * r + c], 3) for c in range(3)] for r in range(3)]


def situation_rates(table: dict, plan: Plan, kinds: tuple[str, ...]) -> dict[str, float]:
    """Share in `kinds` per situation (read and dive timing), over zones, powers and seeds."""
    out: dict[str, list[bool]] = {}
    for (_, _, read, lead, _), kind in table.items():
        name = read if lead < 0 else f"{read} {plan.leads[lead]:.2f} s early"
        out.setdefault(name, []).append(kind in kinds)
    return {name: float(np.mean(hits)) for name, hits in out.items()}


def on_target_rate(zone: tuple[int, int], hold: float, powers: tuple[float, ...], kicks: int
                   ) -> float:
    """Share of `kicks` keeper-less kicks per power, held `hold` s, that cross inside the
    aimed zone (a worker's job: one zone and hold)."""
    from game.physics import MatchWorld, Shot

    world = MatchWorld(preset="low", net=False, flags=0, goalkeeper=False, diagnostics=False)
    inside = 0
    for p, power in enumerate(powers):
        for rep in range(kicks):
            seed = kick_seed(99, ZONES.index(zone), p, rep, round(hold * 100))
            world.reset()
            world.set_wind(wind_for(seed))
            aim = shot_aim(zone, (hold, hold), power, 0.0, seed)
            world.kick(Shot(aim.speed, aim.launch[0], aim.launch[1]))
            while world.crossing is None and world.time < MAX_FLIGHT:
                world.step()
            cross = world.crossing
            inside += cross is not None and zone_of(*cross) == zone
    return inside / (len(powers) * kicks)


def on_target_calls(plan: Plan) -> list[tuple]:
    """The on-target jobs: every zone for the README's hold at powers <= OVERHIT, then every
    zone for each hold time (0, the README's, EDGE_TIME) at every power."""
    from game.match.kick import EDGE_TIME

    fair = tuple(power for power in plan.powers if power <= OVERHIT)
    calls = [(on_target_rate, z, README_HOLD, fair, plan.on_target_kicks) for z in ZONES]
    return calls + [(on_target_rate, z, hold, plan.powers, plan.on_target_kicks)
                    for hold in (0.0, README_HOLD, EDGE_TIME) for z in ZONES]


def on_target(plan: Plan, rates: list[float] | None = None
              ) -> tuple[list[list[float]], dict[str, list[list[float]]]]:
    """The README's hold's on-target table (power <= OVERHIT) and one per hold time (every
    power), from on_target_calls' rates (played here when not given)."""
    from game.match.kick import EDGE_TIME

    if rates is None:
        rates = [fn(*args) for fn, *args in on_target_calls(plan)]
    n = len(ZONES)
    by_hold = {f"{hold:.1f} s": grid(rates[n * (k + 1):n * (k + 2)])
               for k, hold in enumerate((0.0, README_HOLD, EDGE_TIME))}
    return grid(rates[:n]), by_hold


def quick_world(setup):
    """A match kick's world, cheap: low preset, no net, no flags (a kick is decided at the
    line, so the net changes nothing counted here)."""
    from game.physics import KeeperSpec, MatchWorld

    return MatchWorld(preset="low", keeper=KeeperSpec(**setup.keeper), wind=setup.wind,
                      seed=setup.seed, net=False, flags=0, diagnostics=False)


def robin_match(a: str, b: str, match_seed: int, first: int) -> tuple[int | None, list]:
    """One CPU-versus-CPU match (normal level) of keepers `a` and `b` (side 0 and 1), their own
    powers, no power-ups: (winning side, [(keeping side, scored) per kick])."""
    from game.input.actions import Controls
    from game.match.session import MatchSession, Side

    content = shipped_content()
    sides = tuple(Side(name, name, keeper=content.characters[name].keeper_numbers(),
                       cpu=CPU_LEVEL) for name in (a, b))
    session = MatchSession(sides, seed=match_seed, preset="low", world_factory=quick_world,
                           first=first, power_of=content.power_of)
    idle = [Controls(), Controls()]
    kicks = []
    while not session.finished:
        if (result := session.step(idle)) is not None:
            kicks.append((1 - result.setup.kicker, bool(result.scored)))
            session.next_kick()
    return session.rules.winner, kicks


def robin_matches(keepers: list[str], plan: Plan, seed: int = ROBIN_SEED) -> list[tuple]:
    """(a, b, match seed, first) of every round-robin match: every pair, in mirrored twos (the
    same match seed with each side kicking first, so both keepers face the same kicks: the
    CPU's choices are seeded per kick, and only the keepers differ)."""
    return [(a, b, kick_seed(seed, i, keepers.index(b), m // 2), m % 2)
            for i, a in enumerate(keepers) for b in keepers[i + 1:]
            for m in range(plan.round_robin_matches)]


def round_robin(matches: list[tuple], results: list[tuple]
                ) -> tuple[dict[str, float], dict[str, float]]:
    """Win share and share of kicks conceded per keeper, from robin_matches' matches and
    robin_match's results."""
    wins: dict[str, float] = {}
    played: dict[str, int] = {}
    faced: dict[str, int] = {}
    conceded: dict[str, int] = {}
    for (a, b, _, _), (winner, kicks) in zip(matches, results, strict=True):
        for side, name in enumerate((a, b)):
            played[name] = played.get(name, 0) + 1
            wins[name] = wins.get(name, 0.0) + (1.0 if winner == side else 0.0)
        for keeping, scored in kicks:
            name = (a, b)[keeping]
            faced[name] = faced.get(name, 0) + 1
            conceded[name] = conceded.get(name, 0) + scored
    shares = {name: round(wins[name] / played[name], 3) for name in sorted(played)}
    against = {name: round(conceded[name] / faced[name], 3) for name in sorted(faced)}
    return shares, against


def cpu_kicks(kicker: str, keeper: str, kicks: int, seed: int = 0) -> dict[str, int]:
    """Outcomes of `kicks` seeded kicks of a `kicker`-level CPU kicker against a `keeper`-level
    CPU keeper, each kick on its own fresh world (low preset, no net, the match's seeded
    crosswind), LEVEL_KEEPER's body and no power: only the levels' choices differ. The
    same seeds for every pair of levels, so levels are compared on the same kicks."""
    from game.match.cpu import CpuKeeper, CpuKicker
    from game.match.kick import KickSetup
    from game.match.session import kick_seed as match_kick_seed
    from game.match.session import start_kick
    from game.physics import Shot

    counts = dict.fromkeys(("goal", "saved", "post", "wide", "over"), 0)
    for index in range(kicks):
        kick_seed_ = match_kick_seed(seed, index)
        setup = KickSetup(index=index, kicker=0, seed=kick_seed_, keeper=dict(LEVEL_KEEPER),
                          wind=wind_for(kick_seed_), preset="low")
        kick = start_kick(setup, quick_world)
        cpu_kicker, cpu_keeper = CpuKicker(kicker, kick_seed_), CpuKeeper(keeper, kick_seed_)
        world = kick.world
        while kick.phase != "done" and not kick.decided:
            kick.step((cpu_kicker.controls(kick),
                       cpu_keeper.controls(kick, world.ball_position, world.ball_velocity)),
                      Shot)
        kind = world.outcome.kind if world.outcome is not None else "wide"
        counts[kind] = counts.get(kind, 0) + 1
    return counts


def level_pairs() -> list[tuple[str, str]]:
    """(kicker level, keeper level) of every batch cpu_levels needs: each level against the
    normal one, both ways (normal against normal once)."""
    from game.match.cpu import LEVELS

    pairs = [(CPU_LEVEL, level) for level in LEVELS]
    return pairs + [(level, CPU_LEVEL) for level in LEVELS if level != CPU_LEVEL]


def cpu_levels(kicks: int, seed: int = 0, batches: dict | None = None) -> dict:
    """What each CPU level does against the normal level: the keeper's save rate (against a
    normal kicker) and the kicker's goal and on-target rates (against a normal keeper); on
    target: the ball reached the goal mouth (a goal or a save). `batches` ((kicker, keeper) ->
    cpu_kicks' counts) when they were played already, else they are played here."""
    from game.match.cpu import LEVELS

    if batches is None:
        batches = {pair: cpu_kicks(*pair, kicks, seed) for pair in level_pairs()}
    keeper = {level: round(batches[CPU_LEVEL, level]["saved"] / kicks, 3) for level in LEVELS}
    kicker = {}
    for level in LEVELS:
        taken = batches[level, CPU_LEVEL]
        kicker[level] = {"goal_rate": round(taken["goal"] / kicks, 3),
                         "on_target_rate": round((taken["goal"] + taken["saved"]) / kicks, 3)}
    return {"keeper_save_rate": keeper, "kicker": kicker, "kicks": kicks, "seed": seed,
            "against": CPU_LEVEL}


def shipped_content():
    """The game's own content, loaded once per process."""
    global _CONTENT
    if _CONTENT is None:
        from game.content import load_content

        _CONTENT = load_content()
    return _CONTENT


_CONTENT = None


def table_job(name: str, powered: bool, plan: Plan) -> dict:
    """keeper_table for one shipped keeper, without or with his power (a worker's job)."""
    from game.physics import KeeperSpec, MatchWorld

    character = shipped_content().characters[name]
    world = MatchWorld(preset="low", keeper=KeeperSpec(**character.keeper_numbers()),
                       net=False, flags=0, diagnostics=False)
    return keeper_table(world, plan, character.power if powered else None)


def jobs_run(calls: list[tuple], jobs: int) -> list:
    """Each (function, *args) called, in `jobs` processes (1: here, one after another); the
    results in order. The results do not depend on `jobs`: every kick is seeded."""
    if jobs <= 1:
        return [fn(*args) for fn, *args in calls]
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(fn, *args) for fn, *args in calls]
        return [f.result() for f in futures]


def run(plan: Plan, robin_seed: int = ROBIN_SEED, jobs: int = 1) -> dict:
    started = time.perf_counter()
    content = shipped_content()
    keepers = sorted(content.characters)
    saved, kept_out = ("saved",), ("saved", "post", "wide", "over")
    zone_save, zone_save_power, power_gain, best = {}, {}, {}, {}
    situations = {}
    goals = []
    matches = robin_matches(keepers, plan, robin_seed)
    pairs = level_pairs() if plan.cpu_level_kicks else []
    # the longest jobs first, so that no long one is left running alone at the end
    calls = [(table_job, name, powered, plan) for name in keepers for powered in (False, True)]
    calls += [(cpu_kicks, *pair, plan.cpu_level_kicks) for pair in pairs]
    calls += [(robin_match, *match) for match in matches]
    calls += on_target_calls(plan)
    done = jobs_run(calls, jobs)
    tables, done = done[:2 * len(keepers)], done[2 * len(keepers):]
    batches, done = dict(zip(pairs, done[:len(pairs)], strict=True)), done[len(pairs):]
    robin_results, done = done[:len(matches)], done[len(matches):]
    on_target_table, by_hold = on_target(plan, done)
    for k, name in enumerate(keepers):
        plain, powered = tables[2 * k], tables[2 * k + 1]
        zone_save[name] = grid([mixed_rate(plain, plan, saved, z) for z in range(9)])
        zone_save_power[name] = grid([mixed_rate(powered, plan, saved, z) for z in range(9)])
        goals.append(mixed_rate(plain, plan, ("goal",)))
        without = situation_rates(plain, plan, kept_out)
        with_power = situation_rates(powered, plan, kept_out)
        gains = {s: 100.0 * (with_power[s] - without[s]) for s in without}
        top = max(gains, key=gains.get)
        power_gain[name] = round(gains[top], 1)
        best[name] = {"situation": top, "kept_out_without": round(without[top], 3),
                      "kept_out_with": round(with_power[top], 3)}
        situations[name] = {s: round(v, 3) for s, v in situation_rates(plain, plan, saved).items()}
    robin, robin_against = round_robin(matches, robin_results)
    levels = cpu_levels(plan.cpu_level_kicks, batches=batches) if pairs else {}
    return {
        "goal_rate": round(float(np.mean(goals)), 3),
        "zone_save_rate": zone_save,
        "on_target_rate": on_target_table,
        "power_gain": power_gain,
        "round_robin": robin,
        "cpu_levels": levels,
        "round_robin_goal_rate": robin_against,
        "goal_rate_per_keeper": {k: round(g, 3) for k, g in zip(keepers, goals, strict=True)},
        "zone_save_rate_with_power": zone_save_power,
        "power_best_situation": best,
        "save_rate_by_situation": situations,
        "on_target_rate_by_hold": by_hold,
        "plan": {"powers": plan.powers, "leads": plan.leads, "reps": plan.reps,
                 "on_target_kicks": plan.on_target_kicks,
                 "round_robin_matches": plan.round_robin_matches, "robin_seed": robin_seed,
                 "cpu_level_kicks": plan.cpu_level_kicks,
                 "read_weights": READ_WEIGHTS, "readme_hold_s": README_HOLD,
                 "preset": "low", "cpu_level": CPU_LEVEL},
        "seconds": round(time.perf_counter() - started, 1),
    }


ROW_NAMES = ("high", "middle", "low")


def report_lines(result: dict) -> list[str]:
    lines = [f"goal rate (mixed reads, no powers): {result['goal_rate']:.1%}", "",
             "save rate per zone (mixed reads; columns left, centre, right), without / with power"]
    for name, table in result["zone_save_rate"].items():
        lines.append(f"  {name}")
        powered = result["zone_save_rate_with_power"][name]
        for r, row in enumerate(table):
            cells_ = "  ".join(f"{a:4.0%}/{b:4.0%}" for a, b in zip(row, powered[r], strict=True))
            lines.append(f"    {ROW_NAMES[r]:<7}{cells_}")
    lines += ["", "on target (lands in the aimed zone, power <= 90%, README hold)"]
    for r, row in enumerate(result["on_target_rate"]):
        lines.append(f"    {ROW_NAMES[r]:<7}" + "  ".join(f"{v:5.0%}" for v in row))
    lines += ["", "power gain (percentage points kept out, best situation)"]
    for name, gain in result["power_gain"].items():
        b = result["power_best_situation"][name]
        lines.append(f"  {name:<8}{gain:+5.1f}  ({b['situation']}: {b['kept_out_without']:.0%}"
                     f" -> {b['kept_out_with']:.0%})")
    lines += ["", f"round robin, CPU {CPU_LEVEL} v {CPU_LEVEL} (win share)"]
    lines += [f"  {name:<8}{share:.0%}  (goals against {result['round_robin_goal_rate'][name]:.0%})"
              for name, share in result["round_robin"].items()]
    if levels := result["cpu_levels"]:
        lines += ["", f"CPU levels against {levels['against']} "
                  f"({levels['kicks']} seeded kicks each)"]
        for level, save in levels["keeper_save_rate"].items():
            kicker = levels["kicker"][level]
            lines.append(f"  {level:<8}keeper saves {save:.0%}   kicker scores "
                         f"{kicker['goal_rate']:.0%}, on target {kicker['on_target_rate']:.0%}")
    lines.append(f"\n{result['seconds']} s")
    return lines


def plot(result: dict, path: str) -> str | None:
    """The save-rate tables as a picture (matplotlib, the optional `.[plot]` dependency);
    returns why it was skipped, or None."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "plot skipped: matplotlib is not installed (pip install -e \".[plot]\")"

    names = list(result["zone_save_rate"])
    fig, axes = plt.subplots(2, len(names), figsize=(2.3 * len(names), 4.6))
    for i, name in enumerate(names):
        for j, (key, label) in enumerate((("zone_save_rate", "no power"),
                                          ("zone_save_rate_with_power", "power"))):
            ax = axes[j][i]
            table = np.array(result[key][name])
            ax.imshow(table, vmin=0.0, vmax=0.6, cmap="viridis")
            for r in range(3):
                for c in range(3):
                    ax.text(c, r, f"{table[r, c]:.0%}", ha="center", va="center",
                            color="white" if table[r, c] < 0.35 else "black", fontsize=9)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{name}: {label}", fontsize=9)
    fig.suptitle("Save rate per zone of the goal mouth (as the kicker sees it), mixed reads")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return None


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m game.bench balance", description=__doc__
                                     .splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer seeds and timings")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--plot", metavar="PNG", help="also draw the save-rate tables")
    parser.add_argument("--robin-seed", type=int, default=ROBIN_SEED,
                        help="seed of the round robin's matches (its spread over seeds)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="processes to play the kicks in (the same numbers for any count)")
    args = parser.parse_args(argv)
    result = run(QUICK if args.quick else FULL, args.robin_seed, args.jobs)
    if args.plot and (skipped := plot(result, args.plot)):
        print(skipped, file=sys.stderr)
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print("\n".join(report_lines(result)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
