"""``antiresonance design MODEL --speed S --omega-ex-range A:B --eps-max E``: the best anti-resonance point
inside the actuator's limits, verified by a run-up and by its Floquet exponents."""

from __future__ import annotations

from .common import add_model_arguments, number
from .design_pads import add_pad_arguments
from .options import add_point_options


def check_lines(design: dict) -> list[str]:
    """Words for the whole-range checks of :func:`~antiresonance.analysis.design.constraints.verify_design`."""
    unstable = ", ".join(f"{s:.0f}" for s in design["unstable_speeds_rad_s"])
    lines = [f"  Floquet-stable at all {len(design['stability_checks'])} checked speeds: "
             f"{design['stable_all_speeds']}" + ("" if design["stable_all_speeds"] else f" (unstable at {unstable})"),
             f"  harmonic balance (H = {design['harmonics']}): operating-range maximum "
             f"{design['operating_max_m'] * 1e6:.2f} µm vs {design['operating_max_unmodulated_m'] * 1e6:.2f} µm "
             f"unmodulated; critical peak {design['critical_peak_m'] * 1e6:.2f} µm vs "
             f"{design['critical_peak_unmodulated_m'] * 1e6:.2f} µm"]
    lines += [f"  sideband at {row['speed_rad_s']:.0f} rad/s on mode {row['mode']}: {row['amplitude_m'] * 1e6:.2f} µm"
              for row in design["sidebands"]]
    for row in design.get("candidates", []):
        if not row["accepted"]:
            lines.append(f"  refused Ω_ex = {row['omega_ex_rad_s']:.1f} rad/s, ε = {row['eps']:.3f} (decay rate "
                         f"{row['decay_rate_per_s']:.4g} 1/s): " + "; ".join(row["reasons"]))
    if design.get("constraints_met") is False:
        lines.append(f"  NO candidate of the {len(design['candidates'])} tried passes the whole-range checks: the "
                     "point shown is the map's best, not a recommendation (--candidates, --allow-operating-increase)")
    if design["on_range_edge"]:
        lines.append("  the optimum is ON THE EDGE of the searched Ω_ex range: widen --omega-ex-range")
    if design.get("flat_objective"):
        lines.append("  the objective is FLAT near the optimum (< 1 % over the neighbouring grid points)")
    return lines


def register(subparsers) -> None:
    parser = subparsers.add_parser("design", help="best (Ω_ex, ε) inside constraints, verified by a run-up")
    add_model_arguments(parser, out_help="write the design's Floquet map to FILE.nc")
    add_point_options(parser)
    parser.add_argument("--omega-ex-range", required=True, metavar="A:B",
                        help="allowed Ω_ex, rad/s (units allowed: '1000:3500')")
    parser.add_argument("--eps-max", type=number(0.0, 1.0, low_open=True), metavar="E",
                        help="largest allowed ε_K, in (0, 1) (required with --actuation eps)")
    parser.add_argument("--operating-max", metavar="SPEED",
                        help="top of the operating range for the run-up check (default: the run-up end)")
    parser.add_argument("--grid", default="60x8", metavar="NxM", help="Ω_ex × ε grid of the search (default 60x8)")
    parser.add_argument("--output", metavar="DOF", help="run-up output (default: the orbit <station>_r of the "
                                                        "station whose steady response peaks highest near --speed)")
    parser.add_argument("--stability-speeds", type=int, default=8, metavar="N",
                        help="uniform speeds of the Floquet stability check over the run-up range, besides the "
                             "combination-resonance speeds (default 8)")
    parser.add_argument("--objective", choices=("decay", "operating-max"), default="decay",
                        help="decay: the largest decay rate that passes the whole-range checks (default); "
                             "operating-max: the smallest harmonic-balance operating-range maximum among the "
                             "--candidates best points that pass")
    parser.add_argument("--candidates", type=int, default=5, metavar="N",
                        help="best map points tried against the whole-range checks (default 5)")
    parser.add_argument("--allow-operating-increase", action="store_true",
                        help="accept a point whose operating-range maximum exceeds the unmodulated one")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_pad_arguments(parser)
    parser.add_argument("--figure", metavar="FILE.png", help="write the damping curve and stability chart")
    parser.add_argument("--stability-map", metavar="FILE.png",
                        help="also write the Floquet stability over (speed, Ω_ex) at the chosen ε, with the "
                             "recommended point (--stability-map-grid points)")
    parser.add_argument("--stability-map-grid", default="24x12", metavar="NxM",
                        help="Ω_ex × speed points of --stability-map (default 24x12; the Ω_ex range is "
                             "--omega-ex-range, the speeds the run-up range)")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from dataclasses import replace

    import numpy as np

    from ..analysis.design.constraints import CRITICAL_WINDOW, flat_objective, runup_agreement, target_mode
    from ..analysis.design.maps import at_depth
    from ..analysis.design.recommendation import Constraints, WholeRange, anti_resonance, recommend
    from ..analysis.design.rules import rule_frequencies
    from ..analysis.periodic.hill import choose_basis_size
    from ..errors import InputError
    from ..units import speed
    from .common import emit, load, output_dof, progress_bar, stderr
    from .floquet import truncation_line
    from .guards import floquet_steps, grid_points, runup_steps
    from .map import operating_max as operating_max_option
    from .options import design_problem

    spec = load(args)
    parts = args.omega_ex_range.split(":")
    if len(parts) != 2:
        raise InputError("--omega-ex-range", args.omega_ex_range, "expected A:B (rad/s)")
    low, high = (speed(p, "--omega-ex-range") for p in parts)
    if not 0 < low < high:
        raise InputError("--omega-ex-range", args.omega_ex_range, "need 0 < A < B (rad/s)")
    if args.actuation == "pads":
        from . import design_pads

        return design_pads.run(args, spec, low, high)
    if args.eps_max is None:
        raise InputError("--eps-max", None, "required with --actuation eps: the largest allowed ε_K, in (0, 1)")
    try:
        n_omega, n_eps = (int(v) for v in args.grid.lower().split("x"))
    except ValueError:
        raise InputError("--grid", args.grid, "expected NxM, e.g. 60x8") from None
    if args.stability_speeds < 2:
        raise InputError("--stability-speeds", args.stability_speeds, "need N ≥ 2")
    if args.candidates < 1:
        raise InputError("--candidates", args.candidates, "need N ≥ 1")
    if n_omega < 3 or n_eps < 1:
        raise InputError("--grid", args.grid, "need N ≥ 3 and M ≥ 1")
    map_grid = None
    if args.stability_map:
        try:
            map_grid = tuple(int(v) for v in args.stability_map_grid.lower().split("x"))
        except ValueError:
            raise InputError("--stability-map-grid", args.stability_map_grid, "expected NxM, e.g. 24x12") from None
        if len(map_grid) != 2 or min(map_grid) < 2:
            raise InputError("--stability-map-grid", args.stability_map_grid, "need N ≥ 2 and M ≥ 2")
        grid_points(args, map_grid[0] * map_grid[1], "--stability-map-grid", args.stability_map_grid)
    grid_points(args, n_omega * n_eps, "--grid", args.grid)
    constraints = Constraints(low, high, args.eps_max)
    operating_max = operating_max_option(args.operating_max)
    notes = []  # said on stderr once every option has been checked (an error stays one line)
    problem = design_problem(args, spec, operating_max=operating_max, announce=notes.append)
    omega, system = problem.speed, problem.system
    output_dof(args.output, system)
    deepest = at_depth(spec.excitation, args.eps_max, high)
    runup_steps(args, spec.runup, spec.control, deepest)
    floquet_steps(args, system, deepest.at_frequency(low), problem.floquet_control)
    for note in notes:
        stderr(note)
    if problem.mode is None:  # the critical being designed for, never an undamped local mode
        problem = replace(problem, mode=target_mode(system, omega))
        stderr(f"target: mode {problem.mode}, the mode carrying the unbalance response at {omega:.1f} rad/s "
               "(--mode to change)")
    basis = None
    if args.modes is None and problem.n_modes is not None:  # doubling until the target's decay rate changes < 1 %
        probe = at_depth(spec.excitation, args.eps_max, 0.5 * (low + high))
        with progress_bar("design: basis size (doubling the modes)", not args.no_progress):
            basis = choose_basis_size(system, probe, problem.mode, args.basis, start=problem.n_modes)
        problem = replace(problem, n_modes=basis["modes"])
        stderr(f"basis: {problem.n_modes} {args.basis} modes (doubling: " + ", ".join(
            f"{row['modes']}: {row['decay_rate_per_s']:.4g} 1/s" for row in basis["history"]) + ")")
    n_modes, mode = problem.n_modes, problem.mode
    with progress_bar("design: output (steady response near the speed)", not (args.no_progress or args.output)):
        output = args.output or largest_peak_dof(spec.model, omega, spec.runup)
    if args.output is None:
        stderr(f"output: {output}, the largest steady response peak within ±{CRITICAL_WINDOW:.0%} of the design "
               "speed (--output to change)")
    # 401 speeds over the run-up and 201 across the critical's window: a lightly damped critical is a few
    # rad/s wide, narrower than the coarse grid's step (on the Jeffcott rotor 6 rad/s missed 14 % of its peak)
    low_window, high_window = omega * (1 - CRITICAL_WINDOW), omega * (1 + CRITICAL_WINDOW)
    balance_speeds = np.union1d(np.linspace(spec.runup.speed_start, spec.runup.speed_end, 401),
                                np.linspace(max(low_window, spec.runup.speed_start),
                                            min(high_window, spec.runup.speed_end), 201))
    whole_range = WholeRange(balance_speeds, output,
                             args.stability_speeds, args.allow_operating_increase, args.objective, args.candidates,
                             {"kind": args.basis if n_modes is not None else "full", "modes": n_modes,
                              "converged": basis["converged"] if basis else n_modes is None}, args.basis)
    with progress_bar("design", not args.no_progress) as bar:  # each stage of recommend() on a line of its own
        design = recommend(problem, constraints, n_omega, n_eps, progress=bar, whole_range=whole_range,
                           stage=bar.stage if bar else None)
    design_map = design.pop("map")
    column = int(np.argmin(np.abs(design_map.eps - design["eps"])))
    design["flat_objective"] = flat_objective(design_map.values["decay_rate"][:, column],
                                              int(np.argmin(np.abs(design_map.omega_ex - design["omega_ex_rad_s"]))))
    design["runup_confirms_harmonic_balance"] = runup_agreement(design, spec.runup.acceleration)
    with progress_bar("design: anti-resonance scan at the chosen ε", not args.no_progress):
        scan = anti_resonance(replace(problem, excitation=at_depth(spec.excitation, design["eps"])),
                              design_map.omega_ex)
    design["anti_resonance"] = {k: v for k, v in scan.items() if k != "scan"}
    design["speed_rad_s"] = omega
    target = "least-damped" if mode is None else f"mode {mode}"
    if args.figure:
        _figure(args.figure, design_map, scan, design, rule_frequencies(system, n_modes=n_modes),
                spec.model.reference_speed, target)
    if map_grid is not None:
        _stability_figure(args, spec, design, map_grid, (low, high), operating_max, problem, not args.no_progress)
    f, r, ref = design["floquet"], design["runup"], design["runup_reference"]
    rule = scan["rule"]
    lines = [
        f"design at speed {omega:.2f} rad/s within Ω_ex {low:.1f}–{high:.1f} rad/s, ε ≤ {args.eps_max}:",
        f"  Ω_ex = {design['omega_ex_rad_s']:.2f} rad/s, ε_K = {design['eps']:.3f}, ε_C = {design['eps_c']:.3f}",
        f"  Floquet: {target} decay rate {f['decay_rate_per_s']:.4f} 1/s (ε = 0: {f['decay_rate_eps0_per_s']:.4f}),"
        f" ζ_eq = {f['effective_damping']:.5f}, stable: {f['stable']}",
        f"  run-up: 1st-critical peak {r['peak_first_critical'] * 1e6:.2f} µm vs {ref['peak_first_critical'] * 1e6:.2f}"
        f" µm unmodulated ({abs(design['peak_reduction']) * 100:.1f} %"
        f" {'lower' if design['peak_reduction'] >= 0 else 'HIGHER'}); operating-range maximum"
        f" {r['max_operating'] * 1e6:.2f} µm vs {ref['max_operating'] * 1e6:.2f} µm"
        + ("" if design["operating_range_ok"] else "  (HIGHER than unmodulated: check the Ω = Ω_ex resonance)"),
        *([f"  {truncation_line(f['truncation'])}"] if f["truncation"] else []),
        "  nearest unstable Ω_ex of the map: " + (f"{design['instability_margin_rad_s']:.1f} rad/s away"
                                                 if design["instability_margin_rad_s"] is not None else "none"),
        f"  rule {rule['rule']} = {rule['omega_ex_rad_s']:.2f} rad/s; averaging estimate"
        f" {scan['averaging']['omega_ex_rad_s']:.2f} rad/s" if rule else "  no difference-type rule frequency",
        *check_lines(design),
    ]
    emit(args, design, design_map.to_xarray, spec, "\n".join(lines), system.parameters)
    if args.json:  # the verdict in words too: JSON on stdout, the human summary on stderr
        stderr("\n".join(lines))
    return 0 if f["stable"] and r["stable"] and design["constraints_met"] else 1


def largest_peak_dof(model, speed: float, runup) -> str:
    """``<station>_r`` of the output station whose steady unbalance orbit (major semi-axis) peaks highest within
    ±``CRITICAL_WINDOW`` of ``speed``: the critical being designed for, where it is largest (the design checks
    score an orbit radius)."""
    import numpy as np

    from ..analysis.design.constraints import CRITICAL_WINDOW
    from ..analysis.methods import steady_response

    low = max(speed * (1 - CRITICAL_WINDOW), runup.speed_start, 1e-6)
    high = max(low * (1 + 1e-9), speed * (1 + CRITICAL_WINDOW))
    curves = steady_response(model, np.linspace(low, high, 201)).curves()
    return max((dof for dof in curves if dof.endswith("_r")), key=lambda dof: float(np.max(curves[dof])))


def _figure(path, design_map, scan, design, rules, omega0, target) -> None:
    import matplotlib.pyplot as plt

    from ..io.results import write_figure
    from ..plots.maps import damping_vs_omega_ex, stability_chart

    figure, axes = plt.subplots(1, 2, figsize=(13, 4.5))
    marks = {"design": design["omega_ex_rad_s"]}
    if scan["rule"]:
        marks[scan["rule"]["rule"]] = scan["rule"]["omega_ex_rad_s"]
    damping_vs_omega_ex(scan["scan"]["omega_ex_rad_s"], {
        f"Floquet, ε = {design['eps']:.3g}": scan["scan"]["decay_rate_per_s"],
        "first-order averaging": scan["scan"]["averaging_decay_rate_per_s"]}, ax=axes[0], omega0=omega0,
        marks=marks, ylabel=f"{target} decay rate σ (1/s)", title="anti-resonance scan")
    stability_chart(design_map, ax=axes[1], omega0=omega0, rules=rules)
    figure.tight_layout()
    write_figure(figure, path)
    plt.close(figure)


def _stability_figure(args, spec, design, grid, omega_ex_range, operating_max, problem, show) -> None:
    """--stability-map: the Floquet stability over (speed, Ω_ex) at the chosen ε, its NetCDF beside the figure."""
    from pathlib import Path

    import matplotlib.pyplot as plt
    import numpy as np

    from ..analysis.design.maps import at_depth
    from ..analysis.periodic.range_stability import stability_map
    from ..io.results import write_figure, write_netcdf
    from ..plots.maps import stability_over_speed
    from .common import progress_bar

    omega_ex = np.linspace(*omega_ex_range, grid[0])
    speeds = np.linspace(max(spec.runup.speed_start, 1e-3 * spec.runup.speed_end), spec.runup.speed_end, grid[1])
    with progress_bar(f"stability map ({grid[0]} × {grid[1]} Floquet points)", show) as bar:
        chart = stability_map(spec.model, at_depth(spec.excitation, design["eps"]), omega_ex, speeds,
                              problem.n_modes, args.basis, problem.floquet_control)
        if bar is not None:
            bar(1.0)
    figure, ax = plt.subplots(figsize=(7.5, 5.2))
    stability_over_speed(chart, ax=ax, omega0=spec.model.reference_speed,
                         point=(design["omega_ex_rad_s"], problem.speed), operating_max=operating_max)
    figure.tight_layout()
    write_figure(figure, args.stability_map)
    plt.close(figure)
    write_netcdf(chart.to_xarray(), Path(args.stability_map).with_suffix(".nc"))
