#!/usr/bin/env python3
"""Form study and fit of calibration set 2 of the `rathbone` law on the whole-hemisphere FEM reference
(core/calibration/fem_hemisphere, NLGEOM, delta = centre approach).

    /usr/bin/python3 core/calibration/form_study.py            # leave-one-grid-case-out cross-validation
    /usr/bin/python3 core/calibration/form_study.py --final    # + the held-out cases, once, with the final fit

The forms are chosen by leave-one-grid-case-out cross-validation on the `role: fit` cases only: every variant is
fitted on all grid cases but one and judged on the one left out. The held-out cases (`role: holdout`) are read only
with --final, after the choice, and only to report the errors of the final constants (fitted on every grid case).
fit_rathbone.py calls fit_set2() of this module to write the constants header.

Law (calibration set 2), x = delta/delta_y, s = sqrt(x), t = max(s - 1, 0), eps = delta_y/R, Q = sqrt(delta/R):
  virgin    F = F_y s^3 (1 + a t)/(1 + a t + b t^2 + d t^3) (1 + kappa Q)/(1 + g Q^3)
  residual  rho = delta_res/delta_max = c (1 - x_h^-p)^n (1 + k eps x_h),  x_h = min(x_m, x_hold)
  unloading F = F_max S(delta)/S(delta_max) r^1.5 (1 + w - w sqrt r), r = (delta - delta_res)/(delta_max - delta_res),
            S = (1 + kappa Q)/(1 + g Q^3) the size factor of the virgin curve,
            w = w_inf (1 - x_h^-q) (1 - k_w sqrt(eps x_h)) clipped to [0, W_MAX]
  every coefficient P = P0 + P_Y Y + P_nu (nu - 0.3), Y = 10 sqrt(eps).
"""
import argparse
import math
import os
import sys

import numpy as np
from scipy.optimize import least_squares

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fem_data_io as io  # noqa: E402

DATA = os.path.join(HERE, 'fem_hemisphere')
RHO_MAX = 0.95       # upper bound of delta_res/delta_max (a safety clip; the fit stays below it, see the checks)
Y_MAX = 0.8          # coefficients are evaluated with Y in [0, Y_MAX] (E/sigma_y >~ 28) and nu in [NU_MIN, NU_MAX]
NU_MIN, NU_MAX = 0.15, 0.45
W_MAX = 0.5          # largest linear share of the unloading branch (kernel rule: re-loading rejoins beyond it)
X_HOLD_MAX = 225.0   # turning points beyond min(X_HOLD_MAX, RATIO_HOLD/eps) take rho and w from there
RATIO_HOLD = 0.15    # delta/R of that hold: 1.5 times the top of the data (delta/R = 0.1)
LOAD_KEYS = ('a', 'b', 'd', 'kappa', 'g')
RES_KEYS = ('c', 'p', 'n', 'k')
UNL_KEYS = ('w_inf', 'q', 'k_w')


# ------------------------------------------------------------------------------------------------------- data
def case_props(c):
    h = c['hdr']
    eps = h['delta_y_m'] / h['R_m']
    return dict(tag=c['tag'], nu=h['nu'], eps=eps, Y=10.0 * math.sqrt(eps), dy=h['delta_y_m'], Fy=h['F_y_N'],
                R=h['R_m'], ratio=h['E_over_sigma_y'])


def load_cases(folder=DATA, roles=('fit',)):
    out = []
    for tag, c in sorted(io.load_all(folder).items()):
        if c['hdr'].get('role') in roles and c['hdr'].get('kind') == 'cyclic':
            c['props'] = case_props(c)
            out.append(c)
    return out


def coefficient(C, key, Y, nu):
    c = C[key]
    return c[0] + c[1] * Y + c[2] * (nu - 0.3)


# ------------------------------------------------------------------------------------------------------- law
def law_params(C, Y, nu, eps):
    Y, nu = min(max(Y, 0.0), Y_MAX), min(max(nu, NU_MIN), NU_MAX)
    p = {k: coefficient(C, k, Y, nu) for k in LOAD_KEYS + RES_KEYS + UNL_KEYS}
    p['eps'] = eps
    p['x_hold'] = min(max(RATIO_HOLD / eps, 2.0), X_HOLD_MAX)
    return p


def size_factor(p, x):
    """The finite-sphere factor S = (1 + kappa Q)/(1 + g Q^3), Q = sqrt(delta/R), held beyond delta/R = RATIO_HOLD:
    the virgin curve carries it, and so does the unloading branch, relative to its value at delta_max (so that an
    unloading from just above yield retraces the virgin curve, as one from below yield does)."""
    q = np.sqrt(p['eps']) * np.minimum(np.sqrt(np.asarray(x, float)), math.sqrt(RATIO_HOLD / p['eps']))
    return (1.0 + p['kappa'] * q) / (1.0 + p['g'] * q ** 3)


def virgin(p, x):
    """F/F_y and d(F/F_y)/dx at x = delta/delta_y (array)."""
    x = np.asarray(x, float)
    s = np.sqrt(x)
    t = np.maximum(s - 1.0, 0.0)
    a, b, d = p['a'], p['b'], p['d']
    num = 1.0 + a * t
    den = num + b * t * t + d * t ** 3
    shape = num / den
    q = np.sqrt(p['eps']) * np.minimum(s, math.sqrt(RATIO_HOLD / p['eps']))   # held beyond delta/R = RATIO_HOLD
    size = (1.0 + p['kappa'] * q) / (1.0 + p['g'] * q ** 3)
    return x * s * shape * size


def virgin_exponent(p, x):
    """Local exponent d ln F / d ln x of the virgin curve (central difference; the C++ law uses its exact stiffness)."""
    h = 1e-6
    return (math.log(float(virgin(p, x * (1 + h)))) - math.log(float(virgin(p, x * (1 - h))))) / (
        math.log(1 + h) - math.log(1 - h))


def turning(p, xm):
    """(rho, w) of a turning point at x_m > 1: the fitted relations, with rho raised where needed so that the
    unloading branch leaves delta_max at least as steeply as the virgin curve: both carry the size factor S, so
    1.5 - w/2 >= n (1 - rho) with n the local exponent of the virgin curve without S (<= 1.5; the floor is 0 at
    x_m = 1 and acts only just above yield)."""
    rho = float(residual_ratio(p, xm))
    w = float(unload_w(p, xm))
    h = 1e-6
    n = virgin_exponent(p, xm) - (math.log(float(size_factor(p, xm * (1 + h)))) - math.log(
        float(size_factor(p, xm * (1 - h))))) / (math.log(1 + h) - math.log(1 - h))
    floor = 1.0 - (1.5 - 0.5 * w) / n
    return min(max(rho, floor), RHO_MAX), w


def residual_ratio(p, xm):
    xh = np.minimum(xm, p['x_hold'])
    return np.minimum(p['c'] * (1.0 - xh ** (-p['p'])) ** p['n'] * (1.0 + p['k'] * p['eps'] * xh), RHO_MAX)


def unload_w(p, xm):
    xh = np.minimum(xm, p['x_hold'])
    w = p['w_inf'] * (1.0 - xh ** (-p['q'])) * (1.0 - p['k_w'] * np.sqrt(p['eps'] * xh))
    return np.clip(w, 0.0, W_MAX)


def unload_shape(w, r):
    return r ** 1.5 * (1.0 + w - w * np.sqrt(r))


def path(p, x):
    """The kernel's rules along a path of x (= delta/delta_y): F/F_y at every point."""
    tau = W_MAX / (1.0 + W_MAX)
    xm, fm, mode, out = 0.0, 0.0, 0, []
    res = A = B = 0.0
    for xi in x:
        if mode == 1:
            u = xi - res
            if u > 0:
                fu = float(size_factor(p, xi)) * u * math.sqrt(u) * (A - B * math.sqrt(u))
                fv = float(virgin(p, xi))
                if fv <= fu or B * math.sqrt(u) >= tau * A:
                    mode = 0
                    xm, fm = xi, fv
                    out.append(fv)
                    continue
                out.append(fu)
            else:
                out.append(0.0)
            continue
        if xi >= xm:
            xm, fm = xi, float(virgin(p, xi))
            out.append(fm)
            continue
        if xm > 1.0:   # turning point
            rho, w = turning(p, xm)
            res = rho * xm
            um = xm - res
            sm = float(size_factor(p, xm))
            A = fm * (1.0 + w) / (sm * um ** 1.5)
            B = fm * w / (sm * um ** 2)
            mode = 1
            u = xi - res
            out.append(float(size_factor(p, xi)) * u * math.sqrt(u) * (A - B * math.sqrt(u)) if u > 0 else 0.0)
        else:
            out.append(float(virgin(p, xi)))
    return np.array(out)


# ------------------------------------------------------------------------------------------------------- fits
def _pack(masks):
    """masks: key -> (use_Y, use_nu). Returns index list for each key of the free parameters."""
    layout, n = {}, 0
    for k, (uy, un) in masks.items():
        idx = [n]; n += 1
        idx.append(n if uy else None); n += 1 if uy else 0
        idx.append(n if un else None); n += 1 if un else 0
        layout[k] = idx
    return layout, n


def _unpack(layout, v):
    return {k: [v[i] if i is not None else 0.0 for i in idx] for k, idx in layout.items()}


def loading_points(c, x_min=0.2):
    x, f = io.virgin(c)
    s = x >= x_min
    return x[s], f[s]


def fit_loading(cases, masks, x0=None):
    layout, n = _pack(masks)
    data = [(c['props'], *loading_points(c)) for c in cases]
    start = dict(a=1.4, b=0.2, d=0.0, kappa=0.5, g=0.0)
    d_idx = layout['d']
    half = 0.5 * (NU_MAX - NU_MIN)

    def unpack(v):
        """With a nu trend on d, its free parameters are d at Y = 0 and the two nu edges of the box (and d_Y):
        bounded >= 0 like d0 and d_Y, they keep d >= 0 over the whole clamped box, d being linear in Y and nu."""
        C = _unpack(layout, v)
        if d_idx[2] is not None:
            lo, hi = v[d_idx[0]], v[d_idx[2]]
            C['d'][0] = 0.5 * (lo + hi) - (0.5 * (NU_MIN + NU_MAX) - 0.3) * (hi - lo) / (2 * half)
            C['d'][2] = (hi - lo) / (2 * half)
        return C

    def res(v):
        C = unpack(v)
        out = []
        for pr, x, f in data:
            p = {k: coefficient(C, k, pr['Y'], pr['nu']) for k in LOAD_KEYS}
            p['eps'] = pr['eps']
            out.append((virgin(p, x) / f - 1.0) / math.sqrt(len(x)))
        return np.concatenate(out)
    v0 = np.zeros(n)
    for k, idx in layout.items():
        v0[idx[0]] = start[k]
    # d >= 0 at every Y >= 0 (d0 or d at both nu edges, and d_Y >= 0): with d < 0 the denominator would vanish at a
    # large overlap
    lower = np.full(n, -np.inf)
    for i in layout['d']:
        if i is not None:
            lower[i] = 0.0
            v0[i] = max(v0[i], 1e-6)
    r = least_squares(res, v0 if x0 is None else x0, bounds=(lower, np.full(n, np.inf)))
    return unpack(r.x)


def unloadings(c):
    pr = c['props']
    out = []
    for s in io.unload_segments(c):
        if s['full'] and s['dres'] is not None:
            out.append(dict(xm=s['dmax'] / pr['dy'], rho=s['dres'] / s['dmax'], seg=s))
    return out


def fit_residual(cases, masks):
    layout, n = _pack(masks)
    pts = [(c['props'], u['xm'], u['rho']) for c in cases for u in unloadings(c)]
    start = dict(c=1.0, p=0.5, n=1.5, k=0.0)

    def res(v):
        C = _unpack(layout, v)
        out = []
        for pr, xm, rho in pts:
            p = {k: coefficient(C, k, pr['Y'], pr['nu']) for k in RES_KEYS}
            p['eps'] = pr['eps']; p['x_hold'] = 1e300
            out.append(residual_ratio(p, xm) / rho - 1.0)
        return np.array(out)
    v0 = np.zeros(n)
    for k, idx in layout.items():
        v0[idx[0]] = start[k]
    r = least_squares(res, v0)
    return _unpack(layout, r.x)


def fit_unloading(cases, masks, C_load):
    """w on the FEM unloading branches (with the FEM delta_res and F_max: the shape alone), the branch carrying the
    size factor of the fitted virgin curve, S(delta)/S(delta_max)."""
    layout, n = _pack(masks)
    data = []
    for c in cases:
        pr = c['props']
        pl = {k: coefficient(C_load, k, min(max(pr['Y'], 0.0), Y_MAX), min(max(pr['nu'], NU_MIN), NU_MAX))
              for k in LOAD_KEYS}
        pl['eps'] = pr['eps']
        for u in unloadings(c):
            s = u['seg']
            dm, Fm, dr = s['dmax'], s['Fmax'], s['dres']
            pos = s['uF'] > 1e-6 * Fm
            r = (s['ud'][pos] - dr) / (dm - dr)
            g = s['uF'][pos] / Fm
            ok = r > 0
            ratio = size_factor(pl, s['ud'][pos][ok] / pr['dy']) / size_factor(pl, dm / pr['dy'])
            data.append((pr, u['xm'], r[ok], g[ok], ratio))
    start = dict(w_inf=0.5, q=1.0, k_w=1.0)

    def res(v):
        C = _unpack(layout, v)
        out = []
        for pr, xm, r, g, ratio in data:
            p = {k: coefficient(C, k, pr['Y'], pr['nu']) for k in UNL_KEYS}
            p['eps'] = pr['eps']; p['x_hold'] = 1e300
            out.append((ratio * unload_shape(unload_w(p, xm), r) - g) / math.sqrt(len(r)))
        return np.concatenate(out)
    v0 = np.zeros(n)
    for k, idx in layout.items():
        v0[idx[0]] = start[k]
    r = least_squares(res, v0)
    return _unpack(layout, r.x)


def fit_all(cases, variant):
    C = {}
    C.update(fit_loading(cases, variant['load']))
    C.update(fit_residual(cases, variant['res']))
    C.update(fit_unloading(cases, variant['unl'], C))
    return C


# ------------------------------------------------------------------------------------------------------- header
HEADER_KEYS = [('a', 'LOAD_A'), ('b', 'LOAD_B'), ('d', 'LOAD_D'), ('kappa', 'LOAD_KAPPA'), ('g', 'LOAD_G'),
               ('c', 'RES_C'), ('p', 'RES_P'), ('n', 'RES_N'), ('k', 'RES_K'),
               ('w_inf', 'UNL_W_INF'), ('q', 'UNL_Q'), ('k_w', 'UNL_K_W')]


def write_header(C, path, provenance):
    L = ['// GENERATED by core/calibration/fit_rathbone.py -- do not edit by hand.',
         '// Calibration set 2 of the rathbone law: OUR fit to CalculiX FEM of a whole elastic-perfectly plastic',
         '// hemisphere on a rigid flat, finite strain, delta = approach of the centre (core/calibration/fem_hemisphere).',
         '// NOT the constants of Rathbone et al. (2015).',
         '// ' + provenance,
         '// Coefficient P = P_C0 + P_CY Y + P_CNU (nu - 0.3), Y = 10 sqrt(eps), eps = delta_y/R of the sphere on a flat,',
         '// evaluated with Y clamped to [0, Y_MAX] and nu to [NU_MIN, NU_MAX]. x = delta/delta_y, s = sqrt x,',
         '// t = max(s - 1, 0), Q = sqrt(eps min(x, RATIO_HOLD/eps)):',
         '//   virgin    F = F_y s^3 (1 + a t)/(1 + a t + b t^2 + d t^3) (1 + kappa Q)/(1 + g Q^3)',
         '//   residual  rho = min(c (1 - x_h^-p)^n (1 + k eps x_h), RHO_MAX), x_h = min(x_m, X_HOLD_MAX, RATIO_HOLD/eps)',
         '//   unloading F = F_max S(delta)/S(delta_max) r^1.5 (1 + w - w sqrt r), S = (1 + kappa Q)/(1 + g Q^3),',
         '//             w = clamp(w_inf (1 - x_h^-q)(1 - k_w sqrt(eps x_h)), 0, W_MAX)',
         '// See core/calibration/README.md and the law, core/include/epcontact/core/laws/rathbone.hpp.',
         '#pragma once', '', 'namespace epcontact::calibration {', '',
         'inline constexpr double RATHBONE2_Y_MAX = %.17g;' % Y_MAX,
         'inline constexpr double RATHBONE2_NU_MIN = %.17g;' % NU_MIN,
         'inline constexpr double RATHBONE2_NU_MAX = %.17g;' % NU_MAX,
         'inline constexpr double RATHBONE2_RATIO_HOLD = %.17g;' % RATIO_HOLD,
         'inline constexpr double RATHBONE2_X_HOLD_MAX = %.17g;' % X_HOLD_MAX,
         'inline constexpr double RATHBONE2_RHO_MAX = %.17g;' % RHO_MAX,
         'inline constexpr double RATHBONE2_W_MAX = %.17g;' % W_MAX]
    for key, nm in HEADER_KEYS:
        c = C[key]
        L.append('inline constexpr double RATHBONE2_%s_C0 = %.17g;' % (nm, c[0]))
        L.append('inline constexpr double RATHBONE2_%s_CY = %.17g;' % (nm, c[1]))
        L.append('inline constexpr double RATHBONE2_%s_CNU = %.17g;' % (nm, c[2]))
    L += ['', '}  // namespace epcontact::calibration', '']
    with open(path, 'w') as f:
        f.write('\n'.join(L))


def checks(C, ratios=(25.0, 30.0, 60.0, 100.0, 300.0, 1000.0, 3000.0, 1e4)):
    """What the law needs of the constants over the whole clamped material box and every overlap up to R: a, b > 0,
    d, g >= 0, a virgin curve that rises, rho in (0, RHO_MAX], w in [0, W_MAX], and the unloading branch above the
    virgin curve between delta_max and the rejoin threshold (so that re-loading rejoins the virgin curve at delta_max).
    Returns a list of failures (empty = fine). (Below delta_max the kernel's F = min(F_unloading, F_virgin) keeps the
    force at or below the virgin curve whatever the branch does.)"""
    bad = []
    for ratio in ratios:
        for nu in (0.1, 0.15, 0.3, 0.45, 0.49):
            Ep = ratio / (1 - nu * nu)
            eps = (math.pi * 1.295 * math.exp(0.736 * nu) / (2 * Ep)) ** 2
            p = law_params(C, 10 * math.sqrt(eps), nu, eps)
            if not (p['a'] > 0 and p['b'] > 0 and p['d'] >= 0 and p['g'] >= 0):
                bad.append('coefficients at E/sy %g nu %g: %s' % (ratio, nu, p))
            x = np.geomspace(1e-3, 1.0 / eps, 4000)
            f = virgin(p, x)
            if not (np.all(np.isfinite(f)) and np.all(f > 0) and np.all(np.diff(f) > 0)):
                bad.append('virgin curve not positive and rising at E/sy %g nu %g' % (ratio, nu))
                continue
            tau = W_MAX / (1 + W_MAX)
            for xm in np.geomspace(1.0001, 1.0 / eps, 60):
                rho, w = turning(p, xm)
                if not (0 < rho <= RHO_MAX and 0 <= w <= W_MAX):
                    bad.append('rho %g w %g at E/sy %g nu %g x_m %g' % (rho, w, ratio, nu, xm))
                    continue
                fm = float(virgin(p, xm)); res = rho * xm; um = xm - res
                sm = float(size_factor(p, xm))
                A = fm * (1 + w) / (sm * um ** 1.5); B = fm * w / (sm * um ** 2)
                top = min((tau * A / B) ** 2 if B > 0 else 1e300, 1.0 / eps - res)
                u = np.linspace(um, max(top, um), 200)[1:]
                fu = size_factor(p, u + res) * u ** 1.5 * (A - B * np.sqrt(u))
                if len(u) and np.any(fu < virgin(p, u + res) * (1 - 1e-12)):
                    bad.append('unloading below virgin beyond delta_max at E/sy %g nu %g x_m %g' % (ratio, nu, xm))
    return bad


# ------------------------------------------------------------------------------------------------------- errors
def errors(C, c):
    pr = c['props']
    p = law_params(C, pr['Y'], pr['nu'], pr['eps'])
    x, f = io.virgin(c)
    s = x >= 1.0
    xl, fl = x[s], f[s]
    fs = io.smooth_virgin(xl, fl)
    fv = virgin(p, xl)
    e = dict(tag=c['tag'], load_raw=float(np.abs(fv / fl - 1).max()), load_trend=float(np.abs(fv / fs - 1).max()),
             load_rms=float(np.sqrt(np.mean((fv / fl - 1) ** 2))))
    el = (x >= 0.2) & (x <= 1.0)
    e['elastic'] = float(np.abs(virgin(p, x[el]) / f[el] - 1).max()) if el.any() else float('nan')
    xp = c['delta'] / pr['dy']
    Fp = c['F'] / pr['Fy']
    Fl = path(p, xp)
    res, unl, rel = [], [], []
    for sgm in io.unload_segments(c):
        i0 = sgm['start_index']
        nU, nR = len(sgm['ud']), len(sgm['rd'])
        Fm = sgm['Fmax'] / pr['Fy']
        unl.append(float(np.abs(Fl[i0:i0 + nU] - Fp[i0:i0 + nU]).max() / Fm))
        if nR:
            rel.append(float(np.abs(Fl[i0 + nU:i0 + nU + nR] - Fp[i0 + nU:i0 + nU + nR]).max() / Fm))
        if sgm['full'] and sgm['dres'] is not None:
            xm = sgm['dmax'] / pr['dy']
            res.append(float(residual_ratio(p, xm) * sgm['dmax'] / sgm['dres'] - 1.0))
    shape = []
    for u in unloadings(c):
        sg = u['seg']
        dm, Fm, dr = sg['dmax'], sg['Fmax'], sg['dres']
        r = np.maximum((sg['ud'] - dr) / (dm - dr), 0.0)
        ratio = size_factor(p, np.maximum(sg['ud'], 0.0) / pr['dy']) / size_factor(p, u['xm'])
        shape.append(float(np.abs(ratio * unload_shape(float(unload_w(p, u['xm'])), r) - sg['uF'] / Fm).max()))
    e['shape'] = max(shape) if shape else float('nan')
    e['residual'] = max(abs(v) for v in res) if res else float('nan')
    e['unloading'] = max(unl) if unl else float('nan')
    e['reloading'] = max(rel) if rel else float('nan')
    e['residual_list'] = res
    return e


def cross_validate(cases, variant):
    rows = []
    for i, c in enumerate(cases):
        C = fit_all(cases[:i] + cases[i + 1:], variant)
        rows.append(errors(C, c))
    return rows


CODE = dict(A=(True, True), Y=(True, False), V=(False, True), N=(False, False))
BRANCH_KEYS = dict(load=LOAD_KEYS, res=RES_KEYS, unl=UNL_KEYS)
BRANCH_MEASURE = dict(load='load_trend', res='residual', unl='shape')


def masks_of(branch, code):
    """Trend masks of one branch from a code of one letter per coefficient, in the order of the branch's keys:
    A = a Y and a nu trend, Y = Y only, V = nu only, N = a constant (e.g. 'AYYAY' for a b d kappa g)."""
    keys = BRANCH_KEYS[branch]
    if len(code) != len(keys) or any(ch not in CODE for ch in code):
        raise ValueError('trend code %r of branch %s: one of A, Y, V, N per coefficient %s' % (code, branch, keys))
    return {k: CODE[ch] for k, ch in zip(keys, code)}


def branch_study(cases, branch, codes, base=None):
    """Leave-one-grid-case-out error of one branch's own measure (loading: against the trend; residual; unloading
    shape with the FEM delta_res and F_max) for each trend code of that branch, the other branches as in `base`.
    Returns [(code, worst, mean, per-case errors)]."""
    out = []
    for code in codes:
        variant = dict(VARIANTS[base or FINAL])
        variant[branch] = masks_of(branch, code)
        rows = cross_validate(cases, variant)
        v = [r[BRANCH_MEASURE[branch]] for r in rows]
        out.append((code, max(v), float(np.mean(v)), {r['tag']: r[BRANCH_MEASURE[branch]] for r in rows}))
    return out


def table(rows, title):
    L = ['%s' % title, '',
         '| case | loading (trend) | loading (raw) | loading rms | elastic | residual | unloading shape | unloading | re-loading |',
         '|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        L.append('| %s | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.2f%% |' % (
            r['tag'], 100 * r['load_trend'], 100 * r['load_raw'], 100 * r['load_rms'], 100 * r['elastic'],
            100 * r['residual'], 100 * r['shape'], 100 * r['unloading'], 100 * r['reloading']))
    keys = ('load_trend', 'load_raw', 'load_rms', 'elastic', 'residual', 'shape', 'unloading', 'reloading')
    L.append('| **max** | ' + ' | '.join('%.2f%%' % (100 * max(r[k] for r in rows)) for k in keys) + ' |')
    L.append('| **mean** | ' + ' | '.join('%.2f%%' % (100 * np.mean([r[k] for r in rows])) for k in keys) + ' |')
    return '\n'.join(L)


ALL = (True, True)
NONE = (False, False)
ONLY_Y = (True, False)
ONLY_NU = (False, True)
VARIANTS = {
    'full': dict(load={k: ALL for k in LOAD_KEYS}, res={k: ALL for k in RES_KEYS}, unl={k: ALL for k in UNL_KEYS}),
    'lean': dict(load=dict(a=ALL, b=ALL, d=NONE, kappa=NONE, g=NONE),
                 res=dict(c=ALL, p=NONE, n=NONE, k=NONE),
                 unl=dict(w_inf=ALL, q=NONE, k_w=NONE)),
    # the choice: each branch's trend set is the one of least worst-case CV error of that branch (loading trend,
    # residual, unloading shape) among those tried (--branch; the table in core/calibration/README.md) whose fit to
    # all grid cases passes checks()
    'chosen': dict(load=dict(a=ALL, b=ALL, d=ONLY_Y, kappa=ALL, g=NONE),
                   res=dict(c=ALL, p=NONE, n=NONE, k=ONLY_Y),
                   unl=dict(w_inf=ALL, q=NONE, k_w=NONE)),
    'mid': dict(load=dict(a=ALL, b=ALL, d=ONLY_Y, kappa=ONLY_NU, g=NONE),
                res=dict(c=ALL, p=NONE, n=NONE, k=ONLY_Y),
                unl=dict(w_inf=ALL, q=NONE, k_w=ONLY_Y)),
    'mid2': dict(load=dict(a=ALL, b=ALL, d=NONE, kappa=ONLY_NU, g=NONE),
                 res=dict(c=ONLY_NU, p=ONLY_Y, n=NONE, k=NONE),
                 unl=dict(w_inf=ONLY_NU, q=ONLY_Y, k_w=NONE)),
    'mid3': dict(load=dict(a=ONLY_NU, b=ONLY_Y, d=NONE, kappa=NONE, g=NONE),
                 res=dict(c=ONLY_NU, p=NONE, n=NONE, k=NONE),
                 unl=dict(w_inf=ONLY_NU, q=NONE, k_w=NONE)),
}
FINAL = 'chosen'


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--data', default=DATA)
    ap.add_argument('--variants', nargs='*', default=None)
    ap.add_argument('--final', action='store_true', help='also evaluate the held-out cases with the final fit')
    ap.add_argument('--out', default=None, help='write the tables (markdown) here')
    ap.add_argument('--branch', choices=tuple(BRANCH_KEYS), default=None,
                    help='cross-validate the trend codes of one branch only (--codes), the others as chosen')
    ap.add_argument('--codes', nargs='*', default=None, help="trend codes of --branch, e.g. AYYAY (see masks_of)")
    a = ap.parse_args()
    grid = load_cases(a.data, ('fit',))
    print('grid cases:', [c['tag'] for c in grid])
    if a.branch:
        rows = branch_study(grid, a.branch, a.codes or [])
        L = ['| %s variant | worst CV | mean CV | %s |' % (a.branch, ' | '.join(c['tag'] for c in grid)),
             '|---|---|---|' + '---|' * len(grid)]
        for code, worst, mean, per in sorted(rows, key=lambda r: r[1]):
            L.append('| %s | %.2f%% | %.2f%% | %s |' % (' '.join(code), 100 * worst, 100 * mean,
                                                         ' | '.join('%.2f%%' % (100 * per[c['tag']]) for c in grid)))
        print('\n'.join(L))
        if a.out:
            with open(a.out, 'w') as f:
                f.write('\n'.join(L) + '\n')
        return
    out = []
    for name in (a.variants or list(VARIANTS)):
        rows = cross_validate(grid, VARIANTS[name])
        t = table(rows, '### Variant `%s`: leave-one-grid-case-out errors' % name)
        print(t + '\n'); out.append(t)
    C = fit_all(grid, VARIANTS[FINAL])
    rows = [errors(C, c) for c in grid]
    t = table(rows, '### Final fit (`%s`, all grid cases) on the grid cases' % FINAL)
    print(t + '\n'); out.append(t)
    if a.final:
        hold = load_cases(a.data, ('holdout',))
        rows = [errors(C, c) for c in hold]
        t = table(rows, '### Final fit on the held-out cases %s' % ', '.join(c['tag'] for c in hold))
        print(t + '\n'); out.append(t)
    if a.out:
        with open(a.out, 'w') as f:
            f.write('\n\n'.join(out) + '\n')
    for k, v in C.items():
        print(k, v)


if __name__ == '__main__':
    main()
