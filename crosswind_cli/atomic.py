"""Atomic file writing: a temporary file beside the target, renamed into place on success.

A crash, a kill or an exception leaves the old file (or none), never a partial one; a file
system that refuses the write (full, read-only) raises :class:`OutputError` naming the
path. A killed writer can leave its temporary file (``.NAME.*.tmp``) beside the target:
:func:`stale_temporaries` finds them (``cw sweep --resume`` removes them).
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .errors import OutputError


def output_error(path: Path | str, exc: OSError) -> OutputError:
    """A one-line message for an output that could not be written."""
    reason = exc.strerror or str(exc)
    if exc.errno == errno.ENOSPC:
        reason = "no space left on the device (the disk is full)"
    elif exc.errno == errno.EROFS:
        reason = "the file system is read-only"
    elif exc.errno in (errno.EACCES, errno.EPERM):
        reason = "permission denied"
    return OutputError(f"{path}: cannot write the output: {reason}; nothing was written there")


def stale_temporaries(path: Path | str) -> list[Path]:
    """Temporary files a killed writer of ``path`` left beside it (``.NAME.*.tmp``)."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        return []
    return sorted(folder.glob(f".{path.name}.*.tmp"))


@contextlib.contextmanager
def atomic_target(path: Path | str) -> Iterator[Path]:
    """Yield a temporary path in the target's folder; rename it to ``path`` when the block
    completes, remove it when the block raises. An OSError of the file system (a full disk,
    a read-only folder) becomes an :class:`OutputError` naming the path."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    tmp = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
        os.close(fd)
        tmp = Path(tmp_name)
        yield tmp
        with open(tmp, "rb") as fh:
            os.fsync(fh.fileno())
        # mkstemp makes the file owner-only; give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
        tmp = None
        _sync_folder(folder)
    except OSError as exc:
        raise output_error(path, exc) from None
    finally:
        if tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(tmp)


def _sync_folder(folder: Path) -> None:
    """fsync a folder so that a rename into it survives a crash (POSIX)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def check_writable(path: Path | str) -> None:
    """Fail now, not after the computation, when the folder of ``path`` cannot take a file
    (missing and not creatable, read-only, no permission): :class:`OutputError`."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent  # the folder is made at the write: probe the one it would be made in
    try:
        fd, probe = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".probe", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise output_error(path, exc) from None


def write_bytes_atomic(path: Path | str, data: bytes) -> None:
    """Write ``data`` atomically to ``path``."""
    with atomic_target(path) as tmp, open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()


def write_text_atomic(path: Path | str, text: str) -> None:
    """Write ``text`` (UTF-8) atomically to ``path``."""
    with atomic_target(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
