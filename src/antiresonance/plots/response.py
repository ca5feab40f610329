"""Steady unbalance-response figures: Bode (amplitude and phase against speed) and polar (Nyquist) plots."""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new


def critical_marks(axes, marks, unit: tuple[str, float] = ("rad/s", 1.0)):
    """Vertical dotted lines at ``marks`` ((label, speed rad/s), e.g. critical speeds) on every axes, labelled on
    the first, labels staggered in three rows so that neighbours do not overlap."""
    for k, (text, speed) in enumerate(marks):
        for ax in axes:
            ax.axvline(speed / unit[1], ls=":", lw=0.8, color="0.4")
        axes[0].annotate(text, (speed / unit[1], 1.0), xycoords=("data", "axes fraction"),
                         xytext=(3, -10 - 9 * (k % 3)), textcoords="offset points", fontsize=7, color="0.3")
    return axes


def bode(speeds, phasor, *, axes, unit: tuple[str, float] = ("rad/s", 1.0), label: str = ""):
    """Amplitude |q̂| (µm 0-pk, log scale where it spans more than 30×) and phase arg q̂ (deg, unwrapped) of one
    response phasor against speed on the two ``axes``."""
    name, factor = unit
    x = np.asarray(speeds) / factor
    amplitude_ax, phase_ax = axes
    amplitude = np.abs(phasor) * 1e6
    amplitude_ax.plot(x, amplitude, lw=1.2, label=label)
    phase_ax.plot(x, np.degrees(np.unwrap(np.angle(phasor))), lw=1.2, label=label)
    inner = amplitude[amplitude > 0]
    if inner.size and inner.max() > 30 * np.median(inner):
        amplitude_ax.set_yscale("log")
    amplitude_ax.set_ylabel("amplitude 0-pk (µm)")
    phase_ax.set_ylabel("phase (deg)")
    phase_ax.set_xlabel(f"speed Ω ({name})")
    for ax in axes:
        ax.grid(True, lw=0.3)
    return axes


def polar(phasor, speeds=None, *, ax=None, unit: tuple[str, float] = ("rad/s", 1.0), label: str = "",
          title: str = ""):
    """Polar (Nyquist) plot of a response phasor: Re q̂ against Im q̂ in µm, speed labels at a few points."""
    ax = axes_or_new(ax)
    line, = ax.plot(phasor.real * 1e6, phasor.imag * 1e6, lw=1.2, label=label)
    if speeds is not None:
        name, factor = unit
        k = int(np.argmax(np.abs(phasor)))
        ax.plot(phasor[k].real * 1e6, phasor[k].imag * 1e6, "o", ms=4, color=line.get_color())
        ax.annotate(f"{speeds[k] / factor:.1f} {name}", (phasor[k].real * 1e6, phasor[k].imag * 1e6), fontsize=7,
                    xytext=(4, 4), textcoords="offset points", color=line.get_color())
        ax.set_title(title or "polar plot (dot: largest amplitude)", fontsize=9)
    ax.set_xlabel("Re q̂ (µm)")
    ax.set_ylabel("Im q̂ (µm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    return ax


def operating_band(axes, operating, unit: tuple[str, float] = ("rad/s", 1.0)):
    """The operating range (min operating to max continuous speed, rad/s) shaded on every axes, labelled once."""
    if operating:
        low, high = (v / unit[1] for v in operating)
        for k, ax in enumerate(axes):
            ax.axvspan(low, high, color="0.85", alpha=0.6, lw=0, label="operating range" if k == 0 else None)
    return axes


def response_figure(result, probes, *, unit: tuple[str, float] = ("rad/s", 1.0), marks=(), caption: str = "",
                    operating=None):
    """Bode (left: amplitude over phase) and polar (right) plots of the response read by ``probes``
    (:class:`~antiresonance.analysis.linear.probes.Probe`); a major-semi-axis probe has an amplitude and no
    phase.  ``operating`` (rad/s pair) is shaded."""
    import matplotlib.pyplot as plt

    figure = plt.figure(figsize=(11.5, 6.0), layout="constrained")
    grid = figure.add_gridspec(2, 2, width_ratios=[1.6, 1.0])
    amplitude_ax = figure.add_subplot(grid[0, 0])
    phase_ax = figure.add_subplot(grid[1, 0], sharex=amplitude_ax)
    polar_ax = figure.add_subplot(grid[:, 1])
    operating_band((amplitude_ax, phase_ax), operating, unit)
    for probe in probes:
        if probe.angle_deg is None:
            amplitude = probe.reading(result.station_names, result.complex_response)
            amplitude_ax.plot(np.asarray(result.speeds) / unit[1], amplitude * 1e6, lw=1.2, label=probe.name)
            continue
        phasor = probe.phasor(result.station_names, result.complex_response)
        bode(result.speeds, phasor, axes=(amplitude_ax, phase_ax), unit=unit, label=probe.name)
        polar(phasor, result.speeds, ax=polar_ax, unit=unit, label=probe.name)
    critical_marks((amplitude_ax, phase_ax), marks, unit)
    amplitude_ax.set_ylabel("amplitude 0-pk (µm)")
    phase_ax.set_xlabel(f"speed Ω ({unit[0]})")
    amplitude_ax.legend(fontsize=7, loc="center right", framealpha=0.9)
    if polar_ax.lines:
        polar_ax.legend(fontsize=7, loc="best")
    figure.suptitle(caption, fontsize=10)
    return figure
