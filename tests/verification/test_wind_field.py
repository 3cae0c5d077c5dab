"""Turbulent wind fields (thesis 4.3.1) against their targets: one-point PSD, variance,
coherence at two separations, Gaussian marginals, reproducibility, ill-conditioning, for both
methods (``recursive``, the default, and the thesis's ``double_indexed``); the recursive
method against its explicit sum and its cost linear in the points; the double-indexed
method bit for bit as before the recursive one was added."""

from __future__ import annotations

import hashlib
import math
import time
import warnings

import numpy as np
import pytest
from scipy import integrate, stats

from crosswind_cli.config.models import TurbulenceConfig
from crosswind_cli.wind.spectra import coherence, friction_velocity, kaimal, lumley_panofsky
from crosswind_cli.wind.spectral_representation import (
    coherence_conditioning,
    double_indexed_frequencies,
    simulate_field,
    simulate_field_recursive,
    single_indexed_frequencies,
)
from crosswind_cli.wind.turbulence import FieldWarning, generate_field

U = 10.0
CFG = TurbulenceConfig(height=10.0, spacing=5.0, time_step=0.1, coherence_decay=7.0)
METHODS = ["recursive", "double_indexed"]


def _field(seed, cfg=CFG, length=20.0, duration=600.0):
    return generate_field(cfg, U, length, duration, np.random.default_rng(seed), np.random.default_rng(seed + 10_000))


@pytest.fixture(scope="module", params=METHODS)
def ensemble(request):
    cfg = CFG.model_copy(update={"method": request.param})
    return [_field(s, cfg) for s in range(24)]


def test_spectra_closed_form_variances():
    # Kaimal integrates to 6 u*^2; Lumley-Panofsky (literature) to about 1.67 u*^2, as printed to about 0.50
    us = friction_velocity(U, 10.0, 0.05)
    n = np.logspace(-6, 4, 200001)
    assert integrate.trapezoid(kaimal(n, 10.0, U, us), n) == pytest.approx(6.0 * us**2, rel=0.01)
    assert integrate.trapezoid(lumley_panofsky(n, 10.0, U, us, "literature"), n) == pytest.approx(1.67 * us**2, rel=0.02)
    assert integrate.trapezoid(lumley_panofsky(n, 10.0, U, us, "as_printed"), n) == pytest.approx(0.50 * us**2, rel=0.03)


def _band_variance(spectrum, f_lo, f_hi):
    n = np.linspace(f_lo, f_hi, 20001)
    return integrate.trapezoid(spectrum(n), n)


def test_default_method_is_recursive():
    assert TurbulenceConfig().method == "recursive"
    assert "recursion" in _field(0, length=10.0, duration=10.0).attrs["method"]


def test_variance_matches_the_spectrum_integral(ensemble):
    fld = ensemble[0]
    us = fld.u_star
    nyq = 0.5 / CFG.time_step
    f_min = 1.0 / (fld.t[-1] + CFG.time_step)
    target_u = _band_variance(lambda n: kaimal(n, 10.0, U, us), f_min, nyq)
    target_w = _band_variance(lambda n: lumley_panofsky(n, 10.0, U, us), f_min, nyq)
    var_u = np.mean([f.u.var(axis=1).mean() for f in ensemble])
    var_w = np.mean([f.w.var(axis=1).mean() for f in ensemble])
    assert var_u == pytest.approx(target_u, rel=0.08)
    assert var_w == pytest.approx(target_w, rel=0.05)


def test_ensemble_psd_matches_target(ensemble):
    dt = CFG.time_step
    us = ensemble[0].u_star
    psd = []
    for f in ensemble:
        x = f.u[0] - f.u[0].mean()
        X = np.fft.rfft(x)
        psd.append(2.0 * dt / len(x) * np.abs(X) ** 2)  # one-sided periodogram [m^2/s^2/Hz]
    psd = np.mean(psd, axis=0)
    freqs = np.fft.rfftfreq(len(ensemble[0].t), dt)
    for lo, hi in [(0.02, 0.05), (0.1, 0.3), (0.5, 1.5), (2.0, 4.0)]:
        sel = (freqs >= lo) & (freqs < hi)
        est = integrate.trapezoid(psd[sel], freqs[sel])
        tgt = integrate.trapezoid(kaimal(freqs[sel], 10.0, U, us), freqs[sel])
        # 24 realisations x many bins: a few % sampling error
        assert est == pytest.approx(tgt, rel=0.12), (lo, hi)


@pytest.mark.parametrize("sep_points", [1, 3])
def test_coherence_matches_target(ensemble, sep_points):
    dt = CFG.time_step
    sxy = 0
    sxx = 0
    syy = 0
    for f in ensemble:
        X = np.fft.rfft(f.u[0] - f.u[0].mean())
        Y = np.fft.rfft(f.u[sep_points] - f.u[sep_points].mean())
        sxy = sxy + X * np.conj(Y)
        sxx = sxx + np.abs(X) ** 2
        syy = syy + np.abs(Y) ** 2
    freqs = np.fft.rfftfreq(len(ensemble[0].t), dt)
    delta = sep_points * CFG.spacing
    for lo, hi in [(0.02, 0.05), (0.05, 0.1), (0.1, 0.2)]:
        sel = (freqs >= lo) & (freqs < hi)
        est = np.real(sxy[sel]).sum() / np.sqrt(sxx[sel].sum() * syy[sel].sum())
        tgt = float(np.mean(coherence(freqs[sel], delta, CFG.coherence_decay, U)))
        assert est == pytest.approx(tgt, abs=0.06), (delta, lo, hi, est, tgt)


def test_gaussian_marginals(ensemble):
    x = np.concatenate([f.u[2] for f in ensemble])
    x = (x - x.mean()) / x.std()
    assert abs(stats.skew(x)) < 0.1
    assert abs(stats.kurtosis(x)) < 0.2


@pytest.mark.parametrize("method", METHODS)
def test_reproducible_by_seed(method):
    cfg = CFG.model_copy(update={"method": method})
    a = _field(3, cfg, length=10.0, duration=60.0)
    b = _field(3, cfg, length=10.0, duration=60.0)
    c = _field(4, cfg, length=10.0, duration=60.0)
    assert np.array_equal(a.u, b.u) and np.array_equal(a.w, b.w)
    assert not np.array_equal(a.u, c.u)


@pytest.mark.parametrize("method", METHODS)
def test_fine_spacing_is_reported_and_still_right(method):
    """Points 0.1 um apart: the coherence matrix is numerically singular (numpy's Cholesky
    of it fails); the closed-form factor (and its recursion) does not, the field comes out
    identical at neighbours, and a warning says why."""
    cfg = TurbulenceConfig(height=10.0, spacing=1e-7, time_step=0.1, spectrum_w=None, method=method)
    # the matrix itself is numerically singular at the lowest frequencies
    n_points = 11
    fld_duration = 60.0
    d_omega = 2 * math.pi / (601 * 0.1)
    c = math.exp(-cfg.coherence_decay / (2 * math.pi * U) * cfg.spacing * d_omega / n_points)
    matrix = c ** np.abs(np.subtract.outer(np.arange(n_points), np.arange(n_points)))
    assert np.linalg.cond(matrix) > 1e10
    with pytest.raises(np.linalg.LinAlgError):
        np.linalg.cholesky(matrix - 1e-9 * np.eye(n_points))  # round-off makes it indefinite
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fld = generate_field(cfg, U, 1e-6, fld_duration, np.random.default_rng(1), np.random.default_rng(2))
    assert any(issubclass(w.category, FieldWarning) for w in caught)
    assert fld.attrs["ill_conditioned"]
    assert np.isfinite(fld.u).all()
    assert np.max(np.abs(fld.u[0] - fld.u[-1])) < 0.05 * fld.u[0].std()
    assert fld.u[0].std() > 0.5 * fld.u_star


# simulate_field (double-indexed) of the case below, written before the recursive method was
# added (float.hex, bit for bit; numpy 2 / scipy's pocketfft on this machine)
THESIS_SMALL = [
    "-0x1.356d70d1084cdp-1", "-0x1.2f053c6e02c1ep+0", "-0x1.fdfe57d3785a4p-2", "0x1.a736b53cc83abp-1",
    "0x1.457e527305e4bp-1", "0x1.19a92fd181e1ap+1", "0x1.e7bd423ce1d75p+0", "0x1.42d85cbbbc8a0p-1",
    "0x1.6e04c501cf80ep+0", "-0x1.b7e35101a1787p-2", "0x1.6edc32c830572p-4", "0x1.08985e3381e5dp-1",
    "0x1.968a486540fb1p-1", "0x1.1875056527d04p-3", "0x1.e24365f3471fcp-3", "-0x1.0f955e125747ep+0",
    "-0x1.08cb0c66fe915p-1", "-0x1.3c379ed1f62afp-1", "-0x1.2a893797017fcp+0", "0x1.9c5b8fcd861e6p-1",
    "0x1.435884f1366e4p+0", "0x1.068bcb55c1c3ep-1", "0x1.1eb392afa62fbp-1", "0x1.f8b248044fa07p-1",
]
# sha256 of u and w of generate_field (height 10 m, 5 m, 0.1 s; U = 10 m/s; 20 m x 30 s; seeds
# 5 and 6), written by the same code before the change
THESIS_FIELD_SHA256 = (
    "bd6e15584dca7b13cfe14289d665cd1718d6803939b3df3971dbb21667546977",
    "048334ea919f715c55938b02477582fbeec83297fbe757b04f1e3c16291dff32",
)


def test_double_indexed_is_bit_identical_to_the_thesis_code():
    """method: double_indexed (and the road, which calls simulate_field) reproduce the
    outputs of the code before the recursive method, bit for bit."""
    n, n_freq, n_samples = 3, 4, 8
    d_omega = 2 * math.pi / (n_samples * 0.5)
    omega = double_indexed_frequencies(n, n_freq, d_omega)
    amplitude = np.sqrt(2 * d_omega / (1 + omega**2))
    phases = np.random.default_rng(2024).uniform(0, 2 * math.pi, size=omega.shape)
    out = simulate_field(amplitude, omega, 0.3, 2.0, n_samples, phases)
    assert [float(v).hex() for v in out.ravel()] == THESIS_SMALL
    cfg = TurbulenceConfig(height=10.0, spacing=5.0, time_step=0.1, method="double_indexed")
    fld = generate_field(cfg, U, 20.0, 30.0, np.random.default_rng(5), np.random.default_rng(6))
    assert fld.u.shape == (5, 308)
    assert (hashlib.sha256(fld.u.tobytes()).hexdigest(), hashlib.sha256(fld.w.tobytes()).hexdigest()) == \
        THESIS_FIELD_SHA256


@pytest.mark.parametrize("n_samples", [16, 15])  # with and without the Nyquist bin
def test_recursive_is_the_cholesky_sum(n_samples):
    """The recursion equals the explicit sum f_j = Re sum_k A_k sum_m G_jm(omega_k) xi_mk
    exp(i omega_k t) with the closed-form factor G of 4.30, whatever the block of points."""
    from crosswind_cli.wind import spectral_representation as sr

    n, n_freq, h, a, delta = 6, n_samples // 2, 0.5, 0.3, 2.0
    d_omega = 2 * math.pi / (n_samples * h)
    omega = single_indexed_frequencies(n_freq, d_omega)
    amplitude = np.sqrt(2 * d_omega / (1 + omega**2))
    xi = np.random.default_rng(3).standard_normal((n, n_freq, 2))
    xi = (xi[..., 0] + 1j * xi[..., 1]) / math.sqrt(2)
    r = np.exp(-a * delta * omega)
    j = np.arange(n)
    lag = j[:, None] - j[None, :]
    g = np.where(lag[..., None] >= 0, r ** np.abs(lag)[..., None], 0.0)
    g[:, 1:, :] *= np.sqrt(1 - r**2)
    t = np.arange(n_samples) * h
    ref = np.real((amplitude * np.einsum("jmk,mk->jk", g, xi)) @ np.exp(1j * np.outer(omega, t)))
    for block in (sr._RECURSIVE_BLOCK_ELEMENTS, 2 * (n_samples // 2 + 1)):
        old, sr._RECURSIVE_BLOCK_ELEMENTS = sr._RECURSIVE_BLOCK_ELEMENTS, block
        try:
            out = simulate_field_recursive(amplitude, omega, a, delta, n, n_samples, np.random.default_rng(3))
        finally:
            sr._RECURSIVE_BLOCK_ELEMENTS = old
        np.testing.assert_allclose(out, ref, rtol=0, atol=1e-13)


def test_recursive_cost_is_linear_in_the_points():
    """100 and 400 points (5 m) over 150 s at 0.05 s: the double-indexed method's cost grows
    16-fold, the recursive one's about 4-fold. CPU time of this thread (one FFT worker), the
    best of 7, so that other processes on the machine do not count."""
    n_samples, dt = 3024, 0.05
    d_omega = 2 * math.pi / (n_samples * dt)
    omega = single_indexed_frequencies(n_samples // 2, d_omega)
    amplitude = np.sqrt(2 * d_omega * kaimal(omega / (2 * math.pi), 10.0, U, 0.9) / (2 * math.pi))
    decay = CFG.coherence_decay / (2 * math.pi * U)

    def seconds(n_points):
        best = math.inf
        for _ in range(7):
            t0 = time.thread_time()
            simulate_field_recursive(amplitude, omega, decay, 5.0, n_points, n_samples, np.random.default_rng(0),
                                     workers=1)
            best = min(best, time.thread_time() - t0)
        return best

    seconds(10)  # warm
    ratio = seconds(400) / seconds(100)
    assert ratio < 8.0, ratio


@pytest.mark.parametrize("c", [0.1, 0.9, 0.9999])
@pytest.mark.parametrize("n_points", [1, 2, 37, 300])
def test_tridiagonal_conditioning_equals_the_matrix(c, n_points):
    """The recursive method's O(n) condition number (the tridiagonal inverse) is the matrix's."""
    x = -math.log(c)
    full = coherence_conditioning(x, 1.0, 1.0, n_points)
    fast = coherence_conditioning(x, 1.0, 1.0, n_points, tridiagonal=True)
    assert fast == pytest.approx(full, rel=1e-9)
