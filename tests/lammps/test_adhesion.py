"""Two adhesive (JKR) spheres inside LAMMPS (pair_coeff ... adhesion Gamma). Expected values are JKR's closed forms
(Johnson, Kendall & Roberts 1971; Johnson, Contact Mechanics 1985, Sect. 5.5), computed here from the parametric
form, not from the library:
  F(a) = 4E* a^3/(3R) - sqrt(8 pi w E* a^3),   delta(a) = a^2/R - sqrt(2 pi w a/E*),
with w = 2 Gamma (the library's Gamma is the surface energy of each surface, docs/physics.md). Under overlap
control the largest pull is (3/2) pi w R* = 3 pi Gamma R* and the contact lets go at
delta_f = -(3/4)(pi^2 w^2 R*/E*^2)^(1/3), where d delta/da = 0."""
import math

import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from lammps_run import run, thermo_tables

E, NU, GAMMA, RADIUS, DENSITY = 1e7, 0.3, 0.05, 1e-3, 1000.0
E_STAR = E / (2 * (1 - NU**2))
R_STAR = RADIUS / 2
W = 2 * GAMMA
M_STAR = 4.0 / 3.0 * math.pi * RADIUS**3 * DENSITY / 2
PULL_OFF_FORCE = 1.5 * math.pi * W * R_STAR
SEPARATION = -0.75 * (math.pi**2 * W**2 * R_STAR / E_STAR**2) ** (1 / 3)
A_END = (math.pi * W * R_STAR**2 / (8 * E_STAR)) ** (1 / 3)  # d delta/da = 0: the end of the curve


def jkr_delta(a):
    return a * a / R_STAR - math.sqrt(2 * math.pi * W * a / E_STAR)


def jkr_force(a):
    return 4 * E_STAR * a**3 / (3 * R_STAR) - math.sqrt(8 * math.pi * W * E_STAR * a**3)


def jkr_force_at(delta):
    """The force of an attached contact at overlap delta >= delta_f: the stable branch a >= A_END."""
    hi = A_END
    while jkr_delta(hi) < delta:
        hi *= 2
    a = brentq(lambda x: jkr_delta(x) - delta, A_END, hi, xtol=1e-300, rtol=1e-15, maxiter=500)
    return jkr_force(a)


# The pull: from about one JKR overlap scale of compression to past the pull-off point in 3000 steps.
OVERLAP0 = 1.87e-6
STEPS, DT = 3000, 1e-6
SPEED = 1.05 * (OVERLAP0 - SEPARATION) / (STEPS * DT)
OFFSET = OVERLAP0 + 0.4e-6  # sphere 2 crosses x = 0 (the ranks' boundary) at overlap -0.4e-6 m, inside the neck


def pull(workdir, ranks=1, **variables):
    screen, _ = run("adhesive_spheres.in", workdir,
                    dict(dict(E=E, nu=NU, gamma=GAMMA, radius=RADIUS, density=DENSITY, overlap0=OVERLAP0,
                              offset=OFFSET, v=SPEED, dt=DT, steps=STEPS), **variables), ranks=ranks)
    t = thermo_tables(screen)[-1]
    return [2 * RADIUS - g for g in t["v_gap"]], t["v_fx2"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return pull(tmp_path_factory.mktemp("pull"))


def test_pull_off_force_and_separation_are_jkr(reference):
    overlaps, forces = reference
    attached = [k for k, f in enumerate(forces) if f != 0.0]
    assert attached == list(range(len(attached))), "the contact holds from the start until it lets go, once"
    last = attached[-1]
    assert last < len(forces) - 10, "the pull must go past the pull-off point"
    # Every step is on JKR's curve (the neighbour list is rebuilt at every step: the history crosses each build).
    for delta, f in zip(overlaps[:last + 1], forces):
        assert f == pytest.approx(jkr_force_at(delta), abs=1e-12 * PULL_OFF_FORCE)  # measured 4.7e-15
    # The largest pull: the minimum of a smooth curve sampled every 9e-10 m (0.05 % of the overlap scale).
    assert -min(forces) == pytest.approx(PULL_OFF_FORCE, rel=1e-7)  # measured 1.1e-8
    assert min(overlaps[:last + 1]) < 0.9 * SEPARATION, "the neck held well below zero overlap"
    # It lets go at delta_f: the last step attached is at or above it, the next below it.
    assert overlaps[last] >= SEPARATION > overlaps[last + 1]


@pytest.mark.parametrize("case", ["2 ranks", "2 ranks newton on", "list rebuilt every 1000 steps"])
def test_same_numbers_on_ranks_and_list_builds(reference, tmp_path, case):
    # On 2 ranks sphere 2 moves to the other rank inside the neck; newton on sends the ghost's history back; with
    # builds 1000 steps apart the contact's history sits in LAMMPS's list between them. One contact: the same bits.
    variables = {"2 ranks": dict(ranks=2), "2 ranks newton on": dict(ranks=2, newton="on"),
                 "list rebuilt every 1000 steps": dict(neigh_every=1000)}[case]
    ranks = variables.pop("ranks", 1)
    overlaps, forces = pull(tmp_path, ranks=ranks, **variables)
    assert forces == reference[1]
    assert overlaps == reference[0]


def hysteresis():
    """The energy a JKR contact loses per cycle: the work to pull it from zero overlap to where it lets go,
    -integral of F d delta from delta_f to 0 (its approach is on the same curve, the jump in at zero overlap
    does no work)."""
    a0 = brentq(lambda x: jkr_delta(x), A_END, 10 * A_END, xtol=1e-300, rtol=1e-15)
    d_delta = lambda a: 2 * a / R_STAR - 0.5 * math.sqrt(2 * math.pi * W / (E_STAR * a))
    value, _ = quad(lambda a: -jkr_force(a) * d_delta(a), A_END, a0, epsabs=0, epsrel=1e-12)
    return value


def impact(workdir, kinetic_energy, steps, dt):
    speed = math.sqrt(2 * kinetic_energy / M_STAR)
    screen, _ = run("adhesive_spheres.in", workdir,
                    dict(mode="impact", E=E, nu=NU, gamma=GAMMA, radius=RADIUS, density=DENSITY, v=speed, dt=dt,
                         steps=steps, every=20))
    t = thermo_tables(screen)[-1]
    return speed, t


def test_fast_impact_rebounds_with_the_jkr_hysteresis(tmp_path):
    # Elastic JKR: the contact loses exactly its hysteresis, so e^2 = 1 - dU/KE0.
    loss = hysteresis()
    speed, t = impact(tmp_path, 4 * loss, steps=24000, dt=2e-8)  # v dt = 3e-4 of the overlap scale
    assert t["v_gap"][-1] > 2 * RADIUS - SEPARATION, "the spheres separated"
    restitution = (t["v_vx2"][-1] - t["v_vx1"][-1]) / speed
    # The jump in and the snap off fall within a step: O(v dt / delta_s) of dU (measured e 1.3e-5 below).
    assert restitution == pytest.approx(math.sqrt(1 - 0.25), abs=1e-4)


def test_slow_impact_sticks(tmp_path):
    # Less kinetic energy than the hysteresis: the contact cannot reach its pull-off point; it stays attached.
    _, t = impact(tmp_path, 0.25 * hysteresis(), steps=30000, dt=5e-8)
    overlaps = [2 * RADIUS - g for g in t["v_gap"]]
    first = next(k for k, f in enumerate(t["v_fx2"]) if f != 0.0)
    assert all(f != 0.0 for f in t["v_fx2"][first:]), "once touched, the contact holds"
    assert min(overlaps[first:]) > SEPARATION
    assert min(overlaps[first:]) < 0, "it bounced into the neck (and back)"
    assert sum(1 for a, b in zip(overlaps[first:], overlaps[first + 1:]) if a < 0 <= b) >= 1, "and back"
