"""Benchmarks, not tests: `python -m game.bench physics|render|video|accuracy [--json]`.

Each subcommand is a module here with `main(argv) -> int`; numbers are printed, never asserted.
"""
