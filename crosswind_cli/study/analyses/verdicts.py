"""Studies behind the verdicts of the critical tables (thesis 4.6.1, 4.7.2, 8.6.4, 9.2):
how many road realisations make the median accident speed stable, how large a time step
keeps the tables, and the steady lane offset of the thesis's driver (4.52) in a steady
crosswind against the trim driver's.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...case import Case
from ..report import Finding, StudyResult, fmt, markdown_table
from .registry import analysis


def _critical(base: Case, overrides: dict[str, Any], jobs):
    return base.with_values(overrides, "study", keep_sweep=True).sweep(jobs=jobs)


def _speeds(c: dict[str, Any], crit: str) -> np.ndarray:
    return np.asarray(c[f"accident_vehicle_speed_{crit}"], dtype=float)


def _max_shift(a: np.ndarray, b: np.ndarray) -> tuple[float, int]:
    """Largest |a - b| where both found a speed [km/h], and the count of rows where one found
    none and the other a speed."""
    both = np.isfinite(a) & np.isfinite(b)
    shift = float(np.max(np.abs(a[both] - b[both]))) if both.any() else 0.0
    return shift, int(np.sum(np.isfinite(a) != np.isfinite(b)))


@analysis("critical_realisations")
def critical_realisations(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    """Median accident speeds of the config's critical sweep for two seeds (each with the
    config's realisations), against a single realisation for the same two seeds."""
    case = base.config
    seeds = [int(s) for s in thesis["seeds"]]
    n_real = case.sweep.realisations
    crits = list(case.sweep.criteria)
    runs = {}
    for n in (1, n_real):
        for s in seeds:
            runs[(n, s)] = _critical(base, {"seed": s, "sweep.realisations": n}, jobs).critical
    res = StudyResult()
    outer = runs[(n_real, seeds[0])]["outer_values"]
    rows = []
    summary: dict[str, Any] = {}
    for crit in crits:
        for n in (1, n_real):
            a, b = (_speeds(runs[(n, s)], crit) for s in seeds)
            shift, flips = _max_shift(a, b)
            summary[f"{crit}_n{n}"] = {"seed_a": a.tolist(), "seed_b": b.tolist(), "max_shift_kmh": shift,
                                       "found_vs_none": flips}
            rows.append([crit, n] + [f"{fmt(x)} / {fmt(y)}" for x, y in zip(a, b, strict=True)] + [shift, flips])
    headers = ["criterion", "realisations"] + [f"{fmt(o)} m/s [km/h]" for o in outer] + [
        "largest shift [km/h]", "found / none flips"]
    res.tables.append((f"Accident vehicle speed for seeds {seeds[0]} / {seeds[1]}: one realisation against the "
                       f"median of {n_real}", markdown_table(headers, rows)))
    limits = {str(k): float(v) for k, v in thesis["stable_within_kmh"].items()}
    for limit in sorted(set(limits.values())):
        group = [c for c in crits if limits.get(c) == limit]
        worst_n = max(summary[f"{c}_n{n_real}"]["max_shift_kmh"] for c in group)
        worst_1 = max(summary[f"{c}_n1"]["max_shift_kmh"] for c in group)
        flips_n = sum(summary[f"{c}_n{n_real}"]["found_vs_none"] for c in group)
        res.findings.append(Finding(
            f"with {n_real} realisations the medians of {', '.join(c.replace('_', ' ') for c in group)} move by at "
            f"most {fmt(limit)} km/h between the two seeds",
            worst_n <= limit and flips_n == 0,
            f"largest shift {fmt(worst_n)} km/h, {flips_n} cells found by one seed and none by the other; with one "
            f"realisation: {fmt(worst_1)} km/h"))
    worst_n = max(summary[f"{c}_n{n_real}"]["max_shift_kmh"] for c in crits)
    worst_1 = max(summary[f"{c}_n1"]["max_shift_kmh"] for c in crits)
    summary["worst_shift_median_kmh"] = worst_n
    summary["worst_shift_single_kmh"] = worst_1
    res.summary = summary
    return res


@analysis("time_step_convergence")
def time_step_convergence(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    """The critical table at the reference time step and at the coarser ones (one
    realisation each), and single runs' metrics against the reference."""
    case = base.config
    steps = [float(x) for x in thesis["time_steps"]]
    ref = steps[0]
    crits = list(case.sweep.criteria)
    tables = {dt: _critical(base, {"simulation.time_step": dt, "sweep.realisations": 1}, jobs).critical
              for dt in steps}
    res = StudyResult()
    rows = []
    summary: dict[str, Any] = {}
    for dt in steps[1:]:
        for crit in crits:
            shift, flips = _max_shift(_speeds(tables[ref], crit), _speeds(tables[dt], crit))
            rows.append([dt, crit, shift, flips])
            summary[f"{crit}_dt{dt:g}"] = {"max_shift_kmh": shift, "found_vs_none": flips}
    res.tables.append((f"Accident speeds against those at {ref:g} s",
                       markdown_table(["time step [s]", "criterion", "largest shift [km/h]", "found / none flips"],
                                      rows)))
    # single runs at the sweep's outer values, 80 km/h: metrics against the reference step
    metric_rows = []
    worst = {}
    for o in case.sweep.outer.values:
        runs = {}
        for dt in steps:
            runs[dt] = base.with_values({case.sweep.outer.path: o, "vehicle.speed": "80 km/h",
                                         "simulation.time_step": dt}, "study").simulate().metrics
        for dt in steps[1:]:
            d_ltr = abs(runs[dt].max_abs_ltr_v - runs[ref].max_abs_ltr_v)
            d_lat = abs(runs[dt].max_lateral - runs[ref].max_lateral)
            worst[dt] = max(worst.get(dt, 0.0), d_ltr)
            metric_rows.append([o, dt, runs[ref].max_abs_ltr_v, runs[dt].max_abs_ltr_v, d_ltr, runs[ref].max_lateral,
                                runs[dt].max_lateral, d_lat])
    res.tables.append(("Single runs at 80 km/h", markdown_table(
        ["outer value", "time step [s]", f"max|LTR_v| at {ref:g} s", "max|LTR_v|", "difference",
         f"deviation at {ref:g} s [m]", "deviation [m]", "difference [m]"], metric_rows)))
    chosen = float(thesis["chosen"])
    tol = float(thesis["table_within_kmh"])
    worst_table = max(summary[f"{c}_dt{chosen:g}"]["max_shift_kmh"] for c in crits)
    res.findings.append(Finding(
        f"at {chosen:g} s the table stays within {fmt(tol)} km/h of the {ref:g} s table and max|LTR_v| within 0.005",
        worst_table <= tol and worst.get(chosen, 0.0) <= 0.005,
        f"largest shift {fmt(worst_table)} km/h; largest max|LTR_v| difference {fmt(worst.get(chosen, 0.0))}"))
    summary["worst_table_shift_kmh"] = worst_table
    summary["worst_ltr_difference"] = worst.get(chosen, 0.0)
    res.summary = summary
    return res


def _steady_offset(base: Case, speed_kmh: float, wind: float, gain: float) -> dict[str, float | str]:
    r = base.with_values({"vehicle.speed": f"{speed_kmh:g} km/h", "wind.mean_speed": wind,
                          "driver.trim_gain": gain}, "study").simulate()
    t = r.history["t"]
    lat = r.history["lateral_displacement"]
    tail = lat[t >= t[-1] - 5.0]
    return {"status": r.status, "steady": float(np.mean(tail)) if r.status == "ok" else math.nan,
            "swing": float(np.ptp(tail)) if r.status == "ok" else math.nan,
            "max": float(np.max(np.abs(lat))), "lost_at": r.metrics.time_lost}


@analysis("driver_lane_offset")
def driver_lane_offset(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    """The lane offset the thesis's driver (4.52) holds in a steady crosswind, against the
    trim driver's, at the study's vehicle and wind speeds; the wind at which each loses the
    lorry (leaves its lane)."""
    speeds = [float(v) for v in thesis["vehicle_speeds_kmh"]]
    winds = [float(w) for w in thesis["mean_winds"]]
    gains = [0.0, float(thesis["trim_gain"])]
    res = StudyResult()
    summary: dict[str, Any] = {}
    rows = []
    lost_rows = []
    for v in speeds:
        for gain in gains:
            name = "thesis (4.52)" if gain == 0 else f"trim {gain:g} rad/(m s)"
            cells = []
            lost_wind = math.nan
            for w in winds:
                out = _steady_offset(base, v, w, gain)
                summary[f"v{v:g}_g{gain:g}_u{w:g}"] = out
                if out["status"] != "ok" and math.isnan(lost_wind):
                    lost_wind = w
                if out["status"] == "ok":
                    osc = " (osc.)" if out["swing"] > 0.05 else ""
                    cells.append(f"{out['steady']:+.2f}{osc}")
                else:
                    cells.append("lost")
            rows.append([v, name] + cells)
            lost_rows.append([v, name, "none" if math.isnan(lost_wind) else lost_wind])
            summary[f"lost_wind_v{v:g}_g{gain:g}"] = lost_wind
    res.tables.append(("Steady lane offset [m] in the last 5 s (negative: downwind; 'osc.': swinging more than "
                       "0.05 m; 'lost': left its lane)",
                       markdown_table(["vehicle speed [km/h]", "driver"] + [f"{w:g} m/s" for w in winds], rows)))
    res.tables.append(("Lowest mean wind at which the lorry leaves its lane",
                       markdown_table(["vehicle speed [km/h]", "driver", "mean wind [m/s]"], lost_rows)))
    g = gains[1]
    at15 = [summary[f"v{v:g}_g0_u15"]["steady"] for v in speeds if f"v{v:g}_g0_u15" in summary]
    trim15 = [summary[f"v{v:g}_g{g:g}_u15"]["steady"] for v in speeds if f"v{v:g}_g{g:g}_u15" in summary]
    res.findings += [
        Finding("the thesis's driver holds the lorry off its lane by a steady offset that grows with the wind",
                all(abs(x) > 0.2 for x in at15 if not math.isnan(x)),
                "offsets at 15 m/s: " + ", ".join(f"{x:+.2f} m" for x in at15)),
        Finding("the trim driver brings the steady offset back to the lane (below 0.05 m at 15 m/s)",
                all(abs(x) < 0.05 for x in trim15 if not math.isnan(x)) and not any(math.isnan(x) for x in trim15),
                "offsets at 15 m/s: " + ", ".join(f"{x:+.2f} m" for x in trim15)),
    ]
    res.summary = summary
    return res
