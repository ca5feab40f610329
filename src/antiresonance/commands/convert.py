"""``antiresonance convert ROSS_ROTOR.toml --out MODEL.toml``: a rotor saved by ROSS as a ``shaft_line`` model.

Every ROSS field is converted or listed: a field not converted (:attr:`~antiresonance.io.ross_file.Conversion.lost`)
stops the conversion with exit 2 naming it, unless ``--allow-loss``, which writes the model and lists the losses
in its header and in ``--json``'s ``"lost"``.  The header and ``--json``'s ``"tables"`` also say what the converted
speed tables do against ROSS's (PCHIP and linear extrapolation as ROSS's; only tables summed at one node
resampled), and ``"seals"`` the ``[[seal]]`` tables (ROSS seals)."""

from __future__ import annotations


def register(subparsers) -> None:
    from .common import number

    parser = subparsers.add_parser("convert", help="convert a rotor file saved by ROSS (Rotor.save) into a "
                                                   "shaft_line model file")
    parser.add_argument("ross_file", help="TOML file written by ROSS's Rotor.save (ROSS 2.3 or 3.x)")
    parser.add_argument("--out", required=True, metavar="MODEL.toml", help="the shaft_line model file to write")
    parser.add_argument("--divisions", type=number(1, 1000, high_open=False, integer=True), default=4,
                        help="uniform segments per ROSS element (default 4, from a convergence check: the ROSS 3.1 "
                             "compressor's 10 lowest modes move < 0.05 %% at 8; the lumped model converges as 1/N²)")
    parser.add_argument("--speed-end", metavar="SPEED",
                        help="runup.speed_end (rad/s or '9000 rpm'; default the highest bearing-table speed)")
    parser.add_argument("--acceleration", type=number(0.0, None, low_open=True), default=10.0, help="runup.acceleration, rad/s² (default 10)")
    parser.add_argument("--allow-loss", action="store_true",
                        help="convert even when some ROSS fields cannot be (listed in the file's header and in "
                             "--json's \"lost\"); without it such a field is an error (exit 2)")
    parser.add_argument("--json", action="store_true", help="print a summary as JSON")
    parser.set_defaults(handler=run)


def header(source: str, conversion) -> str:
    """The converted file's comment header: provenance, frame, tables, seals, sleeves and losses."""
    lines = [f"shaft_line model converted by `antiresonance convert` from {source}",
             "(ROSS frame x horizontal, y vertical → y vertical, z horizontal; x_ROSS = −z)"]
    tables = conversion.tables
    if tables:
        deviation = (f", largest deviation {tables['resampled_max_deviation']:.2g}" if tables.get("summed") else "")
        lines += [f"speed tables: ROSS {tables['ross_interpolation']} over {tables['axis']}; here "
                  f"{tables['interpolation']}{deviation}",
                  f"  outside a table: ROSS {tables['ross_extrapolation']}; here {tables['extrapolation']}"]
    if conversion.seals:
        lines.append("seals (ROSS SealElement, written as [[seal]] tables): "
                     + ", ".join(f"{name!r} at {station}" for name, station in conversion.seals))
    if conversion.sleeves:
        lines.append(f"sleeves: {conversion.sleeves} nodes' parallel shaft elements combined into one tube each "
                     "(summed ρA, ρI, EI, κGA)")
    if conversion.lost:
        lines.append(f"NOT CONVERTED ({len(conversion.lost)} ROSS fields, --allow-loss):")
        lines += [f"  {item}" for item in conversion.lost]
    return "".join(f"# {line}\n" for line in lines)


def run(args) -> int:
    import tomli_w

    from ..io.model_file import build
    from ..io.results import check_output, dumps, write_text
    from ..io.ross_file import convert, raise_loss, read_ross_file
    from ..units import speed

    check_output(args.out, "--out")
    end = None if args.speed_end is None else speed(args.speed_end, "--speed-end")
    conversion = convert(read_ross_file(args.ross_file), args.divisions, end, args.acceleration)
    if conversion.lost and not args.allow_loss:
        raise_loss(conversion.lost)
    data = conversion.model
    line = build(data).model  # the written file is one that loads
    write_text(header(args.ross_file, conversion) + tomli_w.dumps(data), args.out)
    summary = {"out": str(args.out), "segments": len(line.segments), "stations": line.n_stations,
               "added_masses": len(line.added_masses), "bearings": len(line.bearings), "seal_count": len(line.seals),
               "seals": [name for name, _ in conversion.seals], "sleeves": conversion.sleeves,
               "total_mass_kg": line.total_mass, "shear_deformation": line.shear,
               "tables": conversion.tables, "lost": conversion.lost}
    print(dumps(summary) if args.json else
          f"wrote {args.out}: {summary['segments']} segments, {summary['added_masses']} disks, "
          f"{summary['bearings']} bearings, {len(line.seals)} seals, "
          f"{summary['total_mass_kg']:.3f} kg" + (f"; {len(conversion.lost)} ROSS fields not converted (listed "
                                                  "in its header)" if conversion.lost else ""))
    return 0
