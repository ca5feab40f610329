"""Mode-shape figures: orbit size along the shaft with each station's whirl orbit drawn to scale."""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

WHIRL_COLOURS = {"forward": "tab:blue", "backward": "tab:red", "mixed": "tab:purple"}


def mode_shape(positions, y_hat, z_hat, kappa, *, ax=None, title: str = "", xlabel: str = "axial position x (m)",
               labels=None):
    """One complex mode: the orbit's major semi-axis along the shaft (normalised to 1) and, at each station, the
    orbit traced by (z, y) = Re[(ẑ, ŷ) e^{iθ}], coloured by its sense (κ > 0 forward, blue; κ < 0 backward, red);
    the dot marks θ = 0 and the short tail the direction of travel."""
    ax = axes_or_new(ax)
    positions = np.asarray(positions, dtype=float)
    theta = np.linspace(0.0, 2.0 * np.pi, 73)
    scale = max(np.max(np.hypot(np.abs(y_hat), np.abs(z_hat))), 1e-300)
    y, z = y_hat / scale, z_hat / scale
    spacing = 0.35 * (np.min(np.diff(positions)) if positions.size > 1 else 1.0)
    major = np.array([np.linalg.svd([[a.real, -a.imag], [b.real, -b.imag]], compute_uv=False)[0]
                      for a, b in zip(y, z)])
    ax.plot(positions, major, "-", color="0.5", lw=1.0, label="orbit major semi-axis")
    ax.plot(positions, -major, "-", color="0.5", lw=1.0)
    for x0, a, b, k in zip(positions, y, z, kappa):
        orbit_y = np.real(a * np.exp(1j * theta))
        orbit_z = np.real(b * np.exp(1j * theta))
        colour = "tab:blue" if k > 0.05 else "tab:red" if k < -0.05 else "0.3"
        ax.plot(x0 + spacing * orbit_z, orbit_y, color=colour, lw=1.1)
        ax.plot(x0 + spacing * orbit_z[0], orbit_y[0], "o", color=colour, ms=3)
        ax.plot(x0 + spacing * orbit_z[:6], orbit_y[:6], color=colour, lw=2.6)
    if labels is not None:
        ax.set_xticks(positions, labels, rotation=45, ha="right", fontsize=7)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("normalised amplitude (-)")
    ax.set_ylim(-1.25, 1.25)
    ax.set_title(title, fontsize=9)
    ax.grid(True, lw=0.3)
    return ax


def mode_shapes_figure(result, positions=None, count: int = 6, caption: str = ""):
    """Up to ``count`` oscillatory modes of a :class:`~antiresonance.analysis.linear.modes.ModesResult`, one panel each;
    stations at ``positions`` (m) or, without them, evenly spaced and named."""
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    from ..analysis.linear.modes import OSCILLATORY

    lam = result.eigenvalues
    picks = [k for k in np.argsort(lam.imag) if lam[k].imag > OSCILLATORY * abs(lam[k])][:count]
    names = [label[:-2] for label in result.dof_labels[::2]]
    x = np.arange(len(names), dtype=float) if positions is None else np.asarray(positions, dtype=float)
    columns = 2 if len(picks) > 1 else 1
    rows = int(np.ceil(len(picks) / columns))
    figure, axes = plt.subplots(rows, columns, figsize=(6.2 * columns, 3.1 * rows), squeeze=False,
                                layout="constrained")
    for ax, k in zip(axes.ravel(), picks):
        shape = result.shapes[:, k]
        y_hat, z_hat = shape[0::2], shape[1::2]
        size = np.abs(y_hat) ** 2 + np.abs(z_hat) ** 2
        kappa = 2 * np.imag(y_hat * np.conj(z_hat)) / np.where(size > 0, size, 1)
        zeta = -lam[k].real / abs(lam[k])
        mode_shape(x, y_hat, z_hat, kappa, ax=ax, labels=names if positions is None else None,
                   xlabel="station" if positions is None else "axial position x (m)",
                   title=f"ω_d = {lam[k].imag:.2f} rad/s ({lam[k].imag / (2 * np.pi):.2f} Hz), ζ = {zeta:.4f}")
    for ax in axes.ravel()[len(picks):]:
        ax.set_visible(False)
    handles = [Line2D([], [], color="tab:blue", label="forward orbit"),
               Line2D([], [], color="tab:red", label="backward orbit"),
               Line2D([], [], color="0.5", label="major semi-axis")]
    figure.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=8)
    figure.suptitle(caption, fontsize=10)
    return figure
