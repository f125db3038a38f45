#!/usr/bin/env python3
"""Study of pair rules for rathbone (calibration 2) that also describe a pair whose harder body has the same E.

    /usr/bin/python3 core/calibration/pair_rule_study.py [--build build] [--refit] [--holdout]

What it shows. The present rule (rathbone_pair_rule.hpp: load factor C = 1 + k iota min(delta/R*, 0.15), elastic
recovery times C(delta_m)^n; fit_pair_rule.py) describes an elastic sphere on a softer one (E ratio 20), but not
sy3_r1 (equal E and radii, yield stresses 3:1): there it is 7.6 % off in loading and 18.5 % in residual overlap, and
refitting k and n with sy3_r1 makes every pair worse. The FEM of sy3_r1 against the plain mapping (R*, E*, the body
that yields first, i.e. two spheres of the softer material) is stiffer from just above yield on: by 1.3, 2.9, 5.8,
7.6 and 8.6 % at 2, 5, 20, 50 and 150 delta_y, 0.11-0.12 times the residual fraction rho of those maxima, at
delta/R* of only 0.0012 at 5 delta_y; the plain residual overlap is larger by 0.2 to 2.1 delta_y (19 % at
5 delta_y, 1.8 % at 150) and the FEM's elastic recovery 5.5-9.6 % larger than the plain one. The indentation
factor grows with delta/R* and cannot give that; this grows with plasticity instead.
The candidates, every one listed in FORMS with its fit-case errors:

  * the two bodies in series at one force. Hertz splits the approach of two elastic bodies in proportion to their
    compliances c = (1 - nu^2)/E at one contact radius and pressure, and the plain mapping is exactly the yielding
    body s as a sphere of radius R* (c_s + c_o)/c_s on a rigid flat taking the share c_s/(c_s + c_o) of the
    approach on every branch, the other body o the rest as if it yielded as s does. If o carries only the elastic
    part of that, (c_o/c_s)(delta_s - (1 - h) delta_res,s), h = 1 - p_s/p_o, the pair's overlap is
    delta = delta~ - lambda delta_res~(delta~), lambda = m h c_o/(c_s + c_o), in the plain law's overlap delta~ (force
    = the plain law's at delta~, solved by fixed point on virgin loading; the unloading branch shifted by
    lambda delta_res~; residual (1 - lambda) times the plain one; lambda = 0 for a rigid flat and for equal yield
    pressures). As derived (m = 1, o elastic) it is far too stiff for sy3_r1 (loading 32 %): the harder body of
    sy3_r1 (E/sigma_y 100) takes much of the plastic approach too. With m fitted (0.2-0.4 for c_o/(c_s+c_o)) it
    gets the trend: the stiffening grows as rho(x);
  * no indentation between bodies of equal E: iota' = iota g_c, g_c = max((c_s - c_o)/(c_s + c_o), 0) (a body that is
    not elastically stiffer does not keep its curvature); and the series term weighted so that it vanishes for an
    elastically much stiffer body, (c_o/(c_s+c_o))^a: a = 1 costs the E-ratio-20 pairs up to 2 points, a = 2 up to
    0.07, a = 3 0.01, a = 4 0.001 (the data hold one equal-E pair and one E ratio: a is not measured, only
    bounded from below);
  * the closed-form variant (closed = 1; no solve, cheap in the law): the series shift replaced by a load factor
    D(x) = 1 + mu (1 - 1/sqrt(x))^2 above yield (C^1 there; rho/(1 - 1/sqrt(x))^2 = 0.83, 0.86, 0.92 at 5, 20,
    150 delta_y in same_r1_e300's FEM), mu = m h (c_o/(c_s+c_o))^a, on every branch with C, and the recovery times
    1 + r mu (1 - 1/sqrt(x_m))^(1/2) (1 at yield, so the branch leaves a maximum just above yield at F_m; a
    constant factor does not);
  * the chosen rule, H8: C(delta) D(delta) on every branch, recovery times C(delta_m)^n (1 + r mu w(x_m)),
    w = (1 - 1/sqrt(x_m))^(1/2), C with k iota', k = 2.163 * 21/19 (today's k iota for the E-ratio-20 pairs, where
    g_c = 19/21), n = 2, a = 4, and mu, r fitted on the three fit pairs (m = 2.456, r = 0.683: mu = 0.102 for
    sy3_r1, 1.3e-5 for the E-ratio-20 pairs). It keeps the iota = 0 path: h = 0 (identical bodies, equal yield
    pressures) gives mu = 0 and iota' = 0, a rigid flat c_o = 0 and iota = 0: the plain law (checked on
    same_r1_e300). Continuous in the materials (h, c_o/(c_s+c_o) and g_c are).

Each candidate runs on top of the compiled plain mapping (pair_rule = 1) through ctypes, as fit_pair_rule.py's
emulation does (force factor on the plain force, the turning state rewritten for the scaled recovery; the law's own
slope bound on rho, which the law would apply after the scaling, is not emulated: it does not act at the FEM's
maxima of 5 delta_y and above). Scores: bench/force_errors.py (per branch, worst over the FEM path) against the
targets loading 3 %, residual overlap 4 %, unloading and re-loading 3 % of F_max; fits minimise the largest
error/target over the fit-role pairs with iota > 0 (plus 0.05 times the mean, as tie-breaker). For the fit pairs it
also prints the quasi-static restitution e = sqrt(W_unl/W_load) at each FEM maximum, the FEM's (the reference of
tests/dem/test_dem_pairs.cpp) and that of the plain mapping, today's rule and the chosen one. The held-out pairs are
scored only with --holdout, for the chosen rule.
"""
import argparse
import os
import sys

import numpy as np
from scipy.optimize import minimize

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "bench"))
sys.path.insert(0, HERE)
import epc_ctypes     # noqa: E402
import fem_cases      # noqa: E402
import force_errors   # noqa: E402
import fit_pair_rule  # noqa: E402

TARGETS = fit_pair_rule.TARGETS
RATIO_HOLD = fit_pair_rule.RATIO_HOLD
TINY = 1e-12


def pair_terms(case):
    """(h, compliance share of the other body c_o/(c_s + c_o), iota) of a pair case (the default A_y)."""
    bodies = []
    for E, nu, sy in case.materials:
        bodies.append((fit_pair_rule.yield_pressure(nu, sy), (1.0 - nu * nu) / E))
    (p1, c1), (p2, c2) = bodies
    s, o = (1, 0) if p2 < p1 else (0, 1)
    h = max(1.0 - bodies[s][0] / bodies[o][0], 0.0)
    return h, bodies[o][1] / (bodies[s][1] + bodies[o][1]), fit_pair_rule.indentation_share(case)


class SeriesContact:
    """The candidate rule on top of a plain-mapping contact (module docstring). State: (plain state, delta_m of the
    pair, or None in unloading mode)."""

    def __init__(self, plain, probe, radius, lam, k_iota, n, recovery=1.0, mu=0.0, yield_overlap=1.0, j=0.0, rw=0.0,
                 residual_scale=1.0):
        self.plain, self.probe, self.radius = plain, probe, radius
        self.lam, self.k_iota, self.n, self.recovery = lam, k_iota, n, recovery
        self.mu, self.yield_overlap, self.j, self.rw = mu, yield_overlap, j, rw
        self.residual_scale = residual_scale
        self.peak = 0.0          # the pair's delta_m (virgin mode)

    def factor(self, overlap):
        return 1.0 + self.k_iota * min(max(overlap, 0.0) / self.radius, RATIO_HOLD)

    def plastic_factor(self, overlap):
        """D = 1 + mu (1 - 1/sqrt(x))^2 above yield, 1 below (C^1 at yield); 1 for mu = 0."""
        if self.mu > 0.0 and overlap > self.yield_overlap:
            return 1.0 + self.mu * (1.0 - np.sqrt(self.yield_overlap / overlap)) ** 2
        return 1.0

    def force_factor(self, overlap):
        """C(delta) D(delta)."""
        return self.factor(overlap) * self.plastic_factor(overlap)

    def rewrite(self, peak, turned):
        """Today's recovery scaling at a turning point: state (delta_res, B, A) -> recovery times C(delta_m)^n."""
        weight = max(1.0 - np.sqrt(self.yield_overlap / peak), 0.0) ** self.rw if self.rw > 0.0 else 1.0
        K = self.factor(peak) ** self.n * (1.0 + (self.recovery - 1.0) * weight) * self.plastic_factor(peak) ** self.j
        if K == 1.0 and self.residual_scale == 1.0:
            return list(turned)
        residual = max(peak - K * (peak - turned[0]), 0.0) * self.residual_scale
        K = (peak - residual) / (peak - turned[0])   # the branch still starts at F_m
        return [residual, turned[1] / K ** 2, turned[2] / K ** 1.5]

    def residual_of(self, plain_overlap):
        """delta_res~ a turning point at delta~ (on the virgin curve) would give, with today's recovery scaling."""
        self.probe.reset()
        self.probe.update(plain_overlap)
        before = self.probe.get_state()
        self.probe.update(plain_overlap * (1.0 - TINY))
        after = self.probe.get_state()
        if after[2] <= 0.0:
            return 0.0, before
        return self.rewrite(plain_overlap, after)[0], before

    def virgin(self, overlap):
        """delta~ with delta~ - lambda delta_res~(delta~) = overlap (fixed point; lambda rho < 1/3, rho' small)."""
        if self.lam == 0.0 or overlap <= 0.0:
            return overlap
        plain_overlap = overlap
        for _ in range(60):
            res, _ = self.residual_of(plain_overlap)
            nxt = overlap + self.lam * res
            if abs(nxt - plain_overlap) <= 1e-13 * overlap:
                return nxt
            plain_overlap = nxt
        return plain_overlap

    def update(self, overlap):
        state = self.plain.get_state()
        if state[2] == 0.0 and overlap >= self.peak:           # virgin loading, a new maximum
            plain_overlap = self.virgin(overlap)
            self.peak = overlap
            force = self.plain.update(plain_overlap)
            return force * self.force_factor(plain_overlap)
        if state[2] == 0.0:                                    # first step below the maximum: the turning point
            peak_plain = state[0]
            self.plain.update(peak_plain * (1.0 - TINY))
            turned = self.plain.get_state()
            if turned[2] > 0.0:
                self.plain.set_state(self.rewrite(peak_plain, turned))
            state = self.plain.get_state()
        shift = self.lam * state[0] if state[2] > 0.0 else 0.0
        plain_overlap = overlap + shift
        force = self.plain.update(plain_overlap)
        after = self.plain.get_state()
        if state[2] > 0.0 and after[2] == 0.0:                 # re-loading rejoined the virgin curve
            self.peak = overlap
        return force * self.force_factor(plain_overlap)

    def path(self, overlaps):
        return [self.update(float(d)) for d in overlaps]

    def get_state(self):
        return (list(self.plain.get_state()), self.peak)

    def set_state(self, state):
        plain_state, self.peak = state
        self.plain.set_state(plain_state)


class SeriesLaw:
    def __init__(self, plain_law, lam, k_iota, n, recovery=1.0, mu=0.0, j=0.0, rw=0.0, residual_scale=1.0):
        self.plain_law, self.lam, self.k_iota, self.n, self.recovery, self.mu = plain_law, lam, k_iota, n, recovery, mu
        self.j, self.rw, self.residual_scale = j, rw, residual_scale

    def contact(self, radius):
        return SeriesContact(self.plain_law.contact(radius), self.plain_law.contact(radius), radius, self.lam,
                             self.k_iota, self.n, self.recovery, self.mu, self.plain_law.scales(radius).yield_overlap,
                             self.j, self.rw, self.residual_scale)


DEFAULTS = dict(m=0.0, a=1.0, k=0.0, n=0.0, q=0.0, g=0.0, r=0.0, j=0.0, rw=0.0, res=0.0, closed=0)
PARAMETER_BOUNDS = dict(m=(0.0, 3.0), a=(0.0, 4.0), k=(0.0, 10.0), n=(0.0, 6.0), q=(0.0, 6.0), g=(0.0, 6.0),
                        r=(-5.0, 20.0), j=(0.0, 20.0), rw=(0.0, 4.0), res=(-5.0, 5.0))


def rule_terms(case, p):
    """(lambda, k iota', recovery coefficient 1 + r lambda, mu) of the candidate with parameters p (module docstring):
    lambda = m h (c_o/(c_s+c_o))^a, iota' = iota (1 - c_o/(c_s+c_o))^q max((c_s - c_o)/(c_s + c_o), 0)^g; the
    recovery is times 1 + r lambda (1 - 1/sqrt(x_m))^rw at a turning point (rw = 0: a constant factor). Other
    parameters: j (recovery also times D(delta_m)^j), res (residual overlap times 1 - res lambda)."""
    h, share_o, iota = pair_terms(case)
    lam = p["m"] * h * share_o ** p["a"]
    contrast = max(1.0 - 2.0 * share_o, 0.0)
    iota_ = iota * (1.0 - share_o) ** p["q"] * (contrast ** p["g"] if p["g"] > 0.0 else 1.0)
    if p["closed"]:   # the closed-form variant: no shift, a load factor D(x) = 1 + mu (1 - 1/sqrt(x))^2, mu = lambda
        return 0.0, p["k"] * iota_, 1.0 + p["r"] * lam, lam
    return lam, p["k"] * iota_, 1.0 + p["r"] * lam, 0.0


class Study:
    def __init__(self, library, law_id, cases):
        self.cases = cases
        self.plain = {}
        for c in cases:
            m1, m2 = c.materials
            self.plain[c.name] = library.law(law_id, *m1, material2=m2, parameters=(0.0, c.radius_ratio, 1.0))

    def errors(self, case, p):
        lam, k_iota, recovery, mu = rule_terms(case, p)
        law = SeriesLaw(self.plain[case.name], lam, k_iota, p["n"], recovery, mu, p["j"], p["rw"],
                        1.0 - p["res"] * max(lam, mu))
        r = force_errors.force_errors(law, case)
        return {b: r[b + "_max"] for b in TARGETS}

    def score(self, p, cases=None):
        """(largest error/target, rows, mean error/target) over the cases."""
        p = dict(DEFAULTS, **p)
        worst, rows, ratios = 0.0, [], []
        for case in cases or self.cases:
            e = self.errors(case, p)
            rows.append((case.name, e))
            ratios += [e[b] / TARGETS[b] for b in TARGETS if e[b] is not None]
        return max(ratios), rows, float(np.mean(ratios))


def table(title, rows):
    print(title)
    for name, e in rows:
        print("  %-22s load %5.2f  unl %5.2f  reload %5.2f  residual %5.2f %%"
              % (name, 100 * e["loading"], 100 * e["unloading"], 100 * e["reloading"], 100 * e["residual"]))


def fit(study, free, fixed, start, maxfev=300):
    """Minimise the largest error/target over the free parameters (Nelder-Mead within PARAMETER_BOUNDS), plus 0.05
    times the mean error/target: the largest is often set by one branch the free parameters do not reach (the
    loading of the E-ratio-20 pairs, fixed by k alone), and the mean then picks the best of the many equal minima."""
    def unpack(v):
        p = dict(DEFAULTS, **fixed)
        p.update(zip(free, v))
        return p

    def objective(v):
        p = unpack(v)
        if any(not (PARAMETER_BOUNDS[x][0] <= p[x] <= PARAMETER_BOUNDS[x][1]) for x in free):
            return 1e9
        worst, _, mean = study.score(p)
        return worst + 0.05 * mean

    r = minimize(objective, [start[x] for x in free], method="Nelder-Mead",
                 options={"xatol": 1e-3, "fatol": 1e-4, "maxfev": maxfev})
    p = unpack(r.x)
    return p, study.score(p)


# Every candidate tried, in the order tried: (label, what it is, free parameters of its fit, the parameters found).
# "-" as free: not fitted (the values given). The table main() prints is computed from these parameters; --refit
# re-runs each fit from them (Nelder-Mead, 120-300 evaluations of the three fit pairs each: 2-5 minutes a form on a
# loaded machine).
TODAY_K, TODAY_N = fit_pair_rule.header_constants(open(fit_pair_rule.HEADER).read())
FORMS = [
    ("plain", "the plain mapping (pair_rule = 1)", "-", {}),
    ("today", "today's rule, k and n of rathbone_pair_rule.hpp (fitted on the two E-ratio-20 pairs)", "-",
     dict(k=TODAY_K, n=TODAY_N)),
    ("today-refit", "today's rule, k and n refitted on the three fit pairs", "k,n", dict(k=2.5487, n=3.2459)),
    ("series", "the series model as derived: lambda = h c_o/(c_s+c_o) (m = 1), no load factor", "-", dict(m=1.0)),
    ("series+today", "the series model with today's load factor and recovery", "-", dict(m=1.0, k=2.163, n=2.0)),
    ("series+today, q = 1", "the same, iota' = iota (1 - c_o/(c_s+c_o))", "-", dict(m=1.0, k=2.163, n=2.0, q=1.0)),
    ("A", "lambda = m h c_o/(c_s+c_o) with today's load factor and recovery", "m,k,n",
     dict(m=0.399, k=1.2989, n=2.4909)),
    ("E", "A, iota' = iota g_c (g_c = max((c_s-c_o)/(c_s+c_o), 0): no indentation between equal E), recovery "
          "also times 1 + r lambda", "m,r,k,n", dict(m=0.2208, r=0.7927, k=2.0546, n=2.1788, g=1.0)),
    ("F", "E with lambda = m h (c_o/(c_s+c_o))^2", "m,r,k,n",
     dict(m=0.3976, r=0.7392, k=2.3616, n=2.2895, g=1.0, a=2.0)),
    ("G", "E with the exponent a of c_o/(c_s+c_o) in lambda free", "m,a,r,k,n",
     dict(m=0.2946, a=1.5762, r=0.8002, k=2.3126, n=2.0994, g=1.0)),
    ("F2", "F refitted with the mean as tie-breaker", "m,r,k,n",
     dict(m=0.4766, r=0.4685, k=2.3558, n=2.1941, g=1.0, a=2.0)),
    ("H", "F2's terms as the closed-form variant (no shift: load factor D(x) = 1 + lambda (1 - 1/sqrt(x))^2)",
     "m,r,k,n", dict(m=0.4931, r=0.7433, k=2.3557, n=2.2747, g=1.0, a=2.0, closed=1)),
    ("F3", "F with k g_c and n of today's rule on the E-ratio-20 pairs (k = 2.163 21/19, n = 2)", "m,r",
     dict(m=0.3944, r=0.725, k=2.390684, n=2.0, g=1.0, a=2.0)),
    ("H3", "H with k and n as F3", "m,r", dict(m=0.4282, r=0.8599, k=2.390684, n=2.0, g=1.0, a=2.0, closed=1)),
    ("F4", "F3 with lambda = m h (c_o/(c_s+c_o))^3 (1.1e-4 m h for E ratio 20: those pairs keep today's errors)",
     "m,r", dict(m=0.9585, r=0.4334, k=2.390684, n=2.0, g=1.0, a=3.0)),
    ("H4", "H3 with lambda = m h (c_o/(c_s+c_o))^3 (closed form; the constant recovery factor 1 + r lambda makes the "
           "unloading start below F_m after a maximum just above yield: 8.5 % at 1.0001 delta_y)", "m,r",
     dict(m=1.2285, r=0.5993, k=2.390684, n=2.0, g=1.0, a=3.0, closed=1)),
    ("H4, j = 2", "H4 with the recovery times D(delta_m)^2 instead of 1 + r lambda", "-",
     dict(m=1.2285, j=2.0, k=2.390684, n=2.0, g=1.0, a=3.0, closed=1)),
    ("H5", "H4 with the recovery factor 1 + r lambda (1 - 1/sqrt(x_m)), 1 at yield", "m,r",
     dict(m=1.2286, r=0.9268, rw=1.0, k=2.390684, n=2.0, g=1.0, a=3.0, closed=1)),
    ("F5", "F4 with the recovery factor of H5", "m,r",
     dict(m=0.8283, r=1.0283, rw=1.0, k=2.390684, n=2.0, g=1.0, a=3.0)),
    ("H6", "H4 with the recovery factor 1 + r lambda (1 - 1/sqrt(x_m))^(1/2), 1 at yield", "m,r",
     dict(m=1.2281, r=0.6827, rw=0.5, k=2.390684, n=2.0, g=1.0, a=3.0, closed=1)),
    ("H8", "H6 with mu = m h (c_o/(c_s+c_o))^4 (6e-6 m h for E ratio 20: those pairs within 0.001 points of today's); "
           "m = 2 x H6's gives sy3_r1 the same mu, r as H6", "-",
     dict(m=2.4562, r=0.6827, rw=0.5, k=2.390684, n=2.0, g=1.0, a=4.0, closed=1)),
    ("H4, residual", "H4's load factor, the residual overlap times 1 - 1.5 lambda instead of a larger recovery (a "
                     "factor on delta_res moves the large maxima by as much as the small ones)", "-",
     dict(m=1.2285, res=1.5, k=2.390684, n=2.0, g=1.0, a=3.0, closed=1)),
]
CHOSEN = "H8"


def fem_restitution(case):
    """[(delta_m/delta_y, e)] of the FEM's quasi-static energy balance at each maximum that is fully unloaded:
    e = sqrt(W_unl/W_load), W_load the work of the virgin (loading-row) curve up to delta_m, W_unl that its
    unloading branch returns (the reference of tests/dem/test_dem_pairs.cpp)."""
    phase = np.array(case.phase)
    virgin = phase == "loading"
    dv, fv = case.overlap[virgin], case.force[virgin]
    out = []
    for name, start, stop in case.segments():
        if name != "unloading":
            continue
        top = case.peak_row(start)
        d, f = case.overlap[top:stop], case.force[top:stop]
        if f[-1] > 1e-6 * f[0]:
            continue                                 # a partial unloading
        dm = float(d[0])
        grid = np.linspace(0.0, dm, 4001)
        w_load = np.trapz(np.interp(grid, np.concatenate(([0.0], dv)), np.concatenate(([0.0], fv))), grid)
        out.append((dm / case.delta_y, float(np.sqrt(-np.trapz(f, d) / w_load)), dm))
    return out


def law_restitution(law, case, peak):
    """e = sqrt(W_unl/W_load) of a law (an emulated rule) loaded from zero to peak and unloaded to zero."""
    contact = law.contact(case.R)
    d = np.linspace(0.0, peak, 4001)
    w_load = np.trapz(contact.path(d), d)
    du = np.linspace(peak, 0.0, 8001)
    return float(np.sqrt(-np.trapz(contact.path(du), du) / w_load))


def restitution_table(study, case, forms):
    """The FEM's e at each maximum of the case and the e of each form's rule at that maximum (the same maximum, so
    the figures differ slightly from an impact's, which reaches the law's own maximum for the FEM's energy)."""
    print("%s: quasi-static restitution at the FEM maxima, FEM e and per rule e (error)" % case.name)
    for xm, e_fem, dm in fem_restitution(case):
        cells = []
        for label, p in forms:
            p = dict(DEFAULTS, **p)
            lam, k_iota, recovery, mu = rule_terms(case, p)
            law = SeriesLaw(study.plain[case.name], lam, k_iota, p["n"], recovery, mu, p["j"], p["rw"],
                            1.0 - p["res"] * max(lam, mu))
            e = law_restitution(law, case, dm)
            cells.append("%s %.4f (%+.2f %%)" % (label, e, 100.0 * (e / e_fem - 1.0)))
        print("  %6.1f delta_y: FEM %.4f | %s" % (xm, e_fem, " | ".join(cells)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--fem-dir", default=os.path.join(HERE, "fem_pairs"))
    ap.add_argument("--refit", action="store_true", help="re-run every fit (slow) instead of using the recorded values")
    ap.add_argument("--holdout", action="store_true", help="also score the held-out pairs with the chosen rule")
    a = ap.parse_args()
    library = epc_ctypes.Library(epc_ctypes.find_library(a.build))
    law_id = {name: law for law, name, _ in library.catalogue()}["rathbone"]
    cases, _ = fem_cases.load_cases(a.fem_dir)
    pairs = [c for c in cases if c.kind == "pair"]
    fit_cases = [c for c in pairs if c.role == "fit" and pair_terms(c)[2] > 0.0]
    study = Study(library, law_id, fit_cases)
    for c in pairs:
        h, share, iota = pair_terms(c)
        print("%s (%s): h %.3f, c_o/(c_s+c_o) %.3f, iota %.3f" % (c.name, c.role, h, share, iota))
    chosen = None
    for label, text, free, p in FORMS:
        if a.refit and free != "-":
            p, _ = fit(study, free.split(","), {x: v for x, v in p.items() if x not in free.split(",")}, p)
        worst, rows, mean = study.score(p)
        table("%s: %s\n  parameters %s; worst error/target %.3f, mean %.3f"
              % (label, text, ", ".join("%s %.4g" % kv for kv in sorted(p.items())), worst, mean), rows)
        if label == CHOSEN:
            chosen = p
    todays = FORMS[1][3]
    for c in fit_cases:
        restitution_table(study, c, (("plain", {}), ("today", todays), (CHOSEN, chosen)))
    same = [c for c in pairs if pair_terms(c)[0] == 0.0]
    for c in same:   # h = 0: lambda = 0 and iota = 0, so the rule must be the plain mapping itself
        plain = study.score({}, [c])[1][0][1] if c in fit_cases else Study(library, law_id, [c]).score({})[1][0][1]
        ours = Study(library, law_id, [c]).score(chosen)[1][0][1]
        print("%s (h = 0): %s" % (c.name, "identical to the plain mapping" if ours == plain else "DIFFERS"))
    if a.holdout:
        held = [c for c in pairs if c.role == "holdout"]
        for label, p in (("plain", {}), ("today", FORMS[1][3]), (CHOSEN, chosen)):
            table("held out, %s:" % label, Study(library, law_id, held).score(p)[1])


if __name__ == "__main__":
    main()
