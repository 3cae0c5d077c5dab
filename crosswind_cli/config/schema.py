"""JSON Schema of the config, and the unit of any config key from its description (no thesis
section of its own: the inputs of the models of thesis chapters 4, 6 and 8)."""

from __future__ import annotations

import json
import re
from typing import Any

from pydantic import BaseModel

from .base import models_in
from .models import CaseConfig

_UNIT_RE = re.compile(r"\[([^\[\]]+)\]")


def json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a case config.

    Returns
    -------
    dict
        The schema of :class:`~crosswind_cli.config.models.CaseConfig` (validation mode).
    """
    return CaseConfig.model_json_schema(mode="validation")


def json_schema_text() -> str:
    """The JSON Schema of a case config as text.

    Returns
    -------
    str
        :func:`json_schema` as JSON, indented by 2.
    """
    return json.dumps(json_schema(), indent=2)


def iter_fields(model: type[BaseModel] = CaseConfig, prefix: str = ""):
    """Every field of the config models, recursively.

    Parameters
    ----------
    model : type of pydantic.BaseModel
        The model to start from.
    prefix : str
        Prefix of the dotted paths (ending with '.').

    Yields
    ------
    path : str
        Dotted key path, e.g. 'wind.gust.speed'.
    info : pydantic.fields.FieldInfo
        The field (its description states the unit).
    """
    for name, info in model.model_fields.items():
        path = f"{prefix}{name}"
        yield path, info
        for sub in models_in(info.annotation):
            yield from iter_fields(sub, path + ".")


def field_unit(path: str) -> str | None:
    """The unit of a config key, from its description.

    Parameters
    ----------
    path : str
        Dotted key path.

    Returns
    -------
    str or None
        The text of the last ``[...]`` in the field's description (e.g. 'm/s'); None for an
        unknown key or a description without one.
    """
    for p, info in iter_fields():
        if p == path and info.description:
            units = _UNIT_RE.findall(info.description)
            return units[-1] if units else None
    return None
