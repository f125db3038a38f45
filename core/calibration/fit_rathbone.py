#!/usr/bin/env python3
"""Fit epcontact's Rathbone-type law to the CalculiX data and write the constants header of a calibration set.

    /usr/bin/python3 core/calibration/fit_rathbone.py            # set 2 (the default of the law) from fem_hemisphere/
    /usr/bin/python3 core/calibration/fit_rathbone.py --set 1 [--data core/calibration/fem_data] --out-hpp FILE ...

Set 2 (default): fits the form of form_study.py on the grid cases (`role: fit`) of core/calibration/fem_hemisphere
and writes core/include/epcontact/core/calibration/rathbone_calibration_2.hpp, rathbone_calibration_2.json and
fem_hemisphere/fit_report.md (leave-one-grid-case-out errors and the errors of the fit on the grid cases; the
held-out cases are reported only by `form_study.py --final`).

Set 1 (the constants of version 0.1.0, truncated-region small-strain FEM in fem_data/): the original fit, kept to
document how those constants were made. Its header rathbone_calibration.hpp is frozen (calibration 1 must give the
numbers of 0.1.0 bit for bit); run it only with --out-hpp/--out-json/--report pointing elsewhere.
The constants are OUR fit, not the published ones of Rathbone et al. (2015).
"""
import argparse
import datetime
import json
import math
import os
import sys

import numpy as np
from scipy.optimize import least_squares

HERE = os.path.dirname(os.path.abspath(__file__))
# Generated headers go to the core's source tree, beside the laws that include them.
GENERATED = os.path.join(HERE, '..', 'include', 'epcontact', 'core', 'calibration')
sys.path.insert(0, HERE)
import fem_data_io as io          # noqa: E402
import rathbone_reference as ref  # noqa: E402
import fem_grid                   # noqa: E402

LAM_REF = math.log(500.0 / (1 - 0.09))   # lambda = ln(E*/sigma_y) centred at E/sigma_y = 500, nu = 0.3


def case_info(c):
    h = c['hdr']
    E, nu, sy, R = h['E_Pa'], h['nu'], h['sigma_y_Pa'], h['R_m']
    lam = math.log(E / (1 - nu * nu) / sy)
    return E, nu, sy, R, lam


# ----------------------------------------------------------------------------------------------- loading
def f_load(x, a, b):
    s = np.sqrt(x); t = s - 1.0
    n = 1.0 + a * t
    return np.where(x <= 1.0, x ** 1.5, x * s * n / (n + b * t * t))


def fit_size_term(cases, use_nu):
    """kappa = k0 + k_nu (nu - 0.3) of the finite-sphere term F/F_Hertz - 1 = kappa a/R below yield, a/R = sqrt(eps x):
    least squares over the elastic points 0.2 <= x <= 1 of every fitted case (below 0.2 delta_y the contact spans
    too few elements). Hard materials (a/R < 0.01) carry no information on kappa and do not bias it."""
    rows, rhs = [], []
    for c in cases:
        x, f = io.virgin(c)
        s = (x >= 0.2) & (x <= 1.0 + 1e-9)
        E, nu, sy, R, lam = case_info(c)
        aR = np.sqrt(c['hdr']['delta_y_m'] / R * x[s])
        for q, g in zip(aR, f[s] / x[s] ** 1.5 - 1.0):
            rows.append([q, q * (nu - 0.3)] if use_nu else [q])
            rhs.append(g)
    k = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)[0]
    return (k[0], k[1] if use_nu else 0.0)


def size_factor(c, x, kappa):
    """1 + kappa a/R at x = delta/delta_y of case c."""
    E, nu, sy, R, lam = case_info(c)
    return 1.0 + (kappa[0] + kappa[1] * (nu - 0.3)) * np.sqrt(c['hdr']['delta_y_m'] / R * x)


def fit_loading(cases, use_nu, kappa=(0.0, 0.0)):
    """a = a0 + a1 (lam - lam_ref) + a2 (nu - 0.3), same for b; least squares of relative force error
    over all virgin points with x in [1, 100] of all fitted cases (each case weighted equally)."""
    data = []
    for c in cases:
        x, f = io.virgin(c)
        s = (x >= 1.0) & (x <= 101.0)
        E, nu, sy, R, lam = case_info(c)
        data.append((x[s], f[s] / size_factor(c, x[s], kappa), lam - LAM_REF, nu - 0.3))

    def unpack(p):
        if use_nu:
            return p[0:3], p[3:6]
        return np.r_[p[0:2], 0.0], np.r_[p[2:4], 0.0]

    def res(p):
        A, B = unpack(p)
        out = []
        for x, f, L, N in data:
            a = A[0] + A[1] * L + A[2] * N
            b = B[0] + B[1] * L + B[2] * N
            out.append((f_load(x, a, b) / f - 1.0) / math.sqrt(len(x)))
        return np.concatenate(out)
    p0 = [1.4, 0.2, 0.0, 0.21, 0.02, 0.0] if use_nu else [1.4, 0.2, 0.21, 0.02]
    r = least_squares(res, p0)
    A, B = unpack(r.x)
    return A, B


# ----------------------------------------------------------------------------------------------- unloading
def rho_model(x, eps, c, p, q, k):
    return c * (1 - x ** (-p)) * (1 - x ** (-q)) * (1 + k * eps * x ** 1.5)


def fit_residual(points, use_nu):
    """points: (x_max, rho_FEM, lam-lam_ref, nu-0.3, eps). rho = c (1-x^-p)(1-x^-q)(1 + k eps x^1.5),
    c = c0 + c_nu (nu - 0.3). Least squares on the relative error of rho."""
    X = np.array(points)

    def res(pp):
        c = pp[0] + (pp[4] * X[:, 3] if use_nu else 0.0)
        return rho_model(X[:, 0], X[:, 4], c, pp[1], pp[2], pp[3]) / X[:, 1] - 1.0
    r = least_squares(res, [1.06, 0.26, 0.72, 0.17, 0.0])
    x = r.x.copy()
    if not use_nu:
        x[4] = 0.0
    return x


def w_model(rho, z, winf, wk, kw):
    return winf * rho / (wk + rho) * (1 - kw * np.sqrt(z))


def fit_w(wpts):
    """wpts: (rho, w_FEM, eps*x^1.5). w = w_inf rho/(w_k + rho) (1 - k_w sqrt(eps x^1.5))."""
    W = np.array(wpts)
    r = least_squares(lambda q: w_model(W[:, 0], W[:, 2], *q) - W[:, 1], [0.45, 0.35, 0.3],
                      bounds=([0, 1e-3, 0], [2.0, 10.0, 10.0]))
    return r.x


def unload_shape_w(seg):
    """Best w of F/Fmax = r (w + (1-w) sqrt r) on one FEM unloading with its FEM residual overlap."""
    dm, Fm, dr = seg['dmax'], seg['Fmax'], seg['dres']
    pos = seg['uF'] > 1e-6 * Fm
    r = (seg['ud'][pos] - dr) / (dm - dr)
    g = seg['uF'][pos] / Fm
    ok = r > 0
    r, g = r[ok], g[ok]
    w = least_squares(lambda q: r * (q[0] + (1 - q[0]) * np.sqrt(r)) - g, [0.4]).x[0]
    n = least_squares(lambda q: r ** q[0] - g, [1.35]).x[0]
    return w, n


# ----------------------------------------------------------------------------------------------- evaluation
def evaluate(c, calib):
    """Run the reference law along the FEM overlap path; return error measures."""
    E, nu, sy, R, lam = case_info(c)
    h = c['hdr']; dy, Fy = h['delta_y_m'], h['F_y_N']
    d, F = c['delta'], c['F']
    Fl = np.array(ref.force_path(E, nu, sy, R, d, calib))
    Ft = np.array(ref.thornton_path(E, nu, sy, R, d))
    x, f = io.virgin(c)
    s = (x >= 1.0) & (x <= 101.0)
    x, f = x[s], f[s]
    fs = io.smooth_virgin(x, f)
    p = ref.params(E, nu, sy, R, calib)
    fl = np.array([ref.virgin_force(p, xi * dy) for xi in x]) / Fy
    fjg = np.array([ref.jackson_green_loading(E, nu, sy, R, xi * dy) for xi in x]) / Fy
    fth = np.array([ref.thornton_path(E, nu, sy, R, [xi * dy])[0] for xi in x]) / Fy
    out = dict(tag=c['tag'], E_over_sy=h['E_over_sigma_y'], nu=nu, x_top=float(x.max()))
    out['load_max_raw'] = float(np.abs(fl / f - 1).max())
    out['load_max_smooth'] = float(np.abs(fl / fs - 1).max())
    out['load_rms_raw'] = float(np.sqrt(np.mean((fl / f - 1) ** 2)))
    out['sawtooth_rms'] = float(np.sqrt(np.mean((f / fs - 1) ** 2)))
    jg = x >= 1.9
    out['jg_load_max'] = float(np.abs(fjg[jg] / f[jg] - 1).max())
    out['jg_load_max_smooth'] = float(np.abs(fjg[jg] / fs[jg] - 1).max())
    out['thornton_load_max'] = float(np.abs(fth / f - 1).max())
    # unloading / residual / reloading
    res_rows = []
    for seg in io.unload_segments(c):
        dm, Fm = seg['dmax'], seg['Fmax']
        i0 = seg['start_index']
        nU, nR = len(seg['ud']), len(seg['rd'])
        Fl_u = Fl[i0:i0 + nU]
        Fl_r = Fl[i0 + nU:i0 + nU + nR]
        row = dict(xmax=dm / dy, full=seg['full'])
        row['unload_max_err_Fmax'] = float(np.abs(Fl_u - seg['uF']).max() / Fm)
        Fm_law = Fl[i0 - 1]
        row['unload_shape_err'] = float(np.abs(Fl_u / Fm_law - seg['uF'] / Fm).max())
        if nR:
            row['reload_max_err_Fmax'] = float(np.abs(Fl_r - seg['rF']).max() / Fm)
            row['reload_shape_err'] = float(np.abs(Fl_r / Fm_law - seg['rF'] / Fm).max())
        # after re-yield: first virgin points beyond the previous maximum
        na = len(seg['after_d'])
        if na > 1:
            j0 = i0 + nU + nR
            Fa = c['F'][j0 + 1:j0 + na]; La = Fl[j0 + 1:j0 + na]
            if len(Fa):
                row['after_reyield_max_rel'] = float(np.abs(La / Fa - 1).max())
        if seg['full']:
            rho_l = ref.residual_ratio(p, dm / dy)
            row['dres_fem_over_dmax'] = seg['dres'] / dm
            row['dres_law_over_dmax'] = rho_l
            row['dres_rel_err'] = rho_l * dm / seg['dres'] - 1
            row['dres_thornton_rel_err'] = ref.thornton_residual(E, nu, sy, R, dm) / seg['dres'] - 1
            row['dres_jcg_rel_err'] = ref.jcg_residual(E, nu, sy, R, dm) / seg['dres'] - 1
            row['dres_thornton_over_dmax'] = ref.thornton_residual(E, nu, sy, R, dm) / dm
            w, n = unload_shape_w(seg)
            row['w_fem'], row['n_fem'] = w, n
        res_rows.append(row)
    out['cycles'] = res_rows
    return out


def write_header(calib, path):
    C = calib['constants']
    P = calib['provenance']
    lines = [
        '// GENERATED by core/calibration/fit_rathbone.py -- do not edit by hand.',
        '// epcontact Rathbone-type elastic-plastic law: OUR calibration against CalculiX FEM of an',
        '// elastic-perfectly plastic sphere on a rigid flat (NOT the constants of Rathbone et al. 2015).',
        '// Provenance: fit %s, grid %s, ccx %s, script %s.' % (P['fit_date'], P['grid_summary'], P['ccx_version'],
                                                              P['script']),
        '// Validity: %s' % P['validity'],
        '// Parameter p(lambda, nu) = P_C0 + P_CLAM*(lambda - LAMBDA_REF) + P_CNU*(nu - 0.3), lambda = ln(E*/sigma_y).',
        '// See core/calibration/README.md for the equations.',
        '#pragma once',
        '',
        'namespace epcontact::calibration {',
        '',
        'inline constexpr const char* RATHBONE_CALIBRATION_SOURCE =',
        '    "epcontact CalculiX FEM fit %s (fit_rathbone.py); not the published Rathbone et al. 2015 constants";'
        % P['fit_date'],
        '// lambda = ln(E*/sigma_y), eps = delta_y/R* for a sphere on a rigid flat (E* = E/(1-nu^2), R* = R);',
        '// two identical spheres (pair E*, R*): lambda = ln(2 E*/sigma_y), eps = delta_y/(4 R*). Once per law.',
        '// Law: x = delta/delta_y, s = sqrt(x), t = s-1; virgin F_v = F_y x s (x<=1), F_y x s (1+a t)/(1+a t+b t^2) (x>1).',
        '// Turning point (delta_max, F_max), x_m = delta_max/delta_y > 1: rho = RES_C (1-x_m^-RES_P)(1-x_m^-RES_Q)',
        '//   (1 + RES_K eps x_m^1.5); w = clamp(UNL_W_INF rho/(UNL_W_K+rho) (1 - UNL_K sqrt(eps x_m^1.5)), 0, 1);',
        '//   delta_res = rho delta_max, u_m = delta_max - delta_res, A = w F_max/u_m, B = (1-w) F_max/u_m^1.5',
        '//   (x_m <= 1: delta_res = 0, A = 0, B = F_max/delta_max^1.5).',
        '// Unloading/re-loading: u = delta - delta_res, F_u = u (A + B sqrt u) (0 if u <= 0); F = min(F_u, F_v(delta)).',
        'inline constexpr double RATHBONE_LAMBDA_REF = %.17g;' % C['load_a']['lam_ref'],
        '// contact yield pressure p_y = A_Y0 * exp(A_Y1 * nu) * sigma_y (the project default, docs/physics.md)',
        'inline constexpr double RATHBONE_A_Y0 = 1.295;',
        'inline constexpr double RATHBONE_A_Y1 = 0.736;',
    ]
    names = [('load_a', 'LOAD_A', 'virgin loading: F/F_y = s^3 (1 + a t)/(1 + a t + b t^2), s = sqrt(delta/delta_y), t = s - 1'),
             ('load_b', 'LOAD_B', ''),
             ('res_c', 'RES_C', 'residual overlap: rho = delta_res/delta_max = c (1 - x^-p)(1 - x^-q)(1 + k eps x^1.5), x = delta_max/delta_y > 1, eps = delta_y/R'),
             ('res_p', 'RES_P', ''), ('res_q', 'RES_Q', ''), ('res_k', 'RES_K', ''),
             ('unl_w_inf', 'UNL_W_INF', 'unloading: F = F_max r (w + (1-w) sqrt r), r = (delta-delta_res)/(delta_max-delta_res), w = w_inf rho/(w_k + rho) (1 - k sqrt(eps x^1.5))'),
             ('unl_w_k', 'UNL_W_K', ''), ('unl_k', 'UNL_K', '')]
    if 'load_kappa' in C:
        names.insert(2, ('load_kappa', 'LOAD_KAPPA', 'finite-sphere term of the virgin curve: F = F_above (1 + kappa a/R), '
                         'a/R = sqrt(eps x) (K = kappa sqrt(eps) once per law)'))
    for key, nm, comment in names:
        if comment:
            lines.append('// ' + comment)
        c = C[key]
        lines.append('inline constexpr double RATHBONE_%s_C0 = %.17g;' % (nm, c['c0']))
        lines.append('inline constexpr double RATHBONE_%s_CLAM = %.17g;' % (nm, c.get('c_lam', 0.0)))
        lines.append('inline constexpr double RATHBONE_%s_CNU = %.17g;' % (nm, c.get('c_nu', 0.0)))
    lines += ['', '}  // namespace epcontact::calibration', '']
    with open(path, 'w') as f:
        f.write('\n'.join(lines))


def main_set2(args):
    import form_study as fs
    grid = fs.load_cases(fs.DATA, ('fit',))
    tags = [c['tag'] for c in grid]
    print('grid (fit) cases:', tags)
    variant = fs.VARIANTS[fs.FINAL]
    C = fs.fit_all(grid, variant)
    bad = fs.checks(C)
    if bad:
        print('the fitted constants fail the law\'s checks:\n' + '\n'.join(bad[:20]))
        return 1
    prov = 'Provenance: fit %s on the grid cases %s (fem_hemisphere, ccx %s), form and trends %r of form_study.py' % (
        datetime.datetime.utcnow().strftime('%Y-%m-%d'), ', '.join(tags), grid[0]['hdr'].get('ccx_version', '?'),
        fs.FINAL)
    out_hpp = args.out_hpp or os.path.join(GENERATED, 'rathbone_calibration_2.hpp')
    out_json = args.out_json or os.path.join(HERE, 'rathbone_calibration_2.json')
    fs.write_header(C, out_hpp, prov)
    cv = fs.cross_validate(grid, variant)
    rows = [fs.errors(C, c) for c in grid]
    strip = lambda r: {k: v for k, v in r.items() if k != 'residual_list'}  # noqa: E731
    with open(out_json, 'w') as f:
        json.dump(dict(provenance=prov, constants={k: list(map(float, v)) for k, v in C.items()},
                       limits=dict(Y_MAX=fs.Y_MAX, NU_MIN=fs.NU_MIN, NU_MAX=fs.NU_MAX, RATIO_HOLD=fs.RATIO_HOLD,
                                   X_HOLD_MAX=fs.X_HOLD_MAX, RHO_MAX=fs.RHO_MAX, W_MAX=fs.W_MAX),
                       cross_validation=[strip(r) for r in cv], grid=[strip(r) for r in rows]), f, indent=1)
    rep = args.report or os.path.join(fs.DATA, 'fit_report.md')
    with open(rep, 'w') as f:
        f.write('# Fit report of rathbone calibration set 2 (generated by fit_rathbone.py)\n\n' + prov + '\n\n' +
                'Loading: max |F_law/F_FEM - 1| over the virgin points with x >= 1, against the sawtooth-free FEM trend '
                'and the raw points; elastic: the same for 0.2 <= x <= 1; residual: max |rho_law/rho_FEM - 1| over the '
                'full unloadings; unloading shape: max |F/F_max| difference with the FEM delta_res and F_max; '
                'unloading / re-loading: max |F_law - F_FEM|/F_max along the FEM path, the law run through it.\n\n' +
                fs.table(cv, '## Leave-one-grid-case-out (each case predicted by the fit to the others)') + '\n\n' +
                fs.table(rows, '## The fit to all grid cases, on the grid cases') + '\n')
    print(open(rep).read())
    print('wrote', out_hpp, out_json, rep)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--set', type=int, default=2, choices=(1, 2))
    ap.add_argument('--data', default=os.path.join(HERE, 'fem_data'))
    ap.add_argument('--out-json', default=None)
    ap.add_argument('--out-hpp', default=None)
    ap.add_argument('--report', default=None)
    ap.add_argument('--size-term', action='store_true',
                    help='fit the finite-sphere term kappa a/R of the virgin curve (data with the centre approach)')
    a = ap.parse_args()
    if a.set == 2:
        return main_set2(a)
    if a.out_hpp is None or a.out_json is None:
        ap.error('--set 1: the 0.1.0 header and json are frozen; give --out-hpp and --out-json elsewhere')
    D = io.load_all(a.data)
    # each CSV says its role (the generator's GRID decides it): fitted, held out, or a convergence check
    fit_cases = [c for t, c in sorted(D.items()) if c['hdr'].get('role') == 'fit']
    hold_cases = [c for t, c in sorted(D.items()) if c['hdr'].get('role') == 'holdout']
    print('fit cases:', [c['tag'] for c in fit_cases])
    print('held-out cases:', [c['tag'] for c in hold_cases])
    nus = sorted(set(case_info(c)[1] for c in fit_cases))
    use_nu = len(nus) > 1
    kappa = fit_size_term(fit_cases, use_nu) if a.size_term else (0.0, 0.0)
    A, B = fit_loading(fit_cases, use_nu, kappa)
    # residual overlaps and unloading shapes from fitted cases
    pts, wpts = [], []
    for c in fit_cases:
        E, nu, sy, R, lam = case_info(c)
        dy = c['hdr']['delta_y_m']
        eps = dy / c['hdr']['R_m']
        for seg in io.unload_segments(c):
            if seg['full'] and seg['dres'] is not None:
                xm = seg['dmax'] / dy
                pts.append((xm, seg['dres'] / seg['dmax'], lam - LAM_REF, nu - 0.3, eps))
                w, n = unload_shape_w(seg)
                wpts.append((seg['dres'] / seg['dmax'], w, n, xm, c['tag'], eps * xm ** 1.5))
    rp = fit_residual(pts, use_nu)
    wf = fit_w([(q[0], q[1], q[5]) for q in wpts])
    grid_summary = 'E/sigma_y in {%s}, nu in {%s}, delta <= min(100 delta_y, %.2f R)' % (
        ', '.join(sorted(set('%g' % c['hdr']['E_over_sigma_y'] for c in fit_cases), key=float)),
        ', '.join('%g' % v for v in nus), fem_grid.DELTA_CAP_R)
    calib = {
        'name': 'epcontact Rathbone-type law -- epcontact FEM calibration (not the published constants)',
        'equations': {
            'lambda': 'ln(E*/sigma_y), E* = E/(1-nu^2) of the sphere-on-flat problem (effective E* for two spheres)',
            'parameter': 'p = c0 + c_lam (lambda - lam_ref) + c_nu (nu - 0.3)',
            'virgin_loading': 'x<=1: F = F_y x^1.5 ; x>1: F = F_y s^3 (1 + a t)/(1 + a t + b t^2), s = sqrt(x), t = s-1',
            'eps': 'delta_y/R*',
            'residual': 'x_m = delta_max/delta_y > 1: rho = delta_res/delta_max = res_c (1 - x_m^-res_p)(1 - x_m^-res_q)'
                        ' (1 + res_k eps x_m^1.5); x_m <= 1: rho = 0',
            'unloading': 'w = unl_w_inf rho/(unl_w_k + rho) (1 - unl_k sqrt(eps x_m^1.5)) (0 if x_m <= 1); '
                         'u = delta - delta_res, u_m = delta_max - delta_res; F = F_max (u/u_m)(w + (1-w) sqrt(u/u_m))'
                         ' = u (A + B sqrt u), A = w F_max/u_m, B = (1-w) F_max/u_m^1.5; F = 0 for u <= 0',
            'reloading': 'F = min(F_unloading, F_virgin): the unloading branch up to delta_max, then virgin loading',
            'yield': 'p_y = 1.295 exp(0.736 nu) sigma_y, delta_y = R (pi p_y/(2E*))^2, F_y = 4/3 E* sqrt(R) delta_y^1.5',
        },
        'constants': {
            'load_a': dict(c0=A[0], c_lam=A[1], c_nu=A[2], lam_ref=LAM_REF),
            'load_b': dict(c0=B[0], c_lam=B[1], c_nu=B[2], lam_ref=LAM_REF),
            **({'load_kappa': dict(c0=kappa[0], c_lam=0.0, c_nu=kappa[1], lam_ref=LAM_REF)} if a.size_term else {}),
            'res_c': dict(c0=rp[0], c_lam=0.0, c_nu=rp[4], lam_ref=LAM_REF),
            'res_p': dict(c0=rp[1], c_lam=0.0, c_nu=0.0, lam_ref=LAM_REF),
            'res_q': dict(c0=rp[2], c_lam=0.0, c_nu=0.0, lam_ref=LAM_REF),
            'res_k': dict(c0=rp[3], c_lam=0.0, c_nu=0.0, lam_ref=LAM_REF),
            'unl_w_inf': dict(c0=wf[0], c_lam=0.0, c_nu=0.0, lam_ref=LAM_REF),
            'unl_w_k': dict(c0=wf[1], c_lam=0.0, c_nu=0.0, lam_ref=LAM_REF),
            'unl_k': dict(c0=wf[2], c_lam=0.0, c_nu=0.0, lam_ref=LAM_REF),
        },
        'provenance': {
            'fit_date': datetime.datetime.utcnow().strftime('%Y-%m-%d'),
            'grid_summary': grid_summary,
            'fit_cases': [c['tag'] for c in fit_cases],
            'held_out_cases': [c['tag'] for c in hold_cases],
            'ccx_version': fit_cases[0]['hdr'].get('ccx_version', '?'),
            'fem': 'CalculiX CAX8R axisymmetric, rigid frictionless flat (penalty), small strain, elastic-perfectly '
                   'plastic; see core/calibration/README.md',
            'script': 'core/calibration/fit_rathbone.py (data: core/calibration/fem_data, generator: fem_grid.py)',
            'validity': 'E/sigma_y 50-2000 (50: to 9.4 delta_y, 100: to ~38 delta_y), nu 0.2-0.4, '
                        'delta/delta_y <= 100 and delta/R <= %.2f'
                        % fem_grid.DELTA_CAP_R,
        },
    }
    # evaluate everything
    results = [evaluate(c, calib) for c in fit_cases + hold_cases]
    role_of = {c['tag']: 'fit' for c in fit_cases}
    role_of.update({c['tag']: 'held-out' for c in hold_cases})
    calib['errors'] = [dict(role=role_of[r['tag']], **{k: v for k, v in r.items()}) for r in results]
    with open(a.out_json, 'w') as f:
        json.dump(calib, f, indent=1)
    write_header(calib, a.out_hpp)
    # report
    L = []
    L.append('# Fit report (generated by fit_rathbone.py, %s)\n' % calib['provenance']['fit_date'])
    L.append('Constants: see rathbone_calibration.json. Errors of OUR Rathbone-type law vs CalculiX.\n')
    L.append('Loading errors are max |F_law/F_FEM - 1| over the virgin points with 1 <= delta/delta_y <= min(100, cap); '
             '"smooth" = against the FEM trend with the element-crossing sawtooth removed (degree-6 polynomial of '
             'ln(F/x^1.5) in ln x). Unloading/re-loading errors are max |F_law - F_FEM| / F_max over the branch.\n')
    L.append('| case | role | E/σy | ν | x range | load max (raw) | load max (smooth) | load rms | sawtooth rms | JG max (x≥1.9, raw/smooth) | Thornton max |')
    L.append('|---|---|---|---|---|---|---|---|---|---|---|')
    for r in results:
        L.append('| %s | %s | %g | %.2f | 1–%.0f | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.1f%% / %.1f%% | %.0f%% |' % (
            r['tag'], role_of[r['tag']], r['E_over_sy'], r['nu'], r['x_top'], 100 * r['load_max_raw'],
            100 * r['load_max_smooth'], 100 * r['load_rms_raw'], 100 * r['sawtooth_rms'], 100 * r['jg_load_max'],
            100 * r['jg_load_max_smooth'], 100 * r['thornton_load_max']))
    L.append('\nUnloading/re-loading: "total" = max |F_law - F_FEM|/F_max,FEM (includes the loading error at delta_max); '
             '"shape" = max |F_law/F_max,law - F_FEM/F_max,FEM| (what the unloading relations control).\n')
    L.append('| case | role | x_max | δres/δmax FEM | law | err | Thornton err | JCG err | unload total / shape | reload total / shape | after re-yield | w FEM | n FEM |')
    L.append('|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for r in results:
        for cy in r['cycles']:
            if cy['full']:
                L.append('| %s | %s | %.1f | %.4f | %.4f | %+.1f%% | %+.0f%% | %+.1f%% | %.2f%% / %.2f%% | %s | %s | %.3f | %.3f |' % (
                    r['tag'], role_of[r['tag']], cy['xmax'], cy['dres_fem_over_dmax'], cy['dres_law_over_dmax'],
                    100 * cy['dres_rel_err'], 100 * cy['dres_thornton_rel_err'], 100 * cy['dres_jcg_rel_err'],
                    100 * cy['unload_max_err_Fmax'], 100 * cy['unload_shape_err'],
                    ('%.2f%% / %.2f%%' % (100 * cy['reload_max_err_Fmax'], 100 * cy['reload_shape_err']))
                    if 'reload_max_err_Fmax' in cy else '—',
                    ('%.2f%%' % (100 * cy['after_reyield_max_rel'])) if 'after_reyield_max_rel' in cy else '—',
                    cy['w_fem'], cy['n_fem']))
            else:
                L.append('| %s | %s | %.1f (partial) | | | | | | %.2f%% / %.2f%% | %s | %s | | |' % (
                    r['tag'], role_of[r['tag']], cy['xmax'], 100 * cy['unload_max_err_Fmax'], 100 * cy['unload_shape_err'],
                    ('%.2f%% / %.2f%%' % (100 * cy['reload_max_err_Fmax'], 100 * cy['reload_shape_err']))
                    if 'reload_max_err_Fmax' in cy else '—',
                    ('%.2f%%' % (100 * cy['after_reyield_max_rel'])) if 'after_reyield_max_rel' in cy else '—'))
    # summary
    def agg(role, key, cyc=False):
        vals = []
        for r in results:
            if role_of[r['tag']] != role:
                continue
            if cyc:
                vals += [abs(cy[key]) for cy in r['cycles'] if key in cy]
            else:
                vals.append(r[key])
        return max(vals) if vals else float('nan')
    L.append('\n## Summary (worst case)\n')
    L.append('| measure | fitted cases | held-out cases |')
    L.append('|---|---|---|')
    for nm, key, cyc in [('loading max rel. error (raw FEM)', 'load_max_raw', False),
                         ('loading max rel. error (smoothed FEM)', 'load_max_smooth', False),
                         ('residual overlap rel. error', 'dres_rel_err', True),
                         ('unloading max error / F_max (total)', 'unload_max_err_Fmax', True),
                         ('unloading shape error (normalised by own F_max)', 'unload_shape_err', True),
                         ('re-loading max error / F_max (total)', 'reload_max_err_Fmax', True),
                         ('re-loading shape error', 'reload_shape_err', True),
                         ('virgin points right after re-yield, max rel. error', 'after_reyield_max_rel', True),
                         ('Jackson-Green loading max rel. error (x>=1.9, raw)', 'jg_load_max', False),
                         ('Thornton loading max rel. error', 'thornton_load_max', False),
                         ('Thornton residual overlap rel. error', 'dres_thornton_rel_err', True),
                         ('Jackson-Chusoipin-Green residual rel. error', 'dres_jcg_rel_err', True)]:
        L.append('| %s | %.2f%% | %.2f%% |' % (nm, 100 * agg('fit', key, cyc), 100 * agg('held-out', key, cyc)))
    L.append('\n## Shape data of the FEM unloadings (fitted cases)\n')
    L.append('| case | x_max | rho = δres/δmax | best w | best n (r^n) |')
    L.append('|---|---|---|---|---|')
    for rho, w, n, xm, tag, z in wpts:
        L.append('| %s | %.1f | %.4f | %.3f | %.3f |' % (tag, xm, rho, w, n))
    rep = a.report or os.path.join(a.data, 'fit_report.md')
    with open(rep, 'w') as f:
        f.write('\n'.join(L) + '\n')
    print('\n'.join(L))
    print(json.dumps(calib['constants'], indent=1))


if __name__ == '__main__':
    sys.exit(main())
