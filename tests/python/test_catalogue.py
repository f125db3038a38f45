"""The law catalogue: the binding lists exactly what the C library ships, and every law is reachable."""
from __future__ import annotations

import pytest

import epcontact as ec
from conftest import LAW_NAMES, STEEL, make_law


def test_catalogue_equals_the_c_library(clib):
    assert [tuple(info) for info in ec.laws()] == clib.law_infos()
    assert ec.law_names() == tuple(LAW_NAMES)
    assert len(LAW_NAMES) >= 2 and {"hertz", "thornton"} <= set(LAW_NAMES)


def test_every_law_is_reachable_by_name_and_id(law_name, clib):
    law = make_law(law_name)
    assert law.name == law_name
    assert law.id == clib.law_from_name(law_name)
    by_id = ec.Law(law.id, STEEL)
    assert by_id.name == law_name and by_id.state_size == law.state_size
    reference = clib.law(law.id, STEEL.as_tuple())
    assert law.state_size == reference.state_size
    assert list(law.state_slot_names) == reference.slot_names()
    assert law.state_size == next(i for i in ec.laws() if i.name == law_name).state_size
    assert law.parameter_names == ()  or all(isinstance(n, str) and n for n in law.parameter_names)
    contact = ec.Contact(law, 1e-3)
    assert contact.update(1e-7).force > 0
    assert contact.state.shape == (law.state_size,)


def test_effective_radius_and_mass():
    assert ec.effective_radius(2.0, 2.0) == 1.0
    assert ec.effective_radius(1e-3, 3e-3) == pytest.approx(0.75e-3, rel=1e-15)
    assert ec.effective_mass(3.0, 6.0) == pytest.approx(2.0, rel=1e-15)
