"""Amplitude-vs-speed figures (paper figures 4-7): steady response and run-up envelopes."""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new


def amplitude_vs_speed(speeds, curves: dict, *, ax=None, omega0: float | None = None, title: str = "",
                       marks: dict | None = None, log: bool = False, unit: tuple[str, float] = ("rad/s", 1.0)):
    """Plot amplitude curves (m, shown in µm) against speed (in ``unit`` (name, rad/s per unit), or Ω/Ω0 when
    ``omega0`` is given).

    ``curves``: label → array; ``marks``: label → speed in rad/s drawn as vertical dashed lines."""
    ax = axes_or_new(ax)
    scale = omega0 or unit[1]
    x = np.asarray(speeds) / scale
    for label, values in curves.items():
        ax.plot(x, np.asarray(values) * 1e6, label=label, lw=1.0)
    for label, speed in (marks or {}).items():
        ax.axvline(speed / scale, ls="--", lw=0.8, color="0.4")
        ax.annotate(label, (speed / scale, 1.0), xycoords=("data", "axes fraction"),
                    xytext=(2, -10), textcoords="offset points", fontsize=7, color="0.3")
    ax.set_xlabel("speed Ω/Ω0 (-)" if omega0 else f"speed Ω ({unit[0]})")
    ax.set_ylabel("amplitude 0-pk (µm)")
    if log:
        ax.set_yscale("log")
    ax.set_title(title, fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    return ax


def envelope_with_time(result, station: str, *, ax=None, omega0: float | None = None, title: str = "",
                       unit: tuple[str, float] = ("rad/s", 1.0)):
    """Run-up envelope of one station (|y|, |z|, r) vs speed, with the time axis on top (paper figs. 5-7)."""
    s = result.station_names.index(station)
    curves = {f"{station} |{c}|" if c != "r" else f"{station} orbit r": result.envelope[:, s, k]
              for k, c in enumerate("yzr")}
    ax = amplitude_vs_speed(result.speeds, curves, ax=ax, omega0=omega0, title=title, unit=unit)
    scale = omega0 or unit[1]
    accel, start = result.runup.acceleration, result.runup.speed_start
    top = ax.secondary_xaxis("top", functions=(lambda x: (x * scale - start) / accel,
                                               lambda t: (start + accel * t) / scale))
    top.set_xlabel("time t (s)")
    return ax


def envelope_figure(result, stations, *, omega0: float | None = None, caption: str = ""):
    """One panel per station of :func:`envelope_with_time`, titled ``"<station>: <caption>"``; returns the figure."""
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, len(stations), figsize=(5.5 * len(stations), 4.4), layout="constrained",
                                squeeze=False)
    for ax, station in zip(axes[0], stations):
        envelope_with_time(result, station, ax=ax, omega0=omega0, title=f"{station}: {caption}")
    return figure
