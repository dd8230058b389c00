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


def test_importing_a_kernel_module_clears_a_stale_cache_first(tmp_path):
    """The package imports no numba; each module with cached kernels clears a stale cache as
    it is imported (kernel_cache.ensure_fresh), before any of its kernels can load."""
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    probe = ("import sys; from game.physics import kernel_cache as c; "
             "folder = c.cache_dirs()[0][0]; folder.mkdir(parents=True, exist_ok=True); "
             "(folder / c.STAMP).write_text('stale\\n'); "
             "(folder / 'kernels.all_finite-1.py311.nbi').write_bytes(b'old'); "
             "import game.physics.kernels; "
             "print((folder / 'kernels.all_finite-1.py311.nbi').exists(), "
             "(folder / c.STAMP).read_text().strip() == c.sources_digest())")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    out = subprocess.run([sys.executable, "-c", probe], cwd=root, env=env, capture_output=True,
                         text=True, check=True).stdout.split()
    assert out == ["False", "True"]


def test_ensure_fresh_clears_once_a_process(monkeypatch):
    calls = []
    monkeypatch.setattr(kernel_cache, "_checked", False)
    monkeypatch.setattr(kernel_cache, "clear_if_sources_changed", lambda: calls.append(1))
    kernel_cache.ensure_fresh()
    kernel_cache.ensure_fresh()
    assert calls == [1]
