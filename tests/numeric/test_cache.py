"""The disk cache of compiled models: hits, corruption, staleness, concurrency, CLI."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from booster_sym.numeric import cache


@pytest.fixture
def cache_dir(tmp_path, monkeypatch):
    d = tmp_path / "cache"
    monkeypatch.setenv(cache.CACHE_ENV, str(d))
    return d


def _env(d: Path) -> dict:
    env = dict(os.environ)
    env[cache.CACHE_ENV] = str(d)
    return env


def test_cache_dir_follows_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.CACHE_ENV, str(tmp_path / "x"))
    assert cache.cache_dir() == tmp_path / "x"
    monkeypatch.delenv(cache.CACHE_ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.cache_dir() == tmp_path / "xdg" / "booster-sym"


def test_miss_then_hit(cache_dir):
    calls = []

    def build():
        calls.append(1)
        return "X = 1\n"

    body, hit = cache.load_source("unit-test", build)
    assert not hit and "X = 1" in body and calls == [1]
    body2, hit2 = cache.load_source("unit-test", build)
    assert hit2 and body2 == body and calls == [1]


@pytest.mark.parametrize("damage", ["truncate", "edit", "garbage", "empty"])
def test_corrupt_entry_is_rebuilt_never_trusted(cache_dir, damage):
    cache.load_source("unit-test", lambda: "X = 1\n")
    (path,) = list(cache_dir.glob("unit-test-*.py"))
    text = path.read_text()
    path.write_text({"truncate": text[: len(text) // 2],
                     "edit": text.replace("X = 1", "X = 2"),
                     "garbage": "\x00\xff not python",
                     "empty": ""}[damage])
    body, hit = cache.load_source("unit-test", lambda: "X = 3\n")
    assert not hit and "X = 3" in body
    assert cache.load_source("unit-test", lambda: "X = 4\n") == (body, True)


def test_an_entry_under_another_key_is_not_used(cache_dir):
    cache.load_source("key-a", lambda: "X = 1\n")
    (path,) = list(cache_dir.glob("key-a-*.py"))
    path.rename(path.with_name(path.name.replace("key-a", "key-b")))
    body, hit = cache.load_source("key-b", lambda: "X = 2\n")
    assert not hit and "X = 2" in body


def test_stale_entries_are_pruned_on_rebuild(cache_dir):
    cache.load_source("unit-test", lambda: "X = 1\n")
    (path,) = list(cache_dir.glob("unit-test-*.py"))
    stale = path.with_name("unit-test-0123456789abcdef.py")
    path.rename(stale)
    info = cache.info()
    assert [current for _, _, current in info.entries] == [False]
    cache.load_source("unit-test", lambda: "X = 1\n")
    assert not stale.exists()
    assert [current for _, _, current in cache.info().entries] == [True]


def test_unwritable_cache_still_works(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv(cache.CACHE_ENV, str(blocker / "sub"))
    body, hit = cache.load_source("unit-test", lambda: "X = 1\n")
    assert not hit and "X = 1" in body


def test_compiled_models_survive_a_truncated_cache_file(cache_dir):
    """End to end: truncate every entry, run the command again, same answer."""
    cmd = [sys.executable, "-m", "booster_sym", "analyze", "--json"]
    first = subprocess.run(cmd, env=_env(cache_dir), capture_output=True, text=True,
                           check=True)
    entries = list(cache_dir.glob("*.py"))
    assert entries
    for p in entries:
        p.write_bytes(p.read_bytes()[:100])
    second = subprocess.run(cmd, env=_env(cache_dir), capture_output=True,
                            text=True, check=True)
    assert json.loads(second.stdout) == json.loads(first.stdout)
    assert all(p.stat().st_size > 100 for p in cache_dir.glob("*.py"))


def test_concurrent_processes_fill_one_entry_safely(cache_dir):
    code = ("from booster_sym.numeric import compiled; "
            "print(compiled.fig2('approx').rigid_outputs[0])")
    procs = [subprocess.Popen([sys.executable, "-c", code], env=_env(cache_dir),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for _ in range(4)]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    assert all(o.strip() == "S_theta" for o, _ in outs)
    (entry,) = list(cache_dir.glob("fig2-approx-*.py"))
    assert cache._checked(entry.read_text(), "fig2-approx") is not None
    assert not list(cache_dir.glob("*.tmp"))


def test_numeric_cli_path_imports_neither_sympy_nor_matplotlib(cache_dir):
    env = _env(cache_dir)
    subprocess.run([sys.executable, "-m", "booster_sym", "analyze"], env=env,
                   check=True, capture_output=True)  # fill the cache
    code = ("import sys; from booster_sym.cli.app import main; "
            "main(['analyze', '--json']); "
            "bad = [m for m in ('sympy', 'matplotlib', 'scipy.optimize') "
            "if m in sys.modules]; "
            "sys.stderr.write('LOADED ' + ','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True,
                         capture_output=True, text=True)
    assert out.stderr.strip().endswith("LOADED"), out.stderr


def test_cache_cli_info_and_clear(cache_dir):
    from booster_sym.cli.app import main

    cache.load_source("unit-test", lambda: "X = 1\n")
    assert main(["cache", "info"]) == 0
    assert cache.info().entries
    assert main(["cache", "clear"]) == 0
    assert cache.info().entries == ()


def test_cache_info_text(cache_dir, capsys):
    cache.load_source("unit-test", lambda: "X = 1\n")
    text = cache.info().as_text()
    assert str(cache_dir) in text and "unit-test" in text and "1 " in text
