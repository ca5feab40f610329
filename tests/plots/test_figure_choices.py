"""Issue 21 item 6: figures in the user's unit, the operating range shaded, and the Bode/polar probes chosen."""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from builders import ross_tutorial  # noqa: E402

from antiresonance.analysis.linear.campbell import campbell  # noqa: E402
from antiresonance.analysis.linear.probes import parse_probes  # noqa: E402
from antiresonance.analysis.linear.transfer_matrix import unbalance_response  # noqa: E402
from antiresonance.commands.response import response_figure_of  # noqa: E402
from antiresonance.commands.speed_options import unit  # noqa: E402
from antiresonance.io.model_file import load_model  # noqa: E402
from antiresonance.plots.campbell import campbell_figure  # noqa: E402
from antiresonance.units import RPM  # noqa: E402


def shaded(ax):
    """(low, high) x of the axvspan patches on ``ax``."""
    spans = []
    for patch in ax.patches:  # a Rectangle (Matplotlib ≥ 3.9) or a Polygon
        xs = ([patch.get_x(), patch.get_x() + patch.get_width()] if hasattr(patch, "get_width")
              else [x for x, _ in patch.get_xy()])
        spans.append((round(min(xs), 6), round(max(xs), 6)))
    return spans


def test_bode_takes_the_probes_unit_and_operating_range():
    line = ross_tutorial()
    speeds = np.linspace(0.0, 400.0, 201)
    result = unbalance_response(line, speeds)
    diagram = campbell(line, np.linspace(0.0, 400.0, 21), 4)
    probes = parse_probes("disk1:vertical,disk2:45,disk2:major", [s.name for s in line.stations])
    figure = response_figure_of(result, diagram, ("rpm", RPM), "t", probes, (150.0, 200.0))
    amplitude_ax, phase_ax, polar_ax = figure.axes
    assert [t.get_text() for t in amplitude_ax.get_legend().get_texts()] == \
        ["operating range", "disk1_y", "disk2_45deg", "disk2_r"]
    assert [t.get_text() for t in polar_ax.get_legend().get_texts()] == ["disk1_y", "disk2_45deg"]  # r: no phase
    assert phase_ax.get_xlabel() == "speed Ω (rpm)"
    assert shaded(amplitude_ax) == [(round(150.0 / RPM, 6), round(200.0 / RPM, 6))]
    assert amplitude_ax.lines[0].get_xdata()[-1] == 400.0 / RPM
    plt.close(figure)


def test_bode_default_is_the_station_of_the_largest_peak():
    line = ross_tutorial()
    result = unbalance_response(line, np.linspace(0.0, 400.0, 201))
    figure = response_figure_of(result, campbell(line, np.linspace(0.0, 400.0, 21), 4), ("rad/s", 1.0), "t")
    top = max((p for p in result.peaks if p["dof"][-1] in "yz"), key=lambda p: p["amplitude_m"])
    station = top["dof"].rsplit("_", 1)[0]
    assert [t.get_text() for t in figure.axes[0].get_legend().get_texts()] == [f"{station}_y", f"{station}_z"]
    plt.close(figure)


def test_campbell_marks_the_operating_range():
    line = ross_tutorial()
    figure, ax = plt.subplots()
    campbell_figure(campbell(line, np.linspace(0.0, 400.0, 21), 4), ax=ax, unit=("rpm", RPM), operating=(150.0, 200.0))
    assert shaded(ax) == [(round(150.0 / RPM, 6), round(200.0 / RPM, 6))]
    assert "operating range" in [t.get_text() for t in ax.get_legend().get_texts()]
    plt.close(figure)


def test_display_unit_option_then_written_units_then_the_model_file(tmp_path):
    source = open("examples/jeffcott.toml").read()
    assert "[operating]" not in source
    model = tmp_path / "rpm.toml"
    model.write_text(source + '\n[operating]\nspeed_min = "3000 rpm"\nspeed_max = "3600 rpm"\n')
    spec = load_model(model)
    args = argparse.Namespace(units=None, speeds=None, operating_range=None)
    assert unit(args, spec)[0] == "rpm"  # the model file's unit
    assert unit(argparse.Namespace(units=None, speeds="0:400:5", operating_range=None), spec)[0] == "rpm"
    assert unit(argparse.Namespace(units=None, speeds="0:100Hz:5", operating_range=None), spec)[0] == "Hz"
    assert unit(argparse.Namespace(units="rad/s", speeds="0:9000rpm:5", operating_range=None), spec)[0] == "rad/s"
    assert unit(args, load_model("examples/jeffcott.toml"))[0] == "rad/s"
