"""Benchmark of the nonlinear-film run-up (issue 20 item 3, :mod:`antiresonance.analysis.transient.film_stepper`).

The Jeffcott rotor of ``examples/jeffcott_film.toml`` from 120 to 330 rad/s (both 1st-critical peaks), in one
process, each after a warm-up run (compiled kernels and the film table's cache in place):

* the linear run-up of the assembled system with the file's constant coefficients (``AssembledRK4``, the
  package's linear run-up), per step;
* the same model with the film linearised at each speed (``film = "linear"``, the comparison law);
* the nonlinear Reynolds film from its table (``film = "nonlinear"``);

and prints the time per step of each, the ratios nonlinear/linear per run (against the same film linearised at
each speed, which takes the same step, and against the assembled constant-coefficient run, whose step is set by
the coefficients at 235 rad/s and is about twice as long), and the table build time (uncached).

Run: ``PYTHONPATH=src python benchmarks/film_runup.py``.
"""

from __future__ import annotations

import time
from pathlib import Path

from antiresonance.analysis.transient.film_stepper import film_run_up, film_stepper
from antiresonance.analysis.transient.runup import run_up
from antiresonance.analysis.transient.stepper import RunUp
from antiresonance.bearings import film_table
from antiresonance.io.bearing_cache import cached_film_table
from antiresonance.io.model_file import load_model

EXAMPLE = Path(__file__).parents[1] / "examples" / "jeffcott_film.toml"
RUNUP = RunUp(120.0, 330.0, 20.0)


def per_step(run) -> tuple[float, int]:
    run()  # warm-up: compilation, linearisation
    start = time.perf_counter()
    result = run()
    return (time.perf_counter() - start) / result.n_steps, result.n_steps


def main() -> None:
    spec = load_model(EXAMPLE)
    model = spec.model
    start = time.perf_counter()
    film_table.build(*model.film.geometry())
    build = time.perf_counter() - start
    table = cached_film_table(*model.film.geometry())
    rows = {}
    rows["assembled linear (constant K, C)"] = per_step(lambda: run_up(model.system(), spec.excitation, RUNUP))
    for law in ("linear", "nonlinear"):
        stepper = film_stepper(model, spec.excitation, law, table)
        stepper.linearised(RUNUP)  # the equilibria once, outside the timing

        def run(stepper=stepper):
            return film_run_up(stepper, RUNUP)

        rows[f"film = {law}"] = per_step(run)
    base = rows["assembled linear (constant K, C)"][0]
    for name, (seconds, steps) in rows.items():
        print(f"{name:34s} {seconds * 1e6:8.3f} µs/step  ({steps} steps)  ×{seconds / base:.2f}")
    (t_lin, n_lin), (t_fl, n_fl), (t_nl, n_nl) = (rows[k] for k in ("assembled linear (constant K, C)",
                                                                     "film = linear", "film = nonlinear"))
    print(f"whole run, nonlinear / film linearised (the same model, the same step): ×{t_nl * n_nl / (t_fl * n_fl):.2f}")
    print(f"whole run, nonlinear / assembled linear: ×{t_nl * n_nl / (t_lin * n_lin):.2f} (the film's own stable "
          "step is shorter: its low-speed stiffness)")
    print(f"film table build (uncached): {build:.1f} s")


if __name__ == "__main__":
    main()
