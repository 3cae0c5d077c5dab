"""Atomic file writing: a temporary file beside the target, renamed into place on success.

A crash, a kill or an exception leaves the old file (or none), never a partial one; a file
system that refuses the write (full, read-only) raises :class:`OutputError` naming the
path. A killed writer can leave its temporary file beside the target; the name says whose it
is (``.NAME.HOST.PID.RANDOM.tmp``, RANDOM from mkstemp), so :func:`stale_temporaries` finds those whose writer is no
longer running (on this host; a temporary of another host or of an unknown writer is only
reported, :func:`foreign_temporaries`) and :func:`remove_stale_temporaries` removes them
(every command that writes an output does, before it starts, and says so).
"""

from __future__ import annotations

import contextlib
import errno
import os
import socket
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .errors import OutputError


def refusal(exc: OSError) -> str:
    """Why the file system refused a write, in words (a full disk, a read-only file system)."""
    if exc.errno == errno.ENOSPC:
        return "no space left on the device (the disk is full)"
    if exc.errno == errno.EROFS:
        return "the file system is read-only"
    if exc.errno in (errno.EACCES, errno.EPERM):
        return "permission denied"
    return exc.strerror or str(exc)


def output_error(path: Path | str, exc: OSError) -> OutputError:
    """A one-line message for an output that could not be written."""
    return OutputError(f"{path}: cannot write the output: {refusal(exc)}; nothing was written there")


def _host() -> str:
    """This host's name as a temporary file's name carries it (no dots)."""
    return (socket.gethostname() or "host").replace(".", "_")


def _owner(path: Path, tmp: Path) -> tuple[str, int] | None:
    """The host and process id a temporary of ``path`` names (None for an unknown form)."""
    middle = tmp.name[len(path.name) + 2 : -len(".tmp")].split(".")
    if len(middle) != 3 or not middle[1].isdigit():
        return None
    return middle[0], int(middle[1])


def _running(pid: int) -> bool:
    """Whether a process of this id runs on this host."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # another user's
    except OSError:
        return False
    return True


def _temporaries(path: Path | str) -> tuple[Path, list[Path]]:
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        return path, []
    return path, sorted(folder.glob(f".{path.name}.*.tmp"))


def stale_temporaries(path: Path | str) -> list[Path]:
    """Temporary files a writer of ``path`` that no longer runs left beside it (killed during
    its final write): named by this host and a process id that is not running."""
    path, found = _temporaries(path)
    host = _host()
    return [t for t in found if (o := _owner(path, t)) is not None and o[0] == host and not _running(o[1])]


def foreign_temporaries(path: Path | str) -> list[Path]:
    """Temporary files beside ``path`` whose writer cannot be checked from here: another
    host's, or of an unknown form (left alone: they may be a live writer's)."""
    path, found = _temporaries(path)
    host = _host()
    return [t for t in found if (o := _owner(path, t)) is None or o[0] != host]


def remove_stale_temporaries(path: Path | str) -> list[Path]:
    """Remove the :func:`stale_temporaries` of ``path``; return those removed."""
    removed = []
    for tmp in stale_temporaries(path):
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
            removed.append(tmp)
    return removed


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
        fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.{_host()}.{os.getpid()}.", suffix=".tmp", dir=folder)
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


# --- one writer per output ------------------------------------------------------------------

LOCK_SUFFIX = ".lock"
"""``OUTPUT.lock``: the file that says which process writes ``OUTPUT`` (JSON: pid, host,
started, command)."""


def lock_path(path: Path | str) -> Path:
    """The lock file of an output."""
    path = Path(path)
    return path.with_name(path.name + LOCK_SUFFIX)


def _read_lock(lock: Path) -> dict | None:
    """A lock file's owner, or None where it cannot be read as one (gone, empty, garbled)."""
    import json

    try:
        owner = json.loads(lock.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(owner, dict) or not isinstance(owner.get("pid"), int) or not isinstance(owner.get("host"), str):
        return None
    return owner


@contextlib.contextmanager
def output_lock(path: Path | str, command: str = "", say=None) -> Iterator[Path]:
    """Hold ``OUTPUT.lock`` while the block writes ``path``: one writer per output.

    The lock is created exclusively (``O_EXCL``) with the owner's pid, host, start time and
    command. A lock whose process no longer runs on this host (a killed writer) is stale: it is
    replaced, and ``say`` is told. Any other lock (a live process, another host's, one that
    cannot be read) refuses the output with a message naming its owner and the lock file.

    Parameters
    ----------
    path : Path or str
        The output.
    command : str
        What this process is (shown to a second writer).
    say : callable, optional
        Called with a line of text when a stale lock is replaced.

    Yields
    ------
    Path
        The lock file.

    Raises
    ------
    ConfigError
        When another writer holds the output.
    OutputError
        When the lock cannot be written (the folder refuses it).
    """
    import json
    import time
    from datetime import UTC, datetime

    from .errors import ConfigError

    path = Path(path)
    lock = lock_path(path)
    me = {"pid": os.getpid(), "host": _host(), "command": command,
          "started": datetime.now(UTC).isoformat(timespec="seconds")}
    for attempt in range(5):
        try:
            lock.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            held = _read_lock(lock)
            if held is None and attempt < 4:
                time.sleep(0.2)  # (another writer between creating it and writing its owner)
                continue
            if held is not None and held["host"] == _host() and not _running(held["pid"]):
                if _read_lock(lock) == held:
                    with contextlib.suppress(FileNotFoundError):
                        lock.unlink()
                if say is not None:
                    say(f"removed the stale lock {lock}: its process {held['pid']} ({held.get('command', '')}, "
                        f"since {held.get('started', '?')}) no longer runs")
                continue
            if held is None:
                raise ConfigError(f"{path}: its lock {lock} cannot be read as a cw lock; another process may be "
                                  "writing this output: remove the lock only if none is") from None
            raise ConfigError(f"{path}: another cw is writing this output: process {held['pid']} on "
                              f"{held['host']} ({held.get('command', '')}), since {held.get('started', '?')}; wait "
                              f"for it or give another output path (remove {lock} only if that process is gone)"
                              ) from None
        except OSError as exc:
            raise output_error(path, exc) from None
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(json.dumps(me) + "\n")
        except OSError as exc:  # (a full disk: no empty lock left behind to block the next run)
            with contextlib.suppress(OSError):
                lock.unlink()
            raise output_error(path, exc) from None
        break
    else:
        raise ConfigError(f"{path}: could not take its lock {lock} (other writers keep replacing it)")
    try:
        yield lock
    finally:
        owner = _read_lock(lock)
        if owner is not None and owner["pid"] == me["pid"] and owner["host"] == me["host"]:
            with contextlib.suppress(OSError):
                lock.unlink()
