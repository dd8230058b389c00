"""Skinned low-poly people (no GL): a mesh per look, bone matrices from the posed capsules.

Every body part is one bone, and its frame comes from the capsule that physics (a keeper) or
the kicker's pose (game.render.bodies) gives that part: origin at the capsule's first end, +y
along it toward the second, +z toward the body's front, all scaled by the torso's radius. So the
mesh follows the collision truth exactly, and a keeper who grows (a power) keeps his mesh: the
mesh is built once per look and part sizes, in those bone units, and each frame only the bone
matrices change (SKIN_VERT multiplies them on the GPU; `skin` here does the same on the CPU for
tests). A part whose capsule is a sphere (head, hands) borrows its axis from the part it hangs
on (torso, arm).

Each part's mesh is a tube of rings (SEGMENTS corners round) with an ellipsoid cap at each
end, every ring pushed out so the polygon circumscribes its ellipse: the drawn part always
contains its capsule, so the ball never passes through what is seen (tests check it pose by
pose). Around 1,000 triangles a body: llvmpipe sets each up on the drawing thread, so this is
kept low-poly (docs/ARCHITECTURE.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from game.frame import BodyLook

SEGMENTS = 6  # corners round each ring
VERTEX_FLOATS = 12  # x y z, nx ny nz, r g b, joint0 joint1, weight0 (joint1 takes the rest)
MAX_BONES = 64  # SKIN_VERT's uniform array: every body of a frame in one draw (two a part)
BOOT = (0.08, 0.08, 0.08)
# ring corners out so its sides clear the ellipse (and 2% of room, for float32 vertices)
_AROUND = 1.02 / math.cos(math.pi / SEGMENTS)
_CAP_LATITUDES = (math.radians(45.0),)  # rings of each end cap, between its rim and apex
_ALONG = 1.02 / math.cos(math.radians(22.5))  # the same for a cap's 45-degree steps

Colour = tuple[float, float, float]
Paint = Colour | Callable[[np.ndarray], np.ndarray]  # a colour, or local point -> colour


def part_kind(name: str) -> str | None:
    """What a part is dressed as, from its name ("hair": on the head already; None: a part
    the mesh has no shape for, drawn as its capsule)."""
    n = name.lower()
    for key, kind in (("hair", "hair"), ("head", "head"), ("torso", "torso"), ("pelvis", "pelvis"),
                      ("hand", "glove"), ("upper_arm", "upper_arm"), ("forearm", "forearm"),
                      ("arm", "sleeve"), ("thigh", "thigh"), ("shin", "shin"),
                      ("foot", "boot"), ("leg", "leg")):
        if key in n:
            return kind
    return None


def default_look(primary, secondary) -> BodyLook:
    """The kit for a body that comes without a look: shirt and socks primary, the rest
    secondary (what the capsule renderer wore)."""
    shirt = tuple(float(c) for c in primary)
    kit = tuple(float(c) for c in secondary)
    return BodyLook(shirt=shirt, shorts=kit, socks=shirt, gloves=kit)


# -- bone frames -----------------------------------------------------------------------------

@lru_cache(maxsize=32)
def _layout(names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray, int]:
    """Per part: the part whose axis it takes (itself, or its parent for a sphere), whether its
    frame's front is `up` rather than the body's forward (a boot points forward), and which part
    sets the unit (the torso)."""
    index = {n: i for i, n in enumerate(names)}
    donor = np.arange(len(names))
    for i, n in enumerate(names):
        kind = part_kind(n)
        if kind == "head" and "torso" in index:
            donor[i] = index["torso"]
        elif kind == "glove":
            side = n[-2:] if n[-2:] in ("_l", "_r") else ""
            for parent in (f"arm{side}", f"forearm{side}"):
                if parent in index:
                    donor[i] = index[parent]
    up_front = np.array([part_kind(n) == "boot" for n in names])
    return donor, up_front, index.get("torso", 0)


_NEXT, _LAST = np.array([1, 2, 0]), np.array([2, 0, 1])


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Row-wise u x v (np.cross costs ten times as much on a dozen rows)."""
    return u[:, _NEXT] * v[:, _LAST] - u[:, _LAST] * v[:, _NEXT]


@lru_cache(maxsize=64)
def _fronts(names: tuple[str, ...], forward: tuple[float, float, float]) -> np.ndarray:
    """(K, 3) the direction each part's frame turns its +z toward: `forward`, or up for a
    part whose front is up (a boot)."""
    _, up_front, _ = _layout(names)
    ref = np.empty((len(names), 3))
    ref[:] = np.asarray(forward, dtype=np.float64)
    ref[up_front] = (0.0, 1.0, 0.0)
    ref.flags.writeable = False
    return ref


def bone_matrices(capsules: np.ndarray, names: tuple[str, ...], forward,
                  rest_lengths: np.ndarray | None = None) -> np.ndarray:
    """(2K, 4, 4) bone-to-world matrices, two a capsule row of `capsules` (K, >= 7).

    Bone 2i sits at part i's first end; bone 2i + 1 is the same frame moved so that the
    mesh's length for the part (`rest_lengths`, torso radii; default: the capsule's own) ends
    at the capsule's second end. A vertex weighted between them by how far along the part it
    lies follows a part that is longer or shorter than the mesh was made for (the physics keeps
    a lying keeper's ends off the grass) and its caps keep their shape.
    """
    return bodies_bones([(capsules, names, forward, rest_lengths)])[0]


def bodies_bones(bodies: list[tuple]) -> list[np.ndarray]:
    """bone_matrices of several bodies, each (capsules, names, forward, rest_lengths or None),
    worked out together: a frame poses two bodies, and on a dozen rows each numpy call costs
    more than its arithmetic, so one pass over all their rows costs about what one body did.
    Every row's numbers are its own body's alone (the same as one body at a time, bit for
    bit)."""
    caps = [np.asarray(c, dtype=np.float64)[:, :7] for c, *_ in bodies]
    counts = [len(c) for c in caps]
    donors, refs, units, rests = [], [], [], []
    start = 0
    for c, (_, names, forward, rest_lengths) in zip(caps, bodies, strict=True):
        names = tuple(names)
        donor, _, torso = _layout(names)
        donors.append(donor + start)
        refs.append(_fronts(names, tuple(float(v) for v in forward)))
        unit = float(c[torso, 6]) if len(c) else 1.0
        units.append(np.full(len(c), unit))
        rests.append(None if rest_lengths is None
                     else np.asarray(rest_lengths, dtype=np.float64))
        start += len(c)
    every = np.concatenate(caps)
    a, b = every[:, 0:3], every[:, 3:6]
    d = b - a
    span = np.sqrt(np.einsum("ij,ij->i", d, d))  # each capsule's own length
    donor = np.concatenate(donors)
    length = span[donor]
    y = d[donor] / np.maximum(length, 1e-12)[:, None]
    short = length <= 1e-6
    if short.any():
        y[short] = (0.0, 1.0, 0.0)
    ref = np.concatenate(refs)
    z = ref - np.einsum("ij,ij->i", ref, y)[:, None] * y
    zn = np.sqrt(np.einsum("ij,ij->i", z, z))
    flat = zn <= 1e-4
    if flat.any():  # the front along the bone: any perpendicular will do
        z[flat] = _cross(y[flat], np.tile((1.0, 0.0, 0.0), (int(flat.sum()), 1)))
        zn[flat] = np.maximum(np.sqrt(np.einsum("ij,ij->i", z[flat], z[flat])), 1e-12)
    z /= zn[:, None]
    x = _cross(y, z)
    unit = np.concatenate(units)[:, None]
    m = np.zeros((len(every), 2, 4, 4))  # [part, its two bones]
    m[:, :, :3, 0] = (x * unit)[:, None]
    m[:, :, :3, 1] = (y * unit)[:, None]
    m[:, :, :3, 2] = (z * unit)[:, None]
    m[:, :, 3, 3] = 1.0
    m[:, 0, :3, 3] = a
    own = span / np.maximum(unit[:, 0], 1e-12)
    rest = np.concatenate([own[i - n:i] if r is None else r
                           for r, n, i in zip(rests, counts, np.cumsum(counts), strict=True)])
    m[:, 1, :3, 3] = np.where(own[:, None] > 1e-9, b - (rest[:, None] * unit) * y, a)
    return np.split(m.reshape(-1, 4, 4), 2 * np.cumsum(counts)[:-1])


def part_sizes(capsules: np.ndarray, names: tuple[str, ...]) -> tuple[tuple[float, float], ...]:
    """Each part's (length, radius) in torso radii, rounded: what a mesh is made for."""
    caps = np.asarray(capsules, dtype=np.float64)[:, :7]
    _, _, torso = _layout(tuple(names))
    unit = max(float(caps[torso, 6]), 1e-6)
    d = caps[:, 3:6] - caps[:, 0:3]
    lengths = np.round(np.sqrt(np.einsum("ij,ij->i", d, d)) / unit, 2).tolist()
    radii = np.round(caps[:, 6] / unit, 3).tolist()
    return tuple(zip(lengths, radii, strict=True))


# -- the mesh --------------------------------------------------------------------------------

@dataclass(frozen=True)
class Mesh:
    """A body's vertices (V, VERTEX_FLOATS) float32 in bone units and triangles (T, 3)."""

    vertices: np.ndarray
    triangles: np.ndarray
    names: tuple[str, ...]  # the bones, in capsule order

    @property
    def bone_of_vertex(self) -> np.ndarray:
        """The part (capsule row) each vertex belongs to: its joints are 2i and 2i + 1."""
        return self.vertices[:, 9].astype(np.int64) // 2


class _Builder:
    def __init__(self) -> None:
        self.length = 0.0  # the part being built's length: where its second joint takes over
        self.vertices: list[np.ndarray] = []
        self.triangles: list[np.ndarray] = []
        self.count = 0

    def rings(self, bone: int, rings: list[tuple[float, float, float, float, Paint]],
              apex: tuple[float | None, float | None] = (None, None)) -> None:
        """A tube through `rings` (t along the bone, rx, rz, cz: the centre's offset to the
        front, paint) with an apex below the first ring and above the last (t, or None)."""
        n = SEGMENTS
        theta = (np.arange(n) + 0.5) * 2 * math.pi / n
        cos, sin = np.cos(theta), np.sin(theta)
        ts = [r[0] for r in rings]
        verts = []
        for i, (t, rx, rz, cz, paint) in enumerate(rings):
            lo, hi = ts[max(i - 1, 0)], ts[min(i + 1, len(rings) - 1)]
            r_lo = 0.5 * (rings[max(i - 1, 0)][1] + rings[max(i - 1, 0)][2])
            r_hi = 0.5 * (rings[min(i + 1, len(rings) - 1)][1]
                          + rings[min(i + 1, len(rings) - 1)][2])
            slope = (r_hi - r_lo) / (hi - lo) if hi - lo > 1e-6 else 0.0
            pos = np.stack([rx * _AROUND * cos, np.full(n, t), cz + rz * _AROUND * sin], 1)
            nrm = np.stack([cos / max(rx, 1e-6), np.full(n, -slope / max(0.5 * (rx + rz), 1e-6)),
                            sin / max(rz, 1e-6)], 1)
            verts.append((pos, nrm, paint))
        if apex[0] is not None:
            first = rings[0]
            verts.insert(0, (np.array([[0.0, apex[0], 0.0]]), np.array([[0.0, -1.0, 0.0]]),
                             first[4]))
        if apex[1] is not None:
            last = rings[-1]
            verts.append((np.array([[0.0, apex[1], 0.0]]), np.array([[0.0, 1.0, 0.0]]),
                          last[4]))
        offsets = []
        for pos, nrm, paint in verts:
            offsets.append(self.count)
            nrm = nrm / np.linalg.norm(nrm, axis=1, keepdims=True)
            colour = (np.broadcast_to(np.asarray(paint, dtype=np.float64), pos.shape)
                      if not callable(paint) else paint(pos))
            block = np.zeros((len(pos), VERTEX_FLOATS))
            block[:, 0:3], block[:, 3:6], block[:, 6:9] = pos, nrm, colour
            block[:, 9], block[:, 10] = 2 * bone, 2 * bone + 1
            along = pos[:, 1] / self.length if self.length > 1e-9 else np.zeros(len(pos))
            block[:, 11] = 1.0 - np.clip(along, 0.0, 1.0)
            self.vertices.append(block)
            self.count += len(pos)
        tris = []
        for (p0, _, _), (p1, _, _), o0, o1 in zip(verts, verts[1:], offsets, offsets[1:],
                                                    strict=False):
            k = np.arange(n)
            # wound counter-clockwise seen from outside (the corners go +x toward +z, the
            # rings up the bone), so back-face culling drops the far side
            if len(p0) == 1:  # apex below: a fan up to the ring
                tris.append(np.stack([np.full(n, o0), o1 + k, o1 + (k + 1) % n], 1))
            elif len(p1) == 1:
                tris.append(np.stack([o0 + k, np.full(n, o1), o0 + (k + 1) % n], 1))
            else:
                tris.append(np.stack([o0 + k, o1 + (k + 1) % n, o0 + (k + 1) % n], 1))
                tris.append(np.stack([o0 + k, o1 + k, o1 + (k + 1) % n], 1))
        self.triangles.extend(tris)

    def limb(self, bone: int, bands: list[tuple[float, float, float, float, float, Paint]],
             ends: tuple[float, float] = (1.0, 1.0)) -> None:
        """Bands (t0, t1, rx, rz, cz, paint) end to end, capped by half-ellipsoids `ends[i]`
        long: each band's radii must hold the capsule's radius for the whole to hold it."""
        rings = []
        first, last = bands[0], bands[-1]
        for phi in reversed(_CAP_LATITUDES):  # the low cap, toward the band
            f = math.cos(phi) * _ALONG
            rings.append((first[0] - ends[0] * math.sin(phi) * _ALONG, first[2] * f,
                          first[3] * f, first[4] * math.cos(phi), first[5]))
        for t0, t1, rx, rz, cz, paint in bands:
            if not rings or rings[-1] != (t0, rx, rz, cz, paint):  # a band going on as it was
                rings.append((t0, rx, rz, cz, paint))
            rings.append((t1, rx, rz, cz, paint))
        for phi in _CAP_LATITUDES:
            f = math.cos(phi) * _ALONG
            rings.append((last[1] + ends[1] * math.sin(phi) * _ALONG, last[2] * f, last[3] * f,
                          last[4] * math.cos(phi), last[5]))
        self.rings(bone, rings, (first[0] - ends[0] * _ALONG, last[1] + ends[1] * _ALONG))

    def ellipsoid(self, bone: int, centre: tuple[float, float], rx: float, ry: float,
                  rz: float, paint: Paint) -> None:
        """An ellipsoid at (t, cz) on the bone, of semi-axes rx, ry (along it), rz."""
        t, cz = centre
        self.limb(bone, [(t, t, rx, rz, cz, paint)], (ry, ry))

    def mesh(self, names: tuple[str, ...]) -> Mesh:
        verts = np.concatenate(self.vertices or [np.zeros((0, VERTEX_FLOATS))])
        tris = np.concatenate(self.triangles or [np.zeros((0, 3))])
        verts, tris = verts.astype(np.float32), tris.astype(np.uint32)
        verts.flags.writeable = False
        tris.flags.writeable = False
        return Mesh(verts, tris, names)


def _hair_paint(look: BodyLook, radius: float) -> Paint:
    """The head's colour at each of its points: skin, hair by style, a headband or hat."""
    skin = np.asarray(look.skin)
    hair = np.asarray(look.hair_colour)
    style, gear = look.hair, look.headgear

    def paint(p: np.ndarray) -> np.ndarray:
        x, y, z = (p / radius).T
        if style == "short":
            covered = (y > 0.2) | ((z < -0.25) & (y > -0.35))
        elif style == "long":
            covered = (y > 0.15) | ((z < 0.1) & (y > -1.2))
        elif style == "mohawk":
            covered = (np.abs(x) < 0.45) & (y > 0.3) & (z < 0.7)
        else:
            covered = np.zeros(len(p), dtype=bool)
        out = np.where(covered[:, None], hair, skin)
        if gear in ("cap", "beanie"):
            out = np.where((y > (0.3 if gear == "cap" else 0.05))[:, None],
                           np.asarray(look.shirt if gear == "cap" else look.socks), out)
        elif gear == "headband":
            out = np.where(((y > 0.2) & (y < 0.55))[:, None], np.asarray(look.gloves), out)
        return out

    return paint


def _head(b: _Builder, bone: int, r: float, look: BodyLook) -> None:
    """A head of capsule radius r (the bone's origin at its centre, y along the trunk)."""
    paint = _hair_paint(look, r)
    b.limb(bone, [(-0.05 * r, 0.1 * r, 1.08 * r, 1.1 * r, 0.0, paint)], (1.1 * r, 1.15 * r))
    b.ellipsoid(bone, (-0.85 * r, -0.05 * r), 0.42 * r, 0.45 * r, 0.45 * r, look.skin)  # neck
    if look.hair == "long" and look.headgear != "cap":
        b.limb(bone, [(-0.9 * r, 0.2 * r, 0.95 * r, 0.5 * r, -0.6 * r, look.hair_colour)],
               (0.4 * r, 0.6 * r))
    if look.hair == "mohawk" and look.headgear == "none":
        b.ellipsoid(bone, (0.75 * r, -0.15 * r), 0.22 * r, 0.6 * r, 0.85 * r, look.hair_colour)
    if look.headgear == "cap":  # the peak, out over the eyes
        b.ellipsoid(bone, (0.38 * r, 0.95 * r), 0.8 * r, 0.08 * r, 0.55 * r, look.shorts)
    elif look.headgear == "beanie":  # a taller crown and a bobble on top
        b.ellipsoid(bone, (0.55 * r, -0.05 * r), 0.95 * r, 0.75 * r, 1.0 * r, look.socks)
        b.ellipsoid(bone, (1.45 * r, -0.05 * r), 0.32 * r, 0.32 * r, 0.32 * r, look.gloves)


def _part(b: _Builder, bone: int, kind: str, length: float, r: float, look: BodyLook) -> None:
    """One part's rings, in bone units (torso radii): `length` and `r` are its capsule's."""
    L, k = length, look.bulk
    shirt, shorts, socks, gloves, skin = look.shirt, look.shorts, look.socks, look.gloves, \
        look.skin
    if kind == "head":
        _head(b, bone, r, look)
    elif kind == "torso":
        w = 1.0 + 1.3 * (k - 1.0)  # a broad keeper is broad round the middle too
        b.limb(bone, [(-0.55 * r, 0.12 * r, 1.15 * w * r, 1.0 * r, 0.0, shorts),
                      (0.12 * r, 0.45 * L, 1.05 * w * r, 1.0 * k * r, 0.0, shirt),
                      (0.45 * L, L, 1.45 * k * r, 1.08 * r, 0.0, shirt)], (1.0 * r, 1.0 * r))
    elif kind == "pelvis":
        b.limb(bone, [(0.0, L, 1.05 * r, 1.05 * r, 0.0, shorts)], (1.0 * r, 1.0 * r))
    elif kind == "sleeve":  # a keeper's long sleeve down to the glove's cuff
        b.limb(bone, [(0.0, 0.45 * L, 1.35 * k * r, 1.3 * k * r, 0.0, shirt),
                      (0.45 * L, 0.86 * L, 1.12 * k * r, 1.1 * k * r, 0.0, shirt),
                      (0.86 * L, L, 1.25 * r, 1.25 * r, 0.0, gloves)], (1.0 * r, 1.0 * r))
    elif kind == "glove":
        b.limb(bone, [(-0.2 * r, 0.35 * r, 1.3 * r, 1.05 * r, 0.0, gloves)], (1.0 * r, 1.15 * r))
    elif kind == "leg":  # shorts, knee, sock, boot: the keeper's straight leg
        b.limb(bone, [(0.0, 0.3 * L, 1.5 * k * r, 1.35 * k * r, 0.0, shorts),
                      (0.3 * L, 0.45 * L, 1.12 * k * r, 1.1 * k * r, 0.0, skin),
                      (0.45 * L, 0.62 * L, 1.22 * k * r, 1.22 * k * r, 0.0, socks),
                      (0.62 * L, 0.86 * L, 1.05 * r, 1.05 * r, 0.0, socks),
                      (0.86 * L, L, 1.12 * r, 1.9 * r, 0.75 * r, BOOT)], (1.0 * r, 1.0 * r))
    elif kind == "thigh":
        b.limb(bone, [(0.0, 0.5 * L, 1.3 * k * r, 1.25 * k * r, 0.0, shorts),
                      (0.5 * L, L, 1.05 * k * r, 1.05 * k * r, 0.0, skin)], (1.0 * r, 1.0 * r))
    elif kind == "shin":
        b.limb(bone, [(0.0, 0.2 * L, 1.05 * r, 1.05 * r, 0.0, skin),
                      (0.2 * L, 0.55 * L, 1.2 * k * r, 1.2 * k * r, 0.0, socks),
                      (0.55 * L, L, 1.02 * r, 1.02 * r, 0.0, socks)], (1.0 * r, 1.0 * r))
    elif kind == "boot":
        b.limb(bone, [(0.0, L, 1.25 * r, 1.1 * r, 0.2 * r, BOOT)], (1.0 * r, 1.2 * r))
    elif kind == "upper_arm":
        b.limb(bone, [(0.0, 0.5 * L, 1.35 * k * r, 1.3 * k * r, 0.0, shirt),
                      (0.5 * L, L, 1.05 * r, 1.05 * r, 0.0, skin)], (1.0 * r, 1.0 * r))
    elif kind == "forearm":
        b.limb(bone, [(0.0, L, 1.05 * r, 1.05 * r, 0.0, skin)], (1.0 * r, 1.5 * r))


@lru_cache(maxsize=32)
def body_mesh(look: BodyLook, names: tuple[str, ...],
              sizes: tuple[tuple[float, float], ...]) -> Mesh:
    """The mesh of a body dressed in `look`, for parts `names` of `sizes` (part_sizes)."""
    b = _Builder()
    for bone, (name, (length, r)) in enumerate(zip(names, sizes, strict=True)):
        kind = part_kind(name)
        if kind is not None:
            b.length = length
            _part(b, bone, kind, length, r, look)
    return b.mesh(names)


def _sentinel(slot: int) -> tuple[float, float, float]:
    """A colour no kit wears (exact in float32) that stands for kit slot `slot`."""
    return (0.5, 0.25, (slot + 1) / 16.0)


@lru_cache(maxsize=32)
def kit_slots(look: BodyLook, names: tuple[str, ...],
              sizes: tuple[tuple[float, float], ...]) -> np.ndarray:
    """(V,) int8: which kit part (game.content.models.KIT_SLOTS) each vertex of
    body_mesh(look, names, sizes) wears, -1 for none (boots): the same body built in colours
    that stand for the slots, read back vertex by vertex."""
    from game.content.models import KIT_SLOTS

    coded = replace(look, **{slot if slot != "hair" else "hair_colour": _sentinel(i)
                             for i, slot in enumerate(KIT_SLOTS)}, model=None)
    colours = body_mesh(coded, names, sizes).vertices[:, 6:9]
    out = np.full(len(colours), -1, dtype=np.int8)
    for i in range(len(KIT_SLOTS)):
        out[np.all(colours == np.asarray(_sentinel(i), dtype=np.float32), axis=1)] = i
    out.flags.writeable = False
    return out


def look_colours(look: BodyLook) -> np.ndarray:
    """(len(KIT_SLOTS), 3) the look's colour for each kit slot."""
    from game.content.models import KIT_SLOTS

    return np.array([getattr(look, slot if slot != "hair" else "hair_colour")
                     for slot in KIT_SLOTS], dtype=np.float32)


def kit_painted(mesh: Mesh, kit: np.ndarray, look: BodyLook) -> Mesh:
    """`mesh` with each vertex of a kit slot (kit[v] >= 0) in the look's colour for it."""
    verts = mesh.vertices.copy()
    kit = np.asarray(kit)
    on = kit >= 0
    verts[on, 6:9] = look_colours(look)[kit[on]]
    verts.flags.writeable = False
    return Mesh(verts, mesh.triangles, mesh.names)


def skin(mesh: Mesh, bones: np.ndarray) -> np.ndarray:
    """(V, 3) world positions: SKIN_VERT's sum on the CPU (tests, tools)."""
    v = mesh.vertices.astype(np.float64)
    p = np.c_[v[:, 0:3], np.ones(len(v))]
    j0, j1, w = v[:, 9].astype(int), v[:, 10].astype(int), v[:, 11:12]
    first = np.einsum("vij,vj->vi", bones[j0], p)[:, :3]
    second = np.einsum("vij,vj->vi", bones[j1], p)[:, :3]
    return w * first + (1.0 - w) * second


# -- the bodies of a frame -------------------------------------------------------------------

KEEPER_FORWARD = (0.0, 0.0, 1.0)  # keepers face the kicker
KICKER_SHORTS = (0.95, 0.95, 0.95)


@dataclass(frozen=True)
class Figure:
    """One body to draw: its mesh (and the mesh's cache key) and this frame's bones."""

    key: tuple
    mesh: Mesh
    bones: np.ndarray  # (B, 4, 4)


_REST: dict[tuple, tuple[tuple, np.ndarray]] = {}  # (look, names, radii) -> the mesh's sizes
_LAST_POSE: dict[tuple, tuple[tuple, Figure]] = {}  # the same -> its last pose and figure


def figure(capsules: np.ndarray, names: tuple[str, ...], look: BodyLook, forward) -> Figure:
    """A body posed by `capsules`. Its mesh is made for the part sizes first seen with this
    look and these radii, and kept while the physics moves a part's ends (bone_matrices)."""
    return posed([(capsules, names, look, forward)])[0]


def posed(bodies: list[tuple]) -> list[Figure]:
    """figure() of each (capsules, names, look, forward), the moved ones' bones worked out
    together (bodies_bones); a body standing still keeps last frame's figure."""
    out: list[Figure | None] = []
    moved = []
    for capsules, names, look, forward in bodies:
        caps = np.asarray(capsules, dtype=np.float64)[:, :7]
        _, _, torso = _layout(names)
        radii = tuple(np.round(caps[:, 6] / max(float(caps[torso, 6]), 1e-6), 3).tolist())
        key = (look, names, radii)
        rest = _REST.get(key)
        if rest is None:
            if len(_REST) > 64:
                _REST.clear()
            sizes = part_sizes(caps, names)
            rest = _REST[key] = (sizes, np.array([size[0] for size in sizes]))
        pose = (caps.tobytes(), tuple(forward))
        last = _LAST_POSE.get(key)
        if last is not None and last[0] == pose:  # standing still: last frame's bones
            out.append(last[1])
            continue
        mesh, lengths = look_mesh(look, names, rest[0], rest[1])
        moved.append((len(out), key, pose, mesh, (caps, names, forward, lengths)))
        out.append(None)
    if moved:
        bones = bodies_bones([m[4] for m in moved])
        for (i, key, pose, mesh, _), b in zip(moved, bones, strict=True):
            shape = out[i] = Figure(key, mesh, b)
            if len(_LAST_POSE) > 16:
                _LAST_POSE.clear()
            _LAST_POSE[key] = (pose, shape)
    return [f for f in out if f is not None]


def look_mesh(look: BodyLook, names: tuple[str, ...], sizes: tuple,
              lengths: np.ndarray) -> tuple[Mesh, np.ndarray]:
    """The mesh a body wears and the part lengths it was made for (bone_matrices' rest
    lengths): the look's glTF model (game.render.skinned_model) when it has joints for every
    part, else the generated body for `sizes` (the kicker's legs are not a keeper's)."""
    if getattr(look, "model", None) is not None:
        from game.render.skinned_model import NoSkeleton, painted_model_mesh

        try:
            return painted_model_mesh(look, names, sizes)
        except NoSkeleton:
            pass
    return body_mesh(look, names, sizes), lengths


def kicker_look(kicker) -> BodyLook:
    """The kicker's kit: his look, or his shirt colour and white shorts."""
    if getattr(kicker, "look", None) is not None:
        return kicker.look
    shirt = tuple(float(c) for c in kicker.primary)
    return BodyLook(shirt=shirt, shorts=KICKER_SHORTS, socks=tuple(0.85 * c for c in shirt))


def figures_of(keepers, kicker) -> list[Figure]:
    """The skinned bodies of a frame: each keeper (BodyView) as physics posed him, then the
    kicker (KickerView) as game.render.bodies poses him."""
    from game.render.bodies import kicker_parts

    bodies = []
    for body in keepers:
        names = tuple(body.names)
        caps = np.asarray(body.capsules, dtype=np.float64).reshape(-1, 7)
        if len(names) != len(caps) or not len(caps):
            continue
        look = body.look or default_look(body.primary, body.secondary)
        yaw = float(getattr(body, "facing", 0.0))
        forward = KEEPER_FORWARD if yaw == 0.0 else (math.sin(yaw), 0.0, math.cos(yaw))
        bodies.append((caps, names, look, forward))
    keeping = len(bodies)
    if kicker is not None:
        rows, names = kicker_parts(kicker)
        yaw = float(kicker.facing)
        bodies.append((rows[:, :7], names, kicker_look(kicker),
                       (math.sin(yaw), 0.0, -math.cos(yaw))))
    # a keeper with no mesh has every part drawn as its capsule; the kicker is always drawn
    return [f for i, f in enumerate(posed(bodies)) if i >= keeping or len(f.mesh.vertices)]


def joined_mesh(figures: list[Figure]) -> Mesh:
    """The figures' meshes in one, each one's joints moved past the bones of those before."""
    verts, tris, names = [], [], []
    count = bones = 0
    for f in figures:
        v = f.mesh.vertices.copy()
        v[:, 9:11] += bones
        verts.append(v)
        tris.append(f.mesh.triangles + count)
        names += f.mesh.names
        count += len(v)
        bones += len(f.bones)
    return Mesh(np.concatenate(verts), np.concatenate(tris), tuple(names))


def untraced_rows(body, rows: np.ndarray | None = None) -> np.ndarray:
    """A keeper's capsule rows (game.render.bodies.body_rows; `rows`: those, where the caller
    has them already) for the parts the skinned mesh has no shape for (a name it does not
    know): those are still drawn as traced capsules."""
    from game.render.bodies import body_rows

    if rows is None:
        rows = body_rows(body)
    names = tuple(body.names)
    if len(names) != len(np.asarray(body.capsules).reshape(-1, 7)):
        return rows  # parts without names: no mesh (figures_of), all capsules
    return rows[_untraced(names)]


@lru_cache(maxsize=32)
def _untraced(names: tuple[str, ...]) -> list[int]:
    """Which of these parts the mesh has no shape for (the same for a body's whole life)."""
    return [i for i, n in enumerate(names) if part_kind(n) is None]
