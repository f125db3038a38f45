#!/usr/bin/env python3
"""FEM reference of an elastic-perfectly plastic sphere on a rigid flat, as a DEM code measures it.

    /usr/bin/python3 core/calibration/fem_hemisphere.py [--jobs 2] [--only TAG ...] [--list]

The whole hemisphere is meshed (fem_deck.deck(..., hemisphere=True)); its equatorial plane is driven, so the
overlap is the approach of the sphere's centre towards the flat, with no fitted compliance, and every run is
geometrically non-linear (NLGEOM). One run per material: load -> unload -> re-load past the maximum at several
maxima, a partial unloading among them. The convergence runs (increments, mesh, contact stiffness, elastic range)
are listed in CHECKS. Each finished run writes <out>/<tag>.csv at once; raw ccx files go to --work, where a run
that was stopped part-way continues from its last completed step when it is started again.
"""
import argparse
import concurrent.futures as cf
import datetime
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fem_deck  # noqa: E402
import fem_run   # noqa: E402
from fem_grid import label_phases  # noqa: E402

E_MPA = 200000.0           # only E/sigma_y and nu matter for F/F_y against delta/delta_y (and delta_y/R)
R_MM = 1.0
OUT_DEFAULT = os.path.join(HERE, 'fem_hemisphere')
MESH_N = 9                 # core divisions of the production mesh (the refinement table decides)
INC_PER_DOUBLING = 45      # loading increments per doubling of delta. The refinement runs (15/30/60) put 30 per
                           # doubling 0.5 % low at 120 delta_y on the hardest material (first order): 45 halves that.
CONV_INC = 30              # the refinement runs' base level (their mesh and contact variants share it)
X_MAX = 150.0              # largest maximum, in delta_y ...
DELTA_CAP_R = 0.1          # ... or delta/R = 0.1, whichever comes first;
SOFT, X_MAX_SOFT = 150.0, 450.0   # ... but up to 450 delta_y for E/sigma_y <= 150 (see maxima_for)
MAXIMA = (5.0, 20.0, 50.0, 100.0, 150.0)
PARTIAL_AT = 20.0          # the maximum with a partial unloading (to about half the force) before the full one

# (tag, E/sigma_y, nu, role). Held-out cases were chosen before any fit and before any choice of form.
GRID = [
    ('r30_nu30', 30, 0.30, 'fit'),
    ('r100_nu30', 100, 0.30, 'fit'),
    ('r300_nu30', 300, 0.30, 'fit'),
    ('r1000_nu30', 1000, 0.30, 'fit'),
    ('r3000_nu30', 3000, 0.30, 'fit'),
    ('r30_nu15', 30, 0.15, 'fit'),
    ('r300_nu15', 300, 0.15, 'fit'),
    ('r3000_nu15', 3000, 0.15, 'fit'),
    ('r30_nu45', 30, 0.45, 'fit'),
    ('r300_nu45', 300, 0.45, 'fit'),
    ('r3000_nu45', 3000, 0.45, 'fit'),
    ('r100_nu15', 100, 0.15, 'fit'),
    ('r100_nu45', 100, 0.45, 'fit'),
    ('r1000_nu15', 1000, 0.15, 'fit'),
    ('r1000_nu45', 1000, 0.45, 'fit'),
    ('r60_nu22', 60, 0.22, 'holdout'),
    ('r150_nu35', 150, 0.35, 'holdout'),
    ('r500_nu30', 500, 0.30, 'holdout'),
]
# Convergence and verification runs at the softest and the hardest material of the grid (tag, E/sy, nu, kind,
# options). kind 'mono' is the loading path alone; 'cyclic' the full path; 'elastic' a purely elastic load.
# kind 'conv' loads to 0.8 of the largest maximum, unloads fully, re-loads past it to the largest maximum and
# unloads fully again: the refinement is judged where it matters most, at the largest overlap.
CHECKS = [
    ('elastic_nu30', 1000, 0.30, 'elastic', dict()),
    ('elastic_nu15', 1000, 0.15, 'elastic', dict()),
    ('elastic_nu45', 1000, 0.45, 'elastic', dict()),
    # linear elasticity (no NLGEOM): the bulk compliance of a finite sphere alone, without finite-strain effects
    ('elastic_small_nu30', 1000, 0.30, 'elastic', dict(nlgeom=False)),
]
for _tag, _r in (('r3000_nu30', 3000), ('r30_nu30', 30)):
    CHECKS += [
        ('conv_%s' % _tag, _r, 0.30, 'conv', dict(inc=CONV_INC)),
        ('conv_%s_inc15' % _tag, _r, 0.30, 'conv', dict(inc=15)),
        ('conv_%s_n6' % _tag, _r, 0.30, 'conv', dict(n=6, inc=CONV_INC)),
        ('conv_%s_inc60' % _tag, _r, 0.30, 'conv', dict(inc=60)),
        ('conv_%s_n12' % _tag, _r, 0.30, 'conv', dict(n=12, inc=CONV_INC)),
        ('conv_%s_k10' % _tag, _r, 0.30, 'conv', dict(k_fac=1000.0, inc=CONV_INC)),
    ]


def maxima_for(m):
    """Maxima of the cyclic path in delta/delta_y: those of MAXIMA well below the cap, then the cap itself.
    The cap is 150 delta_y or delta/R = 0.1, whichever comes first; soft materials (E/sigma_y <= SOFT) go on to
    delta/R = 0.1, the largest sphere-wall overlap of the die-compaction example (E/sigma_y = 133)."""
    ratio = m['E'] / m['sy']
    cap = DELTA_CAP_R * m['R'] / m['dy']
    cap = min(cap, X_MAX_SOFT if ratio <= SOFT else X_MAX)
    mx = [x for x in MAXIMA if x < 0.75 * cap] + [round(cap, 2)]
    if len(mx) < 4:                                  # the softest materials: still several cycles
        mx = [x for x in (2.0, 5.0, 10.0) if x < 0.75 * cap] + [mx[-1]]
    return mx


def res_est(m):
    """Rough residual-overlap ratio, used only to place the fine increments around contact loss."""
    return 1.045 * (1 - m ** -0.28) * (1 - m ** -0.69) if m > 1 else 0.0


def load_segments(U0, U1, inc):
    """Loading from U0 to U1 with `inc` increments per doubling, spaced geometrically: ccx divides a step into
    equal increments, so the segment is cut into steps of at most a quarter doubling each."""
    nd = math.log(U1 / U0) / math.log(2.0)
    nsteps = max(1, int(math.ceil(4.0 * nd - 1e-9)))
    per = max(2, int(round(inc * nd / nsteps)))
    return [(U0 * (U1 / U0) ** ((k + 1) / nsteps), per) for k in range(nsteps)]


def cyclic_path(dy, maxima, inc=INC_PER_DOUBLING):
    """(U_target, n_incr) segments in absolute U (mm). Loading: `inc` increments per doubling of delta; unloading
    proportionally fine, and single-increment steps through contact loss and re-contact (calculix.md: the contact
    status oscillates otherwise)."""
    P = [(dy, max(8, inc // 2))]
    prev = dy
    for ci, mx in enumerate(maxima):
        Um = mx * dy
        P += load_segments(prev, Um, inc)
        rho = res_est(mx) * Um
        span = Um - rho
        n_unl = max(8, inc)
        if mx == PARTIAL_AT or (PARTIAL_AT not in maxima and ci == 1):
            P.append((rho + 0.63 * span, max(5, n_unl // 2)))
            P.append((Um, max(5, n_unl // 2)))
        P.append((Um - 0.80 * span, n_unl))
        for f in (0.14, 0.10, 0.07, 0.05, 0.035, 0.02, 0.01, 0.0, -0.02, -0.05, -0.12, -0.3):
            P.append((rho + f * span, 1))
        if ci == len(maxima) - 1:
            break
        for f in (-0.12, -0.03, 0.0, 0.015, 0.03, 0.05, 0.08, 0.12, 0.2):
            P.append((rho + f * span, 1))
        P.append((Um, max(6, (3 * n_unl) // 4)))
        prev = Um
    return P


def mono_path(dy, maxima, inc=INC_PER_DOUBLING):
    P = [(dy, max(8, inc // 2))]
    prev = dy
    for mx in maxima:
        P += load_segments(prev, mx * dy, inc)
        prev = mx * dy
    return P


def elastic_path(dy, inc=INC_PER_DOUBLING):
    """Elastic loading from delta_y/100 to delta/R = 0.01 (E/sigma_y = 1000: delta_y/R ~ 5e-6), 4 increments
    per doubling (an elastic contact needs no finer ones)."""
    return [(dy / 100.0, 4)] + load_segments(dy / 100.0, 0.01 * R_MM, 4)


def solve(txt, wd, F_scale):
    """Run the deck in wd, continuing a run of the same deck stopped part-way there (fem_run.run_resumable; a
    finished one is only read again); return wall time, completion, and per increment the step time, total force (N),
    displacement U (mm), phase and cycle."""
    wt, ok, t, F, U = fem_run.run_resumable(txt, wd, timeout=6 * 3600)
    F, U = -180.0 * F, -U              # ccx reports a 2-degree segment of the axisymmetric body; U > 0 pressing
    F = np.where(np.abs(F) < 1e-12 * F_scale, 0.0, F)
    keep = t > 1.0 + 1e-9              # drop the dummy first step
    t, F, U = t[keep], F[keep], U[keep]
    ph, cyc = label_phases(U, F)
    return wt, ok, t, F, U, ph, cyc


def held_header(wd):
    """Header line for the steps the run held apart instead of moving them further apart (fem_run.run_resumable),
    none for a run that held none."""
    held = fem_run.held_steps(wd)
    if not held:
        return {}
    return {'steps_held_apart': '; '.join('step %d held at U = %.6g m (the bodies apart, zero force)'
                                          % (k, -v * 1e-3) for k, v in sorted(held.items()))}


def write_curve(out, tag, hdr, U, F, ph, cyc):
    """<out>/<tag>.csv in SI units (the runs are in mm), written whole or not at all."""
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, tag + '.csv')
    with open(path + '.part', 'w') as f:
        for k, v in hdr.items():
            f.write('# %s: %s\n' % (k, v))
        f.write('overlap_m,force_N,phase,cycle,remote_disp_m\n')
        for i in range(len(U)):
            f.write('%.10e,%.10e,%s,%d,%.10e\n' % (U[i] * 1e-3, F[i], ph[i], cyc[i], U[i] * 1e-3))
    os.replace(path + '.part', path)


def run_case(tag, ratio, nu, kind, out, work, opts=None, role=''):
    opts = dict(opts or {})
    n = opts.pop('n', MESH_N)
    inc = opts.pop('inc', INC_PER_DOUBLING)
    k_fac = opts.pop('k_fac', 100.0)
    nlgeom = opts.pop('nlgeom', True)
    m = fem_deck.material(E_MPA, nu, E_MPA / ratio, R_MM)
    if kind == 'elastic':
        mx = []
        segs = elastic_path(m['dy'], inc)
    elif kind == 'conv':
        top = maxima_for(m)[-1]
        mx = [round(0.8 * top, 2), top]
        segs = cyclic_path(m['dy'], mx, inc)
    else:
        mx = maxima_for(m)
        segs = (mono_path if kind == 'mono' else cyclic_path)(m['dy'], mx, inc)
    Umax = max(u for u, _ in segs)
    # contact elements must exist beyond the contact edge at the largest overlap (the gap there is ~ delta)
    c0 = max(0.05, 3.0 * Umax / R_MM)
    txt, info = fem_deck.deck(m, segs, n=n, nlgeom=nlgeom, hemisphere=True, k_fac=k_fac, c0_fac=c0,
                              plastic=(kind != 'elastic'))
    wt, ok, t, F, U, ph, cyc = solve(txt, os.path.join(work, tag), m['Fy'])
    if not ok:                         # stopped or failed: no curve (started again, the run continues)
        return tag, ok, round(wt), len(t)
    hdr = {
        'tag': tag, 'role': role, 'kind': kind,
        'E_Pa': E_MPA * 1e6, 'nu': nu, 'sigma_y_Pa': E_MPA / ratio * 1e6, 'E_over_sigma_y': ratio,
        'R_m': R_MM * 1e-3, 'E_star_Pa': m['Es'] * 1e6, 'p_y_Pa': m['py'] * 1e6,
        'delta_y_m': m['dy'] * 1e-3, 'F_y_N': m['Fy'], 'maxima_delta_over_delta_y': mx,
        'mesh': '%d CAX8R elements (core %dx%d, %d rings), smallest element %.4g m (= %.3f a_y), whole hemisphere'
                % (info['n_elem'], n, n, info['nring'], info['h0'] * 1e-3, info['h0'] / m['ay']),
        'element_type': 'CAX8R (flat: rigid row of CAX4, all nodes fixed)',
        'contact': 'surface-to-surface penalty, frictionless, linear, K = %.3g N/mm^3 (%g E/h0), c0 = %.3g R'
                   % (info['K'], k_fac, c0),
        'strain_theory': 'NLGEOM (finite strain and rotation)' if nlgeom else 'small strain (geometrically linear)',
        'increments_per_doubling': inc,
        'overlap_definition': 'delta = U, the approach of the centre (equatorial plane) towards the flat',
        'ccx_version': fem_run.ccx_version(), 'wall_time_s': round(wt, 1), 'ccx_completed': ok,
        'n_points': int(len(t)),
    }
    hdr.update(held_header(os.path.join(work, tag)))
    hdr.update({
        'generated': datetime.datetime.utcnow().strftime('%Y-%m-%dT%H:%M:%SZ'),
        'generator': 'core/calibration/fem_hemisphere.py',
    })
    write_curve(out, tag, hdr, U, F, ph, cyc)
    return tag, ok, round(wt), len(t)


def all_jobs():
    return ([(t, r, nu, 'cyclic', None, role) for t, r, nu, role in GRID]
            + [(t, r, nu, k, o, 'check') for t, r, nu, k, o in CHECKS])


def command_line(doc, out, work, jobs, describe):
    """The grid drivers' shared command line: parse it, select the jobs (tuples whose first item is the tag) and
    print them for --list. Returns (args, selected jobs), or (args, None) when nothing is to be run."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', default=out)
    ap.add_argument('--work', default=work)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--only', nargs='*', default=None, help='tags to run, in this order (default: all)')
    ap.add_argument('--missing', action='store_true', help='only the tags without a CSV in --out')
    ap.add_argument('--list', action='store_true', help='print the tags and exit')
    a = ap.parse_args()
    if a.only:
        byname = {j[0]: j for j in jobs}
        unknown = [t for t in a.only if t not in byname]
        if unknown:
            sys.exit('unknown tags: %s' % ' '.join(unknown))
        jobs = [byname[t] for t in a.only]
    if a.missing:
        jobs = [j for j in jobs if not os.path.exists(os.path.join(a.out, j[0] + '.csv'))]
    if a.list:
        for j in jobs:
            print(describe(j))
        return a, None
    return a, jobs


def run_all(jobs, n_jobs, run):
    """Run each job through run(job) on n_jobs threads (one ccx each), reporting each as it finishes."""
    with cf.ThreadPoolExecutor(n_jobs) as ex:
        for fu in cf.as_completed([ex.submit(run, j) for j in jobs]):
            print('done', fu.result(), flush=True)


def main():
    a, jobs = command_line(__doc__, OUT_DEFAULT, '/tmp/epc_fem_hemisphere', all_jobs(),
                           lambda j: '%s %s %s %s %s' % (j[0], j[1], j[2], j[3], j[5]))
    if jobs is not None:
        run_all(jobs, a.jobs, lambda j: run_case(j[0], j[1], j[2], j[3], a.out, a.work, j[4], j[5]))


if __name__ == '__main__':
    main()
