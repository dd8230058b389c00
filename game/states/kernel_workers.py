"""The physics kernels compiled cold in two worker processes, so a first start uses both cores.

numba's front end is Python: a kernel compiled on a thread of the game holds the GIL against the
window's own frames, and one process compiles on one core at a time. So a window's `Warmup`
(game.states.loading) starts two of these (`python -m game.states.kernel_workers PART PRESET
LOCKS`), one for the title's kernels and one for the match's, each running the same warm-up the
game runs (`warm_title_kernels` / `warm_match_kernels`). They write numba's on-disk cache
(cache=True, shared by every process on the same NUMBA_CACHE_DIR); the game then loads each
kernel from it in a fraction of a second. Nothing else passes between them: what the game runs
is what numba cached, compiled from the same sources, so a match is the same bit for bit.

The two trees share kernels (the cloth forces, the constraint pass, the normals). A kernel is
compiled under a file lock of its own in LOCKS, so the second worker to want it waits and then
loads what the first one cached instead of compiling it again (numba looks in its cache before
compiling; it writes each cache file whole under a temporary name and renames it into place,
and a kernel's index is only rewritten under that kernel's lock here). The call graph has no
cycles, so the locks cannot deadlock.

The work is split by kernel, not by screen (issue 19): measured, the match's worker spent 21.9
of its 45 s waiting on the title's locks, because a match frame's first callees are the flag's
whole tree. So the match's worker first compiles the kernels of AHEAD, each by its signature,
front to back: the big callees the title needs late (its constraint passes) and the match's own
leaves; the title's worker, once the title's kernels are in, takes the list from the back. A
kernel the other worker is compiling is skipped (never waited for); then each compiles its
own top kernel, whose callees are all cached by then or nearly.

Each worker tells the game what it does, one line at a time on stdout (`Worker.read_line`):
`total N` (the physics kernels it knows), `start NAME`, `end NAME SECONDS` (a cache miss
compiled, its callees included), `ready` once the title's kernels are all cached (the title's
worker: the game loads them then, while it goes on with AHEAD), then `done CPU WAIT`: the
CPU seconds the worker used and the seconds it waited on the other's locks (on an idle machine
its wall time is about their sum).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from game.states import loading

PARTS = ("title", "match")  # what each worker compiles, in the order the game needs them

# (module of game.physics, kernel, argument types): what the workers compile ahead, in the
# match worker's order. Types: F1 F2 float64 arrays (C order, 1 or 2 dimensions), I1 I2 int32,
# B1 int8, i int64, f float64, b bool, L0 a literal 0. They are the types the game's own calls
# give (tests/test_kernel_workers.py checks them against numba's cache index): a wrong one only
# costs a compile nobody uses.
AHEAD = (
    ("kernels", "grid_patch_step", "F1 F1 F1 F1 F1 F1 F1 F1 f f f f f i i F2 F1 F1 F1 b F1 F1 F1"),
    ("kernels", "net_ball_reaction_within", "F2 F2 F1 F1 f F1 F1 f L0 i F1 f I1 I1 F1"),
    ("kernels", "patch_provot_pass", "F2 F2 F1 I2 I2 F1 F1 F2 f b"),
    ("kernels", "ball_keeper", "F1 F1 F2 F2 f B1 f F1 F2 F1"),
    ("kernels", "net_ball_collide", "F2 F2 F1 F1 F1 F1 L0 i f F1"),
    ("kernels", "ball_posts", "F1 F1 F2 f F1 F2 F1"),
    ("kernels", "ball_ground", "F1 F1 f f F2 F1"),
    ("kernels", "ball_flight", "F1 F1 f"),
    ("kernels", "near_net", "F2 F1 F1"),
    ("kernels", "frame_statistics", "F2 F2 I2 F1 i i F1 f F1"),
)


def signature(codes: str) -> tuple:
    """AHEAD's argument codes as numba types."""
    from numba.core import types

    arrays = {"F": types.float64, "I": types.int32, "B": types.int8}
    scalars = {"i": types.int64, "f": types.float64, "b": types.boolean,
               "L0": types.literal(0)}
    return tuple(scalars[code] if code in scalars
                 else types.Array(arrays[code[0]], int(code[1:]), "C") for code in codes.split())


def compile_ahead(folder: Path, backwards: bool = False) -> None:
    """Compile AHEAD's kernels (or load them from the cache), skipping any the other worker
    holds the lock of; backwards: from the list's end (the title's worker, after the title)."""
    import importlib

    try:
        import fcntl
    except ImportError:
        fcntl = None
    for module, name, codes in (reversed(AHEAD) if backwards else AHEAD):
        kernel = getattr(importlib.import_module(f"game.physics.{module}"), name)
        sig = signature(codes)
        if sig in kernel.overloads:
            continue
        if fcntl is not None:
            with open(folder / f"game.physics.{module}.{name}.lock", "w") as lock:
                try:
                    fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except OSError:
                    continue  # the other worker is compiling it
                fcntl.flock(lock, fcntl.LOCK_UN)
        kernel.compile(sig)


WAITED = [0.0]  # seconds this process has waited on another's compile locks


def lock_compiles(folder: Path) -> None:
    """From now on this process compiles each kernel under its own lock file in `folder`
    (held across processes with flock; a kernel already in this process takes no lock)."""
    try:
        import fcntl
    except ImportError:  # no flock: the workers may compile a shared kernel twice, no harm
        return
    from numba.core import sigutils
    from numba.core.dispatcher import Dispatcher

    original = Dispatcher.compile
    held: dict[str, int] = {}  # lock name -> depth, so a nested compile of it does not wait

    def compile(self, sig):
        args, _ = sigutils.normalize_signature(sig)
        if tuple(args) in self.overloads:
            return original(self, sig)
        name = f"{self.py_func.__module__}.{self.py_func.__qualname__}"
        if held.get(name):
            held[name] += 1
            try:
                return original(self, sig)
            finally:
                held[name] -= 1
        with open(folder / f"{name}.lock", "w") as lock:
            t0 = time.perf_counter()
            fcntl.flock(lock, fcntl.LOCK_EX)
            WAITED[0] += time.perf_counter() - t0
            held[name] = 1
            try:
                return original(self, sig)
            finally:
                held[name] = 0
                fcntl.flock(lock, fcntl.LOCK_UN)

    Dispatcher.compile = compile


def report_compiles(out) -> None:
    """Write `start NAME` / `end NAME SECONDS` to `out` as numba compiles a physics kernel."""
    from numba.core import event

    started: list[tuple[str | None, float]] = []

    class _Listener(event.Listener):
        def on_start(self, ev) -> None:
            name = loading.CompileWatch.physics_name(ev)
            started.append((name, time.perf_counter()))
            if name is not None:
                out.write(f"start {name}\n")
                out.flush()

        def on_end(self, ev) -> None:
            name, t0 = started.pop()
            if name is not None:
                out.write(f"end {name} {time.perf_counter() - t0:.3f}\n")
                out.flush()

    event.register("numba:compile", _Listener())


def untyped_modules(preset: str) -> tuple[str, ...]:
    """The physics modules, and kernels (module.name), this preset's start never compiles, so
    the progress counts to the kernels it does compile: a springs frame prunes XPBD's
    branches (game.physics.driver.SPRINGS), and the game's frames the paths and the ledger of
    kernels.NOT_IN_A_GAME (an XPBD start keeps the springs' paths: its frames' solver is no
    None, and counts them all)."""
    from game.physics import kernels
    from game.physics.presets import get_preset

    if get_preset(preset).solver != "springs":
        return ()
    return ("game.physics.xpbd", *(f"{kernels.__name__}.{name}" for name in kernels.NOT_IN_A_GAME))


def unsettled_nets() -> None:
    """The match's worker builds its world without letting the net hang first: it needs only
    the kernels' argument types, and the hang steps `cloth_frame`, the title worker's first
    kernel, which would keep it waiting on that worker's lock for the whole of the title's
    tree (measured: 84 s of its 86 at load 10), compiling nothing. Nothing it settles is kept:
    the rest shapes it would have cached are the game's to make (game.physics.rest_cache)."""
    from game.physics import world

    world.settled_cloth = lambda cloth, preset, iterations: None


def main(argv: list[str]) -> int:
    if len(argv) != 3 or argv[0] not in PARTS:
        sys.stderr.write(f"usage: python -m game.states.kernel_workers {{{','.join(PARTS)}}} "
                         "PRESET LOCKS_FOLDER\n")
        return 2
    part, preset, locks = argv[0], argv[1], Path(argv[2])
    from game.physics import driver, kernels, sleep, xpbd  # noqa: F401  (every kernel known)

    lock_compiles(locks)
    report_compiles(sys.stdout)
    sys.stdout.write(f"total {loading.kernel_progress(untyped_modules(preset))[1]}\n")
    sys.stdout.flush()
    if part == "title":
        loading.warm_title_kernels(preset)
        sys.stdout.write("ready\n")
        sys.stdout.flush()
        compile_ahead(locks, backwards=True)
    else:
        compile_ahead(locks)
        unsettled_nets()
        loading.warm_match_kernels(preset)  # its end says the match's part is in
    sys.stdout.write(f"done {time.process_time():.2f} {WAITED[0]:.2f}\n")
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
