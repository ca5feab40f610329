"""``antiresonance runup MODEL``: transient run-up with time-periodic bearing coefficients.

With the bearings modulated, a run whose orbit stayed within its limits is also checked by the stability
analysis's Floquet check over the run's speed range (:func:`~antiresonance.analysis.linear.stability.
parametric_stability`, as ``stability`` and ``response`` do): a run-up can pass a narrow parametric
instability band too fast for its orbit to grow, but a machine held at those speeds would not, so the verdict
is then ``unstable`` (exit 1) and says so (JSON key ``parametric``).  That check is of the file's linear
coefficients; a run on the nonlinear film (``--film nonlinear``, where ε > 0 is the sine law on the film's dynamic
force) is checked instead where its motion grows, by the Floquet exponents of its film linearised at that speed
(:mod:`antiresonance.analysis.transient.film_stepper`)."""

from __future__ import annotations

from .common import add_model_arguments, emit, load, number, peak_table, progress_bar
from .speed_options import add_units_argument


def register(subparsers) -> None:
    parser = subparsers.add_parser("runup", help="transient run-up at constant angular acceleration")
    add_model_arguments(parser)
    parser.add_argument("--check-convergence", action="store_true",
                        help="rerun at half the step and report the relative change of every peak")
    parser.add_argument("--history", type=number(0.0, low_open=True, high=None), metavar="DT",
                        help="also save the displacement history every DT seconds (in --out)")
    parser.add_argument("--film", choices=("linear", "nonlinear"),
                        help="bearing film: the linear coefficients, or the nonlinear Reynolds film of the bearing's "
                             "geometry with its moving pads, or with excitation.eps > 0 the sine law on the film's "
                             "dynamic force (default: the file's [runup] film, else linear)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--figure", metavar="FILE.png", help="write the envelope of the station whose orbit peaks "
                                                             "highest (and, with --history, its waterfall)")
    add_units_argument(parser)
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..analysis.methods import model_run_up
    from ..analysis.transient.runup import peak_changes
    from ..io.common_sections import film_law
    from .guards import runup_steps

    spec = load(args)
    law = args.film or film_law(spec.source.get("runup"))
    runup_steps(args, spec.runup, spec.control, spec.excitation, spec.model.n_dof)
    if law == "nonlinear":
        from ..analysis.transient.film_stepper import film_geometries, film_run_up, film_stepper
        from ..io.bearing_cache import cached_film_table
        from .common import stderr

        tables = [cached_film_table(geometry, grid, stderr) for geometry, grid in film_geometries(spec.model)]
        stepper = film_stepper(spec.model, spec.excitation, law, tables, spec.runup)

        def run_up(control, **options):
            return film_run_up(stepper, spec.runup, control, **options)
    else:
        def run_up(control, **options):
            return model_run_up(spec.model, spec.excitation, spec.runup, control, **options)
    convergence = None
    with progress_bar("run-up", not args.no_progress) as progress:
        result = run_up(spec.control, history_interval=args.history, progress=progress)
    if args.check_convergence:
        with progress_bar("run-up at half step", not args.no_progress) as progress:
            fine = run_up(spec.control.halved(), progress=progress)
        convergence = peak_changes(result, fine)
    summary = result.to_dict()
    stable, message = result.stable, result.message
    if result.stable and spec.excitation.active and law != "nonlinear":
        stable, message = _parametric_verdict(spec, summary)
    lines = [peak_table(result.peaks), message, *film_lines(result.film),
             f"step {result.step:.3e} s ({result.step_rule.get('limited_by', 'fixed')}), {result.n_steps} steps"]
    if convergence is not None:
        summary["convergence"] = convergence
        lines.append(f"half-step check: largest relative change of a peak {convergence['max_relative_change']:.2e}")
    if args.figure:
        from .speed_options import unit

        write_runup_figure(result, args.figure, f"run-up: {spec.source['model'].get('name', '')} ({args.model})",
                           unit(args, spec))
    emit(args, summary, result.to_xarray, spec, "\n".join(lines), result.parameters)
    return 0 if stable else 1


def film_lines(film: dict | None) -> list[str]:
    """The nonlinear film's thinnest film and largest eccentricity per bearing, as lines."""
    if film is None or film["law"] != "nonlinear":
        return []
    modulation = {"sine law": ["film modulated by the sine law (1 + eps sin(omega_ex t)) on its dynamic force"],
                  "pad motion": ["film of the moving pads"]}.get(film.get("modulation"), [])
    return modulation + [f"film at {row['station']}: thinnest {row['min_film_thickness_m'] * 1e6:.1f} µm, largest eccentricity "
            f"ratio {row['max_eccentricity_ratio']:.3f}" for row in film["bearings"]]


def _parametric_verdict(spec, summary: dict) -> tuple[bool, str]:
    """(stable, message) of a modulated run whose orbit stayed bounded, from the Floquet check over its range
    (module docstring); ``summary`` gets the check and, when it fails, the verdict."""
    from ..analysis.periodic.range_stability import parametric_stability

    check = parametric_stability(spec.model, spec.excitation, spec.runup.speed_start, spec.runup.speed_end)
    summary["parametric"] = check.to_dict()
    if check.stable:
        return True, f"stable; {check.message()}"
    message = (f"unstable: the orbit stayed within its limits over the run, but the modulated system is not stable "
               f"at every speed of it: {check.message()}")
    summary.update({"stable": False, "verdict": "unstable", "message": message})
    return False, message


def write_runup_figure(result, path, caption: str, unit=("rad/s", 1.0)) -> None:
    """The envelope of the station whose orbit peaks highest, speeds in ``unit``; with a history, its
    waterfall (of its y displacement when recorded, else the first recorded dof)."""
    import matplotlib.pyplot as plt

    from ..io.results import write_figure
    from ..plots.amplitude import envelope_with_time
    from ..plots.runup import waterfall

    panels = 2 if result.history is not None and result.history.shape[0] > 64 else 1
    figure, axes = plt.subplots(1, panels, figsize=(6.2 * panels, 4.6), squeeze=False, layout="constrained")
    station = largest_orbit_station(result)
    envelope_with_time(result, station, ax=axes[0, 0], title=f"{station}: envelope per revolution", unit=unit)
    if panels == 2:
        runup = result.runup
        dofs = list(result.history_dofs)
        k = dofs.index(f"{station}_y") if f"{station}_y" in dofs else 0
        waterfall(result.history_time, result.history[:, k], lambda t: runup.speed_start + runup.acceleration * t,
                  ax=axes[0, 1], unit=unit, title=f"waterfall of {dofs[k]}")
    figure.suptitle(caption, fontsize=10)
    write_figure(figure, path)
    plt.close(figure)


def largest_orbit_station(result) -> str:
    """The output station whose run-up orbit (envelope of r) peaks highest."""
    import numpy as np

    curves = result.curves()
    return max(result.station_names, key=lambda s: float(np.nanmax(curves[f"{s}_r"], initial=0.0)))
