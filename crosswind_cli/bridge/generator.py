"""Parametric finite-element layout of the thesis's two-tower cable-stayed bridge (thesis 6.3).

Global axes: X along the deck from the left abutment, Y across (to the left looking along
X, the side the wind comes from is chosen elsewhere), Z up from the tower bases.

* deck: one spine of 6-DOF beam elements along Y = 0 at the deck level, 0 <= X <= 2 side +
  main span, with the girder's section, mass and polar mass moment;
* cables: 3-DOF bar elements in two planes, semi-fan, anchored on the deck at Y = +- the
  plane offset (anchor nodes rigidly linked to the spine node at the same X) and on the
  tower legs at equal vertical spacing below the top, the longest cable at the top;
* towers: two inclined legs each (from Y = +- base half-spacing at Z = 0 to +- top
  half-spacing at the top), beams, joined by a cross beam just below the deck and one below
  the lowest cable anchor;
* supports: tower bases fixed; the deck rests on the towers' lower cross beams, on the
  abutments and on auxiliary piers in the side spans through bearings that hold it
  vertically, laterally and in torsion; the left tower's bearing also holds it
  longitudinally (fixed bearing), the others slide.

Every value the thesis does not give is a field of :class:`CableStayedBridge` with its
default documented in docs/assumptions.md ("Bridge").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..config.bridge import CableStayedBridge
from ..constants import GRAVITY
from .elements import ernst_modulus


@dataclass
class BridgeLayout:
    """Nodes, elements and constraints of a bridge, as plain arrays.

    Attributes
    ----------
    nodes : ndarray (n, 3)
        Node coordinates [m].
    beam_nodes : ndarray (n_b, 2) of int
        End nodes of the beam elements.
    beam_section : ndarray (n_b,) of int
        Index into ``beam_sections`` per beam.
    beam_ref : ndarray (n_b, 3)
        Reference vector of each beam's local x-y plane.
    beam_sections : list of dict
        E, G, A, Iy, Iz, J [Pa, Pa, m^2, m^4, m^4, m^4], rho_A [kg/m], rho_J [kg m^2/m], name.
    bar_nodes : ndarray (n_c, 2) of int
        End nodes of the cables (first: deck anchor, second: tower anchor).
    bar_area, bar_modulus, bar_rho_A, bar_tension : ndarray (n_c,)
        Steel area [m^2], effective modulus [Pa], mass per metre [kg/m], dead-load tension [N].
    supports : list of (int, tuple of 6 bool)
        Fixed DOFs (ux, uy, uz, rx, ry, rz) per supported node.
    rigid_links : list of (int, int)
        (master, slave): the slave node moves rigidly with the master.
    deck_nodes : ndarray of int
        The spine's nodes, in order of X.
    tower_nodes : ndarray of int
        Every node of the towers.
    info : dict
        Summary of the generated bridge: tower and auxiliary-pier positions X [m], cables per
        fan and in all [-], deck level and tower top Z [m], range of the cable areas [m^2].

    References
    ----------
    Thesis 6.3 (beams for deck and towers, bars for the cables) and 6.8 (the example bridge).
    """

    nodes: np.ndarray
    beam_nodes: np.ndarray
    beam_section: np.ndarray
    beam_ref: np.ndarray
    beam_sections: list[dict]
    bar_nodes: np.ndarray
    bar_area: np.ndarray
    bar_modulus: np.ndarray
    bar_rho_A: np.ndarray
    bar_tension: np.ndarray
    supports: list[tuple[int, tuple[bool, ...]]]
    rigid_links: list[tuple[int, int]]
    deck_nodes: np.ndarray
    tower_nodes: np.ndarray
    info: dict = field(default_factory=dict)

    @property
    def deck_x(self) -> np.ndarray:
        """Positions X of the deck-spine nodes along the bridge [m], increasing."""
        return self.nodes[self.deck_nodes, 0]


def cable_stayed_layout(cfg: CableStayedBridge) -> BridgeLayout:
    """Generate the two-tower cable-stayed bridge's layout from its parameters.

    The deck spine is divided at every cable station, tower, auxiliary pier and abutment,
    and subdivided to ``deck.element_length``; each tower leg is divided at the cross beams
    and the cable anchors and subdivided to ``towers.element_length``. Each cable is sized
    for the dead load it carries: half the deck weight over one cable spacing (two planes),
    divided by the sine of its inclination, at ``cables.dead_load_stress``; its modulus is
    Ernst's equivalent modulus at that stress (``cables.modulus = 'ernst'``) or E.

    Parameters
    ----------
    cfg : CableStayedBridge
        Spans and deck level [m], deck, cable and tower sections (SI; units per key).

    Returns
    -------
    BridgeLayout
        Nodes [m], beam and bar elements with their sections, the cables' areas [m^2],
        moduli [Pa], masses per metre [kg/m] and dead-load tensions [N], supports and rigid
        links (cable anchors to the spine).

    References
    ----------
    Thesis 6.3 (FE model of the long-span cable-stayed bridge) and 6.8 (688 m main span,
    34 m deck, two towers); Ernst (1965) for the cables' modulus. The values the thesis does
    not give are the documented defaults of :class:`~crosswind_cli.config.bridge.CableStayedBridge`.
    """
    deck, cab, tw = cfg.deck, cfg.cables, cfg.towers
    L_total = 2 * cfg.side_span + cfg.main_span
    x_towers = (cfg.side_span, cfg.side_span + cfg.main_span)
    z_deck = cfg.deck_level
    z_top = z_deck + tw.height_above_deck

    # cable stations along the deck, per tower: main-span side and side-span side
    half_main = 0.5 * cfg.main_span
    n_main = int(math.floor((half_main - 0.5 * cab.spacing_on_deck - cab.first_from_tower) / cab.spacing_on_deck)) + 1
    n_side = int(math.floor((cfg.side_span - 0.5 * cab.spacing_on_deck - cab.first_from_tower) / cab.spacing_on_deck)) + 1
    n_fan = min(n_main, n_side)
    offsets = cab.first_from_tower + cab.spacing_on_deck * np.arange(n_fan)
    stations = sorted({round(xt + s * o, 6) for xt in x_towers for o in offsets for s in (-1.0, 1.0)})

    # deck spine: element boundaries at every station, tower, abutment, subdivided to the target length
    n_aux = cfg.auxiliary_piers_per_side_span
    piers = [cfg.side_span * k / (n_aux + 1) for k in range(1, n_aux + 1)]
    piers += [L_total - x for x in piers]
    keys = sorted({0.0, L_total, *x_towers, *stations, *piers})
    xs: list[float] = []
    for a, b in zip(keys[:-1], keys[1:], strict=True):
        n = max(1, int(math.ceil((b - a) / deck.element_length - 1e-9)))
        xs.extend(a + (b - a) * np.arange(n) / n)
    xs.append(L_total)
    deck_x = np.array(xs)

    nodes: list[tuple[float, float, float]] = [(x, 0.0, z_deck) for x in deck_x]
    deck_nodes = np.arange(len(deck_x))

    def deck_node_at(x: float) -> int:
        k = int(np.argmin(np.abs(deck_x - x)))
        if abs(deck_x[k] - x) > 1e-6:
            raise RuntimeError(f"no deck node at X = {x}")
        return int(deck_nodes[k])

    beam_sections = [
        {"name": "deck", "E": deck.elastic_modulus, "G": deck.shear_modulus, "A": deck.area,
         "Iy": deck.inertia_vertical, "Iz": deck.inertia_lateral, "J": deck.torsion_constant,
         "rho_A": deck.mass_per_length, "rho_J": deck.mass_moment_per_length},
        {"name": "tower_leg", "E": tw.elastic_modulus, "G": tw.shear_modulus, "A": tw.area,
         "Iy": tw.inertia_transverse, "Iz": tw.inertia_longitudinal, "J": tw.torsion_constant,
         "rho_A": tw.density * tw.area, "rho_J": tw.density * (tw.inertia_longitudinal + tw.inertia_transverse)},
        {"name": "cross_beam", "E": tw.elastic_modulus, "G": tw.shear_modulus, "A": 0.5 * tw.area,
         "Iy": 0.5 * tw.inertia_transverse, "Iz": 0.5 * tw.inertia_longitudinal, "J": 0.5 * tw.torsion_constant,
         "rho_A": tw.density * 0.5 * tw.area, "rho_J": tw.density * 0.5 * (tw.inertia_longitudinal + tw.inertia_transverse)},
    ]
    beam_nodes: list[tuple[int, int]] = []
    beam_section: list[int] = []
    beam_ref: list[tuple[float, float, float]] = []
    # deck: local x along X, local y across (ref = global Y), so Iz (local) is lateral bending ...
    # here the section's "Iy" is for vertical bending: bending in the local x-z plane with z up.
    for a, b in zip(deck_nodes[:-1], deck_nodes[1:], strict=True):
        beam_nodes.append((int(a), int(b)))
        beam_section.append(0)
        beam_ref.append((0.0, 1.0, 0.0))

    # towers
    tower_nodes: list[int] = []
    supports: list[tuple[int, tuple[bool, ...]]] = []
    rigid_links: list[tuple[int, int]] = []
    bars: list[tuple[int, int]] = []
    bar_len_h: list[float] = []
    bar_sin: list[float] = []
    anchor_z = z_top - cab.spacing_on_tower * (n_fan - 1 - np.arange(n_fan))  # anchor k: offset k
    z_cross_low = z_deck - 0.5 * deck.depth - 1.0
    z_cross_high = anchor_z[0] - 5.0
    deck_bearings: list[int] = []
    for xt in x_towers:
        leg_nodes_by_side: dict[int, list[tuple[float, int]]] = {}
        for side in (-1.0, 1.0):
            def y_at(z, side=side):
                return side * (tw.base_half_spacing + (tw.top_half_spacing - tw.base_half_spacing) * z / z_top)

            z_keys = sorted({0.0, z_cross_low, z_cross_high, *anchor_z.tolist(), z_top})
            zs: list[float] = []
            for a, b in zip(z_keys[:-1], z_keys[1:], strict=True):
                n = max(1, int(math.ceil((b - a) / tw.element_length - 1e-9)))
                zs.extend(a + (b - a) * np.arange(n) / n)
            zs.append(z_top)
            ids = []
            for z in zs:
                nodes.append((xt, y_at(z), z))
                ids.append(len(nodes) - 1)
            tower_nodes.extend(ids)
            supports.append((ids[0], (True,) * 6))
            for a, b in zip(ids[:-1], ids[1:], strict=True):
                beam_nodes.append((a, b))
                beam_section.append(1)
                beam_ref.append((1.0, 0.0, 0.0))
            leg_nodes_by_side[int(side)] = list(zip(zs, ids, strict=True))

        def leg_node(side: int, z: float, legs=leg_nodes_by_side) -> int:
            for zz, nid in legs[side]:
                if abs(zz - z) < 1e-6:
                    return nid
            raise RuntimeError(f"no leg node at z = {z}")

        for zc in (z_cross_low, z_cross_high):
            a, b = leg_node(-1, zc), leg_node(1, zc)
            # cross beam in 4 elements
            pa, pb = np.array(nodes[a]), np.array(nodes[b])
            prev = a
            for k in range(1, 4):
                nodes.append(tuple(pa + (pb - pa) * k / 4))
                nid = len(nodes) - 1
                tower_nodes.append(nid)
                beam_nodes.append((prev, nid))
                beam_section.append(2)
                beam_ref.append((1.0, 0.0, 0.0))
                prev = nid
            beam_nodes.append((prev, b))
            beam_section.append(2)
            beam_ref.append((1.0, 0.0, 0.0))
        deck_bearings.append(deck_node_at(xt))

        # cables
        for side in (-1, 1):
            for k, off in enumerate(offsets):
                z_anchor = anchor_z[k]
                tower_anchor = leg_node(side, z_anchor)
                for direction in (-1.0, 1.0):
                    xd = xt + direction * off
                    spine = deck_node_at(xd)
                    nodes.append((xd, side * cab.plane_offset, z_deck))
                    anchor = len(nodes) - 1
                    rigid_links.append((spine, anchor))
                    bars.append((anchor, tower_anchor))
                    d = np.array(nodes[tower_anchor]) - np.array(nodes[anchor])
                    bar_len_h.append(float(math.hypot(d[0], d[1])))
                    bar_sin.append(float(d[2] / np.linalg.norm(d)))

    # bearings: vertical, lateral, torsion at the abutments and the towers; longitudinal at the left tower
    free_long = (False, True, True, True, False, False)
    fixed_long = (True, True, True, True, False, False)
    supports.append((int(deck_nodes[0]), free_long))
    supports.append((int(deck_nodes[-1]), free_long))
    supports.append((deck_bearings[0], fixed_long))
    supports.append((deck_bearings[1], free_long))
    for xp in piers:
        supports.append((deck_node_at(xp), free_long))

    # size the cables for the dead load they carry: each anchor carries its share of the
    # deck weight over one cable spacing, split between the two planes
    w = deck.mass_per_length * GRAVITY
    sin_a = np.array(bar_sin)
    tension = 0.5 * w * cab.spacing_on_deck / sin_a
    area = tension / cab.dead_load_stress
    gamma = cab.density * GRAVITY
    if cab.modulus == "ernst":
        modulus = np.asarray(ernst_modulus(cab.elastic_modulus, cab.dead_load_stress, gamma, np.array(bar_len_h)), dtype=float)
    else:
        modulus = np.full(len(bars), cab.elastic_modulus)

    return BridgeLayout(
        nodes=np.array(nodes, dtype=float),
        beam_nodes=np.array(beam_nodes, dtype=np.int64),
        beam_section=np.array(beam_section, dtype=np.int64),
        beam_ref=np.array(beam_ref, dtype=float),
        beam_sections=beam_sections,
        bar_nodes=np.array(bars, dtype=np.int64),
        bar_area=area,
        bar_modulus=modulus,
        bar_rho_A=cab.density * area,
        bar_tension=tension,
        supports=supports,
        rigid_links=rigid_links,
        deck_nodes=deck_nodes,
        tower_nodes=np.array(tower_nodes, dtype=np.int64),
        info={"x_towers": x_towers, "x_auxiliary_piers": sorted(piers), "cables_per_fan": n_fan, "n_cables": len(bars), "deck_level": z_deck,
              "tower_top": z_top, "cable_area_range": (float(area.min()), float(area.max()))},
    )
