#!/usr/bin/env python3
"""CalculiX deck of two deformable spheres pressed apex to apex (axisymmetric CAX8R, units mm / N / MPa).

Each sphere is its whole hemisphere, meshed as in fem_deck.build_mesh (fine at the apex, every surface node on
the sphere). Sphere 1 lies above z = 0 (apex at the origin, equatorial plane z = R1), sphere 2 below (apex at
the origin, equatorial plane z = -R2). The equatorial plane of sphere 2 is held (u_z = 0), that of sphere 1 is
driven to u_z = -U, both free to slide radially (the symmetry of each sphere between its contact and its
opposite pole); so U is the change of the centre distance, the overlap a DEM code computes for the pair.
Contact: frictionless surface-to-surface penalty between the two deformable surfaces, sphere 1 the slave.
"""
import math

import fem_deck


def pair_scale(m1, m2):
    """Yield scale of the pair, used only to size the meshes: the contact radius at first yield of the body that
    yields first, a_y = sqrt(R* delta_y) with the pair's R* and E* (Hertz between two elastic bodies)."""
    Es = 1.0 / ((1 - m1['nu'] ** 2) / m1['E'] + (1 - m2['nu'] ** 2) / m2['E'])
    Rs = 1.0 / (1.0 / m1['R'] + 1.0 / m2['R'])
    py = min(m['py'] for m in (m1, m2) if m.get('plastic', True)) if any(m.get('plastic', True) for m in (m1, m2)) \
        else max(m1['py'], m2['py'])
    dy = Rs * (math.pi * py / (2.0 * Es)) ** 2
    return dict(Es=Es, Rs=Rs, py=py, dy=dy, Fy=4.0 / 3.0 * Es * math.sqrt(Rs) * dy ** 1.5, ay=math.sqrt(Rs * dy))


def _mirror(M, offset):
    """Sphere 2: the mesh of build_mesh mirrored to z < 0, ids shifted by offset; mirroring reverses the node order
    of each element (kept counter-clockwise), which puts the surface edge 1-2 on face 4."""
    nodes = {i + offset: (r, -z) for i, (r, z) in M['nodes'].items()}
    elems = []
    for con in M['elems']:
        n1, n2, n3, n4, m5, m6, m7, m8 = [c + offset for c in con]
        elems.append([n1, n4, n3, n2, m8, m7, m6, m5])
    return nodes, elems


def deck(m1, m2, path, n=9, core_fac=0.8, k_fac=100.0, c0_fac=0.05, nlgeom=True):
    """m1, m2: fem_deck.material(...) dicts (with R), each with 'plastic' (default True). path: (U, n_incr)
    segments of the change of the centre distance (mm, > 0 pressing). Returns (inp_text, info)."""
    sc = pair_scale(m1, m2)
    M1 = fem_deck.build_mesh(m1['R'], sc['ay'], m1['R'] / math.sqrt(2.0), n=n, core_fac=core_fac)
    M2 = fem_deck.build_mesh(m2['R'], sc['ay'], m2['R'] / math.sqrt(2.0), n=n, core_fac=core_fac)
    off = max(M1['nodes'])
    nodes2, elems2 = _mirror(M2, off)
    ne1 = len(M1['elems'])
    L = ['*HEADING', 'epcontact two spheres R1=%g R2=%g E1=%g E2=%g' % (m1['R'], m2['R'], m1['E'], m2['E'])]
    L.append('*NODE, NSET=NALL')
    for i in sorted(M1['nodes']):
        L.append('%d, %.12e, %.12e' % (i, M1['nodes'][i][0], M1['nodes'][i][1]))
    for i in sorted(nodes2):
        L.append('%d, %.12e, %.12e' % (i, nodes2[i][0], nodes2[i][1]))
    L.append('*ELEMENT, TYPE=CAX8R, ELSET=ESPH1')
    for k, con in enumerate(M1['elems']):
        L.append('%d, %s' % (k + 1, ', '.join(str(c) for c in con)))
    L.append('*ELEMENT, TYPE=CAX8R, ELSET=ESPH2')
    for k, con in enumerate(elems2):
        L.append('%d, %s' % (ne1 + k + 1, ', '.join(str(c) for c in con)))
    L += fem_deck.nset_lines('NAXIS', M1['axis'] + [i + off for i in M2['axis']])
    L += fem_deck.nset_lines('NTOP', M1['remote'])
    L += fem_deck.nset_lines('NBOT', [i + off for i in M2['remote']])
    ref = [i for i in M1['remote'] if i in M1['axis']][0]
    L += fem_deck.nset_lines('NREF', [ref])
    L.append('*SURFACE, NAME=SSPH1, TYPE=ELEMENT')
    L += ['%d, S1' % (idx + 1) for idx, f in M1['surf_faces']]
    L.append('*SURFACE, NAME=SSPH2, TYPE=ELEMENT')
    L += ['%d, S4' % (ne1 + idx + 1) for idx, f in M2['surf_faces']]
    for tag, m in (('M1', m1), ('M2', m2)):
        L += ['*MATERIAL, NAME=%s' % tag, '*ELASTIC', '%.10g, %.6g' % (m['E'], m['nu'])]
        if m.get('plastic', True):
            L += ['*PLASTIC', '%.10g, 0.0' % m['sy']]
    L += ['*SOLID SECTION, ELSET=ESPH1, MATERIAL=M1', '*SOLID SECTION, ELSET=ESPH2, MATERIAL=M2']
    h0 = min(M1['h0'], M2['h0'])
    K = k_fac * min(m1['E'], m2['E']) / h0
    L += ['*SURFACE INTERACTION, NAME=IPAIR', '*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR',
          '%.10g, 1e-9, %.6g' % (K, c0_fac * min(m1['R'], m2['R'])),
          '*CONTACT PAIR, INTERACTION=IPAIR, TYPE=SURFACE TO SURFACE', 'SSPH1, SSPH2',
          '*BOUNDARY', 'NAXIS, 1, 1', 'NBOT, 2, 2']
    L += fem_deck.load_steps(path, nlgeom)
    info = dict(n_elem=ne1 + len(elems2), h0=h0, K=K, refnode=ref, scale=sc, nring=(M1['nring'], M2['nring']))
    return '\n'.join(L) + '\n', info
