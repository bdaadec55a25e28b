"""Files a run keeps in its output directory besides the output itself: the writer's lock
(DIR/<name>.lock) and small files replaced atomically (the run summary).

The lock is an exclusive ``flock`` on a file of its own, taken before any other file of the
directory is opened, so a second run into the same directory is refused before it can
truncate or rename anything of the first.  The kernel releases it when its holder dies (also
on SIGKILL), so a stale lock file never blocks a later run.
"""
from __future__ import annotations

import errno
import fcntl
import os
import socket
from pathlib import Path

from ..errors import ScourSphError

# O_NOFOLLOW: a symbolic link planted at one of these names is refused, never followed
_CREATE_FLAGS = os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC


class OutputBusy(ScourSphError):
    """Another run holds the writer's lock of the output directory."""


class OutputLock:
    """The exclusive writer's lock of an output directory, on the lock file ``path``.

    The holder writes "pid host" into the file so that a refused run can name it.  Release
    removes the file; acquire checks that the file it locked is still the one at ``path``
    (another holder may have removed it between the open and the lock) and retries if not."""

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        self.fd: int | None = None

    def acquire(self) -> None:
        while True:
            fd = self._open()
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = _read_holder(fd)
                os.close(fd)
                raise OutputBusy(f"the output directory {self.path.parent} is in use by another run "
                                 f"({holder}, lock file {self.path}); wait for it to finish or stop it, "
                                 f"or give this run another --out") from None
            if self._is_current(fd):
                break
            os.close(fd)
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()} {socket.gethostname()}\n".encode())
        self.fd = fd

    def release(self) -> None:
        if self.fd is None:
            return
        try:
            os.unlink(self.path)  # while still locked: no other run can hold this file now
        except FileNotFoundError:
            pass
        os.close(self.fd)
        self.fd = None

    def __del__(self):
        if self.fd is not None:
            os.close(self.fd)

    def _open(self) -> int:
        try:
            return os.open(self.path, os.O_RDWR | _CREATE_FLAGS, 0o644)
        except OSError as e:
            why = "it is a symbolic link" if e.errno == errno.ELOOP else e.strerror
            raise ScourSphError(f"cannot open the lock file {self.path}: {why}") from None

    def _is_current(self, fd: int) -> bool:
        try:
            return os.stat(self.path, follow_symlinks=False).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            return False


def _read_holder(fd: int) -> str:
    """'pid N on HOST' from a lock file, or 'pid unknown' while its holder has not written it."""
    try:
        words = os.pread(fd, 256, 0).decode(errors="replace").split()
    except OSError:
        words = []
    if len(words) >= 2 and words[0].isdigit():
        return f"pid {words[0]} on {words[1]}"
    return "pid unknown"


def write_atomically(path: str | os.PathLike, text: str) -> Path:
    """Replace ``path`` by ``text``: written to path.tmp (created anew with O_EXCL |
    O_NOFOLLOW, so a link planted there is never followed), then renamed over ``path``."""
    p = Path(path)
    tmp = p.with_name(p.name + ".tmp")
    try:
        os.unlink(tmp)  # a stale file or a link itself, never a link's target
    except FileNotFoundError:
        pass
    fd = os.open(tmp, os.O_WRONLY | os.O_EXCL | _CREATE_FLAGS, 0o644)
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, p)
    return p
