"""The ``antiresonance`` command line: a thin layer over the Python API.

Exit status: 0 success, 1 the analysis ran but found the system unstable, 2 bad input (one line on stderr
naming the key, the value and the allowed range; no traceback), 130 interrupted (Ctrl-C or SIGTERM, one line;
a map's says how many points its store kept), 141 the output pipe was closed (``| head``, one line).  A value
accepted but probably not meant (an :class:`~antiresonance.errors.InputWarning`, e.g. an implausible modulus)
is one line ``antiresonance: warning: KEY = VALUE: …`` on stderr.
"""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
import warnings

from .commands import COMMANDS

PREFIX = "antiresonance: error: "
WARNING = "antiresonance: warning: "


class Once(argparse.Action):
    """An option that takes a value and may be given once: a second ``--speeds`` is an error, not the last one
    silently winning (``--set``, which adds, is the one option given many times)."""

    def __call__(self, parser, namespace, values, option_string=None):
        given = namespace.__dict__.setdefault("_given", set())
        if self.dest in given:
            parser.error(f"{option_string} given twice: give it once")
        given.add(self.dest)
        setattr(namespace, self.dest, values)


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, ``antiresonance: error: …``, and exit status 2; every
    option that takes a value may be given once (:class:`Once`)."""

    def add_argument(self, *names, **options):
        if names and names[0].startswith("-") and options.get("action", "store") == "store":
            options["action"] = Once
        return super().add_argument(*names, **options)

    def error(self, message: str):
        sys.stderr.write(f"{PREFIX}{message} (see {self.prog} --help)\n")
        raise SystemExit(2)


def parser() -> argparse.ArgumentParser:
    root = OneLineParser(
        prog="antiresonance", allow_abbrev=False,
        description="Rotor-bearing systems on time-periodic (adjustable) journal bearings. "
                    "SI units; speeds in rad/s unless a unit is given ('7200 rpm').")
    root.add_argument("--version", action="store_true", help="print the version and exit")
    subparsers = root.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"antiresonance.commands.{name}").register(subparsers)
    for command in subparsers.choices.values():  # an option is never abbreviated: --mode must not become --modes
        command.allow_abbrev = False
    return root


def _signalled(signum, frame):
    """SIGINT and SIGTERM raised in the main thread so that ``finally`` blocks (a sweep store's flush) run, as
    :class:`~antiresonance.errors.Interrupted`: a KeyboardInterrupt, but not the plain one, which CPython, once
    it escaped code run by an extension's import, remembers and turns into death by SIGINT at exit, whatever
    status the command returned."""
    from .errors import Interrupted

    raise Interrupted(signum, "interrupted" if signum == signal.SIGINT else "terminated")


def main(argv: list[str] | None = None) -> int:
    """Run the command of ``argv`` (default ``sys.argv[1:]``) and return its exit status; the signal handlers
    it installs are the previous ones again on return."""
    return _main(argv, after=None)


def script() -> None:
    """The program (``antiresonance``, ``python -m antiresonance.cli``): the command, then exit with its
    status.  SIGINT and SIGTERM go from the command's handlers straight to ignored once it has returned: a
    signal while the interpreter shuts down (a quarter of a second with Dask and Numba loaded), the work done
    and reported, would otherwise end the process by the signal, its status lost."""
    sys.exit(_main(None, after=signal.SIG_IGN))


def _main(argv: list[str] | None, after) -> int:
    # first thing: a signal while the parser is built or the command imports its modules ends quietly too
    previous = {signum: _install(signum, _signalled) for signum in (signal.SIGINT, signal.SIGTERM)}
    try:
        return _run(argv)
    except KeyboardInterrupt as interrupt:  # anywhere: parsing, imports, the command
        print(f"antiresonance: {getattr(interrupt, 'message', None) or 'interrupted'}", file=sys.stderr)
        return 130
    finally:
        for signum, handler in previous.items():
            _install(signum, handler if after is None else after)


def _run(argv: list[str] | None) -> int:
    args = parser().parse_args(argv)
    if args.version:
        from . import __version__

        print(__version__)
        return 0
    if not getattr(args, "handler", None):
        parser().print_help()
        return 2
    from .analysis.linear.speed_states import shared_speed_states
    from .errors import InputError
    from .solvers.threads import blas_threads

    try:  # one command: its analyses share the modes they solve at each speed
        with warnings.catch_warnings(), blas_threads(), shared_speed_states():
            warnings.showwarning = _one_line_warning(warnings.showwarning)
            return args.handler(args)
    except InputError as error:
        print(f"{PREFIX}{error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        _quiet_stdout()
        print("antiresonance: stopped: the output pipe was closed", file=sys.stderr)
        return 141
    except MemoryError:
        print(f"{PREFIX}memory = exhausted: the input asks for more memory than this machine has; reduce the grid, "
              "the speeds or the model size", file=sys.stderr)
        return 2
    except OSError as error:  # a file the checks could not foresee (disk full, permissions changed mid-run)
        print(f"{PREFIX}{error.filename or 'file'} = {error.strerror or error}: could not be read or written",
              file=sys.stderr)
        return 2


def _one_line_warning(show):
    """A ``warnings.showwarning`` that prints an input warning as one line, ``antiresonance: warning: …``, on
    stderr, and leaves any other warning to ``show``."""
    from .errors import InputWarning

    def showwarning(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, InputWarning):
            print(f"{WARNING}{message}", file=sys.stderr)
        else:
            show(message, category, filename, lineno, file, line)

    return showwarning


def _install(signum, handler):
    """Install a signal handler where Python allows it (the main thread); the previous handler, or None."""
    if handler is None:
        return None
    try:
        return signal.signal(signum, handler)
    except ValueError:  # not the main thread
        return None


def _quiet_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush does not raise again."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":
    script()
