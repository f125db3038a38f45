"""Tangential effect inside LAMMPS: forces, torques and lever arms against classical mechanics."""
import math

import pytest

from lammps_run import run, thermo_tables

G = 9.81


def test_sliding_sphere_spins_up_to_rolling(tmp_path):
    mu, v0, radius = 0.3, 0.1, 1e-3
    screen, _ = run("slide_on_floor.in", tmp_path, {"mu": mu, "v0": v0, "radius": radius})
    t = thermo_tables(screen)[-1]
    steps, vx, wy = t["Step"], t["v_vx"], t["c_wy"]
    # Sliding phase: Coulomb friction μ m g decelerates the centre at μ g (dt = 1e-6 s per step).
    slope = (vx[1] - vx[3]) / ((steps[3] - steps[1]) * 1e-6)
    assert slope == pytest.approx(mu * G, rel=1e-3)
    # ... and its torque spins the sphere up at 5 μ g / (2 r) (I = 2/5 m r²), with ω_y > 0 for vx > 0.
    spin_rate = (wy[3] - wy[1]) / ((steps[3] - steps[1]) * 1e-6)
    assert spin_rate == pytest.approx(2.5 * mu * G / radius, rel=1e-3)
    # Rolling sets in at t = 2 v0/(7 μ g) with v = 5/7 v0 and ω_y = v/r; the Mindlin spring then rings around
    # that state (no tangential damping), so compare averages over the last outputs.
    t_roll_steps = 2 * v0 / (7 * mu * G) / 1e-6
    rolling = [k for k, s in enumerate(steps) if s - steps[0] > 1.2 * t_roll_steps]
    assert len(rolling) > 10
    v_mean = sum(vx[k] for k in rolling) / len(rolling)
    w_mean = sum(wy[k] for k in rolling) / len(rolling)
    assert v_mean == pytest.approx(5.0 / 7.0 * v0, rel=3e-3)
    assert w_mean * radius == pytest.approx(v_mean, rel=3e-3)


@pytest.mark.parametrize("law", ["hertz", "thornton"])
def test_oblique_collision_conserves_angular_momentum(tmp_path, law):
    screen, _ = run("oblique_spheres.in", tmp_path / law, {"law": law})
    t = thermo_tables(screen)[-1]
    total, spin, ke = t["v_total"], t["c_spin"], t["KinEng"]
    assert spin[0] == 0 and abs(spin[-1]) > 0.1 * abs(total[0]), "friction must have spun the spheres"
    assert ke[-1] < ke[0]
    # Orbital + spin angular momentum about the centre of mass is conserved only if the torques use the lever
    # arms r − δ/2, whose sum is the centre distance (a lever arm of r would break it by ~δ/r ≈ 1e-3).
    for value in total:
        assert value == pytest.approx(total[0], rel=1e-10)


def test_wall_from_scene_file(tmp_path):
    # steel_scene.json: steel on the floor is Thornton with μ = 0.3 and damping; the sliding deceleration is μ g.
    from lammps_run import INPUTS
    screen, _ = run("slide_on_floor.in", tmp_path, {"wall": "scene", "scene_file": INPUTS / "steel_scene.json",
                                                    "density": 7850, "E": 200e9, "v0": 0.1})
    t = thermo_tables(screen)[-1]
    steps, vx = t["Step"], t["v_vx"]
    slope = (vx[1] - vx[3]) / ((steps[3] - steps[1]) * 1e-6)
    assert slope == pytest.approx(0.3 * G, rel=1e-2)
