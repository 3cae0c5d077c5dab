"""Bridges users bring: an FE model in YAML and modes in CSV or HDF5 give the same bridge, and
a user's FE model is typed from its own tower members, whatever their section's index."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import yaml

from crosswind_cli.bridge.modes import DECK_MOTIONS, bridge_modes, tower_section
from crosswind_cli.bridge.user_files import write_fe_yaml
from crosswind_cli.config.bridge import BridgeConfig
from crosswind_cli.config.loading import ConfigError
from crosswind_cli.results.files import write_modes


@pytest.fixture(scope="module")
def generated():
    return bridge_modes(BridgeConfig(), 12)


def test_fe_yaml_round_trip(tmp_path, generated):
    path = tmp_path / "bridge.yaml"
    write_fe_yaml(generated.layout, generated.deck_width, path)
    m = bridge_modes(BridgeConfig.model_validate({"model": {"kind": "fe_file", "path": str(path)}}), 12)
    np.testing.assert_allclose(m.frequencies_hz, generated.frequencies_hz, rtol=1e-6)
    assert m.types == generated.types


def test_modes_hdf5_and_csv_round_trip(tmp_path, generated):
    h5 = tmp_path / "modes.h5"
    write_modes(h5, generated, "x: 1\n", "0" * 64)
    m = bridge_modes(BridgeConfig.model_validate({"model": {"kind": "modes_file", "path": str(h5)}}), 12)
    np.testing.assert_allclose(m.frequencies_hz, generated.frequencies_hz)
    np.testing.assert_allclose(m.deck_shapes()[:, :, 1:4], generated.deck_shapes()[:, :, 1:4])
    # a modes file carries only the deck: tower modes cannot be told apart there
    deck_kinds = {"lateral", "vertical", "torsion", "longitudinal"}
    for a, b in zip(m.types, generated.types, strict=True):
        if b in deck_kinds:
            assert a == b
    # the same as the CSV long format
    rows = []
    shapes = generated.deck_shapes()
    for i, f in enumerate(generated.frequencies_hz):
        for k, x in enumerate(generated.deck_x):
            rows.append({"mode": i + 1, "frequency_hz": f, "x": x, "lateral": shapes[i, k, 1],
                         "vertical": shapes[i, k, 2], "torsion": shapes[i, k, 3]})
    path = tmp_path / "modes.csv"
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    c = bridge_modes(BridgeConfig.model_validate({"model": {"kind": "modes_file", "path": str(path)}}), 12)
    np.testing.assert_allclose(c.frequencies_hz, generated.frequencies_hz, rtol=1e-12)
    np.testing.assert_allclose(c.deck_shapes()[:, :, 2], shapes[:, :, 2], rtol=1e-9, atol=1e-15)


def test_bad_bridge_files_are_config_errors(tmp_path):
    with pytest.raises(ConfigError, match="file not found"):
        bridge_modes(BridgeConfig.model_validate({"model": {"kind": "fe_file", "path": str(tmp_path / "no.yaml")}}))
    bad = tmp_path / "bad.yaml"
    bad.write_text("nodes: [[0, 0, 0]]\n")
    with pytest.raises(ConfigError, match="bad bridge model"):
        bridge_modes(BridgeConfig.model_validate({"model": {"kind": "fe_file", "path": str(bad)}}))


def test_modes_file_shares_weighted_as_the_fe_model(tmp_path, generated):
    """One weighting for both paths: a modes file's deck shares are the FE model's deck shares
    renormalised over the deck (a modes file has no tower or cable)."""
    h5 = tmp_path / "modes.h5"
    write_modes(h5, generated, "x: 1\n", "0" * 64)
    m = bridge_modes(BridgeConfig.model_validate({"model": {"kind": "modes_file", "path": str(h5)}}), 12)
    for given, fe in zip(m.shares, generated.shares, strict=True):
        deck = sum(fe[k] for k in DECK_MOTIONS)
        for k in DECK_MOTIONS:
            assert given[k] == pytest.approx(fe[k] / deck, rel=1e-9, abs=1e-15)
        assert given["tower"] == given["cable"] == 0.0


# a small single-tower cable-stayed bridge in the FE-file format: a 160 m deck on two piers,
# an H-tower of two legs (10 m elements) with a cross beam at the top, 8 stays in two planes
SECTIONS = {  # E, G [Pa], A [m^2], Iy, Iz, J [m^4], rho_A [kg/m], rho_J [kg m^2/m]
    "tower": {"E": 3.5e10, "G": 1.4e10, "A": 20.0, "Iy": 80.0, "Iz": 120.0, "J": 150.0, "rho_A": 52000.0,
              "rho_J": 1.0e6},
    "pier": {"E": 3.5e10, "G": 1.4e10, "A": 5.0, "Iy": 10.0, "Iz": 10.0, "J": 15.0, "rho_A": 500.0, "rho_J": 1.0e3},
    "deck": {"E": 2.1e11, "G": 8.0e10, "A": 1.0, "Iy": 2.0, "Iz": 40.0, "J": 5.0, "rho_A": 12000.0, "rho_J": 6.0e5},
    "cross_beam": {"E": 3.5e10, "G": 1.4e10, "A": 10.0, "Iy": 40.0, "Iz": 40.0, "J": 60.0, "rho_A": 26000.0,
                   "rho_J": 5.0e5},
}


def small_bridge(order: list[str]) -> dict:
    """The FE-file mapping of the small bridge with its beam sections listed in ``order``."""
    idx = {name: k for k, name in enumerate(order)}
    nodes: list[list[float]] = []
    beams, supports, tower, bars, links = [], [], [], [], []

    def node(x, y, z) -> int:
        nodes.append([float(x), float(y), float(z)])
        return len(nodes) - 1

    deck = [node(x, 0.0, 20.0) for x in range(0, 161, 10)]
    beams += [[a, b, idx["deck"], 0.0, 1.0, 0.0] for a, b in zip(deck[:-1], deck[1:], strict=True)]
    for end in (deck[0], deck[-1]):  # a pier of one element under each end of the deck
        base = node(nodes[end][0], 0.0, 0.0)
        beams.append([base, end, idx["pier"], 1.0, 0.0, 0.0])
        supports.append([base, 1, 1, 1, 1, 1, 1])
    legs = {}
    for y in (-12.0, 12.0):
        ids = [node(80.0, y, z) for z in range(0, 71, 10)]
        supports.append([ids[0], 1, 1, 1, 1, 1, 1])
        beams += [[a, b, idx["tower"], 1.0, 0.0, 0.0] for a, b in zip(ids[:-1], ids[1:], strict=True)]
        legs[y] = ids
        tower += ids
    top = node(80.0, 0.0, 70.0)
    tower.append(top)
    beams += [[legs[-12.0][-1], top, idx["cross_beam"], 1.0, 0.0, 0.0],
              [top, legs[12.0][-1], idx["cross_beam"], 1.0, 0.0, 0.0]]
    for y, ids in legs.items():
        for on_tower, off in ((ids[-1], 60.0), (ids[-2], 30.0)):
            for side in (-1.0, 1.0):
                anchor = node(80.0 + side * off, y, 20.0)
                links.append([deck[round((80.0 + side * off) / 10.0)], anchor])
                bars.append([anchor, on_tower, 0])
    return {"deck_width": 30.0, "nodes": nodes, "beam_sections": [SECTIONS[k] for k in order], "beams": beams,
            "bar_sections": [{"E": 1.95e11, "A": 0.004, "rho_A": 34.0}], "bars": bars,
            "bar_tension": [1.5e6] * len(bars), "supports": supports, "rigid_links": links, "deck_nodes": deck,
            "tower_nodes": tower}


def small_bridge_modes(tmp_path, order):
    path = tmp_path / f"small_{'_'.join(order)}.yaml"
    path.write_text(yaml.safe_dump(small_bridge(order), default_flow_style=None), encoding="utf-8")
    return bridge_modes(BridgeConfig.model_validate({"model": {"kind": "fe_file", "path": str(path)}}), 12)


def test_tower_modes_of_a_user_model_whose_tower_is_not_section_1(tmp_path):
    """The tower is section 0 and section 1 a light pier: the tower's mass is taken from the
    beams between the tower nodes, so the tower modes (over 90 % of phi^T M phi in the tower
    nodes' DOFs) are typed tower and the deck modes by their deck motion; listing the
    sections in another order (the tower as section 1) changes nothing."""
    order = ["tower", "pier", "deck", "cross_beam"]
    m = small_bridge_modes(tmp_path, order)
    assert tower_section(m.layout) == order.index("tower")
    energy = m.shapes * (m.M @ m.shapes)  # per reduced DOF and mode, columns add up to 1
    owner = m.dof_map.free // 6
    in_tower = np.isin(owner, m.layout.tower_nodes)
    in_deck = np.isin(owner, m.layout.deck_nodes)  # the cable anchors are slaves of the spine
    tower_fraction, deck_fraction = energy[in_tower].sum(0), energy[in_deck].sum(0)
    np.testing.assert_allclose(energy.sum(0), 1.0, rtol=1e-8)
    tower_modes = np.flatnonzero(tower_fraction > 0.9)
    deck_modes = np.flatnonzero(deck_fraction > 0.9)
    assert len(tower_modes) >= 3 and len(deck_modes) >= 5
    assert [m.types[k] for k in tower_modes] == ["tower"] * len(tower_modes)
    assert all(m.types[k] in DECK_MOTIONS for k in deck_modes)
    assert {"lateral", "vertical", "torsion"} <= {m.types[k] for k in deck_modes}
    # the same bridge with its sections listed in another order
    other = small_bridge_modes(tmp_path, ["deck", "tower", "cross_beam", "pier"])
    np.testing.assert_allclose(other.frequencies_hz, m.frequencies_hz, rtol=1e-9)
    assert other.types == m.types
