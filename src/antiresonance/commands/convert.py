"""``antiresonance convert ROSS_ROTOR.toml --out MODEL.toml``: a rotor saved by ROSS as a ``shaft_line`` model."""

from __future__ import annotations


def register(subparsers) -> None:
    from .common import number

    parser = subparsers.add_parser("convert", help="convert a rotor file saved by ROSS (Rotor.save) into a "
                                                   "shaft_line model file")
    parser.add_argument("ross_file", help="TOML file written by ROSS's Rotor.save (ROSS 2.3 or 3.x)")
    parser.add_argument("--out", required=True, metavar="MODEL.toml", help="the shaft_line model file to write")
    parser.add_argument("--divisions", type=number(1, 1000, high_open=False, integer=True), default=4,
                        help="uniform segments per ROSS element (default 4; the lumped model converges as 1/N²)")
    parser.add_argument("--speed-end", metavar="SPEED",
                        help="runup.speed_end (rad/s or '9000 rpm'; default the highest bearing-table speed)")
    parser.add_argument("--acceleration", type=number(0.0, None, low_open=True), default=10.0, help="runup.acceleration, rad/s² (default 10)")
    parser.add_argument("--json", action="store_true", help="print a summary as JSON")
    parser.set_defaults(handler=run)


def run(args) -> int:
    import tomli_w

    from ..io.model_file import build
    from ..io.results import check_output, dumps, write_text
    from ..io.ross_file import read_ross_file, shaft_line_data
    from ..units import speed

    check_output(args.out, "--out")
    end = None if args.speed_end is None else speed(args.speed_end, "--speed-end")
    data = shaft_line_data(read_ross_file(args.ross_file), args.divisions, end, args.acceleration)
    line = build(data).model  # the written file is one that loads
    header = (f"# shaft_line model converted by `antiresonance convert` from {args.ross_file}\n"
              "# (ROSS frame x horizontal, y vertical → y vertical, z horizontal; x_ROSS = −z)\n")
    write_text(header + tomli_w.dumps(data), args.out)
    summary = {"out": str(args.out), "segments": len(line.segments), "stations": line.n_stations,
               "added_masses": len(line.added_masses), "bearings": len(line.bearings),
               "total_mass_kg": line.total_mass, "shear_deformation": line.shear}
    print(dumps(summary) if args.json else
          f"wrote {args.out}: {summary['segments']} segments, {summary['added_masses']} disks, "
          f"{summary['bearings']} bearings, {summary['total_mass_kg']:.3f} kg")
    return 0
