"""``antiresonance map MODEL --omega-ex A:B:N --eps A:B:N --out map.nc``: (Ω_ex, ε) maps on Dask, resumable."""

from __future__ import annotations

from .common import add_model_arguments, number
from .options import add_point_options

KINDS = ("floquet", "runup")  # the map kinds of antiresonance.analysis.design.maps.MAP_KINDS (kept light for --help)


def register(subparsers) -> None:
    parser = subparsers.add_parser("map", help="(Ω_ex, ε) map of Floquet damping or run-up peaks, in parallel")
    add_model_arguments(parser, out_help="the map's NetCDF file (required); rerun the same command to resume it")
    parser.add_argument("--omega-ex", required=True, metavar="A:B:N", help="Ω_ex grid, rad/s (units allowed)")
    parser.add_argument("--eps", required=True, metavar="A:B:N", help="ε_K grid (ε_C in the model's ratio)")
    parser.add_argument("--kind", choices=KINDS, default="floquet",
                        help="floquet: decay rate of the least-damped (or --mode) mode at --speed; runup: run-up "
                             "peaks (model's [runup])")
    add_point_options(parser, speed_default="critical1",
                      speed_help="speed of the Floquet map, or the critical speed whose peak a run-up map records")
    parser.add_argument("--output", metavar="DOF", help="run-up output, e.g. disc_r (default: first station's r)")
    parser.add_argument("--operating-max", metavar="SPEED", help="top of the operating range (default run-up end)")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="use a running Dask scheduler (tcp://host:8786)")
    parser.add_argument("--workers", type=number(1, None, integer=True), metavar="N",
                        help="LocalCluster worker processes, ≥ 1 (default: cores)")
    parser.add_argument("--figure", metavar="FILE.png", help="also write the heatmap (and stability chart)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


def grids(args):
    """(Ω_ex grid, ε grid) from ``--omega-ex`` and ``--eps``, their product held to the ``grid_points`` limit."""
    from ..errors import InputError
    from .guards import grid_points
    from .response import parse_grid

    omega_ex = parse_grid(args.omega_ex, "--omega-ex", args)
    if omega_ex[0] <= 0:
        raise InputError("--omega-ex", args.omega_ex, "Ω_ex must be > 0")
    eps = parse_grid(args.eps, "--eps", args)
    if eps[-1] >= 1:
        raise InputError("--eps", args.eps, "ε must stay below 1")
    grid_points(args, omega_ex.size * eps.size, "--omega-ex × --eps", f"{omega_ex.size} × {eps.size}")
    return omega_ex, eps


def operating_max(text: str | None, key: str = "--operating-max") -> float | None:
    """``--operating-max``: None or a finite speed > 0 rad/s."""
    from ..errors import InputError
    from ..units import speed

    if text is None:
        return None
    value = speed(text, key)
    if not value > 0:
        raise InputError(key, text, "must be a speed > 0 rad/s")
    return value


def run(args) -> int:
    import xarray as xr

    from ..analysis.design.maps import MAP_KINDS, at_depth
    from ..analysis.design.rules import instability_bands, rule_frequencies
    from ..errors import InputError
    from ..io.results import dumps, with_provenance
    from ..sweeps.maps import run_map
    from .common import load, progress_bar, stderr
    from .options import design_problem

    if not args.out:
        raise InputError("--out", None, "a map needs --out FILE.nc (its store, for resuming)")
    if args.scheduler is not None:  # checked before anything runs, even when every point is already done
        from ..sweeps.cluster import check_address

        check_address(args.scheduler)
    from .common import output_dof
    from .guards import floquet_steps, runup_steps

    spec = load(args)
    omega_ex, eps = grids(args)
    kind = MAP_KINDS[args.kind]
    notes = []  # said on stderr once every option has been checked (an error stays one line)
    problem = design_problem(args, spec, floquet=kind.shows_stability, operating_max=operating_max(args.operating_max),
                             announce=notes.append)
    system = problem.system
    output_dof(args.output, system)
    deepest = float(eps[-1])
    if not kind.shows_stability:  # a run-up map: the fastest excitation sets the step
        runup_steps(args, spec.runup, spec.control, at_depth(spec.excitation, deepest, omega_ex[-1]))
    else:  # the slowest excitation has the longest period
        floquet_steps(args, system, at_depth(spec.excitation, deepest, omega_ex[0]), problem.floquet_control)
    provenance = with_provenance(xr.Dataset(), system.parameters, spec.source).attrs
    with progress_bar(f"{kind.name} map, points", not args.no_progress) as bar:
        design_map, computed = run_map(kind, problem, omega_ex, eps, args.out, scheduler=args.scheduler,
                                       workers=args.workers, attrs=provenance, announce=notes.append,
                                       progress=(lambda done, total: bar(done / total)) if bar else None)
    for note in notes:
        stderr(note)
    field = kind.objective
    values = design_map.values[field]
    best = design_map.best()
    summary = {"kind": kind.name, "out": args.out, "points": int(values.size), "computed_now": computed,
               "best": None if best is None else {"omega_ex_rad_s": float(omega_ex[best[0]]),
                                                  "eps": float(eps[best[1]]), field: float(values[best])}}
    if kind.shows_stability:
        summary["speed_rad_s"] = problem.speed
        summary["instability_bands"] = instability_bands(design_map, system, problem.n_modes)
    if args.figure:
        _figures(args.figure, design_map, field, rule_frequencies(system, n_modes=problem.n_modes),
                 spec.model.reference_speed)
    if args.json:
        print(dumps(summary))
        return 0
    print(f"{kind.name} map {values.shape[0]}×{values.shape[1]} points ({computed} computed now) → {args.out}")
    if best is None:
        print("no stable grid point")
    else:
        print(f"best robust grid point: Ω_ex = {omega_ex[best[0]]:.1f} rad/s, ε = {eps[best[1]]:.3f}: {field} = "
              f"{values[best] * kind.scale:.4g} {kind.unit}")
    for band in summary.get("instability_bands", []):
        near = (band["nearest_rule"] if band["rule_omega_ex_rad_s"] is None else
                f"near {band['nearest_rule']} = {band['rule_omega_ex_rad_s']:.1f}")
        print(f"unstable at ε = {band['eps']:.3f}: Ω_ex {band['omega_ex_from_rad_s']:.1f}–{band['omega_ex_to_rad_s']:.1f}"
              f" rad/s ({near})")
    return 0


def _figures(path, design_map, field, rules, omega0) -> None:
    import matplotlib.pyplot as plt

    from ..io.results import write_figure
    from ..plots.maps import heatmap, stability_chart

    panels = 2 if design_map.kind.shows_stability else 1
    figure, axes = plt.subplots(1, panels, figsize=(6.5 * panels, 4.5), squeeze=False)
    heatmap(design_map, field, ax=axes[0, 0], omega0=omega0, rules=rules)
    if panels == 2:
        stability_chart(design_map, ax=axes[0, 1], omega0=omega0, rules=rules)
    figure.tight_layout()
    write_figure(figure, path)
    plt.close(figure)
