"""Loading content folders: the game's own `data/` plus any mod folders, in order.

A content folder holds `characters/*.yaml` and `powerups/*.yaml`; the file's name (without
`.yaml`) is its id. A later folder adds new ids and replaces an earlier folder's character or
power-up with the same id, so a mod overrides `titan` by shipping `characters/titan.yaml`.

Nothing here raises for bad content: a broken file is skipped and its problems, each
`file:line: field: message`, are collected in `Content.problems` for the screen to show; the
other files still load. A file a character names but that does not exist is only a warning in the
game (the character loads, a stand-in is shown) and an error for `python -m game.content check`.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from game.content.effects import Power
from game.content.fields import Checker, Problem
from game.content.fields import shown_path as _shown
from game.content.safe_yaml import ContentFileError, read_document
from game.content.schema import Character, PowerUp, check_character, check_powerup
from game.safe_read import shown as _escaped

DATA_DIR = Path(__file__).resolve().parent.parent.parent / "data"
FOLDERS = {"characters": "character", "powerups": "powerup"}  # sub-folder -> kind of file
MAX_FILES_PER_FOLDER = 200
ID_PATTERN = re.compile(r"^[a-z0-9][a-z0-9_-]{0,31}$")


@dataclass
class Content:
    """Everything loaded from the content folders, plus what was wrong with them."""

    characters: dict[str, Character] = field(default_factory=dict)
    powerups: dict[str, PowerUp] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)  # "file:line: field: message", all
    warnings: list[str] = field(default_factory=list)  # those of `problems` that skipped nothing
    folders: tuple[Path, ...] = ()
    overridden: dict[str, Path] = field(default_factory=dict)  # id -> the file it replaced

    def power_of(self, character_id: str) -> Power | None:
        """A character's special power by id, None for an unknown id (a match's `power_of`)."""
        character = self.characters.get(character_id)
        return character.power if character is not None else None


def content_folders(extra_dirs: Iterable[str | os.PathLike] = (),
                    base_dir: str | os.PathLike | None = DATA_DIR) -> tuple[Path, ...]:
    """The game's folder first, then the mod folders in the order given."""
    if isinstance(extra_dirs, str | os.PathLike):  # one folder given bare, not in a list
        extra_dirs = [extra_dirs]
    folders = [Path(base_dir)] if base_dir is not None else []
    return tuple(folders + [Path(d) for d in extra_dirs])


def load_content(extra_dirs: Iterable[str | os.PathLike] = (),
                 base_dir: str | os.PathLike | None = DATA_DIR) -> Content:
    """Load every character and power-up; never raises for bad files (see Content.problems)."""
    content = Content(folders=content_folders(extra_dirs, base_dir))
    for folder in content.folders:
        if not folder.is_dir():
            content.problems.append(f"{_shown(folder)}: content folder not found; skipped")
            continue
        notes: list[Problem] = []
        files = content_files(folder, notes)
        content.problems += [str(note) for note in notes]
        for path, kind in files:
            loaded, problems = check_file(path, kind, folder)
            for problem in problems:
                if problem.missing_file:
                    content.warnings.append(f"{problem} (warning: the game shows a stand-in)")
                    content.problems.append(content.warnings[-1])
                else:
                    content.problems.append(str(problem))
            if loaded is None:
                content.problems.append(f"{_shown(path)}: {kind} skipped: fix the problems above")
                continue
            table: dict[str, Any] = (content.characters if kind == "character"
                                     else content.powerups)
            if loaded.id in table:
                content.overridden[f"{kind}:{loaded.id}"] = table[loaded.id].source
            table[loaded.id] = loaded
    return content


def reload_content(previous: Content) -> Content:
    """Read the same folders again (character select calls this on F5); never raises.

    The caller swaps its `Content` for the result and shows `problems`; a character whose file
    broke since the last load is skipped like at start.
    """
    if not previous.folders:
        return load_content()
    return load_content(previous.folders[1:], base_dir=previous.folders[0])


def content_files(folder: Path, problems: list[Problem]) -> list[tuple[Path, str]]:
    """(file, kind) for each content file in a content folder, in name order; a folder with
    too many files adds a problem to `problems`."""
    found = []
    for sub, kind in FOLDERS.items():
        files = sorted((folder / sub).glob("*.yaml")) + sorted((folder / sub).glob("*.yml"))
        if len(files) > MAX_FILES_PER_FOLDER:
            problems.append(Problem(_shown(folder / sub), 0, "", f"{len(files)} files; only "
                                    f"the first {MAX_FILES_PER_FOLDER} are read"))
            files = files[:MAX_FILES_PER_FOLDER]
        found += [(path, kind) for path in files]
    return found


def check_file(path: Path, kind: str, folder: Path
               ) -> tuple[Character | PowerUp | None, list[Problem]]:
    """Read and validate one file; the loaded object (None if broken) and its problems."""
    shown = _shown(path)
    ident = path.stem
    if not ID_PATTERN.match(ident):
        return None, [Problem(shown, 1, "", f"the file name '{_escaped(path.name)}' must be an id: "
                              "lower-case letters, digits, _ or -, at most 32, then .yaml")]
    try:
        document = read_document(path)
    except ContentFileError as exc:
        return None, [Problem(shown, max(exc.line, 1), "", exc.message)]
    checker = Checker(document, shown, folder)
    builder = check_character if kind == "character" else check_powerup
    loaded = builder(checker, ident, path)
    return loaded, checker.problems


def check_paths(paths: Sequence[str | os.PathLike] = (),
                extra_dirs: Sequence[str | os.PathLike] = ()) -> tuple[list[Problem], int]:
    """Check files or folders for `python -m game.content check`: (problems, files checked).

    With no paths it checks the game's data folder and the mod folders; with paths, those and
    the mod folders. A path may be a content
    folder, its `characters/` or `powerups/` folder, or one file inside such a folder.
    """
    targets: list[tuple[Path, str, Path]] = []  # file, kind, its content folder
    problems: list[Problem] = []
    notes: list[Problem] = []
    if paths:
        roots = [Path(p) for p in paths] + [Path(d) for d in extra_dirs]
    else:
        roots = list(content_folders(extra_dirs))
    for root in roots:
        if root.is_file():
            kind = FOLDERS.get(root.parent.name)
            if kind is None:
                problems.append(Problem(_shown(root), 1, "", "put the file in a characters/ or "
                                        "powerups/ folder so its kind is known"))
                continue
            targets.append((root, kind, root.parent.parent))
        elif root.is_dir() and root.name in FOLDERS and not any(
                (root / sub).is_dir() for sub in FOLDERS):
            targets += [(p, k, root.parent) for p, k in content_files(root.parent, notes)
                        if p.parent == root]
        elif root.is_dir():
            targets += [(p, k, root) for p, k in content_files(root, notes)]
        elif os.path.lexists(root):  # a FIFO, a device, a dangling link: never opened
            problems.append(Problem(_shown(root), 0, "", "not a regular file or a folder"))
        else:
            problems.append(Problem(_shown(root), 0, "", "no such file or folder"))
    problems += notes
    for path, kind, folder in targets:
        problems += check_file(path, kind, folder)[1]
    return problems, len(targets)
