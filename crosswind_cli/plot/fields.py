"""Figures of the inputs a run drives through: the turbulent wind field (``cw wind``, kind
``wind``) and the road roughness (``cw road``, kind ``road``)."""

from __future__ import annotations

import math

import numpy as np

from ..config.models import CaseConfig
from ..results.reading import ResultsFile
from .style import Canvas, axis_label, convert, legend, log_frequency_axis, num, unit_label

ROAD_SHOWN = 100.0
"""Length of road drawn from the start [m]."""


def draw_wind(canvas: Canvas, data: ResultsFile, case: CaseConfig) -> None:
    """The figures of a wind file: ``wind_field.png`` (the fluctuations u and w [m/s] over
    time [s] and position along the road [m]) and ``wind_histories.png`` (the histories at the
    first point and the one-point spectra [(m/s)^2/Hz] against the Kaimal and Lumley-Panofsky
    targets).

    Parameters
    ----------
    canvas : Canvas
        Where the figures go.
    data : ResultsFile
        The wind file (``/wind`` with ``t``, ``x``, ``u``, ``w`` and the attributes
        ``mean_speed``, ``u_star``, ``height``, ``w_spectrum``).
    case : CaseConfig
        Its validated config (the turbulence height [m] when the file does not store it).
    """
    g = data.groups["wind"]
    t = np.asarray(g["t"], dtype=float)
    x = np.asarray(g["x"], dtype=float)
    u = np.atleast_2d(np.asarray(g["u"], dtype=float))
    w = np.atleast_2d(np.asarray(g["w"], dtype=float))
    mean = float(g.attrs.get("mean_speed", np.nan))
    u_star = float(g.attrs.get("u_star", np.nan))
    turbulence = case.wind.turbulence
    height = float(g.attrs.get("height", turbulence.height if turbulence is not None else np.nan))
    dt = float(t[1] - t[0]) if t.size > 1 else np.nan
    dx = float(x[1] - x[0]) if x.size > 1 else np.nan
    summary = (
        f"mean wind {num(mean)} m/s at {num(height)} m height, u* = {num(u_star)} m/s; {x.size} points {num(dx)} m "
        f"apart, {t.size} times {num(dt)} s apart; std u = {np.std(u):.3g} m/s, std w = {np.std(w):.3g} m/s"
    )
    unit_u = unit_label(g.units.get("u", "m/s"))
    unit_w = unit_label(g.units.get("w", "m/s"))

    fig, axes = canvas.figure(2, 1, size=(10.0, 7.5), sharex=True)
    extent = ((t[0] - dt / 2, t[-1] + dt / 2, x[0] - dx / 2, x[-1] + dx / 2) if x.size > 1
              else (t[0], t[-1], x[0] - 0.5, x[0] + 0.5))
    for ax, values, quantity, unit in (
        (axes[0], u, "u: horizontal fluctuation normal to the road", unit_u),
        (axes[1], w, "w: vertical fluctuation (up +)", unit_w),
    ):
        lim = float(np.nanpercentile(np.abs(values), 99.5)) or 1.0
        im = ax.imshow(values, origin="lower", aspect="auto", extent=extent, cmap="RdBu_r", vmin=-lim, vmax=lim,
                       interpolation="nearest")
        ax.grid(True, color="black", alpha=0.15)
        ax.set_ylabel(axis_label("position along the road x", g.units.get("x", "m")))
        ax.set_title(quantity)
        cb = fig.colorbar(im, ax=ax, pad=0.01, extend="both")
        cb.set_label(f"{quantity.split(':')[0]} [{unit}]")
    axes[-1].set_xlabel(axis_label("time t", g.units.get("t", "s")))
    canvas.save(fig, "wind_field.png", "Turbulent wind field along the road (fluctuations about the mean)", summary)

    fig, (ax1, ax2) = canvas.figure(2, 1, size=(10.0, 7.5))
    ax1.plot(t, u[0], lw=0.8, color="tab:blue", label="u (normal to the road)")
    ax1.plot(t, w[0], lw=0.8, color="tab:red", label="w (vertical)")
    ax1.set_xlim(t[0], t[-1])
    ax1.set_xlabel(axis_label("time t", g.units.get("t", "s")))
    ax1.set_ylabel(axis_label("wind fluctuation", g.units.get("u", "m/s")))
    ax1.set_title(f"time histories at the first point, x = {num(x[0])} m")
    legend(ax1, loc="upper right", ncols=2)
    _wind_psd(ax2, u, w, dt, height, mean, u_star, str(g.attrs.get("w_spectrum", "")), unit_u)
    canvas.save(fig, "wind_histories.png", "Wind fluctuations: time histories and one-point spectra", summary)


def _wind_psd(ax, u, w, dt, height, mean, u_star, w_spectrum, unit) -> None:
    """Welch spectra of u and w (mean over the points) and their targets, on ``ax``."""
    from scipy.signal import welch

    from ..wind.spectra import kaimal, lumley_panofsky

    n_t = u.shape[-1]
    nper = int(min(n_t, 2 ** max(4, int(math.log2(max(n_t // 4, 16))))))
    fs = 1.0 / dt
    f, su = welch(u, fs=fs, nperseg=nper, axis=-1)
    _, sw = welch(w, fs=fs, nperseg=nper, axis=-1)
    keep = f > 0
    f, su, sw = f[keep], np.mean(np.atleast_2d(su), axis=0)[keep], np.mean(np.atleast_2d(sw), axis=0)[keep]
    ax.loglog(f, su, color="tab:blue", lw=1.0, label=f"u, simulated (Welch, mean over {u.shape[0]} points)")
    ax.loglog(f, sw, color="tab:red", lw=1.0, label=f"w, simulated (Welch, mean over {w.shape[0]} points)")
    if np.isfinite(mean) and mean > 0 and np.isfinite(u_star) and np.isfinite(height):
        ax.loglog(f, kaimal(f, height, mean, u_star), color="navy", ls="--", lw=1.4, label="u target: Kaimal")
        form = "as_printed" if "as_printed" in w_spectrum else "literature"
        ax.loglog(f, lumley_panofsky(f, height, mean, u_star, form), color="darkred", ls="--", lw=1.4,
                  label=f"w target: Lumley-Panofsky ({form.replace('_', ' ')})")
    log_frequency_axis(ax, float(f[0]) * 0.9, float(f[-1]) * 1.1)
    ax.set_xlabel("frequency n [Hz]")
    ax.set_ylabel(f"one-sided PSD S(n) [({unit})\u00b2/Hz]")
    ax.set_title("one-point power spectral densities")
    ax.grid(True, which="both", alpha=0.3)
    legend(ax, loc="lower left", fontsize=8)


def draw_road(canvas: Canvas, data: ResultsFile, case: CaseConfig) -> None:
    """The figures of a road file, over the first :data:`ROAD_SHOWN` m: ``road_profiles.png``
    (road height [mm] under the left and right wheel tracks against position [m]) and, for a
    plane road of several lines, ``road_field.png`` (the height over position and lateral
    position [m]).

    Parameters
    ----------
    canvas : Canvas
        Where the figures go.
    data : ResultsFile
        The road file (``/road`` with ``x``, ``y``, ``z``).
    case : CaseConfig
        Its validated config (road kind and class; the vehicle's half track [m] places the
        wheel tracks).
    """
    g = data.groups["road"]
    x_all = np.asarray(g["x"], dtype=float)
    y = np.atleast_1d(np.asarray(g["y"], dtype=float))
    z_all = np.atleast_2d(np.asarray(g["z"], dtype=float))
    n = int(np.searchsorted(x_all, x_all[0] + ROAD_SHOWN, side="right")) if x_all.size else 0
    z, unit = convert(z_all[:, : max(n, 2)], g.units.get("z", "m"), "mm")
    x = x_all[: z.shape[1]]
    half = case.vehicle.parameters.half_track if case.vehicle is not None else 1.1
    roughness = getattr(case.road, "roughness_class", None)
    std = float(np.std(z_all)) * (1e3 if unit == "mm" else 1.0)
    length = float(x_all[-1] - x_all[0] + (x_all[1] - x_all[0])) if x_all.size > 1 else float("nan")
    summary = (
        f"road {case.road.kind}"
        + (f", ISO 8608 class {roughness}" if roughness else "")
        + f"; {y.size} line{'s' if y.size != 1 else ''} x {x_all.size} points, {length:.6g} m long (periodic)"
        + f"; std z over the whole road = {std:.3g} {unit}"
    )
    shown = f"first {x[-1] - x[0]:.4g} m"

    fig, ax = canvas.figure()
    if y.size == 1:
        ax.plot(x, z[0], lw=0.9, color="tab:blue",
                label=f"the single profile line (y = {y[0]:+.2f} m), under both wheel tracks")
    else:
        for target, text, colour in ((+half, "left wheel track", "tab:blue"), (-half, "right wheel track", "tab:red")):
            j = int(np.argmin(np.abs(y - target)))
            ax.plot(x, z[j], lw=0.9, color=colour, label=f"{text}: line y = {y[j]:+.2f} m")
    ax.set_xlim(x[0], x[-1])
    ax.set_xlabel(axis_label("position along the road x", g.units.get("x", "m")))
    ax.set_ylabel(axis_label("road height z", unit))
    legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2, frameon=False, fontsize=9.5)
    canvas.save(fig, "road_profiles.png", f"Road roughness profiles at the wheel tracks ({shown})", summary)

    if y.size < 2:
        return  # one line: there is no field to draw
    fig, ax = canvas.figure()
    dx = float(x[1] - x[0])
    dy = float(y[1] - y[0])
    lim = float(np.nanpercentile(np.abs(z), 99.5)) or 1.0
    im = ax.imshow(z, origin="lower", aspect="auto", cmap="BrBG_r", vmin=-lim, vmax=lim, interpolation="nearest",
                   extent=(x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2))
    for target, text in ((+half, "left"), (-half, "right")):
        ax.axhline(target, color="black", ls="--", lw=1.0)
        ax.text(x[0] + 0.01 * (x[-1] - x[0]), target, f" {text} wheel track y = {target:+.2f} m", va="bottom",
                fontsize=8.5, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.75))
    ax.grid(True, color="black", alpha=0.15)
    ax.set_xlabel(axis_label("position along the road x", g.units.get("x", "m")))
    ax.set_ylabel(axis_label("lateral position y (left +)", g.units.get("y", "m")))
    cb = fig.colorbar(im, ax=ax, pad=0.01, extend="both")
    cb.set_label(axis_label("road height z", unit))
    canvas.save(fig, "road_field.png", f"Road roughness field ({shown})", summary)


__all__ = ["ROAD_SHOWN", "draw_road", "draw_wind"]
