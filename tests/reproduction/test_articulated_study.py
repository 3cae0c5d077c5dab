"""The articulated-lorry study's analysis (part 18; studies/articulated_lorry.yaml runs it in
full with `make studies-all`, about 5 minutes) on a small version of its sweep: one vehicle
speed, two realisations, a coarse search, the rigid lorry and the empty combination; and its hand
estimates of the combination's static rollover against their closed forms."""

from __future__ import annotations

import math

import pytest
import yaml

from crosswind_cli import Case
from crosswind_cli.constants import GRAVITY
from crosswind_cli.study.analyses import ANALYSES
from crosswind_cli.study.analyses.articulated import combination_static_ltr, unit_roll_moment
from crosswind_cli.study.runner import load_study
from crosswind_cli.vehicle.articulated.model import articulated_preset, unit_static_loads
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    study = yaml.safe_load((ROOT / "studies" / "articulated_lorry.yaml").read_text())
    sweep = study["config"]["sweep"]
    sweep["outer"]["values"] = ["80 km/h"]
    sweep["realisations"] = 2
    sweep["search"] = {"path": "wind.mean_speed", "range": {"start": 5.0, "stop": 45.0, "step": 10.0},
                       "resolution": 1.0}
    study["thesis"]["types"] = ["two_axle_lorry", "articulated_empty"]
    path = tmp_path_factory.mktemp("study") / "articulated_study.yaml"
    path.write_text(yaml.safe_dump(study))
    spec, case = load_study(path)
    return ANALYSES[spec["analysis"]](case, spec["thesis"], 2)


def test_the_tables_findings_and_summary(result):
    assert len(result.tables) == 2
    first, by_criterion = (t for _, t in result.tables)
    assert "articulated empty" in first and "two axle lorry" in first
    assert "jack-knife" in by_criterion
    statements = [f.statement for f in result.findings]
    assert any("no-wind baseline" in s for s in statements) and any("jack-knifes first" in s for s in statements)
    s = result.summary
    assert s["types"] == ["two_axle_lorry", "articulated_empty"] and s["vehicle_speeds_kmh"] == [80.0]
    hand = s["hand_rollover"]["articulated empty"]
    # the trailer alone goes before the whole combination, and at LTR 0.9 before LTR 1
    assert hand["alone_threshold"][0] < hand["alone"][0] < hand["whole"][0]
    rigid = s["hand_rollover"]["two axle lorry"]
    assert rigid["alone"] == rigid["whole"]  # a rigid type's own estimate in both
    # the empty combination's first accident on the ground is no later than the laden lorry's
    ground = s["first_accident"]
    assert ground["articulated empty"]["on the open ground"][0] <= ground["two axle lorry"]["on the open ground"][0]


def test_the_hand_estimate_is_its_closed_form():
    """combination_static_ltr by hand: the trailer's rolling moment (its side force at mid-height
    of the 4 m box, about the road: the derived set's C_R) over its axles' loads times their
    half-track, the lift taken off."""
    ap, sets = articulated_preset("articulated_empty")
    wind, speed, rho = 15.0, 80 / 3.6, 1.225
    alone, whole = combination_static_ltr(ap, sets, wind, speed, rho)
    m2, l2 = unit_roll_moment(ap.trailer, sets["trailer"], wind, speed, rho)
    _, _, _, trailer = unit_static_loads(ap)
    loads = [s + 2 * a.wheel_mass * GRAVITY for s, a in zip(trailer, ap.trailer.axles, strict=True)]
    b = ap.trailer.axles[0].half_track  # the same on every trailer axle
    assert alone == pytest.approx(m2 / (b * (sum(loads) - l2)), rel=1e-12)
    assert 0 < alone and alone > whole  # the tractor's weight helps the whole body
    # the rolling moment about the road: the side force at the box's mid-height (2.0 m)
    cfg = Case.from_dict({"vehicle": {"source": "articulated_empty"}}).config
    from crosswind_cli.aerodynamics.coefficients import evaluate_coefficients

    yaw = math.degrees(math.atan2(wind, speed))
    c = evaluate_coefficients(cfg.aerodynamics.trailer, yaw)
    side = 0.5 * rho * (wind**2 + speed**2) * ap.trailer.reference_area * float(c["S_odd"])
    assert m2 == pytest.approx(side * 2.0, rel=1e-3)
