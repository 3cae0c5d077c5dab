"""CI guards the thesis reproductions: every quick study (``quick: true``) is run and compared
with its committed reference summary (studies/NAME.reference.json), as `cw study check` does."""

from __future__ import annotations

import pytest
import yaml

from crosswind_cli.study.runner import check_study
from tests.conftest import STUDIES, cached_study_result

QUICK = sorted(p for p in STUDIES.glob("*.yaml") if yaml.safe_load(p.read_text()).get("quick"))


def test_there_are_quick_studies():
    assert len(QUICK) >= 8


@pytest.mark.parametrize("study", QUICK, ids=[p.stem for p in QUICK])
def test_quick_study_matches_its_reference(study):
    problems = check_study(study, result=cached_study_result(study, jobs=2))
    assert not problems, "\n".join(problems)
