"""Small models shared by several test modules."""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from antiresonance.analysis.linear.modes import modes
from antiresonance.models.shaft_line import AddedMass, Segment, ShaftLine, StationBearing, Unbalance, discretise
from antiresonance.models.system import RotorSystem, Station

E, RHO = 2.1e11, 7850.0


def bearing(station, k=5e7, cross=1e7, c=2e4, speed_dependent=True):
    rows = [[0.0, k, cross, -cross, 0.6 * k, c, 1e3, 1e3, 1.5 * c]]
    if speed_dependent:
        rows.append([1000.0, 1.6 * k, 3 * cross, -2 * cross, 0.8 * k, 1.5 * c, 2e3, 2e3, 2 * c])
    return StationBearing.from_rows(station, rows, extrapolate="hold")


def make_rotor(gyroscopic=True, speed_dependent=True, cross=1e7):
    """8 segments, a disc at mid-span, two cross-coupled bearings (the TM/assembled cross-check rotor)."""
    segments, names = discretise([Segment(1.0, 0.1, youngs_modulus=E, density=RHO)] * 2, ["left", "mid", "right"],
                                 [4, 4])
    return ShaftLine(segments, names, (AddedMass("mid", 50.0, 2.0, 1.0),),
                     (bearing("left", cross=cross, speed_dependent=speed_dependent),
                      bearing("right", cross=cross, speed_dependent=speed_dependent)),
                     (Unbalance("mid", 1e-3),), gyroscopic=gyroscopic)



def two_dof(c1=0.002, c2=0.1) -> RotorSystem:
    """Two unit masses on springs k1 = 1, k2 = 3 coupled by a spring κ = 0.5 whose stiffness is modulated
    (the textbook system of Dohnal 2008, Acta Mech. 196, with modal damping distinct)."""
    coupling = 0.5 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    return RotorSystem(np.eye(2), np.diag([1.0, 3.0]), np.diag([c1, c2]), coupling, np.zeros((2, 2)),
                       np.zeros(2, complex), (Station("x", 0, 1),))


def ross_tutorial(divisions=1, damping=300.0, cross_per_speed=0.0):
    """The ROSS tutorial rotor of examples/ross_tutorial.toml with each 0.25 m element in ``divisions`` segments
    (1: the issue's 7-station line); ``cross_per_speed`` adds a destabilising cross-coupled bearing stiffness
    k_yz = −k_zy = c·Ω (N/m per rad/s), tabulated at 0 and 2000 rad/s (exact under linear interpolation)."""
    names = ["bearing_left", "node1", "disk1", "node3", "disk2", "node5", "bearing_right"]
    segments, stations = discretise([Segment(0.25, 0.05, youngs_modulus=2.11e11, density=7810.0)] * 6, names,
                                    [divisions] * 6)
    disks = (AddedMass("disk1", 32.58972765, 0.32956362, 0.17808928),
             AddedMass("disk2", 51.52526111, 0.80508220, 0.42358058))
    rows = [[speed, 0.8e6, cross_per_speed * speed, -cross_per_speed * speed, 1.0e6, damping, 0.0, 0.0, damping]
            for speed in (0.0, 2000.0)]
    bearings = tuple(StationBearing.from_rows(station, rows) for station in ("bearing_left", "bearing_right"))
    return ShaftLine(segments, stations, disks, bearings, (Unbalance("disk2", 1e-4),))


def chain(n=12) -> RotorSystem:
    """n unit masses in a fixed-fixed chain of unit springs, Rayleigh damping, the first spring modulated."""
    stiffness = np.zeros((n, n))
    for i in range(n - 1):
        stiffness[i:i + 2, i:i + 2] += np.array([[1.0, -1.0], [-1.0, 1.0]])
    stiffness[0, 0] += 1.0
    stiffness[-1, -1] += 1.0
    modulated = np.zeros((n, n))
    modulated[0, 0] = 2.0
    return RotorSystem(np.eye(n), stiffness, 0.002 * np.eye(n) + 0.02 * stiffness, modulated, np.zeros((n, n)),
                       np.zeros(n, complex), (Station("a", 0, 1),))


ALPHA = 1.0e4  # cross-coupled stiffness per rad/s, N·s/m: k_yz = −k_zy = α Ω (a film's follower force)


def whirl_line(alpha=ALPHA) -> ShaftLine:
    """A disc at mid-span of a 2 m shaft on two bearings whose cross-coupled stiffness grows with speed
    (k_yz = −k_zy = α Ω, direct stiffness 1e7 N/m, damping 2e4 N·s/m): stable at low speed, its forward mode
    is driven unstable above the onset speed of :func:`onset` (no gyroscopics, so only the bearings change)."""
    segments, names = discretise([Segment(1.0, 0.1, youngs_modulus=E, density=RHO)] * 2, ["left", "mid", "right"],
                                 [2, 2])
    rows = [[w, 1e7, alpha * w, -alpha * w, 1e7, 2e4, 0.0, 0.0, 2e4] for w in (0.0, 2000.0)]
    return ShaftLine(segments, names, (AddedMass("mid", 100.0, 2.0, 1.0),),
                     tuple(StationBearing.from_rows(s, rows) for s in ("left", "right")),
                     (Unbalance("mid", 1e-4),), gyroscopic=False)


def largest_real_part(line: ShaftLine, speed: float) -> complex:
    lam = modes(line.system(speed)).eigenvalues
    return lam[np.argmax(lam.real)]


def onset(line: ShaftLine) -> float:
    """The speed where the largest eigenvalue real part crosses zero (the eigenvalue verdict)."""
    return brentq(lambda w: largest_real_part(line, w).real, 1.0, 2000.0, xtol=1e-6)
