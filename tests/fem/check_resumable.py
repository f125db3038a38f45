#!/usr/bin/env python3
"""The step logic of the resumable FEM driver (core/calibration/fem_run.py) on a hand-made deck and output: a step
is held only when the bodies are apart at its start (force below 1e-3 of the largest) and it moves them further
apart; holding rewrites its prescribed displacement and nothing else."""
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'core', 'calibration'))
import fem_run  # noqa: E402


def deck(targets):
    lines = ['*HEADING', 'test']
    for u in targets:
        lines += ['*STEP, INC=2000, NLGEOM', '*STATIC', '1, 1.0, 1e-05, 1', '*BOUNDARY',
                  'NTOP, 2, 2, %.12e' % -u, '*NODE PRINT, NSET=NTOP, TOTALS=ONLY', 'RF', '*END STEP']
    return '\n'.join(lines) + '\n'


def write_dat(path, records):
    """records: (time, force z, displacement z) in the layout ccx prints them."""
    with open(path, 'w') as f:
        for t, F, U in records:
            f.write('\n total force (fx,fy,fz) for set NTOP and time  %.7e\n\n' % t)
            f.write('        0.000000E+00  %.6E  0.000000E+00\n' % F)
            f.write('\n displacements (vx,vy,vz) for set NREF and time  %.7e\n\n' % t)
            f.write('       5  0.000000E+00  %.6E  0.000000E+00\n' % U)


failures = []


def check(name, got, want):
    if got != want:
        failures.append('%s: got %r, expected %r' % (name, got, want))


with tempfile.TemporaryDirectory() as wd:
    # dummy step, press to 1.0, unload to 0.5 (contact lost on the way), unload further to 0.2, press to 0.8
    _, steps = fem_run.split_steps(deck([0.0, 1.0, 0.5, 0.2, 0.8]))
    check('step_target', fem_run.step_target(steps[2]), -0.5)
    moved = fem_run.with_target(steps[3], -0.5)
    check('with_target value', fem_run.step_target(moved), -0.5)
    check('with_target keeps the rest', [l for l in moved if 'NTOP, 2, 2' not in l],
          [l for l in steps[3] if 'NTOP, 2, 2' not in l])
    write_dat(os.path.join(wd, 'job.dat'), [(1.0, 0.0, 0.0), (2.0, -4.0, -1.0), (3.0, 1e-4, -0.5)])
    check('apart and moving apart: held', fem_run.separated_at(wd, ['job'], 3, steps), True)
    check('pressing again: not held', fem_run.separated_at(wd, ['job'], 4, steps), False)
    write_dat(os.path.join(wd, 'job.dat'), [(1.0, 0.0, 0.0), (2.0, -4.0, -1.0), (3.0, -0.2, -0.5)])
    check('still in contact (5 % of the largest force): not held',
          fem_run.separated_at(wd, ['job'], 3, steps), False)
    # a later part overrides an earlier one at the same time
    write_dat(os.path.join(wd, 'job1.dat'), [(3.0, 0.0, -0.5)])
    check('later part read', fem_run.separated_at(wd, ['job', 'job1'], 3, steps), True)
    with open(os.path.join(wd, fem_run.HELD_FILE), 'w') as f:
        f.write('4 -5.000000000000e-01\n')
    check('held_steps', fem_run.held_steps(wd), {4: -0.5})

if failures:
    print('\n'.join(failures))
    sys.exit(1)
print('resumable driver step logic: all checks passed')
