"""The oblique-bounce example, driven by its scene file, against the gross-sliding closed form.

While the ball slides on the plate throughout the contact, |F_t| = μ F_n at every instant, so the tangential
impulse is μ times the normal impulse: v_t,out = v_t,in − μ (v_n,in + v_n,out), and the spin it gains is
ω R = (5/2) μ (v_n,in + v_n,out) for a solid sphere (I = 2/5 m R²). The scene limits damping (F_n ≥ 0), so the
normal impulse is all compressive. Sliding throughout needs v_t/v_n > (7/2) μ (1 + e); v_t/v_n = 3 is far above."""
import csv
import io
import os
import subprocess

EXAMPLE = os.environ["EPC_OBLIQUE_BOUNCE"]
SCENE = os.environ["EPC_OBLIQUE_SCENE"]
MU, RADIUS = 0.2, 0.005


def bounce(vn, vt):
    out = subprocess.run([EXAMPLE, SCENE, "steel_ball", "plate", str(RADIUS), str(vn), str(vt)],
                         capture_output=True, text=True, check=True).stdout
    return {k: float(v) for k, v in next(csv.DictReader(io.StringIO(out))).items()}


def test_gross_sliding_impulse_is_mu_times_normal_impulse():
    r = bounce(1.0, 3.0)
    normal_impulse_per_mass = r["normal_in"] + r["normal_out"]
    assert 0.7 < r["normal_out"] < 0.9  # restitution target 0.8 (limited damping returns a bit more)
    assert abs(r["tangential_out"] - (3.0 - MU * normal_impulse_per_mass)) < 1e-3 * MU * normal_impulse_per_mass
    # Spin: 5/2 μ J/m, minus the small rolling-resistance torque (μ_r = 0.002) and the R − δ/2 lever arm.
    expected_spin = 2.5 * MU * normal_impulse_per_mass / RADIUS
    assert abs(r["spin_out"] - expected_spin) < 5e-3 * expected_spin


def test_low_angle_bounce_is_slower_but_not_reversed():
    r = bounce(1.0, 0.2)
    # Friction takes at most μ J/m of tangential speed and cannot reverse a ball that ends up rolling or sticking.
    assert 0.2 - MU * (r["normal_in"] + r["normal_out"]) - 1e-9 <= r["tangential_out"] < 0.2
    assert r["spin_out"] > 0
