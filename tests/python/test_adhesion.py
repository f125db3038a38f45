"""Adhesion (JKR) through the binding: against the JKR parametric form and against the C library (ctypes)."""
from __future__ import annotations

import math

import numpy as np
import pytest

import epcontact as ec
from conftest import bits, hertz_modulus, same_error

SOFT = ec.Material(1e8, 0.3, 3e6)
GAMMA = 0.2  # J/m² of each surface: work of adhesion w = 2Γ


def _jkr(a, E, w, R):
    """JKR 1971 in parametric form: (overlap, force) at contact radius a."""
    return a * a / R - math.sqrt(2 * math.pi * w * a / E), 4 * E * a ** 3 / (3 * R) - math.sqrt(8 * math.pi * w * E * a ** 3)


def test_pull_off_is_three_halves_pi_w_r():
    R, E, w = 10e-6, hertz_modulus(SOFT), 2 * GAMMA
    law = ec.Law("hertz", SOFT, effects="adhesion", surface_energy=GAMMA)
    assert law.effects == ec.Effect.ADHESION == 8
    contact = ec.Contact(law, R)
    contact.update(0.05 * R)
    a_c = (9 * math.pi * w * R * R / (8 * E)) ** (1 / 3)
    overlap, force = _jkr(a_c, E, w, R)
    assert force == pytest.approx(-1.5 * math.pi * w * R, rel=1e-12)
    assert contact.update(overlap).force == pytest.approx(-1.5 * math.pi * w * R, rel=1e-10)
    assert contact.update(-R).force == 0.0  # pulled off


def test_handle_and_batch_match_the_c_library_bit_for_bit(clib):
    R = 10e-6
    law = ec.Law("thornton", SOFT, effects=("adhesion",), surface_energy=GAMMA)
    c_law = clib.law(law.id, SOFT.as_tuple(), effects=8, surface_energy=GAMMA)
    path = np.array([1e-8, 3e-7, 1e-7, -2e-8, 2e-7, 6e-7, -1e-7])
    state = np.zeros((1, law.state_size))
    c_state = np.zeros((1, law.state_size))
    for d in path:
        force = law.batch_update(np.array([d]), R, state)
        c_force = np.zeros(1)
        c_law.batch_update(np.array([d]), np.array([R]), c_state, c_force)
        assert (bits(force) == bits(c_force)).all()
        assert (bits(state) == bits(c_state)).all()


@pytest.mark.parametrize("bad", [-1.0, 0.0, math.nan, math.inf])
def test_bad_surface_energy_is_the_library_s_error(clib, bad):
    same_error(lambda: ec.Law("hertz", SOFT, effects="adhesion", surface_energy=bad),
               lambda: clib.law(1, SOFT.as_tuple(), effects=8, surface_energy=bad))


def test_surface_energy_without_the_adhesion_effect_is_an_error(clib):
    # Not silently ignored: the library refuses it, naming the parameter and its value, on every path.
    with pytest.raises(ec.InvalidArgument, match=r"surface_energy = 0\.5: given without the adhesion effect"):
        ec.Law("thornton", SOFT, surface_energy=0.5)
    with pytest.raises(ec.InvalidArgument, match=r"surface_energy = 0\.5: given without"):
        ec.Law("hertz", SOFT, effects=("damping",), restitution=0.5, surface_energy=0.5)
    same_error(lambda: ec.Law("hertz", SOFT, surface_energy=GAMMA),
               lambda: clib.law(1, SOFT.as_tuple(), effects=0, surface_energy=GAMMA))
    assert ec.Law("hertz", SOFT, surface_energy=0.0).effects == 0  # 0 = none, as the C default
