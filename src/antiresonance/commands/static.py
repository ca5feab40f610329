"""``antiresonance static MODEL``: the bearings' static reactions and the shaft's deflection under gravity."""

from __future__ import annotations

from .common import add_model_arguments, emit, load, number


def register(subparsers) -> None:
    parser = subparsers.add_parser("static", help="bearing reactions and shaft deflection under gravity (rigid "
                                                  "supports at the bearings), as ROSS's run_static")
    add_model_arguments(parser, out_help="write the reactions and the deflection to FILE.nc")
    parser.add_argument("--gravity", type=number(0.0, None, low_open=True), metavar="G",
                        help="g in m/s² (default: the model's [rotor] gravity where it is > 0, else 9.80665)")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..analysis.linear.static import STANDARD_GRAVITY
    from ..analysis.methods import static_equilibrium

    spec = load(args)
    model_gravity = float(getattr(spec.model, "gravity", 0.0) or 0.0)
    gravity = args.gravity or model_gravity or STANDARD_GRAVITY
    result = static_equilibrium(spec.model, gravity)
    width = max(len("bearing"), *(len(row["name"]) for row in result.bearings)) + 2
    lines = [f"gravity {gravity:g} m/s² in −y, weight {result.weight:.1f} N; rigid supports at the bearings",
             f"{'bearing':<{width}}{'station':<16}{'reaction y N':>14}{'reaction z N':>14}{'load W_y N':>12}"]
    for row in result.bearings:
        lines.append(f"{row['name']:<{width}}{row['station'] or '-':<16}{row['reaction_N'][0]:>14.1f}"
                     f"{row['reaction_N'][1]:>14.1f}{row['load_N'][0]:>12.1f}"
                     + (f"  (each of {row['count']:g})" if row["count"] != 1 else ""))
    seals = getattr(spec.model, "seals", ())
    if seals:
        lines.append("seals (no support, no weight; left out): "
                     + ", ".join(f"{seal.name} at {seal.station}" for seal in seals))
    lines.append(f"{'station':<16}{'deflection y µm':>16}")
    lines += [f"{d['station']:<16}{d['y_m'] * 1e6:>16.3f}" for d in result.deflection]
    emit(args, result.to_dict(), result.to_xarray, spec, "\n".join(lines), spec.model.system(0.0).parameters)
    return 0
