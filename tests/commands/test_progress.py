"""The commands' progress display (``antiresonance.commands.progress``): the estimate of the time left, the
stages of ``design``, and nothing written when stderr is not a terminal (issue 22, item 5)."""

from __future__ import annotations

import io
from dataclasses import replace

import numpy as np
import pytest

from antiresonance.commands.progress import clock_text, progress_bar, remaining, times_text


class Clock:
    """A clock the test sets by hand, seconds."""

    def __init__(self):
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_the_estimate_carries_the_mean_rate_to_the_end():
    assert remaining(4.0, 2 / 10) == pytest.approx(16.0)  # 2 of 10 equal steps in 4 s: 8 steps of 2 s left
    assert remaining(3.0, 0.5) == pytest.approx(3.0)
    assert remaining(5.0, 1.0) == 0.0 and remaining(5.0, 1.2) == 0.0
    assert remaining(5.0, 0.0) is None and remaining(None, 0.5) is None  # nothing done yet: unknown
    assert clock_text(16.0) == "0:00:16" and clock_text(3725.2) == "1:02:05" and clock_text(None) == "-:--:--"
    assert clock_text(3725.2, up=True) == "1:02:06"  # the time left is never shown short
    assert times_text(4.0, 0.2) == "0:00:04 elapsed, ~0:00:16 left"
    assert times_text(4.5, 0.3) == "0:00:04 elapsed, ~0:00:11 left"  # 10.5 s left
    assert times_text(7.0, 1.0, finished=True) == "0:00:07 elapsed"


def test_the_display_estimates_on_its_clock():
    clock, stream = Clock(), io.StringIO()
    with progress_bar("work", stream=stream, terminal=True, clock=clock) as line:
        assert line.remaining() is None
        for step in range(1, 3):  # 2 of 10 equal steps, 2 s each
            clock.now = 2.0 * step
            line(step / 10)
        assert line.elapsed() == pytest.approx(4.0)
        assert line.remaining() == pytest.approx(16.0)
        clock.now = 10.0
        line(0.5)
        assert line.remaining() == pytest.approx(10.0)
    assert "work" in stream.getvalue() and "elapsed" in stream.getvalue()


def test_stages_each_get_a_line_and_their_own_clock():
    clock, stream = Clock(), io.StringIO()
    with progress_bar("design", stream=stream, terminal=True, clock=clock) as line:
        clock.now = 1.0
        line.stage("first")  # nothing shown yet: takes over the line, its clock starting now
        clock.now = 3.0
        line(0.5)
        assert line.elapsed() == pytest.approx(2.0) and line.remaining() == pytest.approx(2.0)
        line.stage("second")
        assert line.elapsed() == pytest.approx(0.0) and line.remaining() is None
        clock.now = 4.0
        line(0.25)
        assert line.remaining() == pytest.approx(3.0)
    shown = stream.getvalue()
    assert "design: first" in shown and "design: second" in shown


@pytest.mark.parametrize("terminal, enabled", [(False, True), (True, False), (None, True)])
def test_nothing_is_shown_off_a_terminal_or_with_no_progress(terminal, enabled):
    stream = io.StringIO()  # not a terminal: isatty() is False
    with progress_bar("work", enabled, stream=stream, terminal=terminal) as line:
        assert line is None
    assert stream.getvalue() == ""


def test_a_command_with_stderr_in_a_file_writes_no_progress(tmp_path):
    """``runup`` without ``--no-progress``, stderr a pipe: no bar on stderr (it printed its last frame before)."""
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-m", "antiresonance.cli", "runup", "examples/jeffcott.toml", "--set",
                           "runup.speed_end=300.0", "--json"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "━" not in done.stderr and "elapsed" not in done.stderr and "%" not in done.stderr, done.stderr


def test_design_names_its_stages_to_the_callback():
    from antiresonance.analysis.design.maps import DesignProblem
    from antiresonance.analysis.design.recommendation import STAGES, Constraints, WholeRange, recommend
    from antiresonance.analysis.transient.runup import RunUp
    from antiresonance.io.model_file import load_model

    spec = load_model("examples/jeffcott.toml")
    runup = RunUp(170.0, 300.0, 20.0)
    problem = DesignProblem(spec.model.system(), replace(spec.excitation, eps=0.8), speed=233.4, runup=runup)
    whole = WholeRange(np.linspace(runup.speed_start, runup.speed_end, 41), "disc_r", candidates=2)
    events = []
    recommend(problem, Constraints(960.0, 1920.0, 0.8), n_omega_ex=9, n_eps=2, whole_range=whole,
              stage=lambda name: events.append(("stage", name)),
              progress=lambda fraction: events.append(("progress", fraction)))
    names = [name for kind, name in events if kind == "stage"]
    assert names == ["Floquet map (9 × 2 points)", "whole-range checks, up to 2 candidates", STAGES[2], STAGES[3]]
    assert all(name.startswith(stage) for name, stage in zip(names, STAGES))
    # each stage's fractions rise from above 0 to 1 (the refinement reports none)
    for k, name in enumerate(names):
        start = events.index(("stage", name))
        end = events.index(("stage", names[k + 1])) if k + 1 < len(names) else len(events)
        fractions = [value for kind, value in events[start + 1:end] if kind == "progress"]
        if name == STAGES[2]:
            assert fractions == []
        else:
            assert fractions and fractions[-1] == pytest.approx(1.0) and np.all(np.diff(fractions) >= 0), name


def test_campbell_tells_its_progress_speed_by_speed():
    """``campbell`` and ``response`` (its Campbell pass) show progress: the fraction rises with each speed
    tracked, to 1."""
    from antiresonance.analysis.linear.campbell import campbell
    from antiresonance.io.model_file import load_model

    fractions = []
    campbell(load_model("examples/ross_tutorial.toml").model, np.linspace(0.0, 1200.0, 9), 4,
             progress=fractions.append)
    assert fractions == pytest.approx([k / 9 for k in range(2, 10)])


def test_response_stages_reach_a_terminal():
    """On a terminal (a pseudo-terminal here) ``response`` names its stages; ``--no-progress`` silences them."""
    import os
    import pty
    import subprocess
    import sys

    command = [sys.executable, "-m", "antiresonance.cli", "response", "examples/ross_tutorial.toml", "--speeds",
               "0:1200:40", "--json"]
    for extra, shown in (([], True), (["--no-progress"], False)):
        main, secondary = pty.openpty()
        process = subprocess.Popen(command + extra, stdout=subprocess.DEVNULL, stderr=secondary)
        os.close(secondary)
        text = b""
        try:
            while True:  # read as it comes: a full pseudo-terminal buffer would block the command
                try:
                    chunk = os.read(main, 65536)
                except OSError:  # the command ended and closed its end
                    break
                if not chunk:
                    break
                text += chunk
            code = process.wait(timeout=300)
        finally:
            os.close(main)
            if process.poll() is None:
                process.kill()
        assert code in (0, 1)
        words = text.decode(errors="replace")
        assert ("response: Campbell pass" in words and "response: stability" in words) == shown, words[-500:]
