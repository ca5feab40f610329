"""The operating-point options shared by ``floquet``, ``map`` and ``design``, defined once.

``--speed`` (rad/s, a unit, or ``criticalK``), ``--modes`` (reduced basis size), ``--mode`` (target mode) and
``--basis`` (modal or Ritz), with the functions that turn them into SI values and a
:class:`~antiresonance.analysis.design.maps.DesignProblem`.
"""

from __future__ import annotations

from .common import number

FULL_STATE_LIMIT = 64  # states beyond which the monodromy of the full state costs minutes (a shaft line)
DEFAULT_MODES = 8


def add_point_options(parser, speed_default: str | None = None, speed_help: str = "") -> None:
    """``--speed`` (required unless ``speed_default``), ``--modes``, ``--mode`` and ``--basis``."""
    parser.add_argument("--speed", required=speed_default is None, default=speed_default, metavar="SPEED",
                        help=(speed_help or "rotor speed") + ": rad/s, '7200 rpm', or 'critical1' (the 1st critical "
                             "speed), 'critical2' …" + (f" (default {speed_default})" if speed_default else ""))
    parser.add_argument("--modes", type=number(1, None, integer=True), metavar="N",
                        help="Floquet on the lowest N oscillatory modes (with a truncation check); default: the "
                             f"full state up to {FULL_STATE_LIMIT} states, else {DEFAULT_MODES} modes")
    parser.add_argument("--mode", metavar="K|critical",
                        help="damp mode K (numbered at ε = 0 by frequency) instead of the least-damped one; "
                             "'critical': the mode whose frequency is nearest --speed")
    parser.add_argument("--basis", default="ritz", metavar="ritz|modal",
                        help="reduced basis with --modes (or the large-model default): ritz = the lowest N undamped "
                             "modes plus static shapes at the bearings (default), modal = the lowest N complex modes")


def floquet_control(args):
    """The :class:`FloquetControl` of ``--basis``."""
    from ..analysis.periodic.floquet import FloquetControl
    from ..errors import InputError

    try:
        return FloquetControl(basis=args.basis)
    except InputError as error:
        raise InputError("--basis", error.value, error.allowed) from None


def modal_basis(requested: int | None, system) -> int | None:
    """``--modes``, or for models above :data:`FULL_STATE_LIMIT` states the reduced default (said on stderr)."""
    if requested is not None:
        from ..errors import InputError

        if not 1 <= requested <= system.n_dof:
            raise InputError("--modes", requested, f"must be an integer in [1, {system.n_dof}] (the model's "
                                                   f"{system.n_dof} degrees of freedom)")
        return requested
    if 2 * system.n_dof <= FULL_STATE_LIMIT:
        return requested
    from .common import stderr

    stderr(f"{2 * system.n_dof} states: Floquet on the lowest {DEFAULT_MODES} modes (truncation check reported; "
           "--modes N, --basis to change)")
    return DEFAULT_MODES


def resolve_speed(text: str, model, announce=None) -> float:
    """``--speed`` in rad/s: a speed with optional unit, or ``criticalK`` = the K-th critical speed of the model
    by its own method (:func:`~antiresonance.analysis.methods.find_critical_speeds`; the list is printed on
    stderr)."""
    from ..analysis.methods import find_critical_speeds, methods_of
    from ..errors import InputError
    from ..units import speed
    from .common import stderr

    if text.strip().lower().startswith("critical"):
        number = text.strip().lower()[len("critical"):] or "1"
        if not number.isdigit() or int(number) < 1:
            raise InputError("--speed", text, "expected criticalK with K = 1, 2, …")
        k = int(number)
        labelled = find_critical_speeds(model, k)
        listing = ", ".join(f"{j}: {value:.1f} rad/s ({label})" for j, (label, value) in enumerate(labelled, start=1))
        if k > len(labelled):
            raise InputError("--speed", text, f"the model has {len(labelled)} critical speeds"
                                              + (f" ({listing})" if labelled else ""))
        (announce or stderr)(f"critical speeds ({methods_of(model).critical_speeds_from}): {listing}")
        return float(labelled[k - 1][1])
    value = speed(text, "--speed")
    if not value >= 0:
        raise InputError("--speed", text, "must be ≥ 0 rad/s")
    return value


def resolve_mode(text: str | None, system, omega: float) -> int | None:
    """``--mode``: None, a mode number, or ``critical`` = the mode whose damped frequency at ``omega`` is
    nearest ``omega`` (the mode that is critical there)."""
    import numpy as np

    from ..analysis.linear.modes import modes
    from ..errors import InputError

    if text is None:
        return None
    frequencies = modes(system).natural_frequencies()
    if text.strip().lower() == "critical":
        return int(np.argmin(np.abs(frequencies - omega))) + 1
    if not text.strip().isdigit() or not 1 <= int(text) <= frequencies.size:
        raise InputError("--mode", text, f"expected 'critical' or a mode number 1 to {frequencies.size}")
    return int(text)


def design_problem(args, spec, floquet: bool = True, operating_max: float | None = None, announce=None):
    """The :class:`~antiresonance.analysis.design.maps.DesignProblem` of the options and the model file: the model at
    ``--speed``; with ``floquet`` its reduced basis (``--modes``) and target mode (``--mode``) too."""
    from ..analysis.design.maps import DesignProblem

    omega = resolve_speed(args.speed, spec.model, announce)
    n_modes = mode = None
    if floquet:
        system = spec.model.system(omega)
        n_modes, mode = modal_basis(args.modes, system), resolve_mode(args.mode, system, omega)
    return DesignProblem(spec.model, spec.excitation, omega, spec.runup, spec.control, floquet_control(args),
                         n_modes, mode, getattr(args, "output", None), operating_max)
