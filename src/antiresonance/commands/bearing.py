"""``antiresonance bearing BEARING.toml``: Reynolds-equation bearing coefficients over speed, and pad motion."""

from __future__ import annotations

import math

from .common import add_limits_argument, number, progress_bar


def register(subparsers) -> None:
    parser = subparsers.add_parser("bearing", help="fluid-film bearing: equilibrium, 8 coefficients, speed table, "
                                                   "pad motion")
    parser.add_argument("model", help="bearing file (TOML, [model] type = 'bearing')")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                        help="override a key of the bearing file, e.g. --set bearing.clearance=2e-4")
    speeds = parser.add_mutually_exclusive_group()
    speeds.add_argument("--speed", metavar="SPEED", help="one speed (rad/s, or '7200 rpm')")
    speeds.add_argument("--speeds", metavar="START:STOP:N", help="N speeds from START to STOP")
    parser.add_argument("--pad-motion", action="store_true",
                        help="also run the pad-motion analysis of the file's [pad_motion] section")
    parser.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    parser.add_argument("--out", metavar="FILE.nc", help="write the speed table (.nc or .csv; pad motion: "
                                                        "FILE_pad_motion.nc)")
    parser.add_argument("--figure", metavar="FILE.png", help="figure 9 equivalent (coefficients vs speed); with "
                                                             "--pad-motion also FILE_pad_motion.png (figure 2)")
    parser.add_argument("--reference-speed", type=number(0.0, None, low_open=True), metavar="OMEGA0",
                        help="with --figure: plot speeds as Ω/Ω0 with this Ω0 > 0 (rad/s)")
    parser.add_argument("--band-eps", type=number(0.0, 1.0), metavar="EPS",
                        help="with --figure: shade K_yy, C_yy × (1 ± EPS), EPS in [0, 1), in the speed figure, as in "
                             "the paper's figure 9")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_limits_argument(parser)
    parser.set_defaults(handler=run)


def _sibling(path: str, suffix: str, extension: str) -> str:
    from pathlib import Path

    p = Path(path)
    return str(p.with_name(f"{p.stem}{suffix}{extension}"))


def run(args) -> int:
    from ..bearings.reynolds import FilmNotConverged
    from ..errors import InputError
    from ..io.bearing_file import load_bearing_file
    from ..io.results import check_output
    from .guards import film_cells

    for option in ("reference_speed", "band_eps"):
        if getattr(args, option) is not None and not args.figure:
            raise InputError(f"--{option.replace('_', '-')}", getattr(args, option), "only used with --figure")
    for option, extension in (("out", ".nc"), ("figure", ".png")):
        path = getattr(args, option)
        if path:
            check_output(path, f"--{option}")
            if args.pad_motion:
                check_output(_sibling(path, "_pad_motion", extension), f"--{option}")
    spec = load_bearing_file(args.model, args.overrides)
    film_cells(args, spec.grid)
    try:
        return _run(args, spec)
    except FilmNotConverged as error:
        raise InputError("grid.tol", spec.grid.tol, f"the film solver did not converge ({error}): raise grid.tol "
                                                    "or coarsen the grid") from None


def _run(args, spec) -> int:
    import numpy as np

    from ..bearings.equilibrium import bearing_coefficients, speed_results
    from ..bearings.pad_motion import pad_motion, pad_motion_dataset
    from ..bearings.reynolds import FilmModel
    from ..bearings.speed_table import SpeedTable
    from ..errors import InputError
    from ..io.bearing_file import parse_speed_option
    from ..io.bearing_table import write_bearing_table
    from ..io.results import dumps, with_provenance, write_figure, write_netcdf
    from ..units import speed as to_speed

    if args.speed is not None:
        speeds = np.array([to_speed(args.speed, "--speed")])
        if not speeds[0] > 0:
            raise InputError("--speed", args.speed, "must be > 0 rad/s")
    elif args.speeds is not None:
        speeds = parse_speed_option(args.speeds)
    else:
        speeds = spec.speeds
    if speeds is None and not args.pad_motion:
        raise InputError("speeds", None, "give [speeds] in the file, --speed or --speeds (or --pad-motion)")
    film = FilmModel(spec.bearing, spec.grid)
    summary = {"bearing": {"name": spec.bearing.name, "geometry": spec.bearing.kind,
                           "load_N": spec.load.tolist()}}
    lines = []
    table = None
    if speeds is not None:
        with progress_bar("bearing speeds", not (args.no_progress or args.json) and speeds.size > 1) as progress:
            results = speed_results(film, spec.load, speeds, progress=progress)
        if len(results) > 1:
            table = SpeedTable.from_results(results, name=spec.bearing.name)
        records = [r.to_dict() for r in results]
        summary["speeds"] = records
        lines.append(f"{'speed rad/s':>12}{'ε':>8}{'φ deg':>8}{'S':>9}   K (N/m) yy yz zy zz  |  C (N·s/m)")
        for r in records:
            k, c = np.array(r["K"]).ravel(), np.array(r["C"]).ravel()
            lines.append(f"{r['speed_rad_s']:>12.2f}{r['eccentricity']:>8.4f}{r['attitude_deg']:>8.2f}"
                         f"{r['sommerfeld']:>9.4f}   " + " ".join(f"{v:10.4g}" for v in k) + "  | "
                         + " ".join(f"{v:10.4g}" for v in c))
    motions = []
    if args.pad_motion:
        motion = spec.pad_motion
        if not motion["omega_ex"]:
            raise InputError("pad_motion.omega_ex", motion["omega_ex"], "required for --pad-motion: a list of Ω_ex")
        if motion["sommerfeld"] is not None and motion["speed"] is not None:
            raise InputError("pad_motion.speed", motion["speed"], "give either sommerfeld or speed")
        w = math.hypot(*spec.load)
        speed = (motion["speed"] if motion["speed"] is not None
                 else spec.bearing.speed_for_sommerfeld(motion["sommerfeld"] or 1.0, w))
        static = bearing_coefficients(film, speed, spec.load)
        with progress_bar("pad motion", not (args.no_progress or args.json)) as progress:
            cases = [(a, o) for a in motion["amplitudes"] for o in motion["omega_ex"]]
            for k, (amplitude, omega_ex) in enumerate(cases):
                motions.append(pad_motion(film, speed, spec.load, amplitude, omega_ex, motion["phases"], static))
                if progress:
                    progress((k + 1) / len(cases))
        summary["pad_motion"] = {"speed_rad_s": speed, "static": static.to_dict(),
                                 "cases": [m.to_dict() for m in motions]}
        lines.append(f"pad motion at Ω = {speed:.2f} rad/s (S = {static.sommerfeld:.3g}, ε = "
                     f"{static.eccentricity:.3f}): equivalent depth ε of K_yy, K_zz, C_yy, C_zz; max |ΔF|/W")
        for m in motions:
            eps_k, eps_c = m.depth()
            lines.append(f"  d0 = {m.amplitude:5.1%} c, Ω_ex = {m.omega_ex:8.1f} rad/s: ε_K {eps_k[0, 0]:.3f} "
                         f"{eps_k[1, 1]:.3f}  ε_C {eps_c[0, 0]:.3f} {eps_c[1, 1]:.3f}  "
                         f"|ΔF|/W {m.to_dict()['induced_force_over_load']:.3f}")
    if args.out:
        if table is not None:
            write_bearing_table(table, args.out, spec.source)
        if motions:
            write_netcdf(with_provenance(pad_motion_dataset(motions), {}, spec.source),
                         _sibling(args.out, "_pad_motion", ".nc"))
    if args.figure:
        from ..plots.bearings import pad_motion_figure, speed_table_figure

        if table is not None:
            write_figure(speed_table_figure(table, args.reference_speed, args.band_eps or 0.0), args.figure)
        if motions:
            write_figure(pad_motion_figure(motions), _sibling(args.figure, "_pad_motion", ".png")
                         if table is not None else args.figure)
    if args.json:
        print(dumps(summary))
    else:
        print("\n".join(lines))
    return 0

