"""Bad input to the LAMMPS styles stops LAMMPS with an error that names the offending parameter and value (the
library's validation message, passed through), before any step is run."""
import pytest

from lammps_run import preamble, run, thermo_tables

TEMPLATE = """
units si
atom_style sphere
atom_modify map array
boundary f f f
newton {newton}
comm_modify vel {ghost_velocity}
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01
create_box 1 box
create_atoms 1 single 0 0 0
set type 1 diameter 0.002
set type 1 density 7850
pair_style epcontact
pair_coeff {coeff}
{extra}
fix integrate all nve/sphere
timestep 1e-9
run 1
"""


def fails(tmp_path, coeff="1 1 hertz 200e9 0.3", newton="off", ghost_velocity="yes", extra=""):
    path = tmp_path / "in.lmp"
    path.write_text(TEMPLATE.format(coeff=coeff, newton=newton, ghost_velocity=ghost_velocity, extra=extra))
    screen, proc = run(path, tmp_path, check=False)
    assert proc.returncode != 0, "LAMMPS must stop"
    errors = [line for line in screen.splitlines() if line.startswith("ERROR")]
    assert errors, screen[-2000:]
    assert "Loop time" not in screen, "no step may run"
    return errors[0]


def test_valid_input_runs(tmp_path):
    path = tmp_path / "in.lmp"
    path.write_text(TEMPLATE.format(coeff="1 1 thornton 200e9 0.3 1e9 tangential 0.3 damping 0.9 rolling 0.01",
                                    newton="off", ghost_velocity="yes", extra=""))
    screen, proc = run(path, tmp_path)
    assert "Loop time" in screen


@pytest.mark.parametrize("coeff,words", [
    ("1 1 hertz -1 0.3", ["youngs_modulus", "-1"]),
    ("1 1 hertz 200e9 0.75", ["poisson_ratio", "0.75"]),
    ("1 1 thornton 200e9 0.3 -5", ["yield_stress", "-5"]),
    ("1 1 thornton 200e9 0.3 nan", ["yield_stress", "nan"]),
    ("1 1 hertz 200e9 0.3 tangential -0.2", ["friction_coefficient", "-0.2"]),
    ("1 1 hertz 200e9 0.3 damping 1.5", ["restitution", "1.5"]),
    ("1 1 hertz 200e9 0.3 damping", ["damping", "end of line"]),
    ("1 1 hertz 200e9", ["Poisson", "end of line"]),
    ("1 1 nosuchlaw 200e9 0.3", ["nosuchlaw"]),
    ("1 1 hertz 200e9 0.3 sticky 1", ["sticky"]),
    ("1 2 hertz 200e9 0.3", ["1..1"]),
    ("* * scene /nonexistent/scene.json steel", ["/nonexistent/scene.json"]),
    ("1 1 hertz 200e9 0.3 adhesion -1", ["adhesion", "-1"]),
    ("1 1 hertz 200e9 0.3 adhesion nan", ["adhesion", "nan"]),
    ("1 1 hertz 200e9 0.3 adhesion", ["adhesion", "end of line"]),
    ("1 1 hertz 200e9 0.3 adhesion 5000", ["surface_energy", "5000"]),
    ("1 1 hertz 200e9 0.3 adhesion 0.1 maugis", ["maugis"]),
])
def test_bad_coefficients_are_named(tmp_path, coeff, words):
    message = fails(tmp_path, coeff=coeff)
    for word in words:
        assert word.lower() in message.lower(), message


def test_adhesive_neck_longer_than_the_skin_is_refused(tmp_path):
    # JKR's neck of two of these spheres (R* = 0.5 mm, E* = 110 GPa, w = 2 Gamma = 2 J/m^2):
    # |delta_f| = (3/4)(pi^2 w^2 R*/E*^2)^(1/3) = 8.8e-9 m, longer than the 1e-9 m skin.
    message = fails(tmp_path, coeff="1 1 hertz 200e9 0.3 adhesion 1", extra="neighbor 1e-9 bin")
    assert "skin" in message and "1e-09" in message, message


def test_adhesion_on_the_wall_is_refused(tmp_path):
    message = fails(tmp_path, extra="fix floor all epcontact/wall zlo 0.0 hertz 200e9 0.3 adhesion 0.1")
    assert "adhesion" in message and "wall" in message, message


def test_ghost_velocities_are_required(tmp_path):
    assert "comm_modify vel yes" in fails(tmp_path, ghost_velocity="no")


@pytest.mark.parametrize("args,word", [
    ("zmid 0.0 hertz 200e9 0.3", "zmid"),
    ("zlo abc hertz 200e9 0.3", "abc"),
    ("zlo 0.0 hertz 200e9 0.3 material2 1e9 0.3", "material2"),
    ("zlo 0.0 hertz 200e9 2.0", "poisson_ratio"),
    ("zlo v_nowhere hertz 200e9 0.3", "nowhere"),
    ("zlo v_per_atom hertz 200e9 0.3\nvariable per_atom atom x", "not an equal-style"),
    ("zlo v_infinite hertz 200e9 0.3\nvariable infinite equal 1/0.0", "infinite"),
])
def test_bad_wall_is_named(tmp_path, args, word):
    message = fails(tmp_path, extra=f"fix floor all epcontact/wall {args}")
    assert word in message, message


TWO_TYPES = preamble() + """region box block -0.01 0.01 -0.01 0.01 -0.01 0.01
create_box 2 box
create_atoms 1 single -0.00100001 0 0
create_atoms 2 single 0.00100001 0 0
set type * diameter 0.002
set type * density 7850
set atom 1 vx 1.0
pair_style epcontact
{coeffs}
fix integrate all nve/sphere
timestep 1e-8
variable vx2 equal vx[2]
thermo_style custom step f_EPCONTACT_HISTORY[2] v_vx2
thermo_modify format float %.17g
thermo 100
run 1000
"""


def test_unset_cross_pair_is_mixed_from_the_self_pairs(tmp_path):
    path = tmp_path / "in.lmp"
    path.write_text(TWO_TYPES.format(coeffs="pair_coeff 1 1 thornton 200e9 0.3 1e9 tangential 0.3\n"
                                            "pair_coeff 2 2 thornton 70e9 0.33 0.2e9 tangential 0.3"))
    mixed, _ = run(path, tmp_path)
    explicit_path = tmp_path / "explicit.lmp"
    explicit_path.write_text(TWO_TYPES.format(
        coeffs="pair_coeff 1 1 thornton 200e9 0.3 1e9 tangential 0.3\n"
               "pair_coeff 2 2 thornton 70e9 0.33 0.2e9 tangential 0.3\n"
               "pair_coeff 1 2 thornton 200e9 0.3 1e9 material2 70e9 0.33 0.2e9 tangential 0.3"))
    explicit, _ = run(explicit_path, tmp_path)
    a, b = thermo_tables(mixed)[-1], thermo_tables(explicit)[-1]
    assert max(a["f_EPCONTACT_HISTORY[2]"]) == 1, "the spheres must touch"
    assert a["v_vx2"] == b["v_vx2"] and a["v_vx2"][-1] > 0.1


def test_cross_pair_of_different_laws_is_not_mixed(tmp_path):
    path = tmp_path / "in.lmp"
    path.write_text(TWO_TYPES.format(coeffs="pair_coeff 1 1 thornton 200e9 0.3 1e9\npair_coeff 2 2 hertz 70e9 0.33"))
    screen, proc = run(path, tmp_path, check=False)
    assert proc.returncode != 0
    message = next(l for l in screen.splitlines() if l.startswith("ERROR"))
    assert "pair_coeff 1 2 not set" in message and "different laws" in message, message


def test_units_other_than_si_are_refused(tmp_path):
    path = tmp_path / "in.lmp"
    path.write_text(TEMPLATE.replace("units si", "units cgs").format(
        coeff="1 1 hertz 200e9 0.3", newton="off", ghost_velocity="yes", extra=""))
    screen, proc = run(path, tmp_path, check=False)
    assert proc.returncode != 0
    message = next(l for l in screen.splitlines() if l.startswith("ERROR"))
    assert "units si" in message and "cgs" in message, message
