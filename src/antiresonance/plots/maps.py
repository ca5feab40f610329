"""Design-map figures: heatmaps over (Ω_ex, ε), the stability chart, damping vs Ω_ex."""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

SCALES = {"m": (1e6, "µm"), "1/s": (1.0, "1/s"), "1": (1.0, "-"), "rad/s": (1.0, "rad/s")}


def _x(omega_ex, omega0):
    return (np.asarray(omega_ex) / omega0, "Ω_ex/Ω0 (-)") if omega0 else (np.asarray(omega_ex), "Ω_ex (rad/s)")


def _rule_marks(ax, rules, omega0, kinds=("difference", "sum", "principal"), orders=(1,)):
    """Vertical lines at the anti-resonance rules inside the x range, each its own colour and line style, named
    in a legend below the axes (labels written on the plot overlapped wherever two rules are close)."""
    from itertools import cycle

    styles = cycle([(c, ls) for ls in (":", "--", "-.") for c in ("k", "tab:red", "tab:blue", "tab:green",
                                                                     "tab:purple")])
    handles = []
    for rule in rules or ():
        if rule["kind"] in kinds and rule["n"] in orders:
            x = rule["omega_ex_rad_s"] / omega0 if omega0 else rule["omega_ex_rad_s"]
            if ax.get_xlim()[0] <= x <= ax.get_xlim()[1]:
                colour, style = next(styles)
                value = f"{x:.3g} Ω0" if omega0 else f"{x:.1f} rad/s"
                handles.append(ax.axvline(x, ls=style, lw=1.0, color=colour, label=f"{rule['rule']} = {value}"))
    if handles:
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=min(3, len(handles)),
                  fontsize=7, frameon=False)


def heatmap(design_map, field: str, *, ax=None, omega0: float | None = None, rules=None, title: str = ""):
    """One field of a :class:`~antiresonance.analysis.design.maps.DesignMap` over (Ω_ex, ε), with rule lines."""
    ax = axes_or_new(ax)
    units, meaning = design_map.kind.fields[field]
    scale, label = SCALES.get(units, (1.0, units))
    x, xlabel = _x(design_map.omega_ex, omega0)
    mesh = ax.pcolormesh(x, design_map.eps, np.asarray(design_map.values[field]).T * scale, shading="nearest",
                         cmap="viridis")
    ax.figure.colorbar(mesh, ax=ax, label=f"{field} ({label})")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("modulation depth ε (-)")
    ax.set_title(title or meaning, fontsize=9)
    _rule_marks(ax, rules, omega0)
    return ax


def stability_chart(design_map, *, ax=None, omega0: float | None = None, rules=None, title: str = ""):
    """Unstable regions (max Re ρ > 0) of a Floquet map shaded, least-damped decay rate as contours."""
    ax = axes_or_new(ax)
    x, xlabel = _x(design_map.omega_ex, omega0)
    growth = np.asarray(design_map.values["max_real"]).T
    ax.contourf(x, design_map.eps, (growth > 0).astype(float), levels=[0.5, 1.5], colors=["tab:red"], alpha=0.5)
    lines = ax.contour(x, design_map.eps, np.asarray(design_map.values["decay_rate"]).T, levels=8, colors="0.3",
                       linewidths=0.6)
    ax.clabel(lines, fontsize=6, fmt="%.3g")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("modulation depth ε (-)")
    ax.set_title(title or "stability chart: unstable (red); contours: decay rate σ of the map (1/s)", fontsize=9)
    _rule_marks(ax, rules, omega0)
    return ax


def damping_vs_omega_ex(omega_ex, curves: dict, *, ax=None, omega0: float | None = None, marks: dict | None = None,
                        title: str = "", ylabel: str = "equivalent damping ratio ζ_eq (-)"):
    """Curves (label → values) against Ω_ex, with labelled vertical marks (label → Ω_ex in rad/s)."""
    ax = axes_or_new(ax)
    x, xlabel = _x(omega_ex, omega0)
    for label, values in curves.items():
        ax.plot(x, values, lw=1.0, label=label)
    for style, (label, value) in zip((":", "--", "-.") * 4, (marks or {}).items()):
        position = value / omega0 if omega0 else value
        ax.axvline(position, ls=style, lw=1.0, color="0.35", label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, frameon=False)
    return ax


def stability_over_speed(stability, *, ax=None, omega0: float | None = None, point: tuple | None = None,
                         operating_max: float | None = None, title: str = ""):
    """A :class:`~antiresonance.analysis.periodic.range_stability.StabilityMap`: the largest Floquet exponent real
    part over (speed, Ω_ex) at one ε, unstable (> 0) red, stable blue, the boundary drawn; ``point`` (Ω_ex,
    design speed) rad/s the recommended Ω_ex as a line over every speed with the design speed marked;
    ``operating_max`` the top of the operating range (rad/s) as a vertical line."""
    from matplotlib.colors import TwoSlopeNorm

    ax = axes_or_new(ax)
    scale = omega0 or 1.0
    unit = "Ω0" if omega0 else "rad/s"
    values = np.asarray(stability.max_real, dtype=float).T  # (speed, Ω_ex)
    top = max(float(np.nanmax(np.abs(values))), 1e-12)
    norm = TwoSlopeNorm(vcenter=0.0, vmin=min(float(np.nanmin(values)), -1e-12), vmax=max(float(np.nanmax(values)),
                                                                                         1e-12))
    mesh = ax.pcolormesh(stability.speeds / scale, stability.omega_ex / scale, values.T, shading="nearest",
                         cmap="RdBu_r", norm=norm)
    if np.nanmax(values) > 0 > np.nanmin(values) and min(values.shape) > 1:
        ax.contour(stability.speeds / scale, stability.omega_ex / scale, values.T, levels=[0.0], colors="k",
                   linewidths=0.8)
    ax.figure.colorbar(mesh, ax=ax, label=f"max Re ρ (1/s), |max| = {top:.3g}")
    if point is not None:
        ax.axhline(point[0] / scale, color="k", ls="--", lw=1.0, label=f"recommended Ω_ex = {point[0] / scale:.3g} {unit}")
        ax.plot([point[1] / scale], [point[0] / scale], "k*", ms=10, label="design speed")
    if operating_max is not None:
        ax.axvline(operating_max / scale, color="0.3", ls=":", lw=1.0, label="top of the operating range")
    ax.set_xlabel(f"rotor speed Ω ({'Ω/Ω0, -' if omega0 else 'rad/s'})")
    ax.set_ylabel(f"excitation frequency ({'Ω_ex/Ω0, -' if omega0 else 'rad/s'})")
    ax.set_title(title or f"Floquet stability over speed at ε = {stability.eps:.3g} (red: unstable)", fontsize=9)
    if point is not None or operating_max is not None:
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3, frameon=False)
    return ax
