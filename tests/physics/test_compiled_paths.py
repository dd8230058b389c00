"""The default game's frame kernels compile only the paths they take (issue 19, the cold start).

A branch numba cannot decide before typing is typed and compiled whole, whichever way it runs:
each such path under the match frame or the flags' frame costs its own compile plus LLVM
re-optimising it inside every kernel above it. So the kinds are fixed at compile time
(kernels.RUNS / ONE_PATCH / PATCHES, driver.SPRINGS, driver.NO_LEDGER), and these tests type the
two frame kernels as the game calls them (the untyped passes, branch pruning and inlining
included, then type inference: what numba would compile) and read which kernels they call.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from numba import njit, types
from numba.core.compiler import CompilerBase, DefaultPassBuilder
from numba.core.compiler_machinery import PassManager
from numba.core.typed_passes import NopythonTypeInference

from game.physics import driver
from game.physics import kernels as K
from game.physics.world import MatchWorld

ROOT = Path(__file__).resolve().parents[2]


class _Typed(Exception):
    """Raised by _TypeOnly once the kernel is typed, carrying its typemap."""


class _TypeOnly(CompilerBase):
    """numba's own untyped passes, then type inference, and nothing after (no lowering)."""

    def define_pipelines(self):
        pm = PassManager("type only")
        for cls, description in DefaultPassBuilder.define_untyped_pipeline(self.state).passes:
            pm.add_pass(cls, description)
        pm.add_pass(NopythonTypeInference, "nopython frontend")
        pm.finalize()
        return [pm]

    def _compile_core(self):
        for pm in self.define_pipelines():
            pm.run(self.state)
        raise _Typed(self.state.typemap)


def kernels_called(kernel, signature) -> set[str]:
    """The numba functions a kernel's body calls once numba has pruned and inlined it for
    `signature` (inlined ones too: their names stay typed)."""
    probe = njit(pipeline_class=_TypeOnly)(kernel.py_func)
    with pytest.raises(_Typed) as typed:
        probe.compile(signature)
    return {ty.dispatcher.py_func.__name__ for ty in typed.value.args[0].values()
            if isinstance(ty, types.Dispatcher)}


RUN_BY_RUN = {"cloth_forces_integrate", "provot_pass"}
LEDGER = {"book", "mechanical_energy"}


def _game_signature(kernel):
    world = MatchWorld(diagnostics=False)  # as game.match.session.make_world
    world.reset()
    world.step()
    (signature,) = [s for s in kernel.signatures if _is_the_games(kernel, s)]
    return signature


def _is_the_games(kernel, signature) -> bool:
    if kernel is driver.match_frame:  # SPRINGS, NO_LEDGER
        return signature[0] == types.none and signature[1] == types.none
    return True


def test_the_match_frame_compiles_only_the_nets_patches_path_and_no_ledger():
    called = kernels_called(driver.match_frame, _game_signature(driver.match_frame))
    assert {"grid_forces_integrate", "patch_provot_pass", "net_ball_collide"} <= called
    assert not called & (RUN_BY_RUN | LEDGER | set(K.NOT_IN_A_GAME) | {"grid_provot_pass"})
    assert not {name for name in called if name.startswith("xpbd") or name in (
        "predict", "xpbd_rounds", "settle_length")}


def test_the_match_frame_with_diagnostics_compiles_the_ledger():
    world = MatchWorld()  # diagnostics on: the tools' and tests' worlds keep the ledger
    world.reset()
    world.step()
    (signature,) = [s for s in driver.match_frame.signatures
                    if s[0] == types.none and s[1] != types.none]
    assert LEDGER <= kernels_called(driver.match_frame, signature)


def test_the_flags_frame_compiles_only_the_one_patch_path():
    signature = _game_signature(K.cloth_frame)
    called = kernels_called(K.cloth_frame, signature)
    assert {"grid_forces_integrate", "grid_provot_pass", "vertex_normals"} <= called
    assert not called & (RUN_BY_RUN | set(K.NOT_IN_A_GAME) | {"patch_provot_pass"})


def test_a_cold_game_compiles_one_signature_of_each_kernel_its_progress_counts(tmp_path):
    # a fresh process on an empty cache (slow: every kernel compiles): the title's backdrop,
    # a match's kick, its replay and the results screen, as the game builds them; each frame
    # kernel must then have the one signature the workers compile ahead, and the kernels
    # compiled must be those a cold start's progress counts (kernel_workers.untyped_modules)
    script = textwrap.dedent("""
        from game.states import kernel_workers, loading
        watch = loading.compile_watch()
        from game.match.kick import KickSetup
        from game.match.session import default_keeper, make_replay_world, make_world
        from game.physics import driver, kernels as K
        from game.physics.world import Shot
        from game.states.backdrop import Backdrop
        for scene in ("menu", "select", "results"):
            backdrop = Backdrop(scene)
            for _ in range(3):
                backdrop.step()
        setup = KickSetup(index=0, kicker=0, seed=0, keeper=default_keeper(), preset="medium")
        for world in (make_world(setup), make_replay_world(setup)):
            world.reset()
            world.kick(Shot(speed=25.0, aim_x=1.0, aim_y=1.0, spin=(0.0, 5.0, 0.0)))
            for _ in range(20):
                world.step()
        print(len(driver.match_frame.signatures), len(K.cloth_frame.signatures),
              len(K.patches_frame.signatures), len(K.runs_frame.signatures))
        counted = loading.kernel_progress(kernel_workers.untyped_modules("medium"))[1]
        print(len(watch.signatures), sum(watch.signatures.values()), counted)
    """)
    env = dict(os.environ, PYTHONPATH=str(ROOT), SDL_AUDIODRIVER="dummy",
               NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    done = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, done.stderr[-2000:]
    frames, (kernels, signatures, counted) = done.stdout.split()[:4], done.stdout.split()[4:]
    assert frames == ["1", "1", "0", "0"]
    assert kernels == signatures == counted  # one signature each, and the bar's total


def test_a_net_hangs_in_the_match_frame_as_its_own_frame_kernel_would_bit_for_bit():
    from game.physics.goal import build_net
    from game.physics.presets import get_preset
    from game.physics.world import FRAME_DT, lone_frame, run_cloth, still_air_params, substeps_for

    preset = get_preset("medium")
    prm = still_air_params(preset, preset.iterations)
    n_sub = substeps_for(build_net(preset), preset, FRAME_DT)
    ran = []
    for step in (lone_frame, run_cloth):  # the match frame, then kernels.patches_frame
        net = build_net(preset)
        for _ in range(12):
            step(net, prm, n_sub, FRAME_DT / n_sub, np.zeros(K.N_STATS))
        ran.append((net.positions.copy(), net.velocities.copy()))
    assert (ran[0][0] != build_net(preset).positions).any()  # it moved
    assert (ran[0][0] == ran[1][0]).all() and (ran[0][1] == ran[1][1]).all()
