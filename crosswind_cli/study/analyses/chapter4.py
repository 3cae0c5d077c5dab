"""The analyses behind the thesis reproduction studies of chapter 4.

Each analysis takes the study's base case (a :class:`~crosswind_cli.case.Case`), runs what
it needs and returns a :class:`StudyResult` of comparisons with the thesis and checked
findings. The reported values come from the study file's ``thesis:`` block.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from ...case import Case
from ...config.units import kmh
from ...simulation import RunResult
from ..report import Comparison, Finding, StudyResult, fmt, markdown_table
from .common import peak as _peak
from .common import spearman as _spearman
from .registry import analysis


def off_road_intervals(t: np.ndarray, fz: np.ndarray, t_from: float = -math.inf) -> list[tuple[float, float]]:
    """Intervals [lift-off, touch-down) with the normal force at zero, from ``t_from`` on."""
    off = (fz <= 0.0) & (t >= t_from)
    out = []
    i = 0
    n = len(t)
    while i < n:
        if off[i]:
            j = i
            while j < n and off[j]:
                j += 1
            out.append((float(t[i]), float(t[j]) if j < n else math.nan))
            i = j
        else:
            i += 1
    return out


def _window(r: RunResult, start: float, end: float) -> np.ndarray:
    t = r.history["t"]
    return (t >= start - 1e-12) & (t <= end + 1e-12)


# ---------------------------------------------------------------------------------------
# 1. progressive instability (4.7.1)
# ---------------------------------------------------------------------------------------


@analysis("progressive_instability")
def progressive_instability(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    r = base.simulate()
    h = r.history
    t = h["t"]
    g0, g1 = r.window
    res = StudyResult()
    names = ["W1", "W2", "W3", "W4"]
    events = {}
    rows = []
    for i, name in enumerate(names):
        iv = off_road_intervals(t, h["wheel_Fz"][:, i], g0)
        events[name] = iv
        rows.append([name, len(iv)] + ([iv[0][0] - g0, iv[0][1] - g0] if iv else [None, None]))
    res.tables.append(
        ("Wheels off the road after the gust starts",
         markdown_table(["wheel", "times off", "first lift-off after gust start [s]", "back on the road after gust start [s]"], rows))
    )
    after = _window(r, g0, g0 + 1.0)
    gust = _window(r, g0, g1)
    roll_min = float(np.degrees(h["roll"][after]).min())
    yaw_end = float(np.degrees(np.interp(g1, t, h["yaw"])))
    lat_max = float(h["lateral_displacement"][gust].max())
    w1 = events["W1"][0] if events["W1"] else (math.nan, math.nan)
    w2 = events["W2"][0] if events["W2"] else (math.nan, math.nan)
    res.comparisons += [
        Comparison("W1 (front upwind) leaves the road, after gust start", "s", thesis.get("w1_lift_off"), w1[0] - g0),
        Comparison("W2 (rear upwind) leaves the road, after gust start", "s", thesis.get("w2_lift_off"), w2[0] - g0),
        Comparison("W1 back on the road, after gust start", "s", thesis.get("w1_touch_down"), w1[1] - g0,
                   "the thesis's text swaps W1 and W2 in one sentence"),
        Comparison("W2 back on the road, after gust start", "s", thesis.get("w2_touch_down"), w2[1] - g0),
        Comparison("maximum roll angle (most negative)", "deg", thesis.get("max_roll_deg"), roll_min),
        Comparison("yaw angle at the end of the gust", "deg", thesis.get("yaw_end_deg"), yaw_end),
        Comparison("maximum lateral displacement within the gust", "m", thesis.get("lateral_min"), lat_max,
                   "thesis: exceeds this value"),
    ]
    both_back = bool(events["W1"] and events["W2"] and not math.isnan(w1[1]) and not math.isnan(w2[1]))
    fz_end = h["wheel_Fz"][-1]
    order = (w1[0] < w2[0]) if events["W1"] and events["W2"] else None
    res.findings += [
        Finding("both upwind wheels (W1, W2) leave the road during the gust", bool(events["W1"] and events["W2"]),
                f"W1 off {fmt(w1[0] - g0)} s, W2 off {fmt(w2[0] - g0)} s after the gust starts"),
        Finding("the front upwind wheel W1 leaves first", bool(order),
                f"first to lift: {'W1' if order else 'W2'}"),
        Finding("both come back to the road", both_back,
                f"W1 back {fmt(w1[1] - g0)} s, W2 back {fmt(w2[1] - g0)} s after gust start"),
        Finding("after the gust all four wheels are on the road again", bool((fz_end > 0).all()),
                f"normal forces at the end [N]: {', '.join(fmt(float(x)) for x in fz_end)}"),
        Finding("the lateral displacement exceeds 0.5 m within the gust (course deviation)", lat_max > 0.5,
                f"max {fmt(lat_max)} m"),
        Finding("the yaw angle is negative (the rear wheels deviate more than the front)", yaw_end < 0,
                f"yaw at gust end {fmt(yaw_end)} deg"),
    ]
    res.summary = {"w1": w1, "w2": w2, "roll_min_deg": roll_min, "yaw_end_deg": yaw_end, "lateral_max": lat_max,
                   "metrics": r.metrics.as_dict()}
    variants = thesis.get("sensitivity") or []
    if variants:
        rows = [["as configured", *_instability_row(r)]]
        for v in variants:
            rv = base.with_values(v["set"], f"study sensitivity {v['label']!r}").simulate()
            rows.append([v["label"], *_instability_row(rv)])
        res.tables.append((
            "Sensitivity: what moves the lift-off order and the yaw (investigation, not a calibration)",
            markdown_table(["variant", "first wheel off", "W1 off after gust start [s]", "W2 off after gust start [s]",
                            "max roll [deg]", "yaw at gust end [deg]", "max lateral in gust [m]"], rows),
        ))
    return res


def _instability_row(r: RunResult) -> list:
    h = r.history
    t = h["t"]
    g0, g1 = r.window
    firsts = []
    for i in range(4):
        iv = off_road_intervals(t, h["wheel_Fz"][:, i], g0)
        firsts.append(iv[0][0] - g0 if iv else math.inf)
    first = "none" if math.isinf(min(firsts)) else f"W{int(np.argmin(firsts)) + 1}"
    after = _window(r, g0, g0 + 1.0)
    gust = _window(r, g0, g1)
    return [first, firsts[0], firsts[1], float(np.degrees(h["roll"][after]).min()),
            float(np.degrees(np.interp(g1, t, h["yaw"]))), float(h["lateral_displacement"][gust].max())]


# ---------------------------------------------------------------------------------------
# 2. roughness in plane vs in line, and Class C vs B (4.7.1.1, 4.7.1.2)
# ---------------------------------------------------------------------------------------


def _ltr_one_span(r: RunResult, g0: float, g1: float) -> tuple[float, float]:
    t = r.history["t"]
    sel = _window(r, g0, g1 + 0.5)
    full = np.abs(r.history["ltr_v"][sel]) >= 1.0 - 1e-12
    if not full.any():
        return math.nan, 0.0
    ts = t[sel]
    return float(ts[full][0]), float(full.sum() * (ts[1] - ts[0]))


@analysis("roughness_effects")
def roughness_effects(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    where = "study"
    plane = dict(base.raw.get("road") or {}, kind="plane")
    line = {k: v for k, v in plane.items() if k not in ("line_spacing", "width", "coherence_decay")}
    line["kind"] = "line"
    line_b = base.with_values({"road": dict(line, roughness_class="B")}, where).simulate()
    plane_b = base.with_values({"road": dict(plane, roughness_class="B")}, where).simulate()
    plane_c = base.with_values({"road": dict(plane, roughness_class="C")}, where).simulate()
    g0, g1 = line_b.window
    runs = {"Class B in line": line_b, "Class B in plane": plane_b, "Class C in plane": plane_c}
    rows = []
    stats = {}
    for name, r in runs.items():
        h = r.history
        before = _window(r, 0.5, g0 - 1e-9)
        gust = _window(r, g0, g1)
        start, dur = _ltr_one_span(r, g0, g1)
        st = {
            "roll_rms_before": float(np.degrees(np.std(h["roll"][before]))),
            "pitch_rms_before": float(np.degrees(np.std(h["pitch"][before]))),
            "lat_rms_before": float(np.std(h["lateral_displacement"][before])),
            "z_rms_before": float(np.std(h["body_Z"][before])),
            "max_lat_gust": float(h["lateral_displacement"][gust].max()),
            "max_abs_ltr_f_before": float(np.abs(h["ltr_f"][before]).max()),
            "max_abs_ltr_r_before": float(np.abs(h["ltr_r"][before]).max()),
            "ltr_v_full_start": start - g0 if not math.isnan(start) else math.nan,
            "ltr_v_full_duration": dur,
            "wheels_off_before": [len(off_road_intervals(h["t"][before], h["wheel_Fz"][before, i])) for i in range(4)],
        }
        stats[name] = st
        rows.append([name, st["roll_rms_before"], st["pitch_rms_before"], st["lat_rms_before"] * 1000,
                     st["z_rms_before"] * 1000, st["max_lat_gust"], st["max_abs_ltr_f_before"],
                     st["ltr_v_full_start"], st["ltr_v_full_duration"], "/".join(str(x) for x in st["wheels_off_before"])])
    res = StudyResult()
    res.tables.append((
        "Responses with each road (before the gust: 0.5 s to gust start; in the gust: its 0.5 s)",
        markdown_table(["road", "roll r.m.s. before [deg]", "pitch r.m.s. before [deg]", "lateral r.m.s. before [mm]",
                        "body height r.m.s. before [mm]", "max lateral in gust [m]", "max abs LTR_f before gust",
                        "LTR_v = 1 from (after gust start) [s]", "LTR_v = 1 for [s]", "wheel lift-offs before gust W1/W2/W3/W4"], rows),
    ))
    lb, pb, pc = stats["Class B in line"], stats["Class B in plane"], stats["Class C in plane"]
    lat_change = abs(pb["max_lat_gust"] - lb["max_lat_gust"]) / lb["max_lat_gust"]
    res.findings += [
        Finding("roughness in plane changes the lateral displacement in the gust only slightly", lat_change < 0.1,
                f"max lateral {fmt(lb['max_lat_gust'])} m (line) vs {fmt(pb['max_lat_gust'])} m (plane), "
                f"{fmt(100 * lat_change, 2)} % apart"),
        Finding("roughness in plane moves the vehicle slightly sideways before the gust", pb["lat_rms_before"] > 10 * lb["lat_rms_before"],
                f"lateral r.m.s. before the gust {fmt(lb['lat_rms_before'] * 1000)} mm (line) vs {fmt(pb['lat_rms_before'] * 1000)} mm (plane)"),
        Finding("roughness in plane excites the rotating (roll) motion", pb["roll_rms_before"] > 2 * lb["roll_rms_before"],
                f"roll r.m.s. before the gust {fmt(lb['roll_rms_before'])} deg (line) vs {fmt(pb['roll_rms_before'])} deg (plane)"),
        Finding("roughness in plane does not change when LTR_v reaches 1 nor for how long",
                (not math.isnan(lb["ltr_v_full_start"])) and abs(pb["ltr_v_full_start"] - lb["ltr_v_full_start"]) <= 0.02
                and abs(pb["ltr_v_full_duration"] - lb["ltr_v_full_duration"]) <= 0.05,
                f"start {fmt(lb['ltr_v_full_start'])} s vs {fmt(pb['ltr_v_full_start'])} s after gust start, "
                f"duration {fmt(lb['ltr_v_full_duration'])} s vs {fmt(pb['ltr_v_full_duration'])} s"),
        Finding("Class C increases roll and pitch over Class B", pc["roll_rms_before"] > pb["roll_rms_before"] and pc["pitch_rms_before"] > pb["pitch_rms_before"],
                f"roll r.m.s. {fmt(pb['roll_rms_before'])} -> {fmt(pc['roll_rms_before'])} deg, pitch r.m.s. "
                f"{fmt(pb['pitch_rms_before'])} -> {fmt(pc['pitch_rms_before'])} deg"),
        Finding("on Class C a wheel leaves the road even without wind (an axle's LTR reaches 1)",
                max(pc["max_abs_ltr_f_before"], pc["max_abs_ltr_r_before"]) >= 1.0 - 1e-9,
                f"max abs LTR_f / LTR_r before the gust {fmt(pc['max_abs_ltr_f_before'])} / {fmt(pc['max_abs_ltr_r_before'])}; "
                f"lift-offs W1/W2/W3/W4 {'/'.join(str(x) for x in pc['wheels_off_before'])}"),
    ]
    res.summary = stats
    return res


# ---------------------------------------------------------------------------------------
# 3. accident vehicle speed against gust speed (4.7.2, Figure 4.30)
# ---------------------------------------------------------------------------------------


@analysis("accident_speed")
def accident_speed(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    from ...presentation.tables import critical_table

    outcome = base.sweep(jobs=jobs)
    c = outcome.critical
    gusts = c["outer_values"]
    res = StudyResult()
    headers = ["gust speed [m/s]"] + [f"{k} [km/h]" for k in c["criteria"]]
    rows = []
    n_real = int(c.get("realisations", 1))

    def band(k, i):
        if n_real == 1:
            return " (not monotone)" if int(c[f"non_monotone_{k}"][i]) else ""
        lo, hi = (float(c[f"accident_vehicle_speed_{k}_{q}"][i]) for q in ("low", "high"))
        return f" ({'none' if math.isnan(lo) else fmt(lo)}-{'none' if math.isnan(hi) else fmt(hi)})"

    for i, g in enumerate(gusts):
        rows.append([g] + [
            ("none in range" if math.isnan(float(c[f"accident_vehicle_speed_{k}"][i])) else
             ("<= " if c[f"status_{k}"][i] == "at_range_start" else "") + fmt(float(c[f"accident_vehicle_speed_{k}"][i])))
            + band(k, i)
            for k in c["criteria"]])
    caption = "Accident vehicle speed by criterion" + (
        f": the median of {n_real} road realisations and, in brackets, the 10-90 % band" if n_real > 1 else "")
    res.tables.append((caption, markdown_table(headers, rows)))
    lo_speed = kmh(float(outcome.points[0].case.vehicle.speed))

    def speed(k, i):
        v = float(c[f"accident_vehicle_speed_{k}"][i])
        return math.inf if math.isnan(v) else v

    over_first = all(speed("overturning", i) <= speed("course_deviation", i) for i in range(len(gusts)))
    axle_lower = all(speed("axle_overturning", i) <= speed("overturning", i) for i in range(len(gusts)))
    unload_lower = all(speed("wheel_unloading", i) <= speed("overturning", i) for i in range(len(gusts)))
    decreasing = all(speed("overturning", i + 1) <= speed("overturning", i) for i in range(len(gusts) - 1))
    pairs = ", ".join(f"{fmt(g)} m/s: {fmt(speed('overturning', i))} vs {fmt(speed('course_deviation', i))}" for i, g in enumerate(gusts))
    res.findings += [
        Finding("on the ground overturning (LTR_v) comes before course deviation at every gust speed", over_first,
                "overturning vs course deviation [km/h]: " + pairs),
        Finding("LTR_f / LTR_r give lower (conservative) accident speeds than LTR_v", axle_lower,
                ", ".join(f"{fmt(g)} m/s: {fmt(speed('axle_overturning', i))} vs {fmt(speed('overturning', i))}" for i, g in enumerate(gusts))),
        Finding("zero wheel load gives lower (conservative) accident speeds than LTR_v", unload_lower,
                ", ".join(f"{fmt(g)} m/s: {fmt(speed('wheel_unloading', i))} vs {fmt(speed('overturning', i))}" for i, g in enumerate(gusts))),
        Finding("the accident speed by overturning falls as the gust speed rises", decreasing,
                "overturning [km/h]: " + ", ".join(fmt(speed("overturning", i)) for i in range(len(gusts)))),
    ]
    res.summary = {"critical": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in c.items()},
                   "lowest_speed_kmh": lo_speed, "points": len(outcome.points), "table": critical_table(c)}
    return res


# ---------------------------------------------------------------------------------------
# 4. natural frequencies by linearisation (4.7.3.1)
# ---------------------------------------------------------------------------------------


@analysis("natural_frequencies")
def natural_frequencies(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    case = base.config
    from ...vehicle.linearise import natural_modes

    modes = natural_modes(case)
    res = StudyResult()
    rows = [[i + 1, m.frequency_hz, m.undamped_hz, m.damping_ratio, m.dominant,
             ", ".join(f"{k} {v:.2f}" for k, v in sorted(m.participation.items(), key=lambda kv: -kv[1]) if v >= 0.05)]
            for i, m in enumerate(modes)]
    res.tables.append(("Oscillatory modes of the linearised lorry",
                       markdown_table(["mode", "damped [Hz]", "undamped [Hz]", "damping ratio", "dominant", "participation"], rows)))

    def first(kind):
        for m in modes:
            if m.dominant == kind:
                return m
        return None

    vert = first("vertical")
    roll = first("roll")
    res.comparisons += [
        Comparison("lowest vertical (bounce) frequency, damped", "Hz", thesis.get("vertical_hz"), vert.frequency_hz if vert else math.nan),
        Comparison("lowest vertical frequency, undamped", "Hz", thesis.get("vertical_hz"), vert.undamped_hz if vert else math.nan),
        Comparison("lowest roll (rotating) frequency, damped", "Hz", thesis.get("roll_hz"), roll.frequency_hz if roll else math.nan),
        Comparison("lowest roll frequency, undamped", "Hz", thesis.get("roll_hz"), roll.undamped_hz if roll else math.nan),
    ]
    res.summary = {"modes": [(m.frequency_hz, m.undamped_hz, m.damping_ratio, m.dominant) for m in modes]}
    return res


# ---------------------------------------------------------------------------------------
# 5. driver calibration by lane change (4.7.1.3)
# ---------------------------------------------------------------------------------------


def lane_change_passes(lane_change: Case, target: float, settle_band: float, settle_time: float,
                       max_wheel_deg: float):
    """Simulate a lane change; pass when Y converges to the target and |steer wheel| <= limit."""
    case = lane_change.config
    r = lane_change.simulate()
    h = r.history
    t = h["t"]
    y = h["body_Y"]
    tail = t >= t[-1] - settle_time
    converged = bool(np.isfinite(y).all() and np.max(np.abs(y[tail] - target)) < settle_band)
    wheel = float(np.degrees(np.abs(h["steer"]).max()) * case.driver.steering_ratio)
    overshoot = float(y.max() - target)
    return converged and wheel <= max_wheel_deg, converged, wheel, overshoot


@analysis("driver_calibration")
def driver_calibration(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    case = base.config
    spec = thesis.get("calibration", {})
    values = spec.get("values", [0.2, 0.4, 0.6, 0.8, 1.0])
    target = float(spec.get("lane_width", 3.75))
    band = float(spec.get("settle_band", 0.05))
    settle = float(spec.get("settle_time", 10.0))
    limit = float(spec.get("max_steering_wheel_deg", 90.0))
    reported = [tuple(p) for p in thesis.get("passing_pairs", [])]
    ratios = spec.get("steering_ratios", [1.0, case.driver.steering_ratio])
    res = StudyResult()
    summary = {}
    for ratio in ratios:
        passing = []
        rows = []
        for l1, l2 in itertools.product(values, values):
            c = base.with_values({"driver.lambda1": l1, "driver.lambda2": l2, "driver.steering_ratio": ratio,
                                  "driver.target_lateral_position": target}, "study")
            ok, conv, wheel, over = lane_change_passes(c, target, band, settle, limit)
            if ok:
                passing.append((l1, l2))
            rows.append([l1, l2, conv, wheel, over, ok])
        summary[ratio] = passing
        res.tables.append((
            f"Lane change of {fmt(target)} m with steering ratio {fmt(ratio)}",
            markdown_table(["lambda1 [rad/m]", "lambda2 [rad s/m]", "converges", "max steering-wheel angle [deg]",
                            "overshoot [m]", "passes"], rows),
        ))
        res.findings.append(Finding(
            f"with steering ratio {fmt(ratio)} the passing pairs are the thesis's {reported}",
            sorted(passing) == sorted(reported),
            f"passing: {passing}",
        ))
    res.summary = {"passing": {str(k): v for k, v in summary.items()}}
    return res


# ---------------------------------------------------------------------------------------
# 6. ride comfort against vehicle speed (4.7.3.3, Figure 4.40)
# ---------------------------------------------------------------------------------------

CATEGORY_ORDER = ["not uncomfortable", "a little uncomfortable", "fairly uncomfortable", "uncomfortable",
                  "very uncomfortable", "extremely uncomfortable"]


def category_span(category: str) -> tuple[int, int]:
    """Indices (in CATEGORY_ORDER) of the one or two names of a comfort category."""
    names = [c.strip() for c in category.split(" to ")]
    idx = [CATEGORY_ORDER.index(n) for n in names]
    return min(idx), max(idx)


@analysis("comfort_speed")
def comfort_speed(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    outcome = base.sweep(jobs=jobs)
    all_speeds = np.array([kmh(pt.case.vehicle.speed) for pt in outcome.points])
    status = [m.get("status", "ok") for m in outcome.metrics]
    lat = np.array([m["max_lane_offset"] for m in outcome.metrics])
    accidents = [", ".join(c for c in ("overturning", "course_deviation", "rotation") if m[c]) or "none"
                 for m in outcome.metrics]
    res = StudyResult()
    res.tables.append(("ISO 2631-1 frequency-weighted r.m.s. at the driver's seat, and the run's safety (comfort is "
                       "not evaluated for a run that did not keep its lane)", markdown_table(
        ["vehicle speed [km/h]", "a_wy [m/s^2]", "a_wz [m/s^2]", "a_v [m/s^2]", "category",
         "max lane offset [m]", "status", "accidents in the run"],
        [[sp, m["a_wy"], m["a_wz"], m["a_v"], m["comfort_category"], la, st, ac]
         for sp, m, la, st, ac in zip(all_speeds, outcome.metrics, lat, status, accidents, strict=True)])))
    # the trends over the runs that kept their lane (a lost vehicle's "comfort" measures an accident)
    ok = [i for i, st in enumerate(status) if st == "ok"]
    lost = [float(all_speeds[i]) for i, st in enumerate(status) if st != "ok"]
    speeds = all_speeds[ok]
    a_wy = np.array([outcome.metrics[i]["a_wy"] for i in ok])
    a_wz = np.array([outcome.metrics[i]["a_wz"] for i in ok])
    a_v = np.array([outcome.metrics[i]["a_v"] for i in ok])
    cats = [outcome.metrics[i]["comfort_category"] for i in ok]
    lo, hi = thesis.get("category_low_speed", []), thesis.get("category_high_speed", [])
    low_span = category_span(cats[0])
    high_span = category_span(cats[-1])
    want_low = (CATEGORY_ORDER.index(lo[0]), CATEGORY_ORDER.index(lo[1])) if lo else None
    want_high = (CATEGORY_ORDER.index(hi[0]), CATEGORY_ORDER.index(hi[1])) if hi else None
    half = len(speeds) // 2
    lateral_late = a_wy[half:]
    level = float(np.ptp(lateral_late) / np.mean(lateral_late))
    res.findings += [
        Finding("the total FWRMSA a_v rises with vehicle speed", _spearman(speeds, a_v) > 0.8,
                f"Spearman rank correlation {fmt(_spearman(speeds, a_v), 3)}; a_v {fmt(a_v[0])} -> {fmt(a_v[-1])} m/s^2"),
        Finding("the vertical FWRMSA a_wz rises with vehicle speed", _spearman(speeds, a_wz) > 0.8,
                f"Spearman {fmt(_spearman(speeds, a_wz), 3)}; a_wz {fmt(a_wz[0])} -> {fmt(a_wz[-1])} m/s^2"),
        Finding("the lateral FWRMSA a_wy rises at first, then levels off",
                bool(a_wy[half] > a_wy[0] and level < 0.35),
                f"a_wy {fmt(a_wy[0])} at {fmt(speeds[0])} km/h, {fmt(a_wy[half])} at {fmt(speeds[half])} km/h; "
                f"spread above it {fmt(100 * level, 2)} % of its mean"),
        Finding("the vertical direction dominates (a_wz > a_wy at every speed)", bool((a_wz > a_wy).all()),
                f"a_wz / a_wy from {fmt(float((a_wz / a_wy).min()), 3)} to {fmt(float((a_wz / a_wy).max()), 3)}"),
    ]
    if want_low:
        res.findings.append(Finding(
            f"at {fmt(speeds[0])} km/h the ride is '{lo[0]}' to '{lo[1]}'",
            low_span[0] <= want_low[1] and low_span[1] >= want_low[0],
            f"cw: '{cats[0]}' (a_v {fmt(a_v[0])} m/s^2)"))
    if want_high:
        top = float(all_speeds[-1])
        res.findings.append(Finding(
            f"at {fmt(top)} km/h the ride is '{hi[0]}' to '{hi[1]}'",
            bool(speeds[-1] == top and high_span[0] <= want_high[1] and high_span[1] >= want_high[0]),
            f"cw: '{cats[-1]}' (a_v {fmt(a_v[-1])} m/s^2)" if speeds[-1] == top else
            f"cw: not evaluated, the lorry leaves its lane at {fmt(top)} km/h ({status[-1]}); at {fmt(speeds[-1])} "
            f"km/h '{cats[-1]}' (a_v {fmt(a_v[-1])} m/s^2)"))
    res.summary = {"speeds_kmh": speeds.tolist(), "a_wy": a_wy.tolist(), "a_wz": a_wz.tolist(), "a_v": a_v.tolist(),
                   "categories": cats, "not_evaluated_kmh": lost}
    return res


# ---------------------------------------------------------------------------------------
# 7. seat-acceleration and steer spectra (4.7.3.1, 4.7.3.2)
# ---------------------------------------------------------------------------------------


def _smooth(a, width):
    if width <= 1:
        return a
    kernel = np.ones(width) / width
    return np.convolve(a, kernel, mode="same")


@analysis("comfort_spectra")
def comfort_spectra(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    r = base.simulate()
    c = r.comfort
    f = c.spectrum_f
    df = f[1] - f[0]
    width = max(1, int(round(0.1 / df)))  # 0.1 Hz moving average for peak picking
    sy = _smooth(c.spectrum_ay, width)
    sz = _smooth(c.spectrum_az, width)
    ss = _smooth(c.spectrum_steer, width)
    fz_peak, _ = _peak(f, sz, 1.0, 2.6)
    fz_any, _ = _peak(f, sz, 1.0, 10.0)
    fy_peak, _ = _peak(f, sy, 1.0, 4.0)
    fy_low, _ = _peak(f, sy, 0.05, 0.8)
    fs_peak, _ = _peak(f, ss, 0.05, 1.0)
    res = StudyResult()
    res.comparisons += [
        Comparison("peak of the vertical seat-acceleration spectrum (1-2.6 Hz)", "Hz", thesis.get("vertical_hz"), fz_peak,
                   "the thesis: at the vertical natural frequency"),
        Comparison("largest peak of the vertical spectrum (1-10 Hz)", "Hz", None, fz_any,
                   "the pitch mode seen at the seat, ahead of the centre of gravity"),
        Comparison("peak of the lateral seat-acceleration spectrum (1-4 Hz)", "Hz", thesis.get("roll_hz"), fy_peak,
                   "the thesis: at the roll natural frequency"),
        Comparison("low-frequency peak of the lateral spectrum (below 0.8 Hz)", "Hz", thesis.get("steer_hz"), fy_low,
                   "the thesis: from the driver's steering"),
        Comparison("peak of the steer-angle spectrum (below 1 Hz)", "Hz", thesis.get("steer_hz"), fs_peak),
    ]
    sel = (f > 0.1) & (f <= 20)
    res.findings += [
        Finding("the vertical acceleration is larger than the lateral one",
                float(np.sqrt(np.sum(c.spectrum_az[sel] ** 2))) > float(np.sqrt(np.sum(c.spectrum_ay[sel] ** 2))),
                f"a_wz {fmt(c.a_wz)} vs a_wy {fmt(c.a_wy)} m/s^2"),
    ]
    compare_plane = thesis.get("compare_plane_road", False)
    if compare_plane:
        plane = dict(base.raw.get("road") or {}, kind="plane")
        rp = base.with_values({"road": plane}, "study").simulate()
        cp = rp.comfort
        band = (f >= 2.0) & (f <= 3.2)
        lat_line = float(np.sqrt(np.mean(c.spectrum_ay[band] ** 2)))
        lat_plane = float(np.sqrt(np.mean(cp.spectrum_ay[band] ** 2)))
        vband = (f >= 1.0) & (f <= 4.0)
        ver_line = float(np.sqrt(np.mean(c.spectrum_az[vband] ** 2)))
        ver_plane = float(np.sqrt(np.mean(cp.spectrum_az[vband] ** 2)))
        res.tables.append(("Roughness in line against in plane (same wind, same seed)", markdown_table(
            ["road", "a_wy [m/s^2]", "a_wz [m/s^2]", "lateral spectrum 2-3.2 Hz, r.m.s. amplitude [m/s^2]",
             "vertical spectrum 1-4 Hz, r.m.s. amplitude [m/s^2]"],
            [["in line", c.a_wy, c.a_wz, lat_line, ver_line], ["in plane", cp.a_wy, cp.a_wz, lat_plane, ver_plane]])))
        res.findings += [
            Finding("roughness in plane raises the lateral spectrum around the roll frequency",
                    lat_plane > 1.2 * lat_line, f"{fmt(lat_line)} -> {fmt(lat_plane)} m/s^2 (2-3.2 Hz)"),
            Finding("roughness in plane changes the vertical spectrum only slightly",
                    abs(ver_plane - ver_line) / ver_line < 0.15, f"{fmt(ver_line)} -> {fmt(ver_plane)} m/s^2 (1-4 Hz)"),
        ]
    bands = [(0.1, 0.5), (0.5, 1.0), (1.0, 1.6), (1.6, 2.2), (2.2, 3.0), (3.0, 5.0), (5.0, 10.0)]
    rows = []
    for lo, hi in bands:
        s_ = (f >= lo) & (f < hi)
        rows.append([f"{lo:g}-{hi:g}", float(np.sqrt(np.mean(c.spectrum_ay[s_] ** 2))),
                     float(np.sqrt(np.mean(c.spectrum_az[s_] ** 2))), float(np.sqrt(np.mean(c.spectrum_steer[s_] ** 2)))])
    res.tables.append(("Amplitude spectra by band (r.m.s. of the amplitude in the band)", markdown_table(
        ["band [Hz]", "lateral seat acc. [m/s^2]", "vertical seat acc. [m/s^2]", "steer [rad]"], rows)))
    res.summary = {"peaks": {"vertical": fz_peak, "lateral": fy_peak, "lateral_low": fy_low, "steer": fs_peak},
                   "a_wy": c.a_wy, "a_wz": c.a_wz}
    return res


# ---------------------------------------------------------------------------------------
# 8. the bridge's first modes (6.8)
# ---------------------------------------------------------------------------------------


def _first_modes(bridge_cfg, n_modes):
    from ...bridge.modes import bridge_modes

    m = bridge_modes(bridge_cfg, n_modes)
    out = {}
    for kind in ("lateral", "vertical", "torsion"):
        i = m.first_of(kind)
        out[kind] = (float(m.frequencies_hz[i]), i + 1) if i is not None else (math.nan, None)
    return m, out


@analysis("bridge_modes")
def bridge_modes_study(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    case = base.config
    n = int(thesis.get("n_modes", 40))
    m, first = _first_modes(case.bridge, n)
    res = StudyResult()
    for kind, key in (("lateral", "lateral_hz"), ("vertical", "vertical_hz"), ("torsion", "torsion_hz")):
        f, idx = first[kind]
        res.comparisons.append(Comparison(f"first {kind} mode (mode {idx})", "Hz", thesis.get(key), f))
    rows = [[i + 1, float(f), t] for i, (f, t) in enumerate(zip(m.frequencies_hz[:15], m.types[:15], strict=True))]
    res.tables.append(("The first modes and their types", markdown_table(["mode", "frequency [Hz]", "type"], rows)))
    variants = thesis.get("sensitivity") or []
    if variants:
        srows = [["as configured", first["lateral"][0], first["vertical"][0], first["torsion"][0]]]
        for v in variants:
            changed = base.with_values({f"bridge.{path}": value for path, value in v["set"].items()},
                                       f"study sensitivity {v['label']!r}")
            _, fv = _first_modes(changed.config.bridge, n)
            srows.append([v["label"], fv["lateral"][0], fv["vertical"][0], fv["torsion"][0]])
        res.tables.append(("Sensitivity of the first frequencies to values the thesis does not give", markdown_table(
                               ["variant", "lateral [Hz]", "vertical [Hz]", "torsion [Hz]"], srows)))
    for kind, key in (("lateral", "lateral_hz"), ("vertical", "vertical_hz"), ("torsion", "torsion_hz")):
        target = thesis.get(key)
        if target:
            f = first[kind][0]
            res.findings.append(Finding(f"the first {kind} frequency is within 10 % of the thesis's",
                                        abs(f - target) <= 0.1 * target, f"{fmt(f)} Hz against {fmt(target)} Hz"))
    res.summary = {k: v[0] for k, v in first.items()}
    return res


# ---------------------------------------------------------------------------------------
# 9. modal superposition against the full FE system (issue 4, Newmark-beta)
# ---------------------------------------------------------------------------------------


@analysis("bridge_modal_convergence")
def bridge_modal_convergence(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    case = base.config
    import scipy.sparse

    from ...bridge import newmark, rayleigh_coefficients
    from ...bridge.modal import modal_damping, modal_newmark
    from ...bridge.modes import bridge_modes

    spec = thesis.get("load", {})
    force = float(spec.get("force", 300e3))
    ecc = float(spec.get("eccentricity", 5.0))
    dt = float(spec.get("time_step", 0.02))
    duration = float(spec.get("duration", 20.0))
    counts = [int(n) for n in spec.get("mode_counts", [5, 10, 20, 50, 100])]
    m = bridge_modes(case.bridge, max(counts))
    layout, dof = m.layout, m.dof_map
    x = layout.deck_x
    mid = layout.deck_nodes[int(np.argmin(np.abs(x - 0.5 * x[-1])))]
    F = np.zeros((layout.nodes.shape[0], 6))
    F[mid, 2] = -force  # a vertical load (downward) ...
    F[mid, 3] = -force * ecc  # ... on a lane ecc to the left: a torque about X
    F[mid, 1] = 0.1 * force  # and a lateral push
    p = dof.reduce(F.ravel())
    n_steps = int(round(duration / dt)) + 1
    P = np.tile(p, (n_steps, 1))  # a suddenly applied, then constant load
    d = case.bridge.damping
    w = 2 * math.pi * m.frequencies_hz
    a0, a1 = rayleigh_coefficients(w[d.mode_i - 1], w[d.mode_j - 1], d.ratio_i, d.ratio_j)
    K, M = m.K, m.M
    C = a0 * M + a1 * K
    import time

    t0 = time.perf_counter()
    u_full, _, _ = newmark(M, C, K, P, dt, np.zeros(len(p)), np.zeros(len(p)))
    t_full = time.perf_counter() - t0
    T = dof.T
    rows = []
    resp_full = {}
    for k, name in ((1, "lateral"), (2, "vertical"), (3, "torsion")):
        resp_full[name] = np.asarray(T[6 * mid + k] @ u_full.T).ravel()
    for n in counts:
        phi = m.shapes[:, :n]
        xi = modal_damping(w[:n], d.mode_i, d.mode_j, d.ratio_i, d.ratio_j)
        f = np.ascontiguousarray(P @ phi)
        t0 = time.perf_counter()
        q, _, _ = modal_newmark(w[:n], xi, f, dt, np.zeros(n), np.zeros(n), 0.25, 0.5)
        t_modal = time.perf_counter() - t0
        u = (phi @ q.T).T
        row = [n]
        for k, name in ((1, "lateral"), (2, "vertical"), (3, "torsion")):
            r = np.asarray(T[6 * mid + k] @ u.T).ravel()
            ref = resp_full[name]
            row.append(float(np.max(np.abs(r - ref)) / np.max(np.abs(ref))))
        row.append(t_modal)
        rows.append(row)
    res = StudyResult()
    res.tables.append(("Midspan response, modal superposition against the full FE system (Newmark-beta, "
                       "same step and Rayleigh damping)", markdown_table(
                           ["modes", "lateral: max error / max response", "vertical", "torsion", "modal run [s]"], rows)))
    errs = [max(r[1:4]) for r in rows]
    res.findings += [
        Finding("the modal solution converges to the full one as the number of modes grows",
                all(b <= a * 1.05 for a, b in zip(errs, errs[1:], strict=False)) and errs[-1] < 0.1,
                "largest relative error by mode count: " + ", ".join(f"{r[0]}: {fmt(e, 3)}" for r, e in
                                                                      zip(rows, errs, strict=True))),
    ]
    res.summary = {"errors": errs, "full_seconds": t_full, "n_dof": int(K.shape[0]),
                   "sparse": bool(scipy.sparse.issparse(K))}
    res.tables.append(("The full system", markdown_table(["DOFs", "time steps", "full Newmark run [s]"],
                                                          [[int(K.shape[0]), n_steps, t_full]])))
    return res

