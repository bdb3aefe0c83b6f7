"""io.py against the operating system: special files, name limits, umask, failing and interrupted writes."""

from __future__ import annotations

import errno
import os
import signal
import stat
import threading

import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.model import io as io_mod
from wbm_gen.model.errors import LoadError, OutputExistsError, UsageError
from wbm_gen.model.io import read_text, refuse_overwrite, sigint_deferred, write_atomic, write_atomic_many

#: Linux's NAME_MAX for ext4, overlayfs and tmpfs: a 300-byte name is over it, a 250-byte one is not.
NAME_MAX = 255


def _leftovers(folder):
    return sorted(p.name for p in folder.rglob("*") if p.name.endswith(".tmp"))


def _read_in_thread(path, seconds=5.0):
    """read_text in a thread: (finished?, exception) so a reader that blocks fails the test, not hangs it."""
    box = {}

    def target():
        try:
            read_text(path)
        except BaseException as exc:  # noqa: BLE001 - handed to the test
            box["exc"] = exc

    t = threading.Thread(target=target, daemon=True)
    t.start()
    t.join(seconds)
    return not t.is_alive(), box.get("exc")


def test_a_fifo_with_no_writer_is_refused_at_once(tmp_path):
    fifo = tmp_path / "task.yaml"
    os.mkfifo(fifo)
    finished, exc = _read_in_thread(fifo)
    assert finished, "read_text blocked on a FIFO"  # open(2) without O_NONBLOCK waits for a writer forever
    assert isinstance(exc, LoadError) and "FIFO" in str(exc) and str(fifo) in str(exc)


@pytest.mark.parametrize("device, kind", [("/dev/zero", "character device"), ("/dev/null", "character device")])
def test_devices_are_refused_unread(device, kind):
    # /dev/zero never ends and reports st_size 0; /dev/null reads as empty: neither is a task file
    finished, exc = _read_in_thread(device)
    assert finished and isinstance(exc, LoadError) and kind in str(exc)


def test_the_byte_cap_holds_whatever_st_size_says():
    # /proc files report st_size 0 (proc(5)) but hold text; the cap must count the bytes actually read
    assert os.stat("/proc/self/maps").st_size == 0
    with pytest.raises(LoadError, match="over the .* MB limit"):
        read_text("/proc/self/maps", max_bytes=64)
    assert "r" in read_text("/proc/self/maps", max_bytes=10**7)


def test_names_over_the_limit_are_one_clear_error(tmp_path):
    long = tmp_path / ("a" * (NAME_MAX + 45) + ".yaml")
    with pytest.raises(LoadError, match="longer than the file system allows"):
        read_text(long)
    with pytest.raises(UsageError, match="longer than the file system allows"):
        write_atomic(long, "a: 1\n")
    assert list(tmp_path.iterdir()) == []


def test_a_name_just_under_the_limit_is_written(tmp_path):
    # the temp file beside it must not be longer than the target (".<name>.<pid>.<n>.tmp" would be)
    p = tmp_path / ("b" * (NAME_MAX - 5) + ".yaml")
    write_atomic(p, "a: 1\n")
    assert p.read_text() == "a: 1\n" and _leftovers(tmp_path) == []


def test_a_parent_that_is_a_file_is_named(tmp_path):
    (tmp_path / "plain").write_text("x")
    target = tmp_path / "plain" / "deeper" / "out.yaml"
    with pytest.raises(UsageError) as exc:
        write_atomic(target, "a: 1\n", force=True)
    assert f"{tmp_path / 'plain'} is a file, not a folder" in str(exc.value)


def test_a_folder_is_never_replaced_even_with_force(tmp_path):
    (tmp_path / "out.yaml").mkdir()
    with pytest.raises(UsageError, match="is a folder"):
        write_atomic(tmp_path / "out.yaml", "a: 1\n", force=True)
    assert (tmp_path / "out.yaml").is_dir()


def test_a_fifo_as_output_is_refused(tmp_path):
    os.mkfifo(tmp_path / "out.yaml")
    with pytest.raises(UsageError, match="FIFO"):
        refuse_overwrite(tmp_path / "out.yaml", force=True)


@pytest.mark.parametrize("mask", [0o022, 0o002, 0o027, 0o077])
def test_files_get_the_users_umask(tmp_path, mask):
    old = os.umask(mask)
    try:
        write_atomic(tmp_path / "a.yaml", "a: 1\n")
        write_atomic(tmp_path / "a.yaml", "a: 2\n", force=True)  # a replacement too
    finally:
        os.umask(old)
    # open(2) creates a file with mode & ~umask; wbm-gen asks for 0666 like any text writer (0644 under 022)
    assert stat.S_IMODE((tmp_path / "a.yaml").stat().st_mode) == 0o666 & ~mask


@pytest.mark.parametrize("failure", ["enospc_write", "enospc_rename", "interrupt_write"])
def test_a_failed_write_leaves_the_old_file_and_no_temp(tmp_path, monkeypatch, failure):
    p = tmp_path / "out.yaml"
    p.write_text("old: 1\n")
    if failure == "enospc_rename":
        def boom(*a):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        monkeypatch.setattr(io_mod.os, "replace", boom)
    else:
        exc_type = KeyboardInterrupt if failure == "interrupt_write" else None

        def boom(fd, data):
            os.write(fd, data[:3])  # part of the text reached the disk, then the device filled up
            raise exc_type() if exc_type else OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        monkeypatch.setattr(io_mod, "_write_all", boom)
    expected = KeyboardInterrupt if failure == "interrupt_write" else LoadError
    with pytest.raises(expected) as exc:
        write_atomic(p, "new: 2\n" * 100, force=True)
    if expected is LoadError:
        assert str(p) in str(exc.value) and "no space left" in str(exc.value)
    assert p.read_text() == "old: 1\n" and _leftovers(tmp_path) == []


def test_a_unit_whose_second_rename_fails_leaves_none_of_its_files(tmp_path, monkeypatch):
    real = os.replace
    calls = []

    def second_fails(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(errno.EIO, os.strerror(errno.EIO))
        real(src, dst)

    monkeypatch.setattr(io_mod.os, "replace", second_fails)
    with pytest.raises(LoadError):
        write_atomic_many([(tmp_path / "a" / "x.yaml", "1\n"), (tmp_path / "b" / "x.yaml", "2\n"),
                           (tmp_path / "c" / "x.yaml", "3\n")])
    assert [p for p in tmp_path.rglob("*") if p.is_file()] == []


def test_a_unit_refuses_before_writing_anything(tmp_path):
    (tmp_path / "b.yaml").write_text("keep\n")
    with pytest.raises(OutputExistsError):
        write_atomic_many([(tmp_path / "a.yaml", "1\n"), (tmp_path / "b.yaml", "2\n")])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.yaml"]


@settings(max_examples=25, deadline=None)
@given(st.lists(st.binary(max_size=3000), min_size=1, max_size=4), st.integers(0, 3))
def test_a_unit_is_written_whole_or_not_at_all(tmp_path_factory, blobs, fail_at):
    """Whichever step fails (a temp write or a rename), either every file holds its new bytes or
    every file holds its old ones (none existed: none exists), and no temp file stays."""
    root = tmp_path_factory.mktemp("unit")
    items = [(root / f"f{k}.bin", b) for k, b in enumerate(blobs)]
    steps = {"n": 0}
    real_write, real_replace = io_mod._write_all, os.replace

    def count():
        steps["n"] += 1
        if steps["n"] == fail_at + 1:
            raise OSError(errno.ENOSPC, "full")

    def write(fd, data):
        count()
        real_write(fd, data)

    def rename(src, dst):
        count()
        real_replace(src, dst)

    io_mod._write_all, io_mod.os.replace = write, rename
    try:
        try:
            write_atomic_many(items)
            ok = True
        except LoadError:
            ok = False
    finally:
        io_mod._write_all, io_mod.os.replace = real_write, real_replace
    # 2 * len(items) steps in all: the unit fails exactly when fail_at falls inside them
    assert ok == (fail_at >= 2 * len(items))
    on_disk = sorted(p.name for p in root.iterdir())
    assert on_disk == (sorted(p.name for p, _ in items) if ok else [])
    if ok:
        assert all(p.read_bytes() == b for p, b in items)


@pytest.fixture
def ctrl_c_raises():
    """SIGINT raising KeyboardInterrupt, Python's interactive default, whatever this process started with (a
    process started in the background by a non-interactive shell, ``cmd &``, inherits SIGINT ignored)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def test_sigint_is_held_until_the_block_ends(ctrl_c_raises):
    reached_end = False
    with pytest.raises(KeyboardInterrupt):
        with sigint_deferred():
            os.kill(os.getpid(), signal.SIGINT)
            for _ in range(1000):  # plenty of bytecode boundaries where Python would have raised it
                pass
            reached_end = True
    assert reached_end
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # the block put the handler back
