"""Where Numba caches cw's compiled kernels (``@njit(cache=True)``).

Numba writes its cache beside the source (``__pycache__`` in the installed package) or, when
that folder is not writable, in the user's cache folder (``$XDG_CACHE_HOME/numba`` or
``~/.cache/numba``); with neither writable, as on a read-only install (a container image, a
site-wide module on a cluster) run by a user without a writable home, it refuses to compile
any cached function and every kernel command dies. :func:`choose_cache_dir` runs when
``crosswind_cli`` is imported: when ``NUMBA_CACHE_DIR`` is not set and neither of Numba's own
places is writable, it points Numba at ``cw-numba-cache-<user id>`` in the system's temporary
folder (kernels then compile once per machine and temporary folder, not once per run). Set
``NUMBA_CACHE_DIR`` to choose the place yourself (e.g. a project folder on a cluster).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


def writable(folder: Path) -> bool:
    """Whether a file can be created in ``folder`` (created if missing), as Numba tests it."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError:
        return False
    return True


def user_cache_dir() -> Path:
    """Numba's user-wide cache folder (its ``_UserWideCacheLocator``)."""
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches" / "numba"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "numba"


def choose_cache_dir(environ=os.environ) -> Path | None:
    """Give Numba a writable cache folder when it would have none.

    Parameters
    ----------
    environ : mapping
        The environment read and, when a folder is chosen, updated (``NUMBA_CACHE_DIR``).

    Returns
    -------
    Path or None
        The folder chosen, or None when ``NUMBA_CACHE_DIR`` is set or one of Numba's own places
        is writable (nothing changed).
    """
    if environ.get("NUMBA_CACHE_DIR"):
        return None
    if writable(PACKAGE_DIR / "__pycache__"):
        return None
    try:
        if writable(user_cache_dir()):
            return None
    except RuntimeError:  # no home folder to expand
        pass
    folder = Path(tempfile.gettempdir()) / f"cw-numba-cache-{os.getuid() if hasattr(os, 'getuid') else 'user'}"
    if not writable(folder):
        return None  # nowhere to write: Numba's own message names NUMBA_CACHE_DIR
    environ["NUMBA_CACHE_DIR"] = str(folder)
    numba_config = sys.modules.get("numba.core.config")
    if numba_config is not None:  # numba imported first: its config has already read the environment
        numba_config.CACHE_DIR = str(folder)
    return folder
