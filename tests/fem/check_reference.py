#!/usr/bin/env python3
"""Checks of the pure-Python reference of the fitted Rathbone-type law against theory (no ccx needed): Hertz
below yield (value, and the Hertz slope 3/2 F_y/delta_y at delta_y), continuity along fine DEM-like paths
(turning points, re-yield), elastic unloading from below yield retracing Hertz, and the identical-sphere
mapping (two identical spheres at overlap 2 delta carry the force of one sphere on a flat at delta). The law's
errors against FEM are checked by the C++ tests on held-out FEM cases, not here.

    /usr/bin/python3 tests/fem/check_reference.py        exit code 0 = pass, 1 = fail
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'core', 'calibration'))
import rathbone_reference as ref  # noqa: E402


def main():
    fails = []
    cal = ref.load_calibration()
    E, nu, sy, R = 200e9, 0.3, 400e6, 1e-3
    p = ref.params(E, nu, sy, R, cal)
    dy, Fy = p['dy'], p['Fy']
    # Hertz below yield, C1 at yield
    for x in (0.1, 0.5, 1.0):
        F = ref.virgin_force(p, x * dy)
        if abs(F / (p['k'] * (x * dy) ** 1.5) - 1) > 1e-12:
            fails.append('Hertz at x=%g' % x)
    h = 1e-6
    sl = (ref.virgin_force(p, (1 + h) * dy) - ref.virgin_force(p, (1 - h) * dy)) / (2 * h * Fy)
    if abs(sl - 1.5) > 1e-4:
        fails.append('slope at yield %.6f != 1.5' % sl)
    # fine path: load 30, unload to 0, reload 60, partial unload, reload 100
    xs = []
    for a, b in ((0, 30), (30, 0), (0, 60), (60, 40), (40, 100), (100, 0)):
        n = 3000
        xs += [a + (b - a) * i / n for i in range(1, n + 1)]
    st = ref.new_state()
    Fprev, xprev, worst = 0.0, 0.0, 0.0
    for x in xs:
        F = ref.step(p, st, x * dy)
        if F < 0:
            fails.append('negative force')
            break
        jump = abs(F - Fprev) / Fy / max(abs(x - xprev), 1e-12)
        worst = max(worst, jump)
        Fprev, xprev = F, x
    # slope bound: nothing steeper than ~ the unloading stiffness (finite difference over dx = 0.01..0.03)
    if worst > 50.0:
        fails.append('discontinuity along the path (max dF/dx = %.1f F_y)' % worst)
    # elastic unloading from below yield retraces Hertz
    st = ref.new_state()
    for x in (0.3, 0.8, 0.5, 0.2, 0.9):
        F = ref.step(p, st, x * dy)
        if abs(F / (Fy * x ** 1.5) - 1) > 1e-9:
            fails.append('elastic unloading at x=%g' % x)
    # identical spheres: same force at twice the overlap (docs/physics.md, "Conventions")
    path = [x * dy for x in (1, 5, 30, 12, 20, 45, 80, 50)]
    F1 = ref.force_path(E, nu, sy, R, path, cal)
    F2 = ref.force_path(E, nu, sy, R, [2 * d for d in path], cal, geometry='identical')
    if max(abs(a - b) for a, b in zip(F1, F2)) > 1e-9 * max(F1):
        fails.append('identical-sphere mapping')
    print('slope at yield / Hertz slope: %.6f; fine-path max |dF/dx|: %.1f F_y/delta_y' % (sl / 1.5, worst))
    for f in fails:
        print('FAIL:', f)
    print('PASS' if not fails else 'FAIL')
    return 0 if not fails else 1


if __name__ == '__main__':
    sys.exit(main())
