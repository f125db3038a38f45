"""The per-contact handle against closed forms of docs/physics.md (independent of the library's code)."""
from __future__ import annotations

import gc
import math

import numpy as np
import pytest

import epcontact as ec
from conftest import MCC, RADIUS, STEEL, default_yield_pressure, hertz_modulus, make_law


@pytest.mark.parametrize("delta", [1e-9, 3.7e-7, 2e-6, 1e-5])
def test_hertz_sphere_on_flat(delta):
    law = ec.Law("hertz", STEEL)
    e_star = hertz_modulus(STEEL)
    r = ec.Contact(law, RADIUS).update(delta)
    assert r.force == pytest.approx(4 / 3 * e_star * math.sqrt(RADIUS) * delta ** 1.5, rel=1e-14)
    assert r.stiffness == pytest.approx(2 * e_star * math.sqrt(RADIUS * delta), rel=1e-14)
    assert r.contact_radius == pytest.approx(math.sqrt(RADIUS * delta), rel=1e-14)
    assert r.branch == ec.Branch.ELASTIC


def test_hertz_two_spheres():
    r1, r2 = 2e-3, 6e-3
    law = ec.Law("hertz", STEEL, MCC)
    assert law.second_body == "sphere"
    r_star = r1 * r2 / (r1 + r2)
    delta = 1e-6
    force = ec.Contact(law, ec.effective_radius(r1, r2)).update(delta).force
    assert force == pytest.approx(4 / 3 * hertz_modulus(STEEL, MCC) * math.sqrt(r_star) * delta ** 1.5, rel=1e-14)


def test_second_body_sphere_reuses_material1():
    law = ec.Law("hertz", STEEL, second_body="sphere")
    assert law.scales(RADIUS).effective_modulus == pytest.approx(hertz_modulus(STEEL, STEEL), rel=1e-15)


def test_separation_gives_no_force(law_name):
    contact = ec.Contact(make_law(law_name), RADIUS)
    for delta in (0.0, -1e-6):
        r = contact.update(delta)
        assert (r.force, r.branch) == (0.0, ec.Branch.SEPARATED)


def test_thornton_yield_plastic_and_unloading():
    law = ec.Law("thornton", STEEL)
    e_star, p_y = hertz_modulus(STEEL), default_yield_pressure(STEEL)
    d_y = RADIUS * (math.pi * p_y / (2 * e_star)) ** 2
    k = 4 / 3 * e_star * math.sqrt(RADIUS)
    f_y = k * d_y ** 1.5
    s = law.scales(RADIUS)
    assert (s.effective_modulus, s.yield_pressure, s.yield_overlap, s.yield_force) == pytest.approx(
        (e_star, p_y, d_y, f_y), rel=1e-13)

    contact = ec.Contact(law, RADIUS)
    assert contact.update(0.5 * d_y).branch == ec.Branch.ELASTIC
    d_max = 3 * d_y
    r = contact.update(d_max)
    f_max = f_y + math.pi * p_y * RADIUS * (d_max - d_y)
    assert r.branch == ec.Branch.PLASTIC
    assert r.force == pytest.approx(f_max, rel=1e-13)
    assert r.stiffness == pytest.approx(math.pi * p_y * RADIUS, rel=1e-13)
    assert contact.state == pytest.approx([d_max, f_max], rel=1e-13)
    assert law.state_slot_names == ("max_overlap_m", "max_force_N")

    # Unloading on Hertz with R_un = R* k δ_max^{3/2} / F_max, from δ_min = δ_max − (F_max/k_un)^{2/3} (Rathbone et al. 2015, Eq. 3).
    r_un = RADIUS * k * d_max ** 1.5 / f_max
    k_un = 4 / 3 * e_star * math.sqrt(r_un)
    d_min = d_max - (f_max / k_un) ** (2 / 3)
    for delta in (2.5 * d_y, 2 * d_y, 0.5 * (d_min + d_max)):
        r = contact.update(delta)
        assert r.branch == ec.Branch.UNLOADING
        assert r.force == pytest.approx(k_un * (delta - d_min) ** 1.5, rel=1e-12)
    assert contact.update(0.999 * d_min).branch == ec.Branch.SEPARATED
    assert contact.state == pytest.approx([d_max, f_max], rel=1e-13)  # unloading keeps the history
    # Past the old maximum the plastic line resumes.
    assert contact.update(4 * d_y).force == pytest.approx(f_y + math.pi * p_y * RADIUS * 3 * d_y, rel=1e-13)


def _thornton_oracle(law, radius, mass, velocity):
    """Restitution and δ_max of a Thornton impact, by energy balance (docs/physics.md "thornton", derived):
    x = (δ_max−δ_y)/δ_y solves (V/V_y)² = 1 + 2.5x + (15/8)x², and e² = (1+1.5x)² / (√(1+x) (V/V_y)²), with the
    yield velocity from ½ m V_y² = ∫0^δy k δ^{3/2} dδ = (2/5) F_y δ_y."""
    s = law.scales(radius)
    v_y = math.sqrt(2 * (0.4 * s.yield_force * s.yield_overlap) / mass)
    q = (velocity / v_y) ** 2
    x = (-2.5 + math.sqrt(2.5 ** 2 - 4 * 15 / 8 * (1 - q))) / (2 * 15 / 8)
    e = math.sqrt((1 + 1.5 * x) ** 2 / (math.sqrt(1 + x) * q))
    return e, s.yield_overlap * (1 + x)


@pytest.mark.parametrize("material,radius,density", [(STEEL, 5e-3, 7850.0), (MCC, 50e-6, 1560.0)])
@pytest.mark.parametrize("velocity", [0.2, 1.0, 5.0])
def test_thornton_impact_against_energy_balance(material, radius, density, velocity):
    law = ec.Law("thornton", material)
    mass = density * 4 / 3 * math.pi * radius ** 3
    result = law.normal_impact(radius, mass, velocity)
    e, d_max = _thornton_oracle(law, radius, mass, velocity)
    assert result.restitution == pytest.approx(e, rel=2e-3)
    assert result.max_overlap == pytest.approx(d_max, rel=1e-3)
    assert result.steps > 100 and result.time_step > 0 and result.contact_time > 0


def test_hertz_impact_is_elastic():
    law = ec.Law("hertz", STEEL)
    mass = 7850 * 4 / 3 * math.pi * RADIUS ** 3
    assert law.normal_impact(RADIUS, mass, 1.0).restitution == pytest.approx(1.0, abs=1e-3)


def test_state_round_trip_and_reset(law_name):
    law = make_law(law_name)
    contact = ec.Contact(law, RADIUS)
    contact.update(5 * law.scales(RADIUS).yield_overlap or 1e-6)
    saved = contact.state
    other = ec.Contact(law, RADIUS)
    other.state = saved
    assert np.array_equal(other.state, saved)
    d = 2e-7
    assert other.update(d) == contact.update(d)
    contact.reset()
    assert contact.branch == ec.Branch.SEPARATED
    assert np.array_equal(contact.state, np.zeros(law.state_size))


def test_contact_keeps_its_law_alive():
    contact = ec.Contact(ec.Law("thornton", STEEL), RADIUS)
    gc.collect()
    assert contact.update(1e-6).force > 0
    assert contact.law.name == "thornton"


def test_private_contact_handle_keeps_its_law_alive():
    from epcontact import _core

    handle = _core.Contact(_core.Law(2, _core.BODY_RIGID_FLAT, STEEL.as_tuple(), (0, 0, 0), 0.0, []), RADIUS, 0.0)
    gc.collect()
    assert handle.update(1e-6)[0] > 0
