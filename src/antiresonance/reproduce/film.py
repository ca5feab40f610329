r"""The paper's studies on a real adjustable bearing (issue 20 item 4): the sine law, the linear pad motion and the
nonlinear film of moving pads, side by side, for both Table 2 turbine variants and the Jeffcott rotor.

The rotors: turbine variant a (``data/turbine_paper_bearing.toml``, the paper's 50° loaded-sector bearing), b
(``data/turbine.toml``, lemon bore), each bearing's Reynolds geometry (its ``film`` key) carrying the shaft's
static reaction under gravity; and the paper's Jeffcott rotor on the adjustable 2-arc bearing whose film comes
closest to Table 1 (``JEFFCOTT``, ``data/jeffcott_table1_film.toml``: its header says how closely), each bearing
carrying half its weight, at its file's Ω_ex (the design rule λ2 − λ1 of its film).  At the pad amplitude d0 that gives each bearing an equivalent depth ε_yy
of 0.4 and 0.8 at Ω0 (:func:`~antiresonance.reproduce.turbine_pad_motion.amplitude_for`, the file's Ω_ex), four
run-ups through the 1st critical (``WINDOW`` × Ω0, the Jeffcott rotor's from 0.65 Ω0; the file's acceleration):

* **sine law**: K, C × (1 + ε sin Ω_ex t) (the paper's model) on the linear film;
* **linear pad motion**: the Reynolds K(τ), C(τ) of the moving pads and the force they induce, the film
  linearised at the static journal position (:class:`~antiresonance.bearings.periodic.PeriodicCoefficients`);
* **sine law, nonlinear film**: the paper's (1 + ε sin Ω_ex t) on the nonlinear film's whole dynamic force (pads
  at rest): what the film's nonlinearity alone does to the paper's law;
* **nonlinear moving pads**: the film of the moving pads at the journal's actual position and velocity, every step
  (:mod:`antiresonance.analysis.transient.film_stepper`);

each beside its own unmodulated run (ε = 0, pads at rest, on the same film law): the 1st-critical peak (the
rotor's ``peak`` output within ±15 % of Ω0) and its change, the largest orbit above 1.5 Ω0 (where the
combination resonances Ω_ex − Ω = ω_k lie), and for the nonlinear film the thinnest film and the largest
eccentricity ratio.  The turbines' two linear laws run by TTMM on speed tables of the same geometries under the
same static loads; the Jeffcott rotor's by the film run-up's own linear law (the film linearised at each speed,
:mod:`antiresonance.solvers.film_rk4`), so on every rotor the laws differ only in what the film is.  The
whole turbine run-ups' sidebands are ``reproduce turbine``'s (linear laws only).
"""

from __future__ import annotations

from dataclasses import dataclass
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
LAWS = ("sine law", "linear pad motion", "sine law, nonlinear film", "nonlinear moving pads")
JEFFCOTT = "jeffcott_table1_film.toml"


@dataclass(frozen=True)
class Rotor:
    """One rotor of the study: its package data ``file``, the output whose 1st-critical ``peak`` is compared,
    the ``orbit`` output whose largest value above 1.5 Ω0 is the sideband, Ω0 (rad/s) and the paper's change of
    the 1st-critical peak at each ε (%; None where the paper gives no number); ``window`` the run-ups' speeds × Ω0."""

    name: str
    file: str
    peak: str
    orbit: str
    omega0: float
    paper: dict
    window: tuple = WINDOW


ROTORS = (Rotor("a", FILES["a"], "midspan_y", "midspan_r", OMEGA0, {0.4: -11.0, 0.8: -50.0}),
          Rotor("b", FILES["b"], "midspan_y", "midspan_r", OMEGA0, {0.4: -11.0, 0.8: -50.0}),
          # paper section 3: ε = 0.4 "without suppressing much", ε = 0.8 "decreased at about 70 %"
          # the film of the Table 1 match carries the load from about 150 rad/s (its file's header)
          Rotor("jeffcott", JEFFCOTT, "disc_y", "disc_r", 240.0, {0.4: None, 0.8: -70.0}, (0.65, 2.3)))


def measures(result, rotor: Rotor) -> dict:
    """The 1st-critical peak of ``rotor.peak`` (m), and the largest ``rotor.orbit`` above ``SIDEBAND_FROM`` Ω0 (m,
    rad/s), where the combination resonances Ω_ex − Ω = ω_k lie (None if the run stopped before)."""
    curves = result.curves()
    omega0 = rotor.omega0
    _, peak = peak_in(result.speeds, curves[rotor.peak], (1 - BAND) * omega0, (1 + BAND) * omega0)
    speed, sideband = peak_in(result.speeds, curves[rotor.orbit], SIDEBAND_FROM * omega0, np.inf)
    out = {"peak_m": float(peak), "sideband_m": None if np.isnan(sideband) else float(sideband),
           "sideband_speed_rad_s": None if np.isnan(speed) else float(speed),
           "verdict": result.verdict, "message": result.message,
           "stopped_at_rad_s": None if result.stable else float(result.speeds[-1])}
    if result.film is not None and result.film["law"] == "nonlinear":
        out["min_film_m"] = min(row["min_film_thickness_m"] for row in result.film["bearings"])
        out["max_eccentricity_ratio"] = max(row["max_eccentricity_ratio"] for row in result.film["bearings"])
    return out


def _linear_laws(spec, rotor: Rotor, runup: RunUp, omega_ex: float):
    """(geometries, tables, loads, run) where ``run(law)`` is a linear run-up of ``law`` (an Excitation or a
    list of pad-motion results): TTMM on the films' speed tables for a shaft line, the film run-up's linear law
    for the Jeffcott rotor (module docstring)."""
    setup = film_setup(spec.model, runup.speed_start, runup.speed_end)
    if setup.linear_line is not None:
        criticals = [(FIRST, rotor.omega0)]

        def run(law):
            if isinstance(law, list):
                law = PeriodicCoefficients.from_pad_motion(law, HARMONICS, induced_force=True)
            return ttmm_run_up(setup.linear_line, law, runup, spec.control, criticals=criticals)

        return setup.geometries, setup.tables, setup.loads, run
    linear = film_stepper(spec.model, Excitation(0.0, omega_ex), "linear", setup.tables, runup)

    def run(law):
        if isinstance(law, list):
            return film_run_up(linear.with_linear_pad_motion(law), runup, spec.control)
        return film_run_up(linear.with_sine_law(law) if law.active else linear, runup, spec.control)

    return setup.geometries, setup.tables, setup.loads, run


def study(rotor: Rotor, progress) -> dict:
    """Every run of one rotor (module docstring)."""
    spec = load_model(Path(str(resources.files("antiresonance.data") / rotor.file)))
    omega_ex = spec.excitation.omega_ex
    runup = RunUp(rotor.window[0] * rotor.omega0, rotor.window[1] * rotor.omega0, spec.runup.acceleration)
    geometries, tables, loads, linear = _linear_laws(spec, rotor, runup, omega_ex)
    base = film_stepper(spec.model, Excitation(0.0, omega_ex), "nonlinear", tables, runup)
    with progress(f"{rotor.name}: unmodulated run-ups (linear, nonlinear film)"):
        unmodulated = {"linear": linear(Excitation(0.0, omega_ex)), "nonlinear": film_run_up(base, runup)}
    rows = []
    films = [FilmModel(geometry, grid) for geometry, grid in geometries]
    for target in TARGETS:
        with progress(f"{rotor.name}: pad amplitude for ε_yy = {target}"):
            found = [amplitude_for(film, load, rotor.omega0, omega_ex, target) for film, load in zip(films, loads)]
        amplitudes = [a for a, _ in found]
        sine = Excitation(target, omega_ex)
        with progress(f"{rotor.name}, ε_yy = {target}: the four laws"):
            runs = {"sine law": linear(sine), "linear pad motion": linear([m for _, m in found]),
                    "sine law, nonlinear film": film_run_up(base.with_sine_law(sine), runup),
                    "nonlinear moving pads": film_run_up(base.with_pad_motion(
                        [PadMotion(a * geometry.clearance, omega_ex) for a, (geometry, _) in zip(amplitudes, geometries)]),
                        runup)}
        for law in LAWS:
            reference = measures(unmodulated["nonlinear" if "nonlinear" in law else "linear"], rotor)
            row = {"variant": rotor.name, "eps": target, "law": law, "d0_over_c": amplitudes,
                   **measures(runs[law], rotor), "unmodulated_peak_m": reference["peak_m"]}
            row["change_percent"] = (row["peak_m"] / reference["peak_m"] - 1) * 100
            rows.append(row)
        if target == TARGETS[-1]:
            figure_runs = {"ε = 0 (linear)": unmodulated["linear"], "ε = 0 (nonlinear)": unmodulated["nonlinear"],
                           **runs}
    return {"rows": rows, "unmodulated": {k: measures(v, rotor) for k, v in unmodulated.items()},
            "loads_N": [w.tolist() for w in loads], "omega_ex_rad_s": omega_ex, "omega0_rad_s": rotor.omega0,
            "peak_output": rotor.peak, "paper_percent": {str(k): v for k, v in rotor.paper.items()},
            "figure": figure_runs}


def holds(rows: list[dict], paper: dict) -> str:
    """Whether the paper's conclusion (the 1st-critical peak falls as ε grows) holds on the nonlinear film."""
    change = {row["eps"]: row["change_percent"] for row in rows if row["law"] == "nonlinear moving pads"}
    falls = all(change[e] < 0 for e in TARGETS) and change[TARGETS[-1]] < change[TARGETS[0]]
    words = ", ".join(f"{change[e]:+.1f} % at ε_yy = {e} (paper "
                      + ("no number" if paper.get(e) is None else f"{paper[e]:+.0f} %") + ")" for e in TARGETS)
    return ("holds: the peak falls as ε grows, " if falls else "does not hold: ") + words


def markdown(results: dict) -> str:
    lines = ["## The paper's studies on the real bearing (nonlinear film of moving pads)", "",
             "| rotor | ε_yy | law | d0/c per bearing | 1st-critical peak µm | change | largest orbit "
             "above 1.5 Ω0 µm (Ω/Ω0) | thinnest film µm | largest ε |", "|---|---|---|---|---|---|---|---|---|"]
    for name, result in results.items():
        omega0 = result["omega0_rad_s"]
        for row in result["rows"]:
            film = (f"{row['min_film_m'] * 1e6:.1f} | {row['max_eccentricity_ratio']:.3f}"
                    if "min_film_m" in row else "— | —")
            sideband = ("not reached" if row["sideband_m"] is None else
                        f"{row['sideband_m'] * 1e6:.1f} ({row['sideband_speed_rad_s'] / omega0:.2f})")
            if row.get("stopped_at_rad_s") is not None:
                sideband += f"; stopped at {row['stopped_at_rad_s'] / omega0:.2f} Ω0 ({row['verdict']})"
            lines.append(f"| {name} | {row['eps']} | {row['law']} | "
                         + ", ".join(f"{a:.4f}" for a in row["d0_over_c"])
                         + f" | {row['peak_m'] * 1e6:.1f} | {row['change_percent']:+.1f} % | "
                           f"{sideband} | {film} |")
    lines.append("")
    for name, result in results.items():
        unmodulated = result["unmodulated"]
        paper = {float(k): v for k, v in result["paper_percent"].items()}
        lines.append(f"* {name}: unmodulated 1st-critical peak ({result['peak_output']}) "
                     f"{unmodulated['linear']['peak_m'] * 1e6:.1f} µm (linear film) and "
                     f"{unmodulated['nonlinear']['peak_m'] * 1e6:.1f} µm (nonlinear film); static loads "
                     f"{', '.join(f'{-w[0] / 1e3:.1f} kN' for w in result['loads_N'])} per bearing; Ω0 = "
                     f"{result['omega0_rad_s']:.1f} rad/s, Ω_ex = {result['omega_ex_rad_s']:.1f} rad/s.  The paper's "
                     f"conclusion on the real bearing {holds(result['rows'], paper)}.")
    stopped = [f"{name} ε_yy = {row['eps']} {row['law']}: {row['message']}" for name, result in results.items()
               for row in result["rows"] if row.get("stopped_at_rad_s") is not None]
    if stopped:
        lines.append("* Runs that stopped before the window's end: " + "; ".join(stopped) + ".")
    lines.append("* ε is the equivalent depth of K_yy (half its peak-to-peak over its mean) at Ω0; the largest ε "
                 "column is |e|/c over the run, c the set (smallest) clearance: above 1 where a preloaded bore is "
                 "wider than c.  Each change is against the unmodulated run on the same film law (linear or "
                 "nonlinear).")
    return "\n".join(lines) + "\n"


def figure(results: dict, path: Path) -> None:
    import matplotlib.pyplot as plt

    from ..plots.amplitude import amplitude_vs_speed

    fig, axes = plt.subplots(1, len(results), figsize=(6.2 * len(results), 4.6), squeeze=False,
                             layout="constrained")
    for ax, (name, result) in zip(axes[0], results.items()):
        output = result["peak_output"]
        finished = [float(np.max(run.curves()[output])) for run in result["figure"].values() if run.stable]
        for label, run in result["figure"].items():
            if not run.stable:  # a run that stopped (its orbit past every limit) would flatten the others
                label = f"{label} (stopped at {run.speeds[-1] / result['omega0_rad_s']:.2f} Ω0)"
            amplitude_vs_speed(run.speeds, {label: run.curves()[output]}, ax=ax, omega0=result["omega0_rad_s"],
                               title=f"{name}, ε_yy = {TARGETS[-1]}: {output}")
        if finished:
            ax.set_ylim(0, 1.25e6 * max(finished))
    write_figure(fig, path)
    plt.close(fig)


def run(out_dir: Path, progress) -> dict:
    out_dir.mkdir(parents=True, exist_ok=True)
    results = {rotor.name: study(rotor, progress) for rotor in ROTORS}
    figure(results, out_dir / "fig_film.png")
    text = markdown(results)
    summary = {name: {k: v for k, v in result.items() if k != "figure"} for name, result in results.items()}
    write_json(summary, out_dir / "summary.json")
    write_text(text, out_dir / "summary.md")
    return {"markdown": text, **summary}
