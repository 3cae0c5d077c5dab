"""A site's wind-warning table beside the operating rules of real bridges (part 17; the fragility
of thesis 9.2, recommendation 4, on the practical method of 8.6.3): the study
``studies/site_warnings.yaml``.

The site (``thesis.site``, a site file) runs on the study's own config (its case). cw's table in
both readings (the site's cautious one and the fitted curve), then four published rules applied
to the same anemometer and climate (their numbers in the study's ``thesis.rules``, with sources):

* ``uk_gust``: gust thresholds [kn] for signs, a leeward-lane closure and closure to high-sided
  vehicles (a 3-s gust taken as the expected largest in the 10 min: mean = gust / G(3 s, 10 min));
* ``us_sustained``: sustained-wind bands [mph] (a 2-min mean: the 10-min mean = U_2 / G(2 min, 10
  min)): an advisory speed, escorts, closure to high-profile vehicles, closure to all;
* ``danish_mean``: a 10-min mean [m/s] above which wind-sensitive vehicles are banned, and one
  closing to all;
* ``calculator``: the crosswind component of the anemometer's mean against each class's static
  overturning wind with the rule's moment safety factor (``moment_factor``: the wind at which
  factor x the aerodynamic rolling moment equals the restoring one, cw's static moment balance
  standing in for the calculator's wind-tunnel curves), the advisory speed the fastest of the
  class's speeds still below it.

For each rule and class: the anemometer mean from which the class is restricted and closed per
sector, the hours a year of each in the site's climate, and cw's accident probability per
crossing at the rule's closure wind in the crosswind sector.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import norm

from ...case import Case
from ...config.units import kmh
from ..report import Finding, StudyResult, fmt, markdown_table
from .articulated import case_static_wind
from .registry import analysis

KNOT = 0.514444
"""One knot [m/s]."""

MPH = 0.44704
"""One mile per hour [m/s]."""


def _hours(climate, thresholds) -> float:
    """Hours a year with the anemometer's mean at or above each sector's threshold [h]."""
    thr = np.where(np.isnan(np.asarray(thresholds, dtype=float)), np.inf, thresholds)
    return float(np.sum(climate.hours_above(thr)))


def rule_thresholds(name: str, rule: dict[str, Any], vehicle: str, groups: dict[str, list[str]], m: int,
                    g3: float, g120: float, calculator_winds=None, crosswind=None) -> tuple[np.ndarray, np.ndarray]:
    """A rule's first restriction and its closure for one class, as the anemometer's 10-min mean
    per sector [m/s] (inf: never).

    Parameters
    ----------
    name : str
        uk_gust, us_sustained, danish_mean or calculator.
    rule : dict
        Its numbers (the study's ``thesis.rules``).
    vehicle : str
        The class.
    groups : dict
        ``high_sided`` and ``wind_sensitive``: the classes each rule's words name.
    m : int
        Sectors.
    g3, g120 : float
        The anemometer's gust factors G(3 s, 10 min) and G(2 min, 10 min) [-].
    calculator_winds : (float, float), optional
        For the calculator: the class's static wind with the moment factor at its legal and at
        its slowest speed [m/s].
    crosswind : ndarray (m,), optional
        |sin| of each sector's angle to the road [-] (the calculator's crosswind component).
    """
    inf = np.full(m, np.inf)
    high = vehicle in groups["high_sided"]
    sensitive = vehicle in groups["wind_sensitive"]
    if name == "uk_gust":
        first = np.full(m, rule["signs_kn"] * KNOT / g3)
        closed = np.full(m, rule["closed_high_sided_kn"] * KNOT / g3) if high else inf
        return first, closed
    if name == "us_sustained":
        first = np.full(m, (rule["advisory_mph"] if high else rule["closed_all_mph"]) * MPH / g120)
        closed = np.full(m, (rule["closed_high_profile_mph"] if high else rule["closed_all_mph"]) * MPH / g120)
        return first, closed
    if name == "danish_mean":
        closed = np.full(m, rule["ban_wind_sensitive"] if sensitive else rule["closed_all"])
        return closed.copy(), closed
    if name == "calculator":
        w_legal, w_slow = calculator_winds
        with np.errstate(divide="ignore"):
            first = np.where(crosswind > 1e-9, w_legal / np.maximum(crosswind, 1e-300), np.inf)
            closed = np.where(crosswind > 1e-9, w_slow / np.maximum(crosswind, 1e-300), np.inf)
        return first, closed
    raise ValueError(f"unknown rule {name!r}")


def _probability(frag_groups: dict[str, Any], names: list[str], s: int, u: float, exposure: float,
                 j: int = 0) -> float:
    """cw's accident probability per crossing at the class's ``j``-th speed (0: legal) and
    anemometer mean ``u`` in sector ``s`` (the worse travel direction; the fitted lognormal; 0 / 1
    where none / all failed)."""
    m = len(names)
    out = 0.0
    for s_run in (s, (s + m // 2) % m):
        acc = frag_groups[names[s_run]]["accident"]
        st = acc["status"][j]
        if st == "fitted":
            p = float(norm.cdf(math.log(u / (acc["median"][j] / exposure)) / acc["beta"][j]))
        else:
            p = 0.0 if st == "no_failures" else 1.0
        out = max(out, p)
    return out


@analysis("site_warnings")
def site_warnings_study(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    """cw's warning table of the site beside the four rules (module docstring)."""
    from ...presentation.warnings import table_arrays, warnings_text
    from ...site import SiteStudy, warning_table
    from ...wind.gust_factor import gust_factor

    site_path = Path(base.base_dir or ".") / thesis["site"]
    study = SiteStudy.from_file(site_path, case=base)
    site, layout = study.site, study.layout
    outcome = study.sweep.sweep(jobs=jobs)
    frag = outcome.fragility
    cautious = study.warnings(frag)
    fitted_site = site.model_copy(update={"acceptance": site.acceptance.model_copy(update={"confidence": "median"})})
    fitted = warning_table(fitted_site, layout, frag, site_path.parent)
    res = StudyResult()
    res.tables.append((f"cw's table ({site.acceptance.confidence} reading; `cw warnings {thesis['site']}` prints "
                       "the same)", "```\n" + warnings_text(*table_arrays(cautious)) + "\n```"))

    from ...site.warnings import site_climate

    climate, _ = site_climate(site, site_path.parent)
    centres = np.asarray(layout["centres"])
    m = len(centres)
    crosswind = np.abs(np.sin(np.radians(centres - site.road_bearing)))
    cross = int(np.argmax(crosswind))  # the sector most across the road
    exposure = layout["exposure"]
    groups_by_name = {t["name"]: t for t in frag["groups"]}
    # the anemometer's 10-min mean -> the mean wind where the vehicle meets it
    cfg = study.sweep.config
    to_vehicle = exposure * cfg.wind.speed_factor(cfg.wind_height)
    # the rules' anemometers stand on their bridges, at the deck (thesis.rules_at: deck), or at
    # the site's mast (mast): their winds reach the site's mast by 1 / to_vehicle, their gusts
    # and sustained winds are converted to 10-min means at their own height
    at_deck = thesis.get("rules_at", "deck") == "deck"
    z_rule = cfg.wind_height if at_deck else site.anemometer.height
    z0_rule = float(cfg.wind.roughness_length) if at_deck else site.anemometer.roughness_length
    g3 = gust_factor(site.anemometer.gust_time, site.anemometer.mean_time, z_rule, z0_rule, 15.0)
    g120 = gust_factor(120.0, site.anemometer.mean_time, z_rule, z0_rule, 15.0)
    to_mast = 1.0 / to_vehicle if at_deck else 1.0
    rules = thesis["rules"]
    words = {"high_sided": list(thesis["high_sided"]), "wind_sensitive": list(thesis["wind_sensitive"])}
    rho = cfg.wind.air_density

    rows_hours, rows_thr, rows_p, rows_static = [], [], [], []
    summary: dict[str, Any] = {"gust_factor_3s": g3, "gust_factor_2min": g120, "to_vehicle": to_vehicle,
                               "rules_at_deck": at_deck, "classes": {}}
    n_a = cautious.speeds.shape[1]
    for c, vehicle in enumerate(layout["classes"]):
        speeds = [v for v in cautious.speeds[c] if np.isfinite(v)]
        group_case = study.sweep.with_values(frag["groups"][c * m]["set"]).config
        factor = float(rules["calculator"]["moment_factor"])
        # (an articulated lorry's: the whole combination as one rigid body, as the calculator's)
        w_legal = case_static_wind(group_case, speeds[0], rho, ltr=1.0 / factor)
        w_slow = case_static_wind(group_case, speeds[-1], rho, ltr=1.0 / factor)
        w_static = case_static_wind(group_case, speeds[0], rho)
        entry: dict[str, Any] = {}
        hours_row = [vehicle]
        thr_row = [vehicle]
        p_row = [vehicle]
        for label, table in (("cw cautious", cautious), ("cw fitted", fitted)):
            first, closed = table.start[c, :, 0], table.start[c, :, n_a - 1]
            entry[label] = {"first_hours": _hours(climate, first), "closed_hours": _hours(climate, closed),
                            "closed_cross": float(closed[cross]), "first_cross": float(first[cross])}
            hours_row.append(f"{entry[label]['first_hours']:.0f} / {entry[label]['closed_hours']:.0f}")
            thr_row.append(f"{fmt(float(first[cross]), 3)} / {fmt(float(closed[cross]), 3)}")
        for name in ("uk_gust", "us_sustained", "danish_mean", "calculator"):
            # (the calculator reads its anemometer as the wind on the vehicle: its static winds as they are)
            first, closed = rule_thresholds(name, rules[name], vehicle, words, m, g3, g120,
                                            calculator_winds=(w_legal, w_slow), crosswind=crosswind)
            first, closed = first * to_mast, closed * to_mast  # the rule's wind as the site mast's mean
            entry[name] = {"first_hours": _hours(climate, first), "closed_hours": _hours(climate, closed),
                           "closed_cross": float(closed[cross]), "first_cross": float(first[cross])}
            hours_row.append(f"{entry[name]['first_hours']:.0f} / {entry[name]['closed_hours']:.0f}")
            thr_row.append(f"{fmt(float(first[cross]), 3)} / {fmt(float(closed[cross]), 3)}")
            u = float(closed[cross])
            if math.isinf(u):
                p_row.append("never closed")
            else:
                ps = [_probability(groups_by_name, layout["groups"][c], cross, u, exposure, j)
                      for j in (0, min(1, len(speeds) - 1))]
                p_row.append(f"{ps[0]:.2g} / {ps[1]:.2g} at {u:.1f}")
        rows_hours.append(hours_row)
        rows_thr.append(thr_row)
        rows_p.append(p_row)
        rows_static.append([vehicle, f"{kmh(speeds[0]):.0f}", w_static, w_static / to_vehicle, w_legal,
                            entry["cw fitted"]["closed_cross"], entry["cw cautious"]["closed_cross"]])
        entry["static_rollover_anemometer"] = w_static / to_vehicle
        entry["calculator_legal"] = w_legal
        entry["accidents_unrestricted"] = float(cautious.accidents_unrestricted[c])
        entry["accidents_with_table"] = float(cautious.accidents_with_table[c])
        entry["accidents_with_fitted_table"] = float(fitted.accidents_with_table[c])
        summary["classes"][vehicle] = entry
    heads = ["class", "cw cautious", "cw fitted", "UK gust", "US sustained", "Danish mean", "calculator 2:1"]
    res.tables.append(("Hours a year each table restricts / closes the bridge to each class (the example climate; "
                       "restricted: the first action of the rule or table, an advisory speed or a lane)",
                       markdown_table(heads, rows_hours)))
    where = (f"the rules' anemometers on the bridge at the deck's {cfg.wind_height:g} m, their winds carried to the "
             f"site's mast by 1/{to_vehicle:.3f}, gusts by G(3 s, 10 min) = {g3:.3f} and 2-min sustained winds by "
             f"G(2 min, 10 min) = {g120:.3f} at that height" if at_deck else "the rules read at the site's mast")
    res.tables.append((f"The site mast's 10-min mean [m/s] from which each restricts / closes each class, wind from "
                       f"{centres[cross]:g} deg (across the road); 'none in range': never; {where}",
                       markdown_table(heads, rows_thr)))
    res.tables.append(("cw's accident probability per crossing at the legal / the first advisory speed at each "
                       f"rule's closure wind [site mast, m/s] (from {centres[cross]:g} deg, the worse direction, the "
                       "fitted curve)",
                       markdown_table(["class", "UK gust", "US sustained", "Danish mean", "calculator 2:1"], rows_p)))
    res.tables.append((f"Hand estimates at the legal speed: the static rollover wind (rigid vehicle, m g b = the "
                       f"aerodynamic rolling moment, its own coefficient set) where the vehicle meets it and as the "
                       f"anemometer's mean (x 1/{to_vehicle:.3f}: exposure and profile), the calculator's 2:1 wind as "
                       "its anemometer reads it (the vehicle's wind), beside cw's closure (fitted and cautious) across "
                       "the road",
                       markdown_table(["class", "legal [km/h]", "static rollover at the vehicle [m/s]",
                                       "as anemometer mean [m/s]", "2:1 wind [m/s]",
                                       "cw closure, fitted [m/s]", "cw closure, cautious [m/s]"], rows_static)))
    # findings
    winds = np.asarray(site.wind_speeds, dtype=float)
    quiet = all(int(g["accident"]["failures"][0][0]) == 0 for g in frag["groups"])
    res.findings.append(Finding(f"no class has an accident at the lowest tested wind ({winds[0]:g} m/s) at its legal "
                                "speed in any sector (the criteria are quiet without a strong wind)", quiet,
                                "failures at the lowest wind: " + ", ".join(
                                    f"{g['name']} {int(g['accident']['failures'][0][0])}" for g in frag["groups"]
                                    if int(g["accident"]["failures"][0][0]))
                                if not quiet else "0 in every group"))
    along = [s for s in range(m) if crosswind[s] < 1e-9]
    no_close = all(np.isinf(cautious.start[c, s, n_a - 1]) for c in range(len(layout["classes"])) for s in along)
    res.findings.append(Finding("with the wind along the road no class needs closing within the tested winds and the "
                                "model's range", no_close, "closure along the road: " + ", ".join(
                                    f"{v} {fmt(float(cautious.start[c, s, n_a - 1]), 3)}"
                                    for c, v in enumerate(layout["classes"]) for s in along)))
    finite = np.isfinite(fitted.speed_wind)
    stricter = bool(np.all(cautious.speed_wind[finite] <= fitted.speed_wind[finite] + 1e-9))
    res.findings.append(Finding("the cautious reading is nowhere less strict than the fitted curve", stricter,
                                f"{int(finite.sum())} speed thresholds compared"))
    classes = list(layout["classes"])
    if "two_axle_lorry" in classes and "empty_box_lorry" in classes:
        laden = summary["classes"]["two_axle_lorry"]["cw fitted"]["closed_cross"]
        empty = summary["classes"]["empty_box_lorry"]["cw fitted"]["closed_cross"]
        res.findings.append(Finding("the empty box lorry is closed at a lower crosswind than the laden one (the same "
                                    "body, 3000 kg lighter)", empty < laden,
                                    f"closure across the road (fitted): empty {fmt(empty, 3)} m/s, laden "
                                    f"{fmt(laden, 3)} m/s"))
        static = summary["classes"]["two_axle_lorry"]["static_rollover_anemometer"]
        res.findings.append(Finding("the laden lorry's dynamic closure lies below its static rollover wind (the "
                                    "turbulence, the driver and the tower add to the mean wind's load)",
                                    laden < static, f"closure {fmt(laden, 3)} m/s against static rollover "
                                    f"{fmt(static, 3)} m/s (anemometer means)"))
    fewer = all(cautious.accidents_with_table[c] < cautious.accidents_unrestricted[c] for c in range(len(classes)))
    res.findings.append(Finding("the table in force leaves fewer accidents a year than unrestricted traffic, for every "
                                "class", fewer, ", ".join(f"{v}: {cautious.accidents_unrestricted[c]:.3g} -> "
                                                          f"{cautious.accidents_with_table[c]:.3g}"
                                                          for c, v in enumerate(classes))))
    summary["closure_cautious"] = cautious.start[:, :, n_a - 1].tolist()
    summary["closure_fitted"] = fitted.start[:, :, n_a - 1].tolist()
    summary["hours_at_least_cautious"] = cautious.hours_at_least.tolist()
    summary["points"] = len(outcome.points)
    res.summary = summary
    return res
