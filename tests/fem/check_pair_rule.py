#!/usr/bin/env python3
"""rathbone's pair rule: the compiled law (pair_rule = 0) against the rule as core/calibration/fit_pair_rule.py
states and emulates it on top of the plain mapping (pair_rule = 1), along every pair FEM history; and the constants
in rathbone_pair_rule.hpp are those the fit script finds on the fit-role pairs the header lists.

    /usr/bin/python3 tests/fem/check_pair_rule.py --build BUILD_DIR
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "core", "calibration"))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import epc_ctypes     # noqa: E402
import fem_cases      # noqa: E402
import fit_pair_rule  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--build", required=True)
a = ap.parse_args()
library = epc_ctypes.Library(epc_ctypes.find_library(a.build))
law_id = {name: law for law, name, _ in library.catalogue()}["rathbone"]
text = open(fit_pair_rule.HEADER).read()
k, n = fit_pair_rule.header_constants(text)
cases = [c for c in fem_cases.load_cases(os.path.join(ROOT, "core", "calibration", "fem_pairs"))[0]
         if c.kind == "pair"]
failures = []
for case in cases:
    m1, m2 = case.materials
    rule = library.law(law_id, *m1, material2=m2, parameters=(0.0, case.radius_ratio, 0.0)).contact(case.R)
    plain = library.law(law_id, *m1, material2=m2, parameters=(0.0, case.radius_ratio, 1.0))
    emulated = fit_pair_rule.RuleLaw(plain, k * fit_pair_rule.indentation_share(case), n).contact(case.R)
    f_rule = np.array([rule.update(float(d)) for d in case.overlap])
    f_emul = np.array(emulated.path(case.overlap))
    scale = max(f_emul.max(), 1e-300)
    worst = float(np.max(np.abs(f_rule - f_emul)) / scale)
    print("%s: iota %.3f, compiled vs emulated rule, largest difference %.2e of F_max"
          % (case.name, fit_pair_rule.indentation_share(case), worst))
    if worst > 1e-9:
        failures.append("%s: the compiled pair rule differs from its statement by %.2e of F_max" % (case.name, worst))
# The constants are the fit of the pairs the header lists (a pair FEM that lands later changes nothing until the
# fit is re-run with it).
listed = fit_pair_rule.header_cases(text)
if not listed:
    failures.append("rathbone_pair_rule.hpp lists no fit pairs")
fit = fit_pair_rule.fit_cases(cases, listed)
best = None
for exponent in (1.0, 1.5, 2.0, 2.5, 3.0):
    load = fit_pair_rule.golden(lambda v: fit_pair_rule.score(library, law_id, fit, v, exponent)[0], 0.0, 8.0)
    s = fit_pair_rule.score(library, law_id, fit, load, exponent)[0]
    if best is None or s < best[0]:
        best = (s, load, exponent)
print("fit: k = %.3f, n = %.1f; header: k = %.3f, n = %.2f" % (best[1], best[2], k, n))
if abs(best[1] - k) > 0.01 or best[2] != n:
    failures.append("rathbone_pair_rule.hpp is not the fit of the present data: re-run core/calibration/fit_pair_rule.py")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("pair rule: compiled = stated, constants = fit")
