"""Progress and summary of ``cw sweep`` (and of ``cw run`` of a traffic config:
:class:`RunProgress`, time steps in place of points) on stderr.

On a terminal, a live bar (rich): points done / total, rate [points/s], elapsed time and ETA.
When stderr is not a terminal (a batch job's log, a redirect), plain lines instead, each
flushed at once::

    2025-06-01T12:00:00+02:00 cw sweep: 120/270 points (44%), 2.31 points/s, elapsed 0:00:52, ETA 0:01:05

one when the sweep starts, then every ``CW_PROGRESS_INTERVAL`` seconds (30 by default;
written even while no point finishes, so that a log shows the sweep alive), and one at the
end. A critical sweep's total is the total known so far: it grows as bisection rounds are
planned (shown ``270+`` until the sweep ends, when done == total). The rate counts only the
points computed by this run, not those resumed from the journal, and the ETA is the known
remaining points at that rate.

Finally one summary line: the points, how many ran and how many were resumed from the
journal, how many failed numerically (status ``failed_numerics``) and the wall time.
"""

from __future__ import annotations

import math
import os
import sys
import threading
import time
from collections.abc import Callable, Mapping
from datetime import datetime
from typing import Any, TextIO

from ..errors import ConfigError

INTERVAL_ENV = "CW_PROGRESS_INTERVAL"
DEFAULT_INTERVAL = 30.0  # s between plain lines
FAILED_STATUS = "failed_numerics"
MODES = ("bar", "lines", "off")


def format_duration(seconds: float | None) -> str:
    """``h:mm:ss`` (``D d h:mm:ss`` from a day on), rounded to the second; ``?`` when unknown."""
    if seconds is None or not math.isfinite(seconds) or seconds < 0:
        return "?"
    s = int(round(seconds))
    days, s = divmod(s, 86400)
    hours, s = divmod(s, 3600)
    minutes, s = divmod(s, 60)
    text = f"{hours}:{minutes:02d}:{s:02d}"
    return f"{days} d {text}" if days else text


def format_rate(rate: float | None, unit: str = "points") -> str:
    """Points (or ``unit``) per second with three significant digits (``? points/s`` when unknown)."""
    if rate is None or not math.isfinite(rate) or rate < 0:
        return f"? {unit}/s"
    if rate >= 100:
        text = f"{rate:.0f}"
    elif rate >= 10:
        text = f"{rate:.1f}"
    elif rate >= 1:
        text = f"{rate:.2f}"
    else:
        text = f"{rate:.3g}"
    return f"{text} {unit}/s"


def rate_and_eta(computed: int, elapsed: float, remaining: int) -> tuple[float | None, float | None]:
    """Rate [points/s] of the points computed in ``elapsed`` seconds, and the time [s] the
    ``remaining`` points take at it; None for what is not known yet (no point computed)."""
    if remaining <= 0:
        eta: float | None = 0.0
    else:
        eta = None
    if computed <= 0 or elapsed <= 0:
        return None, eta
    rate = computed / elapsed
    return rate, (remaining / rate if remaining > 0 else 0.0)


def progress_interval(env: Mapping[str, str] | None = None) -> float:
    """Seconds between plain progress lines: ``CW_PROGRESS_INTERVAL``, or 30."""
    env = os.environ if env is None else env
    text = env.get(INTERVAL_ENV, "").strip()
    if not text:
        return DEFAULT_INTERVAL
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or value <= 0:
        raise ConfigError(f"{INTERVAL_ENV}: must be a number of seconds > 0, got {text!r}")
    return value


def choose_mode(progress: bool, quiet: bool, stream: TextIO | None = None) -> str:
    """``off`` for ``--quiet`` or ``--no-progress``; else ``bar`` on a terminal, ``lines`` not."""
    if quiet or not progress:
        return "off"
    stream = sys.stderr if stream is None else stream
    try:
        tty = stream.isatty()
    except (AttributeError, ValueError):
        tty = False
    return "bar" if tty else "lines"


def failed_points(outcome: Any) -> int:
    """Points of a sweep outcome (and of its comparisons) whose status is ``failed_numerics``."""
    outcomes = [outcome] + [c for _, c in outcome.extra.get("comparisons", [])]
    return sum(1 for o in outcomes for m in o.metrics if m.get("status") == FAILED_STATUS)


class SweepProgress:
    """The ``progress`` and ``on_total`` (`set_total`) callbacks of a sweep, shown on a stream.

    Parameters
    ----------
    mode : {"bar", "lines", "off"}
        A rich bar (a terminal), plain timestamped lines (a log), or nothing.
    summary : bool
        Write the summary line at `close`.
    stream : file, optional
        Where to write (stderr).
    journal : Journal, optional
        The sweep's journal: its ``reused`` count tells resumed points from computed ones.
    growing : bool
        The total grows while the sweep runs (a critical sweep): shown ``N+`` until the end.
    interval : float, optional
        Seconds between plain lines (`progress_interval`).
    clock, now : callable, optional
        Monotonic seconds, and the wall-clock datetime of the lines (for tests).
    heartbeat : bool
        In ``lines`` mode, a background thread writes the due lines even while no point
        finishes.
    """

    def __init__(self, mode: str, summary: bool = True, stream: TextIO | None = None, journal: Any = None,
                 growing: bool = False, interval: float | None = None,
                 clock: Callable[[], float] = time.monotonic, now: Callable[[], datetime] | None = None,
                 heartbeat: bool = True, label: str = "cw sweep"):
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        self.mode = mode
        self.summary_enabled = summary
        self.stream = sys.stderr if stream is None else stream
        self.journal = journal
        self.growing = growing
        self.interval = progress_interval() if interval is None else float(interval)
        self.clock = clock
        self.now = now or (lambda: datetime.now().astimezone())
        self.label = label
        self.done = 0
        self.total = 0
        self.t0 = clock()
        self.finished = False
        self._started = False  # the first line / the bar's start
        self._last_line = self.t0
        self._lock = threading.RLock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._bar = None
        self._task = None
        self._reused0 = self._reused_now()  # resumed before this object (none, in practice)
        if mode == "bar":
            self._start_bar()
        elif mode == "lines" and heartbeat:
            self._thread = threading.Thread(target=self._beat, name="cw-progress", daemon=True)
            self._thread.start()

    # ---- state ---------------------------------------------------------------------------
    def _reused_now(self) -> int:
        return int(getattr(self.journal, "reused", 0) or 0) if self.journal is not None else 0

    @property
    def resumed(self) -> int:
        """Points taken from the journal so far."""
        return min(self.done, self._reused_now() - self._reused0)

    @property
    def computed(self) -> int:
        """Points computed by this run so far."""
        return self.done - self.resumed

    def elapsed(self) -> float:
        return max(0.0, self.clock() - self.t0)

    def stats(self) -> dict[str, Any]:
        """done, total (never below done), resumed, rate [points/s], eta [s], elapsed [s].

        Lock-free (it reads a few numbers), so that the bar's refresh thread never waits."""
        done, total = self.done, max(self.total, self.done)
        computed = done - min(done, self._reused_now() - self._reused0)
        elapsed = self.elapsed()
        rate, eta = rate_and_eta(computed, elapsed, total - done)
        if not total and not self.finished:
            eta = None  # no total yet
        return {"done": done, "total": total, "resumed": done - computed, "rate": rate, "eta": eta,
                "elapsed": elapsed}

    def status_text(self, with_eta: bool = True, compact: bool = False) -> str:
        """``120/270 points (44%), 2.31 points/s, elapsed 0:00:52, ETA 0:01:05`` (a line's
        text); ``compact``, the bar's, ``120/270 44% 2.31 points/s elapsed 0:00:52 ETA 0:01:05``."""
        s = self.stats()
        plus = "+" if self.growing and not self.finished else ""
        if compact:
            parts = [f"{s['done']}/{s['total']}{plus}", f"{100 * s['done'] // s['total']}%" if s["total"] else "",
                     f"({s['resumed']} resumed)" if s["resumed"] else "", format_rate(s["rate"]),
                     f"elapsed {format_duration(s['elapsed'])}",
                     f"ETA {format_duration(s['eta'])}{plus}" if with_eta else ""]
            return " ".join(p for p in parts if p)
        pct = f" ({100 * s['done'] // s['total']}%)" if s["total"] else ""
        parts = [f"{s['done']}/{s['total']}{plus} points{pct}"]
        if s["resumed"]:
            parts.append(f"{s['resumed']} resumed")
        parts.append(format_rate(s["rate"]))
        parts.append(f"elapsed {format_duration(s['elapsed'])}")
        if with_eta:
            parts.append(f"ETA {format_duration(s['eta'])}{plus}")
        return ", ".join(parts)

    # ---- the sweep's callbacks -------------------------------------------------------------
    def set_total(self, n: int) -> None:
        """``on_total``: the total known so far (a critical sweep calls it again, larger)."""
        with self._lock:
            self.total = max(int(n), self.done)
            self._update_bar()
            if self.mode == "lines" and not self._started:
                self._start_lines()

    def __call__(self, n: int = 1) -> None:
        """``progress``: ``n`` points finished (computed or taken from the journal)."""
        with self._lock:
            self.done += int(n)
            self._update_bar()
            if self.mode == "lines":
                if not self._started:
                    self._start_lines()
                elif self.clock() - self._last_line >= self.interval:
                    self._line(self.status_text())

    def close(self, outcome: Any = None) -> None:
        """End the display and write the summary. ``outcome`` is the finished sweep's (its
        failed points are counted); None when the sweep stopped before the end (an
        interruption, an error), when the summary tells how far it came, if anywhere."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
        with self._lock:
            if outcome is not None:
                self.finished = True
                self.total = self.done  # every planned point ran: the bar ends at done == total
            self._update_bar()
        self._stop_bar()  # outside the lock: it waits for the refresh thread
        with self._lock:
            if self.mode == "lines" and (self._started or self.done):
                self._line(self.status_text(with_eta=not self.finished))
            if self.summary_enabled and (outcome is not None or self.done):
                text = self.summary_text(self._failed(outcome))
                if self.mode == "lines":
                    self._line(text)
                else:
                    self._write(f"{self.label}: {text}\n")

    def _failed(self, outcome: Any) -> int | None:
        """Failed points of a finished sweep's outcome (None before the end)."""
        return None if outcome is None else failed_points(outcome)

    def summary_text(self, failed: int | None) -> str:
        """``done: 47 points (40 run, 7 resumed from the journal), 1 failed (failed_numerics),
        wall time 0:00:02 (20.0 points/s)``; ``stopped after ...`` before the end."""
        s = self.stats()
        ran, resumed = s["done"] - s["resumed"], s["resumed"]
        if self.finished:
            head = f"done: {s['done']} points"
        else:
            plus = "+" if self.growing else ""
            head = f"stopped after {s['done']} of {s['total']}{plus} points"
        text = f"{head} ({ran} run, {resumed} resumed from the journal)"
        if failed is not None:
            text += f", {failed} failed ({FAILED_STATUS})"
        text += f", wall time {format_duration(s['elapsed'])}"
        if ran:
            text += f" ({format_rate(s['rate'])})"
        return text

    # ---- plain lines ---------------------------------------------------------------------
    def _write(self, text: str) -> None:
        try:
            self.stream.write(text)
            self.stream.flush()
        except (OSError, ValueError):  # a closed or full log must not stop the sweep
            pass

    def _line(self, text: str) -> None:
        stamp = self.now().isoformat(timespec="seconds")
        self._write(f"{stamp} {self.label}: {text}\n")
        self._last_line = self.clock()

    def _start_lines(self) -> None:
        self._started = True
        note = " (a critical sweep: the total grows as bisection rounds are planned)" if self.growing else ""
        self._line(f"started, {self.status_text(with_eta=False)}{note}")

    def _beat(self) -> None:
        while True:
            with self._lock:
                wait = self.interval - (self.clock() - self._last_line)
            if self._stop.wait(max(0.05, wait)):
                return
            with self._lock:
                if self._started and not self._stop.is_set() and self.clock() - self._last_line >= self.interval:
                    self._line(self.status_text())

    # ---- the rich bar --------------------------------------------------------------------
    def _start_bar(self) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, Progress, ProgressColumn
        from rich.table import Column
        from rich.text import Text

        owner = self

        class _Stats(ProgressColumn):
            def render(self, task) -> Text:
                return Text(owner.status_text(with_eta=not owner.finished, compact=True))

        console = Console(file=self.stream)
        # the bar takes the width the text leaves (at most 40 columns)
        self._bar = Progress(BarColumn(bar_width=None, table_column=Column(ratio=1, max_width=40)),
                             _Stats(table_column=Column(no_wrap=True)), console=console, expand=True,
                             refresh_per_second=4, transient=False)
        self._task = self._bar.add_task(self.label, total=None)
        self._bar.start()

    def _update_bar(self) -> None:
        if self._bar is not None:
            total = max(self.total, self.done)
            self._bar.update(self._task, completed=self.done, total=total or None)

    def _stop_bar(self) -> None:
        if self._bar is not None:
            self._bar.refresh()
            self._bar.stop()
            self._bar = None


class RunProgress(SweepProgress):
    """Progress of one long run on stderr (``cw run`` of a traffic config, part 15): time steps
    done / total, the simulated time, the rate [steps/s], elapsed time and ETA, in the modes,
    at the interval and with the summary line of a sweep's::

        2025-06-01T12:00:00+02:00 cw run: 15000/120000 steps (12%), 15/120 s simulated, 512 steps/s, elapsed 0:00:29, ETA 0:03:25

    :meth:`steps` is the run's ``progress(steps done, steps)`` callback (absolute counts). The
    display starts with its first call (the run calls it once its config is checked), so that a
    config refused at the start shows only the error.

    Parameters
    ----------
    mode : {"bar", "lines", "off"}
        As :class:`SweepProgress`.
    time_step : float
        The run's time step [s] (the simulated time shown).
    summary, stream, interval, clock, now, heartbeat, label
        As :class:`SweepProgress`.
    """

    def __init__(self, mode: str, time_step: float, summary: bool = True, stream: TextIO | None = None,
                 interval: float | None = None, clock: Callable[[], float] = time.monotonic,
                 now: Callable[[], datetime] | None = None, heartbeat: bool = True, label: str = "cw run"):
        # the bar starts with the first steps (not for a config refused before the run)
        super().__init__("off" if mode == "bar" else mode, summary=summary, stream=stream, interval=interval,
                         clock=clock, now=now, heartbeat=heartbeat, label=label)
        self.mode = mode
        self.time_step = float(time_step)
        self._bar_shown = False
        self._first: tuple[float, int] | None = None  # (clock, steps) at the first chunk's end

    def steps(self, n_done: int, n_total: int) -> None:
        """``progress(n_done, n_total)``: the run has done ``n_done`` of its ``n_total`` steps."""
        with self._lock:
            if self.mode == "bar" and not self._bar_shown:
                self._bar_shown = True
                self._start_bar()
            if int(n_total) != self.total or not self._started:
                self.set_total(n_total)
            if n_done > 0 and self._first is None:
                self._first = (self.clock(), int(n_done))
            self(max(0, int(n_done) - self.done))

    def stats(self) -> dict[str, Any]:
        """As :meth:`SweepProgress.stats`; once two chunks are done, the rate (and so the ETA) is
        the stepping's, from the end of the first chunk (the run's set-up, the bridge's modes
        and the wind field, precedes it)."""
        s = super().stats()
        first = self._first
        if first is not None and s["done"] > first[1]:
            spent = self.clock() - first[0]
            if spent > 0:
                s["rate"] = (s["done"] - first[1]) / spent
                s["eta"] = (s["total"] - s["done"]) / s["rate"]
        return s

    def _failed(self, outcome: Any) -> int | None:
        return None

    def status_text(self, with_eta: bool = True, compact: bool = False) -> str:
        """``15000/120000 steps (12%), 15/120 s simulated, 512 steps/s, elapsed 0:00:29, ETA 0:03:25``
        (``compact``: the bar's, without the commas)."""
        s = self.stats()
        pct = f"{100 * s['done'] // s['total']}%" if s["total"] else ""
        simulated = f"{s['done'] * self.time_step:.4g}/{s['total'] * self.time_step:.4g} s simulated"
        rate = format_rate(s["rate"], "steps")
        elapsed = f"elapsed {format_duration(s['elapsed'])}"
        eta = f"ETA {format_duration(s['eta'])}" if with_eta else ""
        if compact:
            return " ".join(p for p in (f"{s['done']}/{s['total']}", pct, simulated, rate, elapsed, eta) if p)
        head = f"{s['done']}/{s['total']} steps" + (f" ({pct})" if pct else "")
        return ", ".join(p for p in (head, simulated, rate, elapsed, eta) if p)

    def summary_text(self, failed: int | None) -> str:
        """``done: 120000 steps (120 s simulated), wall time 0:03:54 (512 steps/s)``;
        ``stopped after ...`` before the end."""
        s = self.stats()
        if self.finished:
            head = f"done: {s['done']} steps"
        else:
            head = f"stopped after {s['done']} of {s['total']} steps"
        text = f"{head} ({s['done'] * self.time_step:.4g} s simulated), wall time {format_duration(s['elapsed'])}"
        if s["done"]:
            text += f" ({format_rate(s['rate'], 'steps')})"
        return text
