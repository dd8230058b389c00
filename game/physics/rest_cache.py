"""Cloth rest shapes kept on disk, so a warm start does not settle every cloth again.

A world's cloths start from the shape they hang in (world.settled_cloth, world.relaxed_cloth):
about 1,700 cloth frames, a second of a warm start (issue 19). That shape is a pure function of
the cloth as built, how it was settled, the preset and the physics code, so it is stored under
one digest of all of them, in the folder numba keeps this package's kernels in (kernel_cache:
NUMBA_CACHE_DIR when set, else game/physics/__pycache__). The folder is a cache: deleting it
only costs the next start the settling again.

A file is trusted only when it reads back as this digest's shape: the digest stored inside it,
a float64 array of the cloth's shape, every value finite. Anything else (a corrupt, truncated or
foreign file, an unreadable folder) is said once on stderr and the shape is computed again and
rewritten; writes go to a temporary file renamed into place, so a crash mid-write leaves no
half file under the real name.
"""

from __future__ import annotations

import hashlib
import logging
import os
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np

from game.physics.cloth import Cloth
from game.physics.kernel_cache import cache_dirs, sources_digest

FOLDER = "shootout-rest-shapes"
VERSION = b"rest-shape 1"
# every array a settled shape depends on (as built; the settling itself is the physics code)
INPUTS = ("positions", "velocities", "masses", "inv_mass", "springs", "stiffness",
          "rest_length", "max_length", "triangles", "wind_coefficient", "skin_coefficient",
          "damping")


@lru_cache(maxsize=1)
def _code_digest() -> str:
    return sources_digest()


def shape_digest(cloth: Cloth, key: tuple) -> str:
    """Digest of what the settled shape of `cloth` under `key` (how, preset, name, iterations)
    depends on: the physics sources, the key's repr and the cloth's arrays as built."""
    h = hashlib.sha256(VERSION + b"\0" + _code_digest().encode() + b"\0" + repr(key).encode())
    for name in INPUTS:
        a = np.ascontiguousarray(getattr(cloth, name))
        h.update(f"\0{name}:{a.dtype.str}:{a.shape}\0".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def folder() -> Path | None:
    """Where the shapes live: beside the kernels numba loads first."""
    for place, first in cache_dirs():
        if first:
            return place / FOLDER
    return None


_SAID: set[str] = set()


def _say(message: str) -> None:
    """One log line (game.logs: stderr), once per process for the same message."""
    if message not in _SAID:
        _SAID.add(message)
        logging.getLogger(__name__).warning(message)


def load(digest: str, shape: tuple[int, ...], place: Path | None = None) -> np.ndarray | None:
    """The stored shape for `digest`, or None (missing, or not trustworthy: said on stderr)."""
    place = folder() if place is None else place
    if place is None:
        return None
    path = place / f"{digest}.npz"
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            stored = bytes(data["digest"]).decode("ascii")
            positions = np.array(data["positions"])
    except Exception as exc:  # corrupt, truncated, not an npz: computed again
        _say(f"cloth rest shape {path}: unreadable ({type(exc).__name__}); settling again")
        return None
    if stored != digest:
        _say(f"cloth rest shape {path}: made for other inputs; settling again")
        return None
    if positions.dtype != np.float64 or positions.shape != tuple(shape):
        _say(f"cloth rest shape {path}: {positions.dtype} {positions.shape}, not float64 "
             f"{tuple(shape)}; settling again")
        return None
    if not np.isfinite(positions).all():
        _say(f"cloth rest shape {path}: not finite; settling again")
        return None
    return positions


def store(digest: str, positions: np.ndarray, place: Path | None = None) -> Path | None:
    """Write the shape atomically (temporary file, then rename). Returns the path, or None
    where the folder cannot be written (said once on stderr; the game goes on)."""
    place = folder() if place is None else place
    if place is None:
        return None
    path = place / f"{digest}.npz"
    try:
        place.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{digest[:16]}.", suffix=".tmp", dir=place)
        try:
            with os.fdopen(fd, "wb") as out:
                np.savez(out, digest=np.frombuffer(digest.encode("ascii"), dtype=np.uint8),
                         positions=np.ascontiguousarray(positions, dtype=np.float64))
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as exc:
        _say(f"cannot keep cloth rest shapes in {place}: {exc.strerror or exc}")
        return None
    return path
