"""Reading one content file as plain data, safely, with the line of every field.

Content comes from strangers (mods), so a file may be huge, may be a "billion laughs" alias bomb,
or may carry tags that other YAML loaders turn into live objects. This reader composes the YAML
node graph with PyYAML's safe loader (nothing is constructed from a tag), refuses any tag that is
not plain data, and walks the graph itself with a budget on the nodes it visits, so an alias that
expands a million times is refused after a few thousand. The walk records the line of every
field, so validation can name it (`Document.line`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

MAX_FILE_BYTES = 64 * 1024  # a character file is ~1.5 KB; 64 KiB is generous and still harmless
MAX_NODES = 5000  # nodes visited, counting each alias expansion again
MAX_DEPTH = 24

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML = "tag:yaml.org,2002:"
_SCALAR_TAGS = {_YAML + name for name in ("str", "int", "float", "bool", "null")}
_FieldPath = tuple[str | int, ...]


class ContentFileError(Exception):
    """A file that cannot be read as content at all; `line` is 1-based (0: the whole file)."""

    def __init__(self, line: int, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message


@dataclass
class Document:
    """Plain data from one file and the line each field (by its path of keys/indices) sits on."""

    data: Any
    lines: dict[_FieldPath, int] = field(default_factory=dict)

    def line(self, path: _FieldPath) -> int:
        """The line of the field at `path`, or of its nearest enclosing field that has one."""
        while path not in self.lines and path:
            path = path[:-1]
        return self.lines.get(path, 1)


def read_document(path: Path) -> Document:
    """Read a content file; raise ContentFileError for anything that is not safe plain data."""
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ContentFileError(0, f"cannot read the file: {exc.strerror or exc}") from None
    if size > MAX_FILE_BYTES:
        raise ContentFileError(
            0, f"the file is {size} bytes; content files may be at most {MAX_FILE_BYTES} bytes")
    try:
        raw = path.read_bytes()[: MAX_FILE_BYTES + 1]
        text = raw.decode("utf-8")
    except OSError as exc:
        raise ContentFileError(0, f"cannot read the file: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise ContentFileError(1, f"the file is not UTF-8 text (byte {exc.start})") from None
    return parse_document(text)


def parse_document(text: str) -> Document:
    """Parse YAML text into a Document (see read_document for the rules)."""
    loader = _Loader(text)
    try:
        root = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        problem = exc.problem or exc.context or "unreadable YAML"
        raise ContentFileError(line, f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        raise ContentFileError(1, f"YAML syntax error: {exc}") from None
    finally:
        loader.dispose()
    if root is None:
        raise ContentFileError(1, "the file is empty")
    walker = _Walker(loader)
    document = Document(None)
    document.data = walker.value(root, (), document.lines, depth=0)
    return document


class _Walker:
    """Turns composed nodes into plain values under the node budget."""

    def __init__(self, loader: Any) -> None:
        self.loader = loader
        self.visited = 0

    def value(self, node: yaml.Node, path: _FieldPath, lines: dict, depth: int) -> Any:
        self.visited += 1
        line = node.start_mark.line + 1
        if self.visited > MAX_NODES:
            # An alias's nodes carry the anchor's line; name the field that uses it instead.
            raise ContentFileError(
                lines.get(path[:1], line),
                f"the file expands to more than {MAX_NODES} values (aliases repeat their "
                "anchor each time they are used); content files must be small plain data")
        if depth > MAX_DEPTH:
            raise ContentFileError(lines.get(path[:1], line),
                                   f"values are nested more than {MAX_DEPTH} deep")
        lines.setdefault(path, line)
        if isinstance(node, yaml.ScalarNode):
            if node.tag not in _SCALAR_TAGS:
                raise ContentFileError(line, f"{_tag_words(node.tag)} is not allowed here: "
                                       "content holds plain text, numbers, lists and maps")
            try:
                return self.loader.construct_object(node, deep=True)
            except ValueError:  # an int past Python's 4300-digit limit on reading numbers
                raise ContentFileError(line, f"{dotted(path)}: the number "
                                       f"{node.value[:12]}... is too long to read") from None
        if isinstance(node, yaml.SequenceNode):
            if node.tag != _YAML + "seq":
                raise ContentFileError(line, f"{_tag_words(node.tag)} is not allowed on a list")
            return [self.value(item, path + (i,), lines, depth + 1)
                    for i, item in enumerate(node.value)]
        if node.tag != _YAML + "map":
            raise ContentFileError(line, f"{_tag_words(node.tag)} is not allowed on a map")
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            key_line = key_node.start_mark.line + 1
            if key_node.tag == _YAML + "merge":
                raise ContentFileError(key_line, "merge keys (<<) are not supported; "
                                       "write each field out")
            if not isinstance(key_node, yaml.ScalarNode) or key_node.tag != _YAML + "str":
                raise ContentFileError(key_line, "field names must be plain text")
            key = key_node.value
            if key in out:
                raise ContentFileError(key_line, f"{dotted(path + (key,))}: given twice "
                                       f"(first on line {lines[path + (key,)]})")
            lines[path + (key,)] = key_line
            out[key] = self.value(value_node, path + (key,), lines, depth + 1)
        return out


def _tag_words(tag: str) -> str:
    if tag.startswith(_YAML):
        short = tag[len(_YAML):]
        return "a date" if short == "timestamp" else f"the tag !!{short}"
    return f"the tag {tag}"


def dotted(path: _FieldPath) -> str:
    """'power.effects[0].scale' for ('power', 'effects', 0, 'scale')."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
    return out or "(file)"
