"""Bit-identity with the C library: the same inputs through the binding and through ctypes on the CMake build's
libepcontact.so give the same bits (forces, stiffnesses, contact radii, branches, states, scales, impacts)."""
from __future__ import annotations

import numpy as np
import pytest

import epcontact as ec
from conftest import LAW_NAMES, MCC, RADIUS, STEEL, bits, yield_overlap

PAIRS = [("flat", STEEL, None), ("sphere", STEEL, MCC)]


def _laws(clib, name, material1, material2, **kw):
    law = ec.Law(name, material1, material2, **kw)
    c_law = clib.law(law.id, material1.as_tuple(), material2.as_tuple() if material2 else None,
                     kw.get("yield_pressure_factor", 0.0))
    return law, c_law


@pytest.mark.parametrize("law_name", LAW_NAMES)
@pytest.mark.parametrize("body, m1, m2", PAIRS, ids=[p[0] for p in PAIRS])
def test_contact_path_is_bit_identical(clib, law_name, body, m1, m2):
    law, c_law = _laws(clib, law_name, m1, m2)
    contact, c_contact = ec.Contact(law, RADIUS), c_law.contact(RADIUS)
    path = np.random.default_rng(7).uniform(-3, 40, 400) * yield_overlap(law)
    for d in path:
        got, want = contact.update(d), c_contact.update(d)
        assert np.array_equal(bits(got[:3]), bits(want[:3])) and int(got.branch) == want[3]
        assert np.array_equal(bits(contact.state), bits(c_contact.get_state()))


@pytest.mark.parametrize("law_name", LAW_NAMES)
@pytest.mark.parametrize("body, m1, m2", PAIRS, ids=[p[0] for p in PAIRS])
def test_batch_is_bit_identical(clib, law_name, body, m1, m2):
    law, c_law = _laws(clib, law_name, m1, m2, yield_pressure_factor=1.8)
    n = 5000
    rng = np.random.default_rng(11)
    radius = rng.uniform(0.5, 2.0, n) * RADIUS
    state, c_state = law.new_state(n), law.new_state(n)
    outs = [np.empty(n), np.empty(n), np.empty(n), np.empty(n, np.int32)]
    c_outs = [np.empty(n), np.empty(n), np.empty(n), np.empty(n, np.int32)]
    for step in range(8):
        overlap = rng.uniform(-2, 30, n) * yield_overlap(law)
        law.batch_update(overlap, radius, state, outs[0], stiffness=outs[1], contact_radius=outs[2], branch=outs[3])
        c_law.batch_update(overlap, radius, c_state, *c_outs)
        for got, want in zip(outs[:3], c_outs[:3]):
            assert np.array_equal(bits(got), bits(want))
        assert np.array_equal(outs[3], c_outs[3])
        assert np.array_equal(bits(state), bits(c_state))


@pytest.mark.parametrize("law_name", LAW_NAMES)
def test_scales_and_impacts_are_bit_identical(clib, law_name):
    for m1, m2 in [(STEEL, None), (MCC, STEEL)]:
        law, c_law = _laws(clib, law_name, m1, m2)
        for r in (1e-5, RADIUS):
            assert np.array_equal(bits(law.scales(r)), bits(c_law.scales(r)))
        for v, dt in [(0.05, 0.0), (1.0, 0.0), (3.0, 1e-8)]:
            got, want = law.normal_impact(RADIUS, 4e-3, v, dt), c_law.normal_impact(RADIUS, 4e-3, v, dt)
            assert np.array_equal(bits(got[:5]), bits(want[:5])) and got.steps == want[5]


def test_pair_helpers_are_bit_identical(clib):
    for a, b in [(1e-3, 3e-3), (0.7, 0.2)]:
        assert bits([ec.effective_radius(a, b)])[0] == bits([clib.effective_radius(a, b)])[0]
        assert bits([ec.effective_mass(a, b)])[0] == bits([clib.effective_mass(a, b)])[0]
