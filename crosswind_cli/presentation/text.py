"""One-run summaries for the command line (``cw run``): the verdicts in the window, how the run
ended, and for a crossing or the bridge alone the bridge's midspan response."""

from __future__ import annotations

import math

import numpy as np

from ..config.models import CaseConfig
from ..constants import COMBINATION_CRITERIA, CRITERIA
from ..simulation import RunResult


def bridge_summary(result: RunResult) -> list[str]:
    """Lines on the bridge's response: the r.m.s. midspan response of the bridge alone, the
    peaks and the vehicle-bridge iterations of a crossing."""
    b = result.bridge
    if b is None:
        return []
    if result.traffic is not None:
        return [f"midspan under the traffic and the wind, {b.t[-1]:g} s: max|lateral| "
                f"{np.max(np.abs(b.midspan_lateral)):.4g} m, max|vertical| {np.max(np.abs(b.midspan_vertical)):.4g} m, "
                f"max|torsion| {np.max(np.abs(b.midspan_torsion)):.4g} rad; vehicles on the deck at most "
                f"{int(result.traffic.on_deck.max())}; vehicle-bridge iterations per step: mean "
                f"{result.iterations.mean():.2f}, max {int(result.iterations.max())}"]
    if result.vehicle is None:
        rms = b.rms()
        return [f"bridge alone, {b.t[-1]:g} s: r.m.s. midspan lateral {rms['midspan_lateral']:.4g} m, "
                f"vertical {rms['midspan_vertical']:.4g} m, torsion {rms['midspan_torsion']:.4g} rad"]
    lines = []
    on = result.history["t"][result.history["vehicle_on_deck"]]
    if on.size:
        lines.append(f"on the deck {on[0]:.3f}-{on[-1]:.3f} s; vehicle-bridge iterations per step: "
                     f"mean {result.iterations.mean():.2f}, max {int(result.iterations.max())}")
    lines.append(f"midspan: max|lateral| {np.max(np.abs(b.midspan_lateral)):.4g} m, "
                 f"max|vertical| {np.max(np.abs(b.midspan_vertical)):.4g} m, "
                 f"max|torsion| {np.max(np.abs(b.midspan_torsion)):.4g} rad")
    return lines


STATUS_TEXT = {
    "rolled_over": "the vehicle rolled over (past the tipping angle); the run ends there",
    "left_lane": "the vehicle left its lane",
}
"""What a run's end status means, for the statuses that still give verdicts."""

LOSS_CAUSE_TEXT = {
    "rollover": "rollover",
    "tyre_saturation_front": "tyre saturation (front axle at its grip)",
    "tyre_saturation_rear": "tyre saturation (rear axle at its grip)",
    "driver_loop": "the driver's loop (grip to spare on both axles)",
}
"""Why a vehicle was lost (``assessment.safety.LOSS_CAUSES``), in words."""


def run_summary(result: RunResult, case: CaseConfig) -> str:
    """The lines ``cw run`` prints after writing a run: the bridge's response, then the
    vehicle's metrics in the window, its status and the criteria that failed."""
    lines = bridge_summary(result)
    if result.traffic is not None:
        return "\n".join(lines + traffic_summary(result.traffic))
    if result.vehicle is None:
        return "\n".join(lines)
    m = result.metrics
    cause = (f"; cause: {LOSS_CAUSE_TEXT[m.loss_cause]} (largest axle friction use {m.loss_friction_use:.2f} of mu N "
             "over the 2 s before)") if m.loss_cause else ""
    if m.status == "lost_before_window":
        lines.append(f"status lost_before_window: the vehicle left its lane (or rolled over) at t = {m.time_lost:.3f} s, "
                     f"before the assessment window; no verdict (they would not measure the gust or the tower){cause}")
        return "\n".join(lines)
    lines.append(
        f"window {result.window[0]:g}-{result.window[1]:g} s: max|LTR_v| {m.max_abs_ltr_v:.3f}, "
        f"max|LTR_f| {m.max_abs_ltr_f:.3f}, max|LTR_r| {m.max_abs_ltr_r:.3f}, "
        f"course deviation {m.max_lateral:.3f} m ({case.assessment.deviation_reference.replace('_', ' ')}), "
        f"lane offset {m.max_lane_offset:.3f} m, max|yaw| {m.max_abs_yaw:.4f} rad")
    if not math.isnan(m.max_abs_ltr_combination):
        lines.append(
            f"articulated: max|LTR| tractor {m.max_abs_ltr_f:.3f}, trailer {m.max_abs_ltr_r:.3f}, all wheels "
            f"{m.max_abs_ltr_combination:.3f}; trailer course deviation {m.max_lateral_trailer:.3f} m; "
            f"articulation max {math.degrees(m.max_abs_articulation):.2f} deg, "
            f"{math.degrees(m.max_abs_articulation_rate):.2f} deg/s")
    if m.status != "ok":
        lines.append(f"status {m.status}: {STATUS_TEXT[m.status]} at t = {m.time_lost:.3f} s{cause}")
    verdicts = [c for c in CRITERIA + COMBINATION_CRITERIA if m.failed(c)]
    lines.append("accidents: " + (", ".join(verdicts) if verdicts else "none"))
    return "\n".join(lines)


def traffic_summary(run, max_rows: int = 20) -> list[str]:
    """Lines on a traffic run's vehicles: how many of each type and how their runs ended, the
    accidents per window and criterion, and the vehicles with an accident."""
    from collections import Counter

    from ..coupling.traffic import WINDOWS
    from ..results.traffic import traffic_table

    vs = run.vehicles
    types = Counter(v.plan.type for v in vs)
    ends = Counter(v.status for v in vs)
    lines = [f"{len(vs)} vehicles: " + ", ".join(f"{n} {t}" for t, n in sorted(types.items()))
             + "; runs: " + ", ".join(f"{n} {s}" for s, n in sorted(ends.items()))]
    if not vs:
        return lines
    tab = traffic_table(run, WINDOWS)
    acc = tab["accident"][0]
    for j, w in enumerate(WINDOWS):
        judged = int(np.sum(np.all(acc[:, j, :] >= 0, axis=1)))
        counts = ", ".join(f"{c} {int(np.sum(acc[:, j, k] == 1))}" for k, c in enumerate(CRITERIA))
        lines.append(f"window {w}: {judged} vehicles judged; accidents: {counts}")
    hit = [i for i in range(len(vs)) if np.any(acc[i] == 1)]
    for i in hit[:max_rows]:
        v = vs[i]
        which = sorted({f"{CRITERIA[k]} ({WINDOWS[j]})" for j, k in zip(*np.nonzero(acc[i] == 1), strict=True)})
        lines.append(f"  vehicle {i + 1} {v.plan.type} lane {v.plan.lane} {v.plan.speed * 3.6:.4g} km/h from "
                     f"{v.plan.entry_time:.3f} s: " + ", ".join(which))
    if len(hit) > max_rows:
        lines.append(f"  ... {len(hit) - max_rows} more with an accident (cw show)")
    return lines


__all__ = ["LOSS_CAUSE_TEXT", "STATUS_TEXT", "bridge_summary", "run_summary", "traffic_summary"]
