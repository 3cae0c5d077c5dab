"""Reading a case config: YAML file, ``--set`` overrides, validation, friendly errors (no
thesis section of its own: the inputs of the models of thesis chapters 4, 6 and 8).

Every problem becomes a :class:`ConfigError` whose message names the file, the key path
and the problem, e.g. ``configs/ground.yaml: vehicle.speed: Input should be greater than 0``.
"""

from __future__ import annotations

import copy
import hashlib
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from ..errors import ConfigError
from .base import models_in
from .models import CaseConfig


def _format_loc(loc: Sequence[Any]) -> str:
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        else:
            # pydantic puts the tag of a tagged union in the location; drop it
            if item in {"smooth", "line", "plane", "grid", "critical", "function-after", "tuple[float, float]", "float",
                        "str", "int", "bool", "rigid", "articulated"}:
                continue
            if isinstance(item, str) and item.startswith(("function-", "literal[")):
                continue
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "(top level)"


def format_validation_error(exc: ValidationError, where: str) -> str:
    """A pydantic validation error as readable lines.

    Parameters
    ----------
    exc : pydantic.ValidationError
        The error.
    where : str
        What was validated (the file), the first part of each line.

    Returns
    -------
    str
        One line per problem, ``where: key.path: message (got value)``; a union's branches
        repeating a key give one line.
    """
    lines = []
    seen = set()
    for err in exc.errors():
        loc = _format_loc(err.get("loc", ()))
        msg = err.get("msg", "invalid")
        if msg.startswith("Value error, "):
            msg = msg[len("Value error, ") :]
        if err.get("type") == "extra_forbidden":
            msg = "unknown key (not a config field)"
        if loc == "(top level)" and ": " in msg and msg.split(": ", 1)[0].replace(".", "").replace("_", "").replace(
                ", ", "").isalnum():
            loc, msg = msg.split(": ", 1)  # a whole-config check names its keys itself
        line = f"{where}: {loc}: {msg}"
        if "input" in err and err.get("type") not in ("extra_forbidden", "missing") and not isinstance(
            err["input"], dict | list
        ):
            line += f" (got {err['input']!r})"
        if line not in seen and (where, loc) not in seen:  # one line per key: a union's branches repeat it
            seen.add(line)
            seen.add((where, loc))
            lines.append(line)
    return "\n".join(lines)


class DuplicateKeyError(yaml.YAMLError):
    """A mapping that gives the same key twice (YAML takes the last silently)."""


class _UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader that refuses a key given twice in one mapping."""

    def construct_mapping(self, node, deep=False):
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            line = key_node.start_mark.line + 1
            try:
                if key in seen:
                    raise DuplicateKeyError(f"line {line}: key '{key}' is given twice in one mapping (first at line "
                                            f"{seen[key]}); YAML would silently keep the last")
            except TypeError:
                continue  # an unhashable key: the constructor reports it
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


def read_yaml_mapping(path: Path | str) -> dict[str, Any]:
    """Read a YAML file that must hold a mapping.

    Parameters
    ----------
    path : str or Path
        The file.

    Returns
    -------
    dict
        Its top-level mapping.

    Raises
    ------
    ConfigError
        If the file is missing, a folder, unreadable, empty, malformed YAML, gives a key
        twice in one mapping, or does not hold a mapping (the message names the file).
    """
    path = Path(path)
    if not path.exists():
        raise ConfigError(f"{path}: file not found")
    if path.is_dir():
        raise ConfigError(f"{path}: is a folder, not a config file")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: cannot read: {exc}") from None
    if not text.strip() or all(not ln.strip() or ln.lstrip().startswith("#") for ln in text.splitlines()):
        raise ConfigError(f"{path}: the file is empty (no keys); a config needs at least one section "
                          "(see configs/ for examples)")
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 (a SafeLoader)
    except DuplicateKeyError as exc:
        raise ConfigError(f"{path}: {exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or "malformed YAML"
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise ConfigError(f"{path}: malformed YAML: {problem}{where}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: top level must be a mapping of keys, got {type(data).__name__}")
    return data


def parse_override(text: str) -> tuple[str, Any]:
    """Split a ``--set`` override ``dotted.path=value``.

    Parameters
    ----------
    text : str
        The override.

    Returns
    -------
    key : str
        The dotted key path.
    value : Any
        The value read as YAML (numbers, lists, null...); an empty value is None, text that
        is not YAML is kept as the string.

    Raises
    ------
    ConfigError
        Without ``=`` or with an empty key path (or part of one).
    """
    if "=" not in text:
        raise ConfigError("expected dotted.path=value")
    key, raw = text.split("=", 1)
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise ConfigError("empty key path")
    try:
        value = yaml.safe_load(raw) if raw.strip() else None
    except yaml.YAMLError:
        value = raw
    return key, value


def set_dotted(data: dict[str, Any], path: str, value: Any) -> None:
    """Set ``data[a][b][c] = value`` for path ``a.b.c``, creating mappings as needed.

    Parameters
    ----------
    data : dict
        The mapping, changed in place (a non-mapping on the way is replaced by one).
    path : str
        Dotted key path.
    value : Any
        The value.
    """
    parts = path.split(".")
    node = data
    for i, part in enumerate(parts[:-1]):
        child = node.get(part)
        if not isinstance(child, dict):
            child = {}
            node[part] = child
        node = child
        _ = i
    node[parts[-1]] = value


def get_dotted(data: dict[str, Any], path: str) -> Any:
    """The value at a dotted key path ``a.b.c``: ``data[a][b][c]``.

    Parameters
    ----------
    data : dict
        The mapping.
    path : str
        Dotted key path.

    Returns
    -------
    Any
        The value.

    Raises
    ------
    KeyError, TypeError
        If a key is missing or a node on the way is not a mapping.
    """
    node: Any = data
    for part in path.split("."):
        node = node[part]
    return node


def check_key_path(path: str, model: type[BaseModel] = CaseConfig) -> None:
    """Check that a dotted key path names a field of the config models.

    Parameters
    ----------
    path : str
        Dotted key path, e.g. 'wind.gust.speed'.
    model : type of pydantic.BaseModel
        The model the path starts from.

    Raises
    ------
    ConfigError
        If a part of the path is not a field (the message names the part and where).
    """
    parts = path.split(".")
    candidates: list[Any] = [model]
    walked: list[str] = []
    for part in parts:
        nxt: list[Any] = []
        for cand in candidates:
            for sub in models_in(cand):
                fields = sub.model_fields
                if part in fields:
                    nxt.append(fields[part].annotation)
        if not nxt:
            where = ".".join(walked) or "the top level"
            raise ConfigError(f"'{path}' is not a config key: no '{part}' under {where}")
        walked.append(part)
        candidates = nxt


def validate_case(data: dict[str, Any], where: str, base_dir: Path | None) -> CaseConfig:
    """Validate a raw mapping into a CaseConfig.

    Parameters
    ----------
    data : dict
        The raw config mapping (copied; not changed).
    where : str
        What is validated (the file), for the messages.
    base_dir : Path or None
        Folder relative data paths are taken from.

    Returns
    -------
    CaseConfig
        The validated config.

    Raises
    ------
    ConfigError
        On any validation problem, one readable line each (:func:`format_validation_error`).
    """
    try:
        return CaseConfig.model_validate(copy.deepcopy(data), context={"base_dir": base_dir})
    except ValidationError as exc:
        raise ConfigError(format_validation_error(exc, where)) from None


def load_case(path: Path | str, overrides: Iterable[str] = ()) -> tuple[CaseConfig, dict[str, Any]]:
    """Load a config file with ``--set`` overrides.

    Setting a tagged union's ``kind`` to another one (``road.kind=smooth``) drops the other
    kind's keys.

    Parameters
    ----------
    path : str or Path
        The config file; relative data paths are taken from its folder.
    overrides : iterable of str
        ``dotted.path=value`` overrides, applied in order.

    Returns
    -------
    (CaseConfig, dict)
        The validated config and the raw mapping (after overrides) it came from.

    Raises
    ------
    ConfigError
        On an unreadable file, a bad override or key path, or an invalid config.
    """
    path = Path(path)
    raw = read_yaml_mapping(path)
    overrides = list(overrides)
    for text in overrides:
        try:
            key, value = parse_override(text)
            check_key_path(key)
        except ConfigError as exc:
            raise ConfigError(f"{path}: --set {text}: {exc}") from None
        if key.endswith(".kind") and "." in key:
            # switching a tagged union's kind (road.kind=smooth): the other kind's keys go with it
            parent_path = key.rsplit(".", 1)[0]
            try:
                parent = get_dotted(raw, parent_path)
            except (KeyError, TypeError):
                parent = None
            if isinstance(parent, dict) and parent.get("kind") != value:
                set_dotted(raw, parent_path, {"kind": value})
                continue
        set_dotted(raw, key, value)
    where = str(path) + (" (with --set)" if overrides else "")
    case = validate_case(raw, where, path.parent)
    return case, raw


def resolved_yaml(case: CaseConfig) -> str:
    """The fully resolved config (presets inlined, defaults filled) as YAML.

    Parameters
    ----------
    case : CaseConfig
        The config.

    Returns
    -------
    str
        YAML text, keys in the models' order (SI units).
    """
    data = case.model_dump(mode="json")
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


def file_sha256(path: Path) -> str:
    """SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def named_input_files(data: Any, base_dir: Path | str | None) -> dict[str, tuple[str, str]]:
    """The files a resolved config names: every string value or mapping key that names an
    existing file (relative to ``base_dir``, or absolute), as ``{dotted key: (the text,
    sha256 of the file)}`` in the config's order.

    Parameters
    ----------
    data : dict
        The resolved config (``CaseConfig.model_dump(mode="json")``).
    base_dir : Path or str, optional
        The folder relative paths are read from (the config's).

    Returns
    -------
    dict
    """
    base = Path(base_dir) if base_dir is not None else Path(".")
    found: dict[str, tuple[str, str]] = {}

    def named(text: str) -> Path | None:
        if not text or len(text) > 4096 or "\n" in text or ("." not in text and "/" not in text):
            return None  # (a preset's or a label's name, not a path)
        candidate = Path(text).expanduser()
        candidate = candidate if candidate.is_absolute() else base / candidate
        try:
            return candidate if candidate.is_file() else None
        except OSError:
            return None

    def walk(node: Any, key: str) -> None:
        if isinstance(node, dict):
            for k, v in node.items():
                sub = f"{key}.{k}" if key else str(k)
                if isinstance(k, str) and (p := named(k)) is not None:
                    found[sub] = (k, file_sha256(p))
                walk(v, sub)
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, f"{key}[{i}]")
        elif isinstance(node, str) and (p := named(node)) is not None:
            found[key] = (node, file_sha256(p))

    walk(data, "")
    return found


NAMED_FILES_HEADER = "# the files this config names, by content (sha256):\n"
"""The comment block a stored config ends with (:meth:`CaseSpec.resolved_yaml`)."""


def named_files_comment(files: dict[str, tuple[str, str]]) -> str:
    """The comment lines that end a stored config: one per named file with its sha256."""
    if not files:
        return ""
    return NAMED_FILES_HEADER + "".join(f"#   {key}: {name} sha256 {digest}\n" for key, (name, digest) in files.items())


def named_files_in(text: str) -> dict[str, str]:
    """The named files of a stored config's comment lines: ``{"key: path": sha256}``."""
    out = {}
    for line in text.splitlines():
        if line.startswith("#   ") and " sha256 " in line:
            where, digest = line[4:].rsplit(" sha256 ", 1)
            out[where] = digest
    return out


def config_sha256(text: str) -> str:
    """SHA-256 of a resolved config's text (results files' ``config_sha256``).

    Parameters
    ----------
    text : str
        The resolved YAML (:func:`resolved_yaml`).

    Returns
    -------
    str
        The hexadecimal digest of its UTF-8 bytes.
    """
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
