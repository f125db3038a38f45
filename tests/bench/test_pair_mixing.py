"""The plain mixing of the peer DEM codes (bench/pair_mixing.py) against a hand-computed pair, and its table through
the compiled laws on a synthetic pair FEM that is Thornton's closed form of the mixed material."""
import math

import numpy as np
import pytest

import fem_cases
import pair_mixing

# Sphere 1: E 200 GPa, nu 0.3, sigma_y 1 GPa, R 1 mm; sphere 2: E 70 GPa, nu 0.25, sigma_y 0.25 GPa, R 3 mm.
M1, M2, R1, R2 = (200e9, 0.3, 1e9), (70e9, 0.25, 0.25e9), 1e-3, 3e-3
# By hand: (1 - 0.09)/200e9 = 31.85/7 e-12 and (1 - 0.0625)/70e9 = 93.75/7 e-12, sum 125.6/7 e-12.
E_STAR = 7 / 125.6 * 1e12          # 5.5732484e10 Pa
R_STAR = 0.75e-3                   # 3e-6 / 4e-3
NU_MIX = math.sqrt(0.075)          # sqrt(0.3 * 0.25) = 0.273861
SIGMA_MIX = 0.5e9                  # sqrt(1e9 * 0.25e9)
# LIGGGHTS: p_y / p_y,i = (E*/E'_i)(r_i/R*) = (7 (1 - nu_i^2) / (125.6 E_i/1e9)) 1000 (r_i/R*):
# i = 1: 7 * 0.91 * 4 * 1000 / (125.6 * 200 * 3) = 25.48/75.36 = 0.338110; i = 2: 7 * 0.9375 * 4 * 1000 /
# (125.6 * 70) = 26.25/8.792 = 2.985669.
LIGGGHTS_I1, LIGGGHTS_I2 = 25.48 / 75.36, 26.25 / 8.792
LAW_THORNTON = 2


def a_y(nu):
    return 1.295 * math.exp(0.736 * nu)  # docs/physics.md "Yield"


def test_lammps_rule_by_hand():
    m = pair_mixing.plain_mixing(M1, M2, R1, R2, "lammps")
    assert m["E_star"] == pytest.approx(E_STAR, rel=1e-14)
    assert m["R_star"] == pytest.approx(R_STAR, rel=1e-14)
    assert m["nu"] == pytest.approx(NU_MIX, rel=1e-14)
    E, nu, sy = m["material"]
    assert E == pytest.approx(0.925 * E_STAR, rel=1e-14)  # E' of the mixed material on a flat is E*
    assert nu == pytest.approx(NU_MIX, rel=1e-14)
    assert sy == pytest.approx(SIGMA_MIX, rel=1e-14)
    assert m["p_y"] == pytest.approx(a_y(NU_MIX) * SIGMA_MIX, rel=1e-14)


def test_liggghts_rule_by_hand_depends_on_particle_i():
    one = pair_mixing.plain_mixing(M1, M2, R1, R2, "liggghts_i1")
    two = pair_mixing.plain_mixing(M1, M2, R1, R2, "liggghts_i2")
    assert one["p_y"] == pytest.approx(LIGGGHTS_I1 * a_y(0.3) * 1e9, rel=1e-12)
    assert two["p_y"] == pytest.approx(LIGGGHTS_I2 * a_y(0.25) * 0.25e9, rel=1e-12)
    for m in (one, two):
        E, nu, sy = m["material"]
        assert E / (1 - nu ** 2) == pytest.approx(E_STAR, rel=1e-14)
        assert a_y(nu) * sy == pytest.approx(m["p_y"], rel=1e-14)


def test_identical_spheres_every_rule_is_the_material():
    m = (200e9, 0.3, 666.7e6)
    for rule in ("lammps", "liggghts_i1", "liggghts_i2"):
        r = pair_mixing.plain_mixing(m, m, 1e-3, 1e-3, rule)
        assert r["E_star"] == pytest.approx(200e9 / 0.91 / 2, rel=1e-14)
        assert r["R_star"] == pytest.approx(0.5e-3, rel=1e-14)
        assert r["p_y"] == pytest.approx(a_y(0.3) * 666.7e6, rel=1e-14)
    with pytest.raises(ValueError, match="rule"):
        pair_mixing.plain_mixing(m, m, 1e-3, 1e-3, "mean")


def thornton_pair_case(path, p_y):
    """A pair FEM file whose curve is Thornton's law (docs/physics.md "thornton") with the pair's E*, R* and p_y:
    loading to 20 delta_y, full unloading."""
    dy = R_STAR * (math.pi * p_y / (2 * E_STAR)) ** 2
    k = 4 / 3 * E_STAR * math.sqrt(R_STAR)
    fy = k * dy ** 1.5
    d_load = np.geomspace(0.05 * dy, 20 * dy, 300)
    f_load = np.where(d_load <= dy, k * d_load ** 1.5, fy + math.pi * p_y * R_STAR * (d_load - dy))
    d_max, f_max = d_load[-1], f_load[-1]
    r_un = R_STAR * k * d_max ** 1.5 / f_max
    k_un = 4 / 3 * E_STAR * math.sqrt(r_un)
    d_min = d_max - (f_max / k_un) ** (2 / 3)
    d_un = np.linspace(d_max, 0.5 * d_min, 200)[1:]
    f_un = k_un * np.maximum(d_un - d_min, 0) ** 1.5
    rows = [(d, f, "loading") for d, f in zip(d_load, f_load)] + [(d, f, "unloading") for d, f in zip(d_un, f_un)]
    path.write_text(f"# tag: mixed\n# role: check\n# kind: pair\n# R1_m: {R1}\n# E1_Pa: {M1[0]}\n# nu1: {M1[1]}\n"
                    f"# sigma_y1_Pa: {M1[2]}\n# R2_m: {R2}\n# E2_Pa: {M2[0]}\n# nu2: {M2[1]}\n# sigma_y2_Pa: {M2[2]}\n"
                    f"# R_star_m: {R_STAR!r}\n# delta_y_m: {dy!r}\noverlap_m,force_N,phase,cycle\n"
                    + "\n".join(f"{d:.17g},{f:.17g},{p},{0 if p == 'loading' else 1}" for d, f, p in rows) + "\n")
    return fem_cases.FemCase(str(path))


def test_table_through_the_laws(library, tmp_path):
    """On the closed form of the LAMMPS-mixed material, Thornton created by that mixing has no error; created by the
    project's mapping (p_y of the body that yields first, sphere 2: A_y(0.25) 0.25 GPa, below the mixed A_y(0.274)
    0.5 GPa) it loads low, by about the p_y ratio on the plastic line."""
    case = thornton_pair_case(tmp_path / "mixed.csv", a_y(NU_MIX) * SIGMA_MIX)
    rows = pair_mixing.table(library, [case], laws=("thornton",), mappings=("project", "lammps"))
    by = {r["mapping"]: r for r in rows}
    assert by["lammps"]["p_y"] == pytest.approx(a_y(NU_MIX) * SIGMA_MIX, rel=1e-12)
    assert by["project"]["p_y"] == pytest.approx(a_y(0.25) * 0.25e9, rel=1e-12)
    assert by["lammps"]["loading_max"] < 1e-9 and by["lammps"]["unloading_max"] < 1e-9
    assert by["project"]["loading_max"] > 0.2
    assert not pair_mixing.coincide(rows, "mixed", "thornton", "lammps")
    text = "\n".join(pair_mixing.markdown(rows, [case]))
    assert "## What the peers' mixing costs" in text and "| mixed | thornton |" in text
