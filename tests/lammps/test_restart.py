"""write_restart / read_restart round trip: settle.in for 4000 steps, then settle_continue.in from its restart
file for 3000 more, against the same 4000 + 3000 steps run in one process (settle.in with steps2). Both start the
second run with a setup force evaluation, so the restarted run must reproduce the uninterrupted one: contact
history (pair and wall) restored from the file, incremental state not advanced twice at the setup step."""
import pytest

from lammps_run import run, thermo_tables


def round_trip(tmp_path, split, more, every):
    """settle.in for `split` steps then `more` in one process, and the same split by write_restart and
    settle_continue.in: (uninterrupted, restarted) thermo tables of the second part."""
    screen, _ = run("settle.in", tmp_path / "ref", {"steps": split, "steps2": more, "every": every})
    reference = thermo_tables(screen)[-1]
    run("settle.in", tmp_path / "rst", {"steps": split, "every": every, "write_restart": 1,
                                       "restart_out": "settle.restart"})
    screen, _ = run("settle_continue.in", tmp_path / "rst", {"steps": more, "every": every,
                                                            "restart_in": "settle.restart"})
    return reference, thermo_tables(screen)[-1]


def test_restart_continues_exactly(tmp_path):
    reference, restarted = round_trip(tmp_path, 4000, 3000, 1000)
    assert restarted["Step"] == reference["Step"] == [4000, 5000, 6000, 7000]
    # One rank, same atom order, same operations: the same numbers (printed with 12 significant digits). The
    # history counts must match too: a history lost in the file would be a different dynamics within 1000 steps.
    for column in ("KinEng", "c_zmean", "f_floor[3]", "f_floor[4]", "f_EPCONTACT_HISTORY[1]",
                   "f_EPCONTACT_HISTORY[2]", "f_EPCONTACT_HISTORY[3]", "f_EPCONTACT_HISTORY[4]"):
        assert restarted[column] == pytest.approx(reference[column], rel=1e-11, abs=0), column
    assert reference["f_EPCONTACT_HISTORY[2]"][0] > 500, "the restart must carry many live contacts"


def test_restart_without_history_differs(tmp_path):
    """Control: continuing from the file but with the contact history discarded (the history fix created under
    another ID would not receive it) must change the result; otherwise the test above proves nothing."""
    run("settle.in", tmp_path, {"steps": 4000, "every": 1000, "write_restart": 1, "restart_out": "settle.restart"})
    kept, _ = run("settle_continue.in", tmp_path, {"steps": 1000, "every": 1000, "restart_in": "settle.restart"})
    lost, _ = run("settle_continue.in", tmp_path, {"steps": 1000, "every": 1000, "restart_in": "settle.restart",
                                                   "floor_id": "floor_new"})
    a, b = thermo_tables(kept)[-1], thermo_tables(lost)[-1]
    assert a["KinEng"][-1] != pytest.approx(b["KinEng"][-1], rel=1e-6)


def test_restart_on_two_ranks(tmp_path):
    """The same round trip on 2 ranks: the history travels through the restart file and is redistributed to the
    ranks (a rank may start with no atoms at all, and the setup exchange moves records before any step)."""
    screen, _ = run("settle.in", tmp_path / "ref", {"steps": 4000, "steps2": 2000, "every": 1000}, ranks=2)
    reference = thermo_tables(screen)[-1]
    run("settle.in", tmp_path / "rst", {"steps": 4000, "every": 1000, "write_restart": 1,
                                       "restart_out": "settle.restart"}, ranks=2)
    screen, _ = run("settle_continue.in", tmp_path / "rst", {"steps": 2000, "every": 1000,
                                                            "restart_in": "settle.restart"}, ranks=2)
    restarted = thermo_tables(screen)[-1]
    assert "Unused restart file peratom fix info" not in screen, "the history must fit the same pair coefficients"
    for column in ("f_EPCONTACT_HISTORY[3]", "f_EPCONTACT_HISTORY[4]"):
        assert restarted[column] == [0.0] * len(restarted[column]), column
    # The restarted ranks own the same atoms in the same order only if read_restart lays them out as the run that
    # wrote them did; measured: identical to the printed digits. A looser bound would still catch lost history.
    for column in ("KinEng", "c_zmean", "f_EPCONTACT_HISTORY[2]"):
        assert restarted[column] == pytest.approx(reference[column], rel=1e-9), column


def test_restart_under_other_coefficients_starts_afresh(tmp_path):
    """A restart file whose history was made under other laws is not read as this run's history: its fix
    NEIGH_HISTORY has another ID (the laws' layout is in it), LAMMPS reports the data as unused, and every contact
    starts afresh: the first check after the restart finds the contacts, all consistent."""
    run("settle.in", tmp_path, {"steps": 4000, "every": 1000, "write_restart": 1, "restart_out": "settle.restart"})
    same, _ = run("settle_continue.in", tmp_path / "same", {"steps": 1000, "every": 1000,
                                                            "restart_in": tmp_path / "settle.restart"})
    other, _ = run("settle_continue.in", tmp_path / "other", {"steps": 1000, "every": 1000, "law": "hertz",
                                                              "wall_law": "thornton", "restart_in": tmp_path / "settle.restart"})
    assert "Unused restart file peratom fix info" not in same
    assert "Unused restart file peratom fix info" in other
    assert "EPCONTACT_NEIGH_HISTORY" in other.split("Unused restart file peratom fix info")[1].splitlines()[1]
    t = thermo_tables(other)[-1]
    assert t["f_EPCONTACT_HISTORY[2]"][-1] > 500
    assert t["f_EPCONTACT_HISTORY[3]"][-1] == 0 and t["f_EPCONTACT_HISTORY[4]"][-1] == 0


def test_restart_while_spheres_cross_periodic_boundaries(tmp_path):
    """At step 2500 the spheres are still falling and drifting sideways: since the last reneighbouring some have
    crossed the periodic boundaries, so the write_restart command's own exchange and borders renumber the ghost
    atoms before the file is written. The contacts across those boundaries must keep their own history (not that
    of another partner): the round trip reproduces the uninterrupted run, and both records of every contact agree."""
    reference, restarted = round_trip(tmp_path, 2500, 1500, 500)
    assert restarted["Step"] == reference["Step"] == [2500, 3000, 3500, 4000]
    assert restarted["f_EPCONTACT_HISTORY[4]"] == [0.0] * 4, "records of one contact disagree"
    for column in ("KinEng", "c_zmean", "f_floor[3]", "f_EPCONTACT_HISTORY[2]"):
        assert restarted[column] == pytest.approx(reference[column], rel=1e-11, abs=0), column
