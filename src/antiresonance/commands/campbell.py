"""``antiresonance campbell MODEL --speeds A:B:N``: Campbell diagram, whirl, log dec and critical speeds."""

from __future__ import annotations

from .common import add_model_arguments
from .speed_options import add_operating_argument, add_speeds_argument


def register(subparsers) -> None:
    parser = subparsers.add_parser("campbell", help="Campbell diagram: damped frequencies, log dec, whirl and "
                                                    "critical speeds over speed")
    add_model_arguments(parser, out_help="write the tracked modes and critical speeds to FILE.nc")
    add_speeds_argument(parser)
    add_operating_argument(parser)
    parser.add_argument("--modes", type=int, default=8, metavar="N", help="number of modes tracked (default 8)")
    parser.add_argument("--harmonics", default="1", metavar="H,H,…",
                        help="excitation orders whose crossings are critical speeds (default 1; e.g. 0.5,1,2)")
    parser.add_argument("--figure", metavar="FILE.png", help="write the Campbell diagram")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


def harmonics(text: str) -> tuple[float, ...]:
    import math

    from ..errors import InputError

    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise InputError("--harmonics", text, "expected numbers separated by commas, e.g. 0.5,1,2") from None
    if not values or not all(math.isfinite(v) and v > 0 for v in values):
        raise InputError("--harmonics", text, "every harmonic must be finite and > 0")
    return values


def critical_table(rows, unit) -> str:
    """The critical speeds in ``unit``, with an rpm column beside another unit."""
    name, factor = unit
    rpm = name != "rpm"
    lines = [f"{'mode':>5}{'h':>6}{'speed ' + name:>16}" + (f"{'speed rpm':>11}" if rpm else "")
             + f"{'ω_d ' + name:>14}{'whirl':>10}{'log dec':>10}"]
    for r in rows:
        lines.append(f"{r['mode']:>5}{r['harmonic']:>6g}{r['speed_rad_s'] / factor:>16.2f}"
                     + (f"{r['speed_rad_s'] * 60 / (2 * 3.141592653589793):>11.0f}" if rpm else "")
                     + f"{r['frequency_rad_s'] / factor:>14.2f}{r['whirl']:>10}{r['log_dec']:>10.4f}")
    return "\n".join(lines)


def run(args) -> int:
    from ..analysis.linear.campbell import campbell
    from ..errors import InputError
    from .common import emit, load, progress_bar
    from .speed_options import operating_range, speed_grid, unit

    if args.modes < 1 or args.modes > 200:
        raise InputError("--modes", args.modes, "must be an integer in [1, 200]")
    spec = load(args)
    speeds = speed_grid(args, spec)
    with progress_bar("campbell: modes tracked over speed", not args.no_progress) as bar:
        result = campbell(spec.model, speeds, args.modes, harmonics(args.harmonics), bar)
    shown = unit(args, spec)
    human = (f"Campbell diagram, {speeds.size} speeds {speeds[0]:.1f}–{speeds[-1]:.1f} rad/s, "
             f"{result.eigenvalues.shape[1]} modes ({result.method} eigensolution)\ncritical speeds:\n"
             + critical_table(result.critical_speeds, shown))
    if result.overdamped_crossings:
        human += ("\noverdamped crossings (ζ ≥ 0.707: no resonance peak, not critical speeds):\n"
                  + critical_table(result.overdamped_crossings, shown))
    if args.figure:
        write_campbell_figure(result, args.figure, shown, f"Campbell diagram: {spec.source['model'].get('name', '')}"
                              f" ({args.model})", operating_range(args, spec))
    emit(args, result.to_dict(), result.to_xarray, spec, human, result.parameters)
    return 0


def write_campbell_figure(result, path, unit, title: str, operating=None) -> None:
    import matplotlib.pyplot as plt

    from ..io.results import write_figure
    from ..plots.campbell import campbell_figure

    figure, ax = plt.subplots(figsize=(8.0, 5.4), layout="constrained")
    campbell_figure(result, ax=ax, unit=unit, title=title, operating=operating)
    write_figure(figure, path)
    plt.close(figure)
