"""Arguments and output shared by the subcommands."""

from __future__ import annotations

import argparse
import sys
from contextlib import contextmanager


def add_model_arguments(parser: argparse.ArgumentParser, out_help: str = "write the result to FILE.nc") -> None:
    parser.add_argument("model", help="model file (TOML)")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                        help="override a model-file key, e.g. --set excitation.eps=0.8 (speeds in rad/s, "
                             "or quoted with a unit: --set 'runup.speed_end=\"9000 rpm\"')")
    parser.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    parser.add_argument("--out", metavar="FILE.nc", help=out_help)
    add_limits_argument(parser)


def add_limits_argument(parser: argparse.ArgumentParser) -> None:
    from .guards import add_argument

    add_argument(parser)


def number(low: float | None = None, high: float | None = None, *, low_open: bool = False,
           high_open: bool = True, integer: bool = False):
    """An argparse ``type`` for a finite number in [low, high] (ends open as asked); errors say the range."""
    import math

    bounds = (("(" if low_open else "[") + ("-∞" if low is None else f"{low:g}") + ", "
              + ("∞" if high is None else f"{high:g}") + (")" if high_open or high is None else "]"))

    def convert(text: str):
        try:
            value = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if integer else 'a number'}") from None
        ok = math.isfinite(value)
        ok = ok and (low is None or (value > low if low_open else value >= low))
        ok = ok and (high is None or (value < high if high_open else value <= high))
        if not ok:
            raise argparse.ArgumentTypeError(f"{text!r} must be a finite {'integer' if integer else 'number'} "
                                             f"in {bounds}")
        return value

    return convert


def load(args):
    """The model file of ``args``, after checking that its outputs (``--out``, ``--figure``) can be written."""
    from ..io.model_file import load_model
    from .guards import model_size

    check_outputs(args)
    spec = load_model(args.model, args.overrides, allow_large=getattr(args, "allow_large", False))
    model_size(args, spec)
    return spec


def check_outputs(args) -> None:
    """``--out`` and ``--figure`` can be written (refused before any work starts); a command whose ``--out`` is a
    directory (``report``) sets ``out_directory`` and checks it itself."""
    from ..io.results import check_output

    for option in ("figure",) if getattr(args, "out_directory", False) else ("out", "figure"):
        if getattr(args, option, None):
            check_output(getattr(args, option), f"--{option}")


def emit(args, summary: dict, dataset, spec, human: str, parameters: dict) -> None:
    """Print JSON or a human summary, and write NetCDF (with the result's ``parameters`` and the model file as
    provenance) when asked; ``dataset`` may be a function making it, called only then (importing xarray and
    building the Dataset was 1 s of a 4 s ``campbell``)."""
    from ..io.results import dumps, with_provenance, write_netcdf

    if args.out:
        write_netcdf(with_provenance(dataset() if callable(dataset) else dataset, parameters, spec.source), args.out)
    if args.json:
        print(dumps(summary))
    else:
        print(human)
        if args.out:
            print(f"wrote {args.out}")


@contextmanager
def progress_bar(description: str, enabled: bool = True):
    """A progress display on stderr, shown only when stderr is a terminal (:mod:`.progress`): yields a callback
    taking the fraction done of the current stage (its ``stage(name)`` begins the next), or None."""
    from .progress import progress_bar as display

    with display(description, enabled) as line:
        yield line


def distinct_peaks(peaks: list[dict], window: float = 0.2) -> list[dict]:
    """``peaks`` with each maximum once: the windows (±``window``) of close critical speeds overlap, so one
    maximum of a curve is found near each of them, inside one window and at the edge of the others.  A row at a
    window's edge (no local maximum there) is left out when the same dof has a true maximum within ``window``
    of it; of rows at the same (dof, speed) the one labelled with the nearest critical speed is kept."""
    interior = [row for row in peaks if row.get("interior", True)]
    kept = [row for row in peaks if row.get("interior", True) or not any(
        other["dof"] == row["dof"] and abs(other["speed_rad_s"] - row["speed_rad_s"]) <= window * row["speed_rad_s"]
        for other in interior)]
    best: dict[tuple[str, float], tuple[float, dict]] = {}
    for row in kept:
        key = (row["dof"], round(row["speed_rad_s"], 9))
        distance = abs(row.get("near_speed_rad_s", row["speed_rad_s"]) - row["speed_rad_s"])
        if key not in best or distance < best[key][0]:
            best[key] = (distance, row)
    return [row for row in kept if best[(row["dof"], round(row["speed_rad_s"], 9))][1] is row]


def peak_table(peaks: list[dict]) -> str:
    """Plain-text table of peaks (µm, rad/s, rpm), each (dof, speed) once (:func:`distinct_peaks`)."""
    from ..units import to_rpm

    peaks = distinct_peaks(peaks)

    dof = max([12, *(len(p["dof"]) + 2 for p in peaks)])  # columns as wide as their longest name
    near = max([12, *(len(p["near"]) + 2 for p in peaks)])
    lines = [f"{'dof':<{dof}}{'near':<{near}}{'speed rad/s':>12}{'speed rpm':>11}{'amplitude µm':>14}"]
    for p in peaks:
        lines.append(f"{p['dof']:<{dof}}{p['near']:<{near}}{p['speed_rad_s']:>12.1f}"
                     f"{to_rpm(p['speed_rad_s']):>11.0f}"
                     f"{p['amplitude_m'] * 1e6:>14.3f}" + ("" if p.get("interior", True) else "  (window edge)"))
    return "\n".join(lines)


def output_dof(text: str | None, system, key: str = "--output") -> str | None:
    """``--output``: None (the default) or a dof name of ``system``'s output stations (``disc_r`` …)."""
    from ..errors import InputError

    if text is None:
        return None
    names = [f"{station.name}_{c}" for station in system.stations for c in "yzr"]
    if text not in names:
        raise InputError(key, text, f"must be one of {', '.join(names)}")
    return text


def stderr(text: str) -> None:
    print(text, file=sys.stderr)
