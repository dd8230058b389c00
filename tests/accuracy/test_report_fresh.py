"""docs/ACCURACY.md can never go stale silently: it records the digest of the physics sources it
was made from, and this fails as soon as they differ, naming the command that regenerates it."""

from game.bench import accuracy as A


def test_the_accuracy_report_was_made_from_the_current_physics_sources():
    report = A.ROOT / "docs" / "ACCURACY.md"
    recorded = A.recorded_digest(report.read_text(encoding="utf-8"))
    current = A.source_digest()
    assert recorded == current, (
        f"docs/ACCURACY.md was made from other physics sources (digest {recorded or 'none'}, now "
        f"{current}: {', '.join(A.SOURCE_GLOBS)} changed since). Regenerate the report, its "
        f"plots and the digest with `{A.COMMAND}` (about 10 minutes) and commit "
        "docs/ACCURACY.md, docs/accuracy.png and docs/accuracy_reference.png.")
