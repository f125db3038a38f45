#!/usr/bin/env python3
"""Read the FEM CSVs of core/calibration/fem_data and split them into branches."""
import ast
import glob
import os

import numpy as np


def read_csv(path):
    hdr, rows = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                k, v = line[2:].split(':', 1)
                hdr[k.strip()] = v.strip()
                continue
            if line.startswith('overlap_m'):
                continue
            a = line.strip().split(',')
            rows.append((float(a[0]), float(a[1]), a[2], int(a[3]), float(a[4])))
    for k in ('E_Pa', 'nu', 'sigma_y_Pa', 'E_over_sigma_y', 'R_m', 'E_star_Pa', 'p_y_Pa', 'delta_y_m', 'F_y_N',
              'wall_time_s'):
        if k in hdr:
            hdr[k] = float(hdr[k])
    if 'maxima_delta_over_delta_y' in hdr:
        hdr['maxima_delta_over_delta_y'] = ast.literal_eval(hdr['maxima_delta_over_delta_y'])
    d = np.array([r[0] for r in rows]); F = np.array([r[1] for r in rows])
    ph = np.array([r[2] for r in rows]); cyc = np.array([r[3] for r in rows]); U = np.array([r[4] for r in rows])
    return dict(hdr=hdr, delta=d, F=F, phase=ph, cycle=cyc, U=U, path=path, tag=hdr.get('tag'))


def load_all(folder):
    out = {}
    for p in sorted(glob.glob(os.path.join(folder, '*.csv'))):
        c = read_csv(p)
        out[c['tag']] = c
    return out


def virgin(c):
    """Virgin-loading points (x = delta/delta_y, f = F/F_y), sorted, unique in x."""
    h = c['hdr']
    s = (c['phase'] == 'loading') & (c['delta'] > 0)
    x = c['delta'][s] / h['delta_y_m']; f = c['F'][s] / h['F_y_N']
    o = np.argsort(x)
    x, f = x[o], f[o]
    keep = np.r_[True, np.diff(x) > 1e-9 * x[1:]]
    return x[keep], f[keep]


def residual_from_tail(d, F, dmax):
    """Overlap where the force vanishes: linear extrapolation of F^(1/n) through the last two
    positive-force points (n from their local slope, clipped to [1, 1.6]) ; bracketed by the first
    zero-force point. d, F are the unloading in its own order (overlap decreasing): the contact opens at the first
    zero-force point, and a positive force after it is a contact residue of bodies already apart, not the curve
    (r1000_nu30 holds 1.1e-4 F_max at 0.82 delta_y after the 5 delta_y maximum, whose tail opens at 1.27 delta_y:
    taken as the curve it made rho 0.295 instead of 0.254)."""
    pos = F > 1e-6 * max(F.max(), 1e-300)
    if (~pos).any():
        opened = int(np.argmax(~pos)) + 1
        d, F, pos = d[:opened], F[:opened], pos[:opened]
    dp, Fp = d[pos], F[pos]
    o = np.argsort(dp)
    dp, Fp = dp[o], Fp[o]
    zero = d[~pos]
    d0 = zero.max() if len(zero) else None
    if len(dp) < 3:
        return None, d0
    (d1, d2, d3), (F1, F2, F3) = dp[:3], Fp[:3]
    # local exponent between the last 3 points, F ~ (d - dr)^n: solve with n from two ratios (iterate)
    n = 1.3
    for _ in range(50):
        a1, a2 = F1 ** (1 / n), F2 ** (1 / n)
        dr = d1 - a1 * (d2 - d1) / (a2 - a1)
        if d3 - dr <= 0 or d2 - dr <= 0:
            break
        n_new = np.log(F3 / F2) / np.log((d3 - dr) / (d2 - dr))
        n_new = min(max(n_new, 1.0), 1.6)
        if abs(n_new - n) < 1e-6:
            break
        n = n_new
    a1, a2 = F1 ** (1 / n), F2 ** (1 / n)
    dr = d1 - a1 * (d2 - d1) / (a2 - a1)
    if d0 is not None:
        dr = max(dr, d0)
    return dr, d0


def unload_segments(c):
    """Full unloadings starting from a running maximum: list of dicts with dmax, Fmax, delta/F arrays of the
    unloading points, the residual overlap, and the following re-loading points (up to dmax)."""
    d, F, ph, cyc = c['delta'], c['F'], c['phase'], c['cycle']
    segs = []
    n = len(d)
    i = 0
    while i < n:
        if ph[i] == 'unloading' and (i == 0 or ph[i - 1] != 'unloading'):
            j = i
            while j < n and ph[j] == 'unloading':
                j += 1
            dm, Fm = d[i - 1], F[i - 1]
            ud, uF = d[i:j], F[i:j]
            k = j
            while k < n and ph[k] == 'reloading':
                k += 1
            rd, rF = d[j:k], F[j:k]
            full = uF.min() <= 1e-6 * Fm
            seg = dict(dmax=dm, Fmax=Fm, ud=ud, uF=uF, rd=rd, rF=rF, full=bool(full),
                       after_d=d[k:k + 4], after_F=F[k:k + 4], start_index=i)
            if full:
                seg['dres'], seg['dres_bracket'] = residual_from_tail(ud, uF, dm)
            segs.append(seg)
            i = j
        else:
            i += 1
    return segs


def smooth_virgin(x, f, width=None, deg=6):
    """Trend of the virgin curve without the element-crossing sawtooth (calculix.md): least-squares
    polynomial of degree 6 of ln(f / x^1.5) in ln x over x >= 1 (the sawtooth period, ~0.13 in ln x, is far
    shorter than anything a degree-6 polynomial can follow over ln x in [0, 4.6]). Points with x < 1 are
    returned unchanged."""
    x = np.asarray(x, float); f = np.asarray(f, float)
    out = f.copy()
    s = x >= 1.0
    if s.sum() <= deg + 2:
        return out
    lx = np.log(x[s]); ly = np.log(f[s]) - 1.5 * lx
    co = np.polyfit(lx, ly, deg)
    out[s] = np.exp(np.polyval(co, lx) + 1.5 * lx)
    return out


def smooth_virgin_local(x, f, width=0.12):
    """Local quadratic regression of ln f vs ln x (window +-width in ln x)."""
    lx, lf = np.log(x), np.log(f)
    out = np.empty_like(f)
    for i, xi in enumerate(lx):
        w = np.abs(lx - xi) <= width
        if w.sum() < 4:
            out[i] = lf[i]; continue
        A = np.vstack([np.ones(w.sum()), lx[w] - xi, (lx[w] - xi) ** 2]).T
        co = np.linalg.lstsq(A, lf[w], rcond=None)[0]
        out[i] = co[0]
    return np.exp(out)
