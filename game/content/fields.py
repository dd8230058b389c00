"""Field declarations: the one description of a content field that validation, the JSON schema
for editors and the modding guide's tables are all made from.

A `Field` says what a value is (kind), its range and unit, whether it is required, and a help
line. `Checker` validates a `Document` against fields and collects every problem with its file,
line and field; it never raises for bad content.
"""

from __future__ import annotations

import difflib
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from game.content.safe_yaml import Document, dotted
from game.safe_read import shown

COLOUR_PATTERN = r"^#[0-9a-fA-F]{6}$"

# kinds: int, number, text, colour, path, vector (3 numbers), object (sub-fields), list (of one
# object declaration chosen by a `type` discriminator: the power's effects), flag (true/false),
# choice (one of `choices`: the scene files' words).
KINDS = ("int", "number", "text", "colour", "path", "vector", "object", "list", "flag", "choice")


@dataclass(frozen=True)
class Field:
    """One declared content field."""

    name: str
    kind: str
    help: str
    required: bool = True
    minimum: float | None = None
    maximum: float | None = None
    unit: str = ""
    fields: tuple[Field, ...] = ()  # object: its fields
    at_least_one_of: tuple[str, ...] = ()  # object: of these optional fields, one must be given
    suffixes: tuple[str, ...] = ()  # path: allowed file endings
    choices: tuple[str, ...] = ()  # choice: the allowed words
    max_length: int = 64  # text
    min_items: int = 1  # list
    max_items: int = 4  # list
    variants: tuple[Variant, ...] = ()  # list: one object shape per `type`
    example: Any = None

    def field(self, name: str) -> Field:
        """The sub-field called `name` (declarations are looked up, never copied)."""
        for sub in self.fields:
            if sub.name == name:
                return sub
        raise KeyError(name)

    def range_words(self) -> str:
        """Human words for the accepted values ("a number from 1.6 to 2.1 m")."""
        unit = f" {self.unit}" if self.unit else ""
        if self.kind in ("int", "number"):
            noun = "a whole number" if self.kind == "int" else "a number"
            return f"{noun} from {_num(self.minimum)} to {_num(self.maximum)}{unit}"
        if self.kind == "vector":
            return (f"a list of 3 numbers [x, y, z], each from {_num(self.minimum)} "
                    f"to {_num(self.maximum)}{unit}")
        if self.kind == "text":
            return f"text, 1 to {self.max_length} characters"
        if self.kind == "colour":
            return 'a colour written "#rrggbb"'
        if self.kind == "path":
            return ("a file path relative to the content folder, ending in "
                    + " or ".join(self.suffixes))
        if self.kind == "list":
            return f"a list of {self.min_items} to {self.max_items} effects"
        if self.kind == "flag":
            return "true or false"
        if self.kind == "choice":
            return "one of: " + ", ".join(self.choices)
        return "a map of the fields below"


@dataclass(frozen=True)
class Variant:
    """One shape a list item may take, chosen by its `type` field (an effect type)."""

    name: str
    help: str
    fields: tuple[Field, ...]
    example: dict = field(default_factory=dict)


def shown_path(path: Path) -> str:
    """A path relative to the working folder when it is under it (shorter messages), with any
    control character in a file name escaped."""
    try:
        # abspath, not resolve: a file that is a link is named by its own path, not its target
        return shown(Path(os.path.abspath(path)).relative_to(Path.cwd().resolve()))
    except ValueError:
        return shown(path)


def _num(value: float | None) -> str:
    if value is None:
        return "?"
    return str(int(value)) if float(value).is_integer() else str(value)


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a content file. `missing_file` problems (a named file that is
    missing, or a model the game cannot draw) are errors for `check` but only warnings in the
    game (the content still loads; a stand-in is shown)."""

    file: str
    line: int
    field: str
    message: str
    missing_file: bool = False

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:" if self.line > 0 else f"{self.file}:"
        return f"{where} {self.field}: {self.message}" if self.field else f"{where} {self.message}"


class Checker:
    """Validates one document against declared fields, collecting problems.

    `folder` is the content folder the file belongs to: paths must stay inside it. A named file
    that does not exist is a `missing_file` problem; anything else wrong makes the file broken.
    """

    def __init__(self, document: Document, file: str, folder: Path) -> None:
        self.document = document
        self.file = file
        self.folder = folder
        self.problems: list[Problem] = []

    def fail(self, path: tuple, message: str, missing_file: bool = False) -> None:
        self.problems.append(Problem(self.file, self.document.line(path), dotted(path), message,
                                     missing_file))

    @property
    def broken(self) -> bool:
        """True when a problem other than a missing file was found."""
        return any(not p.missing_file for p in self.problems)

    def check_object(self, fields: Sequence[Field], value: Any, path: tuple,
                     at_least_one_of: Sequence[str] = ()) -> dict[str, Any]:
        """Validated copy of a map: every known field checked, unknown fields reported."""
        if not isinstance(value, dict):
            self.fail(path, f"expected a map of fields, got {_kind_of(value)}")
            return {}
        known = {f.name: f for f in fields}
        out: dict[str, Any] = {}
        for key, item in value.items():
            if key not in known:
                close = difflib.get_close_matches(key, known, n=1)
                hint = f"; did you mean '{close[0]}'?" if close else ""
                self.fail(path + (key,), f"unknown field '{key}' (allowed: "
                          f"{', '.join(known)}){hint}")
                continue
            checked = self.check_value(known[key], item, path + (key,))
            if checked is not _BAD:
                out[key] = checked
        for f in fields:
            if f.required and f.name not in value:
                self.fail(path, f"missing field '{f.name}' ({f.help}: {f.range_words()})")
        if at_least_one_of and not any(name in value for name in at_least_one_of):
            self.fail(path, "give at least one of: " + ", ".join(at_least_one_of))
        return out

    def check_value(self, f: Field, value: Any, path: tuple) -> Any:
        """Validated value, or _BAD after reporting why it is wrong."""
        check: Callable[[Field, Any, tuple], Any] = getattr(self, f"_check_{f.kind}")
        return check(f, value, path)

    def _wrong(self, f: Field, value: Any, path: tuple) -> Any:
        self.fail(path, f"{_show(value)} is not allowed; expected {f.range_words()}")
        return _BAD

    def _check_int(self, f: Field, value: Any, path: tuple) -> Any:
        # compare before converting: a 400-digit integer is out of range, not an OverflowError
        if not _is_number(value) or not f.minimum <= value <= f.maximum:
            return self._wrong(f, value, path)
        if not float(value).is_integer():
            return self._wrong(f, value, path)
        return int(value)

    def _check_number(self, f: Field, value: Any, path: tuple) -> Any:
        # NaN fails every comparison and infinities are out of range, so no finiteness test
        if not _is_number(value) or not f.minimum <= value <= f.maximum:
            return self._wrong(f, value, path)
        return float(value)

    def _check_vector(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, list) or len(value) != 3:
            return self._wrong(f, value, path)
        out = []
        for i, item in enumerate(value):
            number = self._check_number(f, item, path + (i,))
            if number is _BAD:
                return _BAD
            out.append(number)
        return tuple(out)

    def _check_text(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, str) or not 1 <= len(value.strip()) <= f.max_length:
            return self._wrong(f, value, path)
        return value.strip()

    def _check_colour(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, str) or not re.match(COLOUR_PATTERN, value):
            return self._wrong(f, value, path)
        return tuple(int(value[i:i + 2], 16) / 255.0 for i in (1, 3, 5))

    def _check_path(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, str) or not value.lower().endswith(f.suffixes):
            return self._wrong(f, value, path)
        if value.startswith(("/", "\\")) or "\\" in value or re.match(r"^[A-Za-z]:", value):
            self.fail(path, f"'{value}' must be a relative path inside the content folder "
                      "(forward slashes, no drive or leading /)")
            return _BAD
        root = self.folder.resolve()
        try:
            target = (root / value).resolve()
            found = target.is_file()
        except (OSError, ValueError) as exc:  # a NUL byte, a name too long for the file system
            self.fail(path, f"{_show(value)} is not a file name this system can use "
                      f"({getattr(exc, 'strerror', None) or exc})")
            return _BAD
        if not target.is_relative_to(root):
            self.fail(path, f"'{value}' points outside its content folder "
                      f"({shown_path(self.folder)}); paths may not leave it")
            return _BAD
        if not found:
            self.fail(path, f"'{value}' does not exist (looked for {shown_path(target)})",
                      missing_file=True)
        return target

    def _check_flag(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, bool):
            return self._wrong(f, value, path)
        return value

    def _check_choice(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, str) or value not in f.choices:
            return self._wrong(f, value, path)
        return value

    def _check_object(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, dict):
            return self._wrong(f, value, path)
        return self.check_object(f.fields, value, path, f.at_least_one_of)

    def _check_list(self, f: Field, value: Any, path: tuple) -> Any:
        if not isinstance(value, list) or not f.min_items <= len(value) <= f.max_items:
            return self._wrong(f, value, path)
        variants = {v.name: v for v in f.variants}
        out = []
        for i, item in enumerate(value):
            where = path + (i,)
            if not isinstance(item, dict):
                self.fail(where, f"expected a map with a 'type' field, got {_kind_of(item)}")
                continue
            kind = item.get("type")
            if not isinstance(kind, str) or kind not in variants:
                close = difflib.get_close_matches(str(kind), variants, n=1)
                hint = f"; did you mean '{close[0]}'?" if close else ""
                what = "missing 'type'" if kind is None else f"unknown effect type {_show(kind)}"
                self.fail(where + ("type",) if kind is not None else where,
                          f"{what} (known: {', '.join(variants)}){hint}")
                continue
            rest = {k: v for k, v in item.items() if k != "type"}
            checked = self.check_object(variants[kind].fields, rest, where)
            out.append((kind, checked))
        return out


_BAD = object()  # marks a value already reported as wrong


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _kind_of(value: Any) -> str:
    if isinstance(value, bool):
        return "true/false"
    if _is_number(value):
        return "a number"
    if isinstance(value, str):
        return "text"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a map"
    return "nothing" if value is None else type(value).__name__


def _show(value: Any) -> str:
    if isinstance(value, dict | list):
        return _kind_of(value)
    shown = repr(value) if not isinstance(value, str) else f"'{value}'"
    return shown if len(shown) <= 40 else shown[:37] + "..."


# ----- JSON schema for editors -------------------------------------------------------------------

def json_schema_of(f: Field) -> dict[str, Any]:
    """The JSON schema (draft 2020-12 vocabulary) for one declared field."""
    out: dict[str, Any] = {"description": f.help + (f" ({f.unit})" if f.unit else "")}
    if f.kind in ("int", "number"):
        out["type"] = "integer" if f.kind == "int" else "number"
        out["minimum"], out["maximum"] = f.minimum, f.maximum
    elif f.kind == "vector":
        number = {"type": "number", "minimum": f.minimum, "maximum": f.maximum}
        out.update(type="array", items=number, minItems=3, maxItems=3)
    elif f.kind == "text":
        out.update(type="string", minLength=1, maxLength=f.max_length)
    elif f.kind == "colour":
        out.update(type="string", pattern=COLOUR_PATTERN)
    elif f.kind == "flag":
        out["type"] = "boolean"
    elif f.kind == "choice":
        out["enum"] = list(f.choices)
    elif f.kind == "path":
        ends = "|".join(re.escape(s) for s in f.suffixes)
        out.update(type="string", pattern=rf"^(?![/\\])(?![A-Za-z]:)[^\\]*({ends})$")
    elif f.kind == "object":
        out.update(object_schema(f.fields, f.at_least_one_of))
    elif f.kind == "list":
        items = []
        for v in f.variants:
            shape = object_schema((Field("type", "text", v.help),) + v.fields)
            shape["properties"]["type"] = {"const": v.name, "description": v.help}
            shape["required"] = ["type"] + shape["required"]
            items.append(shape)
        out.update(type="array", minItems=f.min_items, maxItems=f.max_items,
                   items={"oneOf": items})
    if f.example is not None:
        out["examples"] = [f.example]
    return out


def object_schema(fields: Sequence[Field], at_least_one_of: Sequence[str] = ()) -> dict:
    """Schema of a map with exactly these fields (unknown keys are errors, as in the game)."""
    out: dict[str, Any] = {
        "type": "object",
        "properties": {f.name: json_schema_of(f) for f in fields},
        "required": [f.name for f in fields if f.required],
        "additionalProperties": False,
    }
    if at_least_one_of:
        out["anyOf"] = [{"required": [name]} for name in at_least_one_of]
    return out
