"""Modes of the bridge: the finite-element model of a config, its natural frequencies and
mode shapes, and each mode's type from its dominant motion (thesis 6.3, 6.8).

A mode's type comes from its dominant deck motion: the shares of the mode's kinetic energy
(mass-weighted squared shape) in the deck's lateral (Y), vertical (Z), torsional (rotation
about X, with the deck's polar mass moment) and longitudinal (X) motion, in the towers and
in the cables (:func:`energy_shares`, :func:`classify`). The largest deck share names the
mode (``lateral``, ``vertical``, ``torsion``, ``longitudinal``), unless it is below 40 % of
the deck's energy (``other``), or the deck carries less than 10 % of the mode's whole
kinetic energy, in which case the mode belongs to the towers or the cables (``tower``,
``cable``).

The same weighting serves both kinds of bridge: an FE model (generated or the user's
``fe_file``), whose deck, tower and cable masses come from its sections, and a user's
``modes_file``, which carries only the deck's shapes (so no tower or cable share; the deck's
mass and polar mass moment per metre are those of the default deck, the latter scaled with
the deck width squared; docs/assumptions.md, "Bridge"). This module reads users' files
through :mod:`crosswind_cli.bridge.user_files`, which imports nothing from here.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..config.bridge import BridgeConfig, DeckSection
from .assembly import DofMap, FEModel, assemble, solve_modes
from .generator import BridgeLayout, cable_stayed_layout
from .user_files import read_fe_file, read_modes_file

__all__ = [
    "DECK_MOTIONS",
    "MODE_TYPES",
    "TOWER_NODE_LENGTH",
    "BridgeModes",
    "bridge_modes",
    "classify",
    "energy_shares",
    "fe_model",
    "modes_file_deck_mass",
    "tower_section",
    "tributary_lengths",
]

MODE_TYPES = ("lateral", "vertical", "torsion", "longitudinal", "tower", "cable", "other")
"""Every mode type :func:`classify` gives."""

DECK_MOTIONS = ("lateral", "vertical", "torsion", "longitudinal")
"""The deck's motions that name a mode, in the order :func:`classify` breaks ties."""

TOWER_NODE_LENGTH = 10.0
"""Length of tower member each tower node stands for in the tower's kinetic energy [m]
(the generated bridge's target length of the legs' elements, ``towers.element_length``)."""


def fe_model(layout: BridgeLayout) -> FEModel:
    """The FE model of a bridge layout.

    Beams (6-DOF spatial beam elements of the deck and the towers), cables (3-DOF bars with
    their dead-load tension for the geometric stiffness), supports and rigid links, as the
    thesis models the long-span cable-stayed bridge.

    Parameters
    ----------
    layout : BridgeLayout
        Nodes [m], elements, sections (SI: Pa, m^2, m^4, kg/m, kg m^2/m), cable areas [m^2],
        moduli [Pa], masses per metre [kg/m], dead-load tensions [N], supports and rigid
        links, generated (:func:`~crosswind_cli.bridge.generator.cable_stayed_layout`) or
        read from a user's FE file (:func:`~crosswind_cli.bridge.user_files.read_fe_file`).

    Returns
    -------
    FEModel
        The model :func:`~crosswind_cli.bridge.assembly.assemble` turns into K and M; one bar
        section per cable.

    References
    ----------
    Thesis 6.3 (spatial beam elements for deck and towers, bar elements for the cables,
    assembled into K_b and M_b of equation 6.11).
    """
    n_bars = len(layout.bar_nodes)
    return FEModel(
        nodes=layout.nodes,
        beams=layout.beam_nodes,
        beam_section=layout.beam_section,
        beam_ref=layout.beam_ref,
        beam_sections=[{k: s[k] for k in ("E", "G", "A", "Iy", "Iz", "J", "rho_A", "rho_J")}
                       for s in layout.beam_sections],
        bars=layout.bar_nodes,
        bar_section=np.arange(n_bars),
        bar_sections=[{"E": float(e), "A": float(a), "rho_A": float(r)}
                      for e, a, r in zip(layout.bar_modulus, layout.bar_area, layout.bar_rho_A, strict=True)],
        bar_tension=layout.bar_tension,
        supports=layout.supports,
        rigid_links=layout.rigid_links,
    )


@dataclass
class BridgeModes:
    """Frequencies [Hz], mass-normalised shapes (reduced DOFs by mode) and mode types.

    ``layout``, ``dof_map``, ``K`` and ``M`` exist for an FE model; a bridge given by its modes
    alone (a modes file) carries only the deck shapes (``deck_shapes_given``).
    """

    frequencies_hz: np.ndarray
    shapes: np.ndarray | None
    types: list[str]
    shares: list[dict[str, float]]
    layout: BridgeLayout | None
    dof_map: DofMap | None
    K: object
    M: object
    deck_width: float = 34.0
    deck_x_given: np.ndarray | None = None
    deck_shapes_given: np.ndarray | None = None

    @property
    def deck_x(self) -> np.ndarray:
        """Positions of the deck-spine nodes along the bridge [m]."""
        return self.deck_x_given if self.deck_x_given is not None else self.layout.deck_x

    def deck_shapes(self) -> np.ndarray:
        """Deck-spine nodal shapes (n_modes, n_deck_nodes, 6): ux, uy, uz [m], rx, ry, rz [rad]
        per unit modal coordinate."""
        if self.deck_shapes_given is not None:
            return self.deck_shapes_given
        nodal = self.dof_map.nodal(self.shapes)  # (n_nodes, 6, n_modes)
        return np.moveaxis(nodal[self.layout.deck_nodes], 2, 0)

    def first_of(self, kind: str) -> int | None:
        """Index (0-based) of the lowest mode of type ``kind``, or None when there is none."""
        for i, t in enumerate(self.types):
            if t == kind:
                return i
        return None


def tributary_lengths(x) -> np.ndarray:
    """Length of deck each deck-spine node stands for: half of each adjacent element.

    Parameters
    ----------
    x : array_like, shape (n,)
        Positions of the deck nodes along the bridge, increasing [m].

    Returns
    -------
    numpy.ndarray, shape (n,)
        Tributary lengths [m]; they add up to x[-1] - x[0].

    References
    ----------
    Thesis 6.4 (equation 6.14: deck loads lumped to the nodes by the same lengths).
    """
    x = np.asarray(x, dtype=float)
    trib = np.zeros(len(x))
    seg = np.diff(x)
    trib[:-1] += 0.5 * seg
    trib[1:] += 0.5 * seg
    return trib


def energy_shares(deck_x, deck_shapes, rho_A, rho_J, tower: Sequence[float] | None = None,
                  cable: Sequence[float] | None = None) -> list[dict[str, float]]:
    """Shares of each mode's kinetic energy in the deck's motions, the towers and the cables.

    The kinetic energy of a mode vibrating at unit modal velocity is half its mass-weighted
    squared shape. The deck's part is lumped to its spine nodes by tributary length L_i:
    sum_i rho_A L_i u_i^2 for each translation (longitudinal ux, lateral uy, vertical uz)
    and sum_i rho_J L_i rx_i^2 for the torsion (rotation about the deck axis, with the
    deck's polar mass moment). The towers' and cables' energies, when known, come in
    already summed. Each part is divided by the sum of all six, so the shares add up to 1.
    This one weighting types the modes of an FE model and of a user's modes file alike.

    Parameters
    ----------
    deck_x : array_like, shape (n_deck,)
        Positions of the deck-spine nodes along the bridge, increasing [m].
    deck_shapes : array_like, shape (n_modes, n_deck, 6)
        Deck nodal shapes ux, uy, uz [m], rx, ry, rz [rad] per unit modal coordinate
        (mass-normalised; only the ratios between modes' parts matter).
    rho_A : float or array_like, shape (n_deck,)
        Deck mass per metre [kg/m].
    rho_J : float or array_like, shape (n_deck,)
        Deck polar mass moment of inertia per metre about the spine [kg m^2/m].
    tower, cable : sequence of float, shape (n_modes,), optional
        Mass-weighted squared shapes of the towers and of the cables per mode, in the units
        of rho_A L u^2 (kg m^2 per unit modal coordinate squared); None: 0 (a modes file).

    Returns
    -------
    list of dict
        Per mode, the shares [-] with keys ``longitudinal``, ``lateral``, ``vertical``,
        ``torsion``, ``tower``, ``cable`` (all 0 for a mode without motion).

    References
    ----------
    Thesis 6.3 (the FE model and its lumped or consistent mass), 6.8 (the bridge's first
    lateral, vertical and torsional modes, Figures 6.10 to 6.12).
    """
    shapes = np.asarray(deck_shapes, dtype=float)
    trib = tributary_lengths(deck_x)
    m_deck = rho_A * trib
    j_deck = rho_J * trib
    shares = []
    for k in range(shapes.shape[0]):
        e = {
            "longitudinal": float(np.sum(m_deck * shapes[k, :, 0] ** 2)),
            "lateral": float(np.sum(m_deck * shapes[k, :, 1] ** 2)),
            "vertical": float(np.sum(m_deck * shapes[k, :, 2] ** 2)),
            "torsion": float(np.sum(j_deck * shapes[k, :, 3] ** 2)),
            "tower": float(tower[k]) if tower is not None else 0.0,
            "cable": float(cable[k]) if cable is not None else 0.0,
        }
        total = sum(e.values()) or 1.0
        shares.append({key: v / total for key, v in e.items()})
    return shares


def tower_section(layout: BridgeLayout) -> int | None:
    """The beam section the towers are made of, from the model's own tower members.

    The tower members are the beams joining two of the layout's ``tower_nodes`` (if there
    are none, the beams touching a tower node that are not deck beams); of their sections,
    the one that makes up the greatest length of tower is returned (lowest index on a tie).
    For the generated bridge this is the legs' section (the cross beams are shorter).

    Parameters
    ----------
    layout : BridgeLayout
        The bridge's layout; ``tower_nodes`` may be empty (a bridge without towers, or a
        user's FE file that does not flag them).

    Returns
    -------
    int or None
        Index into ``layout.beam_sections``; None when no beam belongs to the towers.

    References
    ----------
    Thesis 6.3 (towers of spatial beam elements).
    """
    tower = np.asarray(layout.tower_nodes, dtype=np.int64)
    beams = np.asarray(layout.beam_nodes, dtype=np.int64).reshape(-1, 2)
    if not len(tower) or not len(beams):
        return None
    is_tower = np.zeros(len(layout.nodes), dtype=bool)
    is_tower[tower] = True
    ends = is_tower[beams]
    members = ends.all(axis=1)
    if not members.any():
        is_deck = np.zeros(len(layout.nodes), dtype=bool)
        is_deck[np.asarray(layout.deck_nodes, dtype=np.int64)] = True
        members = ends.any(axis=1) & ~is_deck[beams].all(axis=1)
        if not members.any():
            return None
    lengths = np.linalg.norm(layout.nodes[beams[members, 1]] - layout.nodes[beams[members, 0]], axis=1)
    by_section = np.bincount(np.asarray(layout.beam_section)[members], weights=lengths,
                             minlength=len(layout.beam_sections))
    return int(np.argmax(by_section))


def _mode_shares(layout: BridgeLayout, dof_map: DofMap, shapes: np.ndarray) -> list[dict[str, float]]:
    """:func:`energy_shares` of an FE model's modes, its masses from its sections: the deck's
    (``info["deck_section"]``), the towers' (:func:`tower_section`, ``TOWER_NODE_LENGTH`` of
    it per tower node, translations only) and each cable's (rho_A times its length, moving
    with the mean of its end nodes)."""
    nodal = dof_map.nodal(shapes)  # (n_nodes, 6, n_modes)
    deck = layout.deck_nodes
    sec = layout.beam_sections[int(layout.info.get("deck_section", 0))]
    tower = layout.tower_nodes
    n_modes = shapes.shape[1]
    tower_e = None
    if len(tower):
        k_tower = tower_section(layout)
        rho_tower = layout.beam_sections[k_tower]["rho_A"] if k_tower is not None else 0.0
        m_tower = np.full(len(tower), rho_tower * TOWER_NODE_LENGTH)
        tower_e = [float(np.sum(m_tower[:, None] * nodal[tower, :3, k] ** 2)) for k in range(n_modes)]
    cable_e = None
    if len(layout.bar_nodes):
        bar_mid = 0.5 * (nodal[layout.bar_nodes[:, 0]] + nodal[layout.bar_nodes[:, 1]])
        lengths = np.linalg.norm(layout.nodes[layout.bar_nodes[:, 1]] - layout.nodes[layout.bar_nodes[:, 0]], axis=1)
        m_cable = layout.bar_rho_A * lengths
        cable_e = [float(np.sum(m_cable[:, None] * bar_mid[:, :3, k] ** 2)) for k in range(n_modes)]
    deck_shapes = np.moveaxis(nodal[deck], 2, 0)  # (n_modes, n_deck, 6)
    return energy_shares(layout.nodes[deck, 0], deck_shapes, sec["rho_A"], sec["rho_J"], tower_e, cable_e)


def modes_file_deck_mass(deck_width: float) -> tuple[float, float]:
    """Deck mass and polar mass moment per metre assumed for a user's modes file.

    A modes file gives shapes but no masses. The deck's mass per metre is the default
    deck's, and its polar mass moment the default deck's scaled with (B / B_default)^2,
    i.e. the default box's radius of gyration in proportion to the width. Only their ratio
    enters the shares (:func:`energy_shares`).

    Parameters
    ----------
    deck_width : float
        The deck width B of the modes file's config [m].

    Returns
    -------
    rho_A : float
        Mass per metre [kg/m].
    rho_J : float
        Polar mass moment of inertia per metre about the deck axis [kg m^2/m].

    References
    ----------
    Thesis 5.2 and 6.8 (the 34 m by 3.5 m box girder); the default section's values in
    docs/assumptions.md ("Bridge").
    """
    d = DeckSection()
    return d.mass_per_length, d.mass_moment_per_length * (float(deck_width) / d.width) ** 2


def classify(share: dict[str, float]) -> str:
    """Type of a mode from its energy shares.

    Parameters
    ----------
    share : dict of str to float
        The mode's shares [-] from :func:`energy_shares` (keys ``longitudinal``,
        ``lateral``, ``vertical``, ``torsion``, ``tower``, ``cable``).

    Returns
    -------
    str
        One of :data:`MODE_TYPES`: ``tower`` or ``cable`` (whichever holds more) when the
        deck holds less than 10 % of the energy; else the deck motion with the largest share
        if it holds at least 40 % of the deck's energy; else ``other``.

    References
    ----------
    Thesis 6.8 (the bridge's modes named lateral bending, vertical bending and torsion,
    Figures 6.10 to 6.12).
    """
    deck = sum(share[k] for k in DECK_MOTIONS)
    if deck < 0.1:
        return "tower" if share["tower"] >= share["cable"] else "cable"
    kind = max(DECK_MOTIONS, key=lambda k: share[k])
    return kind if share[kind] >= 0.4 * deck else "other"


def bridge_modes(cfg: BridgeConfig, n_modes: int | None = None, base_dir=None) -> BridgeModes:
    """The bridge of a config with its lowest modes and their types.

    A generated (``cable_stayed``) or user (``fe_file``) FE model is assembled and solved
    for its lowest modes; a ``modes_file`` is read. Either way the modes are typed by
    :func:`energy_shares` and :func:`classify`.

    Parameters
    ----------
    cfg : BridgeConfig
        The config's ``bridge`` section (``model``, ``n_modes``, ``lumped_mass``).
    n_modes : int, optional
        Modes wanted [-]; default ``cfg.n_modes``. An FE model gives at most its number of
        free DOFs less one, a modes file at most the modes it holds.
    base_dir : str or path-like, optional
        Folder a relative ``model.path`` is resolved against (the config file's folder).

    Returns
    -------
    BridgeModes
        Frequencies [Hz] in increasing order, mass-normalised shapes, types and energy
        shares [-]; for an FE model also its layout, DOF map and K [N/m], M [kg].

    Raises
    ------
    ConfigError
        If a user's file is missing or malformed.

    References
    ----------
    Thesis 6.3 (the FE model, equation 6.11), 6.8 (the case-study bridge and its first
    modes: lateral 0.196 Hz, vertical 0.243 Hz, torsion 1.024 Hz).
    """
    n = n_modes or cfg.n_modes
    model_cfg = cfg.model
    if model_cfg.kind == "modes_file":
        given = read_modes_file(model_cfg, n, base_dir)
        rho_A, rho_J = modes_file_deck_mass(model_cfg.deck_width)
        shares = energy_shares(given.deck_x, given.deck_shapes, rho_A, rho_J)
        return BridgeModes(frequencies_hz=given.frequencies_hz, shapes=None, types=[classify(s) for s in shares],
                           shares=shares, layout=None, dof_map=None, K=None, M=None, deck_width=model_cfg.deck_width,
                           deck_x_given=given.deck_x, deck_shapes_given=given.deck_shapes)
    if model_cfg.kind == "fe_file":
        layout, width = read_fe_file(model_cfg, base_dir)
    else:
        layout, width = cable_stayed_layout(model_cfg), model_cfg.deck.width
    model = fe_model(layout)
    K, M, dof_map = assemble(model, lumped=cfg.lumped_mass)
    n = min(n, K.shape[0] - 1)
    freqs, shapes = solve_modes(K, M, n)
    shares = _mode_shares(layout, dof_map, shapes)
    return BridgeModes(freqs, shapes, [classify(s) for s in shares], shares, layout, dof_map, K, M, deck_width=width)
