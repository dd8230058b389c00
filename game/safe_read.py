"""The one bounded reader for every file the game and its tools are handed.

Settings, content, scenes, replays and scripts all come from outside (a player's editor, a mod,
a download), so each is read the same careful way:

- regular files only: a FIFO, a device, a folder or a file under /proc, /sys or /dev is refused
  before a byte is read (the file is opened non-blocking, so a FIFO cannot hang the reader);
- symlinks are resolved, and where the caller names the folder a file belongs to (content,
  scenes), the target must lie inside it;
- a size cap counted on the bytes actually read (stat() says 0 bytes for a device or a /proc
  file, so it is never trusted);
- YAML is composed by PyYAML's safe loader after a scan of its events caps the nesting, then
  walked under a budget of values (an alias counts each time it is used), with a cap on the
  digits of a number and on the length of a string; strings with control characters are
  refused (`control_character` finds them); JSON is parsed with the same caps on digits and
  nesting.

Every refusal is a `FileRefused(line, message)`; callers print it as `file[:line]: message`
(the message starts with the field when there is one). `shown` makes any text safe to print:
control characters come out as escapes, never raw.

May import yaml, json and the standard library only.
"""

from __future__ import annotations

import json
import os
import re
import stat
from dataclasses import dataclass, field
from typing import Any

import yaml

MAX_NODES = 5000  # YAML values visited, counting each alias expansion again
MAX_DEPTH = 24  # nesting of maps and lists
MAX_DIGITS = 40  # characters of one number (a float's 17 digits and an exponent fit easily)
MAX_STRING = 1000  # characters of one string value
SYSTEM_FOLDERS = ("/proc", "/sys", "/dev")

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML = "tag:yaml.org,2002:"
_SCALAR_TAGS = {_YAML + name for name in ("str", "int", "float", "bool", "null")}
_NUMBER_TAGS = {_YAML + "int", _YAML + "float"}
# C0 controls but tab and newline, DEL, C1 controls, and the bidi overrides that reorder text
_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
_FieldPath = tuple[str | int, ...]


class FileRefused(Exception):
    """A file (or a part of it) that is not read; `line` is 1-based (0: the whole file)."""

    def __init__(self, line: int, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message

    def at(self, shown_file: str) -> str:
        """`file:line: message` (no line for the whole file)."""
        return f"{shown_file}:{self.line}: {self.message}" if self.line else \
            f"{shown_file}: {self.message}"


def shown(text: object) -> str:
    """Text safe for a terminal: control characters (ESC, BEL, NUL, ...) as escapes."""
    return _CONTROL.sub(lambda m: m.group().encode("unicode_escape").decode("ascii"), str(text))


def control_character(text: str) -> str | None:
    """The first control character in `text`, escaped ('\\x00'), or None when there is none."""
    found = _CONTROL.search(text)
    return shown(found.group()) if found else None


def _is_system(path: str) -> bool:
    return any(path == top or path.startswith(top + "/") for top in SYSTEM_FOLDERS)


def read_bytes(path: str | os.PathLike, limit: int, folder: str | os.PathLike | None = None,
               what: str = "the file") -> bytes:
    """The bytes of a regular file, at most `limit` of them; FileRefused for anything else.

    `folder`: the file must resolve (through any symlinks) to a place inside it.
    """
    real = os.path.realpath(path)
    if _is_system(real):
        raise FileRefused(0, f"{what} is {shown(real)}, a system file, not a regular file")
    if folder is not None:
        inside = os.path.realpath(folder)
        if os.path.commonpath([real, inside]) != inside:
            raise FileRefused(0, f"{what} is a link to {shown(real)}, outside its folder "
                              f"{shown(folder)}; only files inside the folder are read")
    try:
        fd = os.open(real, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
    except FileNotFoundError:
        raise FileRefused(0, f"{what} does not exist") from None
    except OSError as exc:
        raise FileRefused(0, f"cannot read {what} ({exc.strerror or exc})") from None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise FileRefused(0, f"{what} is not a regular file (a FIFO, a device or a folder)")
        chunks: list[bytes] = []
        total = 0
        while total <= limit:
            chunk = os.read(fd, min(1 << 16, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
    except OSError as exc:
        raise FileRefused(0, f"cannot read {what} ({exc.strerror or exc})") from None
    finally:
        os.close(fd)
    if total > limit:
        raise FileRefused(0, f"{what} is larger than {limit} bytes, the most it may be")
    return b"".join(chunks)


def read_text(path: str | os.PathLike, limit: int, folder: str | os.PathLike | None = None,
              what: str = "the file") -> str:
    """`read_bytes` decoded as UTF-8 (a byte-order mark is dropped)."""
    raw = read_bytes(path, limit, folder, what)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise FileRefused(line, f"{what} is not UTF-8 text (byte {exc.start})") from None


# YAML ------------------------------------------------------------------------------------------
@dataclass
class Document:
    """Plain data from one file and the line each field (by its path of keys/indices) sits on."""

    data: Any
    lines: dict[_FieldPath, int] = field(default_factory=dict)
    duplicates: list[FileRefused] = field(default_factory=list)  # only when they are allowed

    def line(self, path: _FieldPath) -> int:
        """The line of the field at `path`, or of its nearest enclosing field that has one."""
        while path not in self.lines and path:
            path = path[:-1]
        return self.lines.get(path, 1)


def _check_depth(text: str) -> None:
    """Walk the YAML events (no recursion) so that nesting is capped before composing."""
    loader = _Loader(text)
    depth = 0
    try:
        while loader.check_event():
            event = loader.get_event()
            if isinstance(event, yaml.CollectionStartEvent):
                depth += 1
                if depth > MAX_DEPTH:
                    raise FileRefused(event.start_mark.line + 1,
                                      f"values are nested more than {MAX_DEPTH} deep")
            elif isinstance(event, yaml.CollectionEndEvent):
                depth -= 1
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        raise FileRefused(line, f"YAML syntax error: {exc.problem or exc.context or exc}") \
            from None
    except yaml.YAMLError as exc:
        raise FileRefused(1, f"YAML syntax error: {exc}") from None
    finally:
        loader.dispose()


def parse_yaml(text: str, strict: bool = True) -> Document:
    """Parse YAML text into plain data under every cap above.

    `strict` (content): a key given twice and a string with control characters refuse the file.
    Not strict (settings): a key given twice is kept in `duplicates` (the first value stays, two
    maps are joined), strings are returned as they are and a number too long to read comes back
    as (the start of) its text, for the caller to judge one value at a time.
    """
    _check_depth(text)
    loader = _Loader(text)
    try:
        root = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        problem = exc.problem or exc.context or "unreadable YAML"
        raise FileRefused(line, f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        raise FileRefused(1, f"YAML syntax error: {exc}") from None
    finally:
        loader.dispose()
    document = Document(None)
    if root is None:
        return document
    document.data = _Walker(loader, document, strict).value(root, (), 0)
    return document


class _Walker:
    """Turns composed nodes into plain values under the node budget."""

    def __init__(self, loader: Any, document: Document, strict: bool) -> None:
        self.loader = loader
        self.document = document
        self.strict = strict
        self.visited = 0

    def value(self, node: yaml.Node, path: _FieldPath, depth: int) -> Any:
        lines = self.document.lines
        self.visited += 1
        line = node.start_mark.line + 1
        if self.visited > MAX_NODES:
            # An alias's nodes carry the anchor's line; name the field that uses it instead.
            raise FileRefused(
                lines.get(path[:1], line),
                f"the file expands to more than {MAX_NODES} values (aliases repeat their "
                "anchor each time they are used); it must be small plain data")
        if depth > MAX_DEPTH:
            raise FileRefused(lines.get(path[:1], line),
                              f"values are nested more than {MAX_DEPTH} deep")
        lines.setdefault(path, line)
        if isinstance(node, yaml.ScalarNode):
            return self.scalar(node, path, line)
        if isinstance(node, yaml.SequenceNode):
            if node.tag != _YAML + "seq":
                raise FileRefused(line, f"{_tag_words(node.tag)} is not allowed on a list")
            return [self.value(item, path + (i,), depth + 1) for i, item in enumerate(node.value)]
        if node.tag != _YAML + "map":
            raise FileRefused(line, f"{_tag_words(node.tag)} is not allowed on a map")
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            self.entry(out, key_node, value_node, path, depth)
        return out

    def entry(self, out: dict, key_node, value_node, path: _FieldPath, depth: int) -> None:
        key_line = key_node.start_mark.line + 1
        if key_node.tag == _YAML + "merge":
            raise FileRefused(key_line, "merge keys (<<) are not supported; write each field out")
        if not isinstance(key_node, yaml.ScalarNode) or key_node.tag != _YAML + "str":
            raise FileRefused(key_line, "field names must be plain text")
        key = key_node.value
        bad = control_character(key)
        if bad or len(key) > 100:
            raise FileRefused(key_line, f"the field name {shown(key[:40])!r} is not a name "
                              "(control characters or over 100 characters)")
        here = path + (key,)
        if key in out:
            twice = FileRefused(key_line, f"{dotted(here)}: given twice (first on line "
                                f"{self.document.lines[here]})")
            if self.strict:
                raise twice
            value = self.value(value_node, here + ("(again)",), depth + 1)
            if isinstance(out[key], dict) and isinstance(value, dict):
                twice.message += "; both blocks are read"
                self.document.duplicates.append(twice)
                for name, item in value.items():  # two blocks of one section: both count
                    again = self.document.lines.get(here + ("(again)", name), key_line)
                    if name in out[key]:
                        self.document.duplicates.append(FileRefused(
                            again, f"{dotted(here + (name,))}: given twice (first on line "
                            f"{self.document.lines.get(here + (name,), '?')}); the first is used"))
                    else:
                        out[key][name] = item
                        self.document.lines[here + (name,)] = again
                return
            twice.message += "; the first is used"
            self.document.duplicates.append(twice)
            return
        self.document.lines[here] = key_line
        out[key] = self.value(value_node, here, depth + 1)

    def scalar(self, node: yaml.ScalarNode, path: _FieldPath, line: int) -> Any:
        if node.tag not in _SCALAR_TAGS:
            raise FileRefused(line, f"{_tag_words(node.tag)} is not allowed here: "
                              "the file holds plain text, numbers, lists and maps")
        if node.tag in _NUMBER_TAGS and len(node.value) > MAX_DIGITS:
            if not self.strict:  # settings: a wrong value that falls back alone
                return node.value[:MAX_DIGITS] + "..."
            raise FileRefused(line, f"{dotted(path)}: the number {node.value[:12]}... has more "
                              f"than {MAX_DIGITS} characters")
        if node.tag == _YAML + "str":
            if len(node.value) > MAX_STRING:
                raise FileRefused(line, f"{dotted(path)}: text longer than {MAX_STRING} "
                                  "characters")
            if self.strict:
                bad = control_character(node.value)
                if bad:
                    raise FileRefused(line, f"{dotted(path)}: holds the control character {bad}")
        try:
            return self.loader.construct_object(node, deep=True)
        except ValueError:
            if not self.strict:
                return node.value[:MAX_DIGITS]
            raise FileRefused(line, f"{dotted(path)}: {shown(node.value[:12])!r} cannot be read "
                              "as a number") from None


def _tag_words(tag: str) -> str:
    if tag.startswith(_YAML):
        short = tag[len(_YAML):]
        return "a date" if short == "timestamp" else f"the tag !!{short}"
    return f"the tag {shown(tag)}"


def dotted(path: _FieldPath) -> str:
    """'power.effects[0].scale' for ('power', 'effects', 0, 'scale')."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
    return out or "(file)"


# JSON ------------------------------------------------------------------------------------------
def _json_number(kind):
    def parse(text: str):
        if len(text) > MAX_DIGITS:
            raise FileRefused(0, f"the number {text[:12]}... has more than {MAX_DIGITS} "
                              "characters")
        return kind(text)
    return parse


_JSON_TOKENS = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]|-?[0-9][0-9.eE+-]{' + str(MAX_DIGITS) + ",}")


def _line_of(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


def parse_json(text: str) -> Any:
    """JSON text to plain data: numbers of at most MAX_DIGITS characters, nesting capped
    (FileRefused with the line). NaN and Infinity come back as floats, for the caller's range
    check to refuse with the field's name."""
    depth = 0
    # one pass over the tokens that matter (strings skipped whole, so brackets and digits inside
    # them do not count): nesting, and numbers too long, each refused with its line
    for token in _JSON_TOKENS.finditer(text):
        char = token.group()[0]
        if char in "[{":
            depth += 1
            if depth > MAX_DEPTH:
                raise FileRefused(_line_of(text, token.start()),
                                  f"values are nested more than {MAX_DEPTH} deep")
        elif char in "]}":
            depth -= 1
        elif char != '"':
            key = re.search(r'"([^"\\]{1,40})"\s*:\s*$', text[max(0, token.start() - 60):
                                                            token.start()])
            field_name = f"{shown(key.group(1))}: " if key else ""
            raise FileRefused(_line_of(text, token.start()),
                              f"{field_name}the number {token.group()[:12]}... has more than "
                              f"{MAX_DIGITS} characters")
    try:
        return json.loads(text, parse_int=_json_number(int), parse_float=_json_number(float))
    except json.JSONDecodeError as exc:
        raise FileRefused(exc.lineno, f"not valid JSON ({exc.msg})") from None
    except RecursionError:  # pragma: no cover - the scan above caps nesting first
        raise FileRefused(0, f"values are nested more than {MAX_DEPTH} deep") from None
