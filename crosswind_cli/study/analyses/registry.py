"""The registry of the thesis reproduction analyses: ``@analysis(name)`` registers a
function that a study file names in its ``analysis:`` key (``study.runner``).

An analysis is called as ``func(base, thesis, jobs)``: the study's base case (a
:class:`~crosswind_cli.case.Case`; its variants are ``base.with_values({...})``), the study's
``thesis:`` block of reported values, and the parallel workers its sweeps may use. It returns
a :class:`~crosswind_cli.study.report.StudyResult`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ...case import Case
from ..report import StudyResult

Analysis = Callable[[Case, dict[str, Any], "int | None"], StudyResult]
ANALYSES: dict[str, Analysis] = {}


def analysis(name: str):
    """Register the decorated function as the analysis ``name``."""
    def register(func: Analysis) -> Analysis:
        ANALYSES[name] = func
        return func

    return register
