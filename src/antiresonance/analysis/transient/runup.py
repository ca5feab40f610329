r"""Transient run-up at constant angular acceleration through the critical speeds: the public entry points.

:math:`\Omega(t) = \Omega_s + \dot\Omega t`, unbalance angle :math:`\varphi = \int\Omega\,dt`, bearing coefficients
modulated as in :mod:`antiresonance.bearings.excitation`.  What a run-up is and how its step is chosen:
:mod:`antiresonance.analysis.transient.stepper`; the driver that every run-up goes through (envelope, guards, verdict,
result): :mod:`antiresonance.analysis.transient.driver`; the steppers: RK4 on an assembled system
(:mod:`antiresonance.analysis.transient.rk4_stepper`) and TTMM on a shaft line (:mod:`antiresonance.analysis.transient.ttmm`).

The output is the envelope: per revolution, the maximum of |y|, |z| and the orbit radius r of every station.
A run whose amplitude passes 1000 times the largest steady-state (unmodulated) amplitude over its speed range,
the run-up's ``amplitude_limit``, or that grows well above the steady response at its speed, is stopped and
reported with the speeds, growth rate and frequency of the growing motion.
"""

from __future__ import annotations

from ...bearings.excitation import Excitation, excitation_attrs
from ...models.system import RotorSystem
from ...solvers.step_rule import StepControl
from .driver import GROWTH_LIMIT, RunUpResult, integrate
from .rk4_stepper import AssembledRK4
from .stepper import RunUp

__all__ = ["GROWTH_LIMIT", "RunUp", "RunUpResult", "StepControl", "check_convergence", "excitation_attrs",
           "first_critical_peak", "peak_changes", "run_up"]


def run_up(system: RotorSystem, excitation: Excitation, runup: RunUp, control: StepControl = StepControl(),
           history_interval: float | None = None, initial_state=None, progress=None,
           chunks: int = 100) -> RunUpResult:
    """Integrate a run-up of the assembled ``system`` by RK4 and return its envelope, peaks and verdict
    (:func:`antiresonance.analysis.transient.driver.integrate` with :class:`AssembledRK4`).

    Parameters
    ----------
    history_interval : float, optional
        Save the displacements every this many seconds (rounded to whole steps).
    initial_state : (2n,) array, optional
        [q, q̇] at t = 0 (m, m/s); zero by default.
    progress : callable, optional
        Called with the fraction done (0..1) between the chunks of the integration.
    """
    return integrate(AssembledRK4(system), excitation, runup, control, history_interval=history_interval,
                     initial_state=initial_state, progress=progress, chunks=chunks)


def first_critical_peak(result: RunUpResult, output: str) -> dict | None:
    """The peak row of ``output`` near the lowest critical speed the run-up looked at (its labels are the
    assembled system's ``mode k`` or the transfer-matrix ``y|z critical k``; Ω_ex is not a critical speed)."""
    rows = [row for row in result.peaks if row["dof"] == output and row["near"] != "excitation"]
    return min(rows, key=lambda row: row["near_speed_rad_s"]) if rows else None


def peak_changes(coarse: RunUpResult, fine: RunUpResult) -> dict:
    """Relative change of every peak between a run and its rerun at half the step.

    Returns ``{"step_s", "half_step_s", "peaks": [{dof, near, amplitude_m, amplitude_half_step_m,
    relative_change}], "max_relative_change"}``."""
    fine_peaks = {(p["dof"], p["near"]): p for p in fine.peaks}
    rows = []
    for p in coarse.peaks:
        q = fine_peaks.get((p["dof"], p["near"]))
        if q is None:
            continue
        change = abs(p["amplitude_m"] - q["amplitude_m"]) / max(abs(q["amplitude_m"]), 1e-300)
        rows.append({"dof": p["dof"], "near": p["near"], "amplitude_m": p["amplitude_m"],
                     "amplitude_half_step_m": q["amplitude_m"], "relative_change": change})
    return {"step_s": coarse.step, "half_step_s": fine.step, "peaks": rows,
            "max_relative_change": max((r["relative_change"] for r in rows), default=0.0)}


def check_convergence(system: RotorSystem, excitation: Excitation, runup: RunUp,
                      control: StepControl = StepControl(), progress=None
                      ) -> tuple[RunUpResult, RunUpResult, dict]:
    """Run, rerun at half the step, and compare the peaks (:func:`peak_changes`)."""
    coarse = run_up(system, excitation, runup, control, progress=progress)
    fine = run_up(system, excitation, runup, control.halved(), progress=progress)
    return coarse, fine, peak_changes(coarse, fine)
