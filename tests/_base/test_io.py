"""Atomic output files: errors name the user's path, permissions follow umask."""

import errno
import os
import shutil
import stat
from contextlib import contextmanager
from pathlib import Path

import pytest

from booster_sym._base.io import atomic_write, atomic_write_text

ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


@contextmanager
def umask(mask: int):
    old = os.umask(mask)
    try:
        yield
    finally:
        os.umask(old)


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def _no_temporaries(folder: Path) -> None:
    assert not [p.name for p in folder.rglob(".*")], "a temporary file was left"


def test_output_under_a_regular_file_names_the_users_path(tmp_path):
    (tmp_path / "afile").write_text("x")
    target = tmp_path / "afile" / "x.json"
    with pytest.raises(NotADirectoryError) as info:
        atomic_write_text(target, "{}")
    err = info.value
    assert err.errno == errno.ENOTDIR
    assert err.filename == str(target) and err.filename2 is None
    assert str(err) == f"[Errno {errno.ENOTDIR}] Not a directory: '{target}'"
    assert ".tmp" not in str(err) and ".x.json." not in str(err)
    _no_temporaries(tmp_path)


def test_the_path_is_named_as_the_user_wrote_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("afile").write_text("x")
    with pytest.raises(OSError) as info:
        atomic_write_text("afile/x.json", "{}")
    assert info.value.filename == "afile/x.json"
    with pytest.raises(FileNotFoundError) as info:
        atomic_write_text(Path("missing") / "x.json", "{}")
    assert info.value.filename == os.path.join("missing", "x.json")


def test_output_onto_a_directory_names_the_users_path(tmp_path):
    (tmp_path / "x.json").mkdir()
    with pytest.raises(IsADirectoryError) as info:
        atomic_write_text(tmp_path / "x.json", "{}")
    assert info.value.filename == str(tmp_path / "x.json")
    assert info.value.filename2 is None
    _no_temporaries(tmp_path)


@pytest.mark.skipif(ROOT, reason="root ignores directory permissions")
@pytest.mark.skipif(not hasattr(os, "geteuid"), reason="POSIX permissions")
def test_output_in_a_read_only_directory_names_the_users_path(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        with pytest.raises(PermissionError) as info:
            atomic_write_text(ro / "x.json", "{}")
        assert info.value.filename == str(ro / "x.json")
        assert list(ro.iterdir()) == []
    finally:
        ro.chmod(0o755)


def test_a_refused_temporary_file_names_the_users_path(tmp_path, monkeypatch):
    """What a read-only directory does, also where the tests run as root."""
    import tempfile

    def refuse(dir, prefix, suffix):
        raise PermissionError(errno.EACCES, "Permission denied",
                              os.path.join(dir, prefix + "abc123" + suffix))

    monkeypatch.setattr(tempfile, "mkstemp", refuse)
    with pytest.raises(PermissionError) as info:
        atomic_write_text(tmp_path / "x.json", "{}")
    assert info.value.filename == str(tmp_path / "x.json")
    assert str(info.value) == (f"[Errno {errno.EACCES}] Permission denied: "
                               f"'{tmp_path / 'x.json'}'")


def test_an_error_about_another_file_keeps_its_name(tmp_path):
    source = tmp_path / "no_such_source.pdf"
    with pytest.raises(FileNotFoundError) as info:
        atomic_write(tmp_path / "out.pdf", lambda t: shutil.copyfile(source, t))
    assert info.value.filename == str(source)
    assert list(tmp_path.iterdir()) == []


def test_a_full_disk_names_the_users_path(tmp_path):
    def full(tmp):
        Path(tmp).write_text("half")
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(OSError) as info:
        atomic_write(tmp_path / "x.pdf", full)
    assert (info.value.errno, info.value.filename) == (errno.ENOSPC,
                                                       str(tmp_path / "x.pdf"))
    with pytest.raises(OSError, match="^disk full$"):  # a bare message: as is
        atomic_write(tmp_path / "x.pdf", lambda tmp: (_ for _ in ()).throw(
            OSError("disk full")))
    assert list(tmp_path.iterdir()) == []


def test_a_failed_writer_leaves_the_target_untouched(tmp_path):
    target = tmp_path / "x.txt"
    target.write_text("old")

    def broken(tmp):
        Path(tmp).write_text("half")
        raise RuntimeError("writer failed")

    with pytest.raises(RuntimeError, match="writer failed"):
        atomic_write(target, broken)
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["x.txt"]


@pytest.mark.parametrize("mask", [0o022, 0o027, 0o077, 0o002])
def test_new_files_get_the_permissions_of_a_plain_open(tmp_path, mask):
    with umask(mask):
        with open(tmp_path / "plain.txt", "w") as fh:
            fh.write("x")
        atomic_write_text(tmp_path / "atomic.txt", "x")
        atomic_write(tmp_path / "bytes.bin",
                     lambda t: Path(t).write_bytes(b"\0"))
    expected = 0o666 & ~mask
    assert _mode(tmp_path / "plain.txt") == expected
    assert _mode(tmp_path / "atomic.txt") == expected
    assert _mode(tmp_path / "bytes.bin") == expected


def test_a_replaced_file_keeps_its_permissions_as_with_open(tmp_path):
    target = tmp_path / "x.txt"
    target.write_text("old")
    target.chmod(0o640)
    with umask(0o022):
        atomic_write_text(target, "new")
    assert target.read_text() == "new" and _mode(target) == 0o640


def test_every_command_output_has_the_umask_permissions(tmp_path):
    """The .tex, the exports and the figures: none is left mode 0600."""
    pytest.importorskip("matplotlib")
    from booster_sym.cli.app import main
    from booster_sym.inputs.vehicle import builtin_vehicle
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.output.latex import write_latex
    from booster_sym.output.plots import write_locus_plots

    with umask(0o027):
        tex = write_latex(1, tmp_path / "latex")
        assert main(["export", "--format", "json", "--out",
                     str(tmp_path / "e.json")]) == 0
        figs = write_locus_plots(BoosterModel(builtin_vehicle()).locus()[:1],
                                 tmp_path / "figs")
    for path in [tex, tmp_path / "e.json", *figs]:
        assert _mode(path) == 0o640, path


def test_cli_names_the_output_path_not_a_temporary(tmp_path, capsys):
    from booster_sym.cli.app import main

    (tmp_path / "afile").write_text("x")
    bad = tmp_path / "afile" / "x.json"
    assert main(["export", "--format", "json", "--out", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err == f"booster-sym: error: {bad}: Not a directory\n"
