r"""Probes: what a proximity probe at a station reads of the steady unbalance orbit.

A probe is a station and an orientation, as ROSS's ``Probe(node, angle)``.  The orientation is an angle θ from
+y (vertical, up) towards +z (horizontal), the frame of :mod:`antiresonance.bearings.frames`; a probe at θ reads
the 0-pk amplitude of the projection of the orbit on its axis,

.. math:: A_\theta(\Omega) = \bigl|\hat y(\Omega)\cos\theta + \hat z(\Omega)\sin\theta\bigr|,

so θ = 0 is the vertical reading ``<station>_y`` and θ = 90° the horizontal one ``<station>_z``.  The orientation
``major`` reads the orbit's major semi-axis ``<station>_r``, the largest reading any orientation gives (it merges
a split critical's two peaks where one direction carries each).  The default probes of a station are its y, z
and major readings (:data:`DEFAULT_ORIENTATIONS`).

Text form (``--probes``): ``STATION`` (its default probes) or ``STATION:ORIENTATION``, ORIENTATION one of
``y``/``vertical``, ``z``/``horizontal``, ``r``/``major``, or an angle in degrees (``45``, ``45deg``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...errors import InputError
from .response import ellipse_axes

NAMED = {"y": 0.0, "vertical": 0.0, "z": 90.0, "horizontal": 90.0, "r": None, "major": None}
DEFAULT_ORIENTATIONS = (0.0, 90.0, None)


@dataclass(frozen=True)
class Probe:
    """A probe at ``station`` at ``angle_deg`` from +y towards +z; ``None``: the orbit's major semi-axis."""

    station: str
    angle_deg: float | None

    @property
    def name(self) -> str:
        """``<station>_y``, ``_z``, ``_r`` for the vertical, horizontal and major readings, else ``_<θ>deg``."""
        suffix = {0.0: "y", 90.0: "z", None: "r"}.get(self.angle_deg)
        return f"{self.station}_{suffix or f'{self.angle_deg:g}deg'}"

    @property
    def orientation(self) -> str | float:
        """``"major"`` or the angle in degrees (the JSON form)."""
        return "major" if self.angle_deg is None else self.angle_deg

    def phasor(self, station_names, phasors: np.ndarray) -> np.ndarray:
        """The complex reading ŷ cos θ + ẑ sin θ (module docstring) from station phasors (…, station, y|z), m; a
        major-semi-axis probe has none (its reading has no phase)."""
        if self.angle_deg is None:
            raise ValueError(f"{self.name}: the orbit's major semi-axis has no phase")
        s = list(station_names).index(self.station)
        theta = math.radians(self.angle_deg)
        return phasors[..., s, 0] * math.cos(theta) + phasors[..., s, 1] * math.sin(theta)

    def reading(self, station_names, phasors: np.ndarray) -> np.ndarray:
        """The probe's 0-pk amplitude (module docstring) from station phasors (…, station, y|z), m."""
        if self.angle_deg is None:
            s = list(station_names).index(self.station)
            return ellipse_axes(phasors[..., s, 0], phasors[..., s, 1])[0]
        return np.abs(self.phasor(station_names, phasors))


def default_probes(station_names) -> list[Probe]:
    """Each station's vertical, horizontal and major-semi-axis probes."""
    return [Probe(name, angle) for name in station_names for angle in DEFAULT_ORIENTATIONS]


def parse_probes(text: str, station_names, key: str = "--probes") -> list[Probe]:
    """The probes of a comma-separated ``text`` (module docstring), each station one of ``station_names``."""
    probes = []
    for item in (part.strip() for part in text.split(",")):
        station, _, orientation = item.partition(":")
        if station not in station_names:
            raise InputError(key, item, "expected STATION or STATION:ORIENTATION with STATION one of the output "
                                        f"stations {', '.join(station_names)}")
        if not orientation:
            probes += [Probe(station, angle) for angle in DEFAULT_ORIENTATIONS]
            continue
        word = orientation.strip().lower()
        if word in NAMED:
            probes.append(Probe(station, NAMED[word]))
            continue
        number = word.removesuffix("deg").removesuffix("°").strip()
        try:
            angle = float(number)
        except ValueError:
            angle = math.nan
        if not (math.isfinite(angle) and -360.0 <= angle <= 360.0):
            raise InputError(key, item, "ORIENTATION: y/vertical, z/horizontal, r/major, or an angle in degrees "
                                        "from +y towards +z in [-360, 360]")
        probes.append(Probe(station, angle % 180.0))  # a probe reads the same at θ and θ + 180°
    return list(dict.fromkeys(probes))


def probe_curves(probes, station_names, phasors: np.ndarray) -> dict[str, np.ndarray]:
    """probe name → reading (…,) from station phasors (…, station, y|z), m."""
    return {probe.name: probe.reading(station_names, phasors) for probe in probes}
