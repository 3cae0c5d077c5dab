"""Figures of the long-span bridge: its deck mode shapes (``cw bridge modes``, kind ``modes``)
and its midspan responses, alone under wind (kind ``bridge_run``) or as a vehicle crosses
(a run file with a ``/bridge`` group)."""

from __future__ import annotations

import numpy as np

from ..config.models import CaseConfig
from ..results.reading import ResultsFile, ResultsGroup
from .style import Canvas, axis_label, legend, num

COMPONENTS = {"lateral": ("lateral", "m"), "vertical": ("vertical", "m"), "torsion": ("torsion", "rad"),
              "longitudinal": ("longitudinal", "m")}
"""Deck-spine shape components by mode type, with their units."""

MIDSPAN = (("midspan_lateral", "lateral displacement", "m"), ("midspan_vertical", "vertical displacement", "m"),
           ("midspan_torsion", "torsion", "rad"))
"""The midspan histories of a ``/bridge`` group: dataset, quantity and unit."""


def draw_modes(canvas: Canvas, data: ResultsFile, case: CaseConfig | None = None) -> None:
    """The figures of a modes file: ``mode_shapes_first.png`` (the first mode of each deck
    type, all four components normalised to the dominant one's largest value [-], along the
    deck [m]) and ``mode_shapes.png`` (the first eight modes' dominant components).

    Parameters
    ----------
    canvas : Canvas
        Where the figures go.
    data : ResultsFile
        The modes file (``/modes`` with ``frequency_hz`` [Hz] and ``type``; ``/deck_shapes``).
    case : CaseConfig, optional
        Its validated config (not needed for these figures).
    """
    m = data.groups["modes"]
    d = data.groups["deck_shapes"]
    x = d["x"]
    freqs = m["frequency_hz"]
    types = [str(t) for t in m["type"]]
    # first mode of each deck type
    firsts = [(k, types.index(k)) for k in COMPONENTS if k in types]
    fig, axes = canvas.figure(len(firsts), 1, size=(10, 2.4 * max(1, len(firsts)) + 1), sharex=True, squeeze=False)
    for ax, (kind, i) in zip(axes[:, 0], firsts, strict=True):
        comp, _unit = COMPONENTS[kind]
        shape = d[comp][i]
        scale = np.max(np.abs(shape)) or 1.0
        ax.plot(x, shape / scale, color="C0", lw=1.6, label=f"{comp} (normalised to 1)")
        colours = iter(("C1", "C2", "C3"))
        for other, (oc, _) in COMPONENTS.items():
            if other != kind:
                ax.plot(x, d[oc][i] / scale, lw=0.9, alpha=0.8, color=next(colours), label=f"{oc}")
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel("shape [-]")
        ax.set_title(f"mode {i + 1}: first {kind}, {freqs[i]:.4f} Hz", fontsize=10)
        legend(ax, loc="upper right", fontsize=8, ncols=2)
    axes[-1, 0].set_xlabel(axis_label("position along the deck", "m"))
    canvas.save(fig, "mode_shapes_first.png", "Deck mode shapes: the first mode of each type",
                "deck-spine displacements per mode, each normalised to its dominant component's largest value")
    n = min(8, len(freqs))
    fig, axes = canvas.figure(n, 1, size=(10, 1.6 * n + 1), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        comp, _unit = COMPONENTS.get(types[i], ("vertical", "m"))
        shape = d[comp][i]
        scale = np.max(np.abs(shape)) or 1.0
        ax.plot(x, shape / scale, color="C0")
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel(comp, fontsize=8)
        ax.set_title(f"mode {i + 1}: {types[i]}, {freqs[i]:.4f} Hz", fontsize=9)
    axes[-1, 0].set_xlabel(axis_label("position along the deck", "m"))
    canvas.save(fig, "mode_shapes.png", f"The first {n} modes of the bridge",
                "each panel: the mode's dominant deck component along the deck, normalised")


def draw_bridge_run(canvas: Canvas, data: ResultsFile, case: CaseConfig | None = None) -> None:
    """The bridge's figures of a ``bridge_run`` file or a crossing: ``bridge_midspan.png``
    (midspan lateral and vertical displacement [m] and torsion [rad] against time [s], the
    time the vehicle is on the deck shaded) and ``bridge_spectra.png`` (their amplitude
    spectra against frequency [Hz], the first modal frequency of each type dashed).

    Parameters
    ----------
    canvas : Canvas
        Where the figures go.
    data : ResultsFile
        The file (``/bridge``; ``/modes`` and, for a crossing, ``/history`` when present).
    case : CaseConfig, optional
        Its validated config (not needed for these figures).
    """
    g = data.groups["bridge"]
    history = data.groups.get("history")
    on_deck = None
    if history is not None and "vehicle_on_deck" in history:
        on = np.asarray(history["vehicle_on_deck"], dtype=bool)
        if on.any():
            on_deck = (float(history["t"][on][0]), float(history["t"][on][-1]))
    what = "as the vehicle crosses" if on_deck else "of the bridge alone under wind"
    fig, axes = canvas.figure(3, 1, size=(10, 8), sharex=True)
    midspan_panels(axes, g, on_deck)
    axes[-1].set_xlabel(axis_label("time", "s"))
    if on_deck:
        legend(axes[0], loc="upper right", fontsize=8)
    canvas.save(fig, "bridge_midspan.png", f"Midspan responses {what}", "")
    draw_bridge_spectra(canvas, data)


def midspan_panels(axes, g: ResultsGroup, on_deck: tuple[float, float] | None = None) -> None:
    """Draw a ``/bridge`` group's midspan lateral and vertical displacement [m] and torsion
    [rad] against time [s] into three Axes, each titled with its r.m.s. (the group's
    ``rms_<name>`` attributes); ``on_deck``: the time span [s] a vehicle is on the deck,
    shaded."""
    t = g["t"]
    for ax, (name, quantity, unit) in zip(axes, MIDSPAN, strict=True):
        ax.plot(t, g[name], lw=0.7)
        if on_deck:
            ax.axvspan(*on_deck, color="0.9", zorder=0, label="vehicle on the deck")
        ax.set_ylabel(axis_label(quantity, unit))
        rms = g.attrs.get(f"rms_{name}")
        if rms is not None:
            ax.set_title(f"r.m.s. {rms:.3g} {unit}", fontsize=9)


def draw_bridge_spectra(canvas: Canvas, data: ResultsFile, title: str = "Amplitude spectra of the midspan responses",
                        subtitle: str = "") -> None:
    """``bridge_spectra.png``: the amplitude spectra of the midspan responses of a file's
    ``/bridge`` group against frequency [Hz] (up to 2 Hz, or a little past the first modes
    when they lie higher and the spectra reach them), the first modal frequency of each type
    (``/modes``) dashed; ``subtitle`` follows that note."""
    g = data.groups["bridge"]
    modes = data.groups.get("modes")
    fig, axes = canvas.figure(3, 1, size=(10, 8), sharex=True)
    f = g["spectrum_f"]
    sel = f > 0
    top = float(np.max(f)) if np.size(f) else 2.0
    firsts = {}
    if modes is not None:
        types = [str(x) for x in modes["type"]]
        firsts = {k: float(modes["frequency_hz"][types.index(k)]) for k in ("lateral", "vertical", "torsion")
                  if k in types}
    inside = [fm for fm in firsts.values() if fm < top]
    hi = min(top, max([2.0] + [1.25 * fm for fm in inside])) if top > 0 else 2.0
    for ax, (name, quantity, unit) in zip(axes, MIDSPAN, strict=True):
        ax.semilogy(f[sel], g[f"spectrum_{name}"][sel], lw=0.8)
        ax.set_ylabel(axis_label(f"{quantity}\namplitude", unit))
        kind = name.split("_")[1]
        if kind in firsts:
            fm = firsts[kind]
            beyond = "" if fm <= hi else f" (beyond the {num(hi)} Hz shown)"
            ax.axvline(fm, color="C3", ls="--", lw=1, label=f"first {kind} mode {fm:.3f} Hz{beyond}")
            legend(ax, loc="upper right", fontsize=8)
        ax.set_xlim(0, hi)
    axes[-1].set_xlabel(axis_label("frequency", "Hz"))
    note = "dashed: the first modal frequency of each type"
    canvas.save(fig, "bridge_spectra.png", title, note + (f"; {subtitle}" if subtitle else ""))


__all__ = ["MIDSPAN", "draw_bridge_run", "draw_bridge_spectra", "draw_modes", "midspan_panels"]
