"""ROSS 3.1's back-to-back compressor and a damped rotor, saved by ``Rotor.save``: fixtures of ``convert`` (issue 23).

Run with ROSS 3.x (Python 3.13)::

    python benchmarks/ross_compressor.py tests/validation/data

It writes

* ``ross31_compressor.toml``: ``ross.compressor_example()`` saved with ``Rotor.save`` (91 Timoshenko shaft
  elements on 55 nodes, 36 of them sleeves sharing a node with the shaft, 7 disks, 2 speed-dependent bearings
  and 12 speed-dependent seals, tables over ``speed`` with ``interpolation = "pchip"``);
* ``ross31_damped.toml``: the tapered rotor of ``ross_fixtures.py`` with rotor-level proportional damping
  (``alpha = 1.5``, ``beta = 2e-5``), as ROSS 3.1 writes it (the keys under ``[parameters]``);
* ``ross31_compressor_reference.json``: ROSS's lateral modes of the compressor (``Rotor.run_modal``, damped
  frequency ``wd`` rad/s and log decrement) at three speeds, and its 1× critical speeds
  (``Rotor.run_critical_speed``, every mode, axial and torsional ones included), with the ROSS version and this command as provenance.

A mode is lateral when at least 99 % of its eigenvector's squared magnitude lies in the x, y, α, β dofs (ROSS
orders a node's six dofs x, y, z, α, β, θ); ROSS's axial and torsional modes are left out.
"""

import json
import sys
from pathlib import Path

import numpy as np
import ross as rs

SPEEDS = (500.0, 800.0, 1100.0)  # rad/s, inside every bearing and seal table of the compressor (418.9-1151.9)
COUNT = 12  # lateral modes kept per speed
CRITICAL_RTOL = 1e-6  # Newton tolerance of run_critical_speed (ROSS's default 0.005 is looser than the check)


def lateral_modes(rotor, speed, count=COUNT):
    modal = rotor.run_modal(speed, num_modes=4 * count + 16)
    ndof = rotor.ndof
    wd, log_dec = np.asarray(modal.wd), np.asarray(modal.log_dec)
    assert np.allclose(np.asarray(modal.evalues)[:wd.size].imag, wd)  # wd, log_dec: the first evalues' columns
    vectors = np.asarray(modal.evectors)[:ndof, :wd.size]
    energy = np.abs(vectors) ** 2
    lateral = np.zeros(ndof, dtype=bool)
    for offset in (0, 1, 3, 4):
        lateral[offset::6] = True
    fraction = energy[lateral].sum(axis=0) / energy.sum(axis=0)
    keep = (fraction > 0.99) & (wd > 1.0)
    order = np.argsort(wd[keep])[:count]
    return wd[keep][order], log_dec[keep][order]


def damped_rotor():
    sys.path.insert(0, str(Path(__file__).parent))
    from ross_fixtures import tapered_rotor

    plain = tapered_rotor()
    return rs.Rotor(plain.shaft_elements, plain.disk_elements, plain.bearing_elements, alpha=1.5, beta=2e-5)


if __name__ == "__main__":
    out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    rotor = rs.compressor_example()
    rotor.save(out / "ross31_compressor.toml")
    damped_rotor().save(out / "ross31_damped.toml")
    reference = {"source": f"benchmarks/ross_compressor.py with ROSS {rs.__version__} (Python "
                           f"{sys.version.split()[0]}): ross.compressor_example() saved as ross31_compressor.toml; "
                           "Rotor.run_modal(speed) lateral modes (>= 99 % of |eigenvector|^2 in x, y, alpha, beta), "
                           "wd rad/s and log_dec; Rotor.run_critical_speed(num_modes=24, rtol=1e-6) 1x critical "
                           "speeds wn, wd (rad/s) and log_dec, ROSS's i-th mode by frequency order, axial and "
                           "torsional modes included",
                 "ross_version": rs.__version__, "mass_kg": float(rotor.m), "speeds_rad_s": {}}
    for speed in SPEEDS:
        wd, log_dec = lateral_modes(rotor, speed)
        reference["speeds_rad_s"][f"{speed:g}"] = {"wd_rad_s": np.round(wd, 5).tolist(),
                                                    "log_dec": np.round(log_dec, 6).tolist()}
        print(f"speed {speed}: wd = {np.round(wd, 3).tolist()}\n  log_dec = {np.round(log_dec, 5).tolist()}")
    critical = rotor.run_critical_speed(num_modes=24, rtol=CRITICAL_RTOL)
    values = {key: getattr(critical, key) for key in ("wn", "wd", "log_dec")}
    values = {key: np.asarray(value() if callable(value) else value) for key, value in values.items()}
    reference["critical_speeds"] = {"wn_rad_s": np.round(values["wn"], 5).tolist(),
                                    "wd_rad_s": np.round(values["wd"], 5).tolist(),
                                    "log_dec": np.round(values["log_dec"], 6).tolist()}
    print("critical speeds:", reference["critical_speeds"])
    (out / "ross31_compressor_reference.json").write_text(json.dumps(reference, indent=1) + "\n")
