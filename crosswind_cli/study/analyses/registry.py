"""The registry of the thesis reproduction analyses: ``@analysis(name)`` registers a
function that a study file names in its ``analysis:`` key (``study.runner``)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from ...config.models import CaseConfig
from ..report import StudyResult

Analysis = Callable[[CaseConfig, dict[str, Any], dict[str, Any], Path, int], StudyResult]
ANALYSES: dict[str, Analysis] = {}


def analysis(name: str):
    def register(func: Analysis) -> Analysis:
        ANALYSES[name] = func
        return func

    return register
