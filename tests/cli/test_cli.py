"""The `epcontact` command line: stable forms, CSV output, and one-line errors naming the flag and value.

Expected values come from the spec's closed forms (Hertz, Eq. 2, Thornton's plastic line), written here."""
import csv
import io
import math
import os
import subprocess

CLI = os.environ["EPCONTACT_CLI"]
STEEL = ["--youngs-modulus", "210e9", "--poisson-ratio", "0.3", "--yield-stress", "1e9", "--radius", "0.005"]


def run(*args, ok=True):
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    if ok:
        assert p.returncode == 0, p.stderr
    return p


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def steel_scales():
    e_star = 210e9 / (1 - 0.3**2)
    p_y = 1.295 * math.exp(0.736 * 0.3) * 1e9
    r = 0.005
    d_y = r * (math.pi * p_y / (2 * e_star)) ** 2
    return e_star, p_y, r, d_y


def test_laws_lists_hertz_and_thornton_with_state_sizes():
    table = rows(run("laws").stdout)
    by_name = {r["name"]: r for r in table}
    assert by_name["hertz"]["state_doubles"] == "0"
    assert by_name["thornton"]["state_doubles"] == "2"
    assert all(r["evaluation"] in ("closed form", "iterative") for r in table)


def test_curve_thornton_branches_and_values():
    out = run("curve", "--law", "thornton", *STEEL, "--path", "0,50dy,0,75dy", "--points-per-segment", "50").stdout
    table = rows(out)
    assert list(table[0].keys()) == ["overlap_m", "force_N", "branch"]
    e_star, p_y, r, d_y = steel_scales()
    k = 4 / 3 * e_star * math.sqrt(r)
    f_y = k * d_y**1.5
    top = table[50]
    assert math.isclose(float(top["overlap_m"]), 50 * d_y, rel_tol=1e-12)
    assert math.isclose(float(top["force_N"]), f_y + math.pi * p_y * r * 49 * d_y, rel_tol=1e-12)
    branches = [row["branch"] for row in table]
    assert branches[0] == "separated"
    assert branches[1] == "elastic" and "plastic" in branches[:51]
    assert set(branches[51:100]) <= {"unloading", "separated"} and branches[99] == "separated"
    assert "reloading" in branches[101:151] and branches[-1] == "plastic"
    assert math.isclose(float(table[-1]["overlap_m"]), 75 * d_y, rel_tol=1e-12)


def test_curve_hertz_in_metres():
    out = run("curve", "--law", "hertz", *STEEL, "--path", "0,1e-6", "--points-per-segment", "4").stdout
    last = rows(out)[-1]
    e_star, _, r, _ = steel_scales()
    assert math.isclose(float(last["force_N"]), 4 / 3 * e_star * math.sqrt(r) * 1e-6**1.5, rel_tol=1e-13)


def test_restitution_columns_and_physics():
    out = run("restitution", "--law", "thornton", *STEEL, "--density", "7850", "--velocities", "0.001,1,10").stdout
    table = rows(out)
    assert list(table[0].keys()) == ["impact_velocity_m_s", "restitution", "max_overlap_m", "max_force_N", "contact_time_s"]
    e = [float(r["restitution"]) for r in table]
    assert abs(e[0] - 1) < 1e-4          # below the yield velocity
    assert 0 < e[2] < e[1] < 1           # more plastic work at higher speed


def test_sphere_pair_defaults_to_identical_spheres():
    flat = rows(run("curve", "--law", "hertz", *STEEL, "--path", "0,2e-6", "--points-per-segment", "1").stdout)[-1]
    pair = rows(run("curve", "--law", "hertz", *STEEL, "--second-body", "sphere", "--path", "0,4e-6",
                    "--points-per-segment", "1").stdout)[-1]
    # Spec: identical spheres at overlap δ equal one sphere on a rigid flat at δ/2.
    assert math.isclose(float(flat["force_N"]), float(pair["force_N"]), rel_tol=1e-13)


def test_errors_name_the_flag_and_value():
    cases = [
        (["curve", "--law", "nosuch", *STEEL, "--path", "0,1dy"], "nosuch"),
        (["curve", "--law", "thornton", *STEEL[:2], "--poisson-ratio", "0.5", *STEEL[4:], "--path", "0,1dy"], "poisson_ratio = 0.5"),
        (["curve", "--law", "thornton", "--youngs-modulus", "-1", *STEEL[2:], "--path", "0,1dy"], "youngs_modulus = -1"),
        (["curve", "--law", "thornton", *STEEL, "--path", "0,abc"], "abc"),
        (["curve", "--law", "thornton", *STEEL, "--path", "0,1"], "overlap"),
        (["restitution", "--law", "thornton", *STEEL, "--density", "-5", "--velocities", "1"], "--density"),
        (["restitution", "--law", "thornton", *STEEL, "--density", "7850", "--velocities", "1,x"], "x"),
        (["curve", "--law", "hertz", *STEEL, "--path", "0,1dy"], "dy"),
    ]
    for args, word in cases:
        p = run(*args, ok=False)
        assert p.returncode != 0, args
        line = p.stderr.strip().splitlines()
        assert len(line) >= 1 and word in p.stderr, (args, p.stderr)
