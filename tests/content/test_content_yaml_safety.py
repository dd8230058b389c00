"""Content from strangers cannot hurt: no object-building tags, no alias bombs, no huge files."""

from __future__ import annotations

from pathlib import Path

import pytest

from game.content import load_content
from game.content.__main__ import main as content_main
from game.content.fields import shown_path as shown
from game.content.safe_yaml import MAX_FILE_BYTES, MAX_NODES, ContentFileError, parse_document

BILLION_LAUGHS = """\
format: 1
a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
"""


def write_character(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "characters" / "bad.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def only_line(path: Path, capsys) -> str:
    assert content_main(["check", str(path)]) == 1
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 1
    return lines[0]


def test_a_billion_laughs_file_is_refused_quickly(tmp_path, capsys):
    path = write_character(tmp_path, BILLION_LAUGHS)
    line = only_line(path, capsys)
    # 9**9 values if expanded; the walk stops at the budget and names the first field over it
    assert line.startswith(f"{shown(path)}:5: the file expands to more than {MAX_NODES} values")
    assert load_content(base_dir=tmp_path).characters == {}


def test_an_object_building_tag_is_refused_not_run(tmp_path, capsys):
    marker = tmp_path / "ran"
    path = write_character(tmp_path, "format: 1\nname: !!python/object/apply:os.system\n"
                           f"  - touch {marker}\n")
    line = only_line(path, capsys)
    assert line == (f"{shown(path)}:2: the tag !!python/object/apply:os.system is not allowed on "
                    "a list")
    assert not marker.exists()


def test_a_custom_tag_is_refused(tmp_path, capsys):
    path = write_character(tmp_path, "format: 1\nname: !shout Titan\n")
    assert only_line(path, capsys) == (f"{shown(path)}:2: the tag !shout is not allowed here: "
                                       "the file holds plain text, numbers, lists and maps")


def test_an_oversized_file_is_refused_before_parsing(tmp_path, capsys):
    path = write_character(tmp_path, "format: 1\n" + "# padding\n" * (MAX_FILE_BYTES // 10))
    line = only_line(path, capsys)
    assert line == (f"{shown(path)}:1: the file is larger than {MAX_FILE_BYTES} bytes, the most "
                    "it may be")


def test_a_field_given_twice(tmp_path, capsys):
    path = write_character(tmp_path, "format: 1\nname: A\nname: B\n")
    assert only_line(path, capsys) == f"{shown(path)}:3: name: given twice (first on line 2)"


def test_merge_keys_are_refused(tmp_path, capsys):
    path = write_character(tmp_path, "base: &b {height: 2}\nbody:\n  <<: *b\n")
    assert only_line(path, capsys) == (f"{shown(path)}:3: merge keys (<<) are not supported; "
                                       "write each field out")


def test_a_number_too_long_to_read_is_a_problem_not_a_crash(tmp_path, capsys):
    path = write_character(tmp_path, "name: Titan\nformat: " + "9" * 5000 + "\n")
    assert only_line(path, capsys) == (f"{shown(path)}:2: format: the number 999999999999... "
                                       "has more than 40 characters")
    assert load_content(base_dir=tmp_path).characters == {}


def test_a_file_that_is_not_text(tmp_path, capsys):
    path = write_character(tmp_path, "")
    path.write_bytes(b"format: 1\nname: \xff\xfe\n")
    assert only_line(path, capsys) == f"{shown(path)}:2: the file is not UTF-8 text (byte 16)"


def test_an_empty_file(tmp_path, capsys):
    path = write_character(tmp_path, "# nothing here\n")
    assert only_line(path, capsys) == f"{shown(path)}:1: the file is empty"


@pytest.mark.parametrize("text", ["&a [*a]\n", "x: &a {y: *a}\n"])
def test_a_recursive_alias_ends(text):
    with pytest.raises(ContentFileError) as error:
        parse_document(text)
    assert "nested more than" in error.value.message


def test_every_field_has_its_line():
    document = parse_document("format: 1\nbody:\n  height: 2\n  reach: 1\nlist:\n  - 1\n  - 2\n")
    assert document.lines[("body", "reach")] == 4
    assert document.lines[("list", 1)] == 7
    assert document.line(("body", "nothing", "deeper")) == 2
