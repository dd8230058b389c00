"""numba caches each kernel keyed on its own file only; the stamp makes a change to any physics
source clear the package's cached kernels, so an updated game never runs stale machine code."""

from pathlib import Path

import pytest
from numba.core import config

from game.physics import kernel_cache


@pytest.fixture
def package(tmp_path, monkeypatch):
    pkg = tmp_path / "physics"
    pkg.mkdir()
    (pkg / "kernels.py").write_text("def step(): pass\n")
    (pkg / "xpbd.py").write_text("from kernels import step\n")
    monkeypatch.setattr(config, "CACHE_DIR", str(tmp_path / "cache"))
    return pkg


def cached(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.suffix in (".nbi", ".nbc"))


def fill(folder: Path) -> None:
    for name in ("xpbd.match_frame-234.py311.nbi", "xpbd.match_frame-234.py311.1.nbc",
                 "kernels.step-10.py311.nbi", "other.thing-1.py311.nbi"):
        (folder / name).write_bytes(b"machine code")


def test_first_start_stamps_the_folder_numba_will_use(package):
    folder, first = kernel_cache.cache_dirs(package)[0]
    assert first and not folder.exists()
    assert kernel_cache.clear_if_sources_changed(package) == []
    assert (folder / kernel_cache.STAMP).read_text().strip() == \
        kernel_cache.sources_digest(package)


def test_a_change_to_a_called_file_clears_the_callers_cached_kernels(package):
    folder = kernel_cache.cache_dirs(package)[0][0]
    kernel_cache.clear_if_sources_changed(package)
    fill(folder)
    assert kernel_cache.clear_if_sources_changed(package) == []  # same sources: kept
    assert len(cached(folder)) == 4
    (package / "kernels.py").write_text("def step(): return 1\n")  # xpbd.py itself unchanged
    removed = kernel_cache.clear_if_sources_changed(package)
    assert sorted(p.name for p in removed) == sorted(
        ["xpbd.match_frame-234.py311.nbi", "xpbd.match_frame-234.py311.1.nbc",
         "kernels.step-10.py311.nbi"])
    assert cached(folder) == ["other.thing-1.py311.nbi"]  # not this package's: left alone
    assert kernel_cache.clear_if_sources_changed(package) == []  # stamped again


def test_the_digest_covers_names_and_contents(package):
    before = kernel_cache.sources_digest(package)
    (package / "xpbd.py").rename(package / "solver.py")
    assert kernel_cache.sources_digest(package) != before
