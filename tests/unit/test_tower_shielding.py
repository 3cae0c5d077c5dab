"""The tower's shielding ratios (thesis 8.5-8.8): the Gaussian multi-peak form, the default
set's reconstruction from Table 7.5, the kernel's evaluation, and the fits of `cw aero fit`."""

from __future__ import annotations

import math

import numpy as np
import pytest

from crosswind_cli.aerodynamics.tower_shielding import (
    fit_cubic,
    fit_gaussian_multipeak,
    gaussian_multipeak,
    pack_towers,
    reconstruct_thesis_shielding,
    shielding_ratios,
    tower_cfd_table,
    tower_shielding,
)
from crosswind_cli.config.towers import ShieldingSet


def thesis_set() -> ShieldingSet:
    d = dict(reconstruct_thesis_shielding())
    d.pop("reconstruction")
    return ShieldingSet.model_validate(d)


def test_the_shipped_preset_is_the_reconstruction():
    """data/shielding/thesis_tower.yaml (what configs load) holds the numbers the derivation
    gives (to rounding across machines: the downstream width is an optimiser's result)."""
    from crosswind_cli.config.presets import load_shielding_source

    shipped = ShieldingSet.model_validate(load_shielding_source("thesis_tower"))
    derived = thesis_set()
    assert shipped.name == derived.name == "thesis_tower"
    assert shipped.position_range == derived.position_range and shipped.yaw_range == derived.yaw_range
    assert set(shipped.ratios) == set(derived.ratios)
    for name, ratio in derived.ratios.items():
        for part in ("sr0", "sr1"):
            a, b = getattr(shipped.ratios[name], part), getattr(ratio, part)
            assert a.offset == b.offset
            np.testing.assert_allclose(np.array(a.peaks), np.array(b.peaks), rtol=1e-7, atol=1e-12)


def test_gaussian_peak_area_and_width():
    z = np.linspace(-200, 200, 40001)
    y = gaussian_multipeak(z, 0.0, [(3.0, 10.0, 8.0)])
    assert np.trapezoid(y, z) == pytest.approx(3.0, rel=1e-9)  # A is the area (8.8)
    half = z[y >= 0.5 * y.max()]
    assert half[-1] - half[0] == pytest.approx(8.0, abs=0.02)  # w is the full width at half maximum


def test_reconstruction_honours_table_7_5_and_the_described_shape():
    rec = reconstruct_thesis_shielding()["reconstruction"]
    for name, tol in (("S", 0.05), ("L", 0.5), ("Y", 0.2), ("R", 0.5)):
        for yaw in ("yaw30", "yaw60"):
            data, fit = np.array(rec[name][yaw]["data"]), np.array(rec[name][yaw]["fit"])
            assert np.max(np.abs(data - fit)) <= tol, (name, yaw, data, fit)
    s = thesis_set()
    z = np.linspace(-94.5, 94.5, 1891)
    for yaw in (30.0, 45.0, 60.0):
        sr = shielding_ratios(s, yaw, z)["S"]
        # the side force falls behind the tower (about Z_V = 0) and peaks on both sides,
        # the downstream peak higher; far away SR returns to 1
        k_min = int(np.argmin(sr))
        assert abs(z[k_min]) < 3.0 and sr[k_min] < 0.5
        up = sr[z < -5].max()
        down = sr[z > 5].max()
        assert down > up > 1.0
        assert abs(sr[0] - 1.0) < 1e-3 and abs(sr[-1] - 1.0) < 1e-3
    assert np.all(shielding_ratios(s, 45.0, z)["P"] == 1.0)  # pitch left unshielded (documented)
    assert tower_cfd_table()["tower_width"] == pytest.approx(tower_cfd_table()["vehicle_length"] / 1.35, rel=1e-3)


def test_kernel_evaluation_matches_the_python_one():
    s = thesis_set()
    t0 = 3
    p = np.zeros(t0 + 216)
    x_tower, width, head = 500.0, 10.0, 6.7
    p[t0:] = pack_towers([x_tower, 900.0], width, head, s, True)
    for X, yaw in ((480.0, 40.0), (497.0, 30.0), (505.0, 55.0), (520.0, 60.0), (890.0, 45.0)):
        z, *sr = tower_shielding(p, t0, X, yaw)
        nearest = x_tower if abs(X - x_tower) < abs(X - 900.0) else 900.0
        assert z == pytest.approx(X + head - (nearest + 0.5 * width))
        ref = shielding_ratios(s, yaw, np.array([z]))
        for k, name in enumerate("SLPYR"):
            assert sr[k] == pytest.approx(float(ref[name][0]), rel=1e-12)
    # yaw outside the data's 30-60 deg is clamped; far away, or switched off, SR = 1
    assert tower_shielding(p, t0, 500.0, 10.0)[1:] == tower_shielding(p, t0, 500.0, 30.0)[1:]
    assert tower_shielding(p, t0, 100.0, 45.0)[1:] == (1.0,) * 5
    p[t0:] = pack_towers([x_tower], width, head, s, False)
    assert tower_shielding(p, t0, 500.0, 45.0)[1:] == (1.0,) * 5
    p[t0:] = 0.0
    z, *sr = tower_shielding(p, t0, 500.0, 45.0)
    assert math.isnan(z) and sr == [1.0] * 5


def test_fits_recover_known_functions():
    yaw = np.linspace(0, 90, 10)
    c_true = np.array([0.1, 0.05, -1e-4, 2e-6])
    c, res = fit_cubic(yaw, np.polynomial.polynomial.polyval(yaw, c_true))
    np.testing.assert_allclose(c, c_true, rtol=1e-8, atol=1e-12)
    assert np.max(np.abs(res)) < 1e-10
    z = np.linspace(-80, 80, 161)
    peaks = [(-10.0, 0.0, 12.0), (6.0, 20.0, 18.0)]
    off, got, res = fit_gaussian_multipeak(z, gaussian_multipeak(z, 1.0, peaks), 2, offset=1.0)
    assert off == 1.0
    got = sorted(got, key=lambda p: p[1])
    for (A, zc, w), (A0, zc0, w0) in zip(got, sorted(peaks, key=lambda p: p[1]), strict=True):
        assert A == pytest.approx(A0, rel=1e-4) and zc == pytest.approx(zc0, abs=1e-3) and w == pytest.approx(w0, rel=1e-4)
    with pytest.raises(ValueError, match="cannot fit"):
        fit_gaussian_multipeak(z[:4], z[:4], 2)


def test_tower_run_records_the_passage(case_factory):
    from crosswind_cli.simulation import simulate

    def run(varying):
        return simulate(case_factory(
            vehicle={"speed": "80 km/h"}, towers={"positions": [120.0], "varying_coefficients": varying},
            simulation={"distance": 150.0}, road={"kind": "smooth"}, driver={"enabled": True},
            wind={"mean_speed": 20.0, "gust": None, "ramp_time": 2.0}, aerodynamics={"vehicle": "deck"},
            assessment={"window": "towers"}))

    r, r0 = run(True), run(False)
    h = r.history
    assert h["shielding_ratio"].shape == (len(h["t"]), 5)
    near = np.abs(h["body_X"] - 120.0) < 5.0
    assert h["shielding_ratio"][near, 0].min() < 0.6  # the side force falls behind the tower
    assert np.all(r0.history["shielding_ratio"] == 1.0)
    assert r.metrics.max_wind_in_window == pytest.approx(20.0)
    # the tower pushes the lorry: a larger lateral excursion in the window than without it
    assert r.metrics.max_lateral > r0.metrics.max_lateral
