"""Reading one content file as plain data, safely, with the line of every field.

Content comes from strangers (mods), so a file may be huge, a FIFO or a link to a device, a
"billion laughs" alias bomb, nested thousands deep, or may carry tags that other YAML loaders turn
into live objects. It is read with the game's one bounded reader (`game.safe_read`: regular files
inside their content folder only, a size cap on the bytes read, YAML composed with the safe
loader and walked under caps on values, nesting, digits and text, no control characters), and
the walk records the line of every field, so validation can name it (`Document.line`).
"""

from __future__ import annotations

from pathlib import Path

from game.safe_read import (
    MAX_DEPTH,
    MAX_NODES,
    Document,
    FileRefused,
    dotted,
    parse_yaml,
    read_text,
)

MAX_FILE_BYTES = 64 * 1024  # a character file is ~1.5 KB; 64 KiB is generous and still harmless
ContentFileError = FileRefused  # the name content code has always used

__all__ = ["MAX_DEPTH", "MAX_FILE_BYTES", "MAX_NODES", "ContentFileError", "Document", "dotted",
           "parse_document", "read_document"]


def read_document(path: Path, folder: Path | None = None) -> Document:
    """Read a content file; raise ContentFileError for anything that is not safe plain data.

    `folder`: where the file must really be (a symlink from outside it is refused); by default
    the folder the file is listed in.
    """
    text = read_text(path, MAX_FILE_BYTES, Path(path).parent if folder is None else folder)
    return parse_document(text)


def parse_document(text: str) -> Document:
    """Parse YAML text into a Document (see read_document for the rules)."""
    document = parse_yaml(text, strict=True)
    if document.data is None:
        raise ContentFileError(1, "the file is empty")
    return document
