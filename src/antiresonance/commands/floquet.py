"""``antiresonance floquet MODEL --speed S``: Floquet exponents, mode assignment, effective damping, stability."""

from __future__ import annotations

from .common import add_model_arguments, emit, load
from .options import add_point_options


def register(subparsers) -> None:
    parser = subparsers.add_parser("floquet", help="Floquet exponents of the modulated system at a fixed speed")
    add_model_arguments(parser)
    add_point_options(parser)
    parser.add_argument("--check-convergence", action="store_true",
                        help="rerun at twice the steps per period and report the change of the exponents")
    parser.add_argument("--figure", metavar="FILE.png", help="write the multipliers and exponents")
    parser.set_defaults(handler=run)


TRUNCATION_WARNING = 0.05  # relative change of the decay rate with twice the modes above which we warn


def truncation_line(truncation: dict) -> str:
    """The truncation check in words, with a warning when the reduced basis is not converged."""
    line = (f"truncation check: {truncation['states']} states vs {truncation['check_states']}: decay rate changes by "
            f"{truncation['relative_change']:.2e} (relative)")
    if truncation["relative_change"] > TRUNCATION_WARNING:
        line += (f" — NOT CONVERGED at {truncation['modes_kept']} modes: rerun with --modes "
                 f"{truncation['check_modes']} or more")
    return line


def exponent_table(result) -> str:
    lines = [f"{'mode':>5}{'Re ρ 1/s':>14}{'Im ρ rad/s':>14}{'ζ_eff':>10}{'|μ|':>12}"]
    for row in result.to_dict()["exponents"]:
        note = "" if row["resolved"] else "  (decays >1e10 per period: Re ρ is an upper bound)"
        lines.append(f"{row['mode'] or '-':>5}{row['real']:>14.4f}{row['imag']:>14.3f}{row['damping_ratio']:>10.5f}"
                     f"{row['multiplier_abs'] if row['multiplier_abs'] is not None else float('nan'):>12.4e}{note}")
    return "\n".join(lines)


def run(args) -> int:
    from ..analysis.periodic.floquet import floquet, floquet_convergence
    from ..errors import InputError
    from .guards import floquet_steps
    from .options import design_problem

    spec = load(args)
    if not spec.excitation.omega_ex > 0:
        raise InputError("excitation.omega_ex", spec.excitation.omega_ex,
                         "a Floquet analysis needs an excitation frequency Ω_ex > 0 rad/s (its period)")
    problem = design_problem(args, spec)
    omega, system, n_modes, mode = problem.speed, problem.system, problem.n_modes, problem.mode
    floquet_steps(args, system, spec.excitation, problem.floquet_control)
    result = floquet(system, spec.excitation, problem.floquet_control, n_modes=n_modes, speed=omega, mode=mode)
    summary = result.to_dict()
    m = spec.excitation
    lines = [f"speed {omega:.2f} rad/s, Ω_ex = {m.omega_ex:.2f} rad/s, ε_K = {m.eps}, ε_C = {m.eps_damping},"
             f" {result.n_steps} RK4 steps per period", exponent_table(result),
             f"least-damped mode {summary['least_damped_mode']}: decay rate {result.decay_rate:.4f} 1/s, "
             f"ζ_eq = {result.effective_damping:.5f}"]
    if mode is not None:
        summary["target_mode"] = {"mode": mode, "decay_rate_per_s": result.decay_rate_of(mode),
                                  "effective_damping": result.effective_damping_of(mode)}
        lines.append(f"mode {mode}: decay rate {result.decay_rate_of(mode):.4f} 1/s, "
                     f"ζ_eq = {result.effective_damping_of(mode):.5f}")
    lines.append(f"stable: {result.stable}")
    if result.truncation:
        lines.append(truncation_line(result.truncation))
    if args.check_convergence:
        summary["convergence"] = floquet_convergence(system, spec.excitation, problem.floquet_control,
                                                     n_modes=n_modes)
        lines.append(f"convergence: {summary['convergence']['steps_per_period_fine']} steps per period change an "
                     f"exponent by ≤ {summary['convergence']['max_relative_change']:.2e} (relative)")
    if args.figure:
        import matplotlib.pyplot as plt

        from ..io.results import write_figure
        from ..plots.floquet import floquet_figure

        figure = floquet_figure(result, f"Floquet analysis at {omega:.1f} rad/s, Ω_ex = {m.omega_ex:.1f} rad/s, "
                                        f"ε = {m.eps}: {spec.source['model'].get('name', '')} ({args.model})")
        write_figure(figure, args.figure)
        plt.close(figure)
    emit(args, summary, result.to_xarray(), spec, "\n".join(lines), result.parameters)
    return 0 if result.stable else 1
