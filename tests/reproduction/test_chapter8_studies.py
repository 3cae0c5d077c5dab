"""Reproduction of the thesis's chapter 8 (the tower studies in studies/). Findings the
notes report as NOT reproduced are not asserted."""

from __future__ import annotations

import pytest

from tests.conftest import STUDIES
from tests.conftest import cached_study_result as study_result
from tests.reproduction.test_chapter4_studies import _comparison, _finding


def test_tower_accident_speed_figure_8_28():
    r = study_result(STUDIES / "tower_accident_speed.yaml", jobs=2)
    for start in ("passing a tower, course deviation comes before overturning",
                  "the course-deviation accident speed is a speed within the range",
                  "the tower changes the course-deviation column",
                  "on the open ground overturning comes before course deviation",
                  "passing the tower the first overturning, course deviation or loss of the lorry comes at or below"):
        f = _finding(r, start)
        assert f.holds, (f.statement, f.evidence)
    # counting the axle and wheel criteria too the note says where "tower below ground" no longer holds
    # (the ground's axle overturning under the sudden gust); not asserted
    # at 25 and 30 m/s the thesis's driver loses the lorry before the tower at every speed
    assert r.summary["tower"]["lost"][3:] == [20.0, 20.0]
    assert r.summary["tower"]["course_deviation"][1] > 20.0


def test_tower_passage():
    r = study_result(STUDIES / "tower_passage.yaml")
    # thesis 8.6: the left tower's centre at 27.981 s, the right one's at 58.941 s
    assert _comparison(r, "time the cg passes the left tower").cw == pytest.approx(27.981, rel=1e-3)
    assert _comparison(r, "time the cg passes the right tower").cw == pytest.approx(58.941, rel=1e-3)
    for start in ("LTR_v stays below 0.9", "steady wind: neglecting the tower's varying coefficients underestimates "
                  "the lateral", "steady wind: roll and steer peak", "the bridge's motion has an insignificant effect"):
        f = _finding(r, start)
        assert f.holds, f.evidence
    assert r.summary["methods_difference"] < 0.15
