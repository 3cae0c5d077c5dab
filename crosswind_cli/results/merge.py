"""``cw merge``: the shard files of one sweep (``cw sweep --shard I/N``; the sweeps of thesis
4.7.2, 8.6.4 and 9.2) into the file a single run would have written.

Refused: files of different resolved configs (by ``config_sha256``), of different kinds or
shard counts, a shard given twice (its points are named), missing shards (their points are
named, from the sweep's plan), and a shard that cannot be trusted: written by another version
of cw, its stored config not the one its hash names, a provenance attribute missing or a shard
number that is not one (each named). The merged ``/points`` rows come in a single run's order
(the plan's index; a critical sweep's round, outer value, realisation and searched value),
``/critical`` rows by outer value, and a fragility table is recomputed from the merged
points, so the data equal a single-process run's exactly (the ``created`` time apart).
"""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ..errors import ConfigError
from ..version import __version__
from .hdf5 import atomic_h5, write_dataset, write_provenance
from .reading import ResultsFile, as_text, read_file, stored_case

MAX_NAMED = 20


PROVENANCE = ("kind", "config_yaml", "config_sha256")
"""Root attributes every shard must carry besides ``cw_version`` and its shard number."""


def _whole_number(data: ResultsFile, name: str) -> int:
    """A shard attribute that must be a whole number of 1 or more."""
    value = data.attrs[name]
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer) or int(value) < 1:
        raise ConfigError(f"{data.path}: its {name} is {value!r}, not a whole number of 1 or more: not a shard as "
                          "cw sweep --shard I/N writes it (altered or damaged)")
    return int(value)


def _read(path: Path) -> ResultsFile:
    """A shard file, its provenance and shard attributes checked: written by this version of
    cw, every provenance attribute present, its stored config the one its hash names (an
    edited or damaged file is refused), its shard number within its count."""
    from ..config.loading import config_sha256

    data = read_file(path)
    if "cw_version" not in data.attrs:
        raise ConfigError(f"{path}: not a cw results file")
    if "shard_index" not in data.attrs:
        raise ConfigError(f"{path}: not a shard (written by cw sweep --shard I/N)")
    missing = [k for k in (*PROVENANCE, "shard_count") if k not in data.attrs]
    if missing:
        raise ConfigError(f"{path}: a shard without its {', '.join(missing)} (altered or damaged): it cannot be "
                          "checked against the others")
    version = str(data.attrs["cw_version"])
    if version != __version__:
        raise ConfigError(f"{path}: written by cw {version}, this is cw {__version__}: shards are merged by the "
                          "version that wrote them (their data and layout are that version's)")
    text, sha = data.attrs["config_yaml"], data.attrs["config_sha256"]
    if not isinstance(text, str) or not isinstance(sha, str) or config_sha256(text) != sha:
        raise ConfigError(f"{path}: its stored config does not match its config_sha256 (the file was altered or "
                          "damaged): its points cannot be trusted to be that config's")
    index, count = _whole_number(data, "shard_index"), _whole_number(data, "shard_count")
    if index > count:
        raise ConfigError(f"{path}: shard {index} of {count}: not a shard as cw sweep --shard I/N writes it")
    return data


def _changed_inputs(text_a: str, text_b: str) -> list[str]:
    """The named files (``key: path``) whose contents differ between two stored configs."""
    from ..config.loading import named_files_in

    a, b = named_files_in(text_a), named_files_in(text_b)
    return sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))


def _named(ids: list[str]) -> str:
    shown = ", ".join(ids[:MAX_NAMED])
    return shown + (f" ... ({len(ids) - MAX_NAMED} more)" if len(ids) > MAX_NAMED else "")


def _plan_ids(shard: ResultsFile, kind: str, shards: list[int], count: int) -> list[str] | None:
    """Point ids the given shards would start from (their grid, for a critical sweep)."""
    from ..sweep.kinds import critical_axes, plan_critical, plan_sweep, shard_select

    try:
        spec = stored_case(shard, "merge")
        if kind == "critical":
            outer, _ = critical_axes(spec.config, "merge")
            sel = sorted(k for s in shards for k in shard_select(len(outer), (s, count)))
            return [p.id for p in plan_critical(spec, sel)]
        plan = plan_sweep(spec)
        keep = sorted(k for s in shards for k in shard_select(len(plan), (s, count)))
        return [plan[k].id for k in keep]
    except (ConfigError, ValueError, KeyError, TypeError):
        return None


def _searched_column(points) -> str:
    """The searched key of a critical sweep's points group: the second swept key of its
    columns (the outer key first; ``vehicle.speed`` unless ``sweep.search`` names another)."""
    columns = [str(c) for c in np.ravel(points.attrs.get("columns", list(points.arrays)))]
    swept = [c for c in columns if "." in c and c in points.arrays]
    return swept[1] if len(swept) > 1 else "vehicle.speed"


def merge_shards(paths: list[Path], output: Path) -> int:
    """Merge the shard files of one sweep into the file a single run would have written
    (:func:`merge_shards_counted`).

    Returns
    -------
    int
        Number of points in the merged ``/points``.
    """
    return merge_shards_counted(paths, output).get("points", 0)


def merge_shards_counted(paths: list[Path], output: Path) -> dict[str, int]:
    """Merge the shard files of one sweep into the file a single run would have written.

    Parameters
    ----------
    paths : list of Path
        The shard files, in any order.
    output : Path
        The merged file.

    Returns
    -------
    dict of str to int
        The points of every merged points group: ``/points`` and a comparison's
        ``/points_<name>`` (``cw merge`` prints them as ``cw sweep`` does: the main points, and
        all of them with the comparisons').

    Raises
    ------
    ConfigError
        If no file is given, a file is not a cw shard, the shards come from different
        configs, kinds or shard counts, a shard is given twice or one is missing (the points
        concerned are named).
    OutputError
        If the merged file cannot be written.
    """
    if not paths:
        raise ConfigError("merge: no shard files given")
    parts = [_read(Path(p)) for p in paths]
    first = parts[0]
    kind = first.attrs["kind"]
    sha = first.attrs["config_sha256"]
    count = int(first.attrs["shard_count"])
    for p in parts[1:]:
        if p.attrs["config_sha256"] != sha:
            changed = _changed_inputs(first.attrs["config_yaml"], p.attrs["config_yaml"])
            why = f"; the files it names differ: {', '.join(changed)}" if changed else ""
            raise ConfigError(f"{p.path}: another config than {first.path} (config_sha256 "
                              f"{p.attrs['config_sha256'][:12]}... against {sha[:12]}...{why}); shards must come "
                              "from one resolved config")
        if p.attrs["kind"] != kind:
            raise ConfigError(f"{p.path}: a {p.attrs['kind']} file among {kind} shards")
        if int(p.attrs["shard_count"]) != count:
            raise ConfigError(f"{p.path}: shard of {p.attrs['shard_count']}, the others of {count}")
    seen: dict[int, ResultsFile] = {}
    for p in parts:
        i = int(p.attrs["shard_index"])
        if i in seen:
            ids = sorted(set(p.groups["points"]["point_id"]) & set(seen[i].groups["points"]["point_id"]))
            raise ConfigError(f"{p.path} and {seen[i].path}: both are shard {i} of {count}; duplicated points: "
                              f"{_named(ids)}")
        seen[i] = p
    missing = sorted(set(range(1, count + 1)) - set(seen))
    if missing:
        ids = _plan_ids(first, kind, missing, count)
        what = f"missing points: {_named(ids)}" if ids else "their points cannot be listed here"
        extra = " and the bisection points that follow from them" if kind == "critical" and ids else ""
        raise ConfigError(f"merge: shards {', '.join(map(str, missing))} of {count} are missing; {what}{extra}")
    # the top-level groups; the fragility table is recomputed from the merged points
    names = sorted({g for p in parts for g in p.groups if "/" not in g and g != "fragility"
                    and not g.startswith("fragility_")})
    with atomic_h5(output) as f:
        write_provenance(f, kind, first.attrs["config_yaml"], sha)
        n_points: dict[str, int] = {}
        for name in names:
            pieces = [p.groups[name] for p in parts if name in p.groups]
            data = {k: np.concatenate([np.atleast_1d(pc[k]) for pc in pieces]) for k in pieces[0].arrays}
            if "point_id" in data:
                if "round" in data:  # a critical sweep's points: round, outer value, realisation, searched value
                    searched = data[_searched_column(pieces[0])]
                    keys = (searched, data["realisation"]) if "realisation" in data else (searched,)
                    # the no-wind baselines (round -1) after every bisection round, as a sweep writes them
                    rounds = np.where(data["round"] < 0, np.iinfo(np.int64).max, data["round"])
                    order = np.lexsort((*keys, data["outer_index"], rounds))
                else:
                    order = np.argsort(data["index"], kind="stable")
                n_points[name] = len(order)
            else:
                order = np.argsort(data["outer_index"], kind="stable")
            g = f.create_group(name)
            for k, v in pieces[0].attrs.items():
                g.attrs[k] = v
            columns = {k: (data[k][order], attrs.get("units", ""), attrs.get("description", ""))
                       for k, attrs in pieces[0].dataset_attrs.items()}
            if "searched" in pieces[0].attrs:  # a critical table: its per-criterion columns as labelled tables
                from .files import write_criterion_tables

                write_criterion_tables(g, columns, [str(c) for c in np.ravel(pieces[0].attrs["searched"])])
            else:
                for k, (values, units, description) in columns.items():
                    write_dataset(g, k, values, units, description)
            if "point_id" in data:  # the points' labels as coordinates along point_id, as a sweep writes them
                from .files import label_points

                label_points(g)
        if kind == "fragility":
            _write_fragility(f, first, f["points"])
    return n_points


def _write_fragility(f, shard: ResultsFile, points) -> None:
    from .files import write_fragility_group

    case = stored_case(shard, "merge").config
    cols = {str(as_text(points[k].attrs.get("config_key", k))): points[k][()] for k in points}
    write_fragility_group(f, fragility_from_columns(case, cols))


def fragility_from_columns(case, cols: dict) -> dict:
    """The fragility table (:func:`crosswind_cli.sweep.fragility.aggregate`) of a fragility
    sweep's points columns (config key -> array, as a file's ``/points`` holds them): what
    ``cw merge`` writes and ``cw warnings --from`` reads.

    Parameters
    ----------
    case : CaseConfig
        The sweep's config (the file's stored one).
    cols : dict
        The points' columns: the swept keys, the criteria's verdicts, ``status`` and
        ``loss_cause``.
    """
    from ..sweep.fragility import aggregate, swept_paths

    paths = swept_paths(case.sweep)[:-1]  # without the realisation

    def value(p, x):
        if isinstance(x, bytes | str):
            text = str(as_text(x))
            return text if text else None  # '' is a key a group set null (results.hdf5.write_dataset)
        return float(x)

    pts = [SimpleNamespace(values=tuple((p, value(p, cols[p][i])) for p in paths))
           for i in range(len(cols["vehicle.speed"]))]
    status = [str(x) for x in as_text(cols["status"])] if "status" in cols else None
    cause = [str(x) for x in as_text(cols["loss_cause"])] if "loss_cause" in cols else None
    metrics = [{**{c: bool(cols[c][i]) for c in case.sweep.criteria}, "status": status[i] if status else "ok",
                "loss_cause": cause[i] if cause else ""} for i in range(len(pts))]
    return aggregate(case, pts, metrics)
