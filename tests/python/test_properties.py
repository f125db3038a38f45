"""Properties every law must have, on random paths (hypothesis), for every law in the catalogue:
monotone virgin loading, continuity where the branch switches, and no energy created on a closed cycle."""
from __future__ import annotations

import numpy as np
from hypothesis import given, strategies as st

import epcontact as ec
from conftest import LAW_NAMES, RADIUS, MCC, STEEL, VECTOR_BOUND, VECTOR_MATH, batch_agrees, bits, make_law, yield_overlap

MATERIALS = st.sampled_from([STEEL, MCC])
LAWS = st.sampled_from(LAW_NAMES)
# Turning points in multiples of δ_y (a scale for elastic laws): an overlap history with loading, unloading,
# reloading and, sometimes, separation. Overlaps below 1e-6 δ_y are left out: there k δ^{3/2} underflows, which
# test_batch.py::test_state_after_an_underflowing_force_is_accepted covers on its own.
MULTIPLE = st.one_of(st.just(0.0), st.floats(min_value=1e-6, max_value=40.0))
TURNING = st.lists(MULTIPLE, min_size=2, max_size=8)


def _walk(law, turning, per_segment, radius=RADIUS):
    """Forces, stiffnesses and branches along the path through `turning` (metres), in `per_segment` steps each."""
    points = [turning[0]]
    for a, b in zip(turning[:-1], turning[1:]):
        points.extend(a + (b - a) * np.arange(1, per_segment + 1) / per_segment)
    overlap = np.array(points)
    n = len(overlap)
    force, stiffness, branch = np.empty(n), np.empty(n), np.empty(n, np.int32)
    # One contact walked through the path = n sequential updates of a batch of one.
    state = law.new_state(1)
    for i in range(n):
        law.batch_update(overlap[i:i + 1], radius, state, force[i:i + 1], stiffness=stiffness[i:i + 1],
                         branch=branch[i:i + 1])
    return overlap, force, stiffness, branch


@given(LAWS, MATERIALS, st.lists(st.one_of(st.just(0.0), st.floats(min_value=1e-6, max_value=60.0)), min_size=2,
                                 max_size=40))
def test_virgin_loading_is_monotone(name, material, overlaps):
    law = make_law(name, material)
    contact = ec.Contact(law, RADIUS)
    previous = 0.0
    for d in sorted(overlaps):
        r = contact.update(d * yield_overlap(law))
        assert r.force >= previous and r.stiffness >= 0.0 and r.force >= 0.0
        assert r.branch in (ec.Branch.SEPARATED, ec.Branch.ELASTIC, ec.Branch.PLASTIC)
        previous = r.force


@given(LAWS, MATERIALS, TURNING)
def test_force_is_continuous_where_the_branch_switches(name, material, turning):
    law = make_law(name, material)
    scale = yield_overlap(law)
    overlap, force, stiffness, branch = _walk(law, [t * scale for t in turning], per_segment=400)
    step = np.abs(np.diff(overlap))
    jump = np.abs(np.diff(force))
    switches = np.nonzero(np.diff(branch) != 0)[0]
    # Where the branch changes, the force change over one small step is bounded by the tangent stiffness on
    # either side (mean value theorem, with a factor 2 for the curvature); a jump in force would break this.
    s_max = np.maximum(stiffness[switches], stiffness[switches + 1])
    f_scale = max(force.max(), 1e-300)
    assert np.all(jump[switches] <= 2.0 * s_max * step[switches] + 1e-12 * f_scale)


@given(LAWS, MATERIALS, TURNING)
def test_closed_cycles_do_not_create_energy(name, material, turning):
    law = make_law(name, material)
    scale = yield_overlap(law)
    path = [0.0] + [t * scale for t in turning] + [0.0]
    overlap, force, _, _ = _walk(law, path, per_segment=300)
    work = np.sum(0.5 * (force[1:] + force[:-1]) * np.diff(overlap))  # ∮ F dδ = energy dissipated, ≥ 0
    bound = 2e-4 * force.max() * overlap.max()  # trapezoid-rule error on this grid
    assert work >= -bound
    if name == "hertz":  # elastic: it dissipates nothing
        assert abs(work) <= bound


@given(LAWS, st.lists(st.one_of(st.floats(min_value=-5.0, max_value=0.0), MULTIPLE), min_size=1, max_size=30))
def test_batch_of_one_equals_the_contact_handle(name, path):
    law = make_law(name)
    scale = yield_overlap(law)
    contact = ec.Contact(law, RADIUS)
    state, force = law.new_state(1), np.empty(1)
    bound = VECTOR_BOUND["force"] if name in VECTOR_MATH else None  # conftest: the vector kernel's bound
    largest = 0.0
    for d in path:
        r = contact.update(d * scale)
        law.batch_update(np.array([d * scale]), RADIUS, state, force)
        largest = max(largest, abs(r.force))
        assert batch_agrees(force, [r.force], largest, bound)
        assert np.array_equal(bits(state[0]), bits(contact.state))
