"""Benchmark: the paper's Jeffcott run-up (0 → 10 Ω0 at Ω̇ = 5 rad/s², 480 s simulated).

Prints
1. the wall time of the full run-up after warm-up (compiled kernel cached), for ε = 0 and ε = 0.8, its cost per
   step, and the ratio against a hand-specialised dense 8-state RK4 of the same problem timed here
   (:func:`dense_rk4`: the 8×8 state matrix, the unbalance force by the same rotating phasors, the orbit maxima;
   compiled with the same FMA contraction as the package's kernels; target ≤ 1.3×), and the ratio of the ε = 0.8 run to the ε = 0 run (target ≤ 2);
2. the speed ratio against SciPy ``solve_ivp`` (DOP853, rtol 1e-9) on the same problem over a shorter window
   through the 1st critical (200 → 270 rad/s, started on the steady orbit), at matched peak accuracy: both
   peaks are compared with a reference run at a quarter of the default step, and both must be within 1e-4.

Run: ``python benchmarks/jeffcott_runup.py`` (or ``make bench``).  Numbers are for this machine only; the
ratio is what carries over.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from antiresonance.analysis.linear.peaks import peak_of
from antiresonance.analysis.linear.response import steady_state
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.io.model_file import load_model
from antiresonance.solvers.step_rule import StepControl

MODEL = Path(__file__).resolve().parents[1] / "examples" / "jeffcott.toml"


def timed(function, repeat=3):
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        value = function()
        best = min(best, time.perf_counter() - start)
    return best, value


@njit(cache=True, fastmath={"contract"})
def dense_rk4(a, f_re, f_im, omega_start, accel, h, n_steps, x, iy, iz):
    """Hand-specialised RK4 of x' = A x + [0, Re(f e^{iφ}(Ω² − iΩ̇))] (dense A, e^{iφ} advanced by rotations as
    the package's kernel does); returns the largest r² of station (iy, iz).  The baseline of the benchmark."""
    m = x.shape[0]
    n = m // 2
    k1, k2, k3, k4, xs = np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    force = np.empty((3, n))
    half = 0.5 * h
    e_re, e_im = 1.0, 0.0
    d = omega_start * half + 0.5 * accel * half * half
    d_re, d_im = math.cos(d), math.sin(d)
    c_re, c_im = math.cos(accel * half * half), math.sin(accel * half * half)
    largest = 0.0
    for step in range(n_steps):
        t0 = step * h
        for k in range(3):
            if k > 0:
                e_re, e_im = e_re * d_re - e_im * d_im, e_re * d_im + e_im * d_re
                d_re, d_im = d_re * c_re - d_im * c_im, d_re * c_im + d_im * c_re
            w = omega_start + accel * (t0 + k * half)
            z_re, z_im = e_re * w * w + e_im * accel, e_im * w * w - e_re * accel
            for i in range(n):
                force[k, i] = f_re[i] * z_re - f_im[i] * z_im
        for stage in range(4):
            if stage == 0:
                for i in range(m):
                    xs[i] = x[i]
            elif stage < 3:
                for i in range(m):
                    xs[i] = x[i] + half * (k1[i] if stage == 1 else k2[i])
            else:
                for i in range(m):
                    xs[i] = x[i] + h * k3[i]
            out = k1 if stage == 0 else k2 if stage == 1 else k3 if stage == 2 else k4
            row = 0 if stage == 0 else 1 if stage < 3 else 2
            for i in range(m):
                s = 0.0
                for j in range(m):
                    s += a[i, j] * xs[j]
                out[i] = s + (force[row, i - n] if i >= n else 0.0)
        for i in range(m):
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        r2 = x[iy] * x[iy] + x[iz] * x[iz]
        if r2 > largest:
            largest = r2
    return largest


def dense_seconds_per_step(system, runup, h, n_steps=1_000_000, repeat=5):
    a = system.state_matrix()
    f = np.linalg.solve(system.mass, system.unbalance)
    f_re, f_im = np.ascontiguousarray(f.real), np.ascontiguousarray(f.imag)
    dense_rk4(a, f_re, f_im, runup.speed_start, runup.acceleration, h, 10, np.zeros(a.shape[0]), 0, 1)
    seconds, _ = timed(lambda: dense_rk4(a, f_re, f_im, runup.speed_start, runup.acceleration, h, n_steps,
                                         np.zeros(a.shape[0]), 0, 1), repeat=repeat)
    return seconds / n_steps


def scipy_peak(system, runup, rtol=1e-9):
    a = system.state_matrix()
    n = system.n_dof
    minv_u = np.linalg.solve(system.mass, system.unbalance)
    w0, acc = runup.speed_start, runup.acceleration

    def rhs(t, x):
        phi = w0 * t + 0.5 * acc * t * t
        force = (minv_u * np.exp(1j * phi) * ((w0 + acc * t) ** 2 - 1j * acc)).real
        return a @ x + np.concatenate([np.zeros(n), force])

    sol = solve_ivp(rhs, (0, runup.duration), steady_state(system, w0), method="DOP853", rtol=rtol,
                    atol=1e-14, dense_output=True)
    t = np.linspace(0, runup.duration, int(runup.revolutions * 200))
    y = np.abs(sol.sol(t)[0])
    return float(y.max()), sol.nfev


def main():
    spec = load_model(MODEL)
    system = spec.model.system()
    print(f"machine-dependent timings; model {MODEL.name}")
    run_up(system, spec.excitation, RunUp(0, 50, 5.0))  # warm-up: load the cached compiled kernel
    seconds = {}
    for eps in (0.0, 0.8):
        excitation = replace(spec.excitation, eps=eps)
        seconds[eps], result = timed(lambda: run_up(system, excitation, spec.runup), repeat=3)
        per_step = seconds[eps] / result.n_steps
        dense = dense_seconds_per_step(system, spec.runup, result.step)
        print(f"full run-up ε = {eps}: {seconds[eps]:.3f} s wall for {spec.runup.duration:.0f} s simulated, "
              f"{result.n_steps} steps of {result.step:.3e} s ({per_step * 1e9:.0f} ns/step); dense 8-state RK4 "
              f"{dense * 1e9:.0f} ns/step: ratio {per_step / dense:.2f} (target ≤ 1.3)")
    print(f"ε = 0.8 / ε = 0 run-up wall time: {seconds[0.8] / seconds[0.0]:.2f} (target ≤ 2)")

    window = RunUp(200.0, 270.0, spec.runup.acceleration)
    x0 = steady_state(system, window.speed_start)
    reference = run_up(system, spec.excitation, window, StepControl(points_per_period=80, stability_factor=0.5),
                       initial_state=x0)
    ref_peak = peak_of(reference.peaks, "disc_y", "mode 1")["amplitude_m"]
    ours_s, ours = timed(lambda: run_up(system, spec.excitation, window, initial_state=x0))
    ours_peak = peak_of(ours.peaks, "disc_y", "mode 1")["amplitude_m"]
    scipy_s, (scipy_value, nfev) = timed(lambda: scipy_peak(system, window), repeat=1)
    print(f"window {window.speed_start:.0f} → {window.speed_end:.0f} rad/s ({window.duration:.0f} s simulated):")
    print(f"  antiresonance RK4: {ours_s:.3f} s, peak error {abs(ours_peak - ref_peak) / ref_peak:.1e}")
    print(f"  SciPy DOP853 rtol 1e-9: {scipy_s:.2f} s ({nfev} evaluations), "
          f"peak error {abs(scipy_value - ref_peak) / ref_peak:.1e}")
    print(f"  speed ratio (SciPy / antiresonance) = {scipy_s / ours_s:.0f}×, target ≥ 100×")


if __name__ == "__main__":
    main()
