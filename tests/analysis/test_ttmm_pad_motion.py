"""TTMM run-up driven by a Fourier table of bearing coefficients (real pad motion, issue 13 item 4): the
compiled sweep against a dense Newmark whose modulation and induced force enter through the force hook, and
the table form of the (1 + ε sin) law against the law itself."""

import numpy as np
from builders import make_rotor

from antiresonance.analysis.transient.runup import RunUp
from antiresonance.analysis.transient.ttmm import newmark_reference, ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.periodic import PeriodicCoefficients
from antiresonance.solvers.step_rule import StepControl

OMEGA_EX = 650.0


def table(line, speed, harmonics=2, force=True, seed=3):
    """A made-up but generic table: every coefficient varies, with cross terms, over two harmonics."""
    rng = np.random.default_rng(seed)
    means = [line.bearings[b].at(speed) for b in range(len(line.bearings))]
    k_mean = np.array([k for k, _ in means])
    c_mean = np.array([c for _, c in means])
    shape = (len(means), harmonics, 2, 2)
    k_scale = 0.3 * np.abs(k_mean[:, 0, 0])[:, None, None, None]
    c_scale = 0.3 * np.abs(c_mean[:, 0, 0])[:, None, None, None]
    parts = [rng.normal(size=shape) * scale for scale in (k_scale, k_scale, c_scale, c_scale)]
    forces = [rng.normal(size=(len(means), harmonics, 2)) * 40.0 for _ in range(2)] if force else [None, None]
    return PeriodicCoefficients(OMEGA_EX, *parts, k_mean, c_mean, force_cos=forces[0], force_sin=forces[1])


def variation_hook(line, law, runup):
    """The table's variation as a force on the assembled coordinates: −ΔK q − ΔC q̇ + ΔF at each bearing,
    entry (i, j) scaled by √(K_ii(Ω) K_jj(Ω) / (K̄_ii K̄_jj)) (likewise C), the force in y by K_yy(Ω)/K̄_yy and in
    z by K_zz(Ω)/K̄_zz (the documented TTMM form)."""
    index = [4 * line.index(b.station) for b in line.bearings]

    def series(cos, sin, theta):
        h = np.arange(1, cos.shape[0] + 1)
        return np.tensordot(np.cos(h * theta), cos, 1) + np.tensordot(np.sin(h * theta), sin, 1)

    def force(t, q, v):
        speed = runup.speed_start + runup.acceleration * t
        theta = OMEGA_EX * t
        out = np.zeros_like(q)
        for b, i in enumerate(index):
            k, c = line.bearings[b].at(speed)
            k_ratio = np.diag(k) / np.diag(law.mean_stiffness[b])
            c_ratio = np.diag(c) / np.diag(law.mean_damping[b])
            dk = np.sqrt(np.outer(k_ratio, k_ratio)) * series(law.stiffness_cos[b], law.stiffness_sin[b], theta)
            dc = np.sqrt(np.outer(c_ratio, c_ratio)) * series(law.damping_cos[b], law.damping_sin[b], theta)
            out[i:i + 2] -= dk @ q[i:i + 2] + dc @ v[i:i + 2]
            if law.force_cos is not None:
                out[i:i + 2] += k_ratio * series(law.force_cos[b], law.force_sin[b], theta)
        return out

    return force


def test_fourier_table_matches_dense_newmark_with_the_variation_as_a_force():
    """Speed-dependent cross-coupled bearings and gyroscopics (builders.make_rotor), a two-harmonic table of
    every coefficient plus an induced force: the sweep equals the dense solve iterated on the hook to 1e-13."""
    line = make_rotor()
    runup, h, n = RunUp(200.0, 400.0, 4000.0), 1e-4, 300
    law = table(line, 250.0)
    result = ttmm_run_up(line, law, runup, StepControl(step=h), history_interval=h)
    reference = newmark_reference(line, Excitation(), runup, h, n, bearing_force=variation_hook(line, law, runup),
                                  tolerance=1e-13)
    index = [4 * line.index(name) + c for name in ("left", "mid", "right") for c in (0, 1)]
    error = np.max(np.abs(result.history[:n] - reference[1:, index])) / np.max(np.abs(reference))
    assert error < 1e-9
    without = ttmm_run_up(line, table(line, 250.0, force=False), runup, StepControl(step=h), history_interval=h)
    assert np.max(np.abs(without.history[:n] - result.history[:n])) > 1e-3 * np.max(np.abs(reference))


def test_table_form_of_the_sine_law_is_the_law():
    """Constant bearings: B_1 = ε K̄ (every coefficient), A = 0 is (1 + ε sin Ω_ex t) K, so both runs agree."""
    line = make_rotor(speed_dependent=False)
    eps = 0.5
    k_mean = np.array([b.at(0.0)[0] for b in line.bearings])
    c_mean = np.array([b.at(0.0)[1] for b in line.bearings])
    zeros = np.zeros((2, 1, 2, 2))
    law = PeriodicCoefficients(OMEGA_EX, zeros, eps * k_mean[:, None], zeros, eps * c_mean[:, None], k_mean, c_mean)
    runup = RunUp(150.0, 350.0, 400.0)
    ours = ttmm_run_up(line, law, runup)
    theirs = ttmm_run_up(line, Excitation(eps=eps, omega_ex=OMEGA_EX), runup)
    assert ours.n_steps == theirs.n_steps
    assert np.max(np.abs(ours.envelope - theirs.envelope)) < 1e-12 * np.max(theirs.envelope)
