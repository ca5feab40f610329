"""The operating-point options shared by ``floquet``, ``map`` and ``design``, defined once.

``--speed`` (rad/s, a unit, or ``criticalK``), ``--modes`` (reduced basis size), ``--mode`` (target mode) and
``--basis`` (Ritz, modal, or ``full``: no truncation, ``floquet`` only), with the functions that turn them into SI
values and a :class:`~antiresonance.analysis.design.maps.DesignProblem`.
"""

from __future__ import annotations

from .common import number

FULL_STATE_LIMIT = 64  # states beyond which the monodromy of the full state costs minutes (a shaft line)
DEFAULT_MODES = 8
# the automatic size doubles from DEFAULT_MODES up to this many modes: on the turbine 32 Ritz modes (64 states)
# took 4 s and 64 modes 43 s, whose least-damped exponent is then a nearly undamped local mode (0.36 1/s)
LARGEST_AUTOMATIC_MODES = 32
BASIS_SIZE_TOLERANCE = 0.01  # relative change of the decay rate on a doubling that ends the automatic size
BASES = ("ritz", "modal", "full")  # the values of --basis
# floquet --basis full above FULL_STATE_LIMIT states: the full-state monodromy while its work, states² × RK4 steps
# per period × periods of the ε continuation, is below this (about a minute), Hill's method above it.  The kernel
# takes SECONDS_PER_WORK per unit, measured on the 2-core development machine: 2.2 s for an 88-state shaft line
# (88² × 3606 × 5), 414 s for the 488-state turbine (488² × 40204 × 8, 52 s a period).
MONODROMY_WORK_LIMIT = 1e10
SECONDS_PER_WORK = 5.4e-9


def add_point_options(parser, speed_default: str | None = None, speed_help: str = "") -> None:
    """``--speed`` (required unless ``speed_default``), ``--modes``, ``--mode`` and ``--basis``."""
    parser.add_argument("--speed", required=speed_default is None, default=speed_default, metavar="SPEED",
                        help=(speed_help or "rotor speed") + ": rad/s, '7200 rpm', or 'critical1' (the 1st critical "
                             "speed), 'critical2' …" + (f" (default {speed_default})" if speed_default else ""))
    parser.add_argument("--modes", type=number(1, None, integer=True), metavar="N",
                        help="Floquet on the lowest N oscillatory modes (with a truncation check); default: the "
                             f"full state up to {FULL_STATE_LIMIT} states, else {DEFAULT_MODES} modes (floquet and "
                             f"design: doubled from {DEFAULT_MODES} until the target's decay rate changes by "
                             f"< {BASIS_SIZE_TOLERANCE * 100:g} %%, floquet up to {LARGEST_AUTOMATIC_MODES} modes)")
    parser.add_argument("--mode", metavar="K|critical",
                        help="damp mode K (numbered at ε = 0 by frequency) instead of the least-damped one; "
                             "'critical': the mode whose frequency is nearest --speed")
    parser.add_argument("--basis", default="ritz", metavar="ritz|modal|full",
                        help="reduced basis with --modes (or the large-model default): ritz = the lowest N undamped "
                             "modes plus static shapes at the bearings (default), modal = the lowest N complex "
                             "modes; full = no truncation (floquet only, without --modes): the full-state monodromy, "
                             f"above {FULL_STATE_LIMIT} states with its cost said first and Hill's exponent of the "
                             "target as a cross-check, or where the monodromy would take over a minute Hill's "
                             f"exponents alone, of --mode and the lowest {DEFAULT_MODES} modes")


def floquet_control(args):
    """The :class:`FloquetControl` of ``--basis`` (``full``: the API default, whose reduced-basis kind the full
    state does not use)."""
    from ..analysis.periodic.floquet import FloquetControl
    from ..errors import InputError

    if args.basis not in BASES:
        raise InputError("--basis", args.basis, f"must be one of {', '.join(BASES)}")
    return FloquetControl() if args.basis == "full" else FloquetControl(basis=args.basis)


def full_basis(args, full_allowed: bool) -> None:
    """Refuse ``--basis full`` where it is not supported: with ``--modes`` (it keeps every mode), and in ``map``
    and ``design`` (``full_allowed`` False), whose grids of Floquet points would each cost the full-state
    monodromy (minutes on a shaft line; a model up to :data:`FULL_STATE_LIMIT` states is on the full state by
    default)."""
    from ..errors import InputError

    if getattr(args, "basis", None) != "full":
        return
    if not full_allowed:
        raise InputError("--basis", "full", f"is floquet's only: map and design take {' or '.join(BASES[:2])} "
                                            f"(a model up to {FULL_STATE_LIMIT} states is on the full state by "
                                            "default, without --basis)")
    if args.modes is not None:
        raise InputError("--modes", args.modes, "cannot go with --basis full (which keeps every mode): drop one")


def modal_basis(requested: int | None, system, basis: str = "ritz") -> int | None:
    """``--modes``, or for models above :data:`FULL_STATE_LIMIT` states the reduced default (said on stderr);
    None (the full state) with ``basis`` ``full``."""
    if basis == "full":
        return None
    if requested is not None:
        from ..errors import InputError

        if not 1 <= requested <= system.n_dof:
            raise InputError("--modes", requested, f"must be an integer in [1, {system.n_dof}] (the model's "
                                                   f"{system.n_dof} degrees of freedom)")
        return requested
    size = default_basis_size(system)
    if size is not None:
        from .common import stderr

        stderr(f"{2 * system.n_dof} states: Floquet on the lowest {size} modes (truncation check reported; "
               "--modes N, --basis to change)")
    return size


def default_basis_size(system) -> int | None:
    """The Floquet basis without ``--modes``: the full state (None) up to :data:`FULL_STATE_LIMIT` states, else
    :data:`DEFAULT_MODES` modes."""
    return None if 2 * system.n_dof <= FULL_STATE_LIMIT else DEFAULT_MODES


def resolve_speed(text: str, model, announce=None) -> float:
    """``--speed`` in rad/s: a speed with optional unit, or ``criticalK`` = the K-th critical speed of the model
    by its own method, one per peak of the orbit (:func:`~antiresonance.analysis.methods.orbit_critical_speeds`:
    a split critical's minor peak is not a critical of its own; the list is printed on stderr)."""
    from ..analysis.methods import methods_of, orbit_critical_speeds
    from ..errors import InputError
    from ..units import speed
    from .common import stderr

    if text.strip().lower().startswith("critical"):
        number = text.strip().lower()[len("critical"):] or "1"
        if not number.isdigit() or int(number) < 1:
            raise InputError("--speed", text, "expected criticalK with K = 1, 2, …")
        k = int(number)
        labelled = orbit_critical_speeds(model, k)
        listing = ", ".join(f"{j}: {value:.1f} rad/s ({label})" for j, (label, value) in enumerate(labelled, start=1))
        if k > len(labelled):
            raise InputError("--speed", text, f"the model has {len(labelled)} critical speeds"
                                              + (f" ({listing})" if labelled else ""))
        (announce or stderr)(f"critical speeds ({methods_of(model).critical_speeds_from}; one per orbit peak): "
                             f"{listing}")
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


def design_problem(args, spec, floquet: bool = True, operating_max: float | None = None, announce=None,
                   full_allowed: bool = False):
    """The :class:`~antiresonance.analysis.design.maps.DesignProblem` of the options and the model file: the model at
    ``--speed``; with ``floquet`` its reduced basis (``--modes``; None for the full state, ``--basis full`` where
    ``full_allowed``: :func:`full_basis`) and target mode (``--mode``) too."""
    from ..analysis.design.maps import DesignProblem

    full_basis(args, full_allowed)
    control = floquet_control(args)
    omega = resolve_speed(args.speed, spec.model, announce)
    n_modes = mode = None
    if floquet:
        system = spec.model.system(omega)
        n_modes, mode = modal_basis(args.modes, system, args.basis), resolve_mode(args.mode, system, omega)
    return DesignProblem(spec.model, spec.excitation, omega, spec.runup, spec.control, control,
                         n_modes, mode, getattr(args, "output", None), operating_max)
