"""Progress on stderr for the work a command waits on: the stage's name, a bar, the fraction done, the time the
stage has taken and an estimate of the time it has left.

Shown only on a terminal: when stderr is a file or a pipe (a script, a test, a CI log) nothing is written, so
what is read from stderr is the command's own lines; ``--no-progress`` turns it off on a terminal too.  A
command of several stages (``design``: the Floquet map, the whole-range checks, the run-ups) names each as it
begins (:meth:`ProgressLine.stage`); the finished stages stay on screen, complete, with the time they took.

The estimate is the mean rate of the stage so far carried to its end (:func:`remaining`): after 2 of 10 equal
steps in 4 s, 16 s.  Before the first step it is unknown (``-:--:--``).
"""

from __future__ import annotations

import sys
from contextlib import contextmanager


def remaining(elapsed: float | None, fraction: float | None) -> float | None:
    """The time left (s) of a stage ``fraction`` done (0-1) after ``elapsed`` s, at its mean rate so far:
    ``elapsed · (1 − fraction) / fraction``; 0 once done, None before anything is done or without a clock."""
    if elapsed is None or fraction is None or fraction <= 0:
        return None
    return 0.0 if fraction >= 1 else elapsed * (1.0 - fraction) / fraction


def clock_text(seconds: float | None, up: bool = False) -> str:
    """``H:MM:SS`` of ``seconds`` (whole seconds down, or ``up``), ``-:--:--`` when unknown."""
    if seconds is None:
        return "-:--:--"
    whole = int(-(-seconds // 1) if up else seconds // 1)
    return f"{whole // 3600}:{whole // 60 % 60:02d}:{whole % 60:02d}"


def times_text(elapsed: float | None, fraction: float | None, finished: bool = False) -> str:
    """``0:00:04 elapsed, ~0:00:16 left`` of a stage ``fraction`` done after ``elapsed`` s; the estimate left out
    once it is ``finished``."""
    text = f"{clock_text(elapsed)} elapsed"
    return text if finished else f"{text}, ~{clock_text(remaining(elapsed, fraction), up=True)} left"


class ProgressLine:
    """What a progress display yields: called with the fraction (0-1) of the current stage done;
    :meth:`stage` ends that stage (complete, its time kept on screen) and begins the next, named."""

    def __init__(self, bar, description: str):
        self._bar, self._description = bar, description
        self._task = bar.add_task(description, total=1.0)
        self._used = False  # a fraction reported or a stage named: a new stage gets a line of its own

    def __call__(self, fraction: float) -> None:
        self._used = True
        self._bar.update(self._task, completed=min(max(float(fraction), 0.0), 1.0))

    def stage(self, name: str) -> None:
        """Begin the stage ``name`` (shown as ``DESCRIPTION: name``), the current one marked done and left on
        screen; the first stage of a display that has shown nothing yet takes over its line and restarts its
        clock."""
        if self._used:
            self.finish()
            self._task = self._bar.add_task("", total=1.0)
        else:
            self._bar.reset(self._task)
        self._used = True
        self._bar.update(self._task, description=f"{self._description}: {name}")

    def finish(self) -> None:
        """The current stage done: 100 %, its time frozen."""
        self._bar.update(self._task, completed=1.0)
        self._bar.stop_task(self._task)

    def elapsed(self) -> float | None:
        """Seconds the current stage has run."""
        return self._bar.tasks[self._task].elapsed

    def remaining(self) -> float | None:
        """Estimate of the seconds the current stage has left (:func:`remaining`)."""
        task = self._bar.tasks[self._task]
        return remaining(task.elapsed, task.completed / task.total)


def _columns():
    from rich.progress import BarColumn, ProgressColumn, TextColumn
    from rich.text import Text

    class Times(ProgressColumn):
        """:func:`times_text` of a stage."""

        def render(self, task):
            elapsed = task.finished_time if task.finished else task.elapsed
            return Text(times_text(elapsed, task.completed / task.total, task.finished), style="progress.elapsed")

    return (TextColumn("{task.description}"), BarColumn(), TextColumn("{task.percentage:>5.1f}%"), Times())


@contextmanager
def progress_bar(description: str, enabled: bool = True, *, stream=None, terminal: bool | None = None, clock=None):
    """A progress display on ``stream`` (stderr) when ``enabled`` and the stream is a terminal (``terminal``
    overrides the check); yields a :class:`ProgressLine`, or None when nothing is shown.  ``clock``: a
    function giving the time in seconds (default the monotonic clock).  On a normal exit the current stage is
    marked done; on an error or a stop it is left where it was."""
    stream = sys.stderr if stream is None else stream
    if terminal is None:
        isatty = getattr(stream, "isatty", None)
        terminal = bool(isatty and isatty())
    if not (enabled and terminal):
        yield None
        return
    from rich.console import Console
    from rich.progress import Progress

    console = Console(file=stream, force_terminal=True)
    with Progress(*_columns(), console=console, transient=False,
                  **({} if clock is None else {"get_time": clock})) as bar:
        line = ProgressLine(bar, description)
        yield line
        line.finish()
