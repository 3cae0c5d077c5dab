"""`cw study run studies/NAME.yaml`: run a thesis reproduction and write studies/NAME.md.

A study file holds ``title``, ``thesis_section``, ``purpose``, ``analysis`` (one of
:data:`crosswind_cli.study.analyses.ANALYSES`), ``config`` (a case config mapping; relative
paths from the study's folder), ``thesis`` (the reported values) and ``discussion``.
"""

from __future__ import annotations

import platform
import time
from pathlib import Path
from typing import Any

from .. import __version__
from ..config.loading import (
    ConfigError,
    config_sha256,
    read_yaml_mapping,
    resolved_yaml,
    validate_case,
)
from ..config.models import CaseConfig
from ..results.textfiles import write_text_atomic
from .analyses import ANALYSES
from .report import StudyResult, render_note

REQUIRED = ("title", "analysis", "config")


def load_study(path: Path | str) -> tuple[dict[str, Any], CaseConfig, dict[str, Any]]:
    path = Path(path)
    study = read_yaml_mapping(path)
    for key in REQUIRED:
        if key not in study:
            raise ConfigError(f"{path}: {key}: missing (a study needs {', '.join(REQUIRED)})")
    if study["analysis"] not in ANALYSES:
        raise ConfigError(f"{path}: analysis: unknown {study['analysis']!r}; one of {', '.join(sorted(ANALYSES))}")
    raw = study["config"]
    if not isinstance(raw, dict):
        raise ConfigError(f"{path}: config: must be a mapping")
    case = validate_case(raw, f"{path} (config)", path.parent)
    study["_path"] = str(path)
    return study, case, raw


def config_summary(case: CaseConfig) -> str:
    v = case.vehicle
    w = case.wind
    road = case.road
    d = case.driver
    gust = f"gust {w.gust.speed:g} m/s from {w.gust.start:g} s for {w.gust.duration:g} s" if w.gust else "no gust"
    road_text = road.kind if road.kind == "smooth" else f"ISO 8608 Class {road.roughness_class} {road.kind}"
    driver = (f"driver ({d.lambda1:g}, {d.lambda2:g}) with reaction time {d.reaction_time:g} s, steering ratio {d.steering_ratio:g}"
              if d.enabled else "no driver")
    text = (f"- vehicle `{v.source}` at {v.speed * 3.6:.4g} km/h; aerodynamic set `{case.aerodynamics.vehicle.name}`\n"
            f"- road: {road_text}; wind from the {w.from_side}, mean {w.mean_speed:g} m/s, {gust}"
            f"{', turbulent' if w.turbulence is not None else ''}\n"
            f"- {driver}\n"
            f"- RK4 step {case.simulation.time_step:g} s, seed {case.seed} ({case.seed_mode})")
    if case.bridge is not None:
        b = case.bridge
        c = b.crossing
        on_deck = case.aerodynamics.vehicle_on_deck.name if c.vehicle_coefficients == "deck" else \
            case.aerodynamics.vehicle.name
        text += (f"\n- bridge `{b.model.kind}`, {b.n_modes} modes, damping {b.damping.ratio_i:g}/{b.damping.ratio_j:g} on "
                 f"modes {b.damping.mode_i}/{b.damping.mode_j}, Newmark step {b.time_step:g} s; the lane "
                 f"{c.lane_offset:g} m {c.lane_side} of the axis, {c.approach_length:g} m of approach; on the deck "
                 f"the vehicle's set `{on_deck}`, the deck's coefficients "
                 f"{'with the influence factors' if c.deck_influence else 'of the pure deck'}")
    return text


def run_study(path: Path | str, jobs: int | None = None, note_path: Path | str | None = None) -> Path:
    """Run a study and write its note; returns the note's path."""
    path = Path(path)
    study, case, raw = load_study(path)
    started = time.perf_counter()
    result: StudyResult = ANALYSES[study["analysis"]](case, raw, study.get("thesis") or {}, path.parent, jobs)
    elapsed = time.perf_counter() - started
    text = resolved_yaml(case)
    provenance = (f"cw {__version__}, config_sha256 `{config_sha256(text)}`, run time {elapsed:.1f} s on "
                  f"{platform.machine()} ({platform.python_implementation()} {platform.python_version()}).")
    note = render_note(study, result, study.get("setup") or config_summary(case), provenance)
    out = Path(note_path) if note_path else path.with_suffix(".md")
    write_text_atomic(out, note)
    return out


def study_result(path: Path | str, jobs: int | None = 1) -> StudyResult:
    """Run a study's analysis and return its result without writing a note (for tests)."""
    study, case, raw = load_study(path)
    return ANALYSES[study["analysis"]](case, raw, study.get("thesis") or {}, Path(path).parent, jobs)
