"""The two processes that compile a cold start's kernels (game.states.kernel_workers): what
they tell the game, the progress the game makes of it, and the lock that keeps the second
worker from compiling a kernel the first one is already compiling."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

from game.states import kernel_workers, loading

ROOT = Path(__file__).resolve().parents[1]


def test_the_workers_lines_make_a_progress_that_counts_each_kernel_once():
    warmup = loading.Warmup("medium")  # not started: the test plays the workers' lines
    warmup.read_line("match", "total 40\n")
    warmup.read_line("match", "start vertex_normals\n")
    assert warmup.progress() == (0.0, "compiling vertex_normals")
    warmup.read_line("match", "end vertex_normals 2.5\n")
    warmup.read_line("title", "start cloth_frame\n")
    warmup.read_line("title", "start vertex_normals\n")  # nested: compiled by both
    warmup.read_line("title", "end vertex_normals 0.5\n")
    assert warmup.compiled() == 1 and warmup.worker_compiles["vertex_normals"] == 3.0
    assert warmup.progress() == (1 / 40, "compiling cloth_frame")  # the title's first
    warmup.read_line("title", "end cloth_frame 9.0\n")
    warmup.read_line("match", "garbage that is no report\n")
    assert warmup.progress() == (2 / 40, "loading the physics kernels")
    warmup.read_line("title", "done 12.50 0.75\n")
    assert warmup.worker_seconds == {"title": (12.5, 0.75)}


def test_a_kernel_locked_by_another_process_is_loaded_from_its_cache_not_compiled(tmp_path):
    module = tmp_path / "lockmod.py"
    module.write_text(textwrap.dedent("""
        from numba import njit

        @njit(cache=True)
        def twice(x):
            return 2.0 * x
    """))
    locks = tmp_path / "locks"
    locks.mkdir()
    worker = textwrap.dedent(f"""
        import sys
        from pathlib import Path
        sys.path.insert(0, {str(tmp_path)!r})
        from game.states.kernel_workers import lock_compiles
        lock_compiles(Path({str(locks)!r}))
        import lockmod
        assert lockmod.twice(2.0) == 4.0
        print(sum(lockmod.twice.stats.cache_misses.values()))
    """)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"), PYTHONPATH=str(ROOT))
    holder = textwrap.dedent(f"""
        import fcntl, subprocess, sys
        sys.path.insert(0, {str(tmp_path)!r})
        with open({str(locks / "lockmod.twice.lock")!r}, "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # as the first worker compiling it would
            waiter = subprocess.Popen([sys.executable, "-c", {worker!r}],
                                      stdout=subprocess.PIPE, text=True)
            import lockmod
            lockmod.twice(1.0)  # compiled here, into the shared cache, while it waits
            print(sum(lockmod.twice.stats.cache_misses.values()))
        print(waiter.communicate()[0].strip())
    """)
    done = subprocess.run([sys.executable, "-c", holder], env=env, capture_output=True,
                          text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["1", "0"]  # compiled once, then loaded


def test_a_worker_reports_what_it_compiled_and_ends_with_done(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    done = subprocess.run([sys.executable, "-m", "game.states.kernel_workers", "title",
                           "medium", str(tmp_path)], env=env, capture_output=True, text=True,
                          timeout=900, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("total ") and int(lines[0].split()[1]) > 20
    word, cpu, wait = lines[-1].split()
    assert word == "done" and float(cpu) > 0.1 and float(wait) == 0.0  # alone: no waits
    assert lines.count("ready") == 1  # its part is in; the kernels after it are AHEAD's
    ends = [i for i, line in enumerate(lines) if line.startswith("end cloth_frame ")]
    assert all(i < lines.index("ready") for i in ends)  # the title's top kernel came first
    starts = [line.split()[1] for line in lines if line.startswith("start ")]
    ends = [line.split()[1] for line in lines if line.startswith("end ")]
    assert sorted(starts) == sorted(ends)  # every compile it began, it finished


def test_a_worker_refuses_a_part_it_does_not_know(tmp_path):
    assert kernel_workers.main(["penalties", "medium", str(tmp_path)]) == 2


def test_the_window_draws_fewer_frames_only_while_workers_compile():
    warmup = loading.Warmup("medium")
    assert warmup.frame_cap(60) == 60 and warmup.frame_cap(0) == 0  # warm: no workers
    warmup.workers["match"] = object()  # a cold start: one is compiling
    assert warmup.frame_cap(60) == loading.WARMUP_FPS < 60
    slow = loading.WARMUP_FPS - 2  # a cap already under the warm-up's stays
    assert warmup.frame_cap(0) == loading.WARMUP_FPS and warmup.frame_cap(slow) == slow
    warmup.done_at = 1.0
    assert warmup.frame_cap(60) == 60


def test_quitting_during_a_cold_start_ends_its_workers():
    warmup = loading.Warmup("medium")
    worker = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"],
                              stdout=subprocess.PIPE, text=True)
    warmup.workers["match"] = worker
    warmup.stop_workers()
    assert worker.returncode is not None and worker.returncode != 0  # killed, not left running
    worker.stdout.close()


def test_while_refusing_a_kernel_missing_from_the_cache_raises_before_compiling():
    import pytest
    from numba import njit

    def plus_one(x):
        return x + 1.0

    plus_one.__module__ = "game.physics.probe"  # counted as a physics kernel
    kernel = njit(plus_one)  # no cache: every first call is a miss
    watch = loading.compile_watch()
    with pytest.raises(loading.ColdCache), watch.refusing():
        kernel(1.0)
    assert watch.refused == "plus_one" and not kernel.signatures and not watch.refuse
    assert kernel(1.0) == 2.0 and watch.compiling == []  # compiles as usual afterwards


def test_the_kernels_compiled_ahead_have_the_signatures_the_game_calls_them_with():
    import importlib

    loading.warm_title_kernels("medium")  # compiled, or loaded from a cache whose every
    loading.warm_match_kernels("medium")  # kernel and callee was compiled into it
    for module, name, codes in kernel_workers.AHEAD:
        kernel = getattr(importlib.import_module(f"game.physics.{module}"), name)
        cached = [tuple(key[0]) for key in kernel._cache._cache_file._load_index()]
        assert kernel_workers.signature(codes) in cached, (name, cached)


def test_the_argument_codes_make_numba_types():
    from numba.core import types

    assert kernel_workers.signature("F2 I1 B1 i f b L0") == (
        types.float64[:, ::1], types.int32[::1], types.int8[::1], types.int64, types.float64,
        types.boolean, types.literal(0))


def test_the_game_loads_a_part_once_its_worker_says_ready_while_it_works_on():
    import threading

    warmup = loading.Warmup("medium")
    worker = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"],
                              stdout=subprocess.PIPE, text=True)
    warmup.workers["title"] = worker
    warmup._ready["title"] = threading.Event()
    warmup.read_line("title", "end cloth_frame 9.0\n")
    assert not warmup._ready["title"].is_set()
    warmup.read_line("title", "ready\n")
    warmup._wait_for("title")  # returns: the worker still runs (it goes on with AHEAD)
    assert worker.poll() is None and warmup.title_ready_at is None
    warmup.stop_workers()
    worker.stdout.close()


def test_a_springs_start_counts_no_xpbd_kernel_in_its_progress():
    from game.physics import driver, kernels, xpbd  # noqa: F401  (every kernel known)

    untyped = kernel_workers.untyped_modules("medium")
    assert untyped[0] == "game.physics.xpbd"
    own = [v for v in vars(xpbd).values() if hasattr(v, "py_func")
           and v.py_func.__module__ == xpbd.__name__
           and v.targetoptions.get("inline") != "always"]
    everything = loading.kernel_progress()[1]
    assert len(own) > 0 and len(kernels.NOT_IN_A_GAME) > 0
    assert loading.kernel_progress(untyped)[1] == everything - len(own) \
        - len(kernels.NOT_IN_A_GAME)  # each named one is a kernel, and counted out once
