#!/usr/bin/env python3
"""FEM of pairs of deformable spheres as they occur in a bed: unequal radii and dissimilar materials.

    /usr/bin/python3 core/calibration/fem_pairs.py [--jobs 2] [--only TAG ...] [--missing] [--list]

Two hemispheres apex to apex (fem_pair_deck), NLGEOM, the production mesh of the sphere-on-flat reference
(fem_hemisphere) and 30 increments per doubling, delta = change of the centre distance. Each case loads -> unloads (partially, then
fully) -> re-loads past each maximum, the maxima set by the pair's yield overlap as in fem_hemisphere.maxima_for.
Each finished run writes <out>/<tag>.csv with both materials in its header.
"""
import datetime
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fem_deck       # noqa: E402
import fem_hemisphere as hemi  # noqa: E402
import fem_pair_deck  # noqa: E402
import fem_run        # noqa: E402

OUT_DEFAULT = os.path.join(HERE, 'fem_pairs')
E_MPA = hemi.E_MPA

# (tag, sphere 1, sphere 2, role); a sphere is (R/R_ref, E/E_ref, E/sigma_y or None for elastic, nu).
# R_ref = 1 mm is the larger radius; E_ref = 200 GPa.
PAIRS = [
    ('same_r1_e300', (1.0, 1.0, 300, 0.30), (1.0, 1.0, 300, 0.30), 'check'),    # = sphere on flat at delta/2
    ('same_r2_e300', (1.0, 1.0, 300, 0.30), (0.5, 1.0, 300, 0.30), 'fit'),
    ('same_r4_e300', (1.0, 1.0, 300, 0.30), (0.25, 1.0, 300, 0.30), 'fit'),
    ('same_r10_e300', (1.0, 1.0, 300, 0.30), (0.1, 1.0, 300, 0.30), 'fit'),
    ('hard_on_soft_r1', (1.0, 20.0, None, 0.30), (1.0, 1.0, 100, 0.30), 'fit'),
    ('hard_on_soft_r4', (0.25, 20.0, None, 0.30), (1.0, 1.0, 100, 0.30), 'fit'),
    ('sy3_r1', (1.0, 1.0, 100, 0.30), (1.0, 1.0, 300, 0.30), 'fit'),
    ('sy10_r1', (1.0, 1.0, 100, 0.30), (1.0, 1.0, 1000, 0.30), 'fit'),
    ('e3_r1', (1.0, 3.0, 300, 0.30), (1.0, 1.0, 100, 0.30), 'fit'),
    ('hard_on_soft_e1000_r1', (1.0, 20.0, None, 0.30), (1.0, 1.0, 1000, 0.30), 'fit'),
    # held out of every pair fit (chosen before any)
    ('same_r3_e150', (1.0, 1.0, 150, 0.35), (1.0 / 3.0, 1.0, 150, 0.35), 'holdout'),
    ('hard_on_soft_r2_e300', (0.5, 20.0, None, 0.30), (1.0, 1.0, 300, 0.30), 'holdout'),
    ('sy5_e3_r2', (1.0, 3.0, 500, 0.25), (0.5, 1.0, 100, 0.35), 'holdout'),
]


def sphere(spec):
    Rr, Er, ratio, nu = spec
    E = E_MPA * Er
    m = fem_deck.material(E, nu, E / ratio if ratio else E, Rr)
    m['plastic'] = ratio is not None
    return m


# Increments per doubling: the sphere-on-flat refinement runs put 30 per doubling within 0.53 % of the converged
# loading force at the hardest material (45: 0.34 %); the pairs' targets are 3 %, and a pair has twice the mesh.
PAIR_INC_PER_DOUBLING = hemi.CONV_INC


def run_pair(tag, s1, s2, out, work, role, n=hemi.MESH_N, inc=PAIR_INC_PER_DOUBLING):
    m1, m2 = sphere(s1), sphere(s2)
    sc = fem_pair_deck.pair_scale(m1, m2)
    # maxima from the pair's scales, as for a sphere on a flat: two identical spheres (R* = R/2, E* = E'/2) at
    # overlap delta are one sphere on a flat at delta/2, so the flat's delta/R <= 0.1 is delta/R* <= 0.4 here
    proxy = dict(E=sc['Es'] * 2.0, sy=min(m['sy'] for m in (m1, m2) if m['plastic']), R=4.0 * sc['Rs'], dy=sc['dy'])
    mx = hemi.maxima_for(proxy)
    segs = hemi.cyclic_path(sc['dy'], mx, inc)
    Umax = max(u for u, _ in segs)
    txt, info = fem_pair_deck.deck(m1, m2, segs, n=n, c0_fac=max(0.05, 3.0 * Umax / min(m1['R'], m2['R'])))
    wt, ok, t, F, U, ph, cyc = hemi.solve(txt, os.path.join(work, tag), sc['Fy'])
    if not ok:                         # stopped or failed: no curve (started again, the run continues)
        return tag, ok, round(wt), len(t)
    hdr = {'tag': tag, 'role': role, 'kind': 'pair'}
    for k, m in (('1', m1), ('2', m2)):
        hdr.update({'R%s_m' % k: m['R'] * 1e-3, 'E%s_Pa' % k: m['E'] * 1e6, 'nu%s' % k: m['nu'],
                    'sigma_y%s_Pa' % k: (m['sy'] * 1e6 if m['plastic'] else 'elastic')})
    hdr.update({
        'R_star_m': sc['Rs'] * 1e-3, 'E_star_Pa': sc['Es'] * 1e6, 'p_y_Pa': sc['py'] * 1e6,
        'delta_y_m': sc['dy'] * 1e-3, 'F_y_N': sc['Fy'], 'maxima_delta_over_delta_y': mx,
        'mesh': '%d CAX8R elements (two hemispheres, core %dx%d each), smallest element %.4g m'
                % (info['n_elem'], n, n, info['h0'] * 1e-3),
        'contact': 'surface-to-surface penalty between the deformable surfaces, frictionless, K = %.3g N/mm^3'
                   % info['K'],
        'strain_theory': 'NLGEOM (finite strain and rotation)', 'increments_per_doubling': inc,
        'overlap_definition': 'delta = change of the centre distance (the equatorial planes)',
        'ccx_version': fem_run.ccx_version(), 'wall_time_s': round(wt, 1), 'ccx_completed': ok,
        'n_points': int(len(t)),
    })
    hdr.update(hemi.held_header(os.path.join(work, tag)))
    hdr.update({'generated': datetime.datetime.utcnow().strftime('%Y-%m-%dT%H:%M:%SZ'),
                'generator': 'core/calibration/fem_pairs.py'})
    hemi.write_curve(out, tag, hdr, U, F, ph, cyc)
    return tag, ok, round(wt), len(t)


def main():
    a, jobs = hemi.command_line(__doc__, OUT_DEFAULT, '/tmp/epc_fem_pairs', list(PAIRS),
                                lambda j: ' '.join(str(x) for x in j))
    if jobs is not None:
        hemi.run_all(jobs, a.jobs, lambda j: run_pair(j[0], j[1], j[2], a.out, a.work, j[3]))


if __name__ == '__main__':
    main()
