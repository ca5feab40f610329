"""The workflow figures draw on the axes they are given and label their axes in the user's unit."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from builders import ross_tutorial  # noqa: E402

from antiresonance.analysis.linear.campbell import campbell
from antiresonance.analysis.linear.stability import stability_threshold
from antiresonance.plots.campbell import campbell_figure, stability_figure
from antiresonance.plots.runup import waterfall
from antiresonance.units import RPM


def test_campbell_and_stability_use_the_given_axes_and_unit():
    line = ross_tutorial(divisions=1)
    speeds = np.linspace(0.0, 1000.0, 6)
    figure, axes = plt.subplots(1, 3)
    assert campbell_figure(campbell(line, speeds, 4), ax=axes[0], unit=("rpm", RPM)) is axes[0]
    assert axes[0].get_xlabel() == "speed Ω (rpm)"
    assert stability_figure(stability_threshold(line, speeds, 4, (400.0, 900.0)), ax=axes[1]) is axes[1]
    t = np.arange(0.0, 2.0, 1e-3)
    assert waterfall(t, np.sin(100 * t**2), lambda time: 200.0 * time, ax=axes[2]) is axes[2]
    plt.close(figure)
