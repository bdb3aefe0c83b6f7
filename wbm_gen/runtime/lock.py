"""The output folder's lock: one run at a time writes into a folder (``OUT/.wbm-gen.lock``, a flock)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from ..model.errors import LoadError, WbmError
from ..model.io import os_reason
from .signals import sigint_deferred

#: Held (flock) by the one run writing into a folder; removed when it ends.
LOCK = ".wbm-gen.lock"


class OutputLock:
    """The output folder, held by one run: ``OUT/.wbm-gen.lock`` (flock, with this pid in it).

    The kernel drops a flock when its process dies, so a lock file left by a killed run is taken
    over at once. Folders this run created are removed again if it ends without writing anything.
    Use it as a context manager (``with OutputLock(out) as lock: ...``); set ``lock.wrote`` once anything
    is written, so the folders are kept.

    Args:
        out: The output folder (created, with its missing parents, on entry).

    Attributes:
        wrote: Whether the run wrote into the folder (the holder sets it).

    Raises:
        LoadError: on entry, the folder or the lock file cannot be created.
        WbmError: on entry, another run holds the folder.
    """

    def __init__(self, out: str | Path):
        out = Path(out)
        self.out = out
        self.path = out / LOCK
        self.fd: int | None = None
        self.created: list[Path] = []
        self.wrote = False

    def __enter__(self) -> "OutputLock":
        try:
            with sigint_deferred():  # quick (the flock does not wait); a Ctrl-C here must not strand the lock
                self._acquire()
        except BaseException:  # incl. the Ctrl-C held above, raised as the block ends: no __exit__ follows
            self.__exit__()
            raise
        return self

    def _acquire(self) -> None:
        import fcntl

        missing = [a for a in [self.out, *self.out.parents] if not a.exists()]
        try:
            self.out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            reason, hint = os_reason(exc)
            raise LoadError(f"cannot create the output folder: {reason}", file=str(self.out), hint=hint) from None
        self.created = missing
        while True:
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o666)
            except OSError as exc:
                reason, hint = os_reason(exc)
                raise LoadError(f"cannot create the lock file: {reason}", file=str(self.path), hint=hint) from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = os.read(fd, 32).decode("ascii", "replace").strip()
                os.close(fd)
                raise WbmError(f"another wbm-gen run{f' (pid {holder})' if holder.isdigit() else ''} is writing "
                               f"into {self.out}; nothing written", file=str(self.path),
                               hint="wait for it to end, or write to another -o") from None
            try:  # the holder before us may have removed the file between our open and our flock
                if os.stat(self.path).st_ino == os.fstat(fd).st_ino:
                    break
            except FileNotFoundError:
                pass
            os.close(fd)
        self.fd = fd
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())

    def __exit__(self, *exc: Any) -> None:
        with sigint_deferred():
            if self.fd is not None:  # ours to remove only while we hold it
                try:
                    os.unlink(self.path)  # before unlocking: a run that opened it meanwhile retries afresh
                except OSError:
                    pass
                os.close(self.fd)
                self.fd = None
            if not self.wrote:
                self._remove_created()

    def _remove_created(self) -> None:
        """Remove the folders this run created, if nothing but empty folders is in them (a write that
        failed before any task was complete leaves its ``benchmark_tasks/tierN`` behind)."""
        if not self.created:
            return
        for root, _, _ in sorted(os.walk(self.out), key=lambda w: -len(Path(w[0]).parts)):
            try:
                os.rmdir(root)
            except OSError:
                pass
        for d in self.created[1:]:  # the output folder's own missing parents, deepest first
            try:
                d.rmdir()
            except OSError:
                break


__all__ = ["LOCK", "OutputLock"]
