"""The warning table of a site (part 17: crosswind_cli.site.warnings) on fragilities given by
hand: the wind at which each speed reaches the acceptance, the actions' starts, both travel
directions, the model's range, the hours a year and the accidents a year against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from scipy.stats import norm

from crosswind_cli.site import SiteStudy
from crosswind_cli.site.warnings import warning_table
from crosswind_cli.sweep.fragility import fit_lognormal
from tests.conftest import ROOT, edited

SITE = {
    "name": "hand site",
    "case": str(ROOT / "configs" / "site_tower.yaml"),
    "road_bearing": 0.0,
    "anemometer": {"height": 10.0, "roughness_length": 0.05, "reports": "both"},
    "fleet": [{"vehicle": "two_axle_lorry", "share": 1.0, "legal_speed": "80 km/h",
               "advisory_speeds": ["60 km/h", "40 km/h"]}],
    "sectors": 4,
    "wind_speeds": [8, 11, 14, 17, 20],
    "realisations": 400,
    "acceptance": {"probability": 0.01, "confidence": "median"},
    "crossings_per_year": 1.0e6,
    "climate": {"kind": "weibull", "sectors": [{"frequency": 0.25, "shape": 2.0, "scale": 7.0},
                                                {"frequency": 0.25, "shape": 2.0, "scale": 8.0},
                                                {"frequency": 0.25, "shape": 2.2, "scale": 6.0},
                                                {"frequency": 0.25, "shape": 2.0, "scale": 9.0}]},
}

# per sector (wind from N, E, S, W; the road heads north) and speed (80, 60, 40 km/h): the
# accident fragility's median [m/s, anemometer] and beta; None: no failure at any tested wind
CURVES = {0: [None, None, None], 1: [(14.0, 0.12), (16.0, 0.12), (19.0, 0.12)],
          2: [None, None, None], 3: [(13.0, 0.10), (12.0, 0.10), (18.0, 0.10)]}


def _study(tmp_path, **changes):
    p = tmp_path / "site.yaml"
    p.write_text(yaml.safe_dump(edited(SITE, **changes)))
    return SiteStudy.from_file(p)


def _fragility(study, curves=CURVES, all_in_range=True):
    """The sweep's fragility as ``aggregate`` would give it, with exact expected counts."""
    n = study.site.realisations
    winds = np.asarray(study.site.wind_speeds, dtype=float)
    exposure = study.layout["exposure"]
    groups = []
    for s, name in enumerate(study.layout["groups"][0]):
        fail, med, bet, st = [], [], [], []
        for curve in curves[s]:
            k = np.zeros(len(winds), dtype=int) if curve is None else np.round(
                n * norm.cdf(np.log(winds / curve[0]) / curve[1])).astype(int)
            fail.append(k)
            th, be, status = fit_lognormal(winds, k, n)
            med.append(th * exposure if status == "fitted" else math.nan)  # the sweep's winds are the case's
            bet.append(be)
            st.append(status)
        groups.append({"name": name, "accident": {"failures": np.array(fail), "n": np.full((3, len(winds)), n),
                                                  "median": np.array(med), "beta": np.array(bet), "status": st}})
    if all_in_range:
        study.layout["in_range"] = [[np.ones((3, len(winds)), dtype=bool) for _ in range(4)]]
    return {"groups": groups}


def test_thresholds_starts_and_directions_follow_the_fitted_curves(tmp_path):
    study = _study(tmp_path)
    frag = _fragility(study)
    t = warning_table(study.site, study.layout, frag, tmp_path)
    z = norm.ppf(0.01)
    exposure = study.layout["exposure"]
    fitted = {(s, j): (g["accident"]["median"][j] / exposure, g["accident"]["beta"][j])
              for s, g in enumerate(frag["groups"]) for j in range(3) if g["accident"]["status"][j] == "fitted"}
    u = {key: th * math.exp(be * z) for key, (th, be) in fitted.items()}
    # the wind from the east (s = 1): forward runs meet sector 1, the backward lanes sector 3
    for j in range(3):
        assert t.speed_wind[0, 1, j] == pytest.approx(min(u[(1, j)], u[(3, j)]), rel=1e-9)
        assert t.speed_wind[0, 3, j] == pytest.approx(min(u[(1, j)], u[(3, j)]), rel=1e-9)
    # along the road (N and S): no accident anywhere, so no action in range
    assert np.all(np.isinf(t.speed_wind[0, 0])) and np.all(np.isinf(t.start[0, 0]))
    # starts: advisory 1 when the legal speed is no longer acceptable, advisory 2 when neither the
    # legal nor the first advisory speed is, closed when none is
    sw = t.speed_wind[0, 1]
    assert t.start[0, 1, 0] == pytest.approx(sw[0])
    assert t.start[0, 1, 1] == pytest.approx(max(sw[0], sw[1]))
    assert t.start[0, 1, 2] == pytest.approx(max(sw))
    # the gust thresholds are the means times the anemometer's gust factor
    assert 1.3 < t.gust_factor < 1.6


def test_hours_and_accidents_against_the_closed_forms(tmp_path):
    study = _study(tmp_path)
    frag = _fragility(study)
    t = warning_table(study.site, study.layout, frag, tmp_path)
    f = np.array([0.25] * 4)
    k = np.array([2.0, 2.0, 2.2, 2.0])
    c = np.array([7.0, 8.0, 6.0, 9.0])
    for col in range(3):
        thr = t.start[0, :, col]
        hand = float(np.sum(8766.0 * f * np.exp(-np.power(np.where(np.isinf(thr), np.inf, thr) / c, k))))
        assert t.hours_at_least[0, col] == pytest.approx(hand, rel=1e-12)
    assert t.hours_at_least[0, 0] >= t.hours_at_least[0, 1] >= t.hours_at_least[0, 2] > 0
    # accidents a year unrestricted by a direct quadrature of P(u) w(u) over each sector
    exposure = study.layout["exposure"]
    total = 0.0
    uu = np.linspace(1e-6, 80.0, 400001)
    for s in range(4):
        for s_run in (s, (s + 2) % 4):
            acc = frag["groups"][s_run]["accident"]
            if acc["status"][0] != "fitted":
                continue
            th, be = acc["median"][0] / exposure, acc["beta"][0]
            w = k[s] / c[s] * (uu / c[s]) ** (k[s] - 1) * np.exp(-((uu / c[s]) ** k[s]))
            total += 0.5 * 1.0e6 * f[s] * np.trapezoid(norm.cdf(np.log(uu / th) / be) * w, uu)
    assert t.accidents_unrestricted[0] == pytest.approx(total, rel=2e-3)
    assert 0 <= t.accidents_with_table[0] < t.accidents_unrestricted[0]


def test_the_cautious_reading_is_the_stricter_and_outside_the_model_is_left_out(tmp_path):
    (tmp_path / "m").mkdir()
    (tmp_path / "u").mkdir()
    med = _study(tmp_path / "m")
    up = _study(tmp_path / "u", acceptance__confidence="upper")
    median = warning_table(med.site, med.layout, _fragility(med), tmp_path)
    upper = warning_table(up.site, up.layout, _fragility(up), tmp_path)
    finite = np.isfinite(median.speed_wind)
    assert finite.sum() >= 6
    assert np.all(upper.speed_wind[finite] <= median.speed_wind[finite] + 1e-9)
    # the site's own ranges: a tail wind faster than the vehicle turns the relative wind past the
    # coefficient tables' 90 deg; those winds are marked and left out of the fits
    real = _study(tmp_path)
    t = warning_table(real.site, real.layout, _fragility(real, all_in_range=False), tmp_path)
    assert t.excluded[0, 0].sum() > 0  # along the road: the backward lanes' tail wind
    assert t.excluded[0, 1].sum() == 0  # across it: every tested wind inside the range
    assert t.top_in_range[0, 0, 2] < t.top_in_range[0, 0, 0] <= 20.0  # the slowest speed leaves it first


def test_a_record_climate_counts_the_hours_the_weibull_it_was_drawn_from_gives(tmp_path):
    """Two years of 10-min reports drawn from the hand site's Weibull sectors: the table's hours
    counted in the record come within sampling error of the Weibull's own."""
    rng = np.random.default_rng(11)
    n = 2 * 52596
    sector = rng.integers(0, 4, n)
    k = np.array([2.0, 2.0, 2.2, 2.0])[sector]
    c = np.array([7.0, 8.0, 6.0, 9.0])[sector]
    speed = c * rng.weibull(k)
    direction = (sector * 90.0 + rng.uniform(-44.0, 44.0, n)) % 360.0
    rows = "\n".join(f"{600 * i},{u:.3f},{d:.1f}" for i, (u, d) in enumerate(zip(speed, direction, strict=True)))
    (tmp_path / "record.csv").write_text("time,speed,direction\n" + rows + "\n")
    (tmp_path / "w").mkdir()
    weibull = _study(tmp_path / "w")
    record = _study(tmp_path, climate={"kind": "record", "path": "record.csv", "sectors": 4})
    tw = warning_table(weibull.site, weibull.layout, _fragility(weibull), tmp_path / "w")
    tr = warning_table(record.site, record.layout, _fragility(record), tmp_path)
    assert tr.meta["climate"] == "record"
    for col in range(3):
        assert tr.hours_at_least[0, col] == pytest.approx(tw.hours_at_least[0, col], rel=0.12), col


def test_an_articulated_class_takes_its_trailers_set_in_the_cases_role(tmp_path):
    """The case names its vehicle's on-deck set (``aerodynamics: {vehicle: deck}``): every class
    takes its own on-deck set there, and an articulated class its trailer's on-deck set too; a
    rigid class's trailer is null (every group sets the same keys)."""
    fleet = [{"vehicle": "two_axle_lorry", "share": 0.5, "legal_speed": "80 km/h", "advisory_speeds": ["60 km/h"]},
             {"vehicle": "articulated_empty", "share": 0.5, "legal_speed": "80 km/h",
              "advisory_speeds": ["60 km/h"]}]
    study = _study(tmp_path, fleet=fleet)
    sets = {g["name"]: g["set"] for g in study.sweep.raw["sweep"]["groups"]}
    lorry = next(v for k, v in sets.items() if k.startswith("two_axle_lorry"))
    combo = next(v for k, v in sets.items() if k.startswith("articulated_empty"))
    assert list(lorry) == list(combo)
    assert lorry["aerodynamics.vehicle"] == "deck" and lorry["aerodynamics.trailer"] is None
    assert combo["aerodynamics.vehicle"] == "tractor_deck" and combo["aerodynamics.trailer"] == "trailer_deck"
    cfg = study.sweep.with_values(combo).config
    assert cfg.vehicle.articulated and cfg.aerodynamics.trailer.name == "trailer_deck"
