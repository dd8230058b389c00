"""Cloth topology: masses, the seed's three spring families, pins, triangles and UVs.

A cloth is built once from one or more rectangular patches of masses (a flag is one patch; the
net is a roof, a back and two sides sharing their edge masses). Springs are stored family by
family, structural first, then shear, then flexion, so the kernels can constrain a prefix of
them. Per-spring stiffness is k = EA / l0 (one material, any mesh spacing). All arrays are
contiguous float64 / int32 and are updated in place, so views handed to the renderer stay live.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from game.physics.constants import AIR_DENSITY, GRAVITY

FAMILIES = ("structural", "shear", "flexion")
TETHER_PINS = 32  # a cloth with at most this many pins tethers each mass to TETHER_SPREAD more
TETHER_SPREAD = 3


def patch_springs(ids: np.ndarray) -> dict[str, np.ndarray]:
    """The seed's springs inside one patch of mass indices ids[i, j], family by family.

    structural: [i,j]-[i+1,j] and [i,j]-[i,j+1]; shear: [i,j]-[i+1,j+1] and [i+1,j]-[i,j+1];
    flexion: [i,j]-[i+2,j] and [i,j]-[i,j+2].
    """
    def pairs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.stack([a.ravel(), b.ravel()], axis=1)

    return {
        "structural": np.concatenate([pairs(ids[:-1, :], ids[1:, :]),
                                      pairs(ids[:, :-1], ids[:, 1:])]),
        "shear": np.concatenate([pairs(ids[:-1, :-1], ids[1:, 1:]),
                                 pairs(ids[1:, :-1], ids[:-1, 1:])]),
        "flexion": np.concatenate([pairs(ids[:-2, :], ids[2:, :]),
                                   pairs(ids[:, :-2], ids[:, 2:])]),
    }


def patch_triangles(ids: np.ndarray) -> np.ndarray:
    """Two triangles per cell of a patch, wound the same way everywhere."""
    a = ids[:-1, :-1].ravel()
    b = ids[1:, :-1].ravel()
    c = ids[1:, 1:].ravel()
    d = ids[:-1, 1:].ravel()
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def index_runs(items: np.ndarray) -> np.ndarray:
    """(R, 2) int32 rows (first item, count): the maximal stretches of consecutive items (rows of
    masses) in which every column goes up by one from item to item.

    In such a run the ends sit at fixed index offsets, so the kernels handle it with straight
    loops over contiguous slices (vectorised) instead of a scatter per item. A grid patch's
    springs and triangles come in runs as built (a row, or a whole family direction); anything
    else is a run of one. The runs only describe the items' order; they never reorder them.
    """
    if len(items) == 0:
        return np.zeros((0, 2), dtype=np.int32)
    step = (np.diff(items, axis=0) == 1).all(axis=1)
    starts = np.flatnonzero(np.concatenate([[True], ~step]))
    counts = np.diff(np.concatenate([starts, [len(items)]]))
    return np.ascontiguousarray(np.stack([starts, counts], axis=1), dtype=np.int32)


# the springs of a grid patch by direction (di, dj) from their lower-indexed end [i, j] to
# the other [i + di, j + dj]: structural, shear (both diagonals), flexion
GRID_DIRECTIONS = ((1, 0), (0, 1), (1, 1), (1, -1), (2, 0), (0, 2))
# rows of grid_springs' layout: per direction of cloth.GRID_DIRECTIONS the stiffness, the
# rest length and the Provot limit of the spring from each mass; the spring's force on that
# mass (scratch: x of the six directions, then y, then z, kernels.grid_patch_step); then the
# positions x, y, z (scratch); a row of counts and the patch table (G_INFO: the
# directions that hold constrained springs, the patches, the other springs, then per patch
# its first mass, its mass count, its nv and the layout column of its first mass); and the
# springs that are in no patch's grid (the net's seams): their ends, stiffness, rest length;
# and the constraint's schedule over several patches (G_STEPS)
G_STIFF = 0
G_REST = 6
G_LIMIT = 12
G_FORCE = 18  # 18 rows: component c of direction d in row G_FORCE + 6 c + d
G_POS = 36
G_INFO = 39
G_OTHER = 40  # rows G_OTHER .. G_OTHER + 3: first end, second end, stiffness, rest length
# step k: entries 4 k .. 4 k + 3: (patch, direction, -, -) searched over the patch's layout
# row, or (-1, first run, first spring, end spring) run by run (kernels.patch_provot_pass)
G_STEPS = 44
N_GRID_ROWS = 45
INFO_DIRECTIONS = 0  # entries of the G_INFO row
INFO_PATCHES = 1
INFO_OTHER = 2
INFO_STEPS = 3
INFO_TABLE = 4  # patch p: entries INFO_TABLE + 4 p .. + 3: first mass, count, nv, column


def empty_layout() -> np.ndarray:
    """A layout of no patch, no spring and no constraint step (every G_INFO count 0): what a
    frame with no net takes in the place of the net's (driver.net_layout), so it runs the
    kernel the net's frames compiled and touches nothing."""
    return np.zeros((N_GRID_ROWS, 1))


def grid_shape(n: int, triangles: np.ndarray) -> int:
    """The masses per column nv if a cloth of n masses is one grid patch (its triangles are
    exactly patch_triangles of the ids i nv + j), else 0."""
    if len(triangles) == 0:
        return 0
    nv = int(triangles[0, 1] - triangles[0, 0])
    if nv < 2 or n % nv != 0 or n // nv < 2:
        return 0
    ids = np.arange(n).reshape(n // nv, nv)
    return nv if np.array_equal(triangles, patch_triangles(ids)) else 0


def grid_springs(n: int, springs: np.ndarray, stiffness: np.ndarray, rest: np.ndarray,
                 max_length: np.ndarray, n_constrained: int, nv: int) -> np.ndarray | None:
    """The springs of a cloth that is one grid patch (masses i nv + j) laid out by mass and
    direction for kernels.grid_forces_integrate and kernels.grid_provot_pass (patch_layout
    with that one patch). None unless every spring is such a pair, each once, and the springs
    come in the layout's order (direction by direction, by lower mass), which is then the
    constraint's Gauss-Seidel order too."""
    return patch_layout(n, springs, stiffness, rest, max_length, n_constrained,
                        np.array([[0, n // nv, nv]]), one_patch=True)


def patch_layout(n: int, springs: np.ndarray, stiffness: np.ndarray, rest: np.ndarray,
                 max_length: np.ndarray, n_constrained: int, patches: np.ndarray,
                 one_patch: bool = False) -> np.ndarray | None:
    """The springs of a cloth made of grid patches (`patches`: rows (first mass, nu, nv), each
    patch the masses first + i nv + j, together all masses in order) laid out per patch by mass
    and direction for kernels.grid_forces_integrate: (N_GRID_ROWS, W) float64. Patch p's masses
    sit in columns c_p + m - first_p, with 2 nv_p pad columns before and after them (the
    longest offset, so a neighbour off either end of the patch reads a pad). Per direction d
    of GRID_DIRECTIONS, rows G_STIFF + d, G_REST + d and G_LIMIT + d hold the stiffness, rest
    length and Provot limit of the spring from mass m along d (stiffness and rest 0, limit inf
    where there is none or it is not constrained: the edges, the pins' own springs, the
    pads); then the kernels' scratch rows, the G_INFO row (the counts and the patch table,
    INFO_*), and the springs in no patch's grid (both ends in no one patch, or at no grid
    offset: the net's seams) in rows G_OTHER .. G_OTHER + 3, in their build order.

    With `one_patch` (a flag: grid_springs) every spring must be in the grid, each once, in
    the layout's order (the constraint's Gauss-Seidel order), else None. The same numbers as
    the spring arrays (copied, not recomputed)."""
    patches = np.asarray(patches, dtype=np.int64).reshape(-1, 3)
    counts = patches[:, 1] * patches[:, 2]
    if (len(patches) == 0 or (patches[:, 2] < 2).any() or (patches[:, 1] < 1).any()
            or not np.array_equal(patches[:, 0], np.concatenate([[0], np.cumsum(counts)[:-1]]))
            or counts.sum() != n):
        return None
    lo = springs.min(axis=1).astype(np.int64)
    hi = springs.max(axis=1).astype(np.int64)
    which = np.searchsorted(patches[:, 0], lo, side="right") - 1
    first = patches[which, 0]
    nvs = patches[which, 2]
    a, b = lo - first, hi - first
    di = b // nvs - a // nvs
    dj = b % nvs - a % nvs
    direction = np.full(len(springs), -1)
    for d, (e, f) in enumerate(GRID_DIRECTIONS):
        direction[(di == e) & (dj == f) & (b < counts[which])] = d
    pads = 2 * patches[:, 2]
    column = np.concatenate([[0], np.cumsum(counts + 2 * pads)[:-1]]) + pads
    span = int((counts + 2 * pads).sum())  # the patches' columns
    place = direction * span + column[which] + a
    in_grid = direction >= 0
    # two springs on one pair of masses (the net: a side's shear spring on the roof's
    # flexion pair at their seam): the first takes the place, the second is another spring
    _, first_seen = np.unique(np.where(in_grid, place, -1 - np.arange(len(springs))),
                              return_index=True)
    taken = np.zeros(len(springs), dtype=bool)
    taken[first_seen] = True
    in_grid &= taken
    other = np.flatnonzero(~in_grid)
    steps = [] if one_patch else constraint_steps(springs, n_constrained, which, direction,
                                                  in_grid)
    width = max(span, len(other), INFO_TABLE + 4 * len(patches), 4 * len(steps))
    slot = direction * width + column[which] + a
    if one_patch and (len(patches) != 1 or len(other) or not (np.diff(slot) > 0).all()):
        return None
    layout = np.zeros((N_GRID_ROWS, width))
    dirs = len(GRID_DIRECTIONS)
    grid = np.flatnonzero(in_grid)
    layout[G_STIFF:G_STIFF + dirs].reshape(-1)[slot[grid]] = stiffness[grid]
    layout[G_REST:G_REST + dirs].reshape(-1)[slot[grid]] = rest[grid]
    limits = layout[G_LIMIT:G_LIMIT + dirs].reshape(-1)
    limits[:] = np.inf
    held = grid[grid < n_constrained]
    limits[slot[held]] = max_length[held]
    info = layout[G_INFO]
    info[INFO_DIRECTIONS] = direction[n_constrained - 1] + 1 if n_constrained else 0
    info[INFO_PATCHES] = len(patches)
    info[INFO_OTHER] = len(other)
    table = np.stack([patches[:, 0], counts, patches[:, 2], column], axis=1)
    info[INFO_TABLE:INFO_TABLE + table.size] = table.ravel()
    info[INFO_STEPS] = len(steps)
    layout[G_STEPS, :4 * len(steps)] = np.array(steps, dtype=np.float64).ravel()
    layout[G_OTHER, :len(other)] = springs[other, 0]
    layout[G_OTHER + 1, :len(other)] = springs[other, 1]
    layout[G_OTHER + 2, :len(other)] = stiffness[other]
    layout[G_OTHER + 3, :len(other)] = rest[other]
    return layout


def constraint_steps(springs: np.ndarray, n_constrained: int, patch: np.ndarray,
                     direction: np.ndarray, in_grid: np.ndarray) -> list[tuple[int, ...]]:
    """Provot's pass over a cloth of several patches as steps in its Gauss-Seidel order (the
    springs' build order, [0, n_constrained)): a stretch of springs that is all of one patch's
    constrained springs along one direction, in the layout's order, is searched over that
    layout row (patch, direction, 0, 0); everything between goes run by run (-1, the run
    holding its first spring, first spring, end). The same springs in the same order either
    way (kernels.patch_provot_pass: bit for bit provot_pass's)."""
    key = np.where(in_grid, patch * len(GRID_DIRECTIONS) + direction, -1)[:n_constrained]
    cuts = np.flatnonzero(np.diff(key)) + 1
    starts = np.concatenate([[0], cuts]) if n_constrained else np.zeros(0, dtype=np.int64)
    ends = np.concatenate([cuts, [n_constrained]]) if n_constrained else starts
    whole = {k: int((key == k).sum()) for k in np.unique(key) if k >= 0}
    lower = springs[:n_constrained].min(axis=1)
    run_starts = index_runs(springs)[:, 0]
    steps: list[tuple[int, ...]] = []
    for a, b in zip(starts.tolist(), ends.tolist(), strict=True):
        k = int(key[a])
        if k >= 0 and whole[k] == b - a and (np.diff(lower[a:b]) > 0).all():
            steps.append((k // len(GRID_DIRECTIONS), k % len(GRID_DIRECTIONS), 0, 0))
        elif steps and steps[-1][0] < 0:
            steps[-1] = steps[-1][:3] + (b,)  # runs after runs: one step
        else:
            steps.append((-1, int(np.searchsorted(run_starts, a, side="right") - 1), a, b))
    return steps


def grid_blocks(n: int, patches: list[np.ndarray]) -> np.ndarray | None:
    """The grid patches of a cloth built from `patches` (build_cloth): per patch, the masses it
    brings that no earlier patch had (a side of the net: all but its edges shared with the roof
    and the back), as a row (first mass, nu, nv) when they are the rectangle first + i nv + j of
    its ids, in mass order. None unless that holds for every patch and the rows cover the
    masses 0 .. n - 1 in order (kernels.grid_forces_integrate then gathers them)."""
    seen = np.zeros(n, dtype=bool)
    rows = []
    for ids in patches:
        fresh = ~seen[ids]
        seen[ids] = True
        i, j = np.nonzero(fresh)
        if len(i) == 0:
            continue
        block = ids[i.min():i.max() + 1, j.min():j.max() + 1]
        start = int(block[0, 0])
        if (block.size != len(i) or not np.array_equal(
                block, start + np.arange(block.size).reshape(block.shape))):
            return None
        rows.append((start, block.shape[0], block.shape[1]))
    rows.sort()
    table = np.array(rows, dtype=np.int64).reshape(-1, 3)
    if (table[:, 2] < 2).any() or not np.array_equal(
            table[:, 0], np.concatenate([[0], np.cumsum(table[:, 1] * table[:, 2])[:-1]])):
        return None
    return table if int((table[:, 1] * table[:, 2]).sum()) == n else None


def unique_pairs(pairs: np.ndarray) -> np.ndarray:
    """Drop repeated springs (patches share edges), keeping first-seen order for locality."""
    if len(pairs) == 0:
        return pairs.reshape(0, 2)
    key = np.sort(pairs, axis=1)
    _, first = np.unique(key, axis=0, return_index=True)
    return pairs[np.sort(first)]


@dataclass
class ClothMaterial:
    """Numbers of one cloth's material (see PhysicsPreset for where they come from)."""

    ea: tuple[float, float, float]  # N, per family (structural, shear, flexion)
    tau: tuple[float | None, float | None, float | None]  # Provot's critical rates
    damping: float  # 1/s
    wind: float  # C_vi per unit area
    slack: float = 0.0  # rest lengths longer than the built distances by this share
    # skin-friction coefficient C_f of each side (tangential air force 0.5 rho C_f A |w_t| w_t
    # per side, both sides)
    skin_friction: float = 0.0


@dataclass
class Cloth:
    """One mass-spring cloth. positions/velocities are (N, 3) float64, updated in place."""

    name: str
    positions: np.ndarray
    velocities: np.ndarray
    rest_positions: np.ndarray
    masses: np.ndarray
    inv_mass: np.ndarray  # 0 for pinned masses
    springs: np.ndarray  # (S, 2) int32, structural then shear then flexion
    stiffness: np.ndarray  # (S,) N/m
    rest_length: np.ndarray  # (S,) m
    max_length: np.ndarray  # (S,) m (inf: unconstrained)
    family_counts: tuple[int, int, int]
    triangles: np.ndarray  # (T, 3) int32
    wind_coefficient: np.ndarray  # (N,) C_vi per mass
    skin_coefficient: np.ndarray  # (N,) C_skin per mass: 0.5 rho (2 sides) C_f area
    damping: np.ndarray  # (N,) C_dis per mass
    uvs: np.ndarray | None = None  # (N, 2) float32
    substeps: int = 0  # substeps taken since construction (for the world's step counts)
    resets: int = 0  # times this cloth was reset after going non-finite
    force: np.ndarray = field(default=None, repr=False)  # (6, N) scratch of the force kernels
    normals: np.ndarray = field(default=None, repr=False)  # scratch
    spring_runs: np.ndarray = field(default=None, repr=False)  # index_runs(springs)
    triangle_runs: np.ndarray = field(default=None, repr=False)  # index_runs(triangles)
    # (P, 3) rows (first mass, nu, nv): the grid patches the masses form (grid_blocks), or None
    grid_patches: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        n = len(self.positions)
        if self.force is None:
            self.force = np.zeros((6, n))  # positions and force sums, one row per component
        if self.spring_runs is None:
            self.spring_runs = index_runs(self.springs)
        if self.triangle_runs is None:
            self.triangle_runs = index_runs(self.triangles)
        if self.normals is None:
            self.normals = np.zeros((n, 3))

    @cached_property
    def n_constrained(self) -> int:
        """Springs [0, n_constrained) are under Provot's constraint.

        Cached: max_length is fixed once a cloth is built, and every frame's kernel call reads
        this (it was a flatnonzero over all springs per call)."""
        finite = np.flatnonzero(np.isfinite(self.max_length))
        return int(finite[-1] + 1) if len(finite) else 0

    @cached_property
    def spring_grid(self) -> tuple[int | None, np.ndarray | None]:
        """(nv, layout) for the grid kernels, in the form the kernels take it: the path it
        picks is fixed when a kernel is compiled (numba prunes a branch on an argument that is
        None; issue 19, the cold start), so a frame compiles only the path its cloth takes.
        A cloth that is one grid patch (a flag, the bench cloth): its nv and grid_springs'
        layout, which kernels.grid_forces_integrate and grid_provot_pass take. A cloth of
        several grid patches (the net: roof and back, two sides; grid_patches): nv None and
        patch_layout's layout, whose patches' springs grid_forces_integrate gathers per mass
        (the seams between them go spring by spring) and whose constraint goes step by step
        (patch_provot_pass: provot_pass's Gauss-Seidel order, which interleaves the seams with
        the patches' springs). (None, None) for any other cloth, which the run-by-run kernels
        take (cloth_forces_integrate, provot_pass).

        Cached: springs, stiffness and rest lengths are fixed once a cloth is built."""
        n = len(self.positions)
        nv = grid_shape(n, self.triangles)
        if nv:
            layout = grid_springs(n, self.springs, self.stiffness, self.rest_length,
                                  self.max_length, self.n_constrained, nv)
            if layout is not None:
                return nv, layout
        if self.grid_patches is not None and len(self.grid_patches) > 1:
            layout = patch_layout(n, self.springs, self.stiffness, self.rest_length,
                                  self.max_length, self.n_constrained, self.grid_patches)
            if layout is not None:
                return None, layout
        return None, None

    @cached_property
    def tethers(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Long-range attachments (Kim, Tang and Ellis 2012, "Long range attachments: a method
        to simulate inextensible clothing in computer games"): tethers from free masses to
        pinned ones, each as long as the shortest path between them along the constrained
        springs counted in their longest allowed lengths ((1 + tau) l0).

        Returns (start (N + 1,) int32, anchor (T,) int32, limit (T,) m): mass i's tethers are
        rows start[i]:start[i + 1]. Each free mass is tied to its nearest pin; on a cloth with
        few pins (at most TETHER_PINS: a flag's pole) also to TETHER_SPREAD pins spread along
        them (the pole's top, middle and bottom), which hold the far edge in strong wind.
        If every spring holds Provot's bound, no tether is over its
        limit, so the tethers never ask for more than the bound does; enforcing them first takes
        out in one pass the stretch that Gauss-Seidel rounds carry one spring further per round.
        """
        n = len(self.positions)
        pins = np.flatnonzero(self.inv_mass == 0.0).tolist()
        free = self.inv_mass > 0.0
        if not pins:
            return np.zeros(n + 1, dtype=np.int32), np.zeros(0, dtype=np.int32), np.zeros(0)
        limit, nearest = self._path_limits(pins, nearest=True)
        fields, anchors = [limit], [nearest]
        if len(pins) <= TETHER_PINS:
            # a few pins spread along the edge as well (a flag's pole: top, bottom, between)
            for k in np.unique(np.linspace(0, len(pins) - 1, TETHER_SPREAD).round().astype(int)):
                fields.append(self._path_limits([pins[k]]))
                anchors.append(np.full(n, pins[k], dtype=np.int64))
        if not fields:
            return np.zeros(n + 1, dtype=np.int32), np.zeros(0, dtype=np.int32), np.zeros(0)
        limit = np.stack(fields, axis=1)  # (N, P)
        anchor = np.stack(anchors, axis=1)
        keep = free[:, None] & np.isfinite(limit)
        start = np.concatenate([[0], np.cumsum(keep.sum(axis=1))])
        return (np.ascontiguousarray(start, dtype=np.int32),
                np.ascontiguousarray(anchor[keep], dtype=np.int32),
                np.ascontiguousarray(limit[keep]))

    def _path_limits(self, sources: list[int], nearest: bool = False):
        """Shortest paths from `sources` along constrained springs, in (1 + tau) l0 (Dijkstra):
        the (N,) lengths, and with `nearest` also which source each mass is nearest to."""
        import heapq

        n = len(self.positions)
        graph = self._spring_graph
        best = np.full(n, np.inf)
        origin = np.full(n, -1, dtype=np.int64)
        heap = [(0.0, i) for i in sources]
        for i in sources:
            best[i] = 0.0
            origin[i] = i
        heapq.heapify(heap)
        while heap:
            d, i = heapq.heappop(heap)
            if d > best[i]:
                continue
            for j, length in graph[i]:
                if d + length < best[j]:
                    best[j] = d + length
                    origin[j] = origin[i]
                    heapq.heappush(heap, (d + length, j))
        return (best, origin) if nearest else best

    @cached_property
    def _spring_graph(self) -> list[list[tuple[int, float]]]:
        """Neighbours of every mass along the constrained springs, with their longest allowed
        lengths."""
        graph: list[list[tuple[int, float]]] = [[] for _ in range(len(self.positions))]
        c = self.n_constrained
        for (i, j), length in zip(self.springs[:c].tolist(), self.max_length[:c].tolist(),
                                  strict=True):
            graph[i].append((j, length))
            graph[j].append((i, length))
        return graph

    def stable_dt(self) -> float:
        """The symplectic Euler bound dt < sqrt(2 m / sum k) (Gershgorin), worst free mass.

        Cached: masses and stiffness are fixed once a cloth is built.
        """
        return self._bound

    @property
    def pinned(self) -> np.ndarray:
        return self.inv_mass == 0.0

    def reset(self) -> None:
        """Back to the rest state, in place (views stay valid)."""
        self.positions[:] = self.rest_positions
        self.velocities[:] = 0.0

    def settle_here(self) -> None:
        """Make the current state the rest state (after letting the cloth hang)."""
        self.rest_positions[:] = self.positions
        self.velocities[:] = 0.0

    @cached_property
    def _bound(self) -> float:
        n = len(self.positions)
        ksum = (np.bincount(self.springs[:, 0], self.stiffness, minlength=n)
                + np.bincount(self.springs[:, 1], self.stiffness, minlength=n))
        free = (self.inv_mass > 0) & (ksum > 0)
        if not free.any():
            return float("inf")
        return float(np.sqrt(2.0 * self.masses[free] / ksum[free]).min())

    def energy(self, gravity: float = GRAVITY) -> float:
        """Kinetic + gravitational + spring energy (for tests of the integrator)."""
        v2 = (self.velocities**2).sum(axis=1)
        kinetic = 0.5 * float((self.masses * v2).sum())
        potential = gravity * float((self.masses * self.positions[:, 1]).sum())
        d = self.positions[self.springs[:, 0]] - self.positions[self.springs[:, 1]]
        stretch = np.linalg.norm(d, axis=1) - self.rest_length
        elastic = 0.5 * float((self.stiffness * stretch**2).sum())
        return kinetic + potential + elastic

    def strains(self, family: str) -> np.ndarray:
        """Length / rest length of every spring of one family."""
        start = sum(self.family_counts[:FAMILIES.index(family)])
        stop = start + self.family_counts[FAMILIES.index(family)]
        sp = self.springs[start:stop]
        d = self.positions[sp[:, 0]] - self.positions[sp[:, 1]]
        return np.linalg.norm(d, axis=1) / self.rest_length[start:stop]


def build_cloth(name: str, positions: np.ndarray, masses: np.ndarray, pinned: np.ndarray,
                patches: list[np.ndarray], material: ClothMaterial, areas: np.ndarray,
                uvs: np.ndarray | None = None) -> Cloth:
    """A cloth from mass positions and patches of their indices (shared edges share indices)."""
    families = {f: [] for f in FAMILIES}
    triangles = []
    for ids in patches:
        for f, pairs in patch_springs(ids).items():
            families[f].append(pairs)
        triangles.append(patch_triangles(ids))
    springs, stiffness, rest, max_len, counts = [], [], [], [], []
    pos = np.ascontiguousarray(positions, dtype=np.float64)
    for f_index, f in enumerate(FAMILIES):
        pairs = unique_pairs(np.concatenate(families[f])) if families[f] else np.zeros((0, 2))
        pairs = pairs.astype(np.int32)
        # a spring between two pinned masses does nothing: leave it out
        keep = ~(pinned[pairs[:, 0]] & pinned[pairs[:, 1]])
        pairs = pairs[keep]
        length = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1) * (1 + material.slack)
        springs.append(pairs)
        rest.append(length)
        stiffness.append(material.ea[f_index] / length)
        tau = material.tau[f_index]
        max_len.append(length * (1 + tau) if tau is not None else np.full(len(pairs), np.inf))
        counts.append(len(pairs))
    masses = np.ascontiguousarray(masses, dtype=np.float64)
    inv_mass = np.where(pinned, 0.0, 1.0 / masses)
    return Cloth(
        name=name,
        positions=pos.copy(),
        velocities=np.zeros_like(pos),
        rest_positions=pos.copy(),
        masses=masses,
        inv_mass=np.ascontiguousarray(inv_mass),
        springs=np.ascontiguousarray(np.concatenate(springs), dtype=np.int32),
        stiffness=np.ascontiguousarray(np.concatenate(stiffness)),
        rest_length=np.ascontiguousarray(np.concatenate(rest)),
        max_length=np.ascontiguousarray(np.concatenate(max_len)),
        family_counts=(counts[0], counts[1], counts[2]),
        triangles=np.ascontiguousarray(np.concatenate(triangles), dtype=np.int32),
        wind_coefficient=np.ascontiguousarray(material.wind * areas, dtype=np.float64),
        skin_coefficient=np.ascontiguousarray(AIR_DENSITY * material.skin_friction * areas,
                                              dtype=np.float64),
        damping=np.ascontiguousarray(material.damping * masses),
        uvs=uvs,
        grid_patches=grid_blocks(len(pos), patches),
    )


def grid_cloth(name: str, origin: tuple[float, float, float], along: tuple[float, float, float],
               down: tuple[float, float, float], cells: tuple[int, int], density: float,
               material: ClothMaterial, pinned_columns: tuple[int, ...] = (0,)) -> Cloth:
    """A rectangular cloth (a flag): cells[0] x cells[1] cells spanning the two edge vectors.

    Mass i, j sits at origin + along * i / cells[0] + down * j / cells[1]; columns i listed in
    pinned_columns are fixed (a flag's pole). Node masses come from the areal density.
    """
    nu, nv = cells[0] + 1, cells[1] + 1
    u = np.linspace(0.0, 1.0, nu)
    v = np.linspace(0.0, 1.0, nv)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    o, a, d = (np.asarray(x, dtype=np.float64) for x in (origin, along, down))
    pos = o + uu[..., None] * a + vv[..., None] * d
    # equal masses (the cloth's total over its nodes): light edge masses would only tighten the
    # stability bound without changing the look
    areas = np.full(nu * nv, float(np.linalg.norm(np.cross(a, d))) / (nu * nv))
    ids = np.arange(nu * nv).reshape(nu, nv)
    pinned = np.zeros((nu, nv), dtype=bool)
    for col in pinned_columns:
        pinned[col, :] = True
    uvs = np.stack([uu.ravel(), vv.ravel()], axis=1).astype(np.float32)
    return build_cloth(name, pos.reshape(-1, 3), areas * density, pinned.ravel(), [ids],
                       material, areas, uvs)


def springs_cloth(name: str, positions: np.ndarray, masses: np.ndarray, pinned: np.ndarray,
                  springs: np.ndarray, stiffness: np.ndarray, rest_length: np.ndarray,
                  damping: float = 0.0) -> Cloth:
    """A bare mass-spring system (a chain, a single spring) for analytic checks: no triangles,
    no wind, all springs structural and unconstrained."""
    pos = np.ascontiguousarray(positions, dtype=np.float64)
    masses = np.ascontiguousarray(masses, dtype=np.float64)
    n_springs = len(springs)
    return Cloth(
        name=name,
        positions=pos.copy(),
        velocities=np.zeros_like(pos),
        rest_positions=pos.copy(),
        masses=masses,
        inv_mass=np.where(pinned, 0.0, 1.0 / masses),
        springs=np.ascontiguousarray(springs, dtype=np.int32),
        stiffness=np.ascontiguousarray(stiffness, dtype=np.float64),
        rest_length=np.ascontiguousarray(rest_length, dtype=np.float64),
        max_length=np.full(n_springs, np.inf),
        family_counts=(n_springs, 0, 0),
        triangles=np.zeros((0, 3), dtype=np.int32),
        wind_coefficient=np.zeros(len(pos)),
        skin_coefficient=np.zeros(len(pos)),
        damping=damping * masses,
    )
