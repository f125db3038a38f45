#!/usr/bin/env python3
"""Regenerate the FEM data set used to calibrate epcontact's Rathbone-type law.

    /usr/bin/python3 core/calibration/fem_grid.py --out core/calibration/fem_data [--jobs 2] [--only TAG ...]

Steps: (1) elastic compliance calibration c_b(nu) of the truncated body (one elastic run per nu),
(2) one multi-cycle run per grid material, (3) verification runs (monotonic, mesh, remote boundary).
Every run writes <out>/<tag>.csv ; raw ccx files go to --work (default /tmp/epc_fem).
"""
import argparse
import concurrent.futures as cf
import datetime
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fem_deck  # noqa: E402
import fem_run   # noqa: E402

E_MPA = 200000.0          # Young's modulus used for every run (only E/sigma_y and nu matter)
R_MM = 1.0
L_DEFAULT = 0.5           # meshed region: within 0.5 R of the apex
N_DEFAULT = 6             # core divisions (mesh level); 9 for the refinement check
DELTA_CAP_R = 0.02        # largest overlap considered: delta/R <= 0.02 (DEM small-overlap regime)

# (tag, E/sigma_y, nu, role)
GRID = [
    ('r1000_nu30', 1000, 0.30, 'fit'),
    ('r200_nu30', 200, 0.30, 'holdout'),
    ('r500_nu30', 500, 0.30, 'fit'),
    ('r100_nu30', 100, 0.30, 'fit'),
    ('r2000_nu30', 2000, 0.30, 'fit'),
    ('r500_nu20', 500, 0.20, 'fit'),
    ('r500_nu40', 500, 0.40, 'fit'),
    ('r100_nu20', 100, 0.20, 'fit'),
    ('r100_nu40', 100, 0.40, 'fit'),
    ('r2000_nu20', 2000, 0.20, 'fit'),
    ('r2000_nu40', 2000, 0.40, 'fit'),
    ('r300_nu25', 300, 0.25, 'holdout'),
    ('r50_nu30', 50, 0.30, 'fit'),
]
# verification runs: (tag, E/sy, nu, kind, options)
CHECKS = [
    ('chk_mono_r200_nu30', 200, 0.30, 'mono', dict()),
    ('chk_mono_r200_nu30_n9', 200, 0.30, 'mono', dict(n=9)),
    ('chk_mono_r200_nu30_inc2', 200, 0.30, 'mono', dict(refine=2)),
    ('chk_mono_r200_nu30_inc4', 200, 0.30, 'mono', dict(refine=4)),
    ('chk_cyc_r200_nu30_L35', 200, 0.30, 'cyclic', dict(L=0.35)),
    ('chk_mono_r1000_nu30', 1000, 0.30, 'mono', dict()),
    ('chk_mono_r1000_nu30_n9', 1000, 0.30, 'mono', dict(n=9)),
    ('chk_cyc_r200_nu30_nlgeom', 200, 0.30, 'cyclic', dict(nlgeom=True)),
    ('chk_cyc_r200_nu30_n9', 200, 0.30, 'cyclic', dict(n=9)),
]
NU_COMPLIANCE = [0.20, 0.25, 0.30, 0.40]
REUSE = False


def res_est(m):
    """Rough residual-overlap ratio used only to place fine increments: Etsion et al. form x 1.045
    (the factor from a first pass of this grid)."""
    return 1.045 * (1 - m ** -0.28) * (1 - m ** -0.69) if m > 1 else 0.0


def cyclic_path(dy, maxima, partial_at=20, refine=1):
    """List of (U_target, n_incr, phase, cycle) segments in absolute U (mm).
    phase describes the segment; the CSV phase is re-derived from the data."""
    P = []
    P.append((dy, 8, 'loading', 0))
    prev = dy
    for ci, mx in enumerate(maxima):
        if refine != 1 and ci == 0:
            P = [(dy, 8 * refine, 'loading', 0)]
        Um = mx * dy
        P.append((Um, refine * max(8, int(round(8 * math.log(Um / prev) / math.log(2)))), 'loading', ci))
        rho = res_est(mx) * Um
        span = Um - rho
        if mx == partial_at:
            P.append((rho + 0.63 * span, 5 * refine, 'unloading', ci))
            P.append((Um, 5 * refine, 'reloading', ci))
        # full unload: 85 % of the elastic range in 8 increments, then single-increment steps
        P.append((Um - 0.80 * span, 8 * refine, 'unloading', ci))
        for f in (0.14, 0.10, 0.07, 0.05, 0.035, 0.02, 0.01, 0.0, -0.02, -0.05, -0.12, -0.3):
            P.append((rho + f * span, 1, 'unloading', ci))
        if ci == len(maxima) - 1:
            break                          # no re-load after the last unloading
        # re-load: single-increment steps through re-contact, then to the previous maximum
        for f in (-0.12, -0.03, 0.0, 0.015, 0.03, 0.05, 0.08, 0.12, 0.2):
            P.append((rho + f * span, 1, 'reloading', ci + 1))
        P.append((Um, 6 * refine, 'reloading', ci + 1))
        prev = Um
    return P


def mono_path(dy, maxima, refine=1):
    """Monotonic loading with the same increments as the loading segments of cyclic_path
    (refine > 1 multiplies the number of increments: increment-size check)."""
    P = [(dy, 8 * refine, 'loading', 0)]
    prev = dy
    for mx in maxima:
        Um = mx * dy
        P.append((Um, refine * max(8, int(round(8 * math.log(Um / prev) / math.log(2)))), 'loading', 0))
        prev = Um
    return P


def maxima_for(m):
    cap = DELTA_CAP_R * m['R'] / m['dy']
    mx = [x for x in (5, 20, 50, 100) if x < 0.95 * cap]
    if cap < 100:
        mx.append(round(cap, 1))
    return mx


def label_phases(delta, F):
    """loading (on the virgin curve: delta >= running maximum), unloading (delta decreasing),
    reloading (delta increasing below the running maximum); cycle = number of completed unloadings."""
    ph, cyc = [], []
    dmax, c, last_dir = -1.0, 0, 1
    prev = None
    for d in delta:
        if prev is None or d >= prev - 1e-15:
            if d >= dmax * (1 - 1e-9):
                p = 'loading'
            else:
                p = 'reloading'
            if last_dir < 0:
                c += 0
            last_dir = 1
        else:
            p = 'unloading'
            if last_dir > 0:
                c += 1
            last_dir = -1
        dmax = max(dmax, d)
        ph.append(p); cyc.append(c)
        prev = d
    return ph, cyc


def compliance(out, work, nu, L=L_DEFAULT):
    """Elastic run on the default mesh: fit delta_H(F) = U + c_b F/(E L)."""
    m = fem_deck.material(E_MPA, nu, E_MPA / 1000.0, R_MM)
    path = [(m['dy'], 5), (0.0025 * R_MM, 30)]
    txt, info = fem_deck.deck(m, path, L=L, n=N_DEFAULT, plastic=False)
    wd = os.path.join(work, 'compliance_nu%02d_L%02d' % (round(nu * 100), round(L * 100)))
    wt, rc = fem_run.run(txt, wd)
    t, F, U = fem_run.parse_dat(os.path.join(wd, 'job.dat'))
    F, U = -180.0 * F, -U
    s = U > 0
    k = 4.0 / 3.0 * m['Es'] * math.sqrt(R_MM)
    dH = (F[s] / k) ** (2.0 / 3.0)
    C = np.sum((dH - U[s]) * F[s]) / np.sum(F[s] ** 2)
    cb = C * E_MPA * L * R_MM
    d = U[s] + C * F[s]
    ratio = F[s] / (k * d ** 1.5)
    return dict(nu=nu, L=L, c_b=cb, wall_s=wt, hertz_ratio_min=float(ratio.min()),
                hertz_ratio_max=float(ratio.max()), a_over_R_max=float(math.sqrt(d.max())),
                ratio_uncorrected_at_max=float(F[s][-1] / (k * U[s][-1] ** 1.5)))


def run_case(tag, ratio, nu, kind, out, work, cb_table, opts=None, role=''):
    opts = dict(opts or {})
    L = opts.pop('L', L_DEFAULT)
    n = opts.pop('n', N_DEFAULT)
    nlgeom = opts.pop('nlgeom', False)
    m = fem_deck.material(E_MPA, nu, E_MPA / ratio, R_MM)
    mx = maxima_for(m)
    if kind == 'mono':
        segs = mono_path(m['dy'], mx, refine=opts.pop('refine', 1))
    else:
        segs = cyclic_path(m['dy'], mx, refine=opts.pop('refine', 1))
    txt, info = fem_deck.deck(m, [(u, k) for u, k, _, _ in segs], L=L, n=n, nlgeom=nlgeom)
    wd = os.path.join(work, tag)
    old = os.path.join(wd, 'job.inp')
    if REUSE and os.path.exists(old) and open(old).read() == txt and fem_run.ccx_completed(wd):
        wt = fem_run.logged_time(wd)          # identical deck already solved: parse only
    else:
        wt, rc = fem_run.run(txt, wd)
    ok = fem_run.ccx_completed(wd)
    t, F, U = fem_run.parse_dat(os.path.join(wd, 'job.dat'))
    F, U = -180.0 * F, -U              # total force (ccx reports a 2-degree segment), U > 0 pressing
    F = np.where(np.abs(F) < 1e-12 * m['Fy'], 0.0, F)
    # compliance of the truncated body (calibrated elastically): delta = U + c_b F / (E L)
    cb = cb_table[('%.2f' % nu)] if L == L_DEFAULT else cb_table.get('L%.2f_%.2f' % (L, nu))
    delta = U + cb * F / (E_MPA * L * R_MM)
    keep = t > 1.0 + 1e-9                # drop the dummy step
    t, F, U, delta = t[keep], F[keep], U[keep], delta[keep]
    ph, cyc = label_phases(U, F)
    # CSV (SI units: R = 1 mm)
    hdr = {
        'tag': tag, 'role': role, 'kind': kind,
        'E_Pa': E_MPA * 1e6, 'nu': nu, 'sigma_y_Pa': E_MPA / ratio * 1e6, 'E_over_sigma_y': ratio,
        'R_m': R_MM * 1e-3, 'E_star_Pa': m['Es'] * 1e6, 'p_y_Pa': m['py'] * 1e6,
        'delta_y_m': m['dy'] * 1e-3, 'F_y_N': m['Fy'], 'maxima_delta_over_delta_y': mx,
        'mesh': '%d CAX8R elements (core %dx%d, %d rings), smallest element %.4g m (= %.3f a_y), '
                'meshed region |x - apex| <= %.3g R' % (info['n_elem'], n, n, info['nring'], info['h0'] * 1e-3,
                                                        info['h0'] / m['ay'], L),
        'element_type': 'CAX8R (flat: rigid row of CAX4, all nodes fixed)',
        'contact': 'surface-to-surface penalty, frictionless, linear, K = %.3g N/mm^3 (100 E/h0)' % info['K'],
        'strain_theory': 'NLGEOM (large displacement)' if nlgeom else 'small strain (geometrically linear)',
        'overlap_definition': 'delta = U + c_b F/(E L), U = remote-arc displacement, c_b = %.4f' % cb,
        'ccx_version': fem_run.ccx_version(), 'wall_time_s': round(wt, 1), 'ccx_completed': ok,
        'n_points': int(len(t)),
        'generated': datetime.datetime.utcnow().strftime('%Y-%m-%dT%H:%M:%SZ'),
        'generator': 'core/calibration/fem_grid.py',
    }
    path = os.path.join(out, tag + '.csv')
    with open(path, 'w') as f:
        for k, v in hdr.items():
            f.write('# %s: %s\n' % (k, v))
        f.write('overlap_m,force_N,phase,cycle,remote_disp_m\n')
        for i in range(len(t)):
            f.write('%.8e,%.8e,%s,%d,%.8e\n' % (delta[i] * 1e-3, F[i], ph[i], cyc[i], U[i] * 1e-3))
    return tag, ok, wt, len(t)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', default=os.path.join(HERE, 'fem_data'))
    ap.add_argument('--work', default='/tmp/epc_fem')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--only', nargs='*', default=None, help='tags to run (default: all)')
    ap.add_argument('--skip-compliance', action='store_true', help='reuse <out>/compliance.json')
    ap.add_argument('--no-checks', action='store_true')
    ap.add_argument('--reuse', action='store_true', help='parse (do not re-run) decks already solved in --work')
    a = ap.parse_args()
    global REUSE
    REUSE = a.reuse
    os.makedirs(a.out, exist_ok=True)
    cpath = os.path.join(a.out, 'compliance.json')
    if a.skip_compliance and os.path.exists(cpath):
        comp = json.load(open(cpath))
    else:
        with cf.ThreadPoolExecutor(a.jobs) as ex:
            res = list(ex.map(lambda nu: compliance(a.out, a.work, nu), NU_COMPLIANCE))
            res35 = compliance(a.out, a.work, 0.30, L=0.35)
        comp = {'L': L_DEFAULT, 'n_core': N_DEFAULT, 'runs': res + [res35],
                'c_b': {('%.2f' % r['nu']): r['c_b'] for r in res},
                'c_b_other_L': {'L0.35_0.30': res35['c_b']}}
        json.dump(comp, open(cpath, 'w'), indent=1)
        print('compliance', json.dumps(comp, indent=1), flush=True)
    cbt = dict(comp['c_b'])
    cbt.update(comp.get('c_b_other_L', {}))
    jobs = [(t, r, nu, 'cyclic', None, role) for t, r, nu, role in GRID]
    if not a.no_checks:
        jobs += [(t, r, nu, k, o, 'check') for t, r, nu, k, o in CHECKS]
    if a.only:                                   # run the named tags, in the given order
        byname = {j[0]: j for j in jobs}
        jobs = [byname[t] for t in a.only if t in byname]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        futs = [ex.submit(run_case, t, r, nu, k, a.out, a.work, cbt, o, role) for t, r, nu, k, o, role in jobs]
        for fu in cf.as_completed(futs):
            print('done', fu.result(), flush=True)


if __name__ == '__main__':
    main()
