"""The floodlit stadium as numpy data (no GL): pitch, markings, goal frame, stands, towers, crowd.

World frame as in game.frame: x along the goal line, y up, z from the goal line (z = 0) toward
the penalty mark (z = 11); the net hangs behind the goal at z < 0. Built once at start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from game.render.meshes import CROWD_BLOCK, SEAT_SPACING, MeshBuilder

# The goal as the laws and the frame contract give it.
POST_INSIDE_X = 3.66  # inside edge of each post
POST_WIDTH = 0.12  # posts and crossbar are 0.12 m thick
CROSSBAR_Y = 2.44  # underside of the crossbar
PENALTY_MARK_Z = 11.0
LINE_WIDTH = 0.12
LINE_Y = 0.012  # markings sit just above the grass so depth never confuses them

PITCH_HALF_WIDTH = 34.0
PITCH_LENGTH = 105.0
GOAL_WHITE = (0.96, 0.96, 0.94)
FRAME_WHITE = (1.3, 1.3, 1.27)  # over-bright so the posts' unlit faces still read white

# Floodlight towers at the four corners; the first two cast the match's shadows.
FLOODLIGHTS = np.array([
    (-52.0, 38.0, -16.0),
    (52.0, 38.0, -16.0),
    (-52.0, 38.0, 121.0),
    (52.0, 38.0, 121.0),
])
SHADOW_LIGHTS = (FLOODLIGHTS[0], FLOODLIGHTS[3])

END_STAND_FRONT_Z = -12.0
SIDE_STAND_FRONT_X = 41.0
ROW_DEPTH = 0.7
ROW_RISE = 0.4
ROWS = 18
FIRST_ROW_Y = 1.4
ROOF_CLEARANCE = 2.2  # roof height above the back row: low enough that its lamps stay in view
ROOF_SET_BACK = 5.5  # metres from the front row back to the roof edge and its lamps


@dataclass
class Stadium:
    static: np.ndarray  # (n, 10) float32 triangles, see game.render.meshes
    crowd: np.ndarray  # (k, 6) float32 blocks of CROWD_BLOCK fans: x, y, z, cos, sin, number
    glows: np.ndarray  # (g, 7) float32: x, y, z, size, r, g, b


def floodlight(x: np.ndarray, z: np.ndarray) -> np.ndarray:
    """How brightly the towers light the ground at (x, z): about 1 on the pitch, less outside."""
    total = np.zeros_like(x, dtype=np.float64)
    for tx, _ty, tz in FLOODLIGHTS:
        d2 = (x - tx * 0.55) ** 2 + (z - (tz * 0.55 + 52.5 * 0.45)) ** 2
        total += 1.0 / (1.0 + d2 / 2400.0)
    inside = np.clip(1.0 - (np.maximum(np.abs(x) - 36.0, 0) / 12.0), 0.45, 1.0)
    return np.clip(0.55 + 0.32 * total, 0.0, 1.05) * inside


def _pitch(b: MeshBuilder) -> None:
    """Grass with mowing stripes across the pitch, brightened under the floodlights."""
    xs = np.arange(-42.0, 42.01, 4.0)
    zs = np.arange(-8.0 - PITCH_LENGTH / 20, PITCH_LENGTH + 8.01, PITCH_LENGTH / 40)
    x0, z0 = np.meshgrid(xs[:-1], zs[:-1], indexing="ij")
    x1, z1 = np.meshgrid(xs[1:], zs[1:], indexing="ij")
    x0, z0, x1, z1 = (a.ravel() for a in (x0, z0, x1, z1))
    q = len(x0)
    corners = np.zeros((q, 4, 3))
    corners[:, 0, [0, 2]] = np.stack([x0, z1], 1)
    corners[:, 1, [0, 2]] = np.stack([x1, z1], 1)
    corners[:, 2, [0, 2]] = np.stack([x1, z0], 1)
    corners[:, 3, [0, 2]] = np.stack([x0, z0], 1)
    stripe = (np.floor(((z0 + z1) / 2) / (PITCH_LENGTH / 20)) % 2).astype(bool)
    on_pitch = (np.abs((x0 + x1) / 2) < PITCH_HALF_WIDTH + 3) & ((z0 + z1) / 2 > -4)
    base = np.where(stripe[:, None], (0.15, 0.47, 0.17), (0.12, 0.40, 0.14))
    base = np.where(on_pitch[:, None], base, (0.10, 0.33, 0.12))
    light = floodlight(corners[:, :, 0], corners[:, :, 2])
    colours = base[:, None, :] * light[:, :, None]
    b.quads(corners, colours, (0.0, 1.0, 0.0))
    # the dark surround between the pitch and the stands
    y, c = -0.02, (0.05, 0.07, 0.06)
    x0, x1, z0, z1 = xs[0], xs[-1], zs[0], zs[-1]
    b.quad((-70, y, z0), (70, y, z0), (70, y, -50), (-70, y, -50), c)
    b.quad((-70, y, 140), (70, y, 140), (70, y, z1), (-70, y, z1), c)
    b.quad((-70, y, z1), (x0, y, z1), (x0, y, z0), (-70, y, z0), c)
    b.quad((x1, y, z1), (70, y, z1), (70, y, z0), (x1, y, z0), c)


def _arc(cx: float, cz: float, r: float, a0: float, a1: float, n: int = 48) -> np.ndarray:
    t = np.linspace(a0, a1, n)
    return np.stack([cx + r * np.sin(t), cz + r * np.cos(t)], axis=1)


def _markings(b: MeshBuilder) -> None:
    w, y, c = LINE_WIDTH, LINE_Y, GOAL_WHITE
    hw, length = PITCH_HALF_WIDTH, PITCH_LENGTH
    line = lambda pts: b.strip(np.array(pts, dtype=float), w, y, c)  # noqa: E731
    line([(-hw, 0.0), (hw, 0.0)])  # goal line
    line([(-hw, length), (hw, length)])
    line([(-hw, 0.0), (-hw, length)])  # touchlines
    line([(hw, 0.0), (hw, length)])
    line([(-hw, length / 2), (hw, length / 2)])  # halfway line
    for end, sign in ((0.0, 1.0), (length, -1.0)):
        for half, depth in ((POST_INSIDE_X + 5.5, 5.5), (POST_INSIDE_X + 16.5, 16.5)):
            line([(-half, end), (-half, end + sign * depth), (half, end + sign * depth),
                  (half, end)])
        mark = end + sign * PENALTY_MARK_Z
        # the penalty arc: the part of the 9.15 m circle round the mark outside the area
        limit = math.acos(min(1.0, 5.5 / 9.15))
        a0 = -limit if sign > 0 else math.pi - limit
        a1 = limit if sign > 0 else math.pi + limit
        line(_arc(0.0, mark, 9.15, a0, a1))
        _disc(b, 0.0, mark, 0.11)  # the penalty mark
    line(_arc(0.0, length / 2, 9.15, 0, 2 * math.pi, 96))
    _disc(b, 0.0, length / 2, 0.15)
    for cx, cz, a0 in ((-hw, 0.0, 0.0), (hw, 0.0, -math.pi / 2), (-hw, length, math.pi / 2),
                       (hw, length, math.pi)):
        line(_arc(cx, cz, 1.0, a0, a0 + math.pi / 2, 12))


def _disc(b: MeshBuilder, x: float, z: float, r: float, n: int = 20) -> None:
    t = np.linspace(0, 2 * math.pi, n + 1)
    for i in range(n):
        p0 = (x, LINE_Y + 0.001, z)
        p1 = (x + r * math.sin(t[i + 1]), LINE_Y + 0.001, z + r * math.cos(t[i + 1]))
        p2 = (x + r * math.sin(t[i]), LINE_Y + 0.001, z + r * math.cos(t[i]))
        b.triangles(np.array([p0, p2, p1]), np.tile((0, 1, 0), (3, 1)),
                    np.tile(GOAL_WHITE, (3, 1)))


def goal_frame(b: MeshBuilder) -> None:
    """Posts, crossbar and the stanchions that hold the net out behind the goal."""
    x0, x1, t = POST_INSIDE_X, POST_INSIDE_X + POST_WIDTH, POST_WIDTH
    top = CROSSBAR_Y + t
    z0, z1 = -t / 2, t / 2  # the posts stand on the goal line, centred on z = 0
    for sign in (-1.0, 1.0):
        lo = (min(sign * x0, sign * x1), 0.0, z0)
        hi = (max(sign * x0, sign * x1), top, z1)
        b.box(lo, hi, FRAME_WHITE, faces="xXzZ")
    b.box((-x1, CROSSBAR_Y, z0), (x1, top, z1), FRAME_WHITE, faces="yYzZ")
    grey = (0.75, 0.75, 0.75)
    depth = 2.0
    for sign in (-1.0, 1.0):
        x = sign * (x0 + t / 2)
        b.bar((x, CROSSBAR_Y + 0.02, z0), (x, CROSSBAR_Y - 0.25, -1.0), 0.05, grey)
        b.bar((x, CROSSBAR_Y - 0.25, -1.0), (x, 0.0, -depth), 0.05, grey)
    b.bar((-x0, 0.02, -depth), (x0, 0.02, -depth), 0.05, grey)


def _boards(b: MeshBuilder) -> None:
    """LED advertising boards round the pitch: they glow (lit = 0) in alternating colours."""
    palette = [(0.05, 0.35, 0.9), (0.95, 0.55, 0.05), (0.1, 0.75, 0.35), (0.85, 0.1, 0.2),
               (0.9, 0.9, 0.95)]
    i = 0
    for x in np.arange(-33.0, 33.0, 6.0):
        c = palette[i % len(palette)]
        i += 1
        b.box((x, 0.0, -4.6), (x + 5.9, 0.9, -4.4), (0.1, 0.1, 0.12), faces="Yz")
        b.quad((x, 0.0, -4.39), (x + 5.9, 0.0, -4.39), (x + 5.9, 0.9, -4.39), (x, 0.9, -4.39),
               c, lit=0.0, normal=(0, 0, 1))
    for sign in (-1.0, 1.0):
        for z in np.arange(0.0, 100.0, 6.0):
            c = palette[i % len(palette)]
            i += 1
            x = sign * 37.0
            xf = x - sign * 0.11
            if sign > 0:
                b.quad((xf, 0.0, z + 5.9), (xf, 0.0, z), (xf, 0.9, z), (xf, 0.9, z + 5.9), c,
                       lit=0.0, normal=(-1, 0, 0))
            else:
                b.quad((xf, 0.0, z), (xf, 0.0, z + 5.9), (xf, 0.9, z + 5.9), (xf, 0.9, z), c,
                       lit=0.0, normal=(1, 0, 0))


def _stand_rows(b: MeshBuilder, along: str, sign: float, lo: float, hi: float) -> list[tuple]:
    """Stepped terraces; returns each row's (seat line start, end, depth coordinate, y)."""
    concrete = np.array((0.20, 0.20, 0.23))
    seat = np.array((0.10, 0.16, 0.42))
    rows = []
    for r in range(ROWS):
        y = FIRST_ROW_Y + r * ROW_RISE
        if along == "x":
            d0 = END_STAND_FRONT_Z - r * ROW_DEPTH
            d1 = d0 - ROW_DEPTH
        else:
            d0 = sign * (SIDE_STAND_FRONT_X + r * ROW_DEPTH)
            d1 = d0 + sign * ROW_DEPTH
        shade = 0.55 + 0.45 * (1 - r / ROWS)
        if along == "x":  # the end stand behind the goal, rising toward -z
            b.quad((lo, y, d0), (hi, y, d0), (hi, y, d1), (lo, y, d1), seat * shade)
            b.quad((lo, y - ROW_RISE, d0), (hi, y - ROW_RISE, d0), (hi, y, d0), (lo, y, d0),
                   concrete * shade, normal=(0, 0, 1))
            rows.append((lo, hi, (d0 + d1) / 2, y))
        else:  # a side stand along the touchline, rising away from the pitch
            near, far = d0, d1
            if sign > 0:
                b.quad((near, y, hi), (far, y, hi), (far, y, lo), (near, y, lo), seat * shade,
                       normal=(0, 1, 0))
                b.quad((near, y - ROW_RISE, lo), (near, y - ROW_RISE, hi), (near, y, hi),
                       (near, y, lo), concrete * shade, normal=(-1, 0, 0))
            else:
                b.quad((near, y, lo), (far, y, lo), (far, y, hi), (near, y, hi), seat * shade,
                       normal=(0, 1, 0))
                b.quad((near, y - ROW_RISE, hi), (near, y - ROW_RISE, lo), (near, y, lo),
                       (near, y, hi), concrete * shade, normal=(1, 0, 0))
            rows.append((lo, hi, (near + far) / 2, y))
    return rows


def _end_stand(b: MeshBuilder) -> tuple[list[tuple], list[tuple]]:
    """The terrace behind the goal, its roof, lamp row and corner walls; rows and lamp glows.

    Built at the goal's end (rising toward -z); the far end is this, mirrored.
    """
    wall = (0.09, 0.09, 0.11)
    top_y = FIRST_ROW_Y + ROWS * ROW_RISE
    back_z = END_STAND_FRONT_Z - ROWS * ROW_DEPTH
    rows = _stand_rows(b, "x", 1.0, -46.0, 46.0)
    # front wall under the first row, back wall, roof
    b.quad((-46, 0, END_STAND_FRONT_Z), (46, 0, END_STAND_FRONT_Z),
           (46, FIRST_ROW_Y - ROW_RISE, END_STAND_FRONT_Z),
           (-46, FIRST_ROW_Y - ROW_RISE, END_STAND_FRONT_Z), (0.16, 0.16, 0.2), normal=(0, 0, 1))
    b.quad((-46, top_y - 0.5, back_z), (46, top_y - 0.5, back_z), (46, top_y + 7, back_z),
           (-46, top_y + 7, back_z), wall, normal=(0, 0, 1))
    roof_y = top_y + ROOF_CLEARANCE
    roof_front = END_STAND_FRONT_Z - ROOF_SET_BACK
    b.box((-47, roof_y, back_z - 1), (47, roof_y + 0.8, roof_front), (0.07, 0.07, 0.09),
          faces="yYZ")
    b.box((-47, 0.0, back_z - 1.5), (47, roof_y, back_z - 1.0), (0.07, 0.07, 0.09), faces="Z")
    for x in np.arange(-40.0, 40.1, 10.0):  # columns under the roof's front
        b.box((x - 0.2, top_y - 0.5, roof_front + 0.5), (x + 0.2, roof_y, roof_front + 0.9),
              (0.15, 0.15, 0.17), faces="xXZ")
    for sign in (-1.0, 1.0):  # walls closing the corners between this stand and the sides
        b.quad((sign * 46, 0, back_z), (sign * 46, 0, -9), (sign * 46, roof_y, -9),
               (sign * 46, roof_y, back_z), wall, normal=(-sign, 0, 0))
    lamp = (1.0, 0.98, 0.9)
    lamp_y = roof_y + 0.8
    glows = []
    front = roof_front
    for x in np.arange(-36.0, 36.1, 9.0):
        b.box((x - 2.2, lamp_y, front), (x + 2.2, lamp_y + 1.4, front + 0.3), (0.1, 0.1, 0.12),
              faces="xXyYz")
        b.quad((x - 2.0, lamp_y + 0.15, front + 0.31), (x + 2.0, lamp_y + 0.15, front + 0.31),
               (x + 2.0, lamp_y + 1.25, front + 0.31), (x - 2.0, lamp_y + 1.25, front + 0.31),
               lamp, lit=0.0, normal=(0, 0, 1))
        for i in range(4):
            glows.append((x - 1.5 + i, lamp_y + 0.7, front + 0.5, 1.3, 1.0, 0.96, 0.85))
        glows.append((x, lamp_y + 0.7, front + 0.6, 6.0, 0.42, 0.41, 0.37))
    return rows, glows


def _side_stands(b: MeshBuilder) -> list[tuple]:
    """The two terraces along the touchlines; returns (sign, rows) for each."""
    wall = (0.09, 0.09, 0.11)
    top_y = FIRST_ROW_Y + ROWS * ROW_RISE
    roof_y = top_y + ROOF_CLEARANCE
    side_rows = []
    for sign in (-1.0, 1.0):
        side_rows.append((sign, _stand_rows(b, "z", sign, -9.0, 116.0)))
        xb = sign * (SIDE_STAND_FRONT_X + ROWS * ROW_DEPTH)
        xf = sign * SIDE_STAND_FRONT_X
        b.quad((xf, 0, -9), (xf, 0, 116), (xf, FIRST_ROW_Y - ROW_RISE, 116),
               (xf, FIRST_ROW_Y - ROW_RISE, -9), (0.16, 0.16, 0.2), normal=(-sign, 0, 0))
        b.quad((xb, top_y - 0.5, -9), (xb, top_y - 0.5, 116), (xb, top_y + 7, 116),
               (xb, top_y + 7, -9), wall, normal=(-sign, 0, 0))
        xr = xf + 3.0 * sign
        lo_x, hi_x = min(xb + sign, xr), max(xb + sign, xr)
        b.box((lo_x, roof_y, -10), (hi_x, roof_y + 0.8, 117), (0.07, 0.07, 0.09),
              faces="yYxX")
    return side_rows


def _mirror_z(block: np.ndarray, columns_z: tuple[int, ...], columns_nz: tuple[int, ...] = ()
              ) -> np.ndarray:
    """The same geometry seen from the pitch's other end: z -> PITCH_LENGTH - z."""
    out = np.array(block, dtype=np.float32, copy=True)
    for c in columns_z:
        out[:, c] = PITCH_LENGTH - out[:, c]
    for c in columns_nz:
        out[:, c] = -out[:, c]
    return out


def _crowd(end_rows, side_rows, rng: np.random.Generator, far_rows=()) -> np.ndarray:
    """Blocks of CROWD_BLOCK spectators along each terrace: one instance row each.

    Returns (k, 6): the block's first seat x, y, z, the cosine and sine of its facing (about y;
    facing 0 looks along +z, out of the end stand) and the block's number. The shader spreads the
    seats along the row.
    """
    step = CROWD_BLOCK * SEAT_SPACING
    blocks = []
    for lo, hi, d, y in end_rows:
        for x in np.arange(lo + 0.5, hi - step, step):
            blocks.append((x, y, d, 0.0))
    for lo, hi, d, y in far_rows:  # facing -z: the block's row runs toward -x from its start
        for x in np.arange(lo + 0.5, hi - step, step):
            blocks.append((x + step - SEAT_SPACING, y, PITCH_LENGTH - d, math.pi))
    for sign, rows in side_rows:
        for lo, hi, d, y in rows:
            z0, z1 = max(lo, -8.0) + 0.5, min(hi, 46.0)
            starts = np.arange(z0, z1 - step, step)
            if sign < 0:  # this stand's rows run toward -z (see the facing's rotation)
                starts = starts + step - SEAT_SPACING
            for z in starts:
                blocks.append((d, y, z, -sign * math.pi / 2))
    raw = np.array(blocks, dtype=np.float64)
    crowd = np.empty((len(raw), 6), dtype=np.float32)
    crowd[:, 0:3] = raw[:, 0:3]
    crowd[:, 0] += rng.uniform(-0.08, 0.08, len(crowd))
    crowd[:, 3] = np.cos(raw[:, 3])
    crowd[:, 4] = np.sin(raw[:, 3])
    crowd[:, 5] = np.arange(len(crowd))  # the block's own number: its fans' looks hash from it
    return crowd


def crowd_centres(crowd: np.ndarray) -> np.ndarray:
    """The middle of each block's row of seats (for culling blocks the camera cannot see)."""
    along = (CROWD_BLOCK - 1) * SEAT_SPACING / 2
    c, s = crowd[:, 3].astype(np.float64), crowd[:, 4].astype(np.float64)
    centre = crowd[:, 0:3].astype(np.float64).copy()
    centre[:, 0] += along * c
    centre[:, 2] -= along * s
    centre[:, 1] += 0.6
    return centre


def _towers(b: MeshBuilder) -> np.ndarray:
    """Four floodlight towers with lamp banks facing the centre spot; returns their glows."""
    steel = (0.25, 0.26, 0.3)
    lamp = (1.0, 0.98, 0.9)
    glows = []
    centre = np.array([0.0, 0.0, PITCH_LENGTH / 2])
    for tx, ty, tz in FLOODLIGHTS:
        b.box((tx - 0.6, 0.0, tz - 0.6), (tx + 0.6, ty - 2, tz + 0.6), steel)
        to_pitch = centre - np.array([tx, ty, tz])
        to_pitch[1] = 0.0
        f = to_pitch / np.linalg.norm(to_pitch)
        side = np.array([f[2], 0.0, -f[0]])
        c = np.array([tx, ty, tz]) + f * 0.8
        up = np.array([0.0, 1.0, 0.0])
        tilt = up * 0.85 - f * 0.5
        tilt /= np.linalg.norm(tilt)
        half_w, half_h = 5.0, 2.6
        corners = [c - side * half_w - tilt * half_h, c + side * half_w - tilt * half_h,
                   c + side * half_w + tilt * half_h, c - side * half_w + tilt * half_h]
        b.quad(*[p - f * 0.3 for p in corners], (0.12, 0.12, 0.14))
        normal = np.cross(corners[1] - corners[0], corners[2] - corners[0])
        if np.dot(normal, f) < 0:
            corners = corners[::-1]
        b.quad(*corners, lamp, lit=0.0)
        for i in range(5):
            for j in range(3):
                p = c + side * (-4.0 + 2.0 * i) + tilt * (-1.6 + 1.6 * j) + f * 0.2
                glows.append((*p, 3.4, 1.0, 0.95, 0.8))
        halo = c + f * 0.5
        glows.append((*halo, 14.0, 0.45, 0.45, 0.42))
    return np.array(glows, dtype=np.float32)


def _roof_lamps(b: MeshBuilder) -> list[tuple]:
    """Lamp banks along the side stands' roof edges (the end stands carry their own)."""
    lamp = (1.0, 0.98, 0.9)
    roof_y = FIRST_ROW_Y + ROWS * ROW_RISE + ROOF_CLEARANCE + 0.8
    glows = []
    for sign in (-1.0, 1.0):
        xe = sign * (SIDE_STAND_FRONT_X + 3.0)
        for z in np.arange(-4.0, 100.0, 12.0):
            b.box((min(xe, xe + 0.3 * sign), roof_y, z - 2.2),
                  (max(xe, xe + 0.3 * sign), roof_y + 1.4, z + 2.2), (0.1, 0.1, 0.12))
            xq = xe - 0.01 * sign
            b.quad((xq, roof_y + 0.15, z - 2.0), (xq, roof_y + 0.15, z + 2.0),
                   (xq, roof_y + 1.25, z + 2.0), (xq, roof_y + 1.25, z - 2.0), lamp, lit=0.0,
                   normal=(-sign, 0, 0))
            for i in range(4):
                glows.append((xq - 0.2 * sign, roof_y + 0.7, z - 1.5 + i, 1.3, 1.0, 0.96, 0.85))
            glows.append((xq - 0.3 * sign, roof_y + 0.7, z, 6.0, 0.42, 0.41, 0.37))
    return glows


def build_stadium(seed: int = 7) -> Stadium:
    """Everything that never moves, plus the crowd's and the lamps' instance data."""
    rng = np.random.default_rng(seed)
    b = MeshBuilder()
    _pitch(b)
    _markings(b)
    goal_frame(b)
    _boards(b)
    end_rows, end_glows = _end_stand(b)
    far = MeshBuilder()
    _end_stand(far)
    b._parts.append(_mirror_z(far.build(), (2,), (5,)))
    side_rows = _side_stands(b)
    crowd = _crowd(end_rows, side_rows, rng, far_rows=end_rows)
    end_glows = np.array(end_glows, dtype=np.float32)
    glows = np.concatenate([_towers(b), np.array(_roof_lamps(b), dtype=np.float32), end_glows,
                            _mirror_z(end_glows, (2,))])
    return Stadium(static=b.build(), crowd=crowd, glows=glows)
