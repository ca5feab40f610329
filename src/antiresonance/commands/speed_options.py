"""Speed-grid, operating-range and display-unit options shared by the Campbell, stability, response and report
commands."""

from __future__ import annotations


def add_speeds_argument(parser, help_text: str = "speed grid, rad/s or with a unit ('0:9000rpm:50'); "
                                                 "default: the run-up range, 50 speeds") -> None:
    parser.add_argument("--speeds", metavar="START:STOP:N", help=help_text)


def add_operating_argument(parser) -> None:
    parser.add_argument("--operating-range", metavar="A:B",
                        help="operating speed range (minimum operating to maximum continuous speed), rad/s or "
                             "with a unit ('3000rpm:3600rpm'); default: the model file's [operating]")
    add_units_argument(parser)


def parse_grid(text: str, key: str = "--speeds", args=None):
    """``"0:2400:2001"`` → numpy grid (rad/s); units allowed on the ends (``0:9000rpm:500``); N is held to the
    ``speeds`` resource limit (:mod:`~antiresonance.commands.guards`, lifted by ``args.allow_large``)."""
    import numpy as np

    from ..errors import InputError
    from ..units import speed
    from .guards import speeds

    parts = text.split(":")
    if len(parts) != 3:
        raise InputError(key, text, "expected START:STOP:N")
    start, stop = speed(parts[0], key), speed(parts[1], key)
    try:
        count = int(parts[2])
    except ValueError:
        raise InputError(key, text, "N must be an integer ≥ 2") from None
    if count < 2 or not stop > start or start < 0:
        raise InputError(key, text, "need 0 ≤ START < STOP and N ≥ 2")
    speeds(args, count, key, text)
    return np.linspace(start, stop, count)


def speed_grid(args, spec, points: int = 50):
    """The ``--speeds`` grid (rad/s), or ``points`` speeds over the model's run-up range."""
    import numpy as np

    if args.speeds:
        return parse_grid(args.speeds, "--speeds", args)
    return np.linspace(spec.runup.speed_start, spec.runup.speed_end, points)


def operating_range(args, spec) -> tuple[float, float] | None:
    """(minimum operating, maximum continuous) speed in rad/s from ``--operating-range`` or ``[operating]``."""
    import math

    from ..errors import InputError
    from ..io.common_sections import operating_range as file_range
    from ..units import speed

    if getattr(args, "operating_range", None):
        parts = args.operating_range.split(":")
        if len(parts) != 2:
            raise InputError("--operating-range", args.operating_range, "expected A:B (rad/s or with a unit)")
        low, high = (speed(p, "--operating-range") for p in parts)
        if not (math.isfinite(low) and math.isfinite(high) and 0 <= low <= high):
            raise InputError("--operating-range", args.operating_range, "need finite 0 ≤ A ≤ B")
        return low, high
    return file_range(spec.source.get("operating"))


UNITS = ("rad/s", "rpm", "Hz")


def add_units_argument(parser) -> None:
    parser.add_argument("--units", choices=UNITS, help="speed unit of the text tables and figures (default: the "
                                                       "unit written in --speeds/--operating-range, else in the "
                                                       "model file's [operating] and [runup], else rad/s)")


def unit(args, spec=None) -> tuple[str, float]:
    """Display unit of the speeds: ``--units``; else the first unit written in ``--speeds``,
    ``--operating-range``, or the model file's ``[operating]`` and ``[runup]`` speeds (``spec``); else rad/s."""
    from ..units import display_unit

    if getattr(args, "units", None):
        return display_unit(args.units)
    written = [getattr(args, "speeds", None), getattr(args, "operating_range", None)]
    if spec is not None:
        sections = (spec.source.get("operating"), spec.source.get("runup"))
        written += [v for s in sections if isinstance(s, dict) for v in s.values() if isinstance(v, str)]
    named = next((text for text in written if text and any(u in text.lower() for u in ("rpm", "hz", "rad"))), "")
    return display_unit(named)
