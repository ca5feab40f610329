"""Campbell diagram and stability figures from :mod:`antiresonance.analysis.linear.campbell` and
:mod:`antiresonance.analysis.linear.stability`: frequency lines coloured by log decrement, whirl marked, harmonic lines."""

from __future__ import annotations

import numpy as np

from ..analysis.linear.campbell import WEAK_MATCH
from .axes import axes_or_new

WHIRL_MARKERS = {"forward": ">", "backward": "<", "mixed": "o"}


def campbell_figure(result, *, ax=None, unit: tuple[str, float] = ("rad/s", 1.0), title: str = "",
                    max_log_dec: float | None = None, operating=None):
    """Damped frequency of each tracked mode against speed, coloured by log dec (no line across a step where the
    mode was not followed); markers every few speeds give the whirl (▶ forward, ◀ backward, ● mixed); dashed h×Ω
    lines; critical speeds circled; the ``operating`` range (rad/s pair) shaded."""
    from matplotlib.collections import LineCollection
    from matplotlib.colors import Normalize
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    ax = axes_or_new(ax)
    name, factor = unit
    x = result.speeds / factor
    y = result.frequencies / factor
    delta = result.log_decs
    top = max_log_dec if max_log_dec is not None else float(np.nanpercentile(np.clip(delta, 0, None), 95)) or 1.0
    norm = Normalize(vmin=min(0.0, float(np.nanmin(delta))), vmax=max(top, 1e-3))
    for m in range(y.shape[1]):
        points = np.column_stack([x, y[:, m]])
        segments = np.stack([points[:-1], points[1:]], axis=1)
        if result.continuity is not None:  # no line across a step where the mode was not followed
            segments = segments[result.continuity[1:, m] >= WEAK_MATCH]
            shade = 0.5 * (delta[:-1, m] + delta[1:, m])[result.continuity[1:, m] >= WEAK_MATCH]
        else:
            shade = 0.5 * (delta[:-1, m] + delta[1:, m])
        lines = LineCollection(segments, cmap="viridis_r", norm=norm, linewidths=2.0)
        lines.set_array(shade)
        ax.add_collection(lines)
        stride = max(1, x.size // 12)
        for whirl, marker in WHIRL_MARKERS.items():
            picks = [k for k in range(0, x.size, stride) if result.whirl[k, m] == whirl]
            ax.scatter(x[picks], y[picks, m], marker=marker, s=18, color="0.15", zorder=3)
    ax.figure.colorbar(lines, ax=ax, label="log decrement δ (-)")
    top = max(float(np.nanmax(y)) * 1.05, float(x[-1]) * max(result.harmonics) * 0.5)
    for harmonic in result.harmonics:
        ax.plot(x, harmonic * x, "k--", lw=0.9)
        end = min(x[-1], 0.97 * top / harmonic)
        ax.annotate(f"{harmonic:g}×", (end, harmonic * end), xytext=(-22, -4), textcoords="offset points",
                    fontsize=8, fontweight="bold")
    for row in result.critical_speeds:
        ax.plot(row["speed_rad_s"] / factor, row["frequency_rad_s"] / factor, "o", mfc="none", mec="tab:red",
                ms=8, mew=1.4)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(0, top)
    ax.set_xlabel(f"speed Ω ({name})")
    ax.set_ylabel(f"damped natural frequency ω_d ({name})")
    handles = [Line2D([], [], ls="", marker=m, color="0.15", label=f"{w} whirl") for w, m in WHIRL_MARKERS.items()]
    handles += [Line2D([], [], ls="", marker="o", mfc="none", mec="tab:red", label="critical speed"),
                Line2D([], [], ls="--", color="k", label="h × Ω")]
    if operating:
        ax.axvspan(operating[0] / factor, operating[1] / factor, color="0.85", alpha=0.6, lw=0, zorder=0)
        handles.append(Patch(color="0.85", alpha=0.6, label="operating range"))
    ax.legend(handles=handles, fontsize=7, loc="upper left", framealpha=0.9)
    ax.set_title(title, fontsize=9)
    ax.grid(True, lw=0.3)
    return ax


def stability_figure(result, *, ax=None, unit: tuple[str, float] = ("rad/s", 1.0), title: str = ""):
    """Least log decrement against speed, with the 0.1 acceptance line, the operating range and the onset."""
    from ..analysis.linear.stability import REQUIRED_LOG_DEC

    ax = axes_or_new(ax)
    name, factor = unit
    x = result.speeds / factor
    ax.plot(x, result.min_log_dec, "-", color="tab:blue", lw=1.5, label="least log dec δ_min")
    ax.axhline(REQUIRED_LOG_DEC, color="tab:green", ls="--", lw=1.0, label=f"API 684 δ ≥ {REQUIRED_LOG_DEC}")
    ax.axhline(0.0, color="k", lw=0.8)
    if result.operating:
        low, high = (v / factor for v in result.operating)
        ax.axvspan(low, high, color="0.85", alpha=0.6, label="operating range")
    if result.onset_speed is not None:
        ax.axvline(result.onset_speed / factor, color="tab:red", lw=1.2,
                   label=f"onset {result.onset_speed / factor:.1f} {name}, WFR {result.whirl_frequency_ratio:.3f}")
    ax.set_xlabel(f"speed Ω ({name})")
    ax.set_ylabel("least logarithmic decrement δ_min (-)")
    ax.set_title(title, fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="best", framealpha=0.9)
    return ax
