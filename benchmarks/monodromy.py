"""RK4 against the exponential integrator for the Floquet monodromy matrix, in one process (prints numbers;
nothing is asserted).

On each point: one monodromy matrix (best of ``--repeat``) by RK4 at the step rule's count and by the exponential integrator (the
step halving of :func:`~antiresonance.analysis.periodic.floquet.exponential_monodromy`, and its accepted count
alone), the time ratio, and the largest difference of a resolved Floquet exponent's real part from RK4 at twice
its steps (the reference, 1/s and relative to |Re ρ| + 1 1/s); then a continuation in ε (:func:`floquet_path`,
ε = 0 → 0.8 in 8 matrices) with :data:`~antiresonance.analysis.periodic.floquet.MONODROMY_METHOD` ``"rk4"`` and
``"auto"``.  Points: the 180-dof two-disc rotor on plain bearings (issue 22's ``design_two_disc``; Ω = 110 rad/s,
Ω_ex = 300 rad/s, ε = 0.8, 8 Ritz modes + 4 static shapes, 24 states, stiff root −4.4e5 1/s) and the turbine
(examples/turbine.toml at its 3rd critical, Ω_ex = 1000 rad/s, ε = 0.8, 8 Ritz modes), which the rule keeps on
RK4 (its exponential figures are for comparison).  The load average is printed beside each.

Run: ``PYTHONPATH=src python benchmarks/monodromy.py [--repeat 5]``.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from pathlib import Path

import numpy as np

import antiresonance.analysis.periodic.floquet as floquet
from antiresonance.analysis.design.maps import at_depth
from antiresonance.io.model_file import load_model

ROOT = Path(__file__).resolve().parents[1]


def best_of(function, repeat: int) -> tuple[float, object]:
    times, value = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        value = function()
        times.append(time.perf_counter() - start)
    return float(np.min(times)), value


def difference(matrix: np.ndarray, reference: np.ndarray, period: float) -> tuple[float, float]:
    """(largest |Δ Re ρ| 1/s, largest |Δ Re ρ| / (|Re ρ| + 1)) over the resolved multipliers of ``reference``."""
    mu_ref = np.linalg.eigvals(reference)
    mu = np.linalg.eigvals(matrix)
    mu = mu[floquet._match(mu_ref, mu)]
    ok = floquet._resolved(mu_ref) & floquet._resolved(mu)
    delta = np.abs(np.log(np.abs(mu[ok])) - np.log(np.abs(mu_ref[ok]))) / period
    real = np.log(np.abs(mu_ref[ok])) / period
    return float(np.max(delta)), float(np.max(delta / (np.abs(real) + 1.0)))


def point(name: str, model, speed: float, excitation, repeat: int) -> None:
    system = model.system(speed)
    control = floquet.FloquetControl(basis="ritz")
    basis = floquet.check_basis(system, 8, "ritz")
    operands = floquet._operands(system, excitation, basis)
    period = 2 * math.pi / excitation.omega_ex
    auto = floquet.integration(system, excitation, control, basis)
    forced = floquet.integration(system, excitation, control, basis, method="exponential")
    n_rk4 = auto.rk4_steps
    reference = floquet.monodromy(system, excitation, 2 * n_rk4, basis, operands=operands)
    floquet.exponential_monodromy(system, excitation, forced, basis, 1.0, operands)  # compile / load
    t_rk4, rk4 = best_of(lambda: floquet.monodromy(system, excitation, n_rk4, basis, operands=operands), repeat)
    t_search, (matrix, method, count, estimate) = best_of(
        lambda: floquet.exponential_monodromy(system, excitation, forced, basis, 1.0, operands), repeat)
    t_fixed, _ = best_of(lambda: floquet.exponential_monodromy(system, excitation, forced, basis, 1.0, operands,
                                                               count), repeat)
    load = os.getloadavg()[0]
    print(f"\n{name}: {operands.size} states, rule: {auto.method} ({n_rk4} RK4 steps/period); load {load:.2f}")
    rk4_error = difference(rk4, reference, period)
    exp_error = difference(matrix, reference, period)
    print(f"  RK4 {n_rk4} steps:            {t_rk4 * 1e3:8.2f} ms   max |Δ Re ρ| {rk4_error[0]:.2e} 1/s "
          f"({rk4_error[1]:.2e} of |Re ρ| + 1)")
    print(f"  exponential, step halving: {t_search * 1e3:8.2f} ms   max |Δ Re ρ| {exp_error[0]:.2e} 1/s "
          f"({exp_error[1]:.2e}; estimated {estimate:.2e}) at {count} sub-intervals ({method})")
    print(f"  exponential, {count} alone:   {t_fixed * 1e3:8.2f} ms")
    print(f"  time ratio RK4 / exponential: {t_rk4 / t_search:.2f} with the halving, {t_rk4 / t_fixed:.2f} alone")
    times = {}
    floquet.floquet_path(system, excitation, (1.0,), control, 8)  # the basis' eigen-solve, kept for the system
    for method_name in ("rk4", "auto"):
        floquet.MONODROMY_METHOD = method_name
        times[method_name] = best_of(lambda: floquet.floquet_path(system, excitation, (0.5, 1.0), control, 8),
                                     max(1, repeat // 2))
    floquet.MONODROMY_METHOD = "auto"
    (t_a, (_, a)), (t_b, (_, b)) = times["rk4"], times["auto"]
    ok = a.resolved & b.resolved
    delta = np.abs(a.exponents.real - b.exponents.real)[ok]
    print(f"  continuation ε 0 → 0.8 (floquet_path): rk4 {t_a:.3f} s, auto ({b.integrator}, {b.n_steps}) "
          f"{t_b:.3f} s, ratio {t_a / t_b:.2f}; decay rate of the least-damped {a.decay_rate:.6f} / {b.decay_rate:.6f}"
          f" 1/s, max |Δ Re ρ| {np.max(delta):.2e} 1/s; load {os.getloadavg()[0]:.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    spec = load_model(ROOT / "benchmarks" / "data" / "two_disc_180dof.toml")
    point("two-disc 180 dof, Ω = 110, Ω_ex = 300, ε = 0.8", spec.model, 110.0,
          at_depth(spec.excitation, 0.8, 300.0), args.repeat)
    from antiresonance.commands.options import resolve_speed

    turbine = load_model(ROOT / "examples" / "turbine.toml")
    speed = resolve_speed("critical3", turbine.model, announce=lambda _: None)
    point(f"turbine, Ω = {speed:.1f} (critical3), Ω_ex = 1000, ε = 0.8", turbine.model, speed,
          at_depth(turbine.excitation, 0.8, 1000.0), args.repeat)


if __name__ == "__main__":
    main()
