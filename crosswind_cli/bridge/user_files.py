"""Bridges users bring: an FE model in YAML, or modes from their own FE software (CSV or
HDF5). Formats in docs/bridges.md. Errors are ConfigErrors naming the file and the problem.

This module only reads and writes files; it imports nothing of
:mod:`crosswind_cli.bridge.modes`, which builds the modes from what is read here and types
them (one weighting of the energy shares for both kinds of file).
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import NamedTuple

import numpy as np
import yaml

from ..errors import ConfigError
from .generator import BridgeLayout


def _resolve(path: str, base_dir) -> Path:
    p = Path(path).expanduser()
    if not p.is_absolute() and base_dir is not None:
        p = Path(base_dir) / p
    if not p.is_file():
        raise ConfigError(f"bridge.model.path: file not found: {p}")
    return p


def read_fe_file(cfg, base_dir=None) -> tuple[BridgeLayout, float]:
    """A user's FE model of a bridge from YAML (format in docs/bridges.md).

    Reads nodes, beam and bar sections and elements, the cables' dead-load tensions,
    supports, rigid links, the deck-spine nodes, the nodes flagged as tower (``tower_nodes``,
    optional) and the deck width. The deck's section is that of the first beam at the deck's
    first node; the towers' is found from the beams between tower nodes when the modes are
    typed (:func:`crosswind_cli.bridge.modes.tower_section`), so no section index is
    assumed for either.

    Parameters
    ----------
    cfg : FEFileBridge
        The config's ``bridge.model`` (``kind: fe_file``): ``path`` of the YAML file.
    base_dir : str or path-like, optional
        Folder a relative ``cfg.path`` is resolved against (the config file's folder).

    Returns
    -------
    layout : BridgeLayout
        Nodes [m], elements, sections (E, G [Pa], A [m^2], Iy, Iz, J [m^4], rho_A [kg/m],
        rho_J [kg m^2/m]), cables (E [Pa], A [m^2], rho_A [kg/m], tension [N]), supports,
        rigid links, deck and tower nodes; ``info`` holds ``source`` and ``deck_section``.
    deck_width : float
        Deck width B for the deck's wind loads [m] (34 m if the file gives none).

    Raises
    ------
    ConfigError
        If the file is missing, is not YAML, lacks a key, or its deck nodes are fewer than
        two or not in increasing X.

    References
    ----------
    Thesis 6.3 (spatial beam elements for deck, towers and piers, bar elements for the
    cables).
    """
    p = _resolve(cfg.path, base_dir)
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"{p}: cannot read the bridge model: {exc}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{p}: a bridge model file needs a mapping")
    try:
        nodes = np.asarray(data["nodes"], dtype=float).reshape(-1, 3)
        beam_rows = data.get("beams", [])
        beams = np.asarray([r[:2] for r in beam_rows], dtype=np.int64).reshape(-1, 2)
        beam_sec = np.asarray([r[2] if len(r) > 2 else 0 for r in beam_rows], dtype=np.int64)
        beam_ref = np.asarray([r[3:6] if len(r) >= 6 else (0.0, 0.0, 0.0) for r in beam_rows], dtype=float).reshape(-1, 3)
        beam_sections = [dict(s) for s in data.get("beam_sections", [])]
        for s in beam_sections:
            s.setdefault("name", "beam")
        bar_rows = data.get("bars", [])
        bars = np.asarray([r[:2] for r in bar_rows], dtype=np.int64).reshape(-1, 2)
        bar_secs = data.get("bar_sections", [])
        bar_sec = np.asarray([r[2] if len(r) > 2 else 0 for r in bar_rows], dtype=np.int64)
        bar_E = np.asarray([bar_secs[k]["E"] for k in bar_sec], dtype=float)
        bar_A = np.asarray([bar_secs[k]["A"] for k in bar_sec], dtype=float)
        bar_rho = np.asarray([bar_secs[k]["rho_A"] for k in bar_sec], dtype=float)
        tension = np.asarray(data.get("bar_tension", np.zeros(len(bars))), dtype=float).reshape(len(bars))
        supports = [(int(r[0]), tuple(bool(v) for v in r[1:7])) for r in data.get("supports", [])]
        links = [(int(a), int(b)) for a, b in data.get("rigid_links", [])]
        deck_nodes = np.asarray(data["deck_nodes"], dtype=np.int64)
        tower_nodes = np.asarray(data.get("tower_nodes", []), dtype=np.int64)
        width = float(data.get("deck_width", 34.0))
    except (KeyError, IndexError, TypeError, ValueError) as exc:
        raise ConfigError(f"{p}: bad bridge model ({type(exc).__name__}: {exc}); see docs/bridges.md") from None
    if len(deck_nodes) < 2 or np.any(np.diff(nodes[deck_nodes, 0]) <= 0):
        raise ConfigError(f"{p}: deck_nodes must list at least two nodes in increasing X")
    deck_section = 0
    if len(beams):
        first = np.flatnonzero((beams[:, 0] == deck_nodes[0]) | (beams[:, 1] == deck_nodes[0]))
        if first.size:
            deck_section = int(beam_sec[first[0]])
    layout = BridgeLayout(
        nodes=nodes, beam_nodes=beams, beam_section=beam_sec, beam_ref=beam_ref, beam_sections=beam_sections,
        bar_nodes=bars, bar_area=bar_A, bar_modulus=bar_E, bar_rho_A=bar_rho,
        bar_tension=tension if np.any(tension) else np.zeros(len(bars)),
        supports=supports, rigid_links=links, deck_nodes=deck_nodes, tower_nodes=tower_nodes,
        info={"source": str(p), "deck_section": deck_section},
    )
    return layout, width


class ModesFileData(NamedTuple):
    """The modes a user's modes file holds, lowest first.

    Attributes
    ----------
    frequencies_hz : numpy.ndarray, shape (n_modes,)
        Natural frequencies [Hz], increasing.
    deck_x : numpy.ndarray, shape (n_deck,)
        Positions of the deck-spine points along the bridge, increasing [m].
    deck_shapes : numpy.ndarray, shape (n_modes, n_deck, 6)
        Mass-normalised deck shapes ux, uy, uz [m], rx, ry, rz [rad] per unit modal
        coordinate; the components the file does not give (ry, rz always; ux in CSV) are 0.
    """

    frequencies_hz: np.ndarray
    deck_x: np.ndarray
    deck_shapes: np.ndarray


def read_modes_file(cfg, n_modes: int, base_dir=None) -> ModesFileData:
    """Modes from a user's CSV (long format) or HDF5 (cw's own modes-file layout) file.

    Only reads: the modes' types and energy shares are found by
    :func:`crosswind_cli.bridge.modes.bridge_modes`, with the same weighting as for an FE
    model.

    Parameters
    ----------
    cfg : ModesFileBridge
        The config's ``bridge.model`` (``kind: modes_file``): ``path`` of the file.
    n_modes : int
        Modes wanted [-]; the lowest ``n_modes`` (at most all the file holds) are kept.
    base_dir : str or path-like, optional
        Folder a relative ``cfg.path`` is resolved against (the config file's folder).

    Returns
    -------
    ModesFileData
        Frequencies [Hz] in increasing order, deck positions [m] and deck shapes
        [m, rad per unit modal coordinate].

    Raises
    ------
    ConfigError
        If the file is missing or lacks a column or dataset (format in docs/bridges.md).

    References
    ----------
    Thesis 6.3 and 6.8 (the bridge's modes and the deck's lateral, vertical and torsional
    motion that the vehicle and the wind loads see).
    """
    p = _resolve(cfg.path, base_dir)
    try:
        if p.suffix.lower() in (".h5", ".hdf5"):
            import h5py

            with h5py.File(p, "r") as f:
                freqs = np.asarray(f["modes/frequency_hz"][()], dtype=float)
                x = np.asarray(f["deck_shapes/x"][()], dtype=float)
                comps = {c: np.asarray(f[f"deck_shapes/{c}"][()], dtype=float) if f"deck_shapes/{c}" in f else None
                         for c in ("longitudinal", "lateral", "vertical", "torsion")}
        else:
            rows = list(csv.DictReader(p.read_text(encoding="utf-8").splitlines()))
            modes = sorted({int(r["mode"]) for r in rows})
            x = np.array(sorted({float(r["x"]) for r in rows}))
            freqs = np.zeros(len(modes))
            comps = {c: np.zeros((len(modes), len(x))) for c in ("lateral", "vertical", "torsion")}
            comps["longitudinal"] = None
            index = {m: i for i, m in enumerate(modes)}
            xi = {v: i for i, v in enumerate(x)}
            for r in rows:
                i = index[int(r["mode"])]
                freqs[i] = float(r["frequency_hz"])
                for c in ("lateral", "vertical", "torsion"):
                    comps[c][i, xi[float(r["x"])]] = float(r[c])
    except (OSError, KeyError, ValueError) as exc:
        raise ConfigError(f"{p}: bad modes file ({type(exc).__name__}: {exc}); see docs/bridges.md") from None
    n = min(n_modes, len(freqs))
    order = np.argsort(freqs)[:n]
    shapes = np.zeros((n, len(x), 6))
    for k, c in ((0, "longitudinal"), (1, "lateral"), (2, "vertical"), (3, "torsion")):
        if comps.get(c) is not None:
            shapes[:, :, k] = comps[c][order]
    return ModesFileData(frequencies_hz=freqs[order], deck_x=x, deck_shapes=shapes)


def write_fe_yaml(layout: BridgeLayout, deck_width: float, path) -> None:
    """Write a layout in the FE-file format that :func:`read_fe_file` reads.

    E.g. the generated bridge, as a starting point for a user's own model. Written
    atomically (nothing partial is left at ``path``); section names are not written.

    Parameters
    ----------
    layout : BridgeLayout
        The bridge's layout (SI units, as :func:`read_fe_file` returns it).
    deck_width : float
        Deck width B [m].
    path : str or path-like
        The YAML file to write.

    Returns
    -------
    None

    References
    ----------
    Thesis 6.3 (the FE model of the cable-stayed bridge); docs/bridges.md (the format).
    """
    from ..atomic import write_text_atomic

    doc = {
        "deck_width": float(deck_width),
        "nodes": layout.nodes.round(6).tolist(),
        "beam_sections": [{k: float(v) for k, v in s.items() if k != "name"} for s in layout.beam_sections],
        "beams": [[int(a), int(b), int(s), *map(float, r)] for (a, b), s, r in
                  zip(layout.beam_nodes, layout.beam_section, layout.beam_ref, strict=True)],
        "bar_sections": [{"E": float(e), "A": float(a), "rho_A": float(r)} for e, a, r in
                         zip(layout.bar_modulus, layout.bar_area, layout.bar_rho_A, strict=True)],
        "bars": [[int(a), int(b), k] for k, (a, b) in enumerate(layout.bar_nodes)],
        "bar_tension": [float(t) for t in layout.bar_tension],
        "supports": [[int(n), *[int(v) for v in fixed]] for n, fixed in layout.supports],
        "rigid_links": [[int(a), int(b)] for a, b in layout.rigid_links],
        "deck_nodes": [int(n) for n in layout.deck_nodes],
        "tower_nodes": [int(n) for n in layout.tower_nodes],
    }
    write_text_atomic(path, yaml.safe_dump(doc, default_flow_style=None, width=200, sort_keys=False))
