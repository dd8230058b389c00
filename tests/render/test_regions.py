"""game.render.regions: the boxes round what a frame draws, projected and rounded out to
rectangles, hold every pixel they stand for (no GL: the projection maths alone)."""

from __future__ import annotations

import numpy as np

from game.frame import Camera
from game.render import regions
from game.render.camera import project, view_projection
from game.render.skinning import figures_of, skin
from game.testing import samples

W, H = 640, 360
CAMERA = Camera(eye=(0.0, 1.6, 14.0), target=(0.0, 1.0, 0.0), fov_y_deg=40.0)


def _inside(rect, x, y_down) -> bool:
    x0, y0, x1, y1 = rect
    y = H - y_down  # project() counts rows from the top, GL from the bottom
    return x0 <= x <= x1 and y0 <= y <= y1


def test_a_box_in_front_holds_the_projection_of_every_point_in_it():
    vp = view_projection(CAMERA, W, H)
    box = np.array([[[-1.0, 0.0, -2.0], [1.5, 2.0, 3.0]]])
    rect = regions.screen_boxes(box, vp, W, H)[0]
    rng = np.random.default_rng(3)
    for p in rng.uniform(box[0, 0], box[0, 1], size=(200, 3)):
        x, y, _ = project(CAMERA, p, W, H)
        assert _inside(rect, x, y)
    assert rect[2] - rect[0] < W  # and it is not the whole screen


def test_a_box_behind_the_eye_is_empty_and_one_through_it_is_bounded_by_its_front():
    vp = view_projection(CAMERA, W, H)
    behind = np.array([[[-1.0, 0.0, 15.0], [1.0, 1.0, 16.0]]])
    x0, y0, x1, y1 = regions.screen_boxes(behind, vp, W, H)[0]
    assert x1 <= x0 and y1 <= y0
    # a long thin box from behind the eye to in front of it, low on the ground to the right
    through = np.array([[[2.0, 0.0, 5.0], [2.2, 0.05, 20.0]]])
    rect = regions.screen_boxes(through, vp, W, H)[0]
    assert np.all(np.isfinite(rect)) and rect[2] > rect[0]
    x, y, _ = project(CAMERA, (2.1, 0.02, 6.0), W, H)
    assert _inside(rect, x, y)
    assert rect[0] > W / 2  # it stays on the right: the part behind was cut off, not flipped


def test_cover_holds_every_rectangle_in_few_disjoint_ones():
    rng = np.random.default_rng(5)
    lo = rng.uniform(0, [W, H], size=(40, 2))
    rects = np.c_[lo, lo + rng.uniform(1, 90, size=(40, 2))]
    out = regions.cover(rects, W, H)
    grid = np.zeros((H, W), int)
    for x, y, w, h in out:
        assert 0 <= x and 0 <= y and x + w <= W and y + h <= H
        grid[y:y + h, x:x + w] += 1
    assert grid.max() == 1  # no pixel put back twice
    for x0, y0, x1, y1 in rects:
        x0, y0 = int(x0), int(y0)
        x1, y1 = min(int(np.ceil(x1)), W), min(int(np.ceil(y1)), H)
        assert grid[y0:y1, x0:x1].all()
    assert len(out) < len(rects)
    assert regions.cover(np.zeros((0, 4)), W, H) == []


def test_a_skinned_body_lies_in_its_box_as_its_bones_pose_it():
    for state in ("stand", "dive"):
        keeper = samples.keeper_view("titan", state=state)
        for figure in figures_of([keeper], None):
            lo, hi = regions.figure_box(figure)[0]
            posed = skin(figure.mesh, figure.bones)
            assert np.all(posed >= lo - 1e-9) and np.all(posed <= hi + 1e-9)
            assert np.all(hi - lo < (posed.max(axis=0) - posed.min(axis=0)) + 1.0)  # and tight


def test_a_shadow_box_holds_the_ground_under_the_capsule_along_the_lamps_ray():
    lamp = np.array([30.0, 28.0, -20.0])
    row = np.array([[0.5, 0.2, 1.0, 0.5, 1.6, 1.0, 0.15]])
    lo, hi = regions.shadow_boxes(row, [lamp])[0]
    for end in (row[0, 0:3], row[0, 3:6]):
        t = (lamp[1] - regions.GROUND) / (lamp[1] - end[1])
        ground = lamp + (end - lamp) * t
        assert np.all(ground[[0, 2]] >= lo[[0, 2]]) and np.all(ground[[0, 2]] <= hi[[0, 2]])
    assert lo[1] == hi[1] == regions.GROUND
