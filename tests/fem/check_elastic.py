#!/usr/bin/env python3
"""Small FEM check (CalculiX) of the reference model: an elastic-perfectly plastic sphere (E/sigma_y = 1000,
nu = 0.3), the whole hemisphere with its equatorial plane driven (core/calibration/fem_hemisphere.py: production
mesh, NLGEOM), pressed on a rigid flat up to the yield overlap delta_y. The force against the approach of the
centre must match Hertz within 0.5 % at every output point with 0.2 <= delta/delta_y <= 1 (the 0.1 delta_y point
is printed but not judged: its contact radius spans only ~2 core elements).

    /usr/bin/python3 tests/fem/check_elastic.py [--work-dir DIR] [--tol 0.005]

Exit code 0 = pass, 1 = fail, 2 = ccx missing or crashed. Runs in ~10-20 s single-threaded.
"""
import argparse
import math
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'core', 'calibration'))
import fem_deck  # noqa: E402
import fem_hemisphere  # noqa: E402
import fem_run   # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--work-dir', default=None)
    ap.add_argument('--tol', type=float, default=0.005)
    a = ap.parse_args()
    if shutil.which('ccx') is None and not os.path.exists(fem_run.CCX):
        print('ccx not found'); return 2
    wd = a.work_dir or tempfile.mkdtemp(prefix='epc_fem_check_')
    E, nu, ratio = 200000.0, 0.3, 1000.0
    m = fem_deck.material(E, nu, E / ratio, 1.0)
    txt, info = fem_deck.deck(m, [(m['dy'], 10)], n=fem_hemisphere.MESH_N, nlgeom=True, hemisphere=True)
    wt, rc = fem_run.run(txt, wd, timeout=600)
    if rc != 0 or not fem_run.ccx_completed(wd):
        print('ccx failed, rc =', rc, 'see', wd); return 2
    t, F, U = fem_run.parse_dat(os.path.join(wd, 'job.dat'))
    F, U = -180.0 * F, -U
    k = 4.0 / 3.0 * m['Es'] * math.sqrt(m['R'])
    print('mesh: %d CAX8R elements, h0 = %.3f a_y; ccx %s; wall %.1f s; work dir %s'
          % (info['n_elem'], info['h0'] / m['ay'], fem_run.ccx_version(), wt, wd))
    print(' delta/delta_y   F_FEM/F_Hertz')
    worst = 0.0
    for Ui, Fi in zip(U, F):
        if Ui <= 0:
            continue
        d = Ui                          # the approach of the centre: no compliance enters
        r = Fi / (k * d ** 1.5)
        judged = d / m['dy'] >= 0.2 - 1e-9
        if judged:
            worst = max(worst, abs(r - 1))
        print('   %6.3f        %.5f %s' % (d / m['dy'], r, '' if judged else '(not judged)'))
    ok = worst <= a.tol
    print('max |F/F_Hertz - 1| = %.3f %% (tolerance %.1f %%): %s' % (100 * worst, 100 * a.tol, 'PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
