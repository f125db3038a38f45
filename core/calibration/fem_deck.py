#!/usr/bin/env python3
"""CalculiX deck generator: elastic-perfectly plastic sphere pressed on a rigid frictionless flat.

Axisymmetric (CAX8R), units mm / N / MPa, sphere radius R (default 1 mm).

Geometry / mesh
---------------
Only the part of the sphere within a distance L (default 0.5 R) of the apex is meshed.
The mesh is built in (r, d) coordinates (r = radius, d = depth below the sphere surface) and mapped
to (r, z) by z = z_s(r) + d with z_s(r) = R - sqrt(R^2 - r^2), so every surface node lies exactly on
the sphere. Near the apex there is a square core [0,c]^2 of n x n elements (c = core_fac * a_y,
a_y = yield contact radius); outside it an O-grid of rings whose radius grows geometrically
(ratio q ~ 1 + (pi/2)/(2n)), square at the core and blending into a circle of radius L after a few
rings, so elements are nearly square everywhere and their size is ~ 0.1 x distance from the apex.

Boundary conditions
-------------------
* axis nodes (moved 1e-6*h0 off r = 0, see calculix.md) : u_r = 0
* remote arc (|rho| = L)  : rigid grip, u_r = 0, u_z = -U (displacement control)
* rigid flat: one row of CAX4 elements below z = 0 with ALL nodes fixed (perfectly rigid),
  frictionless surface-to-surface penalty contact, linear pressure-overclosure with slope
  K = k_fac * E / h0.

Overlap definition
------------------
Truncated region (hemisphere=False): U is the displacement of the remote arc. The Hertzian approach is
measured from points far from the contact, which in a half-space would themselves move by the Boussinesq far
field at distance L; the rigid grip holds them, so delta = U + C*F with C = c_b(nu) / (E * L), c_b calibrated
from elastic runs (see README).
Whole hemisphere (hemisphere=True): U is the displacement of the equatorial plane, i.e. the approach of the
sphere's centre, and delta = U with no compliance.
"""
import math

import numpy as np


def material(E, nu, sy, R=1.0):
    Es = E / (1.0 - nu * nu)
    py = 1.295 * math.exp(0.736 * nu) * sy
    dy = R * (math.pi * py / (2.0 * Es)) ** 2
    Fy = 4.0 / 3.0 * Es * math.sqrt(R) * dy ** 1.5
    ay = math.sqrt(R * dy)
    return dict(E=E, nu=nu, sy=sy, R=R, Es=Es, py=py, dy=dy, Fy=Fy, ay=ay)


def build_mesh(R, ay, L, n=6, core_fac=0.8, blend=4, qfac=1.0):
    """Return nodes (dict id->(r,z)), elements list of (id, 8 node ids), and sets."""
    c = core_fac * ay
    h0 = c / n
    # ---- parametric (r,d) node grid, built with corner + midside nodes on a 2x-fine lattice ----
    pts = {}          # key -> (r,d)
    key_id = {}

    def nid(key, rd):
        if key not in key_id:
            key_id[key] = len(key_id) + 1
            pts[key_id[key]] = rd
        return key_id[key]

    elems = []
    # core lattice (2n+1)x(2n+1), index (i,j): r = i*c/(2n), d = j*c/(2n)
    for i in range(2 * n + 1):
        for j in range(2 * n + 1):
            if (i % 2 == 1) and (j % 2 == 1):
                continue
            nid(('c', i, j), (i * c / (2 * n), j * c / (2 * n)))
    for ei in range(n):
        for ej in range(n):
            i, j = 2 * ei, 2 * ej
            # CCW in (r,d) plane: with x=r, y=d ; (r,z) orientation is preserved by z = zs + d
            n1 = key_id[('c', i, j)]; n2 = key_id[('c', i + 2, j)]
            n3 = key_id[('c', i + 2, j + 2)]; n4 = key_id[('c', i, j + 2)]
            m5 = key_id[('c', i + 1, j)]; m6 = key_id[('c', i + 2, j + 1)]
            m7 = key_id[('c', i + 1, j + 2)]; m8 = key_id[('c', i, j + 1)]
            elems.append(('core', ei, ej, [n1, n2, n3, n4, m5, m6, m7, m8]))
    # core boundary, angular index k = 0..4n (half steps): from (c,0) up to (c,c) then to (0,c)
    def sq(k):
        if k <= 2 * n:
            return ('c', 2 * n, k), (c, k * c / (2 * n))
        return ('c', 4 * n - k, 2 * n), ((4 * n - k) * c / (2 * n), c)

    def circ(k):
        phi = (math.pi / 2) * k / (4 * n)
        return (math.sqrt(2.0) * c * math.cos(phi), math.sqrt(2.0) * c * math.sin(phi))

    q = 1.0 + qfac * (math.pi / 2) / (2 * n)
    nring = int(math.ceil(math.log(L / c) / math.log(q)))
    q = (L / c) ** (1.0 / nring)
    # ring levels at half steps: level m = 0..2*nring, scale s = q^(m/2)
    def ring_pt(m, k):
        s = q ** (m / 2.0)
        w = min(1.0, (m / 2.0) / blend)
        S = sq(k)[1]
        C = circ(k)
        return (s * ((1 - w) * S[0] + w * C[0]), s * ((1 - w) * S[1] + w * C[1]))

    def rkey(m, k):
        if m == 0:
            return sq(k)[0]
        return ('r', m, k)

    for m in range(1, 2 * nring + 1):
        for k in range(4 * n + 1):
            if (m % 2 == 1) and (k % 2 == 1):
                continue
            nid(rkey(m, k), ring_pt(m, k))
    for er in range(nring):
        for ek in range(2 * n):
            m, k = 2 * er, 2 * ek
            # local: direction 1 = along ring (k increasing, from surface towards axis),
            # direction 2 = outward (m increasing). CCW in (r,d)? at k=0 ring direction is +d,
            # outward is +r -> take node order (m,k),(m+2,k),(m+2,k+2),(m,k+2): +r then +d: CCW.
            n1 = key_id[rkey(m, k)]; n2 = key_id[rkey(m + 2, k)]
            n3 = key_id[rkey(m + 2, k + 2)]; n4 = key_id[rkey(m, k + 2)]
            m5 = key_id[rkey(m + 1, k)]; m6 = key_id[rkey(m + 2, k + 1)]
            m7 = key_id[rkey(m + 1, k + 2)]; m8 = key_id[rkey(m, k + 1)]
            elems.append(('ring', er, ek, [n1, n2, n3, n4, m5, m6, m7, m8]))
    # ---- sets ----
    surf_faces = []   # (elem index, face number) on d = 0
    axis_nodes, remote_nodes, surf_nodes = set(), set(), set()
    for idx, (kind, a, b, con) in enumerate(elems):
        if kind == 'core' and b == 0:
            surf_faces.append((idx, 1))      # face 1 = nodes 1-2 (d = 0)
        if kind == 'ring' and b == 0:
            surf_faces.append((idx, 1))      # nodes 1-2 lie on k = 0 (d = 0)
    for key, i in key_id.items():
        r, d = pts[i]
        if abs(r) < 1e-14 * L:
            axis_nodes.add(i)
        if abs(d) < 1e-14 * L:
            surf_nodes.add(i)
        if key[0] == 'r' and key[1] == 2 * nring:
            remote_nodes.add(i)
    # ---- map to physical (r,z) ----
    off = 1e-6 * h0
    nodes = {}
    for i, (r, d) in pts.items():
        rr = off if i in axis_nodes else r
        zs = R - math.sqrt(max(R * R - r * r, 0.0))
        nodes[i] = (rr, zs + d)
    # check orientation (signed area of corner quad > 0)
    for kind, a, b, con in elems:
        p = [nodes[j] for j in con[:4]]
        A = 0.0
        for t in range(4):
            x1, y1 = p[t]; x2, y2 = p[(t + 1) % 4]
            A += x1 * y2 - x2 * y1
        assert A > 0, ('clockwise element', kind, a, b)
    return dict(nodes=nodes, elems=[e[3] for e in elems], surf_faces=surf_faces,
                axis=sorted(axis_nodes), remote=sorted(remote_nodes), surf=sorted(surf_nodes),
                h0=h0, c=c, q=q, nring=nring, L=L, n=n)


def nset_lines(name, ids):
    """*NSET card, twelve ids a line."""
    out = ['*NSET, NSET=%s' % name]
    ids = list(ids)
    for k in range(0, len(ids), 12):
        out.append(', '.join(str(x) for x in ids[k:k + 12]))
    return out


def load_steps(path, nlgeom, driven='NTOP', ref='NREF'):
    """A dummy first step with nothing moved (calculix.md: avoids the initial-interference relaxation), then one
    *STATIC step per (U, n_incr) segment of the path with fixed increments: the driven set moves to u_z = -U; the
    total reaction of the driven set and the displacement of the reference node are printed every increment."""
    out = []
    for U, ninc in [(0.0, 1)] + list(path):
        out += ['*STEP, INC=2000' + (', NLGEOM' if nlgeom else ''), '*STATIC',
                '%.6g, 1.0, %.6g, %.6g' % (1.0 / ninc, 1e-5, 1.0 / ninc),
                '*BOUNDARY', '%s, 2, 2, %.12e' % (driven, -U),
                '*NODE PRINT, NSET=%s, TOTALS=ONLY' % driven, 'RF',
                '*NODE PRINT, NSET=%s' % ref, 'U', '*END STEP']
    return out


def deck(mat, path, L=0.5, n=6, core_fac=0.8, k_fac=100.0, nlgeom=False, incr=None,
         blend=4, qfac=1.0, flat_extra=1.15, plastic=True, c0_fac=0.05, hemisphere=False):
    """path: list of (U_target, n_incr) segments of the displacement U of the driven boundary (mm, >0 pressing).
    hemisphere=True meshes the whole hemisphere: the driven boundary is the equatorial plane, which by the symmetry
    of a sphere pressed between two flats stays plane and free of shear (u_z = -U, u_r free), so U is the approach
    of the sphere's centre towards the flat -- the overlap a DEM code computes from two positions -- and L is
    ignored. Otherwise the region within L of the apex is meshed and its remote arc gripped rigidly.
    Returns (inp_text, info)."""
    R, E, nu, sy = mat['R'], mat['E'], mat['nu'], mat['sy']
    if hemisphere:
        # build_mesh's outer ring has radius sqrt(2) L in (r, d); the hemisphere is the quarter disc r^2 + d^2 <= R^2
        # of the (r, d) plane (d = depth below the surface, z = z_s(r) + d): its rim maps onto the plane z = R.
        L = 1.0 / math.sqrt(2.0)
        flat_extra = 1.05 * math.sqrt(2.0)
    M = build_mesh(R, mat['ay'], L * R, n=n, core_fac=core_fac, blend=blend, qfac=qfac)
    nodes = M['nodes']
    lines = ['*HEADING', 'epcontact sphere on rigid flat E=%g nu=%g sy=%g R=%g' % (E, nu, sy, R)]
    lines.append('*NODE, NSET=NALL')
    for i in sorted(nodes):
        lines.append('%d, %.12e, %.12e' % (i, nodes[i][0], nodes[i][1]))
    # flat nodes: r positions of sphere surface corner nodes (+ extension), z = 0 and z = -t
    surf_r = sorted(set(round(nodes[i][0], 15) for i in M['surf']))
    rs = [x for x in surf_r]
    rmax = flat_extra * L * R
    while rs[-1] < rmax:
        rs.append(min(rmax, rs[-1] * (M['q'] ** 0.5)))
    t = 0.05 * R
    base = max(nodes) + 1
    fl_top, fl_bot = [], []
    for j, r in enumerate(rs):
        fl_top.append(base + 2 * j); fl_bot.append(base + 2 * j + 1)
        lines.append('%d, %.12e, %.12e' % (base + 2 * j, r, 0.0))
        lines.append('%d, %.12e, %.12e' % (base + 2 * j + 1, r, -t))
    lines.append('*ELEMENT, TYPE=CAX8R, ELSET=ESPH')
    for k, con in enumerate(M['elems']):
        lines.append('%d, %s' % (k + 1, ', '.join(str(c) for c in con)))
    ne = len(M['elems'])
    lines.append('*ELEMENT, TYPE=CAX4, ELSET=EFLAT')
    flat_elems = []
    for j in range(len(rs) - 1):
        eid = ne + 1 + j
        flat_elems.append(eid)
        # CCW in (r,z): bottom-left, bottom-right, top-right, top-left
        lines.append('%d, %d, %d, %d, %d' % (eid, fl_bot[j], fl_bot[j + 1], fl_top[j + 1], fl_top[j]))
    lines += nset_lines('NFLAT', fl_top + fl_bot)
    lines += nset_lines('NAXIS', M['axis'])
    lines += nset_lines('NTOP', M['remote'])
    refnode = [i for i in M['remote'] if i in M['axis']][0]
    lines.append('*NSET, NSET=NREF')
    lines.append(str(refnode))
    lines.append('*SURFACE, NAME=SSPH, TYPE=ELEMENT')
    for idx, f in M['surf_faces']:
        lines.append('%d, S%d' % (idx + 1, f))
    lines.append('*SURFACE, NAME=SFLAT, TYPE=ELEMENT')
    for eid in flat_elems:
        lines.append('%d, S3' % eid)        # face 3 = nodes 3-4 = top (z = 0)
    lines.append('*MATERIAL, NAME=EPP')
    lines.append('*ELASTIC')
    lines.append('%.10g, %.6g' % (E, nu))
    if plastic:
        lines.append('*PLASTIC')
        lines.append('%.10g, 0.0' % sy)
    lines.append('*MATERIAL, NAME=RIG')
    lines.append('*ELASTIC')
    lines.append('%.10g, 0.3' % (1000 * E))
    lines.append('*SOLID SECTION, ELSET=ESPH, MATERIAL=EPP')
    lines.append('*SOLID SECTION, ELSET=EFLAT, MATERIAL=RIG')
    K = k_fac * E / M['h0']
    lines.append('*SURFACE INTERACTION, NAME=IFLAT')
    lines.append('*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR')
    lines.append('%.10g, 1e-9, %.6g' % (K, c0_fac * R))
    lines.append('*CONTACT PAIR, INTERACTION=IFLAT, TYPE=SURFACE TO SURFACE')
    lines.append('SSPH, SFLAT')
    lines.append('*BOUNDARY')
    lines.append('NFLAT, 1, 2')
    lines.append('NAXIS, 1, 1')
    if not hemisphere:
        lines.append('NTOP, 1, 1')
    lines += load_steps(path, nlgeom)
    info = dict(hemisphere=hemisphere, n_elem=ne, n_flat=len(flat_elems), h0=M['h0'], L=L * R, q=M['q'], nring=M['nring'],
                n_core=n, K=K, refnode=refnode, n_nodes=len(nodes))
    return '\n'.join(lines) + '\n', info


if __name__ == '__main__':
    m = material(200000.0, 0.3, 200.0)
    txt, info = deck(m, [(m['dy'], 5)])
    print(info)
