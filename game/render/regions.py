"""Where on screen a frame drew over the still camera's picture, so that the next frame need
put back only those parts (game.render.passes.stadium, GLRenderer.kept_back_buffer).

For a still camera each frame starts from a picture of the stadium, crowd and sky drawn once.
Where the window keeps its back buffer between swaps (llvmpipe under GLX does: a swap copies it
to the window), the buffer already holds that picture everywhere the last frame drew nothing,
so only the rectangles it drew over are copied back (colour, depth and a cleared stencil),
instead of the whole screen: on a software rasteriser that copy was half of a frame.

What a frame draws over: every moving 3D part, bounded by a world-space box (a cloth's nodes,
a capsule's ends and radius, a skinned body by its bones' posed spheres, a shadow's footprint on
the grass as SHADOW_VERT lays it), each box projected with its edges clipped at the eye's plane,
so a box reaching behind the camera is still bounded by what of it lies in front; and the 2D
layers' quads (game.render.batch records them) and the select screen's preview boxes. They are
marked on a grid of CELL pixels and given back as a few rectangles (`cover`). No OpenGL here:
numpy only, so tests can check the bounds against the pixels drawn.
"""

from __future__ import annotations

import numpy as np

from game.render.glsl import GROUND_SHADOW
from game.render.stadium import SHADOW_LIGHTS

CELL = 32  # pixels: the grid the regions are rounded out to (llvmpipe bins 64x64 tiles)
MARGIN_PX = 2.0  # pixels added round each projected box (lines, rounding, antialiasing)
EYE_W = 1e-3  # clip w below which a point is behind the eye (edges are cut there)
GROUND = float(GROUND_SHADOW)  # metres: the height shadows are drawn at
# the box corners as bits (x, y, z), and its 12 edges: corners one bit apart
_CORNERS = np.array([[(i >> 0) & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)], bool)
_EDGES = np.array([(a, a | bit) for a in range(8) for bit in (1, 2, 4) if not a & bit])


def capsule_boxes(rows: np.ndarray) -> np.ndarray:
    """(K, 2, 3) boxes round capsule rows (ends a, b and radius, game.render.bodies)."""
    a, b, r = rows[:, 0:3], rows[:, 3:6], rows[:, 6:7]
    return np.stack([np.minimum(a, b) - r, np.maximum(a, b) + r], axis=1)


def points_box(points: np.ndarray) -> np.ndarray:
    """(1, 2, 3): the box round a cloud of points (a cloth's nodes)."""
    p = np.asarray(points).reshape(-1, 3)
    # column by column: numpy reduces a long (N, 3) array along its first axis ~8x slower
    return np.array([[[p[:, k].min() for k in range(3)], [p[:, k].max() for k in range(3)]]])


def shadow_boxes(rows: np.ndarray, lamps) -> np.ndarray:
    """(L * K, 2, 3) boxes round the ground quads SHADOW_VERT lays for capsule rows and each
    lamp: each end carried along the lamp's ray onto the grass, the quad reaching `reach` past
    both ends and to either side (so within reach * sqrt 2 of them, taken as 1.5 reach)."""
    lamps = np.asarray(lamps, dtype=np.float64).reshape(-1, 1, 1, 3)  # (L, 1, 1, 3)
    ends = np.stack([rows[:, 0:3], rows[:, 3:6]])[None]  # (1, 2, K, 3)
    h = np.maximum(lamps[..., 1] - ends[..., 1], 0.05)  # (L, 2, K)
    t = (lamps[..., 1] - GROUND) / h
    reach = rows[:, 6] * t * np.linalg.norm(lamps - ends, axis=-1) / h
    ground = lamps + (ends - lamps) * t[..., None]  # (L, 2, K, 3), y = GROUND
    pad = ((reach.max(axis=1) * 1.05 + 0.02) * 1.5)[..., None]  # (L, K, 1)
    lo, hi = ground.min(axis=1) - pad, ground.max(axis=1) + pad
    lo[..., 1] = hi[..., 1] = GROUND
    return np.stack([lo, hi], axis=2).reshape(-1, 2, 3)


_BONE_SPHERES: dict[int, tuple[object, np.ndarray, np.ndarray]] = {}  # id(mesh) -> spheres


def _bone_spheres(mesh) -> tuple[np.ndarray, np.ndarray]:
    """Per bone of a skinned mesh, a sphere (centre, radius, in the bone's own units) round
    every vertex that bone moves (as either of its two joints); made once a mesh."""
    held = _BONE_SPHERES.get(id(mesh))
    if held is not None and held[0] is mesh:
        return held[1], held[2]
    v = mesh.vertices
    bones = int(v[:, 9:11].max()) + 1 if len(v) else 0
    centres, radii = np.zeros((bones, 4)), np.zeros(bones)
    centres[:, 3] = 1.0
    for b in range(bones):
        p = v[(v[:, 9] == b) | (v[:, 10] == b), 0:3].astype(np.float64)
        if len(p):
            c = (p.min(axis=0) + p.max(axis=0)) / 2
            centres[b, :3], radii[b] = c, np.linalg.norm(p - c, axis=1).max()
    if len(_BONE_SPHERES) > 32:
        _BONE_SPHERES.clear()
    _BONE_SPHERES[id(mesh)] = (mesh, centres, radii)
    return centres, radii


def figure_box(figure) -> np.ndarray:
    """(1, 2, 3): a box round a skinned body as SKIN_VERT poses it. A vertex is a blend of its
    two bones' images of it, each inside that bone's posed sphere, so the box round all the
    spheres holds it (bones scale uniformly: a sphere stays a sphere)."""
    centres, radii = _bone_spheres(figure.mesh)
    bones = np.asarray(figure.bones, dtype=np.float64)[:len(centres)]
    world = np.einsum("bij,bj->bi", bones[:, :3], centres[:len(bones)])
    r = (radii[:len(bones)] * np.linalg.norm(bones[:, :3, 0], axis=1))[:, None]
    return np.stack([(world - r).min(axis=0), (world + r).max(axis=0)])[None]


def moving_boxes(rows: np.ndarray, ball, cloths, figures) -> np.ndarray:
    """(N, 2, 3): a box round everything a frame draws with the depth test: the capsule rows
    (traced parts, poles, the bodies' shadow casters), the skinned bodies as posed, the ball,
    every cloth, and the shadows of the rows and the ball from each lamp."""
    casters = np.asarray(rows, dtype=np.float64).reshape(-1, 10)[:, :7]
    if ball is not None:
        p = np.asarray(ball.position, dtype=np.float64)
        casters = np.concatenate([casters, [[*p, *p, float(ball.radius)]]])
    boxes = [capsule_boxes(casters), shadow_boxes(casters, SHADOW_LIGHTS)]
    boxes += [figure_box(f) for f in figures]
    boxes += [points_box(c.positions) for c in cloths if len(c.positions)]
    return np.concatenate(boxes)


def screen_boxes(boxes: np.ndarray, vp: np.ndarray, width: int, height: int) -> np.ndarray:
    """(N, 4) pixel rectangles x0, y0, x1, y1 (GL window coordinates: y up from the bottom)
    round each box's part in front of the eye, MARGIN_PX wider, clipped to the screen; a box
    wholly behind the eye or off screen gives an empty rectangle (x1 <= x0)."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 2, 3)
    n = len(boxes)
    if n == 0:
        return np.zeros((0, 4))
    corners = np.where(_CORNERS[None], boxes[:, 1:2], boxes[:, 0:1])  # (N, 8, 3)
    m = np.asarray(vp, dtype=np.float64)[[0, 1, 3]]  # the x, y and w rows of the projection
    points = corners @ m[:, :3].T + m[:, 3]  # (N, 8, 3)
    valid = points[..., 2] > EYE_W
    if not valid.all():  # some box reaches behind the eye: add where its edges cross there
        a, b = points[:, _EDGES[:, 0]], points[:, _EDGES[:, 1]]  # (N, 12, 3): edges' ends
        cut = (a[..., 2] > EYE_W) != (b[..., 2] > EYE_W)
        t = np.where(cut, (EYE_W - a[..., 2]) / np.where(cut, b[..., 2] - a[..., 2], 1.0), 0.0)
        points = np.concatenate([points, a + t[..., None] * (b - a)], axis=1)  # (N, 20, 3)
        valid = np.concatenate([valid, cut], axis=1)
    w = np.where(valid, np.maximum(points[..., 2], EYE_W), 1.0)
    x = (points[..., 0] / w * 0.5 + 0.5) * width
    y = (points[..., 1] / w * 0.5 + 0.5) * height
    if not valid.all():  # points behind the eye bound nothing
        x_lo, x_hi = np.where(valid, x, np.inf), np.where(valid, x, -np.inf)
        y_lo, y_hi = np.where(valid, y, np.inf), np.where(valid, y, -np.inf)
    else:
        x_lo = x_hi = x
        y_lo = y_hi = y
    seen = valid.any(axis=1)
    x0, x1 = x_lo.min(axis=1) - MARGIN_PX, x_hi.max(axis=1) + MARGIN_PX
    y0, y1 = y_lo.min(axis=1) - MARGIN_PX, y_hi.max(axis=1) + MARGIN_PX
    rect = np.stack([np.clip(x0, 0, width), np.clip(y0, 0, height), np.clip(x1, 0, width),
                     np.clip(y1, 0, height)], axis=1)
    rect[~seen] = 0.0
    return rect


def cover(rects: np.ndarray, width: int, height: int,
          cell: int = CELL) -> list[tuple[int, int, int, int]]:
    """A few scissor-style rectangles (x, y, w, h) that cover every rectangle x0, y0, x1, y1
    of `rects` (GL window coordinates), rounded out to a grid of `cell` pixels: cells marked
    (all rectangles at once, by a summed-area table), each row's runs of marked cells, a run
    carried up while the next row has the same one."""
    cols, rows_n = -(-width // cell), -(-height // cell)
    r = np.asarray(rects, dtype=np.float64).reshape(-1, 4)
    r = r[(r[:, 2] > r[:, 0]) & (r[:, 3] > r[:, 1])]
    if not len(r):
        return []
    c = (r / cell).clip(0, [cols, rows_n, cols, rows_n])
    c0, r0 = np.floor(c[:, 0]).astype(np.intp), np.floor(c[:, 1]).astype(np.intp)
    c1, r1 = np.ceil(c[:, 2]).astype(np.intp), np.ceil(c[:, 3]).astype(np.intp)
    marks = np.zeros((rows_n + 1) * (cols + 1), np.int32)
    stride = cols + 1
    idx = np.concatenate([r0 * stride + c0, r1 * stride + c1, r0 * stride + c1,
                          r1 * stride + c0])
    weights = np.repeat(np.array([1, 1, -1, -1], np.int32), len(r))
    marks += np.bincount(idx, weights, minlength=len(marks)).astype(np.int32)
    grid = marks.reshape(rows_n + 1, stride).cumsum(axis=0).cumsum(axis=1) > 0
    grid[:, cols] = False  # a zero column, so every run ends inside the row
    steps = np.diff(np.concatenate([np.zeros((rows_n, 1), bool), grid[:rows_n]], axis=1)
                    .astype(np.int8), axis=1)
    starts, ends = np.argwhere(steps == 1), np.argwhere(steps == -1)  # row-major: paired
    out: list[tuple[int, int, int, int]] = []
    open_runs: dict[tuple[int, int], list[int]] = {}  # (first col, end col) -> [first, end row]
    for (row, a), (_, b) in zip(starts.tolist(), ends.tolist(), strict=True):
        run = open_runs.get((a, b))
        if run is not None and run[1] == row:
            run[1] = row + 1
            continue
        if run is not None:
            out.append(_rect(a, b, run, cell, width, height))
        open_runs[(a, b)] = [row, row + 1]
    out += [_rect(a, b, run, cell, width, height) for (a, b), run in open_runs.items()]
    return out


def _rect(a: int, b: int, run: list[int], cell: int, width: int,
          height: int) -> tuple[int, int, int, int]:
    x0, y0 = a * cell, run[0] * cell
    return (x0, y0, min(b * cell, width) - x0, min(run[1] * cell, height) - y0)


def area(regions: list[tuple[int, int, int, int]]) -> int:
    """Pixels the regions cover (they do not overlap)."""
    return sum(w * h for _, _, w, h in regions)
