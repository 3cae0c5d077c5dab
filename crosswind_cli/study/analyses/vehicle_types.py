"""The vehicle-types study (issue 16; the thesis's recommendation 9.2, point 1, other vehicle
types): the accident wind speed of each type at 60, 80 and 100 km/h on the open ground under
the sudden gust of 4.7.2 (Figure 4.30) and passing a tower by the practical method of 8.6.3,
from the critical sweep that searches the wind speed for each vehicle speed (``sweep.search``),
with a hand estimate of each type's static rollover wind speed to compare the overturning
column with.

The study's config is the thesis lorry's tower case with the ground as its comparison; each
type is one entry of the study's ``thesis: {types: [...]}`` and gets the same sweep with its
own vehicle file and coefficient sets (the vehicle file names them; docs/assumptions.md,
"Accident wind speed").
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...case import Case
from ...config.units import kmh
from ...constants import GRAVITY
from ...errors import ConfigError
from ..report import Finding, StudyFigure, StudyResult, fmt, markdown_table
from .registry import analysis

TOWER, NO_TOWER, GROUND = "passing the tower", "without the tower", "on the open ground"
"""The three cases of every type: the main sweep and the comparisons ``critical_no_tower`` and
``critical_ground``."""

CRITERION_WORDS = {"overturning": "overturning", "axle_overturning": "axle overturning",
                   "wheel_unloading": "wheel unloading", "course_deviation": "course deviation",
                   "rotation": "rotation", "jackknife": "jack-knife", "lost": "lost before the window"}


def study_types(thesis: dict[str, Any], default: str) -> list[tuple[str, str]]:
    """The study's vehicle types, ``(source, label)`` each, from ``thesis: {types: [...]}``:
    each entry a vehicle preset's name (or file) or ``{source, label}``; default the base
    case's vehicle alone."""
    out = []
    for entry in thesis.get("types") or [default]:
        if isinstance(entry, dict):
            source = str(entry["source"])
            out.append((source, str(entry.get("label", source.replace("_", " ")))))
        else:
            out.append((str(entry), str(entry).replace("_", " ")))
    return out


def type_case(base: Case, source: str) -> Case:
    """The base case (passing the tower, its comparisons the same without the tower and the
    open ground) for one vehicle type: its vehicle file, its own on-deck coefficient set as the
    far-field set that the tower's shielding ratios multiply (the thesis lorry's is Table 6.4,
    ``deck``, as in configs/tower.yaml). The ground comparison's ``aerodynamics: {}`` gives each
    type its own ground set; the driver is the base case's (the preview driver takes its gains
    from each type's own response, nothing per type).

    Parameters
    ----------
    base : Case
        The study's case (a critical sweep with a ``critical_ground`` comparison).
    source : str
        The type's vehicle preset or file.

    Returns
    -------
    Case
        The type's case, sweep kept.
    """
    from ...config.presets import load_vehicle_aerodynamics

    own = load_vehicle_aerodynamics(source, base.base_dir)
    values: dict[str, Any] = {"vehicle.source": source, "aerodynamics.vehicle": own.get("vehicle_on_deck", "deck")}
    if "trailer" in own:  # an articulated lorry: its trailer's far-field set too
        values["aerodynamics.trailer"] = own.get("trailer_on_deck", own["trailer"])
    return base.with_values(values, f"study ({source})", keep_sweep=True)


def type_tables(case: Case, jobs: int | None) -> tuple[Any, dict[str, dict[str, Any]]]:
    """Run a type's case (:func:`type_case`) and return its outcome and its three critical
    tables: passing the tower, without it and on the open ground."""
    out = case.sweep(jobs=jobs)
    groups = dict(out.extra["comparisons"])
    return out, {TOWER: out.critical, NO_TOWER: groups["critical_no_tower"].critical,
                 GROUND: groups["critical_ground"].critical}


def first_accident_rows(labels, kmh_speeds, first, n_real, start: float) -> list[list[Any]]:
    """The first-accident table's rows: per type and vehicle speed, each case's median
    accident wind with its band and what came first (:func:`_first_text`)."""
    rows = []
    for lab in labels:
        for i, v in enumerate(kmh_speeds):
            row: list[Any] = [lab, fmt(v)]
            for c in (TOWER, NO_TOWER, GROUND):
                f = first[lab][c]
                row += [_cell(float(f["value"][i]), float(f["low"][i]), float(f["high"][i]), n_real[c], start),
                        _first_text(f, i)]
            rows.append(row)
    return rows


def lowest_wind(f, level: float, highest: float = 150.0) -> float:
    """The lowest crosswind speed [m/s] at which ``f(wind)`` reaches ``level`` (a 0.05 m/s scan
    from still air refined by bisection to 1e-9 m/s); NaN when not below ``highest`` [m/s]."""
    grid = np.arange(0.0, highest + 1e-9, 0.05)
    k = next((i for i, w in enumerate(grid) if f(float(w)) >= level), None)
    if k is None:
        return math.nan
    if k == 0:
        return 0.0
    lo, hi = float(grid[k - 1]), float(grid[k])
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if f(mid) >= level else (mid, hi)
    return hi


def static_ltr(params, coef, wind: float, speed: float, rho: float) -> float:
    """The load transfer ratio of a rigid vehicle standing in a steady crosswind: the
    aerodynamic rolling moment about the centre line on the road, F_S H + M_R (side force
    through the cg at the height H = h_a + h_1 above the road, rolling moment about the cg,
    downwind positive), over the half track b times the wheels' total load m g - F_L.

    Parameters
    ----------
    params : VehicleParameters
        The vehicle (masses [kg], half track [m], heights [m], reference area [m^2] and length
        [m]).
    coef : CoefficientSet
        Its coefficient set.
    wind : float
        Crosswind speed normal to the road [m/s].
    speed : float
        Vehicle speed [m/s].
    rho : float
        Air density [kg/m^3].

    Returns
    -------
    float
        LTR [-]: 1 when the upwind wheels lift off.

    References
    ----------
    Thesis 4.38-4.43 (relative wind and the quasi-steady loads), 4.54 (LTR).
    """
    from ...aerodynamics.coefficients import evaluate_coefficients

    ure2 = wind * wind + speed * speed
    yaw = math.atan2(wind, speed)
    c = evaluate_coefficients(coef, math.degrees(yaw) if coef.yaw_unit == "deg" else yaw)
    q = 0.5 * rho * ure2 * params.reference_area
    side, lift = q * float(c["S_odd"]), q * float(c["L"])
    roll = -q * params.reference_length * float(c["R_odd"])  # C_R < 0 rolls downwind
    height = params.tyre_radius + params.cg_to_suspension_height
    mass = params.body_mass + 2 * params.front_wheel_mass + 2 * params.rear_wheel_mass
    return (side * height + roll) / (params.half_track * (mass * GRAVITY - lift))


def static_wind(params, coef, speed: float, rho: float, ltr: float = 1.0, highest: float = 150.0) -> float:
    """The steady crosswind speed [m/s] at which :func:`static_ltr` reaches ``ltr`` at the
    vehicle speed ``speed`` [m/s] (:func:`lowest_wind`); NaN when it does not below ``highest``
    [m/s]."""
    return lowest_wind(lambda w: static_ltr(params, coef, w, speed, rho), ltr, highest)


def static_sliding_wind(params, coef, speed: float, rho: float, highest: float = 150.0) -> float:
    """The steady crosswind speed [m/s] at which the side force F_S reaches the tyres' grip
    mu (m g - F_L) at the vehicle speed ``speed`` [m/s] (the front axle's mu; the whole
    vehicle, not per axle: :func:`demand_wind` is per axle): beyond it the tyres cannot hold
    the vehicle, which is blown sideways instead of rolling over (the load transfer takes only
    the tyres' lateral force, at most mu N); NaN when not below ``highest`` [m/s]."""
    from ...aerodynamics.coefficients import evaluate_coefficients

    mass = params.body_mass + 2 * params.front_wheel_mass + 2 * params.rear_wheel_mass
    mu = params.tyre_friction_coefficient

    def excess(wind: float) -> float:
        yaw = math.atan2(wind, speed)
        c = evaluate_coefficients(coef, math.degrees(yaw) if coef.yaw_unit == "deg" else yaw)
        q = 0.5 * rho * (wind * wind + speed * speed) * params.reference_area
        return q * float(c["S_odd"]) - mu * (mass * GRAVITY - q * float(c["L"]))

    return lowest_wind(excess, 0.0, highest)


def demand_wind(params, coef, speed: float, rho: float, use: float, highest: float = 150.0) -> float:
    """The steady crosswind speed [m/s] at which the steady tyre demand of the more loaded axle
    (:func:`~crosswind_cli.vehicle.steady_wind.steady_demand`: the side force and yaw moment
    balanced by the axles, over mu N of each) reaches ``use`` [-] at the vehicle speed
    ``speed`` [m/s]; NaN when not below ``highest`` [m/s]."""
    from ...vehicle.steady_wind import steady_demand

    return lowest_wind(lambda w: steady_demand(params, coef, w, speed, rho).use, use, highest)


def understeer(params) -> tuple[float, float]:
    """The understeer gradient K [rad s^2/m] of the vehicle's linear single-track model and
    for an oversteering vehicle (K < 0) its critical speed [m/s], above which it is unstable
    without a driver (NaN for K >= 0; :mod:`crosswind_cli.vehicle.single_track`)."""
    from ...vehicle.single_track import single_track

    model = single_track(params)
    k = model.understeer_gradient
    return k, (model.critical_speed if k < 0 else math.nan)


def driver_holds_lane(case: Case, speed: float, move: float = 1.0, within: float = 0.1) -> bool:
    """Whether the case's driver settles the vehicle on a lane ``move`` [m] to the left at
    ``speed`` [m/s] (smooth road, still air, no tower): within ``within`` [m] of it from 20 s to
    30 s, never off the road. A check of the closed driver-vehicle loop the tower case relies on."""
    run = case.with_values({"towers": None, "wind.mean_speed": 0.0, "road": {"kind": "smooth"},
                            "driver.target_lateral_position": move, "vehicle.speed": speed,
                            "assessment": {"window": "all", "lane_width": 10.0},
                            "simulation.distance": None, "simulation.duration": 30.0,
                            "simulation.stop_after_window": False}, f"{case.where} (driver check)").simulate()
    h = run.history
    late = h["t"] >= 20.0
    return run.metrics.status == "ok" and bool(np.all(np.abs(h["lateral_displacement"][late] - move) <= within))


def roll_compliance(params) -> float:
    """The factor 1 / (1 - m_b g H / K) by which the body's roll on its springs and tyres
    raises a steady rolling moment (its cg moves downwind by H times the roll angle), with K =
    4 k b^2 the roll stiffness of the four corners (suspension and tyre in series, k) [-]."""
    k = params.suspension_vertical_stiffness * params.tyre_vertical_stiffness / (
        params.suspension_vertical_stiffness + params.tyre_vertical_stiffness)
    stiffness = 4.0 * k * params.half_track ** 2
    height = params.tyre_radius + params.cg_to_suspension_height
    return 1.0 / (1.0 - params.body_mass * GRAVITY * height / stiffness)


def _cell(value: float, low: float, high: float, n_real: int, start: float, unit_digits: int = 1) -> str:
    """A median accident wind speed [m/s] with its band: 'none' for no accident in range, '<='
    at the range's first value."""
    def text(v):
        return "none" if math.isnan(v) else f"{v:.{unit_digits}f}"

    out = text(value)
    if not math.isnan(value) and value <= start + 1e-9:
        out = "<=" + out
    if n_real > 1 and not (math.isnan(low) and math.isnan(high)):
        out += f" ({text(low)}-{text(high)})"
    return out


def _none_as_inf(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return np.where(np.isnan(v), np.inf, v)


CAUSE_WORDS = {"rollover": "rolled over", "tyre_saturation_front": "front tyres at their grip",
               "tyre_saturation_rear": "rear tyres at their grip", "driver_loop": "the driver's loop"}


def _first_text(f: dict[str, Any], i: int) -> str:
    """'criterion (share/N), cause; no wind k/N' for row ``i`` of :func:`first_accident`."""
    crit = f["criterion"][i]
    out = f"{CRITERION_WORDS.get(crit, crit)} ({f['share'][i]}/{f['realisations']})" if crit else "-"
    if f["cause"][i]:
        out += ": " + CAUSE_WORDS.get(f["cause"][i], f["cause"][i])
    if int(f["without_wind"][i]):
        out += f"; fails without wind in {int(f['without_wind'][i])}/{f['realisations']}"
    return out


@analysis("vehicle_types")
def vehicle_types_study(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    """Accident wind speeds of each vehicle type passing a tower, in the same window without
    it and on the open ground under a gust on the same mean wind, at the study's vehicle
    speeds: the first accident with its cause and no-wind baseline, each criterion, against the
    static rollover and the steady tyre demand estimates."""
    from ...presentation.tables import first_accident
    from ...sweep.kinds import critical_axes, search_axis

    sweep = base.config.sweep
    comps = {c.group: c for c in sweep.comparisons}
    missing = {"critical_ground", "critical_no_tower"} - set(comps)
    if missing:
        raise ConfigError(f"{base.where}: sweep.comparisons: the vehicle-types study needs the comparisons "
                          f"critical_no_tower (the same without the tower) and critical_ground (the open ground); "
                          f"missing {', '.join(sorted(missing))}")
    if search_axis(base.config).quantity != "accident_wind_speed" or sweep.outer.path != "vehicle.speed":
        raise ConfigError(f"{base.where}: sweep: the vehicle-types study searches a wind speed (sweep.search) for "
                          "each vehicle speed (sweep.outer.path: vehicle.speed)")
    types = study_types(thesis, base.config.vehicle.source)
    axis = search_axis(base.config)
    grid = critical_axes(base.config, base.where)[1]
    start, stop = float(grid[0]), float(grid[-1])
    crits = list(sweep.criteria)
    rho = float(base.config.wind.air_density)
    holdable = float(thesis.get("holdable_demand", 0.7))
    ground_wind = base.with_values(dict(comps["critical_ground"].set), f"{base.where} (ground)").config.wind
    peak = 1.0 + (float(ground_wind.gust.mean_fraction) if ground_wind.gust is not None
                  and ground_wind.gust.mean_fraction is not None else 0.0)
    cases = (TOWER, NO_TOWER, GROUND)
    tables: dict[str, dict[str, dict[str, Any]]] = {}
    static: dict[str, dict[str, list[float]]] = {}
    info: dict[str, dict[str, Any]] = {}
    for source, label in types:
        case = type_case(base, source)
        out, tables[label] = type_tables(case, jobs)
        p = case.config.vehicle.parameters
        ground_set = case.with_values({"aerodynamics": {}}, f"study ({source}, ground set)").config.aerodynamics.vehicle
        deck_set = case.config.aerodynamics.vehicle
        speeds = [float(v) for v in out.critical["outer_values"]]
        ltr = float(case.config.assessment.thresholds.ltr)
        static[label] = {
            "ground": [static_wind(p, ground_set, v, rho) for v in speeds],
            "ground_ltr_threshold": [static_wind(p, ground_set, v, rho, ltr=ltr) for v in speeds],
            "ground_sliding": [static_sliding_wind(p, ground_set, v, rho) for v in speeds],
            "deck_demand_holdable": [demand_wind(p, deck_set, v, rho, holdable) for v in speeds],
            "deck_demand_grip": [demand_wind(p, deck_set, v, rho, 1.0) for v in speeds],
            "ground_demand_grip": [demand_wind(p, ground_set, v, rho, 1.0) for v in speeds],
            "deck_rollover": [static_wind(p, deck_set, v, rho) for v in speeds],
        }
        k_us, v_crit = understeer(p)
        rear_c = p.rear_tyre_cornering_stiffness
        tyres = ((p.front_tyres, p.tyre_cornering_stiffness, p.axle_tyres()[0][1]),
                 (p.rear_tyres, rear_c if rear_c is not None else p.tyre_cornering_stiffness, p.axle_tyres()[1][1]))
        info[label] = {"source": source, "mass": p.body_mass + 2 * p.front_wheel_mass + 2 * p.rear_wheel_mass,
                       "half_track": p.half_track, "height": p.tyre_radius + p.cg_to_suspension_height,
                       "area": p.reference_area, "length": p.reference_length, "ground_set": ground_set.name,
                       "tower_set": deck_set.name, "tyres": tyres, "roll_compliance": roll_compliance(p),
                       "understeer": k_us, "critical_speed": v_crit,
                       "driver_holds": [driver_holds_lane(case, v) for v in speeds]}
    res = StudyResult()
    labels = list(tables)
    kmh_speeds = [kmh(float(v)) for v in tables[labels[0]][TOWER]["outer_values"]]
    n_real = {c: int(tables[labels[0]][c]["realisations"]) for c in cases}
    first = {lab: {c: first_accident(tables[lab][c]) for c in cases} for lab in labels}

    # 1. the traffic manager's table: the first accident of each type at each speed, every case
    rows = first_accident_rows(labels, kmh_speeds, first, n_real, start)
    res.tables.append((
        "Accident mean wind speed [m/s] of the first accident (any criterion, or the vehicle lost before the window): "
        f"median over {n_real[TOWER]} road realisations and, in brackets, their 0.1-0.9 band; the criterion first in "
        "most realisations (in how many), why those were lost (the cause of a loss: an axle's tyres at their grip, "
        "a rollover, or neither, the driver's loop), and in how many realisations a criterion already fails without "
        f"wind (not counted as an accident). On the ground the gust peaks at {fmt(peak, 3)} times the mean",
        markdown_table(["vehicle type", "vehicle speed [km/h]", "tower [m/s]", "tower: first by",
                        "no tower [m/s]", "no tower: first by", "ground, gust on the mean [m/s]",
                        "ground: first by"], rows)))

    # 2. every criterion
    rows = []
    for lab in labels:
        for c in cases:
            t = tables[lab][c]
            for i, v in enumerate(kmh_speeds):
                cells = []
                for crit in [*crits, "lost"]:
                    key = f"accident_wind_speed_{crit}"
                    if key not in t:
                        cells.append("-")
                        continue
                    lo = t.get(f"{key}_low", t[key])[i]
                    hi = t.get(f"{key}_high", t[key])[i]
                    cell = _cell(float(t[key][i]), float(lo), float(hi), int(t["realisations"]), start)
                    if int(np.asarray(t.get(f"without_wind_{crit}", [0] * len(kmh_speeds)))[i]):
                        cell += f" [no wind {int(t[f'without_wind_{crit}'][i])}]"
                    cells.append(cell)
                rows.append([lab, c, fmt(v), *cells])
    res.tables.append((
        "Accident mean wind speed [m/s] by criterion: median (0.1-0.9 band) of the lowest wind speed at which it "
        f"occurs ({axis.path} {fmt(start)}-{fmt(stop)} m/s searched, bisected to {fmt(axis.resolution)} m/s); "
        "'none': not up to the range's top; 'lost': the vehicle leaves its lane before the window; [no wind k]: "
        "in k realisations the criterion fails without wind too (its accident is not the wind's)",
        markdown_table(["vehicle type", "case", "vehicle speed [km/h]", *crits, "lost"], rows)))

    # 3. the hand estimates against the simulation
    rows = []
    for lab in labels:
        s = static[lab]
        for i, v in enumerate(kmh_speeds):
            rows.append([lab, fmt(v), s["deck_demand_holdable"][i], s["deck_demand_grip"][i],
                         float(_none_as_inf(first[lab][NO_TOWER]["value"])[i]),
                         s["deck_rollover"][i],
                         float(_none_as_inf(tables[lab][NO_TOWER]["accident_wind_speed_overturning"])[i]),
                         s["ground"][i], s["ground_ltr_threshold"][i], s["ground_sliding"][i],
                         s["ground_demand_grip"][i],
                         peak * float(_none_as_inf(first[lab][GROUND]["value"])[i]),
                         peak * float(_none_as_inf(tables[lab][GROUND]["accident_wind_speed_overturning"])[i])])
    res.tables.append((
        "Hand estimates and the simulation [m/s]: the steady mean wind at which the steady tyre demand of the more "
        f"loaded axle reaches {fmt(holdable)} and 1 of mu N (the on-deck set, as the tower's far field), against the "
        "first accident without the tower (median); the static rollover wind speed (rigid vehicle, m g b = F_S H + "
        "M_R about the leeward wheels, the lift off the weight) with the on-deck set against the simulated overturning "
        "without the tower; with the ground set the static rollover (LTR 1 and the threshold), the wind at which the "
        "whole side force reaches mu (m g - F_L) and an axle's demand reaches 1, against the ground's peak wind "
        f"({fmt(peak, 3)} x the mean) of its first accident and of its overturning",
        markdown_table(["vehicle type", "vehicle speed [km/h]", f"deck: demand {fmt(holdable)}", "deck: demand 1",
                        "no tower: first accident", "deck: static rollover", "no tower: overturning",
                        "ground: static rollover", "ground: static, LTR threshold", "ground: sliding",
                        "ground: demand 1", "ground: first accident, peak", "ground: overturning, peak"], rows)))
    rows = [[lab, info[lab]["source"], info[lab]["mass"], info[lab]["half_track"], info[lab]["height"],
             info[lab]["half_track"] / info[lab]["height"],
             "; ".join(f"{n} x {fmt(c / 1e3, 4)} kN/rad, mu {fmt(mu, 3)}" for n, c, mu in info[lab]["tyres"]),
             info[lab]["area"], info[lab]["length"], info[lab]["ground_set"], info[lab]["tower_set"],
             f"{100 * (info[lab]['roll_compliance'] - 1):+.1f} %", fmt(info[lab]["understeer"], 3),
             fmt(kmh(info[lab]["critical_speed"]), 3) if math.isfinite(info[lab]["critical_speed"]) else "-",
             ", ".join("yes" if h else "no" for h in info[lab]["driver_holds"])]
            for lab in labels]
    res.tables.append(("The types as run: total mass [kg], half track b [m], cg height H [m], the static stability "
                       "factor b/H, the tyres per axle (front; rear: tyres per wheel set x cornering stiffness per tyre, "
                       "friction coefficient), reference area [m^2] and length [m], coefficient sets (ground; passing "
                       "the tower), how much the body's roll on its springs raises a steady rolling moment, the "
                       "understeer gradient [rad s^2/m] (single-track model) and, when it oversteers, the critical "
                       "speed [km/h], and whether the preview driver settles a 1 m lane move within 0.1 m (smooth "
                       "road, still air, 20-30 s) at " + ", ".join(fmt(v) for v in kmh_speeds) + " km/h "
                       "(its gains: studies/driver_types.md)",
                       markdown_table(
                           ["vehicle type", "preset", "mass", "b", "H", "b/H", "tyres (front; rear)", "A_f", "L_v",
                            "ground set", "tower set", "roll compliance", "understeer gradient", "critical speed",
                            "driver holds a lane move"], rows)))
    _findings(res, labels, kmh_speeds, tables, first, static, info, holdable, peak)

    def column(v) -> list[float | None]:
        return [None if not math.isfinite(float(x)) else float(x) for x in np.asarray(v, dtype=float)]

    def case_summary(lab, c):
        t, f = tables[lab][c], first[lab][c]
        return {**{crit: column(t.get(f"accident_wind_speed_{crit}", [])) for crit in t["searched"]},
                "first": column(f["value"]), "first_by": f["criterion"], "cause": f["cause"],
                "without_wind": [int(x) for x in f["without_wind"]]}

    res.summary = {
        "vehicle_speeds_kmh": kmh_speeds,
        "types": {lab: {"source": info[lab]["source"],
                        **{key: case_summary(lab, c) for key, c in (("tower", TOWER), ("no_tower", NO_TOWER),
                                                                   ("ground", GROUND))},
                        "static": {k: column(v) for k, v in static[lab].items()},
                        "driver_holds": [bool(h) for h in info[lab]["driver_holds"]]} for lab in labels},
    }
    res.figures.append(StudyFigure(
        name="vehicle_types.png",
        caption="Accident wind speed of each vehicle type against its speed: passing a tower, without it, and on the "
                "open ground under a gust on the same mean wind",
        subtitle=(f"medians over {n_real[TOWER]} road realisations; every case the preview driver on its steady "
                  f"course in the mean wind; ground: a 1-cosine gust to {fmt(peak, 3)} x the mean over 2 s; dotted: "
                  f"static rollover (LTR 1, each type's ground set); mean wind speeds {fmt(start)}-{fmt(stop)} m/s "
                  "searched"),
        draw=lambda: _figure(tables, static, kmh_speeds, stop)))
    return res


def _findings(res, labels, kmh_speeds, tables, first, static, info, holdable, peak) -> None:
    """The study's checks: the baseline, the driver, the causes, the order of the types, what
    the tower adds and the hand estimates."""
    cases = (TOWER, NO_TOWER, GROUND)
    no_wind = [f"{lab} {c} {fmt(v)} km/h ({int(first[lab][c]['without_wind'][i])})" for lab in labels for c in cases
               for i, v in enumerate(kmh_speeds) if int(first[lab][c]["without_wind"][i])]
    res.findings.append(Finding(
        "no type's criterion fails without wind (the no-wind baseline of every accident, the same road and seeds)",
        not no_wind, "none" if not no_wind else "fails without wind: " + ", ".join(no_wind)))
    weak = [f"{lab} {fmt(v)} km/h" for lab in labels for v, h in zip(kmh_speeds, info[lab]["driver_holds"], strict=True)
            if not h]
    res.findings.append(Finding(
        "the preview driver settles every type on a 1 m lane move within 0.1 m at every vehicle speed (one driver "
        "description for all, its gains from each type's own response)", not weak,
        "all settle" if not weak else "not settled: " + ", ".join(weak)))
    early = []
    for lab in labels:
        for i, v in enumerate(kmh_speeds):
            got = float(_none_as_inf(first[lab][NO_TOWER]["value"])[i])
            limit = float(static[lab]["deck_demand_holdable"][i])
            if math.isfinite(limit) and got < limit:
                early.append(f"{lab} {fmt(v)} km/h: {fmt(got)} m/s < {fmt(limit)} m/s "
                             f"({first[lab][NO_TOWER]['criterion'][i]}, {first[lab][NO_TOWER]['cause'][i] or 'no loss'})")
    res.findings.append(Finding(
        f"without the tower no type has its first accident below the mean wind at which its steady tyre demand "
        f"reaches {fmt(holdable)} of mu N on an axle (where the tyres hold it, the driver does too)", not early,
        "all at or above it" if not early else "; ".join(early)))
    causes: dict[str, int] = {}
    for lab in labels:
        for c in cases:
            for cause in first[lab][c]["cause"]:
                if cause:
                    causes[cause] = causes.get(cause, 0) + 1
    res.findings.append(Finding(
        "no first accident is a loss by the driver's loop (where a type is lost first, its tyres or its roll end it)",
        "driver_loop" not in causes,
        ", ".join(f"{CAUSE_WORDS.get(k, k)}: {n} cells" for k, n in sorted(causes.items())) or "no loss is first"))
    for c in cases:
        vals = {lab: _none_as_inf(first[lab][c]["value"]) for lab in labels}
        orders = [tuple(sorted(labels, key=lambda k, i=i: vals[k][i])) for i in range(len(kmh_speeds))]
        res.findings.append(Finding(
            f"{c}, the ordering of the types by the wind speed of their first accident is the same at every vehicle "
            "speed", len(set(orders)) == 1,
            "; ".join(f"{fmt(v)} km/h: " + " < ".join(f"{k} {fmt(float(vals[k][i]))}" for k in orders[i])
                      for i, v in enumerate(kmh_speeds))))
        falling = all(bool(np.all(np.diff(vals[lab][np.isfinite(vals[lab])]) <= 1e-9)) for lab in labels)
        res.findings.append(Finding(
            f"{c}, every type's first accident comes at a lower (or equal) wind speed the faster it drives", falling,
            "; ".join(f"{lab}: " + ", ".join(fmt(float(x)) for x in vals[lab]) for lab in labels)))
    sources = {info[lab]["source"]: lab for lab in labels}
    if "two_axle_lorry" in sources and "empty_box_lorry" in sources:
        laden, empty = sources["two_axle_lorry"], sources["empty_box_lorry"]
        pairs = [(c, _none_as_inf(first[empty][c]["value"]), _none_as_inf(first[laden][c]["value"])) for c in cases]
        res.findings.append(Finding(
            "the empty box lorry has its first accident at a lower wind than the laden thesis lorry in every case and "
            "at every vehicle speed (the same body and coefficients, 3 t less mass)",
            all(bool(np.all(a < b)) for _c, a, b in pairs),
            "; ".join(f"{c}: " + ", ".join(f"{fmt(float(x))} vs {fmt(float(y))}" for x, y in zip(a, b, strict=True))
                      for c, a, b in pairs)))
    adds = {lab: (_none_as_inf(first[lab][TOWER]["value"]), _none_as_inf(first[lab][NO_TOWER]["value"]))
            for lab in labels}
    res.findings.append(Finding(
        "the tower lowers (or leaves) every type's first accident wind against the same window without it, at every "
        "vehicle speed (what the tower adds at the same wind)",
        all(bool(np.all(t <= n + 1e-9)) for t, n in adds.values()),
        "; ".join(f"{lab}: " + ", ".join(f"{fmt(float(t))} vs {fmt(float(n))}" for t, n in zip(*adds[lab], strict=True))
                  for lab in labels)))
    gov = {lab: peak * _none_as_inf(tables[lab][GROUND]["accident_wind_speed_overturning"]) for lab in labels}
    est = {lab: _none_as_inf(static[lab]["ground"]) for lab in labels}
    same_rank = all(sorted(labels, key=lambda k, i=i: gov[k][i]) == sorted(labels, key=lambda k, i=i: est[k][i])
                    for i in range(len(kmh_speeds)))
    res.findings.append(Finding(
        "on the open ground the types overturn (at the gust's peak) in the order of their static rollover estimates at "
        "every vehicle speed", same_rank,
        "; ".join(f"{fmt(v)} km/h: simulated " + ", ".join(f"{k} {fmt(float(gov[k][i]))}" for k in labels)
                  + "; static " + ", ".join(f"{k} {fmt(float(est[k][i]))}" for k in labels)
                  for i, v in enumerate(kmh_speeds))))


def _figure(tables, static, kmh_speeds, stop):
    from ...plot.sweeps import plot_accident_wind_speeds

    return plot_accident_wind_speeds(tables, static={lab: (kmh_speeds, s["ground"]) for lab, s in static.items()},
                                     top=stop)
