"""The anti-resonance design section of the design-review report: the point, its checks over the whole speed
range, the harmonic-balance response before and after, the Floquet stability map and the verifying run-ups.

The point is the model's ``[excitation]`` (when ε > 0) or a saved ``design --json`` result (``--design
FILE.json``: its ``omega_ex_rad_s``, ``eps`` and ``eps_c`` replace the model's, the waveform and the ε_C/ε_K
phase stay the model's).  It is assessed at the 1st critical speed (one per orbit peak,
:func:`~antiresonance.analysis.methods.orbit_critical_speeds`), on the output whose steady response peaks highest
there, by the same checks as ``design`` (:func:`~antiresonance.analysis.design.constraints.verify_design`).
"""

from __future__ import annotations

MAP_GRID = (12, 8)  # Ω_ex × speed points of the section's stability map
MAP_SPAN = (0.5, 1.5)  # the map's Ω_ex range, relative to the point's Ω_ex
BALANCE_POINTS = 401


def design_point(path: str | None, excitation):
    """(excitation, origin words) of the point the report assesses, or (None, None) when there is none."""
    if path is None:
        return (excitation, "the model's [excitation]") if excitation.active else (None, None)
    import json
    import math
    from dataclasses import replace
    from pathlib import Path

    from ..errors import InputError

    try:
        saved = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise InputError("--design", path, f"a JSON file written by 'design --json' ({error})") from None
    if not isinstance(saved, dict):
        raise InputError("--design", path, "a JSON object written by 'design --json'")

    def number(key: str, default, accepts, allowed: str) -> float:
        value = saved.get(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not accepts(value):
            raise InputError(f"--design {key}", value, f"{allowed} (from 'design --json')")
        return float(value)

    omega_ex = number("omega_ex_rad_s", None, lambda v: 0 < v < math.inf, "a number > 0 rad/s")
    eps = number("eps", None, lambda v: 0 < v < 1, "a number in (0, 1)")
    eps_c = number("eps_c", eps, lambda v: 0 <= v < 1, "a number in [0, 1)")
    return replace(excitation, omega_ex=omega_ex, eps=eps, eps_c=eps_c), f"the design in {path}"


def design_section(spec, excitation, origin: str, operating, unit, html, show_progress: bool, runups=None):
    """(HTML fragments, JSON data, datasets) of the section (module docstring).  ``runups``: None leaves the
    verifying run-ups out (``--no-runup``); a dict holds those already run (``"at the point"``: the report's
    own run-up when the point is the model's), the others are run here."""
    import matplotlib.pyplot as plt
    import numpy as np

    from ..analysis.design.constraints import CRITICAL_WINDOW, verify_design
    from ..analysis.linear.peaks import peaks_near
    from ..analysis.methods import model_run_up, orbit_critical_speeds
    from ..analysis.periodic.floquet import floquet
    from ..analysis.periodic.harmonic_balance import harmonic_balance
    from ..analysis.periodic.range_stability import stability_map
    from ..plots.amplitude import amplitude_vs_speed
    from ..plots.floquet import floquet_figure
    from ..plots.maps import stability_over_speed
    from .common import progress_bar
    from .design import check_lines, largest_peak_dof
    from .options import default_basis_size

    model, runup = spec.model, spec.runup
    (label, critical), = orbit_critical_speeds(model, 1)
    output = largest_peak_dof(model, critical, runup)
    system = model.system(critical)
    n_modes = default_basis_size(system)
    name, factor = unit
    plain_law = excitation.scaled(0.0)
    fragments = [html.paragraph(
        f"Point: Ω_ex = {excitation.omega_ex:.2f} rad/s, ε_K = {excitation.eps:.3f}, ε_C = "
        f"{excitation.eps_damping:.3f} ({origin}); assessed at the 1st critical speed {critical:.1f} rad/s "
        f"({critical / factor:.1f} {name}; {label}) on {output}, the output whose steady response peaks highest "
        f"there; Floquet on {'the full state' if n_modes is None else f'{n_modes} Ritz modes'}.")]

    result = floquet(system, excitation, n_modes=n_modes, speed=critical)
    unmodulated = floquet(system, plain_law, n_modes=n_modes, speed=critical, check_truncation=False)
    figure = floquet_figure(result, f"Floquet analysis at {critical:.1f} rad/s (1st critical)")
    fragments += [html.table(["", "decay rate 1/s", "ζ_eq", "stable"],
                             [["unmodulated (ε = 0)", unmodulated.decay_rate, unmodulated.effective_damping,
                               unmodulated.stable],
                              ["at the point", result.decay_rate, result.effective_damping, result.stable]]),
                  html.figure_tag(figure, "Floquet multipliers")]
    plt.close(figure)

    speeds = np.linspace(runup.speed_start, runup.speed_end, BALANCE_POINTS)
    operating_max = operating[1] if operating else None
    with progress_bar("design checks (harmonic balance, Floquet over the speed range)", show_progress):
        balance = harmonic_balance(model, excitation, speeds)
        plain = harmonic_balance(model, plain_law, speeds)
        checks = verify_design(model, excitation, critical, speeds, output, operating_max, n_modes=n_modes,
                               unmodulated=plain, balance=balance)
    fragments += [html.paragraph("Whole-range checks (those of 'design'):"),
                  html.bullets([line.strip() for line in check_lines(checks)])]
    figure, ax = plt.subplots(figsize=(7.5, 4.4), layout="constrained")
    amplitude_vs_speed(speeds, {f"{output}, unmodulated": plain.curves()[output],
                                f"{output}, at the point": balance.curves()[output]}, ax=ax, unit=unit,
                       marks={"1st critical": critical}, log=True,
                       title=f"harmonic-balance response (time maximum, H = {checks['harmonics']})")
    fragments.append(html.figure_tag(figure, "harmonic-balance response before and after"))
    plt.close(figure)

    omega_ex = np.linspace(MAP_SPAN[0] * excitation.omega_ex, MAP_SPAN[1] * excitation.omega_ex, MAP_GRID[0])
    map_speeds = np.linspace(max(runup.speed_start, 1e-3 * runup.speed_end), runup.speed_end, MAP_GRID[1])
    with progress_bar(f"stability map ({MAP_GRID[0]} × {MAP_GRID[1]} Floquet points)", show_progress):
        chart = stability_map(model, excitation, omega_ex, map_speeds, n_modes)
    figure, ax = plt.subplots(figsize=(7.5, 5.2), layout="constrained")
    stability_over_speed(chart, ax=ax, omega0=model.reference_speed, point=(excitation.omega_ex, critical),
                         operating_max=operating_max)
    fragments.append(html.figure_tag(figure, "Floquet stability map"))
    plt.close(figure)

    data = {"omega_ex_rad_s": excitation.omega_ex, "eps": excitation.eps, "eps_c": excitation.eps_damping,
            "origin": origin, "critical_speed_rad_s": critical, "output": output, "floquet": result.to_dict(),
            "checks": checks, "runup_peak_reduction": None, "runups": None}
    datasets = {"floquet": result.to_xarray(), "stability_map": chart.to_xarray()}
    if runups is None:
        fragments.append(html.paragraph("Verifying run-ups left out (--no-runup).", note=True))
        return fragments, data, datasets
    runs = dict(runups)
    for key, law in (("unmodulated", plain_law), ("at the point", excitation)):
        if key not in runs:
            with progress_bar(f"verifying run-up, {key}", show_progress) as bar:
                runs[key] = model_run_up(model, law, runup, spec.control, progress=bar)
    rows, curves = [], {}
    for key in ("unmodulated", "at the point"):
        run = runs[key]
        values = run.curves()[output]
        curves[f"{output}, {key}"] = values
        peak = peaks_near(run.speeds, {output: values}, [("1st critical", critical)], window=CRITICAL_WINDOW)
        rows.append([key, peak[0]["amplitude_m"] * 1e6 if peak else None, peak[0]["speed_rad_s"] if peak else None,
                     run.message])
    reference, verified = rows[0][1], rows[1][1]
    reduction = None if not reference or verified is None else 1 - verified / reference
    figure, ax = plt.subplots(figsize=(7.5, 4.4), layout="constrained")
    amplitude_vs_speed(runs["unmodulated"].speeds, curves, ax=ax, unit=unit, marks={"1st critical": critical},
                       title=f"verifying run-ups at {runup.acceleration:g} rad/s²")
    fragments += [html.table(["run-up", "1st-critical peak µm", "at rad/s", "verdict"], rows),
                  html.paragraph("1st-critical peak " + ("not found" if reduction is None else
                                                        f"{abs(reduction) * 100:.1f} % "
                                                        f"{'lower' if reduction >= 0 else 'HIGHER'} than unmodulated")),
                  html.figure_tag(figure, "verifying run-ups")]
    plt.close(figure)
    data["runup_peak_reduction"] = reduction
    data["runups"] = {key: runs[key].to_dict() for key in ("unmodulated", "at the point")}
    return fragments, data, datasets
