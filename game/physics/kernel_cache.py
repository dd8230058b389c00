"""Keep numba's on-disk kernel cache true to the physics sources as a whole.

numba's `cache=True` keys each compiled function on its own file only. A kernel in xpbd.py that
calls functions in kernels.py keeps its cached machine code when kernels.py changes, so an
updated game could run yesterday's physics (seen here once during development). So the cache
is stamped with one digest of every physics source; when the digest differs, this package's
cached kernels are deleted before any is loaded, and numba compiles them afresh.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
STAMP = "shootout-physics-sources.sha256"
_checked = False  # ensure_fresh has run in this process


def ensure_fresh() -> None:
    """clear_if_sources_changed, once a process. Every module that defines cached kernels
    (kernels, sleep; xpbd and driver import kernels first) calls it as it is imported, so it
    runs before any kernel is first called (numba reads its cache at the first call), and
    importing the package itself needs no numba (issue 19: the title imports
    game.physics.constants and game.physics.scene_world, the kernels load on a thread)."""
    global _checked
    if not _checked:
        _checked = True
        clear_if_sources_changed()


def sources_digest(package: Path = PACKAGE) -> str:
    """One digest of every .py file of the package, names and contents, in name order."""
    digest = hashlib.sha256()
    for path in sorted(package.glob("*.py")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def cache_dirs(package: Path = PACKAGE) -> list[tuple[Path, bool]]:
    """Every place numba may keep this package's kernels, each with whether numba would pick
    it first (that one is made now, stamped, so the kernels compiled into it count as fresh)."""
    from numba.core import config
    from numba.core.caching import UserProvidedCacheLocator, UserWideCacheLocator

    probe = str(package / "kernels.py")
    dirs = []
    if config.CACHE_DIR:
        dirs.append(Path(config.CACHE_DIR) / UserProvidedCacheLocator.get_suitable_cache_subpath(
            probe))
    dirs.append(package / "__pycache__")
    try:
        dirs.append(Path(UserWideCacheLocator(lambda: None, probe).get_cache_path()))
    except Exception:  # no home folder: numba cannot use that place either
        pass
    return [(folder, i == 0) for i, folder in enumerate(dirs)]


def clear_if_sources_changed(package: Path = PACKAGE) -> list[Path]:
    """Delete the package's cached kernels wherever their stamp is not today's digest.

    Returns the files deleted. Never raises for a folder it cannot read or write: numba then
    cannot cache there either.
    """
    digest = sources_digest(package)
    stems = {p.stem for p in package.glob("*.py")}
    removed: list[Path] = []
    for folder, first in cache_dirs(package):
        stamp = folder / STAMP
        try:
            if first:
                folder.mkdir(parents=True, exist_ok=True)
            if not folder.is_dir() or (stamp.is_file() and stamp.read_text().strip() == digest):
                continue
            for entry in folder.iterdir():
                if entry.suffix in (".nbi", ".nbc") and entry.name.split(".", 1)[0] in stems:
                    entry.unlink(missing_ok=True)
                    removed.append(entry)
            fd, tmp = tempfile.mkstemp(prefix=STAMP, dir=folder)
            with os.fdopen(fd, "w") as out:
                out.write(digest + "\n")
            os.replace(tmp, stamp)
        except OSError:
            continue
    return removed
