"""``antiresonance stability MODEL --speeds A:B:N``: least log dec over speed, onset of instability, WFR."""

from __future__ import annotations

from .common import add_model_arguments
from .speed_options import add_operating_argument, add_speeds_argument


def register(subparsers) -> None:
    parser = subparsers.add_parser("stability", help="least log dec over speed, onset speed of instability, "
                                                     "whirl frequency ratio, API 684 Level I style verdict")
    add_model_arguments(parser, out_help="write the least log dec over speed to FILE.nc")
    add_speeds_argument(parser)
    add_operating_argument(parser)
    parser.add_argument("--modes", type=int, default=8, metavar="N", help="lowest N modes examined (default 8)")
    parser.add_argument("--figure", metavar="FILE.png", help="write the least log dec against speed")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..analysis.periodic.range_stability import modulated_stability_threshold
    from ..errors import InputError
    from .common import emit, load
    from .speed_options import operating_range, speed_grid, unit

    if args.modes < 1 or args.modes > 200:
        raise InputError("--modes", args.modes, "must be an integer in [1, 200]")
    spec = load(args)
    result = modulated_stability_threshold(spec.model, speed_grid(args, spec), args.modes,
                                           operating_range(args, spec), spec.excitation)
    if args.figure:
        write_stability_figure(result, args.figure, unit(args, spec),
                               f"stability: {spec.source['model'].get('name', '')} ({args.model})")
    emit(args, result.to_dict(), result.to_xarray, spec, result.message(), result.parameters)
    return 1 if result.verdict == "unstable" else 0


def write_stability_figure(result, path, unit, title: str) -> None:
    import matplotlib.pyplot as plt

    from ..io.results import write_figure
    from ..plots.campbell import stability_figure

    figure, ax = plt.subplots(figsize=(7.5, 4.4), layout="constrained")
    stability_figure(result, ax=ax, unit=unit, title=title)
    write_figure(figure, path)
    plt.close(figure)
