"""``cw show``: what a results file holds, as text (provenance, the groups and their datasets
with units, and the tables: accident vehicle speeds, fragility, points, the run's verdicts) or
as JSON (every attribute and dataset, NaN as null)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from ..errors import ConfigError
from ..results.reading import read_results
from ..values import jsonable
from .tables import (
    critical_from_group,
    critical_table,
    format_table,
    format_value,
    fragility_from_group,
    fragility_table,
)


def load_for_show(path: Path | str) -> dict[str, Any]:
    path = Path(path)
    if not path.exists():
        raise ConfigError(f"{path}: file not found")
    try:
        if not h5py.is_hdf5(path):
            raise ConfigError(f"{path}: not an HDF5 file")
        data = read_results(path)
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read: {exc}") from None
    if "cw_version" not in data["attrs"]:
        raise ConfigError(f"{path}: not a cw results file (no cw_version attribute)")
    data["path"] = str(path)
    return data


def show_json(data: dict[str, Any]) -> str:
    """All attributes and datasets (NaN as null)."""
    doc = {
        "path": data["path"],
        "attrs": data["attrs"],
        "groups": {
            g: {
                "attrs": jsonable(content["attrs"]),
                "datasets": {
                    name: {"units": ds["units"], "shape": list(np.shape(ds["data"])), "data": jsonable(ds["data"])}
                    for name, ds in content["datasets"].items()
                },
            }
            for g, content in data["groups"].items()
        },
    }
    return json.dumps(doc, indent=1, allow_nan=False) + "\n"


def show_text(data: dict[str, Any], max_rows: int = 40) -> str:
    a = data["attrs"]
    lines = [
        f"{data['path']}: cw {a.get('kind', '?')} file",
        f"  cw_version {a.get('cw_version')}, created {a.get('created')}",
        f"  config_sha256 {a.get('config_sha256')}",
    ]
    groups = data["groups"]
    for gname, content in groups.items():
        ds = content["datasets"]
        lines.append("")
        lines.append(f"/{gname}: " + ", ".join(f"{n} [{d['units']}] {tuple(np.shape(d['data']))}" for n, d in ds.items()))
    if "critical" in groups:
        c = groups["critical"]
        cd = {k: v["data"] for k, v in c["datasets"].items()}
        lines += ["", critical_table(critical_from_group(c["attrs"], cd))]
    if "fragility" in groups:
        lines += ["", fragility_table(fragility_from_group(groups))]
    if "points" in groups:
        pts = groups["points"]["datasets"]
        hidden = {"point_id", "seed", "max_abs_ltr_f", "max_abs_ltr_r", "min_wheel_fz"}
        cols = [n for n in pts if n not in hidden and not n.startswith("time_")]
        n = len(next(iter(pts.values()))["data"]) if pts else 0
        rows = [[pts[c]["data"][i] for c in cols] for i in range(min(n, max_rows))]
        shown = f", first {max_rows} shown" if n > max_rows else ""
        lines += ["", f"/points ({n} rows{shown})"]
        lines.append(format_table([f"{c} [{pts[c]['units']}]" if pts[c]["units"] not in ("1", "") else c for c in cols], rows))
    if "assessment" in groups:
        asm = groups["assessment"]
        lines += ["", f"/assessment (window {asm['attrs'].get('window_start')}-{asm['attrs'].get('window_end')} s)"]
        for k, d in asm["datasets"].items():
            lines.append(f"  {k} = {format_value(np.asarray(d['data']).item())} {d['units'] if d['units'] != '1' else ''}".rstrip())
    return "\n".join(lines)


__all__ = ["load_for_show", "show_json", "show_text"]
