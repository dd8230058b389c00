"""`python -m game.content check [PATH ...] [--data DIR ...]` and `python -m game.content schema`.

`check` prints one `file:line: field: message` line per problem and exits 1 when there is any
(a missing file the content names counts), 0 when everything is clean. `schema` prints the JSON
schema of a character (or `--kind powerup`) file, or writes it with `--output FILE`; `reference`
prints the field and effect tables that docs/MODDING.md carries.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from game.content.loader import check_paths
from game.content.schema import KINDS, json_schema, reference_markdown


def schema_text(kind: str) -> str:
    """The exported schema exactly as committed in docs/<kind>.schema.json."""
    return json.dumps(json_schema(kind), indent=2) + "\n"


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m game.content",
                                     description="Check Shootout content or export its schema.")
    commands = parser.add_subparsers(dest="command", required=True)
    check = commands.add_parser("check", help="check content files; exit 1 if any is wrong")
    check.add_argument("paths", nargs="*", metavar="PATH",
                       help="files or content folders (default: data/ and every --data DIR)")
    check.add_argument("--data", action="append", default=[], metavar="DIR",
                       help="a mod content folder to check with the game's own (repeatable)")
    schema = commands.add_parser("schema", help="print the JSON schema for editors")
    schema.add_argument("--kind", choices=sorted(KINDS), default="character")
    schema.add_argument("--output", metavar="FILE", help="write it to FILE instead")
    commands.add_parser("reference", help="print the field and effect tables of docs/MODDING.md")
    return parser


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    if args.command == "reference":
        sys.stdout.write(reference_markdown())
        return 0
    if args.command == "schema":
        text = schema_text(args.kind)
        if args.output is None:
            sys.stdout.write(text)
            return 0
        target = Path(args.output)
        if target.is_dir() or not target.parent.is_dir():
            where = "is a folder; name a file" if target.is_dir() else \
                f"its folder {target.parent} does not exist"
            _parser().error(f"--output {target}: {where}")
        fd, temp = tempfile.mkstemp(dir=target.parent, prefix=target.name, suffix=".tmp")
        try:
            with os.fdopen(fd, "w") as out:
                out.write(text)
            os.replace(temp, target)
        except OSError as exc:
            Path(temp).unlink(missing_ok=True)
            print(f"python -m game.content: cannot write {target}: {exc.strerror}",
                  file=sys.stderr)
            return 2
        return 0
    problems, checked = check_paths(args.paths, args.data)
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} problem(s) in {checked} file(s)", file=sys.stderr)
        return 1
    print(f"ok: {checked} file(s) checked")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
