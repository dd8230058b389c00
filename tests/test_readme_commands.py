"""README's two commands and CI: CI installs exactly what README's first command installs."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    return [block.strip() for block in re.findall(r"```bash\n(.*?)```", text, re.S)[:2]]


def install_part(command: str) -> str:
    """The first command less its last step (starting the game)."""
    steps = [step.strip() for step in command.split("&&")]
    assert steps[-1].endswith("main.py"), command
    return " && ".join(steps[:-1])


def test_readme_first_command_makes_and_uses_a_virtual_environment():
    first, second = readme_commands()
    steps = [step.strip() for step in first.split("&&")]
    assert steps[0].startswith("python3 -m venv ")
    venv = steps[0].split()[-1]
    # every later step runs the venv's own tools, never the system's pip or python
    assert all(step.startswith(f"{venv}/bin/") for step in steps[1:])
    assert second.startswith(f"{venv}/bin/python -m pytest")


def test_ci_runs_the_install_part_exactly():
    first, second = readme_commands()
    ci_lines = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    assert install_part(first) in ci_lines
    assert second in ci_lines
    assert ".venv/bin/mypy" in ci_lines  # the type check, configured in pyproject.toml


def test_install_part_drops_only_the_start():
    assert install_part("a && b c && d/python main.py") == "a && b c"
