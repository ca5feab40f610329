"""``antiresonance response MODEL``: analytic steady-state unbalance response vs speed; with ``[excitation]``
active (ε > 0, Ω_ex > 0) also the harmonic-balance response of the time-periodic system (key
``harmonic_balance``).  Exit status 1 when the verdict fails (unstable, or an API 684 row fails)."""

from __future__ import annotations

from .common import add_model_arguments, emit, load, peak_table, progress_bar
from .speed_options import add_operating_argument, parse_grid


def register(subparsers) -> None:
    parser = subparsers.add_parser("response", help="steady-state unbalance response vs speed (analytic; "
                                                    "harmonic balance when [excitation] is on)")
    add_model_arguments(parser)
    parser.add_argument("--speeds", metavar="START:STOP:N",
                        help="speed grid in rad/s (default: the model's run-up range, response.points speeds)")
    add_operating_argument(parser)
    add_probes_argument(parser)
    parser.add_argument("--figure", metavar="FILE.png", help="write the Bode (amplitude, phase) and polar plots")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


def add_probes_argument(parser) -> None:
    """``--probes``: the probes of the API 684 rows and of the Bode/polar figure."""
    parser.add_argument("--probes", metavar="STATION[:ORIENTATION],…",
                        help="probes for the API 684 rows and the figure, e.g. 'disk1,bearing1:45': ORIENTATION "
                             "y/vertical, z/horizontal, r/major (orbit major semi-axis) or an angle in degrees "
                             "from +y (up) towards +z; a station alone: its y, z and r (default: every output "
                             "station's y, z and r)")


def probes_of(args, spec):
    """The probes of ``--probes``, or None (the default probes)."""
    from ..analysis.linear.probes import parse_probes

    if not getattr(args, "probes", None):
        return None
    return parse_probes(args.probes, [s.name for s in spec.model.stations])


def assess(spec, speeds, operating, probes=None, bar=None):
    """The steady response over ``speeds``, the Campbell result, the API 684 rows per probe (when an operating
    range is known; ``probes`` None: each output station's y, z and r) and the stability over the range (with the
    Floquet verdict when the bearings are modulated); ``bar``: a progress display told each stage."""
    import numpy as np

    from ..analysis.linear.api684 import probe_assessment
    from ..analysis.linear.campbell import campbell
    from ..analysis.methods import station_response, steady_response
    from ..analysis.periodic.range_stability import modulated_stability_threshold

    def stage(name):
        if bar is not None:
            bar.stage(name)

    grid = np.linspace(speeds[0], speeds[-1], 40)
    stage("Campbell pass")
    diagram = campbell(spec.model, grid, 8, progress=bar)
    stage("steady response and API 684")
    result = steady_response(spec.model, speeds)
    api = (probe_assessment(result, lambda at: station_response(spec.model, at), operating, probes)
           if operating else [])
    stage("stability" + (" (Floquet)" if spec.excitation.active else ""))
    stability = modulated_stability_threshold(spec.model, grid, 8, operating, spec.excitation)
    return result, diagram, api, stability


def api_table(rows) -> str:
    lines = [f"{'probe':<18}{'near':<24}{'speed rad/s':>12}{'amp µm':>10}{'AF':>8}{'SM %':>8}{'SM req %':>9}  pass"]
    for r in rows:
        factor = "n/d" if r["amplification_factor"] is None else f"{r['amplification_factor']:.2f}"
        lines.append(f"{r['dof']:<18}{r['near']:<24}{r['speed_rad_s']:>12.2f}{r['amplitude_m'] * 1e6:>10.3f}"
                     f"{factor:>8}{r['separation_margin_pct']:>8.1f}{r['required_separation_margin_pct']:>9.1f}  "
                     f"{'yes' if r['pass'] else 'NO'}")
    undetermined = [r for r in rows if r["amplification_factor"] is None]
    if undetermined:
        lines.append("n/d: AF not determined, held to the largest margin any AF requires (16 % below, 26 % above):")
        lines += [f"  {r['dof']} at {r['speed_rad_s']:.2f} rad/s: {r['amplification_factor_status']}"
                  for r in undetermined]
    return "\n".join(lines)


def run(args) -> int:
    import numpy as np

    from .speed_options import operating_range, unit

    spec = load(args)
    speeds = (parse_grid(args.speeds, "--speeds", args) if args.speeds else
              np.linspace(spec.runup.speed_start, spec.runup.speed_end, spec.response_points))
    operating = operating_range(args, spec)
    probes = probes_of(args, spec)
    with progress_bar("response", not args.no_progress) as bar:
        result, diagram, api, stability = assess(spec, speeds, operating, probes, bar)
        balance = None
        if spec.excitation.active:  # the time-periodic system: harmonic balance with its sidebands
            from ..analysis.periodic.harmonic_balance import harmonic_balance

            if bar is not None:
                bar.stage("harmonic balance")
            balance = harmonic_balance(spec.model, spec.excitation, speeds)
    summary = result.to_dict()
    summary["stable"] = stability.stable
    summary["api684"] = api
    summary["operating_range_rad_s"] = list(operating) if operating else None
    summary["stability"] = {k: v for k, v in stability.to_dict().items() if k not in ("speeds_rad_s", "min_log_dec",
                                                                                      "frequency_rad_s")}
    human = peak_table(result.peaks)
    if api:
        human += ("\nAPI 684 per probe (_y vertical, _z horizontal, _r orbit major semi-axis, _<θ>deg θ from +y "
                  "towards +z):\n" + api_table(api))
    else:
        human += "\nAPI 684: no operating range ([operating] in the model file or --operating-range)"
    human += f"\n{stability.message()}\nstable: {stability.stable}"
    if balance is not None:
        summary["harmonic_balance"] = balance.to_dict()
        human += (f"\n\nwith the excitation (harmonic balance, H = {balance.convergence['harmonics']}, "
                  f"{balance.status}): time-domain maximum\n" + peak_table(balance.peaks))
        if not stability.parametric.stable:  # a steady periodic response that the growing motion never reaches
            note = (f"the modulated system is unstable from {stability.parametric.onset_speed:.1f} rad/s (Floquet): "
                    "there the harmonic-balance response is not the motion, which grows")
            summary["harmonic_balance"]["note"] = note
            human += f"\nNOTE: {note}"
    if args.figure:
        write_response_figure(result, diagram, args.figure, unit(args, spec),
                              f"steady unbalance response: {spec.source['model'].get('name', '')} ({args.model})",
                              probes, operating)
    def dataset():  # only for --out: the steady response, with the harmonic balance when there is one
        if balance is None:
            return result.to_xarray()
        import xarray as xr

        return xr.merge([result.to_xarray(), balance.to_xarray()], compat="override", join="exact",
                        combine_attrs="override")

    emit(args, summary, dataset, spec, human, result.parameters)
    return verdict_status(stability, api)


def verdict_status(stability, api) -> int:
    """Exit status 1 when the verdict fails (unstable, or an API 684 row fails), as ``stability`` exits 1 when
    unstable; 0 otherwise (marginal included)."""
    return 1 if stability.verdict == "unstable" or any(not row["pass"] for row in api) else 0


def write_response_figure(result, diagram, path, unit, title: str, probes=None, operating=None) -> None:
    import matplotlib.pyplot as plt

    from ..io.results import write_figure

    figure = response_figure_of(result, diagram, unit, title, probes, operating)
    write_figure(figure, path)
    plt.close(figure)


def response_figure_of(result, diagram, unit, title: str, probes=None, operating=None):
    """Bode and polar plots of ``probes`` (default: the vertical and horizontal probes of the station with the
    largest peak), critical speeds marked, the operating range shaded."""
    from ..analysis.linear.probes import Probe
    from ..plots.response import response_figure

    if not probes:
        top = max(result.peaks, key=lambda p: p["amplitude_m"] if p["dof"][-1] in "yz" else -1.0, default=None)
        station = top["dof"].rsplit("_", 1)[0] if top else result.station_names[0]
        probes = [Probe(station, 0.0), Probe(station, 90.0)]
    marks = [(f"{r['speed_rad_s'] / unit[1]:.0f} ({r['whirl'][0]})", r["speed_rad_s"])
             for r in diagram.critical_speeds if result.speeds[0] <= r["speed_rad_s"] <= result.speeds[-1]]
    return response_figure(result, probes, unit=unit, marks=marks, caption=title, operating=operating)
