"""`python -m game.bench NAME [options]`: run one benchmark module's main()."""

from __future__ import annotations

import importlib
import sys

BENCHMARKS = {
    "physics": "physics milliseconds per 60 Hz frame per preset and scene; numba vs numpy",
    "render": "match scene at 1280x720 on offscreen Mesa (--window: a real window, paced as the "
              "game paces it): fps, frame ms p50/p95/p99, CPU ms, present ms, draw calls",
    "video": "decode + upload ms per 720p frame; export frames per second",
    "scenes": "physics ms per frame of each scene (data/scenes/); match sleeping on vs off",
    "accuracy": "work-precision sweep: error against time for each accuracy knob",
    "startup": "start to the title menu, cold and warm, in fresh processes: imports, content, "
               "kernels, window, first frame; CPU seconds; when the title's kernels are in",
    "balance": "save rate per zone and keeper, goal rate, aim, power gains, CPU round robin",
}


# a benchmark's module when it is not named after the benchmark
MODULES = {"scenes": "scene_costs"}


def usage() -> str:
    lines = ["usage: python -m game.bench NAME [--json] [options]", "", "benchmarks:"]
    lines += [f"  {name:<10} {text}" for name, text in BENCHMARKS.items()]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in BENCHMARKS:
        print(f"unknown benchmark {name!r}\n\n{usage()}", file=sys.stderr)
        return 2
    path = f"game.bench.{MODULES.get(name, name)}"
    try:
        module = importlib.import_module(path)
    except ModuleNotFoundError as exc:
        if exc.name != path:
            raise
        print(f"benchmark {name!r} is not built yet", file=sys.stderr)
        return 2
    return int(module.main(rest) or 0)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
