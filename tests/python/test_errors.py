"""Every status code of the C library becomes the right exception, carrying the library's own message, and a
rejected call leaves state and outputs untouched. The C library called through ctypes gives the expected
(status, message) for the same inputs."""
from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import epcontact as ec
from epcontact import _core
from c_reference import CError
from conftest import EXPECTED_CLASS, LAW_NAMES, RADIUS, STEEL, same_error as _same_error, yield_overlap

NAN, INF = math.nan, math.inf

def test_hierarchy_covers_every_status_code():
    for status, cls in EXPECTED_CLASS.items():
        err = ec.errors.from_status(status, "detail")
        assert type(err) is cls and isinstance(err, ec.EpcError)
        assert err.status == status and str(err) == "detail"
        assert err.status_name == _core.status_string(status)
        again = pickle.loads(pickle.dumps(err))
        assert type(again) is cls and again.status == status and str(again) == "detail"
    assert issubclass(ec.InvalidArgument, ValueError) and issubclass(ec.OverlapRange, ValueError)
    assert issubclass(ec.UnknownLaw, LookupError) and issubclass(ec.NoConvergence, RuntimeError)
    unknown = ec.errors.from_status(-1234, "odd")
    assert type(unknown) is ec.EpcError and unknown.status == -1234


def _material(**change):
    m = dict(youngs_modulus=STEEL.youngs_modulus, poisson_ratio=STEEL.poisson_ratio, yield_stress=STEEL.yield_stress)
    m.update(change)
    return ec.Material(**m)


BAD_CONFIGS = [
    ("E negative", dict(material1=_material(youngs_modulus=-1.0)), "material1.youngs_modulus = -1"),
    ("E zero", dict(material1=_material(youngs_modulus=0.0)), "material1.youngs_modulus = 0"),
    ("E NaN", dict(material1=_material(youngs_modulus=NAN)), "material1.youngs_modulus = nan"),
    ("E Inf", dict(material1=_material(youngs_modulus=INF)), "material1.youngs_modulus = inf"),
    ("nu 0.5", dict(material1=_material(poisson_ratio=0.5)), "material1.poisson_ratio = 0.5"),
    ("nu negative", dict(material1=_material(poisson_ratio=-0.1)), "material1.poisson_ratio = -0.1"),
    ("nu NaN", dict(material1=_material(poisson_ratio=NAN)), "material1.poisson_ratio = nan"),
    ("sigma_y Inf", dict(material1=_material(yield_stress=INF)), "material1.yield_stress = inf"),
    ("material2 E", dict(material2=_material(youngs_modulus=-5.0)), "material2.youngs_modulus = -5"),
    ("A_y too large", dict(yield_pressure_factor=11.0), "yield_pressure_factor = 11"),
    ("A_y NaN", dict(yield_pressure_factor=NAN), "yield_pressure_factor = nan"),
    ("nine parameters", dict(parameters=[1.0] * 9), "parameter_count = 9"),
    ("parameter NaN", dict(parameters=[NAN]), None),
]


@pytest.mark.parametrize("law_name", LAW_NAMES)
@pytest.mark.parametrize("label, change, fragment", BAD_CONFIGS, ids=[c[0] for c in BAD_CONFIGS])
def test_bad_law_config(clib, law_name, label, change, fragment):
    args = dict(material1=STEEL, material2=None, yield_pressure_factor=0.0, parameters=[])
    args.update(change)
    law_id = ec.Law(law_name, STEEL).id
    m2 = args["material2"]

    def c_call():
        clib.law(law_id, args["material1"].as_tuple(), m2.as_tuple() if m2 else None,
                 args["yield_pressure_factor"], args["parameters"])

    def py_call():
        ec.Law(law_name, args["material1"], m2, yield_pressure_factor=args["yield_pressure_factor"],
               parameters=args["parameters"])

    try:
        c_call()
    except CError:
        err = _same_error(py_call, c_call)
        if fragment:
            assert fragment in str(err)
    else:  # a law that accepts this (e.g. takes parameters): the binding must accept it too
        py_call()


@pytest.mark.parametrize("law_name", LAW_NAMES)
def test_yield_stress_zero_or_negative(clib, law_name):
    # A negative σ_y is always wrong; σ_y = 0 is wrong for laws that need it (the library decides which).
    law_id = ec.Law(law_name, STEEL).id
    for sigma in (0.0, -1.0):
        try:
            clib.law(law_id, _material(yield_stress=sigma).as_tuple())
        except CError:
            err = _same_error(lambda: ec.Law(law_name, _material(yield_stress=sigma)),
                              lambda: clib.law(law_id, _material(yield_stress=sigma).as_tuple()))
            assert "yield_stress" in str(err)
        else:
            assert sigma == 0.0, "a negative yield stress must be rejected"
            ec.Law(law_name, _material(yield_stress=sigma))


def test_unknown_law(clib):
    _same_error(lambda: ec.Law("rathbone-2099", STEEL), lambda: clib.law_from_name("rathbone-2099"))
    _same_error(lambda: ec.Law(999, STEEL), lambda: clib.law(999, STEEL.as_tuple()))
    assert "rathbone-2099" in str(pytest.raises(ec.UnknownLaw, ec.Law, "rathbone-2099", STEEL).value)


def test_unsupported_effects_and_bad_second_body(clib):
    _same_error(lambda: _core.Law(2, _core.BODY_RIGID_FLAT, STEEL.as_tuple(), (0, 0, 0), 0.0, [], 64),
                lambda: clib.law(2, STEEL.as_tuple(), effects=64))
    _same_error(lambda: _core.Law(2, 7, STEEL.as_tuple(), STEEL.as_tuple(), 0.0, []),
                lambda: clib.law(2, STEEL.as_tuple(), STEEL.as_tuple(), second_body=7))
    with pytest.raises(ValueError, match="second_body = 'wall'"):
        ec.Law("thornton", STEEL, second_body="wall")


@pytest.mark.parametrize("law_name", LAW_NAMES)
def test_bad_contact_arguments(clib, law_name):
    law = ec.Law(law_name, STEEL)
    c_law = clib.law(law.id, STEEL.as_tuple())
    for radius, mass in [(0.0, 0.0), (-1e-3, 0.0), (NAN, 0.0), (INF, 0.0), (RADIUS, -1.0), (RADIUS, NAN)]:
        _same_error(lambda: ec.Contact(law, radius, mass), lambda: c_law.contact(radius, mass))
    for r in (0.0, NAN):
        _same_error(lambda: law.scales(r), lambda: c_law.scales(r))
    _same_error(lambda: ec.effective_radius(1.0, -2.0), lambda: clib.effective_radius(1.0, -2.0))
    _same_error(lambda: ec.effective_mass(NAN, 1.0), lambda: clib.effective_mass(NAN, 1.0))


@pytest.mark.parametrize("law_name", LAW_NAMES)
def test_rejected_update_leaves_the_contact_untouched(clib, law_name):
    law = ec.Law(law_name, STEEL)
    c_law = clib.law(law.id, STEEL.as_tuple())
    contact, c_contact = ec.Contact(law, RADIUS), c_law.contact(RADIUS)
    d = 4 * yield_overlap(law)
    contact.update(d)
    c_contact.update(d)
    state, branch = contact.state, contact.branch
    max_overlap = law.scales(RADIUS).max_overlap
    for bad, cls in [(NAN, ec.InvalidArgument), (INF, ec.InvalidArgument), (-INF, ec.InvalidArgument),
                     (1.5 * max_overlap, ec.OverlapRange)]:
        err = _same_error(lambda: contact.update(bad), lambda: c_contact.update(bad))
        assert type(err) is cls
        assert np.array_equal(contact.state, state) and contact.branch == branch
    assert contact.update(0.5 * d)[:4] == tuple(c_contact.update(0.5 * d))  # and it still works


def test_rejected_state_leaves_the_contact_untouched(clib):
    law = ec.Law("thornton", STEEL)
    c_law = clib.law(law.id, STEEL.as_tuple())
    contact, c_contact = ec.Contact(law, RADIUS), c_law.contact(RADIUS)
    contact.update(3e-6)
    c_contact.update(3e-6)
    state = contact.state
    for bad in ([-1.0, 1.0], [1e-6, 0.0], [NAN, 1.0], [1e-6, INF]):
        err = _same_error(lambda: setattr(contact, "state", bad), lambda: c_contact.set_state(bad))
        assert type(err) is ec.InvalidState and "thornton state" in str(err)
        assert np.array_equal(contact.state, state)
    for wrong_length in ([1.0], [1.0, 2.0, 3.0], []):
        err = _same_error(lambda: setattr(contact, "state", wrong_length), lambda: c_contact.set_state(wrong_length))
        assert type(err) is ec.Capacity and "the law keeps 2 doubles" in str(err)
        assert np.array_equal(contact.state, state)


@pytest.mark.parametrize("law_name", LAW_NAMES)
def test_rejected_batch_writes_nothing(clib, law_name):
    law = ec.Law(law_name, STEEL)
    c_law = clib.law(law.id, STEEL.as_tuple())
    n = 10
    scale = yield_overlap(law)
    overlap, radius = np.linspace(0, 5, n) * scale, np.full(n, RADIUS)
    state = law.new_state(n)
    law.batch_update(overlap, radius, state)  # some history
    cases = [("overlap", 3, NAN), ("overlap", 7, INF), ("overlap", 5, 2 * law.scales(RADIUS).max_overlap),
             ("radius", 4, 0.0), ("radius", 9, NAN)]
    if law.state_size:
        cases += [("state", 2, -1.0), ("state", 6, NAN)]
    for what, index, value in cases:
        o, r, s = overlap.copy(), radius.copy(), state.copy()
        target = o if what == "overlap" else r if what == "radius" else s[:, 0]
        target[index] = value
        outputs = [np.full(n, 11.0), np.full(n, 12.0), np.full(n, 13.0), np.full(n, 5, np.int32)]
        c_outputs = [a.copy() for a in outputs]
        s_before, c_state = s.copy(), s.copy()
        err = _same_error(
            lambda: law.batch_update(o, r, s, outputs[0], stiffness=outputs[1], contact_radius=outputs[2],
                                     branch=outputs[3]),
            lambda: c_law.batch_update(o, r, c_state, *c_outputs))
        assert f"[{index}] = " in str(err) or f"contact {index}: " in str(err), str(err)
        assert np.array_equal(s, s_before, equal_nan=True)
        for got, want in zip(outputs, c_outputs):
            assert np.array_equal(got, want)
        assert (outputs[0] == 11.0).all() and (outputs[3] == 5).all()


def test_state_strides_the_c_library_rejects(clib):
    # A broadcast view writes every contact onto the same slots; it is read-only in numpy, so the binding
    # refuses it before the C library sees it. A writable view with overlapping slots is the library's to reject.
    law = ec.Law("thornton", STEEL)
    n = 4
    with pytest.raises(ValueError, match="read-only"):
        law.batch_update(np.zeros(n), RADIUS, np.broadcast_to(np.zeros(2), (n, 2)))
    buffer = np.zeros(n + 1)
    overlapping = np.lib.stride_tricks.as_strided(buffer, shape=(n, 2), strides=(8, 8))
    with pytest.raises(ec.InvalidArgument, match=r"state strides \(slot 1, contact 1\) overlap"):
        law.batch_update(np.zeros(n), RADIUS, overlapping)
    assert not buffer.any()


def test_impact_errors(clib):
    law = ec.Law("thornton", STEEL)
    c_law = clib.law(law.id, STEEL.as_tuple())
    mass = 1e-2
    for args in [(RADIUS, mass, 0.0), (RADIUS, mass, -1.0), (RADIUS, 0.0, 1.0), (RADIUS, mass, NAN),
                 (-RADIUS, mass, 1.0)]:
        _same_error(lambda: law.normal_impact(*args), lambda: c_law.normal_impact(*args))
    _same_error(lambda: law.normal_impact(RADIUS, mass, 1.0, -1e-9), lambda: c_law.normal_impact(RADIUS, mass, 1.0, -1e-9))


def test_catalogue_errors(clib):
    # The messages are the library's; they name the offending number.
    with pytest.raises(ec.InvalidArgument, match=r"index = 99\b"):
        _core.law_info(99)
    with pytest.raises(ec.InvalidArgument, match=r"k = 8\b"):
        _core.law_parameter_name(2, 8)
    with pytest.raises(ec.UnknownLaw, match=r"\b77\b"):
        _core.law_parameter_name(77, 0)
    law = ec.Law("thornton", STEEL)
    for bad in (law.state_size, -1):
        with pytest.raises(ec.InvalidArgument, match=rf"slot = {bad}\b"):
            law._handle.state_slot_name(bad)
        with pytest.raises(ec.InvalidArgument, match=rf"slot = {bad}\b"):
            law._handle.state_slot_swap_sign(bad)
