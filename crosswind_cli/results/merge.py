"""``cw merge``: the shard files of one sweep (``cw sweep --shard I/N``) into the file a
single run would have written.

Refused: files of different resolved configs (by ``config_sha256``), of different kinds or
shard counts, a shard given twice (its points are named) and missing shards (their points
are named, from the sweep's plan). The merged ``/points`` rows come in a single run's order
(the plan's index; a critical sweep's round, outer value and speed), ``/critical`` rows by
outer value, and a fragility table is recomputed from the merged points, so the data equal
a single-process run's exactly (the ``created`` time apart).
"""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace
from typing import Any

import h5py
import numpy as np
import yaml

from ..config.loading import ConfigError, validate_case
from .hdf5 import atomic_h5, write_dataset, write_provenance

MAX_NAMED = 20


def _text(v: Any) -> Any:
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.ndarray) and v.dtype.kind in "OS":
        return np.array([_text(x) for x in v.ravel()], dtype=object).reshape(v.shape)
    return v


def _read(path: Path) -> dict[str, Any]:
    if not path.is_file():
        raise ConfigError(f"{path}: file not found")
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise ConfigError(f"{path}: not an HDF5 results file ({exc})") from None
    with f:
        attrs = {k: _text(v) for k, v in f.attrs.items()}
        if "cw_version" not in attrs:
            raise ConfigError(f"{path}: not a cw results file")
        if "shard_index" not in attrs:
            raise ConfigError(f"{path}: not a shard (written by cw sweep --shard I/N)")
        groups = {}
        for name, g in f.items():
            if not isinstance(g, h5py.Group):
                continue
            groups[name] = {
                "attrs": {k: _text(v) for k, v in g.attrs.items()},
                "data": {k: (_text(d[()]), {a: _text(b) for a, b in d.attrs.items()}) for k, d in g.items()
                         if isinstance(d, h5py.Dataset)},
            }
    return {"path": path, "attrs": attrs, "groups": groups}


def _named(ids: list[str]) -> str:
    shown = ", ".join(ids[:MAX_NAMED])
    return shown + (f" ... ({len(ids) - MAX_NAMED} more)" if len(ids) > MAX_NAMED else "")


def _plan_ids(config_yaml: str, kind: str, shards: list[int], count: int) -> list[str] | None:
    """Point ids the given shards would start from (their grid, for a critical sweep)."""
    from ..sweep.studies import critical_axes, plan_critical, plan_sweep, shard_select

    try:
        raw = yaml.safe_load(config_yaml)
        case = validate_case(raw, "merge", Path.cwd())
        if kind == "critical":
            outer, _ = critical_axes(case, "merge")
            sel = sorted(k for s in shards for k in shard_select(len(outer), (s, count)))
            return [p.id for p in plan_critical(case, raw, "merge", Path.cwd(), sel)]
        plan = plan_sweep(case, raw, "merge", Path.cwd())
        keep = sorted(k for s in shards for k in shard_select(len(plan), (s, count)))
        return [plan[k].id for k in keep]
    except (ConfigError, ValueError, KeyError, TypeError):
        return None


def merge_shards(paths: list[Path], output: Path) -> int:
    """Merge shard files into ``output``; returns the number of points."""
    if not paths:
        raise ConfigError("merge: no shard files given")
    parts = [_read(Path(p)) for p in paths]
    first = parts[0]
    kind = first["attrs"]["kind"]
    sha = first["attrs"]["config_sha256"]
    count = int(first["attrs"]["shard_count"])
    for p in parts[1:]:
        if p["attrs"]["config_sha256"] != sha:
            raise ConfigError(f"{p['path']}: another config than {first['path']} (config_sha256 "
                              f"{p['attrs']['config_sha256'][:12]}... against {sha[:12]}...); shards must come from "
                              "one resolved config")
        if p["attrs"]["kind"] != kind:
            raise ConfigError(f"{p['path']}: a {p['attrs']['kind']} file among {kind} shards")
        if int(p["attrs"]["shard_count"]) != count:
            raise ConfigError(f"{p['path']}: shard of {p['attrs']['shard_count']}, the others of {count}")
    seen: dict[int, Path] = {}
    for p in parts:
        i = int(p["attrs"]["shard_index"])
        if i in seen:
            ids = sorted(set(p["groups"]["points"]["data"]["point_id"][0]) &
                         set(next(q for q in parts if q["path"] == seen[i])["groups"]["points"]["data"]["point_id"][0]))
            raise ConfigError(f"{p['path']} and {seen[i]}: both are shard {i} of {count}; duplicated points: "
                              f"{_named(ids)}")
        seen[i] = p["path"]
    missing = sorted(set(range(1, count + 1)) - set(seen))
    if missing:
        ids = _plan_ids(first["attrs"]["config_yaml"], kind, missing, count)
        what = f"missing points: {_named(ids)}" if ids else "their points cannot be listed here"
        extra = " and the bisection points that follow from them" if kind == "critical" and ids else ""
        raise ConfigError(f"merge: shards {', '.join(map(str, missing))} of {count} are missing; {what}{extra}")
    names = sorted({g for p in parts for g in p["groups"]})
    with atomic_h5(output) as f:
        write_provenance(f, kind, first["attrs"]["config_yaml"], sha)
        n_points = 0
        for name in names:
            if name == "fragility":
                continue
            pieces = [p["groups"][name] for p in parts if name in p["groups"]]
            data = {k: np.concatenate([np.atleast_1d(pc["data"][k][0]) for pc in pieces]) for k in pieces[0]["data"]}
            if "point_id" in data:
                if "round" in data and "realisation" in data:
                    order = np.lexsort((data["vehicle.speed"], data["realisation"], data["outer_index"], data["round"]))
                elif "round" in data:
                    order = np.lexsort((data["vehicle.speed"], data["outer_index"], data["round"]))
                else:
                    order = np.argsort(data["index"], kind="stable")
                n_points += len(order) if name == "points" else 0
            else:
                order = np.argsort(data["outer_index"], kind="stable")
            g = f.create_group(name)
            for k, v in pieces[0]["attrs"].items():
                g.attrs[k] = v
            for k, (_, attrs) in pieces[0]["data"].items():
                write_dataset(g, k, data[k][order], attrs.get("units", ""), attrs.get("description", ""))
        if kind == "fragility":
            _write_fragility(f, first["attrs"]["config_yaml"], f["points"])
    return n_points


def _write_fragility(f, config_yaml: str, points) -> None:
    from ..sweep.fragility import aggregate
    from .files import write_fragility_group

    case = validate_case(yaml.safe_load(config_yaml), "merge", Path.cwd())
    wind_path = case.sweep.wind.path
    cols = {k: points[k][()] for k in points}
    pts = [SimpleNamespace(values=(("vehicle.speed", float(v)), (wind_path, float(w))))
           for v, w in zip(cols["vehicle.speed"], cols[wind_path], strict=True)]
    status = [x.decode() if isinstance(x, bytes) else str(x) for x in cols["status"]] if "status" in cols else None
    metrics = [{**{c: bool(cols[c][i]) for c in case.sweep.criteria}, "status": status[i] if status else "ok"}
               for i in range(len(pts))]
    write_fragility_group(f, aggregate(case, pts, metrics))
