#!/usr/bin/env python3
"""Fit the two constants of rathbone's pair rule to the pair FEM of role "fit", and write them to
core/include/epcontact/core/calibration/rathbone_pair_rule.hpp.

    /usr/bin/python3 core/calibration/fit_pair_rule.py [--build build] [--fem-dir core/calibration/fem_pairs] [--dry-run]

The rule (docs/physics.md "Pairs"): a load factor C = 1 + k iota min(delta/R*, 0.15) on every branch and an elastic
recovery delta_m - delta_res scaled by C(delta_m)^n, iota the pair's indentation share (yielding_body.hpp). It is
evaluated here on top of the compiled law's plain mapping (parameter pair_rule = 1): the force of the plain law
times C, and its unloading state rewritten at each turning point to the scaled recovery (residual overlap
delta_m - C_m^n (delta_m - delta_res); coefficients A/K^1.5, B/K^2 with K = C_m^n, so that the branch still starts
at F_m). The law's own implementation is checked against this emulation by tests/laws (pair tests).

Objective: the largest of (per-branch worst error)/(its target) over the fit cases, the targets those of the pair
FEM (loading 3 %, unloading 3 %, re-loading 3 % of F_max, residual overlap 4 %). Cases of role "holdout" are not
read. A case whose pair has indentation share 0 (identical materials) does not depend on k or n and is left out.
"""
import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import epc_ctypes    # noqa: E402
import fem_cases     # noqa: E402
import force_errors  # noqa: E402

RATIO_HOLD = 0.15
TARGETS = {"loading": 0.03, "unloading": 0.03, "reloading": 0.03, "residual": 0.04}
HEADER = os.path.join(ROOT, "core", "include", "epcontact", "core", "calibration", "rathbone_pair_rule.hpp")


def yield_pressure(nu, sigma_y):
    """p_y = A_y sigma_y with the law's default A_y = 1.295 exp(0.736 nu) (material.hpp)."""
    return 1.295 * np.exp(0.736 * nu) * sigma_y


def indentation_share(case):
    """iota = h R_s/(R_s + R_o), h = 1 - p_s/p_o (yielding_body.hpp), the default A_y for both bodies."""
    (E1, nu1, s1), (E2, nu2, s2) = case.materials
    p1, p2 = yield_pressure(nu1, s1), yield_pressure(nu2, s2)
    q = case.radius_ratio
    if p2 < p1:
        return max(1.0 - p2 / p1, 0.0) / (1.0 + q)
    return max(1.0 - p1 / p2, 0.0) * q / (1.0 + q)


class RuleContact:
    """The pair rule on top of a plain-mapping contact (see the module docstring)."""

    def __init__(self, plain, radius, k, n):
        self.plain, self.radius, self.k, self.n = plain, radius, k, n

    def factor(self, overlap):
        return 1.0 + self.k * min(max(overlap, 0.0) / self.radius, RATIO_HOLD)

    def update(self, overlap):
        before = list(self.plain.get_state())
        force = self.plain.update(overlap)
        after = list(self.plain.get_state())
        if before[2] == 0.0 and after[2] > 0.0:        # the turning point was just computed
            peak = before[0]
            K = self.factor(peak) ** self.n
            residual = max(peak - K * (peak - after[0]), 0.0)
            self.plain.set_state([residual, after[1] / K ** 2, after[2] / K ** 1.5])
            force = self.plain.update(overlap)
        return force * self.factor(overlap)

    def path(self, overlaps):
        return [self.update(float(d)) for d in overlaps]

    def get_state(self):
        return self.plain.get_state()

    def set_state(self, state):
        self.plain.set_state(state)


class RuleLaw:
    def __init__(self, plain_law, k, n):
        self.plain_law, self.k, self.n = plain_law, k, n

    def contact(self, radius):
        return RuleContact(self.plain_law.contact(radius), radius, self.k, self.n)


def branch_errors(result):
    return {b: result[b + "_max"] for b in TARGETS}


def score(library, law_id, cases, k, n):
    worst, rows = 0.0, []
    for case in cases:
        m1, m2 = case.materials
        plain = library.law(law_id, *m1, material2=m2, parameters=(0.0, case.radius_ratio, 1.0))
        e = branch_errors(force_errors.force_errors(RuleLaw(plain, k * indentation_share(case), n), case))
        rows.append((case.name, e))
        worst = max([worst] + [e[b] / TARGETS[b] for b in TARGETS if e[b] is not None])
    return worst, rows


def fit_cases(cases, names=None):
    """The fit-role pairs with a non-zero indentation share, or those of them named (a name that is not one of them
    is an error: a fit must not silently lose a case)."""
    usable = {c.name: c for c in cases if c.kind == "pair" and c.role == "fit" and indentation_share(c) > 0.0}
    if names is None:
        return list(usable.values())
    missing = [n for n in names if n not in usable]
    if missing:
        sys.exit("not fit-role pairs with a non-zero indentation share: " + ", ".join(missing))
    return [usable[n] for n in names]


def header_cases(text):
    """The fit pairs a generated header lists (its second line, as write_header writes it)."""
    m = re.search(r"^// \(([^)]*)\)\. Do not edit", text, re.M)
    return [n.strip() for n in m.group(1).split(",")] if m else []


def header_constants(text):
    """(k, n) of a generated header, as write_header writes them."""
    k = float(re.search(r"RATHBONE2_PAIR_LOAD = ([0-9.eE+-]+);", text).group(1))
    n = float(re.search(r"RATHBONE2_PAIR_RECOVERY_EXPONENT = ([0-9.eE+-]+);", text).group(1))
    return k, n


def golden(f, lo, hi, tol=0.01):
    g = (np.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return (a + b) / 2.0


def write_header(k, n, cases):
    text = """// Generated by core/calibration/fit_pair_rule.py from the pair FEM of role "fit" in core/calibration/fem_pairs/
// (%s). Do not edit by hand: re-run the script.
// The pair rule of rathbone (calibration 2; rathbone.hpp, docs/physics.md "Pairs"):
//   load factor      C = 1 + RATHBONE2_PAIR_LOAD * iota * min(delta/R*, RATHBONE2_RATIO_HOLD) on every branch
//   elastic recovery delta_m - delta_res = C(delta_m)^RATHBONE2_PAIR_RECOVERY_EXPONENT times that of the fit
#pragma once

namespace epcontact::calibration {

inline constexpr double RATHBONE2_PAIR_LOAD = %.3f;
inline constexpr double RATHBONE2_PAIR_RECOVERY_EXPONENT = %.2f;

}  // namespace epcontact::calibration
""" % (", ".join(cases), k, n)
    with open(HEADER, "w") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--fem-dir", default=os.path.join(HERE, "fem_pairs"))
    ap.add_argument("--dry-run", action="store_true", help="print the fit, do not write the header")
    ap.add_argument("--cases", nargs="*", default=None,
                    help="the fit-role pairs to fit on (default: every one with a non-zero indentation share); the "
                         "header lists them")
    a = ap.parse_args()
    library = epc_ctypes.Library(epc_ctypes.find_library(a.build))
    law_id = {name: law for law, name, _ in library.catalogue()}["rathbone"]
    cases, _ = fem_cases.load_cases(a.fem_dir)
    fit = fit_cases(cases, a.cases)
    if not fit:
        sys.exit("no fit-role pair case with a non-zero indentation share in " + a.fem_dir)
    print("fit cases:", ", ".join("%s (iota %.3f)" % (c.name, indentation_share(c)) for c in fit))
    best = None
    for n in (1.0, 1.5, 2.0, 2.5, 3.0):      # the recovery exponent on a coarse grid, k by golden section
        k = golden(lambda v: score(library, law_id, fit, v, n)[0], 0.0, 8.0)
        s, rows = score(library, law_id, fit, k, n)
        print("n = %.1f: k = %.3f, worst error/target %.3f" % (n, k, s))
        if best is None or s < best[0]:
            best = (s, k, n, rows)
    s, k, n, rows = best
    print("chosen: k = %.3f, n = %.1f (worst error/target %.3f)" % (k, n, s))
    for name, e in rows:
        print("  %s: " % name + ", ".join("%s %.2f %%" % (b, 100 * v) for b, v in e.items() if v is not None))
    if not a.dry_run:
        write_header(k, n, [c.name for c in fit])
        print("wrote", HEADER)


if __name__ == "__main__":
    main()
