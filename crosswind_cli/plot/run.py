"""Figures of a run (``cw run``, kind ``run``): the vehicle's motions, wheel loads and load
transfer ratios against time, and, with comfort on, the seat spectra and band values."""

from __future__ import annotations

import math

import numpy as np

from ..config.models import CaseConfig
from ..results.reading import ResultsFile, ResultsGroup
from .captions import case_summary, window_note
from .style import (
    WHEEL_NAMES,
    Canvas,
    axis_label,
    convert,
    legend,
    log_frequency_axis,
    num,
    shade_windows,
    threshold,
    unit_label,
)


def draw_run(canvas: Canvas, data: ResultsFile, case: CaseConfig) -> None:
    """The figures of a run file.

    ``run_motions.png`` (lateral wind [m/s], lateral displacement [m], roll, pitch, yaw and
    steer angles [deg] against time [s]), ``run_wheel_loads.png`` (tyre normal forces [kN]),
    ``run_ltr.png`` (load transfer ratios [-]); with comfort results ``run_spectra.png`` and
    ``run_bands.png``; for a crossing also the bridge's figures
    (:func:`crosswind_cli.plot.bridge.draw_bridge_run`). The assessment and comfort windows
    are shaded.

    Parameters
    ----------
    canvas : Canvas
        Where the figures go.
    data : ResultsFile
        The run file (``/history``, ``/assessment``, optionally ``/comfort``, ``/bridge``).
    case : CaseConfig
        Its validated config (thresholds, wind side, the summary line).
    """
    h = data.groups["history"]
    a = data.groups.get("assessment", ResultsGroup())
    t = np.asarray(h["t"], dtype=float)
    t0, t1 = float(t[0]), float(t[-1])
    ws = float(a.attrs.get("window_start", t0))
    we = float(a.attrs.get("window_end", t1))
    windows = [(ws, we, f"assessment window {num(ws, 4)}-{num(we, 4)} s", "tab:orange")]
    comfort = data.groups.get("comfort")
    comfort_note = ""
    if comfort is not None and "window_time" in comfort.attrs:
        cs, ce = (float(v) for v in np.ravel(comfort.attrs["window_time"])[:2])
        dist = np.ravel(comfort.attrs.get("window_distance", [np.nan, np.nan]))
        windows.append((cs, ce, f"comfort window {num(dist[0], 4)}-{num(dist[1], 4)} m ({num(cs, 4)}-{num(ce, 4)} s)",
                        "tab:green"))
        comfort_note = f"comfort window {num(dist[0], 4)}-{num(dist[1], 4)} m"
    thr = case.assessment.thresholds
    summary = case_summary(case, extra=(window_note(ws, we, t0, t1),))
    xlab = axis_label("time t", h.units.get("t", "s"))

    # motions
    panels: list[tuple[str, str, str, float | None, str]] = []
    if "wind_Y" in h:
        panels.append(("wind_Y", "lateral wind\nat the vehicle", "m/s", None, ""))
    panels += [
        ("lateral_displacement", "lateral\ndisplacement", "m", float(thr.lateral_deviation), "course deviation limit"),
        ("roll", "roll angle\n(left up +)", "deg", None, ""),
        ("pitch", "pitch angle\n(nose down +)", "deg", None, ""),
        ("yaw", "yaw angle\n(nose left +)", "deg", math.degrees(float(thr.yaw)), "rotation limit"),
        ("steer", "front-wheel\nsteer angle", "deg", None, ""),
    ]
    fig, axes = canvas.figure(len(panels), 1, size=(10.0, 1.75 * len(panels) + 1.2), sharex=True)
    for i, (name, quantity, target, limit, limit_text) in enumerate(panels):
        ax = axes[i]
        values, unit = convert(h[name], h.units.get(name, target), target)
        ax.plot(t, values, lw=0.9, color="tab:blue")
        ax.set_ylabel(axis_label(quantity, unit))
        if limit is not None:
            threshold(ax, limit, f"{limit_text} \u00b1{num(limit)} {unit_label(unit)}")
        shade_windows(ax, windows, t0, t1, label=i == 0)
        legend(ax, loc="upper left", fontsize=8)
    axes[-1].set_xlabel(xlab)
    axes[-1].set_xlim(t0, t1)
    canvas.save(fig, "run_motions.png", "Vehicle motions and steering against time", summary)

    # wheel loads: one panel per axle, upwind and downwind wheel
    fz, unit = convert(h["wheel_Fz"], h.units.get("wheel_Fz", "N"), "kN")
    fz = np.atleast_2d(fz)
    upwind = {0, 1} if case.wind.from_side == "right" else {2, 3}
    wl = float(thr.wheel_load) * (1e-3 if unit == "kN" else 1.0)
    fig, axes = canvas.figure(2, 1, size=(10.0, 7.5), sharex=True, sharey=True)
    for ax, axle, wheels in ((axes[0], "front axle", (0, 2)), (axes[1], "rear axle", (1, 3))):
        for k in wheels:
            if k >= fz.shape[1]:
                continue
            role = "upwind" if k in upwind else "downwind"
            ax.plot(t, fz[:, k], lw=0.8, color="tab:blue" if k in upwind else "tab:red",
                    label=f"{WHEEL_NAMES[k]} ({role})", alpha=0.9)
        ax.axhline(wl, color="black", ls=":", lw=1.2, label=f"wheel unloading (F_z \u2264 {num(wl)} {unit})")
        shade_windows(ax, windows, t0, t1, label=ax is axes[0])
        ax.set_ylabel(axis_label(f"{axle}: normal force F_z", unit))
        legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=4, frameon=False, fontsize=8.5)
    axes[-1].set_xlabel(xlab)
    axes[-1].set_xlim(t0, t1)
    note = ""
    if case.road.kind == "line":
        note = ("; road kind line: both wheel tracks ride one profile, so left and right loads coincide until the "
                "wind acts")
    canvas.save(fig, "run_wheel_loads.png", "Tyre normal forces of the four wheels against time", summary + note)

    # load transfer ratios
    fig, ax = canvas.figure()
    for name, text, colour in (("ltr_f", "LTR_f front axle", "tab:blue"), ("ltr_r", "LTR_r rear axle", "tab:green"),
                               ("ltr_v", "LTR_v vehicle", "black")):
        ax.plot(t, np.asarray(h[name], dtype=float), lw=1.3 if name == "ltr_v" else 0.9, color=colour, label=text)
    ax.set_ylim(-1.1, 1.1)
    ltr_thr = float(thr.ltr)
    threshold(ax, ltr_thr, f"overturning limits \u00b1{num(ltr_thr)} (vehicle and axles)", always=True)
    shade_windows(ax, windows, t0, t1, label=True)
    ax.set_xlabel(xlab)
    ax.set_ylabel(axis_label("load transfer ratio LTR (load to the left +)", "1"))
    ax.set_xlim(t0, t1)
    legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=3, frameon=False, fontsize=8.5)
    canvas.save(fig, "run_ltr.png", "Load transfer ratios against time", summary)

    if comfort is not None and "spectrum_f" in comfort:
        _draw_run_comfort(canvas, comfort, case_summary(case), comfort_note)
    if "bridge" in data.groups:
        from .bridge import draw_bridge_run

        draw_bridge_run(canvas, data, case)


def _draw_run_comfort(canvas: Canvas, c: ResultsGroup, summary: str, window_note: str) -> None:
    """``run_spectra.png`` (seat accelerations [m/s^2] and steer angle [deg] amplitude
    spectra) and ``run_bands.png`` (one-third-octave band r.m.s. [m/s^2])."""

    def value(name: str) -> str:
        return f"{name} = {float(c[name]):.3g} m/s\u00b2" if name in c else ""

    values = ", ".join(v for v in (value("a_wy"), value("a_wz"), value("a_v")) if v)
    category = c.attrs.get("comfort_category", "")
    head = f"ISO 2631-1 weighted r.m.s. {values}"
    cat = f"comfort: {category}" if category else ""
    sub = "\n".join(b for b in (head, "; ".join(b for b in (cat, window_note) if b), summary) if b)

    f = np.asarray(c["spectrum_f"], dtype=float)
    keep = (f >= 0.05) & (f <= 20.0)
    rows = [
        ("spectrum_ay", "seat lateral acceleration a_y", "a_y amplitude", "m/s^2", "tab:blue"),
        ("spectrum_az", "seat vertical acceleration a_z", "a_z amplitude", "m/s^2", "tab:red"),
        ("spectrum_steer", "front road-wheel steer angle", "steer amplitude", "deg", "tab:green"),
    ]
    rows = [r for r in rows if r[0] in c]
    fig, axes = canvas.figure(len(rows), 1, size=(10.0, 8.0), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (name, quantity, short, target, colour) in zip(axes, rows, strict=True):
        amp, unit = convert(c[name], c.units.get(name, target), target)
        ax.plot(f[keep], amp[keep], lw=0.8, color=colour, label=quantity)
        ax.set_ylabel(axis_label(short, unit))
        ax.set_ylim(bottom=0)
        legend(ax, loc="upper right")
    log_frequency_axis(axes[-1], 0.05, 20.0)
    axes[-1].set_xlabel(axis_label("frequency", c.units.get("spectrum_f", "Hz")))
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    canvas.save(fig, "run_spectra.png",
                "Amplitude spectra at the driver's seat and of the steer angle (comfort window)", sub)

    if "band_centres" in c:
        centres = np.asarray(c["band_centres"], dtype=float)
        fig, ax = canvas.figure()
        pos = np.arange(centres.size)
        width = 0.4
        if "band_rms_y" in c:
            ax.bar(pos - width / 2, np.asarray(c["band_rms_y"], dtype=float), width, color="tab:blue",
                   label="lateral a_y")
        if "band_rms_z" in c:
            ax.bar(pos + width / 2, np.asarray(c["band_rms_z"], dtype=float), width, color="tab:red",
                   label="vertical a_z")
        ax.set_xticks(pos, [f"{v:g}" for v in centres], rotation=60)
        ax.set_xlim(-0.7, centres.size - 0.3)
        ax.grid(False, axis="x")
        ax.set_xlabel(axis_label("one-third-octave band centre frequency", c.units.get("band_centres", "Hz")))
        ax.set_ylabel(axis_label("band r.m.s. seat acceleration, unweighted", c.units.get("band_rms_y", "m/s^2")))
        legend(ax, loc="upper right")
        canvas.save(fig, "run_bands.png",
                    "One-third-octave band r.m.s. of the driver-seat acceleration (comfort window)", sub)


__all__ = ["draw_run"]
