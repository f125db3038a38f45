"""Law.batch_update: in place on caller-owned arrays, any layout, never a silent copy of what it writes."""
from __future__ import annotations

import threading

import numpy as np
import pytest

import epcontact as ec
from conftest import RADIUS, VECTOR_BOUND, VECTOR_MATH, batch_agrees, bits, make_law, yield_overlap


def _path(law, count, steps, seed):
    """Overlaps of `count` contacts over `steps` calls: loading, unloading, reloading, separation."""
    rng = np.random.default_rng(seed)
    return rng.uniform(-2, 30, size=(steps, count)) * yield_overlap(law)


def _per_contact(law, overlaps, radius):
    contacts = [ec.Contact(law, radius) for _ in range(overlaps.shape[1])]
    out = []
    for row in overlaps:
        out.append([c.update(d) for c, d in zip(contacts, row)])
    return out, np.array([c.state for c in contacts]).reshape(overlaps.shape[1], law.state_size)


def test_batch_equals_per_contact_handles(law_name):
    law = make_law(law_name)
    bounded = law_name in VECTOR_MATH
    overlaps = _path(law, count=50, steps=12, seed=1)
    expected, expected_state = _per_contact(law, overlaps, RADIUS)
    state = law.new_state(50)
    force, stiffness, radius, branch = np.empty(50), np.empty(50), np.empty(50), np.empty(50, np.int32)
    scale = {"force": np.zeros(50), "stiffness": np.zeros(50), "contact_radius": np.zeros(50)}
    for row, want in zip(overlaps, expected):
        law.batch_update(row, RADIUS, state, force, stiffness=stiffness, contact_radius=radius, branch=branch)
        for name, got in (("force", force), ("stiffness", stiffness), ("contact_radius", radius)):
            handle = np.array([getattr(w, name) for w in want])
            scale[name] = np.maximum(scale[name], np.abs(handle))
            assert batch_agrees(got, handle, scale[name], VECTOR_BOUND[name] if bounded else None), name
        assert branch.tolist() == [int(w.branch) for w in want]
    assert np.array_equal(bits(state), bits(expected_state))


@pytest.mark.parametrize("layout", ["aos", "soa", "transposed", "strided"])
def test_every_state_layout_is_updated_in_place(law_name, layout):
    law = make_law(law_name)
    n, s = 40, law.state_size
    overlaps = _path(law, n, 6, seed=2)
    reference = law.new_state(n)
    f_ref = np.empty(n)
    if layout == "aos":
        state = law.new_state(n, "aos")
    elif layout == "soa":
        state = law.new_state(n, "soa")
    elif layout == "transposed":
        state = np.zeros((s, n)).T            # a (state_size, count) SoA buffer seen as (count, state_size)
    else:
        buffer = np.zeros((2 * n, 3 * s + 1))
        state = buffer[::2, 1:1 + 3 * s:3]    # every other row, every third column: no copy possible
    base = state.base if state.base is not None else state
    for row in overlaps:
        law.batch_update(row, RADIUS, reference, f_ref)
        force = law.batch_update(row, RADIUS, state)
        assert np.array_equal(bits(force), bits(f_ref))
    assert np.array_equal(bits(state), bits(reference))
    assert state.base is base or state.base is None  # still a view of the caller's buffer
    if layout == "strided" and s:
        assert np.array_equal(buffer[::2, 1:1 + 3 * s:3], reference)
        assert not buffer[1::2].any() and not buffer[:, 0].any()  # nothing written outside the view


def test_outputs_are_written_into_views_of_one_array():
    law = make_law("thornton")
    n = 25
    overlap = np.linspace(0, 5, n) * yield_overlap(law)
    table = np.full((n, 5), -1.0)
    branch_table = np.full((n, 2), -7, dtype=np.int32)
    law.batch_update(overlap, RADIUS, law.new_state(n), table[:, 0], stiffness=table[:, 1],
                     contact_radius=table[:, 3], branch=branch_table[:, 1])
    expected = [ec.Contact(law, RADIUS).update(d) for d in overlap]
    assert np.array_equal(table[:, 0], [r.force for r in expected])
    assert np.array_equal(table[:, 1], [r.stiffness for r in expected])
    assert np.array_equal(table[:, 3], [r.contact_radius for r in expected])
    assert branch_table[:, 1].tolist() == [int(r.branch) for r in expected]
    assert (table[:, [2, 4]] == -1.0).all() and (branch_table[:, 0] == -7).all()


def test_force_may_overwrite_the_overlap_array():
    law = make_law("thornton")
    overlap = np.linspace(0, 4, 9) * yield_overlap(law)
    expected = law.batch_update(overlap.copy(), RADIUS, law.new_state(9))
    returned = law.batch_update(overlap, RADIUS, law.new_state(9), overlap)
    assert returned is overlap
    assert np.array_equal(overlap, expected)


def test_inputs_broadcast_and_convert():
    law = make_law("thornton")
    n = 6
    d = 2 * yield_overlap(law)
    full = law.batch_update(np.full(n, d), np.full(n, RADIUS), law.new_state(n))
    for overlap, radius in [(d, RADIUS), ([d], [RADIUS]), (np.float32(d), RADIUS), (np.full(n, d), RADIUS)]:
        out = law.batch_update(overlap, radius, law.new_state(n), np.empty(n))
        if isinstance(overlap, np.float32):
            assert out == pytest.approx(full, rel=1e-6)
        else:
            assert np.array_equal(out, full)
    # A strided, read-only input is read where it is.
    big = np.repeat(np.full(n, d), 3)
    big.flags.writeable = False
    assert np.array_equal(law.batch_update(big[::3], RADIUS, law.new_state(n), np.empty(n)), full)
    # effective_mass is accepted (no effects use it yet).
    assert np.array_equal(law.batch_update(d, RADIUS, law.new_state(n), np.empty(n), effective_mass=1e-3), full)


def test_empty_batch():
    law = make_law("thornton")
    assert law.batch_update(np.empty(0), RADIUS, law.new_state(0), np.empty(0)).shape == (0,)


def test_laws_without_state_take_none(law_name):
    law = make_law(law_name)
    if law.state_size:
        with pytest.raises(ValueError, match=rf"state: the law keeps {law.state_size} doubles per contact"):
            law.batch_update(np.zeros(3), RADIUS, None, np.empty(3))
    else:
        assert np.array_equal(law.batch_update(np.zeros(3), RADIUS, None), np.zeros(3))


def _arrays(law, n=8):
    overlap = np.linspace(0, 3, n) * yield_overlap(law)
    state = law.new_state(n)
    state[:] = 0.0
    return overlap, state, np.full(n, 42.0), np.full(n, 43.0), np.full(n, 9, np.int32)


@pytest.mark.parametrize("case, error, pattern", [
    ("force_float32", TypeError, r"force: dtype float32, expected float64"),
    ("force_list", TypeError, r"force: must be a one-dimensional numpy.ndarray"),
    ("force_2d", TypeError, r"force: must be a one-dimensional numpy.ndarray"),
    ("stiffness_int", TypeError, r"stiffness: dtype int64, expected float64"),
    ("branch_int64", TypeError, r"branch: dtype int64, expected int32"),
    ("branch_list", TypeError, r"branch: must be a numpy.ndarray of int32"),
    ("state_float32", TypeError, r"state: dtype float32, expected float64"),
    ("stiffness_readonly", ValueError, r"stiffness: array is read-only"),
    ("stiffness_short", ValueError, r"stiffness: shape \(7,\), expected \(8,\)"),
    ("state_shape", ValueError, r"state: shape \(2, 8\), expected \(8, 2\)"),
    ("state_1d", ValueError, r"state: must have 2 dimension\(s\), got 1"),
    ("force_reversed", ValueError, r"force: stride of -8 bytes"),
    ("overlap_long", ValueError, r"overlap: has 9 elements, expected count = 8"),
    ("overlap_2d", ValueError, r"overlap: must be a scalar or one-dimensional"),
    ("radius_text", TypeError, r"effective_radius: cannot be read as float64 numbers"),
])
def test_wrong_arrays_raise_and_write_nothing(case, error, pattern):
    law = make_law("thornton")
    overlap, state, force, stiffness, branch = _arrays(law)
    radius = RADIUS
    kwargs = dict(stiffness=stiffness, branch=branch)
    if case == "force_float32":
        force = force.astype(np.float32)
    elif case == "force_list":
        force = force.tolist()
    elif case == "force_2d":
        force = force.reshape(2, 4)
    elif case == "stiffness_int":
        kwargs["stiffness"] = np.zeros(8, dtype=np.int64)
    elif case == "branch_int64":
        kwargs["branch"] = branch.astype(np.int64)
    elif case == "branch_list":
        kwargs["branch"] = [0] * 8
    elif case == "state_float32":
        state = state.astype(np.float32)
    elif case == "stiffness_readonly":
        stiffness.flags.writeable = False
    elif case == "stiffness_short":
        kwargs["stiffness"] = stiffness[:7]
    elif case == "state_shape":
        state = np.zeros((2, 8))
    elif case == "state_1d":
        state = np.zeros(16)
    elif case == "force_reversed":
        force = force[::-1]
    elif case == "overlap_long":
        overlap = np.zeros(9)
    elif case == "overlap_2d":
        overlap = np.zeros((8, 1))
    elif case == "radius_text":
        radius = "five millimetres"
    before = [np.array(a, copy=True) for a in (state, force, stiffness, branch)]
    with pytest.raises(error, match=pattern):
        law.batch_update(overlap, radius, state, force, **kwargs)
    for a, b in zip((state, force, stiffness, branch), before):
        assert np.array_equal(np.asarray(a), b)


def test_concurrent_batches_on_one_law():
    # The law is immutable and the GIL is released: threads with their own arrays get the serial answer.
    law = make_law("thornton")
    n = 200_000
    overlaps = [np.random.default_rng(s).uniform(0, 20, n) * yield_overlap(law) for s in range(4)]
    serial = [law.batch_update(o, RADIUS, law.new_state(n)) for o in overlaps]
    results = [None] * 4

    def work(i):
        results[i] = law.batch_update(overlaps[i], RADIUS, law.new_state(n))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for got, want in zip(results, serial):
        assert np.array_equal(got, want)


def test_gil_is_released_during_the_batch():
    # With a huge switch interval the interpreter never takes the GIL away from the main thread; a second thread
    # can then run only if the main thread lets go of it, which it does inside batch_update and nowhere else here.
    import sys
    import time

    law = make_law("thornton")
    n = 1_000_000
    overlap, state, force = np.full(n, yield_overlap(law)), law.new_state(n), np.empty(n)
    ticks = []
    go, done = threading.Event(), threading.Event()

    def count():
        go.wait()
        while not done.is_set():
            ticks.append(1)
            time.sleep(0)  # let the main thread back in as soon as its C call is over

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        counter = threading.Thread(target=count)
        counter.start()
        go.set()
        before = len(ticks)
        for _ in range(3):
            law.batch_update(overlap, 1e-3, state, force)
        during = len(ticks) - before
        done.set()
        counter.join()
    finally:
        sys.setswitchinterval(old)
    assert during > 0


def test_state_after_an_underflowing_force_is_accepted(law_name):
    # A state the library wrote must pass its own validation on the next call, also at overlaps so small that
    # the Hertz force k δ^{3/2} underflows to 0 (hypothesis found this with δ = 1.9e-216 δ_y).
    law = make_law(law_name)
    for d in (1e-320, 1e-300, 1e-250, 1e-222, 1e-160):
        state, force = law.new_state(1), np.empty(1)
        law.batch_update(np.array([d]), RADIUS, state, force)
        assert force[0] >= 0.0
        law.batch_update(np.array([d]), RADIUS, state, force)
        contact = ec.Contact(law, RADIUS)
        contact.state = state[0]  # set_state validates like the batch does, and raises if it rejects the state
        np.testing.assert_array_equal(contact.state, state[0])
        # ... and the contact carries on from it exactly as the batch does.
        law.batch_update(np.array([2 * d]), RADIUS, state, force)
        assert contact.update(2 * d).force == force[0]
