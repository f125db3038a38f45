#!/usr/bin/env python3
"""Force errors of the compiled yielding laws on pairs of two deformable spheres, against their FEM.

    /usr/bin/python3 bench/pair_errors.py [--build build] [--fem-dir core/calibration/fem_pairs] [--out FILE]

Each law is created for the pair as a DEM code would create it (material1, material2, second body a sphere) and
driven, at the pair's R*, along the FEM's own history of the centre-distance change (force_errors.py: the same
measures as the sphere-on-flat report). So the table is the error of the laws' pair mapping (R*, E*, and the
fitted sphere-on-flat problem of the body that yields first; for rathbone also its pair rule, beside the plain
mapping; docs/physics.md "Pairs"), pair by pair.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import epc_ctypes   # noqa: E402
import fem_cases    # noqa: E402
import force_errors  # noqa: E402

LAWS = ("rathbone", "fem_table", "thornton", "jackson_green")
# rathbone twice: with its pair rule (the default) and with the plain mapping (pair_rule = 1), both at the pair's
# radius ratio R1/R2; the others with their defaults.
VARIANTS = {"rathbone": (("rathbone", lambda case: (0.0, case.radius_ratio, 0.0)),
                         ("rathbone (plain mapping)", lambda case: (0.0, case.radius_ratio, 1.0)))}


def percent(v):
    return "—" if v is None else "%.2f" % (100 * v)


def table(library, cases):
    ids = {name: law for law, name, _ in library.catalogue()}
    rows = ["| pair | role | law | loading max % | unloading max % | residual max % | re-loading max % |",
            "|---|---|---|---|---|---|---|"]
    for case in cases:
        (m1, m2) = case.materials
        for name in LAWS:
            for label, parameters in VARIANTS.get(name, ((name, lambda case: ()),)):
                law = library.law(ids[name], *m1, material2=m2, parameters=parameters(case))
                r = force_errors.force_errors(law, case)
                rows.append("| %s | %s | %s | %s | %s | %s | %s |" % (
                    case.name, case.role, label, percent(r["loading_max"]), percent(r["unloading_max"]),
                    percent(r["residual_max"]), percent(r["reloading_max"])))
    return rows


def main():
    root = os.path.dirname(HERE)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(root, "build"))
    ap.add_argument("--fem-dir", default=os.path.join(root, "core", "calibration", "fem_pairs"))
    ap.add_argument("--out", help="also write the table here")
    a = ap.parse_args()
    library = epc_ctypes.Library(epc_ctypes.find_library(a.build))
    cases, problems = fem_cases.load_cases(a.fem_dir)
    cases = [c for c in cases if c.kind == "pair"]
    for p in problems:
        print("left out:", p, file=sys.stderr)
    text = "\n".join(table(library, cases)) + "\n"
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
