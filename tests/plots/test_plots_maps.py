"""Design-map figures take ax= and return it."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from antiresonance.analysis.design.maps import FLOQUET_MAP, DesignMap
from antiresonance.plots.maps import damping_vs_omega_ex, heatmap, stability_chart


def test_map_figures_use_the_given_axes():
    omega_ex, eps = np.linspace(100.0, 300.0, 5), np.array([0.2, 0.4, 0.6])
    decay = np.outer(np.linspace(1, 2, 5), np.ones(3))
    growth = -decay.copy()
    growth[2, 2] = 0.5
    design_map = DesignMap(FLOQUET_MAP, omega_ex, eps, {"decay_rate": decay, "max_real": growth,
                                                      "effective_damping": decay / 200,
                                                      "least_damped_mode": np.ones_like(decay)}, 100.0, {})
    rules = [{"kind": "difference", "n": 1, "omega_ex_rad_s": 200.0, "rule": "(ω2 - ω1)/1"}]
    figure, axes = plt.subplots(1, 3)
    assert heatmap(design_map, "decay_rate", ax=axes[0], omega0=100.0, rules=rules) is axes[0]
    assert stability_chart(design_map, ax=axes[1], rules=rules) is axes[1]
    assert damping_vs_omega_ex(omega_ex, {"ε = 0.2": decay[:, 0]}, ax=axes[2], marks={"rule": 200.0}) is axes[2]
    assert axes[0].get_xlabel() == "Ω_ex/Ω0 (-)" and axes[1].get_xlabel() == "Ω_ex (rad/s)"
    assert design_map.to_xarray()["decay_rate"].attrs["units"] == "1/s"
    plt.close(figure)


def test_rule_and_mark_labels_do_not_overlap():
    """Close anti-resonance rules (here 1 % apart) are named in a legend below the axes, not written on the plot,
    so no two texts of the figure overlap (the defect of design.png and map.png)."""
    omega_ex, eps = np.linspace(100.0, 300.0, 5), np.array([0.2, 0.4, 0.6])
    decay = np.outer(np.linspace(1, 2, 5), np.ones(3))
    design_map = DesignMap(FLOQUET_MAP, omega_ex, eps, {"decay_rate": decay, "max_real": -decay,
                                                      "effective_damping": decay / 200,
                                                      "least_damped_mode": np.ones_like(decay)}, 100.0, {})
    rules = [{"kind": kind, "n": 1, "omega_ex_rad_s": value, "rule": f"rule {k}"}
             for k, (kind, value) in enumerate((("difference", 200.0), ("sum", 202.0), ("principal", 204.0)))]
    figure, axes = plt.subplots(1, 3, figsize=(15, 4.5), layout="constrained")
    heatmap(design_map, "decay_rate", ax=axes[0], rules=rules)
    stability_chart(design_map, ax=axes[1], rules=rules)
    damping_vs_omega_ex(omega_ex, {"ε = 0.2": decay[:, 0]}, ax=axes[2], marks={"a": 200.0, "b": 201.0, "c": 202.0})
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    texts = [t for ax in axes for t in ax.texts if t.get_text()]
    boxes = [t.get_window_extent(renderer) for t in texts]
    assert not any(a.overlaps(b) for k, a in enumerate(boxes) for b in boxes[k + 1:])
    names = [t.get_text() for ax in axes if ax.get_legend() for t in ax.get_legend().get_texts()]
    assert sum(name.startswith("rule ") for name in names) == 6 and {"a", "b", "c"} <= set(names)
    plt.close(figure)
