"""``antiresonance report MODEL --out DIR``: a self-contained HTML design-review page plus its data.

Runs, for one model file: modes at the nominal speed, the Campbell diagram and critical speeds, the steady
unbalance response with the API 684 assessment per probe, the stability over speed, a run-up (``--no-runup``
skips it), and, when ``[excitation]`` has ε > 0 or ``--design FILE.json`` names a saved design, the
anti-resonance design section (:mod:`~antiresonance.commands.report_design`).  The page opens with the verdict
block (:mod:`~antiresonance.commands.report_verdict`).  Writes ``DIR/report.html`` (figures inline as base64
PNG), ``DIR/report.json`` (``verdict``, ``verdicts`` and one key per analysis) and one NetCDF file per analysis.
Exit status 1 when the overall verdict is ``fail`` (the report is written all the same), as ``stability`` and
``design`` do for theirs.
"""

from __future__ import annotations

from .common import add_model_arguments
from .response import add_probes_argument
from .speed_options import add_operating_argument, add_speeds_argument


def register(subparsers) -> None:
    parser = subparsers.add_parser("report", help="design-review report: HTML page with figures and tables, "
                                                  "plus JSON and NetCDF data")
    add_model_arguments(parser, out_help="unused: give the report's directory with --out DIR")
    add_speeds_argument(parser, "speed grid of the Campbell diagram and stability (default: the run-up range, "
                                "40 speeds)")
    add_operating_argument(parser)
    add_probes_argument(parser)
    parser.add_argument("--design", metavar="FILE.json", help="assess this saved design (the JSON of 'design "
                                                             "--json') in the anti-resonance design section "
                                                             "(default: the model's [excitation] when ε > 0)")
    parser.add_argument("--no-runup", action="store_true", help="leave the run-ups out (the longest analyses; the "
                                                                 "design section's verifying run-ups too)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run, out_directory=True)


CAMPBELL, API, STABILITY = ("Campbell diagram and critical speeds", "API 684 unbalance-response assessment",
                             "Stability")
RESPONSE, RUNUP, DESIGN = "Unbalance response", "Run-up", "Anti-resonance design (modulated bearings)"


def _modes_rows(result, count: int = 10):
    from ..analysis.linear.modes import OSCILLATORY

    lam = result.eigenvalues
    picks = [k for k in range(lam.size) if lam[k].imag > OSCILLATORY * abs(lam[k])][:count]
    return [[j + 1, float(lam[k].imag), float(lam[k].imag / (2 * 3.141592653589793)),
             float(-lam[k].real / abs(lam[k])), float(-2 * 3.141592653589793 * lam[k].real / lam[k].imag),
             result.dof_labels[int(abs(result.shapes[:, k]).argmax())]] for j, k in enumerate(picks)]


def run(args) -> int:
    from pathlib import Path

    import matplotlib.pyplot as plt
    import numpy as np

    from ..analysis.linear.eigen import lowest_modes
    from ..analysis.linear.modes import modes
    from ..analysis.methods import model_run_up
    from ..errors import InputError
    from ..io.results import with_provenance, write_json, write_netcdf, write_text
    from ..plots import report_page as html
    from ..plots.amplitude import envelope_with_time
    from ..plots.campbell import campbell_figure, stability_figure
    from ..plots.mode_shapes import mode_shapes_figure
    from ..units import to_rpm
    from . import report_verdict as verdicts
    from .common import load, progress_bar
    from .modes import LARGE_MODEL, station_positions
    from .report_design import design_point, design_section
    from .response import assess, probes_of
    from .runup import largest_orbit_station
    from .speed_options import operating_range, speed_grid, unit

    if not args.out:
        raise InputError("--out", None, "give the report's directory: --out DIR")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError("--out", args.out, "must be a directory (it is a file)")
    spec = load(args)
    name = spec.source["model"].get("name", "") or args.model
    shown = unit(args, spec)
    operating = operating_range(args, spec)
    probes = probes_of(args, spec)
    point, origin = design_point(args.design, spec.excitation)
    grid = speed_grid(args, spec, points=40)
    parameters = spec.model.system(float(grid[0])).parameters
    nominal = float(parameters.get("speed_rad_s", 0.0))
    steady_speeds = np.linspace(spec.runup.speed_start, spec.runup.speed_end, min(spec.response_points, 1201))
    response, diagram, api, stability = assess(spec, steady_speeds, operating, probes)
    nominal_system = spec.model.system(nominal)
    mode_result = (modes(nominal_system) if 2 * nominal_system.n_dof <= LARGE_MODEL
                   else lowest_modes(nominal_system, 12))  # the table lists 10; no dense solve of every state
    sections, data = [], {"model": args.model, "name": name, "kind": spec.kind,
                          "operating_range_rad_s": list(operating) if operating else None}

    summary_rows = [[key, value if not isinstance(value, list) else ", ".join(map(str, value))]
                    for key, value in parameters.items()]
    summary_rows.append(["operating range (rad/s)", "not given" if not operating else
                         f"{operating[0]:.1f} – {operating[1]:.1f}"])
    sections.append(("Model", [html.table(["parameter", "value"], summary_rows)]))

    figure = mode_shapes_figure(mode_result, station_positions(spec, [d[:-2] for d in mode_result.dof_labels[::2]]),
                                caption=f"mode shapes at {nominal:.1f} rad/s")
    sections.append((f"Modes at {nominal:.1f} rad/s", [
        html.table(["mode", "ω_d rad/s", "f Hz", "ζ", "log dec", "largest at"], _modes_rows(mode_result)),
        html.figure_tag(figure, "mode shapes")]))
    plt.close(figure)
    data["modes"] = mode_result.to_dict()

    figure, ax = plt.subplots(figsize=(8.0, 5.2), layout="constrained")
    campbell_figure(diagram, ax=ax, unit=shown, title=f"Campbell diagram: {name}", operating=operating)
    sections.append((CAMPBELL, [
        html.table(["mode", "harmonic", f"speed {shown[0]}", "speed rpm", "ω_d rad/s", "whirl", "log dec"],
                   [[r["mode"], r["harmonic"], r["speed_rad_s"] / shown[1], float(to_rpm(r["speed_rad_s"])),
                     r["frequency_rad_s"], r["whirl"], r["log_dec"]] for r in diagram.critical_speeds]),
        html.figure_tag(figure, "Campbell diagram")]))
    plt.close(figure)
    data["campbell"] = diagram.to_dict()

    if api:
        fragments = [html.table(["probe", "near", "speed rad/s", "amplitude µm", "AF", "SM %", "required SM %", "pass"],
                                [[r["dof"], r["near"], r["speed_rad_s"], r["amplitude_m"] * 1e6,
                                  r["amplification_factor"], r["separation_margin_pct"],
                                  r["required_separation_margin_pct"], r["pass"]] for r in api]),
                     html.paragraph("AF by the half-power method; required separation margin by the API 617 rule "
                                    "(none for AF < 2.5; min(16, 17(1 − 1/(AF − 1.5))) % below the operating range, "
                                    "min(26, 10 + 17(1 − 1/(AF − 1.5))) % above it).", note=True)]
    else:
        fragments = [html.paragraph("No operating range: give [operating] speed_min, speed_max in the model file "
                                    "or --operating-range.")]
    sections.append((API, fragments))
    data["api684"] = api

    figure, ax = plt.subplots(figsize=(7.5, 4.2), layout="constrained")
    stability_figure(stability, ax=ax, unit=shown, title=f"least log decrement: {name}")
    sections.append((STABILITY, [html.paragraph(stability.message()), html.figure_tag(figure, "stability")]))
    plt.close(figure)
    data["stability"] = stability.to_dict()

    from .response import response_figure_of

    figure = response_figure_of(response, diagram, shown, f"steady unbalance response: {name}", probes, operating)
    peaks = [p for p in response.peaks if p["dof"].endswith("_r")]
    sections.append((RESPONSE, [
        html.table(["dof", "near", "speed rad/s", "speed rpm", "amplitude µm"],
                   [[p["dof"], p["near"], p["speed_rad_s"], float(to_rpm(p["speed_rad_s"])), p["amplitude_m"] * 1e6]
                    for p in peaks]),
        html.figure_tag(figure, "Bode and polar plots")]))
    plt.close(figure)
    data["response"] = response.to_dict()

    datasets = {"campbell": diagram.to_xarray(), "stability": stability.to_xarray(),
                "response": response.to_xarray(), "modes": mode_result.to_xarray()}
    runup = None
    if not args.no_runup:
        with progress_bar("run-up", not args.no_progress) as bar:
            runup = model_run_up(spec.model, spec.excitation, spec.runup, spec.control, progress=bar)
        figure, ax = plt.subplots(figsize=(7.5, 4.4), layout="constrained")
        station = largest_orbit_station(runup)
        envelope_with_time(runup, station, ax=ax, title=f"{station}: run-up envelope, {runup.message}", unit=shown)
        sections.append((RUNUP, [
            html.paragraph(f"{runup.message}; step {runup.step:.3e} s, {runup.n_steps} steps"),
            html.table(["dof", "near", "speed rad/s", "amplitude µm"],
                       [[p["dof"], p["near"], p["speed_rad_s"], p["amplitude_m"] * 1e6] for p in runup.peaks
                        if p["dof"].endswith("_r")]),
            html.figure_tag(figure, "run-up envelope")]))
        plt.close(figure)
        data["runup"] = runup.to_dict()
        datasets["runup"] = runup.to_xarray()

    if point is not None:
        runups = None if args.no_runup else {"at the point": runup} if point is spec.excitation else {}
        fragments, data["design"], more = design_section(spec, point, origin, operating, shown, html,
                                                         not args.no_progress, runups)
        sections.append((DESIGN, fragments))
        datasets.update(more)

    rows = [verdicts.separation_row(diagram, operating, shown, CAMPBELL), verdicts.api_row(api, operating, API),
            verdicts.stability_row(stability, STABILITY),
            verdicts.clearance_row(spec.model.stations, response, runup, RUNUP if runup is not None else RESPONSE)]
    overall = verdicts.overall(rows)
    data["verdict"], data["verdicts"] = overall, rows

    out.mkdir(parents=True, exist_ok=True)
    page = html.page(f"Design review: {name}", sections, html.verdict_block(overall, rows))
    write_text(page, out / "report.html")
    write_json(data, out / "report.json")
    for key, dataset in datasets.items():
        write_netcdf(with_provenance(dataset, {k: v for k, v in parameters.items()}, spec.source), out / f"{key}.nc")
    if args.json:
        from ..io.results import dumps

        print(dumps({"out": str(out), "files": sorted(p.name for p in out.iterdir()),
                     "verdict": stability.verdict, "api684_pass": all(r["pass"] for r in api) if api else None,
                     "overall_verdict": overall}))
    else:
        print(f"wrote {out / 'report.html'} (and report.json, {', '.join(k + '.nc' for k in datasets)})\n"
              f"verdict: {overall.upper()}" + "".join(f"\n  {r['check']}: {r['verdict']}: {r['detail']}" for r in rows))
    return 1 if overall == verdicts.FAIL else 0

