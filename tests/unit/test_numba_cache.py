"""A read-only install run by a user without a writable home still caches its kernels
(crosswind_cli.numba_cache; part 15)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import crosswind_cli
from crosswind_cli import numba_cache
from tests.conftest import CONFIGS


def test_nothing_changes_when_numba_has_a_place(monkeypatch):
    env = {}
    assert numba_cache.choose_cache_dir(env) is None and env == {}  # this checkout is writable
    env = {"NUMBA_CACHE_DIR": "/somewhere"}
    monkeypatch.setattr(numba_cache, "writable", lambda folder: False)
    assert numba_cache.choose_cache_dir(env) is None and env == {"NUMBA_CACHE_DIR": "/somewhere"}


def test_a_temporary_folder_when_neither_place_is_writable(monkeypatch, tmp_path):
    monkeypatch.setattr(numba_cache.tempfile, "gettempdir", lambda: str(tmp_path))
    monkeypatch.setattr(numba_cache, "writable", lambda folder: str(folder).startswith(str(tmp_path)))
    env = {}
    folder = numba_cache.choose_cache_dir(env)
    assert folder is not None and folder.parent == tmp_path and env["NUMBA_CACHE_DIR"] == str(folder)


def _unshare_works() -> bool:
    return shutil.which("unshare") is not None and subprocess.run(
        ["unshare", "-m", "true"], capture_output=True).returncode == 0


@pytest.mark.skipif(not _unshare_works(), reason="needs a mount namespace (unshare -m) to make folders read-only")
def test_a_read_only_install_with_a_read_only_home_runs(tmp_path):
    """A real process: the package copied to a folder mounted read-only, HOME read-only too."""
    install, home, out = tmp_path / "install", tmp_path / "home", tmp_path / "out"
    shutil.copytree(Path(crosswind_cli.__file__).parent, install / "crosswind_cli",
                    ignore=shutil.ignore_patterns("__pycache__"))
    home.mkdir()
    out.mkdir()
    script = ("import sys; config, road, install = sys.argv[1:]; sys.argv = ['cw', 'road', config, '-o', road]\n"
              "import crosswind_cli; assert crosswind_cli.__file__.startswith(install), crosswind_cli.__file__\n"
              "from crosswind_cli.cli.app import main; main()\n")
    inner = (f"mount --bind {install} {install} && mount -o remount,ro,bind {install} && "
             f"mount --bind {home} {home} && mount -o remount,ro,bind {home} && "
             f"HOME={home} XDG_CACHE_HOME= PYTHONPATH={install} PYTHONDONTWRITEBYTECODE=1 TMPDIR={out} "
             f"{sys.executable} -c \"$0\" {CONFIGS / 'ground.yaml'} {out / 'road.h5'} {install}")
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}  # the suite's own cache folder
    proc = subprocess.run(["unshare", "-m", "sh", "-c", inner, script], capture_output=True, text=True, timeout=600,
                          cwd=tmp_path, env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (out / "road.h5").exists()
    assert list(out.glob("cw-numba-cache-*/*_*")), "numba did not take the temporary folder for its cache"
