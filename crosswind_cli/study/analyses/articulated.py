"""The articulated-lorry study (part 18, issue 27): the accident wind speed of the laden and the
empty tractor-semitrailer beside the rigid lorry, passing a tower by the practical method of
8.6.3, in the same window without it and on the open ground under a gust on the same mean wind
(the vehicle-types study's three cases, :mod:`~crosswind_cli.study.analyses.vehicle_types`), with
a hand estimate of each combination's static rollover wind speed: its trailer alone on its own
axles (no help from the fifth wheel) and the whole combination as one rigid body on all its
wheels (docs/articulated.md, "Criteria").

Every type starts from rest in still air, the mean wind ramped in (the articulated lorry's
steady course in the wind is not solved yet, so the rigid types start the same way here).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...aerodynamics.coefficients import evaluate_coefficients
from ...case import Case
from ...config.units import kmh
from ...constants import GRAVITY
from ...errors import ConfigError
from ..report import Finding, StudyResult, fmt, markdown_table
from .registry import analysis
from .vehicle_types import (
    CRITERION_WORDS,
    GROUND,
    NO_TOWER,
    TOWER,
    _none_as_inf,
    first_accident_rows,
    lowest_wind,
    static_wind,
    study_types,
    type_case,
    type_tables,
)


def unit_roll_moment(unit, coef, wind: float, speed: float, rho: float) -> tuple[float, float]:
    """A unit's aerodynamic rolling moment about the road's centre line under it, downwind
    positive [N m], and its lift [N], standing in a steady crosswind ``wind`` normal to the road
    [m/s] at the vehicle speed ``speed`` [m/s]: the rolling moment of its coefficients about
    their moment point plus the side force times that point's height above the road.

    References
    ----------
    Thesis 4.38-4.43 (relative wind, quasi-steady loads).
    """
    yaw = math.atan2(wind, speed)
    c = evaluate_coefficients(coef, math.degrees(yaw) if coef.yaw_unit == "deg" else yaw)
    q = 0.5 * rho * (wind * wind + speed * speed) * unit.reference_area
    height = unit.moment_point_height if unit.moment_point_height is not None else unit.cg_height
    roll = -q * unit.reference_length * float(c["R_odd"])  # C_R < 0 rolls downwind
    return roll + q * float(c["S_odd"]) * height, q * float(c["L"])


def combination_static_ltr(ap, sets: dict, wind: float, speed: float, rho: float) -> tuple[float, float]:
    """The load transfer ratio of an articulated lorry standing in a steady crosswind, by hand:
    its trailer alone (its rolling moment over its own axles' loads times their half tracks, the
    fifth wheel taking none of it) and the whole combination as one rigid body (both units'
    moments over all the axles' resisting moments); each unit's lift off its axles in proportion
    to their loads [-].

    Parameters
    ----------
    ap : ArticulatedParameters
        The combination.
    sets : dict
        Its coefficient sets ``tractor``, ``trailer``.
    wind, speed : float
        Crosswind normal to the road and vehicle speed [m/s].
    rho : float
        Air density [kg/m^3].
    """
    from ...vehicle.articulated.model import unit_static_loads

    _, front, rear, trailer = unit_static_loads(ap)
    sprung = [front, rear, *trailer]
    axles = [*ap.tractor.axles, *ap.trailer.axles]
    loads = [s + 2.0 * a.wheel_mass * GRAVITY for s, a in zip(sprung, axles, strict=True)]
    n1 = len(ap.tractor.axles)
    m1, l1 = unit_roll_moment(ap.tractor, sets["tractor"], wind, speed, rho)
    m2, l2 = unit_roll_moment(ap.trailer, sets["trailer"], wind, speed, rho)

    def resisting(idx, lift):
        total = sum(loads[i] for i in idx)
        return sum(axles[i].half_track * loads[i] * (1.0 - lift / total) for i in idx)

    tractor_idx, trailer_idx = list(range(n1)), list(range(n1, len(axles)))
    alone = m2 / resisting(trailer_idx, l2)
    whole = (m1 + m2) / (resisting(tractor_idx, l1) + resisting(trailer_idx, l2))
    return alone, whole


def case_static_wind(cfg, speed: float, rho: float, ltr: float = 1.0, which: int = 1) -> float:
    """The static rollover wind speed [m/s] by hand of a case's vehicle at ``speed`` [m/s], on the
    case's own sets (``aerodynamics.vehicle``, and ``trailer`` for an articulated lorry): a rigid
    vehicle's :func:`~crosswind_cli.study.analyses.vehicle_types.static_wind`; an articulated
    lorry's :func:`combination_static_ltr` (``which`` 0: the trailer alone, 1: the whole
    combination, one rigid body as the rigid vehicle's estimate) reaching ``ltr``."""
    vehicle, aero = cfg.vehicle, cfg.aerodynamics
    if not vehicle.articulated:
        return static_wind(vehicle.parameters, aero.vehicle, speed, rho, ltr=ltr)
    sets = {"tractor": aero.vehicle, "trailer": aero.trailer}
    return lowest_wind(lambda w: combination_static_ltr(vehicle.parameters, sets, w, speed, rho)[which], ltr)


def _hand_winds(case: Case, ground_case: Case, speeds: list[float], rho: float, ltr: float) -> dict[str, list[float]]:
    """Per vehicle speed the static rollover wind speeds [m/s] by hand (LTR 1 and the threshold):
    a rigid type's (:func:`~crosswind_cli.study.analyses.vehicle_types.static_wind`) as both; a
    combination's trailer alone and whole."""
    vehicle = case.config.vehicle
    aero = ground_case.config.aerodynamics
    if not vehicle.articulated:
        p = vehicle.parameters
        one = [static_wind(p, aero.vehicle, v, rho) for v in speeds]
        return {"alone": one, "whole": one, "alone_threshold": [static_wind(p, aero.vehicle, v, rho, ltr=ltr)
                                                                 for v in speeds]}
    ap, sets = vehicle.parameters, {"tractor": aero.vehicle, "trailer": aero.trailer}

    def wind_at(v, which, level):
        return lowest_wind(lambda w: combination_static_ltr(ap, sets, w, v, rho)[which], level)

    return {"alone": [wind_at(v, 0, 1.0) for v in speeds], "whole": [wind_at(v, 1, 1.0) for v in speeds],
            "alone_threshold": [wind_at(v, 0, ltr) for v in speeds]}


def _quantity(critical: dict) -> str:
    """The searched quantity's name in a critical table's keys (``<q>_<criterion>``)."""
    from ...presentation.tables import critical_quantity

    return critical_quantity(critical)[1]


@analysis("articulated_lorry")
def articulated_study(base: Case, thesis: dict, jobs: int | None) -> StudyResult:
    """Accident wind speeds of the articulated lorries beside the rigid lorry, in the
    vehicle-types study's three cases, against the hand estimates of their static rollover."""
    from ...presentation.tables import first_accident
    from ...sweep.kinds import critical_axes

    sweep = base.config.sweep
    comps = {c.group: c for c in sweep.comparisons} if sweep is not None else {}
    if sweep is None or sweep.kind != "critical" or {"critical_ground", "critical_no_tower"} - set(comps):
        raise ConfigError(f"{base.where}: sweep: the articulated-lorry study is the vehicle-types study's critical "
                          "sweep (sweep.search) with the comparisons critical_no_tower and critical_ground")
    types = study_types(thesis, base.config.vehicle.source)
    start = float(critical_axes(base.config, base.where)[1][0])
    rho = float(base.config.wind.air_density)
    cases = (TOWER, NO_TOWER, GROUND)
    tables: dict[str, dict[str, dict[str, Any]]] = {}
    hand: dict[str, dict[str, list[float]]] = {}
    for source, label in types:
        case = type_case(base, source)
        out, tables[label] = type_tables(case, jobs)
        ground_case = case.with_values(dict(comps["critical_ground"].set), f"study ({source}, ground)")
        speeds = [float(v) for v in out.critical["outer_values"]]
        hand[label] = _hand_winds(case, ground_case, speeds, rho, float(case.config.assessment.thresholds.ltr))
    labels = list(tables)
    kmh_speeds = [kmh(float(v)) for v in tables[labels[0]][TOWER]["outer_values"]]
    n_real = {c: int(tables[labels[0]][c]["realisations"]) for c in cases}
    first = {lab: {c: first_accident(tables[lab][c]) for c in cases} for lab in labels}
    res = StudyResult()

    rows = first_accident_rows(labels, kmh_speeds, first, n_real, start)
    res.tables.append((
        f"Accident mean wind speed [m/s] of the first accident (any criterion, jack-knife included, or the vehicle "
        f"lost before the window): median over {n_real[TOWER]} road realisations and their 0.1-0.9 band, the "
        "criterion first in most realisations and why those were lost. An articulated lorry's overturning and "
        "axle overturning are its units' (the tractor's or the trailer's load transfer past the threshold)",
        markdown_table(["vehicle", "vehicle speed [km/h]", "tower [m/s]", "tower: first by", "no tower [m/s]",
                        "no tower: first by", "ground [m/s]", "ground: first by"], rows)))

    crits = list(sweep.criteria)
    gust = base.with_values(dict(comps["critical_ground"].set), f"{base.where} (ground)").config.wind.gust
    peak = 1.0 + (float(gust.mean_fraction) if gust is not None and gust.mean_fraction is not None else 0.0)
    rows = []
    for lab in labels:
        crit_table = tables[lab][GROUND]
        key = _quantity(crit_table)
        for i, v in enumerate(kmh_speeds):
            cells = [fmt(float(np.asarray(crit_table[f"{key}_{c}"], dtype=float)[i]), 3) for c in crits]
            h = hand[lab]
            rows.append([lab, fmt(v), *cells, fmt(h["alone_threshold"][i], 3), fmt(h["alone"][i], 3),
                         fmt(h["whole"][i], 3)])
    res.tables.append((
        f"On the open ground, the median accident mean wind speed [m/s] by each criterion (the gust peaks at "
        f"{fmt(peak, 3)} times it), beside the static rollover wind speed by hand (ground sets, the wind normal "
        "to the road): the trailer alone at the threshold LTR and at 1, and the whole combination at 1 (a rigid type's own estimate "
        "in all three)",
        markdown_table(["vehicle", "vehicle speed [km/h]", *[CRITERION_WORDS.get(c, c) for c in crits],
                        "hand: trailer alone, LTR thr.", "hand: trailer alone", "hand: whole"], rows)))

    _findings(res, labels, kmh_speeds, tables, first, hand, types, peak)
    res.summary = {"types": [s for s, _ in types], "vehicle_speeds_kmh": kmh_speeds,
                   "first_accident": {lab: {c: [None if math.isnan(x) else float(x) for x in first[lab][c]["value"]]
                                            for c in cases} for lab in labels},
                   "hand_rollover": {lab: hand[lab] for lab in labels}}
    return res


def _findings(res, labels, kmh_speeds, tables, first, hand, types, peak: float) -> None:
    """The study's checks: the no-wind baseline, the empty combination first, the overturning
    against the hand bracket and jack-knife never first in lane keeping."""
    cases = (TOWER, NO_TOWER, GROUND)
    no_wind = [f"{lab} {c} {fmt(v)} km/h ({int(first[lab][c]['without_wind'][i])})" for lab in labels for c in cases
               for i, v in enumerate(kmh_speeds) if int(first[lab][c]["without_wind"][i])]
    res.findings.append(Finding(
        "no vehicle's criterion fails without wind (the no-wind baseline of every accident, the same road and seeds)",
        not no_wind, "none" if not no_wind else "fails without wind: " + ", ".join(no_wind)))
    by_source = {s: lab for s, lab in types}
    if "articulated_laden" in by_source and "articulated_empty" in by_source:
        laden, empty = by_source["articulated_laden"], by_source["articulated_empty"]
        worse = []
        for c in cases:
            a, b = _none_as_inf(first[empty][c]["value"]), _none_as_inf(first[laden][c]["value"])
            worse += [f"{c} {fmt(v)} km/h: empty {fmt(x)} vs laden {fmt(y)}" for v, x, y in zip(kmh_speeds, a, b,
                                                                                               strict=True) if x > y]
        res.findings.append(Finding(
            "the empty combination has its first accident at a lower (or equal) wind than the laden one in every case "
            "and at every speed (operators single out the empty articulated lorry)", not worse,
            "at or below everywhere" if not worse else "; ".join(worse)))
    outside = []
    for lab in labels:
        table = tables[lab][GROUND]
        key = _quantity(table)
        got = np.asarray(table[f"{key}_overturning"], dtype=float)
        for i, v in enumerate(kmh_speeds):
            lo, hi = hand[lab]["alone_threshold"][i], hand[lab]["whole"][i]
            x = got[i] * peak
            if not math.isnan(x) and not (0.9 * lo <= x <= 1.15 * hi):
                outside.append(f"{lab} {fmt(v)} km/h: peak {fmt(x)} m/s, hand {fmt(lo)}-{fmt(hi)} m/s")
    res.findings.append(Finding(
        "on the open ground every vehicle overturns (at the gust's peak) within its hand bracket, from 10 % below "
        "its trailer alone at the threshold LTR to 15 % above the whole body's rollover (a rigid type: its own "
        "estimate)", not outside, "all inside" if not outside else "; ".join(outside)))
    jack = [f"{lab} {c} {fmt(v)} km/h" for lab in labels for c in cases for i, v in enumerate(kmh_speeds)
            if first[lab][c]["criterion"][i] == "jackknife"]
    res.findings.append(Finding(
        "no combination jack-knifes first: in lane keeping the articulation stays small, the units' roll or course "
        "ends them first", not jack, "never first" if not jack else "first in: " + ", ".join(jack)))
