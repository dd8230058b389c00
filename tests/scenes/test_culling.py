"""A flag the camera cannot see steps at a quarter rate and catches up without a jump."""

from __future__ import annotations

import numpy as np

from game.physics.scene_world import compose_world
from game.physics.sleep import CameraView
from game.scene_files import load_scenes

SELECT = load_scenes().get("select")  # two flags in a steady 3 m/s breeze: they never sleep
ON_GOAL = CameraView(eye=(0.0, 1.9, 17.5), target=(0.0, 1.1, 0.0), fov_y_deg=40.0,
                     aspect=16 / 9)  # behind the kicker: both flags in view
AWAY = CameraView(eye=(0.0, 1.5, 3.0), target=(0.0, 1.5, 10.0), fov_y_deg=40.0,
                  aspect=16 / 9)  # looking up the pitch: the flags are behind the camera


def test_the_camera_sees_what_is_in_front_of_it_only():
    lo, hi = np.array([-0.5, 0.0, -0.5]), np.array([0.5, 1.0, 0.5])
    assert ON_GOAL.sees_box(lo, hi)
    assert not AWAY.sees_box(lo, hi)  # behind
    assert not ON_GOAL.sees_box(lo + [30.0, 0, 0], hi + [30.0, 0, 0])  # far off to the side
    assert not ON_GOAL.sees_box(lo + [0, 40.0, 0], hi + [0, 40.0, 0])  # above the view
    assert ON_GOAL.sees_box(np.array([-50.0, -1, -5]), np.array([50.0, 5, 5]))  # spans it


def flag_run(camera: CameraView | None, frames: int, world=None):
    world = world or compose_world(SELECT)
    world.schedule.camera = camera
    moves = []
    for _ in range(frames):
        before = world.flags[0].positions.copy()
        world.step()
        moves.append(float(np.linalg.norm(world.flags[0].positions - before, axis=1).max()))
    return world, np.array(moves)


def test_a_flag_behind_the_camera_is_not_stepped_at_full_rate():
    seen, _ = flag_run(ON_GOAL, 120)
    unseen, _ = flag_run(AWAY, 120)
    for name in ("flag_left", "flag_right"):
        full, culled = seen.component_steps[name], unseen.component_steps[name]
        assert not seen.schedule.asleep(name)  # the breeze keeps them awake
        assert culled <= full / 4 + 8  # one frame in four (plus one frame's substeps)
        assert culled > 0  # slowed, not frozen


def test_an_unseen_flag_catches_up_without_a_jump_when_seen_again():
    world, full_moves = flag_run(ON_GOAL, 240)
    typical = float(np.percentile(full_moves[60:], 99))  # a flag's biggest moves per frame
    world, _ = flag_run(AWAY, 120)
    clock = world.schedule.clocks["flag_left"]
    assert clock.debt == 30  # capped at 0.5 s of missed frames
    world, moves = flag_run(ON_GOAL, 60, world)
    assert clock.debt == 0  # made up at one extra frame per frame
    assert world.schedule.frames_for("flag_left") == 1
    # while making up time a frame covers two: moves stay within twice a normal frame's
    assert moves.max() < 2.5 * typical
    assert moves[0] < 2.5 * typical  # no jump on the first frame it is seen again


def test_a_box_with_a_corner_in_view_is_always_seen_and_one_behind_never():
    rng = np.random.default_rng(4)
    cam = ON_GOAL
    eye = np.array(cam.eye)
    forward = np.array(cam.target) - eye
    forward /= np.linalg.norm(forward)
    seen_some = 0
    for _ in range(400):
        lo = rng.uniform([-20, -2, -10], [20, 6, 30])
        hi = lo + rng.uniform(0.1, 3.0, 3)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        ndc = []
        for c in corners:  # an independent projection: perspective divide of each corner
            d = c - eye
            right = np.cross(forward, [0.0, 1.0, 0.0])
            right /= np.linalg.norm(right)
            up = np.cross(right, forward)
            depth = d @ forward
            tan_y = np.tan(np.radians(cam.fov_y_deg) / 2)
            ndc.append((depth, d @ right / (depth * tan_y * cam.aspect), d @ up / (depth * tan_y)))
        inside = any(z > cam.near and abs(x) < 1 and abs(y) < 1 for z, x, y in ndc)
        behind = all(z < cam.near for z, _, _ in ndc)
        if inside:
            seen_some += 1
            assert cam.sees_box(lo, hi)
        if behind:
            assert not cam.sees_box(lo, hi)
    assert seen_some > 50  # the sample really tested boxes in view
