"""The analyses behind the chapter 6 studies: the lorry crossing the cable-stayed bridge
(thesis 6.8), the coefficient combinations (6.8.1.1 to 6.8.2.3), ride comfort on the bridge
against the ground (6.8.3, Figure 6.36) and the verification of the vehicle-bridge
interaction against independent solutions.
"""

from __future__ import annotations

import math
import tempfile

import numpy as np

from ...case import Case
from ...comfort import amplitude_spectrum
from ...config.units import from_kmh, kmh
from ...simulation import RunResult
from ..report import Comparison, Finding, StudyResult, fmt, markdown_table
from .common import peak as _peak
from .common import spearman as _spearman
from .registry import analysis


def deck_times(r: RunResult, x0: float, length: float) -> dict[str, float]:
    """When the cg entered the deck, passed its midspan and left it [s], from the history."""
    h = r.history
    t, X = h["t"], h["body_X"]
    on = np.flatnonzero(h["vehicle_on_deck"])
    enter = float(t[on[0]]) if on.size else math.nan
    leave = float(t[on[-1]]) if on.size else math.nan
    mid = float(np.interp(x0 + 0.5 * length, X, t)) if X[-1] >= x0 + 0.5 * length else math.nan
    return {"enter": enter, "midspan": mid, "leave": leave}


def _deck_length(r: RunResult) -> float:
    x = r.bridge.modes.deck_x
    return float(x[-1] - x[0])


def spectral_peak(y: np.ndarray, dt: float, lo: float, hi: float) -> float:
    """Frequency [Hz] of the largest amplitude of y (mean removed) between lo and hi."""
    f, a = amplitude_spectrum(y - np.mean(y), 1.0 / dt)
    return _peak(f, a, lo, hi)[0]


def _first_frequency(r: RunResult, kind: str) -> float:
    i = r.bridge.modes.first_of(kind)
    return float(r.bridge.modes.frequencies_hz[i]) if i is not None else math.nan


# ---------------------------------------------------------------------------------------
# 1-2. kinematics and midspan responses of one crossing (6.8, 6.8.1)
# ---------------------------------------------------------------------------------------


@analysis("crossing_responses")
def crossing_responses(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    case = base.config
    r = base.simulate()
    alone = base.simulate(vehicle_acts_on_deck=False)
    pure = base.with_values({"bridge.crossing.deck_influence": False}, "study (pure deck)").simulate()
    x0 = case.bridge.crossing.approach_length
    length = _deck_length(r)
    times = deck_times(r, x0, length)
    b, b0, bp = r.bridge, alone.bridge, pure.bridge
    t = b.t
    dt = float(t[1] - t[0])
    dv = b.midspan_vertical - b0.midspan_vertical
    dl = b.midspan_lateral - b0.midspan_lateral
    dtor = b.midspan_torsion - b0.midspan_torsion
    dtor_pure = bp.midspan_torsion - b0.midspan_torsion
    k_v = int(np.argmax(np.abs(dv)))
    k_tot = int(np.argmax(np.abs(b.midspan_vertical)))
    res = StudyResult()
    for key, label in (("enter", "the cg enters the deck"), ("midspan", "the cg passes midspan"),
                       ("leave", "the cg leaves the deck")):
        res.comparisons.append(Comparison(label, "s", thesis.get(f"{key}_s"), times[key]))
    res.comparisons += [
        Comparison("vehicle-induced midspan vertical displacement, extreme", "m", None, float(dv[k_v]),
                   f"at t = {fmt(float(t[k_v]))} s (crossing minus the same bridge and wind without the vehicle)"),
        Comparison("vehicle-induced midspan torsion, extreme (influence factors on)", "rad", None,
                   float(dtor[int(np.argmax(np.abs(dtor)))]), f"at t = {fmt(float(t[int(np.argmax(np.abs(dtor)))]))} s"),
        Comparison("vehicle-induced midspan lateral displacement, extreme", "m", None,
                   float(dl[int(np.argmax(np.abs(dl)))]), f"at t = {fmt(float(t[int(np.argmax(np.abs(dl)))]))} s"),
        Comparison("largest |midspan vertical displacement| of the crossing (wind and vehicle)", "m", None,
                   float(b.midspan_vertical[k_tot]), f"at t = {fmt(float(t[k_tot]))} s"),
    ]
    peaks = {}
    for name, kind, lo, hi, key in (("midspan_lateral", "lateral", 0.05, 2.0, "lateral_hz"),
                                    ("midspan_vertical", "vertical", 0.05, 2.0, "vertical_hz"),
                                    ("midspan_torsion", "torsion", 0.3, 3.0, "torsion_hz")):
        peak = spectral_peak(getattr(b, name), dt, lo, hi)
        f_mode = _first_frequency(r, kind)
        peaks[kind] = peak
        res.comparisons.append(Comparison(f"dominant frequency of the {name.replace('_', ' ')} ({lo:g}-{hi:g} Hz)",
                                          "Hz", thesis.get(key), peak, f"cw's first {kind} mode: {fmt(f_mode)} Hz"))
        res.findings.append(Finding(f"the {name.replace('_', ' ')} responds at the first {kind} frequency",
                                    abs(peak - f_mode) <= 0.1 * f_mode,
                                    f"spectral peak {fmt(peak)} Hz, mode {fmt(f_mode)} Hz"))
    rms_pure = float(np.sqrt(np.mean(dtor_pure**2)))
    rms_infl = float(np.sqrt(np.mean(dtor**2)))
    max_pure = float(np.max(np.abs(bp.midspan_torsion)))
    max_infl = float(np.max(np.abs(b.midspan_torsion)))
    res.findings += [
        Finding("the vehicle-induced vertical displacement at midspan is largest with the vehicle at midspan",
                abs(float(t[k_v]) - times["midspan"]) <= 50.0 / case.vehicle.speed,
                f"extreme {fmt(float(dv[k_v]))} m at {fmt(float(t[k_v]))} s; the cg passes midspan at "
                f"{fmt(times['midspan'])} s"),
        Finding("the largest total |vertical displacement| at midspan comes with the vehicle near midspan",
                abs(float(t[k_tot]) - times["midspan"]) <= 100.0 / case.vehicle.speed,
                f"at {fmt(float(t[k_tot]))} s against the midspan passage at {fmt(times['midspan'])} s "
                "(within the time to drive 100 m); buffeting competes with the vehicle's weight"),
        Finding("the influence factors increase the torsion",
                max_infl > max_pure and rms_infl > rms_pure,
                f"max |torsion| {fmt(max_pure)} -> {fmt(max_infl)} rad; r.m.s. of the vehicle-induced torsion "
                f"{fmt(rms_pure)} -> {fmt(rms_infl)} rad (pure deck -> influenced)"),
        Finding("all midspan displacements stay small for a single vehicle (below 0.1 m and 0.01 rad)",
                bool(np.max(np.abs(b.midspan_vertical)) < 0.1 and np.max(np.abs(b.midspan_lateral)) < 0.1
                     and max_infl < 0.01),
                f"max |lateral| {fmt(float(np.max(np.abs(b.midspan_lateral))))} m, |vertical| "
                f"{fmt(float(np.max(np.abs(b.midspan_vertical))))} m, |torsion| {fmt(max_infl)} rad"),
    ]
    # a coarse trace of the midspan responses against the vehicle's position
    rows = []
    X = r.history["body_X"]
    for frac in (-0.1, 0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0):
        xk = x0 + frac * length
        k = int(np.argmin(np.abs(X - xk)))
        rows.append([frac, float(t[k]), float(b.midspan_lateral[k]), float(b.midspan_vertical[k]), float(dv[k]),
                     float(b.midspan_torsion[k]), float(dtor[k]), float(r.history["deck_vertical_under_vehicle"][k])])
    res.tables.append(("Midspan responses as the vehicle crosses (position as a fraction of the deck length; "
                       "'vehicle part' = crossing minus the same run without the vehicle)", markdown_table(
                           ["cg position / deck length", "t [s]", "lateral [m]", "vertical [m]", "vertical, vehicle part [m]",
                            "torsion [rad]", "torsion, vehicle part [rad]", "deck under the cg [m]"], rows)))
    rms = b.rms()
    res.tables.append(("R.m.s. of the midspan responses over the run", markdown_table(
        ["run", "lateral [m]", "vertical [m]", "torsion [rad]"],
        [["crossing, influenced deck", rms["midspan_lateral"], rms["midspan_vertical"], rms["midspan_torsion"]],
         ["crossing, pure deck", *bp.rms().values()],
         ["bridge and wind without the vehicle", *b0.rms().values()]])))
    res.summary = {"times": times, "peaks": peaks, "vehicle_vertical_extreme": float(dv[k_v]),
                   "vehicle_vertical_time": float(t[k_v]), "torsion_max": {"pure": max_pure, "influenced": max_infl},
                   "iterations_max": int(r.iterations.max())}
    return res


# ---------------------------------------------------------------------------------------
# 3. the four coefficient combinations (6.8.1.1 - 6.8.2.3)
# ---------------------------------------------------------------------------------------

COMBINATIONS = (("ground", False), ("deck", False), ("ground", True), ("deck", True))


def _label(vehicle: str, influence: bool) -> str:
    return f"vehicle {vehicle} set, {'influenced' if influence else 'pure'} deck"


@analysis("coefficient_combinations")
def coefficient_combinations(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    runs = {}
    for veh, infl in COMBINATIONS:
        runs[(veh, infl)] = base.with_values(
            {"bridge.crossing.vehicle_coefficients": veh, "bridge.crossing.deck_influence": infl},
            f"study ({_label(veh, infl)})").simulate()
    res = StudyResult()
    rows = []
    for key, r in runs.items():
        b = r.bridge
        c = r.comfort
        rows.append([_label(*key), float(np.max(np.abs(b.midspan_lateral))), float(np.max(np.abs(b.midspan_vertical))),
                     float(np.max(np.abs(b.midspan_torsion))), float(np.std(b.midspan_torsion)), c.a_wy, c.a_wz])
    res.tables.append(("Midspan responses and the seat's weighted accelerations on the deck", markdown_table(
        ["combination", "max |lateral| [m]", "max |vertical| [m]", "max |torsion| [rad]", "r.m.s. torsion [rad]",
         "a_wy [m/s^2]", "a_wz [m/s^2]"], rows)))
    centres = runs[COMBINATIONS[0]].comfort.band_centres
    keep = (centres >= 0.1) & (centres <= 20.0)
    for axis, attr in (("lateral", "band_rms_y"), ("vertical", "band_rms_z")):
        brows = [[float(fc)] + [float(getattr(runs[k].comfort, attr)[i]) for k in COMBINATIONS]
                 for i, fc in enumerate(centres) if keep[i]]
        res.tables.append((f"Seat {axis} acceleration r.m.s. by one-third-octave band [m/s^2]", markdown_table(
            ["band centre [Hz]"] + [_label(*k) for k in COMBINATIONS], brows)))

    def rel(a, b):
        return abs(a - b) / max(abs(b), 1e-30)

    def maxabs(r, name):
        return float(np.max(np.abs(getattr(r.bridge, name))))

    g_p, d_p, g_i, d_i = (runs[k] for k in COMBINATIONS)
    slight = float(thesis.get("slight_difference", 0.1))
    for label, a, b_ in (("vehicle set ground -> deck, pure deck (6.8.1.1)", g_p, d_p),
                         ("pure -> influenced deck, deck vehicle set (6.8.1.2)", d_p, d_i),
                         ("ground set and pure deck -> deck set and influenced deck (6.8.1.3)", g_p, d_i)):
        dl = rel(maxabs(b_, "midspan_lateral"), maxabs(a, "midspan_lateral"))
        dv = rel(maxabs(b_, "midspan_vertical"), maxabs(a, "midspan_vertical"))
        res.findings.append(Finding(f"{label}: only slight differences in the translational displacements",
                                    dl <= slight and dv <= slight,
                                    f"max |lateral| changes by {fmt(100 * dl, 3)} %, max |vertical| by "
                                    f"{fmt(100 * dv, 3)} % (slight: at most {fmt(100 * slight, 3)} %)"))
    for label, a, b_ in (("the influence factors increase the torsion (6.8.1.2)", d_p, d_i),
                         ("the actual coefficients of both increase the torsion (6.8.1.3)", g_p, d_i)):
        ta, tb = maxabs(a, "midspan_torsion"), maxabs(b_, "midspan_torsion")
        res.findings.append(Finding(label, tb > ta, f"max |torsion| {fmt(ta)} -> {fmt(tb)} rad "
                                    f"({fmt(100 * (tb - ta) / ta, 3)} %)"))
    for label, a, b_ in (("the deck coefficients make no obvious difference to the seat accelerations (6.8.2.2)",
                          d_p, d_i),):
        dy, dz = rel(b_.comfort.a_wy, a.comfort.a_wy), rel(b_.comfort.a_wz, a.comfort.a_wz)
        res.findings.append(Finding(label, dy <= slight and dz <= slight,
                                    f"a_wy changes by {fmt(100 * dy, 3)} %, a_wz by {fmt(100 * dz, 3)} %"))
    dy = rel(d_i.comfort.a_wy, g_p.comfort.a_wy)
    dz = rel(d_i.comfort.a_wz, g_p.comfort.a_wz)
    res.findings.append(Finding("the actual and the approximate coefficients give seat accelerations of the same level "
                                "(6.8.2.3)", dy <= 2 * slight and dz <= 2 * slight,
                                f"a_wy changes by {fmt(100 * dy, 3)} %, a_wz by {fmt(100 * dz, 3)} % (same level: "
                                f"within {fmt(200 * slight, 3)} %)"))
    res.summary = {_label(*k): {"max_torsion": maxabs(r, "midspan_torsion"), "max_vertical": maxabs(r, "midspan_vertical"),
                                "max_lateral": maxabs(r, "midspan_lateral"), "a_wy": r.comfort.a_wy,
                                "a_wz": r.comfort.a_wz} for k, r in runs.items()}
    return res


# ---------------------------------------------------------------------------------------
# 4. ride comfort on the bridge against the ground (6.8.3, Figure 6.36)
# ---------------------------------------------------------------------------------------


@analysis("comfort_bridge_ground")
def comfort_bridge_ground(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    bridge = base.sweep(jobs=jobs)
    on_ground = base.with_values({"bridge": None}, "study (ground)", keep_sweep=True)
    ground = on_ground.sweep(jobs=jobs)
    speeds = np.array([kmh(pt.case.vehicle.speed) for pt in bridge.points])
    get = {name: (np.array([m[name] for m in bridge.metrics]), np.array([m[name] for m in ground.metrics]))
           for name in ("a_wy", "a_wz", "a_v", "max_lane_offset")}
    status = ([m.get("status", "ok") for m in bridge.metrics], [m.get("status", "ok") for m in ground.metrics])
    res = StudyResult()
    rows = []
    for k, s in enumerate(speeds):
        rows.append([float(s)] + [float(get[n][j][k]) for n in ("a_wy", "a_wz", "a_v") for j in (0, 1)]
                    + [float(get["max_lane_offset"][0][k]), float(get["max_lane_offset"][1][k]),
                       f"{status[0][k]} / {status[1][k]}"])
    res.tables.append(("ISO 2631-1 weighted r.m.s. at the driver's seat over the deck's length (Figure 6.36)",
                       markdown_table(["speed [km/h]", "a_wy bridge", "a_wy ground", "a_wz bridge", "a_wz ground",
                                       "a_v bridge", "a_v ground", "max lane offset bridge [m]",
                                       "max lane offset ground [m]", "status bridge / ground"],
                                      rows)))
    slight = float(thesis.get("slight_difference", 0.15))
    for j, where in ((0, "on the bridge"), (1, "on the ground")):
        a_v, a_wz, a_wy = get["a_v"][j], get["a_wz"][j], get["a_wy"][j]
        res.findings.append(Finding(f"{where} the total FWRMSA a_v rises with speed", _spearman(speeds, a_v) > 0.8,
                                    f"Spearman {fmt(_spearman(speeds, a_v), 3)}; {fmt(a_v[0])} -> {fmt(a_v[-1])} m/s^2"))
        res.findings.append(Finding(f"{where} the vertical FWRMSA a_wz rises with speed", _spearman(speeds, a_wz) > 0.8,
                                    f"Spearman {fmt(_spearman(speeds, a_wz), 3)}"))
        above = speeds >= 50.0
        level = float(np.ptp(a_wy[above]) / np.mean(a_wy[above]))
        below = a_wy[speeds <= 50.0]
        res.findings.append(Finding(f"{where} the lateral FWRMSA a_wy rises until about 50 km/h, then levels off",
                                    bool(below[-1] > below[0] and level < 0.35),
                                    f"{fmt(below[0])} -> {fmt(below[-1])} m/s^2 up to 50 km/h; spread above "
                                    f"{fmt(100 * level, 3)} % of its mean"))
    diff = np.abs(get["a_v"][0] - get["a_v"][1]) / get["a_v"][1]
    res.findings.append(Finding("the ride comfort differs only slightly between bridge and ground",
                                bool(np.max(diff) <= slight),
                                f"a_v differs by {fmt(100 * float(np.min(diff)), 3)} to {fmt(100 * float(np.max(diff)), 3)} % "
                                f"(slight: at most {fmt(100 * slight, 3)} %)"))
    # the lateral seat spectrum's low-frequency bulge at the bridge's lateral frequency (6.8.2)
    spec_speed = from_kmh(float(thesis.get("spectrum_speed_kmh", 60.0)))
    rb = base.with_values({"vehicle.speed": spec_speed}, "study (spectrum, bridge)").simulate()
    rg = on_ground.with_values({"vehicle.speed": spec_speed}, "study (spectrum, ground)").simulate()
    f_lat = _first_frequency(rb, "lateral")
    def band_amplitude(c):
        band = (c.spectrum_f >= 0.7 * f_lat) & (c.spectrum_f <= 1.3 * f_lat)
        return float(np.sqrt(np.mean(c.spectrum_ay[band] ** 2)))

    amp_b, amp_g = band_amplitude(rb.comfort), band_amplitude(rg.comfort)
    res.findings.append(Finding("the lateral seat spectrum has a small bulge at the bridge's first lateral frequency",
                                amp_b > amp_g,
                                f"r.m.s. amplitude within 30 % of {fmt(f_lat)} Hz at {fmt(kmh(spec_speed))} km/h: "
                                f"{fmt(amp_b)} on the bridge, {fmt(amp_g)} m/s^2 on the ground"))
    res.summary = {"speeds_kmh": speeds.tolist(), "bridge": {n: get[n][0].tolist() for n in ("a_wy", "a_wz", "a_v")},
                   "ground": {n: get[n][1].tolist() for n in ("a_wy", "a_wz", "a_v")},
                   "bulge": {"bridge": amp_b, "ground": amp_g, "f_lateral_hz": f_lat}}
    return res


# ---------------------------------------------------------------------------------------
# 5. verification of the vehicle-bridge interaction
# ---------------------------------------------------------------------------------------


@analysis("vbi_verification")
def vbi_verification(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    from ...constants import GRAVITY
    from ...coupling.verification import (
        Beam,
        moving_force_midspan,
        simply_supported_beam_file,
        sprung_mass_monolithic,
        sprung_mass_partitioned,
    )

    spec = thesis.get("case", {})
    beam = Beam(*(float(spec.get(k, d)) for k, d in (("length", 25.0), ("elastic_modulus", 2.87e9),
                                                     ("inertia", 2.9), ("mass_per_length", 2303.0))))
    mass = float(spec.get("mass", 5750.0))
    k = float(spec.get("stiffness", 1595e3))
    speed = from_kmh(float(spec.get("speed_kmh", 100.0)))
    dt = float(spec.get("time_step", 2e-4))
    n_modes = int(spec.get("modes", 3))
    tol = float(thesis.get("tolerance", 1e-3))
    res = StudyResult()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        path = simply_supported_beam_file(tmp, beam)
        for c in (0.0, float(spec.get("damping", 2.0e4))):
            t_p, w_p, veh, its = sprung_mass_partitioned(path, n_modes, mass, k, c, speed, dt)
            t_m, w_m, z_m, acc_m = sprung_mass_monolithic(beam, n_modes, mass, k, c, speed, t_p[-1])
            err_w = float(np.max(np.abs(np.interp(t_m, t_p, w_p) - w_m)) / np.max(np.abs(w_m)))
            err_z = float(np.max(np.abs(np.interp(t_m, t_p, veh[:, 0]) - z_m)) / np.max(np.abs(z_m)))
            rows.append([c, float(np.min(w_p)), float(np.min(w_m)), float(np.max(np.abs(veh[:, 2]))),
                         float(np.max(np.abs(acc_m))), err_w, err_z, int(its.max())])
            res.findings.append(Finding(
                f"with c_v = {fmt(c)} N s/m the partitioned solution matches the monolithic one within "
                f"{fmt(100 * tol, 2)} %", err_w <= tol and err_z <= 2 * tol,
                f"largest deviation of the midspan deflection {fmt(100 * err_w, 3)} % of its peak, of the mass's "
                f"displacement {fmt(100 * err_z, 3)} %"))
        t_p, w_p, _, _ = sprung_mass_partitioned(path, 5, mass, 50.0, 0.0, speed, dt)
    w_f = moving_force_midspan(beam, mass * GRAVITY, speed, t_p)
    err_f = float(np.max(np.abs(w_p - w_f)) / np.max(np.abs(w_f)))
    res.tables.append(("Sprung mass crossing the simply supported beam (Yang and Yau 1997), cw's partitioned scheme "
                       "against the monolithic ODE", markdown_table(
                           ["c_v [N s/m]", "min midspan deflection cw [m]", "monolithic [m]",
                            "max |mass acceleration| cw [m/s^2]", "monolithic [m/s^2]",
                            "max deflection error / peak", "max mass displacement error / peak",
                            "iterations per step, max"], rows)))
    res.comparisons.append(Comparison("moving-force limit: min midspan deflection", "m", float(np.min(w_f)),
                                      float(np.min(w_p)), "reference: Fryba's closed-form series (modes 1, 3, 5)"))
    res.findings.append(Finding("in the moving-force limit (soft suspension) cw matches Fryba's closed form within 1.5 %",
                                err_f <= 0.015, f"largest deviation {fmt(100 * err_f, 3)} % of the peak"))
    res.summary = {"rows": rows, "moving_force_error": err_f}
    return res
