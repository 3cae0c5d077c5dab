"""No lost work (part 8), on real processes: a full disk at the final write, a kill -9 during
the final write, a kill -9 of a sweep on the processes backend. Each ends with no lost point,
no orphan process, nothing partial at the output path, and a ``--resume`` whose file equals
the uninterrupted run's."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.cli.test_hpc import same_data
from tests.conftest import CONFIGS

CW = [sys.executable, "-m", "crosswind_cli.cli"]
SMALL = ["--set", "sweep.outer.values=[25, 30]", "--set", "sweep.realisations=2", "--set",
         "sweep.vehicle_speed={start: 40 km/h, stop: 100 km/h, step: 20 km/h}", "--no-progress", "-j", "1"]
GROUND = str(CONFIGS / "ground.yaml")


def cw(*args, check=True, timeout=600, env=None):
    proc = subprocess.run([*CW, *map(str, args)], capture_output=True, text=True, timeout=timeout,
                          env=dict(os.environ, **(env or {})))
    if check:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run of the small sweep."""
    folder = tmp_path_factory.mktemp("ref")
    ref = folder / "ref.h5"
    cw("sweep", GROUND, "-o", ref, *SMALL)
    return ref


def _patched(code: str, argv: list[str]) -> list[str]:
    """A cw process whose final write is replaced by ``code`` (which defines ``write``)."""
    script = (
        "import sys, errno, os, time\n"
        "import crosswind_cli.results.hdf5 as h5\n"
        "from crosswind_cli import atomic as tf\n"
        f"{code}\n"
        "h5.write_bytes_atomic = write\n"
        "from crosswind_cli.cli.app import main\n"
        f"sys.argv = ['cw'] + {list(map(str, argv))!r}\n"
        "main()\n"
    )
    return [sys.executable, "-c", script]


def _run_patched(code: str, argv: list) -> subprocess.CompletedProcess:
    """Run a :func:`_patched` cw process to its end."""
    return subprocess.run(_patched(code, argv), capture_output=True, text=True, timeout=600)


@contextlib.contextmanager
def small_disk(folder: Path, size: str = "1m"):
    """A tmpfs of ``size`` at ``folder`` (root only); None where it cannot be mounted."""
    folder.mkdir(parents=True, exist_ok=True)
    ok = os.geteuid() == 0 and subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)],
                                              capture_output=True).returncode == 0
    try:
        yield folder if ok else None
    finally:
        if ok:
            subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def _journal_bytes(tmp: Path) -> int:
    """Size of the small sweep's complete journal: a run whose final write never returns."""
    out = tmp / "measure" / "g.h5"
    out.parent.mkdir()
    marker = tmp / "measure" / "ready"
    code = f"def write(path, data):\n    open({str(marker)!r}, 'w').close()\n    time.sleep(600)\n"
    proc = subprocess.Popen(_patched(code, ["sweep", GROUND, "-o", out, *SMALL]))
    try:
        _wait_for(lambda: marker.exists(), 300)
        return (out.parent / "g.h5.journal").stat().st_size
    finally:
        proc.kill()
        proc.wait()


def _wait_for(cond, timeout: float) -> None:
    t0 = time.monotonic()
    while not cond():
        if time.monotonic() - t0 > timeout:
            raise TimeoutError("the condition did not come true in time")
        time.sleep(0.05)


def _resume_equals(out: Path, reference: Path) -> None:
    res = cw("sweep", GROUND, "-o", out, "--resume", *SMALL)
    assert "resumed" in res.stdout
    assert same_data(reference, out) == []
    assert not out.with_name(out.name + ".journal").exists()
    assert not list(out.parent.glob(f".{out.name}.*.tmp"))


def test_disk_full_at_the_final_write_keeps_the_journal(tmp_path, reference):
    journal_size = _journal_bytes(tmp_path)
    output_size = reference.stat().st_size
    with small_disk(tmp_path / "disk") as disk:
        out = (disk or tmp_path / "disk") / "g.h5"
        if disk is not None:
            # leave room for the journal, not for the results file too
            stat = os.statvfs(disk)
            free = stat.f_bavail * stat.f_frsize
            room = journal_size + output_size // 2
            assert free > room, "the small disk is too small for this test"
            (disk / "filler").write_bytes(b"\0" * (free - room))
            res = cw("sweep", GROUND, "-o", out, *SMALL, check=False)
        else:  # no tmpfs here: the same failure injected at the write
            code = ("def write(path, data):\n"
                    "    with tf.atomic_target(path) as tmp:\n"
                    "        open(tmp, 'wb').write(data[: len(data) // 2])\n"
                    "        raise OSError(errno.ENOSPC, 'No space left on device')\n")
            res = _run_patched(code, ["sweep", GROUND, "-o", out, *SMALL])
        text = res.stdout + res.stderr
        assert res.returncode == 4, text
        assert "disk is full" in text and "--resume" in text and "Traceback" not in text
        assert not out.exists() and not list(out.parent.glob(".g.h5.*.tmp"))
        journal = out.with_name("g.h5.journal")
        assert journal.exists() and journal.stat().st_size == journal_size  # every point kept
        if disk is not None:
            (disk / "filler").unlink()  # room again: the resumed sweep completes
        _resume_equals(out, reference)


def test_the_journal_filling_the_disk_names_it_and_resume(tmp_path, reference):
    """The disk fills while the journal grows: the message names the journal and --resume,
    the points recorded are kept (a half-written last line is cut on resume), and the resumed
    sweep equals the uninterrupted one."""
    journal_size = _journal_bytes(tmp_path)
    with small_disk(tmp_path / "disk") as disk:
        out = (disk or tmp_path / "disk") / "g.h5"
        journal = out.with_name("g.h5.journal")
        if disk is not None:  # room for about half the journal
            stat = os.statvfs(disk)
            free = stat.f_bavail * stat.f_frsize
            (disk / "filler").write_bytes(b"\0" * (free - journal_size // 2))
            res = cw("sweep", GROUND, "-o", out, *SMALL, check=False)
        else:  # no tmpfs here: the same failure injected after half the journal
            code = ("from crosswind_cli.sweep import execution as ex\n"
                    f"limit = {journal_size // 2}\n"
                    "flush = ex.Journal._sync\n"
                    "def full(self, force=False):\n"
                    "    if self._fh.tell() > limit:\n"
                    "        raise OSError(errno.ENOSPC, 'No space left on device')\n"
                    "    flush(self, force)\n"
                    "ex.Journal._sync = full\n"
                    "def write(path, data):\n"
                    "    raise AssertionError('the sweep went on past its full journal')\n")
            res = _run_patched(code, ["sweep", GROUND, "-o", out, *SMALL])
        text = res.stdout + res.stderr
        assert res.returncode == 4, text
        assert "Traceback" not in text and f"{journal}: cannot append to the sweep's journal" in text, text
        assert "the disk is full" in text and "--resume" in text and "finished points are kept" in text, text
        assert not out.exists() and 0 < journal.stat().st_size <= journal_size
        if disk is not None:
            (disk / "filler").unlink()
        _resume_equals(out, reference)


def test_merge_and_plot_on_a_full_disk(tmp_path, reference):
    parts = [tmp_path / f"p{i}.h5" for i in (1, 2)]
    for i, part in enumerate(parts, start=1):
        cw("sweep", GROUND, "-o", part, "--shard", f"{i}/2", *SMALL)
    with small_disk(tmp_path / "disk", size="64k") as disk:
        if disk is None:
            pytest.skip("no tmpfs can be mounted here (not root): the injected-ENOSPC test covers the write")
        stat = os.statvfs(disk)
        (disk / "filler").write_bytes(b"\0" * (stat.f_bavail * stat.f_frsize - 8192))
        res = cw("merge", *parts, "-o", disk / "m.h5", check=False)
        assert res.returncode == 4 and "disk is full" in res.stderr and "Traceback" not in res.stderr + res.stdout
        assert not (disk / "m.h5").exists() and not list(disk.glob(".m.h5.*.tmp"))
        res = cw("plot", reference, "-o", disk / "figs", check=False)
        assert res.returncode == 4 and "disk is full" in res.stderr and "Traceback" not in res.stderr + res.stdout
        assert not (disk / "figs").exists()  # no empty folder left


def test_read_only_output_folder(tmp_path, reference):
    with small_disk(tmp_path / "ro", size="64k") as disk:
        if disk is None:
            pytest.skip("no tmpfs can be mounted here (not root)")
        subprocess.run(["mount", "-o", "remount,ro", str(disk)], check=True)
        for args in (["run", GROUND, "-o", disk / "r.h5"], ["schema", "-o", disk / "s.json"],
                     ["road", GROUND, "-o", disk / "road.h5"], ["plot", reference, "-o", disk / "figs"],
                     ["sweep", GROUND, "-o", disk / "g.h5", *SMALL]):
            res = cw(*args, check=False)
            text = res.stdout + res.stderr
            assert res.returncode == 4, text
            assert "read-only" in res.stderr and "Traceback" not in text
            assert res.stderr.count("read-only") == 1 and "joblib" not in text.lower()
        assert sorted(p.name for p in disk.iterdir()) == []


def _kill_during_the_final_write(tmp_path: Path, argv: list) -> subprocess.Popen:
    """Run cw with ``argv``, kill -9 it when half its output's bytes are in the temporary file."""
    marker = tmp_path / "half-written"
    code = ("def write(path, data):\n"
            "    with tf.atomic_target(path) as tmp:\n"
            "        fh = open(tmp, 'wb'); fh.write(data[: len(data) // 2]); fh.flush()\n"
            f"        open({str(marker)!r}, 'w').close()\n"
            "        time.sleep(600)\n")
    proc = subprocess.Popen(_patched(code, argv))
    try:
        _wait_for(marker.exists, 300)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    return proc


def test_kill_during_the_final_write_then_resume(tmp_path, reference):
    out = tmp_path / "g.h5"
    _kill_during_the_final_write(tmp_path, ["sweep", GROUND, "-o", out, *SMALL])
    assert not out.exists()
    assert list(tmp_path.glob(".g.h5.*.tmp")), "the kill should leave the writer's temporary file"
    _resume_equals(out, reference)


def test_kill_during_a_runs_final_write_then_rerun(tmp_path):
    """kill -9 while `cw run` writes its file: the temporary it leaves names its process; a
    rerun removes it and says so, and leaves (naming it) one it cannot check (part 15)."""
    out = tmp_path / "r.h5"
    proc = _kill_during_the_final_write(tmp_path, ["run", GROUND, "-o", out])
    left = list(tmp_path.glob(".r.h5.*.tmp"))
    assert not out.exists() and len(left) == 1 and f".{proc.pid}." in left[0].name
    foreign = tmp_path / ".r.h5.otherhost.1.abcdefgh.tmp"
    foreign.write_bytes(b"another host's write")
    res = cw("run", GROUND, "-o", out)
    assert f"removed {left[0]}" in res.stderr and "interrupted" in res.stderr, res.stderr
    assert f"note: {foreign}" in res.stderr and "left alone" in res.stderr, res.stderr
    assert out.exists() and not left[0].exists() and foreign.exists()
    assert "Traceback" not in res.stderr


def _slow_sweep(argv: list[str]) -> list[str]:
    """A cw sweep process whose points each take 0.2 s more (so that it is still running)."""
    script = (
        "import sys, time\n"
        "import crosswind_cli.sweep.execution as ex\n"
        "point = ex.evaluate_point\n"
        "def slow(p):\n"
        "    time.sleep(0.2)\n"
        "    return point(p)\n"
        "ex.evaluate_point = slow\n"
        "from crosswind_cli.cli.app import main\n"
        f"sys.argv = ['cw'] + {list(map(str, ['sweep', *argv]))!r}\n"
        "main()\n"
    )
    return [sys.executable, "-c", script]


def test_one_writer_per_output(tmp_path, reference):
    """A second sweep on a running sweep's output, with or without --fresh, is refused naming
    the running process, and its journal is untouched; after a kill -9 of the first, its
    stale lock is replaced (said) and --resume completes the file as an uninterrupted run's;
    two sweeps started together: one writes, the other is refused (part 15)."""
    out = tmp_path / "g.h5"
    journal = tmp_path / "g.h5.journal"
    lock = tmp_path / "g.h5.lock"
    first = subprocess.Popen(_slow_sweep([GROUND, "-o", out, *SMALL]), stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    try:
        _wait_for(lambda: journal.exists() and journal.read_text().count("\n") >= 3, 300)
        for extra in ([], ["--fresh"], ["--resume"]):
            res = cw("sweep", GROUND, "-o", out, *SMALL, *extra, check=False)
            assert res.returncode == 2, res.stdout + res.stderr
            assert f"process {first.pid}" in res.stderr and "another cw is writing" in res.stderr, res.stderr
            assert "Traceback" not in res.stderr and journal.exists() and first.poll() is None
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    assert lock.exists() and journal.exists() and not out.exists()
    res = cw("sweep", GROUND, "-o", out, "--resume", *SMALL)
    assert f"removed the stale lock {lock}" in res.stderr and f"process {first.pid}" in res.stderr, res.stderr
    assert same_data(reference, out) == [] and not lock.exists() and not journal.exists()
    # started together
    both = tmp_path / "both.h5"
    runs = [subprocess.Popen(_slow_sweep([GROUND, "-o", both, *SMALL]), stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True) for _ in range(2)]
    codes = sorted(r.wait(timeout=600) for r in runs)
    errors = "".join(r.stderr.read() for r in runs)
    assert codes == [0, 2], errors
    assert "another cw is writing" in errors and same_data(reference, both) == []


def _damaged(source: Path, target: Path, edit) -> Path:
    data = bytearray(source.read_bytes())
    edit(data)
    target.write_bytes(bytes(data))
    return target


def test_damaged_files_are_refused_quickly(tmp_path, reference):
    """cw show, plot and merge on a damaged results file: one message naming it, exit 2, in
    seconds (3 KB zeroed near the start once made HDF5 loop for ever), never read as data
    (20 KB zeroed inside the datasets were shown as zeros); a file whose whole-file checksum
    is gone still has its datasets' own (Fletcher32) (part 15)."""
    import random

    n = reference.stat().st_size

    def zero(at, size):
        return lambda d: d.__setitem__(slice(at, at + size), bytes(min(size, len(d) - at)))

    def flips(d):
        rng = random.Random(7)
        for i in rng.sample(range(600, len(d)), 16):
            d[i] ^= 1 << rng.randrange(8)

    def unsealed_and_zeroed(d):
        zero(0, 64)(d)  # the checksum's mark gone: the datasets' own checksums remain
        zero(n // 2, 20_000)(d)

    cases = {"near_start": zero(1500, 3000), "inside": zero(n // 2, 20_000), "flips": flips,
             "unsealed": unsealed_and_zeroed}
    for name, edit in cases.items():
        bad = _damaged(reference, tmp_path / f"{name}.h5", edit)
        for args in (["show", bad], ["plot", bad, "-o", tmp_path / f"figs_{name}"],
                     ["merge", bad, "-o", tmp_path / f"m_{name}.h5"]):
            t0 = time.monotonic()
            res = cw(*args, check=False, timeout=60)
            assert res.returncode == 2, (name, args, res.stdout + res.stderr)
            assert str(bad) in res.stderr and "damaged" in res.stderr, (name, res.stderr)
            assert "Traceback" not in res.stderr and time.monotonic() - t0 < 30
        assert not (tmp_path / f"figs_{name}").exists() and not (tmp_path / f"m_{name}.h5").exists()
    assert cw("show", reference).returncode == 0


def test_kill_of_the_processes_backend_leaves_no_worker(tmp_path, reference):
    out = tmp_path / "g.h5"
    journal = tmp_path / "g.h5.journal"
    args = ["sweep", GROUND, "-o", out, *SMALL[:-2], "-j", "2", "--backend", "processes"]
    proc = subprocess.Popen([*CW, *map(str, args)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        _wait_for(lambda: journal.exists() and journal.read_text().count("\n") >= 4, 300)
        children = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True).stdout.split()
        assert children, "the processes backend should have started workers"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()

    def alive():
        return [c for c in children if Path(f"/proc/{c}").exists() and "zombie" not in _state(c)]

    _wait_for(lambda: not alive(), 30)
    assert not out.exists()
    res = cw("sweep", GROUND, "-o", out, "--resume", *SMALL)
    assert "resumed" in res.stdout
    assert same_data(reference, out) == []


def _state(pid: str) -> str:
    try:
        text = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return "zombie"
    return "zombie" if "\nState:\tZ" in text else "running"
