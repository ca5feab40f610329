"""``antiresonance modes MODEL``: eigenvalues, damping ratios, mode shapes, anti-resonance candidates."""

from __future__ import annotations

from .common import add_model_arguments, emit, load

LARGE_MODEL = 160  # states above which a dense eigensolution of every state is not the default (eigen.DENSE_MAX_STATES)
LARGE_DEFAULT = 24  # eigenvalues listed by default above it: 12 oscillatory modes and their conjugates (ROSS: 12)


def register(subparsers) -> None:
    parser = subparsers.add_parser("modes", help="eigenvalues and anti-resonance candidate frequencies")
    add_model_arguments(parser)
    parser.add_argument("--figure", metavar="FILE.png", help="write the mode shapes with the whirl orbits")
    parser.add_argument("--count", metavar="N|all",
                        help="list only the lowest N eigenvalues (by |Im λ|) in the table and the JSON; 'all': "
                             f"every one (default: all up to {LARGE_MODEL} states, else the lowest "
                             f"{LARGE_DEFAULT} by shift-invert, overdamped roots left out)")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..analysis.linear.modes import modes
    from ..errors import InputError

    text = (args.count or "").strip().lower()
    if text not in ("", "all") and not (text.isdigit() and int(text) >= 1):
        raise InputError("--count", args.count, "must be an integer ≥ 1 (the number of eigenvalues listed) or 'all'")
    spec = load(args)
    system = spec.model.system()
    states = 2 * system.n_dof
    count = int(text) if text.isdigit() else LARGE_DEFAULT if not text and states > LARGE_MODEL else None
    if states > LARGE_MODEL and count is not None:  # the lowest modes only: shift-invert, no dense eigensolution
        from ..analysis.linear.eigen import lowest_modes
        from .common import stderr

        result = lowest_modes(system, (count + 1) // 2)
        stderr(f"{states} states: the lowest {(count + 1) // 2} oscillatory modes by shift-invert (overdamped "
               "roots not listed; --count all for every eigenvalue, by the dense eigensolution)")
    else:
        result = modes(system)
    summary = result.to_dict()
    summary["eigenvalues_method"] = "dense" if result.eigenvalues.size == states else "shift-invert"
    listed = summary["eigenvalues"][:count]
    lines = [f"{'#':>3}{'Re λ 1/s':>14}{'Im λ rad/s':>14}{'ζ':>9}  dominant"]
    for k, row in enumerate(listed):
        lines.append(f"{k:>3}{row['real']:>14.3f}{row['imag']:>14.3f}{row['damping_ratio']:>9.4f}  {row['dominant_dof']}")
    if len(listed) < states:
        lines.append(f"(the lowest {len(listed)} of {states} eigenvalues: --count)")
        summary["eigenvalues"], summary["eigenvalues_total"] = listed, states
    lines.append("candidate Ω_ex (rad/s): " + ", ".join(
        f"(ω{c['mode_j']}{'-' if c['kind'] == 'difference' else '+'}ω{c['mode_i']})/{c['n']} = {c['omega_ex_rad_s']:.1f}"
        for c in result.candidates() if c["n"] == 1))
    if args.figure:
        write_modes_figure(result, spec, args.figure, f"mode shapes: {spec.source['model'].get('name', '')} "
                                                      f"({args.model})")
    emit(args, summary, result.to_xarray, spec, "\n".join(lines), result.parameters)
    return 0


def station_positions(spec, station_names):
    """Axial positions (m) of the named stations of a shaft line; None for lumped models (plotted by name)."""
    if spec.kind != "shaft_line":
        return None
    return [float(spec.model.positions[spec.model.index(name)]) for name in station_names]


def write_modes_figure(result, spec, path, caption: str) -> None:
    import matplotlib.pyplot as plt

    from ..io.results import write_figure
    from ..plots.mode_shapes import mode_shapes_figure

    names = [label[:-2] for label in result.dof_labels[::2]]
    figure = mode_shapes_figure(result, station_positions(spec, names), caption=caption)
    write_figure(figure, path)
    plt.close(figure)
