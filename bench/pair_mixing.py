#!/usr/bin/python3
"""What the peers' mixing costs: the force errors of the yielding laws on every pair FEM (core/calibration/fem_pairs),
created with the project's pair mapping and with the "plain mixing" of the general DEM codes, side by side.

    /usr/bin/python3 bench/pair_mixing.py [--build build] [--fem-dir core/calibration/fem_pairs]   # prints the table

The project's mapping (what `bench/pair_errors.py` measures): the law is created from both materials, second body a
sphere; E* and R* of the pair, p_y = A_y σ_y of the body that yields first, and the fitted sphere-on-flat problem of
that body with its own E' (core/include/epcontact/core/laws/common/yielding_body.hpp, docs/physics.md).

Plain mixing: one "mixed material" on a rigid flat at the pair's R*, as a DEM code that mixes per-type coefficients
hands it to its contact model. What those codes mix (their source and documentation):
  * LAMMPS `pair granular` (src/GRANULAR/gran_sub_mod.cpp, doc/src/pair_granular.rst "Mixing"): R_eff = R_i R_j/(R_i
    + R_j); E_eff = ((1 − ν_i²)/E_i + (1 − ν_j²)/E_j)^-1 (mix_stiffnessE, for hertz/material, dmt, jkr); every other
    coefficient the geometric mean (mix_geom), and the elastic–plastic MDR model (gran_sub_mod_normal.cpp, which has
    no mix_coeffs of its own) takes its yield stress Y and ν that way: σ_y,ij = √(σ_y,i σ_y,j), ν_ij = √(ν_i ν_j).
  * LIGGGHTS `model thornton_ning` (src/normal_model_thornton_ning.h, src/global_properties.cpp): E* = Yeff
    = ((1 − ν_i²)/E_i + (1 − ν_j²)/E_j)^-1, R* the same; the yield set by a per-type `coefficientYieldRatio` of the
    contact's particle i alone, a_y = r_i · ratio(type_i), p_y = 2 E* a_y/(π R*) (its `yield_stress`, without
    adhesion). A ratio that gives a like pair its material's p_y is ratio_i = π p_y,i/(2 E'_i); a mixed pair then gets
    p_y = p_y,i (E*/E'_i)(r_i/R*), which depends on which particle the neighbour list makes i.
Both reduce to the material's own E*, R* and p_y for two identical spheres. As a sphere on a rigid flat the mixed
material is E = E*(1 − ν_ij²), ν_ij, and σ_y = p_y/A_y(ν_ij) (A_y = 1.295 exp(0.736 ν), docs/physics.md "Yield"), so
the law's E' is E* and its p_y the code's. An elastic sphere has no yield stress: it gets σ_y = E, as in
bench/fem_cases.py, and the geometric mean then carries √E of the elastic sphere (the mixed value depends on that
stand-in, which is the point: plain mixing has no rule for it).

Errors (bench/force_errors.py, the measures of the sphere-on-flat report), each law driven along the pair's FEM
history of the centre-distance change at R*: loading |ΔF|/F_FEM, unloading and re-loading |ΔF|/F at the start of
the unloading, residual overlap |Δδ_r|/δ_r,FEM, worst of the case.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fem_cases  # noqa: E402
import force_errors  # noqa: E402

LAWS = ("rathbone", "fem_table", "thornton")
MEASURES = ("loading_max", "unloading_max", "residual_max", "reloading_max")
MAPPINGS = ("project", "lammps", "liggghts_i1", "liggghts_i2")
LABELS = {"project": "project (yielding body)", "lammps": "LAMMPS granular (geometric σ_y)",
          "liggghts_i1": "LIGGGHTS thornton_ning, i = sphere 1", "liggghts_i2": "LIGGGHTS thornton_ning, i = sphere 2"}


def yield_pressure_factor(nu):
    """A_y = p_y/σ_y (docs/physics.md "Yield", the library's default_yield_pressure_factor)."""
    return 1.295 * math.exp(0.736 * nu)


def effective_modulus(m1, m2):
    """E* = ((1 − ν1²)/E1 + (1 − ν2²)/E2)^-1 (LAMMPS mix_stiffnessE, LIGGGHTS Yeff, and the library's)."""
    return 1.0 / ((1.0 - m1[1] ** 2) / m1[0] + (1.0 - m2[1] ** 2) / m2[0])


def effective_radius(r1, r2):
    return r1 * r2 / (r1 + r2)


def plain_mixing(m1, m2, r1, r2, rule="lammps"):
    """The sphere-on-flat material (E, ν, σ_y) a mixing code hands its contact model for spheres (E_k, ν_k, σ_y,k) of
    radii r_k, and the pair's (E*, R*, p_y): rule "lammps" (geometric σ_y and ν), "liggghts_i1" / "liggghts_i2"
    (p_y from the yield ratio of sphere 1 / 2 as particle i; ν mixed geometrically for A_y)."""
    e_star, r_star = effective_modulus(m1, m2), effective_radius(r1, r2)
    nu = math.sqrt(m1[1] * m2[1])
    if rule == "lammps":
        p_y = yield_pressure_factor(nu) * math.sqrt(m1[2] * m2[2])
    elif rule in ("liggghts_i1", "liggghts_i2"):
        (m, r) = (m1, r1) if rule == "liggghts_i1" else (m2, r2)
        e_prime = m[0] / (1.0 - m[1] ** 2)
        p_own = yield_pressure_factor(m[1]) * m[2]
        ratio = math.pi * p_own / (2.0 * e_prime)          # a like pair gets p_own
        p_y = 2.0 * e_star * r * ratio / (math.pi * r_star)  # normal_model_thornton_ning.h, no adhesion
    else:
        raise ValueError(f"rule: unknown mixing rule {rule!r} (lammps, liggghts_i1, liggghts_i2)")
    material = (e_star * (1.0 - nu ** 2), nu, p_y / yield_pressure_factor(nu))
    return {"material": material, "E_star": e_star, "R_star": r_star, "p_y": p_y, "nu": nu}


def pair_radii(case):
    return float(case.meta["R1_m"]), float(case.meta["R2_m"])


def law_for(library, law_id, case, mapping):
    m1, m2 = case.materials
    if mapping == "project":   # rathbone with its pair rule, at the pair's radius ratio R1/R2
        rathbone = any(law == law_id and name == "rathbone" for law, name, _ in library.catalogue())
        parameters = (0.0, case.radius_ratio, 0.0) if rathbone else ()
        return library.law(law_id, *m1, material2=m2, parameters=parameters)
    return library.law(law_id, *plain_mixing(m1, m2, *pair_radii(case), rule=mapping)["material"])


def table(library, cases, laws=LAWS, mappings=MAPPINGS):
    """[{case, law, mapping, p_y, loading_max, ...}] for every pair case, law and mapping (None: the law failed)."""
    ids = {name: law for law, name, _ in library.catalogue()}
    rows = []
    for case in cases:
        m1, m2 = case.materials
        for name in laws:
            for mapping in mappings:
                row = {"case": case.name, "law": name, "mapping": mapping}
                try:
                    law = law_for(library, ids[name], case, mapping)
                    row["p_y"] = law.scales(case.R).yield_pressure
                    row.update({k: force_errors.force_errors(law, case)[k] for k in MEASURES})
                except (RuntimeError, ValueError) as e:
                    row["error"] = str(e)
                rows.append(row)
    return rows


def _pct(x):
    return "—" if x is None else "%.2f" % (100 * x)


def coincide(rows, case, law, mapping, tolerance=1e-9):
    """Whether `mapping` gives the project's errors on (case, law) to `tolerance` (same law, same numbers)."""
    def pick(m):
        return next(r for r in rows if r["case"] == case and r["law"] == law and r["mapping"] == m)
    a, b = pick("project"), pick(mapping)
    if "error" in a or "error" in b:
        return False
    return all((a[k] is None and b[k] is None) or (a[k] is not None and b[k] is not None and abs(a[k] - b[k]) <= tolerance)
               for k in MEASURES)


def _cell(rows, r):
    if "error" in r:
        return f"failed: {r['error']}"
    text = " / ".join(_pct(r[k]) for k in MEASURES)
    if r["mapping"] != "project" and coincide(rows, r["case"], r["law"], r["mapping"]):
        text += " (= project)"
    return text


def markdown(rows, cases):
    """The report's section "What the peers' mixing costs" (lines): one row per pair and law, one column per mapping."""
    mappings = [m for m in MAPPINGS if any(r["mapping"] == m for r in rows)]
    lines = ["## What the peers' mixing costs", "",
             "The yielding laws on every pair of deformable spheres (`core/calibration/fem_pairs`), created with the "
             "project's pair mapping and with the plain mixing of LAMMPS `pair granular` (R*, E*, geometric mean of "
             "σ_y and ν) and LIGGGHTS `thornton_ning` (R*, E*, p_y from the yield ratio of the contact's particle i), "
             "each as one mixed material on a flat at R*; an elastic sphere's σ_y is its E (`bench/pair_mixing.py`, "
             "whose docstring gives the rules and their source). Worst error of the case in %: loading / unloading / "
             "residual overlap / re-loading (bench/force_errors.py).", "",
             "| pair | law | " + " | ".join(LABELS[m] for m in mappings) + " |", "|---|---|" + "---|" * len(mappings)]
    keys = list(dict.fromkeys((r["case"], r["law"]) for r in rows))
    for case, law in keys:
        mine = {r["mapping"]: r for r in rows if r["case"] == case and r["law"] == law}
        lines.append(f"| {case} | {law} | " + " | ".join(_cell(rows, mine[m]) if m in mine else "—" for m in mappings)
                     + " |")
    lines.append("")
    for case in dict.fromkeys(c for c, _ in keys):
        py = {}
        for r in rows:
            if r["case"] == case and r.get("p_y") is not None:
                py.setdefault(r["mapping"], r["p_y"])
        lines.append(f"- {case}: the laws' p_y at R* " + ", ".join(f"{LABELS[m]} {py[m] / 1e9:.3g} GPa"
                                                                    for m in mappings if m in py) + ".")
    same = [(c, law) for c, law in keys
            if any(r["mapping"] != "project" and "error" not in r and coincide(rows, c, law, r["mapping"])
                   for r in rows if r["case"] == c and r["law"] == law)]
    if same:
        lines.append("- Plain mixing gives the project's numbers for " + "; ".join(f"{c} with {law}" for c, law in same)
                     + ": the same E*, R* and p_y, and a law that uses nothing else.")
    if not rows:
        lines.append("No pair FEM in `core/calibration/fem_pairs`.")
    lines.append("")
    return lines


def main(argv=None):
    import epc_ctypes
    root = os.path.dirname(HERE)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(root, "build"))
    ap.add_argument("--fem-dir", default=os.path.join(root, "core", "calibration", "fem_pairs"))
    a = ap.parse_args(argv)
    library = epc_ctypes.Library(epc_ctypes.find_library(a.build))
    cases, problems = fem_cases.load_cases(a.fem_dir)
    cases = [c for c in cases if c.kind == "pair"]
    for p in problems:
        print("left out:", p, file=sys.stderr)
    print("\n".join(markdown(table(library, cases), cases)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
