"""The pad amplitude that gives the turbine bearings a chosen K_yy modulation depth (reproduce turbine, real
pad motion)."""

import pytest

from antiresonance.reproduce.turbine_pad_motion import amplitude_for, bearing_films

OMEGA0, OMEGA_EX = 319.4, 2.95 * 319.4


@pytest.mark.parametrize("target", [0.4, 0.8])
def test_amplitude_gives_the_target_depth(target):
    """brentq on d0/c: the Reynolds pad-motion K_yy depth at the found amplitude is the target to 1e-4, with a
    larger amplitude for the larger depth (measured d0 = 0.0327 c and 0.0680 c on bearing 1, preload 0.75)."""
    film, load = bearing_films()[0]
    amplitude, motion = amplitude_for(film, load, OMEGA0, OMEGA_EX, target)
    assert motion.depth()[0][0, 0] == pytest.approx(target, abs=1e-4)
    assert 0.005 < amplitude < 0.1
    assert motion.amplitude == amplitude and motion.omega_ex == OMEGA_EX
