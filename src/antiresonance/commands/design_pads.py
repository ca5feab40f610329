"""``antiresonance design MODEL --actuation pads``: the pad motion itself (d0, Ω_ex, the pads' relative phase:
a symmetric pattern or each pad free), searched on the linear pad-motion model and verified on the nonlinear film
(:mod:`antiresonance.analysis.design.pad_motion`), for a shaft line or a Jeffcott rotor on film bearings."""

from __future__ import annotations


def add_pad_arguments(parser) -> None:
    from .common import number

    parser.add_argument("--actuation", choices=("eps", "pads"), default="eps",
                        help="what is designed: eps = the modulation depth ε and Ω_ex of the (1 + ε sin) law (default); "
                             "pads = the pad motion d0, Ω_ex and the pads' phases, on the bearings' Reynolds films "
                             "(a shaft line with a film on every [[bearing]], or a jeffcott model with "
                             "bearing.film), verified by nonlinear-film run-ups")
    parser.add_argument("--pad-amplitude-max", type=number(0.0, 0.5, low_open=True, high_open=True), default=0.1,
                        metavar="F", help="largest pad amplitude d0 as a fraction of each bearing's clearance "
                                          "(default 0.1; --actuation pads)")
    parser.add_argument("--pad-grid", default="8x3", metavar="NxM",
                        help="Ω_ex × d0 points of the pad-motion search (default 8x3; --actuation pads)")
    parser.add_argument("--pad-patterns", default="together,opposed", metavar="P,…",
                        help="phase patterns searched: together (every pad in phase), opposed (alternate pads half a "
                             "period apart), free (every pad's phase free, the first pad at 0°: a compass search "
                             "from the best grid point, Ω_ex and d0 refined with it, --pad-free-budget run-ups; "
                             "free alone searches the grid with together and opposed) (default together,opposed; "
                             "--actuation pads)")
    parser.add_argument("--pad-free-budget", type=number(1, None, integer=True), default=30, metavar="N",
                        help="linear run-ups of the free-phase search (default 30; --pad-patterns with free)")
    parser.add_argument("--pad-candidates", type=number(1, None, integer=True), default=3, metavar="N",
                        help="best search points verified on the nonlinear film (default 3; --actuation pads)")


def run(args, spec, low: float, high: float) -> int:
    from ..analysis.design.pad_motion import VERIFY, PadDesignProblem, design_pad_motion
    from ..errors import InputError
    from ..io.film_models import film_setup
    from ..models.jeffcott import JeffcottRotor
    from ..models.shaft_line import ShaftLine
    from .common import emit, progress_bar, stderr
    from .options import resolve_speed

    if not isinstance(spec.model, (ShaftLine, JeffcottRotor)):
        raise InputError("--actuation", "pads", "designs the pad motion of a shaft line whose bearings have films, "
                                                "or of a jeffcott model with bearing.film")
    if isinstance(spec.model, JeffcottRotor) and spec.model.film is None:
        raise InputError("bearing.film", None, "design --actuation pads needs the bearing's geometry: "
                                               "bearing.film = 'a bearing file'")
    try:
        n_omega, n_amplitude = (int(v) for v in args.pad_grid.lower().split("x"))
    except ValueError:
        raise InputError("--pad-grid", args.pad_grid, "expected NxM, e.g. 8x3") from None
    patterns = tuple(p.strip() for p in args.pad_patterns.split(",") if p.strip())
    speed = resolve_speed(args.speed, spec.model, stderr)
    output = args.output or ("disc_r" if isinstance(spec.model, JeffcottRotor) else "midspan_r")
    if output not in spec.model.dof_names:
        raise InputError("--output", output, f"must be one of {', '.join(spec.model.dof_names)}")
    problem = PadDesignProblem(speed, low, high, output, args.pad_amplitude_max, n_omega, n_amplitude, patterns,
                               int(args.pad_candidates), int(args.pad_free_budget))
    setup = film_setup(spec.model, VERIFY[0] * speed, VERIFY[1] * speed)
    with progress_bar("pad-motion search and nonlinear verification", not args.no_progress) as progress:
        result = design_pad_motion(spec.model, setup, problem, spec.runup.acceleration, spec.control, progress)
    summary = {"actuation": "pads", "speed_rad_s": speed, "output": output, **result}
    pad, check = result["pad_motion"], result["verified"]
    lines = [f"pad motion: d0 = {pad['amplitude_over_clearance']:.3f} c ({pad['amplitude_m'] * 1e6:.2f} µm), Ω_ex = "
             f"{pad['omega_ex_rad_s']:.1f} rad/s, {pad['pattern']} (phases "
             f"{[[round(p, 1) for p in bearing] for bearing in pad['phases_deg']]} deg)",
             f"  linear pad-motion model: {output} peak {pad['linear_critical_peak_m'] * 1e6:.2f} µm vs "
             f"{pad['linear_critical_peak_unmodulated_m'] * 1e6:.2f} µm unmodulated",
             f"  nonlinear film: {check['critical_peak_m'] * 1e6:.2f} µm vs {check['critical_peak_unmodulated_m'] * 1e6:.2f}"
             f" µm unmodulated; thinnest film {check['min_film_thickness_m'] * 1e6:.1f} µm; {check['message']}",
             "  RECOMMENDED: the nonlinear film confirms the reduction" if result["recommended"] else
             "  NOT RECOMMENDED: on the nonlinear film no searched pad motion lowers the peak (of the "
             f"{result['search']['verified_candidates']} best verified)"]
    if "free" in result["search"]:
        free = result["search"]["free"]
        lines.insert(1, f"  free phases: linear peak {free['critical_peak_m'] * 1e6:.2f} µm from "
                        f"{free['start']['critical_peak_m'] * 1e6:.2f} µm ({free['start']['pattern']}) in "
                        f"{free['evaluations']} of {free['budget']} run-ups"
                        + ("; it ended at its smallest d0 (--pad-amplitude-max/10): the linear model wants the pads "
                           "to move less" if free["at_smallest_amplitude"] else ""))
    if not check["unmodulated_stable"]:
        lines.append(f"  the unmodulated nonlinear run: {check['unmodulated_message']}")
    if result["on_range_edge"]:
        lines.append("  the point is ON THE EDGE of the searched Ω_ex or d0 range: widen --omega-ex-range or "
                     "--pad-amplitude-max")
    emit(args, summary, candidates_dataset(result) if args.out else None, spec, "\n".join(lines),
         spec.model.parameters())
    return 0 if result["recommended"] else 1


def candidates_dataset(result: dict):
    """The searched points as an xarray Dataset over ``candidate``."""
    import xarray as xr

    rows = result["candidates"]
    return xr.Dataset(
        {"critical_peak": ("candidate", [r["critical_peak_m"] for r in rows],
                           {"units": "m", "long_name": "linear pad-motion model's critical peak"}),
         "omega_ex": ("candidate", [r["omega_ex_rad_s"] for r in rows], {"units": "rad/s"}),
         "amplitude_over_clearance": ("candidate", [r["amplitude_over_clearance"] for r in rows], {"units": "1"}),
         "pattern": ("candidate", [r["pattern"] for r in rows])},
        attrs={"analysis": "design_pads", "recommended": int(result["recommended"]),
               "verified_critical_peak_m": result["verified"]["critical_peak_m"],
               "verified_critical_peak_unmodulated_m": result["verified"]["critical_peak_unmodulated_m"]})
