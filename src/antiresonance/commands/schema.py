"""``antiresonance schema jeffcott|shaft_line|bearing``: the JSON Schema of a file kind; ``--markdown``: the
reference of the files (``docs/model-files.md``), both from the key tables the readers validate against."""

from __future__ import annotations

KINDS = ("jeffcott", "shaft_line", "bearing")  # antiresonance.io.json_schema.LAYOUTS (kept light for --help)


def register(subparsers) -> None:
    parser = subparsers.add_parser("schema", help="the JSON Schema of a model or bearing file, or (--markdown) the "
                                                  "reference of every file kind")
    parser.add_argument("kind", nargs="?", choices=KINDS, metavar="KIND",
                        help=f"file kind: {', '.join(KINDS)} (with --markdown: only this kind; default all)")
    parser.add_argument("--markdown", action="store_true",
                        help="the Markdown reference (a table per section: key, unit, default, allowed, meaning) "
                             "instead of the JSON Schema")
    parser.add_argument("--out", metavar="FILE", help="write to FILE instead of stdout")
    parser.set_defaults(handler=run)


def run(args) -> int:
    import json

    from ..errors import InputError
    from ..io.json_schema import json_schema, markdown
    from ..io.results import check_output, write_text

    if args.markdown:
        text = markdown((args.kind,) if args.kind else KINDS)
    elif args.kind is None:
        raise InputError("KIND", None, f"give a file kind: {', '.join(KINDS)} (or --markdown)")
    else:
        text = json.dumps(json_schema(args.kind), indent=2, ensure_ascii=False) + "\n"
    if args.out:
        check_output(args.out, "--out")
        write_text(text, args.out)
    else:
        print(text, end="")
    return 0
