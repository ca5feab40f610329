"""``antiresonance floquet MODEL --speed S``: Floquet exponents, mode assignment, effective damping, stability.

The basis (``--modes``, ``--basis``, :mod:`antiresonance.commands.options`):

* up to :data:`~antiresonance.commands.options.FULL_STATE_LIMIT` states, the full-state monodromy;
* above it, a reduced basis of ``--modes N``, or without ``--modes`` one sized by doubling from
  :data:`~antiresonance.commands.options.DEFAULT_MODES` (:func:`automatic_size`; JSON ``basis_size``);
* ``--basis full``: no truncation (not with ``--modes``).  Up to the limit that is the full-state monodromy
  (the default there).  Above it, the cost is said on stderr first (:func:`monodromy_cost`: states, RK4 steps per
  period, periods of the ε continuation; the kernel's time is proportional to states² × steps × periods).  While
  that work is below :data:`~antiresonance.commands.options.MONODROMY_WORK_LIMIT` (about a minute) the full-state
  monodromy runs, and Hill's exponent of the target ``--mode`` (or of the least-damped exponent's mode) is
  reported beside it as the truncation-free, time-step-free cross-check (:func:`hill_check`, JSON ``hill``).
  Above the limit the monodromy is not run (on the 488-state turbine it needs 8 × 40 204 RK4 steps, 52 s a
  period, 7 min measured), and the exponents are Hill's (:func:`hill_run`,
  :func:`~antiresonance.analysis.periodic.hill.hill_floquet`) for the target ``--mode`` and the lowest
  ``DEFAULT_MODES`` modes, the candidates for the least-damped one (JSON ``hill``, ``monodromy`` false): the
  exponent table, ``stable`` and the least-damped mode are over those modes only.
"""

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


def automatic_size(system, excitation, control, kind: str, mode: int | None) -> dict:
    """The reduced basis size of a large model without ``--modes``: ``kind`` doubled from ``DEFAULT_MODES`` (up to
    ``LARGEST_AUTOMATIC_MODES``) until the decay rate changes by < 1 % on the next doubling
    (:func:`~antiresonance.analysis.periodic.hill.choose_basis_size`, as ``design`` does), said on stderr.

    The decay rate followed is that of ``--mode``, or without it that of the least-damped oscillatory exponent,
    whichever mode it is: the number ``floquet`` reports (``decay_rate_per_s``), which is what the size must
    converge.  (A fixed mode number chosen at ε = 0 would not do: the least-damped mode of the full state at
    ε = 0 is a nearly undamped local mode on the turbine, outside every small basis.)

    Returns ``{"kind", "modes", "converged", "tolerance", "history": [{"modes", "decay_rate_per_s",
    "relative_change"}]}`` (JSON ``basis_size``)."""
    from ..analysis.periodic.hill import choose_basis_size
    from .common import stderr
    from .options import BASIS_SIZE_TOLERANCE, DEFAULT_MODES, LARGEST_AUTOMATIC_MODES

    chosen = choose_basis_size(system, excitation, mode, kind, start=DEFAULT_MODES, tolerance=BASIS_SIZE_TOLERANCE,
                               control=control, largest=LARGEST_AUTOMATIC_MODES)
    history = [{k: row[k] for k in ("modes", "decay_rate_per_s", "relative_change")} for row in chosen["history"]]
    stderr(f"basis: {chosen['modes']} {kind} modes (doubling: " + ", ".join(
        f"{row['modes']}: {row['decay_rate_per_s']:.4g} 1/s" for row in history) + ")"
        + ("" if chosen["converged"] else f" — NOT CONVERGED to {BASIS_SIZE_TOLERANCE:.0%} by "
                                          f"{chosen['modes']} modes: --modes N to go further"))
    return {"kind": kind, "modes": chosen["modes"], "converged": chosen["converged"],
            "tolerance": BASIS_SIZE_TOLERANCE, "history": history}


def monodromy_cost(system, excitation, control) -> tuple[int, int, float]:
    """(RK4 steps per period, periods integrated by the continuation in ε, work = states² × steps × periods) of
    the full-state monodromy: its kernel's time is proportional to that work (module docstring)."""
    import math

    from ..analysis.periodic.floquet import steps_per_period

    periods = max(1, math.ceil(max(excitation.eps, excitation.eps_damping) / control.max_eps_step - 1e-9))
    steps = steps_per_period(system, excitation, control)
    return steps, periods, float((2 * system.n_dof) ** 2 * steps * periods)


def hill_lines(found, control) -> list[str]:
    """A line for each Hill exponent that did not converge in H or whose eigenvector is off k = 0."""
    lines = []
    for h in found:
        if not h.converged or h.centre_weight < 0.5:
            lines.append(f"mode {h.mode}: " + (f"not converged in H ≤ {control.max_harmonics}; " if not h.converged
                                               else "") + f"k = 0 share of its eigenvector {h.centre_weight:.3f}"
                         + (" (< 0.5: spread over the harmonics, or the continuation followed another mode's "
                            "copy: compare with a reduced basis)"
                            if h.centre_weight < 0.5 else ""))
    return lines


def hill_run(args, spec, problem, steps: int) -> int:
    """``--basis full`` where the full-state monodromy costs more than ``MONODROMY_WORK_LIMIT``: Hill's
    full-state exponents of the target mode and of the lowest ``DEFAULT_MODES`` modes (module docstring)."""
    import numpy as np

    from ..analysis.periodic.floquet import mode_labels
    from ..analysis.periodic.hill import HillControl, hill_floquet
    from ..errors import InputError
    from .options import DEFAULT_MODES

    if args.check_convergence:
        raise InputError("--check-convergence", True, "has no time step to refine with --basis full on Hill's "
                                                      "method: the harmonic convergence of each exponent is in "
                                                      "the output ('hill')")
    system, m, mode = problem.system, spec.excitation, problem.mode
    total = int(np.max(mode_labels(np.linalg.eigvals(system.state_matrix())), initial=0))
    modes = sorted(set(range(1, min(DEFAULT_MODES, total) + 1)) | ({mode} if mode is not None else set()))
    control = HillControl()
    states = 2 * system.n_dof
    announce(f"Hill's method instead, no time step: modes {', '.join(map(str, modes))}, "
             f"{(2 * control.harmonics + 1) * states} unknowns at H = {control.harmonics}, H doubled until each "
             f"exponent changes by < {control.tolerance:.0e}")
    result, found = hill_floquet(system, m, modes, problem.speed, control)
    summary = result.to_dict()
    summary["hill"] = {"method": "hill", "monodromy": False, "states": states, "monodromy_steps_per_period": steps,
                       "modes": modes, "exponents": [h.to_dict() for h in found]}
    lines = [f"speed {problem.speed:.2f} rad/s, Ω_ex = {m.omega_ex:.2f} rad/s, ε_K = {m.eps}, "
             f"ε_C = {m.eps_damping}, full state ({states} states) by Hill's method, modes "
             f"{', '.join(map(str, modes))} only", exponent_table(result), *hill_lines(found, control),
             f"least-damped of these: mode {summary['least_damped_mode']}, decay rate {result.decay_rate:.4f} "
             f"1/s, ζ_eq = {result.effective_damping:.5f}"]
    return report(args, spec, problem, result, summary, lines, f"stable (modes {', '.join(map(str, modes))})")


def hill_check(system, excitation, result, mode: int | None, steps: int) -> tuple[dict, list[str]]:
    """The truncation-free cross-check of a large model's full-state monodromy: Hill's exponent of ``mode``
    (default: the least-damped exponent's mode) against the monodromy's decay rate of that mode, the difference
    relative to the exponent's modulus (a nearly undamped mode's decay rate is ~0: relative to it, any RK4 error
    is large)."""
    from ..analysis.periodic.hill import HillControl, hill_exponent

    control = HillControl()
    checked = mode if mode is not None else int(result.modes[result.least_damped])
    hill = hill_exponent(system, excitation, checked, control)
    rate = result.decay_rate_of(checked)
    difference = abs(rate - hill.decay_rate)
    relative = difference / max(abs(hill.exponent), 1e-300)
    entry = {"method": "hill", "monodromy": True, "states": 2 * system.n_dof, "monodromy_steps_per_period": steps,
             "modes": [checked], "exponents": [hill.to_dict()], "decay_rate_monodromy_per_s": rate,
             "difference_per_s": difference, "relative_difference": relative}
    return entry, [f"Hill's method (full state, no time step), mode {checked}: decay rate {hill.decay_rate:.4f} 1/s "
                   f"at H = {hill.harmonics}; the monodromy's differs by {difference:.2e} 1/s ({relative:.2e} of "
                   "|ρ|)", *hill_lines([hill], control)]


def announce(text: str) -> None:
    from .common import stderr

    stderr(text)


def run(args) -> int:
    from ..analysis.periodic.floquet import floquet, floquet_convergence
    from ..errors import InputError
    from .guards import floquet_steps
    from .options import FULL_STATE_LIMIT, MONODROMY_WORK_LIMIT, SECONDS_PER_WORK, design_problem

    spec = load(args)
    if not spec.excitation.omega_ex > 0:
        raise InputError("excitation.omega_ex", spec.excitation.omega_ex,
                         "a Floquet analysis needs an excitation frequency Ω_ex > 0 rad/s (its period)")
    problem = design_problem(args, spec, full_allowed=True)
    omega, system, n_modes, mode = problem.speed, problem.system, problem.n_modes, problem.mode
    m = spec.excitation
    large_full = args.basis == "full" and 2 * system.n_dof > FULL_STATE_LIMIT
    if large_full:  # the cost first, then the monodromy or, above the work limit, Hill's method
        steps, periods, work = monodromy_cost(system, m, problem.floquet_control)
        announce(f"{2 * system.n_dof} states, --basis full: the full-state monodromy integrates {2 * system.n_dof} "
                 f"columns over {periods} × {steps} RK4 steps (work {work:.2g} states² × steps, limit "
                 f"{MONODROMY_WORK_LIMIT:.2g}: about {work * SECONDS_PER_WORK:.0f} s)")
        if work > MONODROMY_WORK_LIMIT:
            return hill_run(args, spec, problem, steps)
    floquet_steps(args, system, m, problem.floquet_control)
    basis_size = None
    if args.modes is None and n_modes is not None:  # a large model: doubling until the decay rate changes < 1 %
        basis_size = automatic_size(system, spec.excitation, problem.floquet_control, args.basis, mode)
        n_modes = basis_size["modes"]
    result = floquet(system, spec.excitation, problem.floquet_control, n_modes=n_modes, speed=omega, mode=mode)
    summary = result.to_dict()
    if basis_size is not None:
        summary["basis_size"] = basis_size
    lines = [f"speed {omega:.2f} rad/s, Ω_ex = {m.omega_ex:.2f} rad/s, ε_K = {m.eps}, ε_C = {m.eps_damping},"
             f" {result.n_steps} RK4 steps per period", exponent_table(result),
             f"least-damped mode {summary['least_damped_mode']}: decay rate {result.decay_rate:.4f} 1/s, "
             f"ζ_eq = {result.effective_damping:.5f}"]
    if basis_size is not None:
        lines.append(f"basis size: {basis_size['modes']} {basis_size['kind']} modes, "
                     + ("converged" if basis_size["converged"] else "NOT CONVERGED")
                     + f" to {basis_size['tolerance']:.0%} (doubling: " + ", ".join(
                         f"{row['modes']}: {row['decay_rate_per_s']:.4g} 1/s" for row in basis_size["history"]) + ")")
    if large_full:
        summary["hill"], words = hill_check(system, m, result, mode, steps)
        lines.extend(words)
    if args.check_convergence:
        summary["convergence"] = floquet_convergence(system, spec.excitation, problem.floquet_control,
                                                     n_modes=n_modes)
    return report(args, spec, problem, result, summary, lines)


def report(args, spec, problem, result, summary: dict, lines: list, stable_words: str = "stable") -> int:
    """The target mode, stability, truncation and convergence lines, the figure, and the output; the exit code."""
    omega, mode, m = problem.speed, problem.mode, spec.excitation
    if mode is not None:
        summary["target_mode"] = {"mode": mode, "decay_rate_per_s": result.decay_rate_of(mode),
                                  "effective_damping": result.effective_damping_of(mode)}
        lines.append(f"mode {mode}: decay rate {result.decay_rate_of(mode):.4f} 1/s, "
                     f"ζ_eq = {result.effective_damping_of(mode):.5f}")
    lines.append(f"{stable_words}: {result.stable}")
    if result.truncation:
        lines.append(truncation_line(result.truncation))
    if "convergence" in summary:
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
    emit(args, summary, result.to_xarray, spec, "\n".join(lines), result.parameters)
    return 0 if result.stable else 1
