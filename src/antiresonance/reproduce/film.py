r"""The paper's turbine study on a real adjustable bearing (issue 20 item 4): the sine law, the linear pad motion
and the nonlinear film of moving pads, side by side.

For each Table 2 turbine variant (a: ``data/turbine_paper_bearing.toml``, the paper's 50° loaded-sector bearing;
b: ``data/turbine.toml``, lemon bore), the bearings' Reynolds geometries (their ``film`` keys) carry the shaft's
static reactions under gravity.  At the pad amplitude d0 that gives each bearing an equivalent depth ε_yy of 0.4
and 0.8 at Ω0 (:func:`~antiresonance.reproduce.turbine_pad_motion.amplitude_for`, the file's Ω_ex), three
run-ups through the 1st critical (0.6-1.4 Ω0, the file's acceleration):

* **sine law**: TTMM with K, C × (1 + ε sin Ω_ex t) (the paper's model);
* **linear pad motion**: TTMM with the Reynolds K(τ), C(τ) of the moving pads and the force they induce, the
  film linearised at the static journal position (:class:`~antiresonance.bearings.periodic.PeriodicCoefficients`);
* **nonlinear moving pads**: the film of the moving pads at the journal's actual position and velocity, every step
  (:mod:`antiresonance.analysis.transient.film_stepper`);

each beside its own unmodulated run (ε = 0, pads at rest): the 1st-critical mid-span |y| peak (within ±15 % of Ω0)
and its change, the largest mid-span orbit above 1.5 Ω0 (where the combination resonances Ω_ex − Ω = ω_k of
the files' Ω_ex = 2.95 Ω0 lie), and
for the nonlinear film the thinnest film and the largest eccentricity ratio.  The linear runs use speed tables of
the same geometries under the same static loads, so the three laws differ only in what the film is.  The window
(0.6-2.3 Ω0) holds the 1st critical and what lies above it to 2.3 Ω0; the whole run-up's sidebands are
``reproduce turbine``'s (linear laws only).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np

from ..analysis.linear.peaks import peak_in
from ..analysis.transient.film_stepper import PadMotion, film_run_up, film_stepper
from ..analysis.transient.stepper import RunUp
from ..analysis.transient.ttmm import ttmm_run_up
from ..bearings.excitation import Excitation
from ..bearings.periodic import PeriodicCoefficients
from ..bearings.reynolds import FilmModel
from ..io.film_models import film_setup
from ..io.model_file import load_model
from ..io.results import write_figure, write_json, write_text
from .turbine_pad_motion import HARMONICS, amplitude_for
from .turbine_variants import FILES, FIRST, OMEGA0

TARGETS = (0.4, 0.8)
WINDOW = (0.6, 2.3)  # × Ω0: the run-ups' speed range, the 1st critical and its sideband Ω_ex − Ω = ω_1 (≈ 1.95 Ω0)
BAND = 0.15  # the 1st-critical peak is looked for within ±BAND Ω0
SIDEBAND_FROM = 1.5  # × Ω0: the largest orbit above this speed (the sidebands Ω_ex − Ω = ω_k lie there)
PAPER = {0.4: -11.0, 0.8: -50.0}  # % change of the 1st-critical peak, paper section 4
LAWS = ("sine law", "linear pad motion", "nonlinear moving pads")


def measures(result) -> dict:
    """1st-critical mid-span |y| peak (m), and the largest mid-span orbit above ``SIDEBAND_FROM`` Ω0 (m, rad/s),
    where the combination resonances Ω_ex − Ω = ω_k lie (None if the run stopped before)."""
    curves = result.curves()
    _, peak = peak_in(result.speeds, curves["midspan_y"], (1 - BAND) * OMEGA0, (1 + BAND) * OMEGA0)
    speed, sideband = peak_in(result.speeds, curves["midspan_r"], SIDEBAND_FROM * OMEGA0, np.inf)
    out = {"peak_m": float(peak), "sideband_m": None if np.isnan(sideband) else float(sideband),
           "sideband_speed_rad_s": None if np.isnan(speed) else float(speed),
           "verdict": result.verdict, "message": result.message}
    if result.film is not None and result.film["law"] == "nonlinear":
        out["min_film_m"] = min(row["min_film_thickness_m"] for row in result.film["bearings"])
        out["max_eccentricity_ratio"] = max(row["max_eccentricity_ratio"] for row in result.film["bearings"])
    return out


def variant(name: str, progress) -> dict:
    """Every run of one variant (module docstring)."""
    spec = load_model(Path(str(resources.files("antiresonance.data") / FILES[name])))
    line, omega_ex = spec.model, spec.excitation.omega_ex
    runup = RunUp(WINDOW[0] * OMEGA0, WINDOW[1] * OMEGA0, spec.runup.acceleration)
    setup = film_setup(line, runup.speed_start, runup.speed_end)
    geometries, tables, loads, linear_line = setup.geometries, setup.tables, setup.loads, setup.linear_line
    criticals = [(FIRST, OMEGA0)]
    base = film_stepper(line, Excitation(0.0, omega_ex), "nonlinear", tables, runup)
    with progress(f"variant {name}: unmodulated run-ups (TTMM, nonlinear film)"):
        unmodulated = {"linear": ttmm_run_up(linear_line, Excitation(0.0, omega_ex), runup, spec.control,
                                             criticals=criticals),
                       "nonlinear": film_run_up(base, runup)}
    rows = []
    films = [FilmModel(geometry, grid) for geometry, grid in geometries]
    for target in TARGETS:
        with progress(f"variant {name}: pad amplitude for ε_yy = {target}"):
            found = [amplitude_for(film, load, OMEGA0, omega_ex, target) for film, load in zip(films, loads)]
        amplitudes = [a for a, _ in found]
        stepper = base.with_pad_motion([PadMotion(a * geometry.clearance, omega_ex)
                                        for a, (geometry, _) in zip(amplitudes, geometries)])
        with progress(f"variant {name}, ε_yy = {target}: sine law, linear pad motion, nonlinear moving pads"):
            runs = {"sine law": ttmm_run_up(linear_line, Excitation(target, omega_ex), runup, spec.control,
                                            criticals=criticals),
                    "linear pad motion": ttmm_run_up(
                        linear_line, PeriodicCoefficients.from_pad_motion([m for _, m in found], HARMONICS,
                                                                          induced_force=True),
                        runup, spec.control, criticals=criticals),
                    "nonlinear moving pads": film_run_up(stepper, runup)}
        for law in LAWS:
            reference = measures(unmodulated["nonlinear" if law.startswith("nonlinear") else "linear"])
            row = {"variant": name, "eps": target, "law": law, "d0_over_c": amplitudes, **measures(runs[law]),
                   "unmodulated_peak_m": reference["peak_m"]}
            row["change_percent"] = (row["peak_m"] / reference["peak_m"] - 1) * 100
            rows.append(row)
        if target == TARGETS[-1]:
            figure_runs = {"ε = 0 (linear)": unmodulated["linear"], "ε = 0 (nonlinear)": unmodulated["nonlinear"],
                           **runs}
    return {"rows": rows, "unmodulated": {k: measures(v) for k, v in unmodulated.items()},
            "loads_N": [w.tolist() for w in loads], "omega_ex_rad_s": omega_ex, "figure": figure_runs}


def holds(rows: list[dict]) -> str:
    """Whether the paper's conclusion (the 1st-critical peak falls as ε grows) holds on the nonlinear film."""
    change = {row["eps"]: row["change_percent"] for row in rows if row["law"] == "nonlinear moving pads"}
    falls = all(change[e] < 0 for e in TARGETS) and change[TARGETS[-1]] < change[TARGETS[0]]
    words = ", ".join(f"{change[e]:+.1f} % at ε_yy = {e} (paper {PAPER[e]:+.0f} %)" for e in TARGETS)
    return ("holds: the peak falls as ε grows, " if falls else "does not hold: ") + words


def markdown(results: dict) -> str:
    lines = ["## The paper's turbine study on the real bearing (nonlinear film of moving pads)", "",
             "| variant | ε_yy | law | d0/c (bearings 1, 2) | 1st-critical peak µm | change | largest orbit "
             "above 1.5 Ω0 µm (Ω/Ω0) | thinnest film µm | largest ε |", "|---|---|---|---|---|---|---|---|---|"]
    for name, result in results.items():
        for row in result["rows"]:
            film = (f"{row['min_film_m'] * 1e6:.1f} | {row['max_eccentricity_ratio']:.3f}"
                    if "min_film_m" in row else "— | —")
            sideband = ("not reached" if row["sideband_m"] is None else
                        f"{row['sideband_m'] * 1e6:.1f} ({row['sideband_speed_rad_s'] / OMEGA0:.2f})")
            lines.append(f"| {name} | {row['eps']} | {row['law']} | "
                         + ", ".join(f"{a:.4f}" for a in row["d0_over_c"])
                         + f" | {row['peak_m'] * 1e6:.1f} | {row['change_percent']:+.1f} % | "
                           f"{sideband} | {film} |")
    lines.append("")
    for name, result in results.items():
        unmodulated = result["unmodulated"]
        lines.append(f"* Variant {name}: unmodulated 1st-critical peak {unmodulated['linear']['peak_m'] * 1e6:.1f} µm "
                     f"(linear film) and {unmodulated['nonlinear']['peak_m'] * 1e6:.1f} µm (nonlinear film); "
                     f"static loads {', '.join(f'{-w[0] / 1e3:.1f} kN' for w in result['loads_N'])}; Ω_ex = "
                     f"{result['omega_ex_rad_s']:.1f} rad/s.  The paper's conclusion on the real bearing "
                     f"{holds(result['rows'])}.")
    lines.append("* ε is the equivalent depth of K_yy (half its peak-to-peak over its mean) at Ω0; the largest ε "
                 "column is |e|/c over the run, c the set (smallest) clearance: above 1 where a preloaded bore is "
                 "wider than c.")
    return "\n".join(lines) + "\n"


def figure(results: dict, path: Path) -> None:
    import matplotlib.pyplot as plt

    from ..plots.amplitude import amplitude_vs_speed

    fig, axes = plt.subplots(1, len(results), figsize=(6.2 * len(results), 4.6), squeeze=False,
                             layout="constrained")
    for ax, (name, result) in zip(axes[0], results.items()):
        for label, run in result["figure"].items():
            amplitude_vs_speed(run.speeds, {label: run.curves()["midspan_y"]}, ax=ax, omega0=OMEGA0,
                               title=f"variant {name}, ε_yy = {TARGETS[-1]}: mid-span |y|")
    write_figure(fig, path)
    plt.close(fig)


def run(out_dir: Path, progress) -> dict:
    out_dir.mkdir(parents=True, exist_ok=True)
    results = {name: variant(name, progress) for name in ("a", "b")}
    figure(results, out_dir / "fig_film.png")
    text = markdown(results)
    summary = {name: {k: v for k, v in result.items() if k != "figure"} for name, result in results.items()}
    write_json(summary, out_dir / "summary.json")
    write_text(text, out_dir / "summary.md")
    return {"markdown": text, **summary}
