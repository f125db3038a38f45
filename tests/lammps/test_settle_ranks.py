"""1000 polydisperse spheres settle on an epcontact floor (Thornton + tangential friction + damping), on 1 and on
2 MPI ranks, and on 2 ranks with newton on. The rank count and the newton setting change only the order of
floating-point sums, so the microscopic packings diverge (granular packings amplify round-off) but the macroscopic
state must agree; the contact history must stay consistent through reneighbouring, sorting, migration between
ranks and (newton on) the reverse communication of ghost atoms' history."""
import pytest

from lammps_run import run, thermo_tables

STEPS = 12000
EVERY = 1000


def settle(workdir, ranks, newton="off"):
    screen, _ = run("settle.in", workdir, {"steps": STEPS, "every": EVERY, "newton": newton}, ranks=ranks)
    t = thermo_tables(screen)[-1]
    assert t["Step"][-1] == STEPS
    return t


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    result = {ranks: settle(tmp_path_factory.mktemp(f"ranks{ranks}"), ranks) for ranks in (1, 2)}
    result["2 newton on"] = settle(tmp_path_factory.mktemp("newton_on"), 2, "on")
    return result


def history(t, k):
    return t[f"f_EPCONTACT_HISTORY[{k}]"]


@pytest.mark.parametrize("ranks", [1, 2, "2 newton on"])
def test_history_consistent_at_every_output(runs, ranks):
    t = runs[ranks]
    records, contacts, unpaired, mismatched = (history(t, k) for k in (1, 2, 3, 4))
    assert contacts[-1] > 2000, "a settled packing of 1000 spheres has > 2 contacts per sphere"
    for step, n_rec, n_con, n_unp, n_mis in zip(t["Step"], records, contacts, unpaired, mismatched):
        # Every contact is held by both of its atoms, with states related by the swap rule.
        assert n_unp == 0, f"step {step}: {n_unp:g} contacts whose history is on one atom only"
        assert n_mis == 0, f"step {step}: {n_mis:g} contacts whose two copies disagree"
        assert n_rec == 2 * n_con


def test_history_migrated_between_ranks(runs):
    # Spheres crossing the rank boundary carried contact records with them (counted by unpack_exchange).
    assert history(runs[2], 6)[-1] > 10
    assert history(runs["2 newton on"], 6)[-1] > 10
    assert history(runs[1], 6)[-1] == 0


@pytest.mark.parametrize("ranks", [1, 2, "2 newton on"])
def test_settled_packing_rests_on_the_floor(runs, ranks):
    t = runs[ranks]
    weight = t["v_weight"][-1]
    # At rest, the floor carries the whole weight m g (the force on the wall is −z). Residual rattling of a few
    # spheres moves it by a few 0.1 %; measured 0.4 % at step 12000.
    assert -t["f_floor[3]"][-1] == pytest.approx(weight, rel=0.02)
    # Kinetic energy: a tiny fraction of the potential energy scale m g <z>.
    assert t["KinEng"][-1] < 1e-3 * weight * t["c_zmean"][-1]


@pytest.mark.parametrize("other", [2, "2 newton on"])
def test_one_and_two_ranks_agree(runs, other):
    one, two = runs[1], runs[other]
    # Mean height: the packings differ sphere by sphere, their density does not. Measured difference 2.4e-4
    # relative; a packing of 1000 spheres in a 10 x 10 footprint fluctuates by ~1e-3 between realisations.
    assert two["c_zmean"][-1] == pytest.approx(one["c_zmean"][-1], rel=5e-3)
    # Floor contacts and sphere contacts: the same packing statistics (measured 112 vs 113, 2202 vs 2199).
    assert two["f_floor[4]"][-1] == pytest.approx(one["f_floor[4]"][-1], rel=0.1)
    assert history(two, 2)[-1] == pytest.approx(history(one, 2)[-1], rel=0.05)
    # The same initial state on both (sizes and velocities come from lattice sites, not from rank-dependent ids).
    assert two["KinEng"][0] == pytest.approx(one["KinEng"][0], rel=1e-12)
    assert two["v_weight"][0] == pytest.approx(one["v_weight"][0], rel=1e-12)
