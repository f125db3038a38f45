#!/usr/bin/env python3
"""Build the table of the `fem_table` law (law id 9) from epcontact's own CalculiX FEM curves.

    /usr/bin/python3 core/calibration/make_fem_table.py --number 3
        table 3 (the law's default, calibration 3) from core/calibration/fem_hemisphere: every case there with
        role fit and kind cyclic, whichever exist, so re-running this one command after new grid cases rebuilds it
    /usr/bin/python3 core/calibration/make_fem_table.py --number 2
        table 2 (calibration 2): the same method on the ten grid cases it was built from (TABLES[2]['cases'])
    /usr/bin/python3 core/calibration/make_fem_table.py --number 1
        table 1 (calibration 1, version 0.1.0) from core/calibration/fem_data
    both write core/include/epcontact/core/calibration/fem_table_data_<number>.hpp; each number has its options in
    TABLES (data folder, grid, knots, ...), which the command line can override.

The description below is that of table 1; tables 2 and 3 differ as follows (TABLES[2], TABLES[3]):
  * data: the whole-hemisphere, finite-strain FEM (delta = approach of the centre); grid from the fit cases that
    exist (rows E/sigma_y, columns nu; today {30, 100, 300, 3000} x {0.15, 0.3, 0.45});
  * loading knots to x = 200 (38 knots, the same ratio 1.155 in x), turning-point knots
    {1, 2, 5, 10, 20, 50, 100, 150, 200};
  * the finite-sphere factor: the table holds f / (1 + K h(x)), K = kappa(nu) sqrt(delta_y/R), h = sqrt(x) below
    yield and 1.5 - 0.5/x beyond (C1 at x = 1, bounded), kappa per nu column fitted (through 0) to F/F_Hertz - 1 =
    kappa a/R on the elastic points 0.2 <= x <= 1 of the column's cases; the law multiplies the factor back;
  * material weights along a column linear in eps = delta_y/R (proportional to exp(-2 lambda)) instead of lambda:
    with finite strain, F/F_y at a given x depends on delta/R = eps x, and the FEM's departure from the hard limit
    grows about linearly in eps (r100 and r300 bracket the held-out r150 within ~1 % that way, against ~3 % linear
    in lambda);
  * a case whose data stop short of x = 200 is continued, in order of preference: (a) with two harder rows at its
    nu, psi extrapolated linearly in eps from them, shifted to join the case's trend at the end of its data (slope
    of psi kept >= -1.2, so F keeps rising); (b) with one harder row, as table 1 (offset from it, its slope over the
    last factor 2 clamped to [-0.1, 0.1]); (c) without one but with the nu = 0.3 case of its row, that case plus the
    nu-effect at the end of the data, held; (d) else its own trend continued linearly in ln x. Turning-point knots
    beyond a case's last maximum: rho by the same extrapolation in eps (shape: the change of the next harder row
    since the last maximum; rho kept non-decreasing and <= 0.98), or for the hardest row 1 - rho decaying as a
    power of x_max with the exponent of its last two maxima and the last shape held;
  * a cell without FEM: first linear in nu through the row's own two other cells (mirrored about nu = 0.3), else the
    nu-effect of the nearest row that has it (FEM or filled that way);
  * the law takes F = min(F_unl, F_virgin) below delta_max, so the self-check "unloading below the virgin curve" is
    reported, not required (the excess, at x_max just above 1, is the finite-sphere factor's lift of F_max).

Deterministic (no random numbers, no time stamp in the output): the same CSVs give the same header byte for byte.
Only the cases with `role: fit` are used; the held-out cases (r200_nu30, r300_nu25) are never read into the table,
so that tests/laws/test_fem_table.cpp measures the law's interpolation error on them honestly. The script prints
the table-versus-FEM errors of every case (fit and held out) and the self-checks of the tabulated kernel.

What is tabulated (normalised: x = delta/delta_y, f = F/F_y, lambda = ln(E'/sigma_y), E' = E/(1-nu^2)):

  Material grid: E/sigma_y in {50, 100, 500, 1000, 2000} (rows) x nu in {0.2, 0.3, 0.4} (columns). Ten cells are FEM
  cases; five are not in the FEM grid and are FILLED (marked in the header): the cell (i, j) gets the nu = 0.3 curve of
  its row plus the nu-effect (cell (i', j) - cell (i', 0.3), in psi = ln(f/x^1.5), rho and g) of the nearest row(s) i'
  in lambda that have both (the mean of two rows at equal distance).

  Loading (per cell): psi(l) = ln(f / x^1.5) versus l = ln x on 1 <= x <= 100. Within a case's data the FEM trend is
  the sawtooth-free least-squares polynomial of fem_data_io.smooth_virgin (degree 6 of psi in ln x, x >= 1), here
  with psi(0) = psi'(0) = 0 imposed (basis l^2 .. l^7: six coefficients, like smooth_virgin's seven less one), so the
  curve joins Hertz at x = 1 with equal value AND slope. A case whose data stop short of x = 100 (E/sigma_y = 50: 10.4,
  100: 40) is continued with the shape of its neighbour in lambda at the same nu (next larger E/sigma_y):
  psi(l) = psi(l_end) + psi_nb(l) - psi_nb(l_end). Knots: NX = 33, uniform in ln x from 1 to 100 (ratio 1.155);
  stored as f and df/dx (the exact derivative of the trend, then the Fritsch-Carlson limiter), so the C++ kernel is a
  cubic Hermite in x on each interval: monotone (Fritsch & Carlson 1980), C1.

  Unloading (per cell): at the turning-point knots XM = {1, 5, 20, 50, 100}: the residual-overlap ratio
  rho = delta_res/delta_max (fem_data_io.unload_segments/residual_from_tail) and the normalised unloading shape
  g = F/F_max versus s = sqrt(r), r = (delta - delta_res)/(delta_max - delta_res), on NS = 13 knots uniform in s
  (values and dg/ds; PCHIP of the FEM points of that unloading, then Fritsch-Butland slopes with g'(0) = 0 and
  the first interval a pure cubic g_1 (s/s_1)^3, i.e. an r^{3/2} opening). XM = 1 is
  the elastic limit: rho = 0, g = s^3 (Hertz, exact for a cubic Hermite). A knot between two FEM maxima of a case is
  interpolated linearly in ln x_max between them; beyond a case's last maximum (E/sigma_y = 50, 100) rho and g take
  the neighbour's change since that maximum. Beyond XM = 100 (in the law): the last shape, and
  1 - rho = (1 - rho_100) (x_max/100)^-beta, beta from the slope of rho in ln x_max over [50, 100] (C1, < 1).

The law (core/include/epcontact/core/laws/fem_table.hpp) blends the cells of its material with non-negative weights (linear
in lambda along each nu column, then linear in nu), which keeps every monotonicity property of the cells.
"""
import argparse
import math
import os
import sys

import numpy as np
from scipy.interpolate import PchipInterpolator

HERE = os.path.dirname(os.path.abspath(__file__))
# Generated headers go to the core's source tree, beside the laws that include them.
GENERATED = os.path.join(HERE, '..', 'include', 'epcontact', 'core', 'calibration')
sys.path.insert(0, HERE)
import fem_data_io as io  # noqa: E402

# The grid of the table; the defaults are those of the truncated-region data set (fem_data), configure() sets
# another from the command line (--grid-from-data, --x-top, --xm-knots).
ROWS = [50.0, 100.0, 500.0, 1000.0, 2000.0]  # E/sigma_y
COLS = [0.2, 0.3, 0.4]                       # nu
NX = 33
X_TOP = 100.0                                # the loading knots span 1 <= x <= X_TOP, uniform in ln x
X_KNOTS = np.exp(np.linspace(0.0, math.log(X_TOP), NX))
X_KNOTS[0], X_KNOTS[-1] = 1.0, X_TOP
XM_KNOTS = np.array([1.0, 5.0, 10.0, 20.0, 50.0, 100.0])
KAPPA = None                                 # finite-sphere term per nu column (None: the table is Hertz below yield)
NS = 13
OFFSET_SLOPE = (-0.1, 0.0)                   # clamp of the slope of a short case's offset from its neighbour
SIZE_SHAPE = 'sqrt'                          # x-dependence of the finite-sphere term (size_shape)
NU_FILL = 'nearest'                          # a cell without FEM: nu-effect of the nearest row ('nearest'), or
                                             # first linear in nu through the row's own two other cells ('row')
BLEND = 'lambda'                             # material weights along a column: linear in lambda, or in eps ('eps')
BLEND_POWER = 2.0                            # eps ~ exp(-BLEND_POWER lambda) along a column (2: eps = delta_y/R)
CAP_UNLOADING = False                        # the law takes F = min(F_unl, F_virgin) below delta_max

# The tables of the law, one per calibration number: data folder and options (the command line overrides them).
TABLES = {
    # Truncated-region FEM, small strain, compliance-corrected overlap (0.1.0).
    1: dict(data='fem_data', grid_from_data=False, x_top=None, xm_knots=None, size_term=False, offset_slope=None,
            size_shape='sqrt', nu_fill='nearest', blend='lambda', cap_unloading=False),
    # Whole hemisphere, NLGEOM, centre approach: grid from whatever fit cases exist, loading knots to 200 delta_y
    # (the softest grid materials reach delta/R = 0.1 at 17-200 delta_y, the hardest stop at 150 delta_y), a
    # turning-point knot at every FEM maximum, the finite-sphere term below and above yield, and a short case's
    # offset from its harder neighbour free in sign (finite strain stiffens the soft materials at large delta/R).
    # Table 2 is frozen on the ten grid cases it was built from (its numbers unchanged, as a stored contact needs).
    2: dict(data='fem_hemisphere', grid_from_data=True, x_top=200.0, xm_knots=[1, 2, 5, 10, 20, 50, 100, 150, 200],
            size_term=True, offset_slope=(-0.1, 0.1), size_shape='saturating', nu_fill='row', blend='eps',
            cap_unloading=True,
            cases=['r100_nu15', 'r100_nu30', 'r100_nu45', 'r3000_nu30', 'r3000_nu45', 'r300_nu30', 'r300_nu45',
                   'r30_nu15', 'r30_nu30', 'r30_nu45']),
}
# Table 3: table 2's method on every grid case there is (cases None: whichever `role: fit` cyclic cases exist, so
# re-running `--number 3` after new grid cases rebuilds it).
TABLES[3] = dict(TABLES[2], cases=None)


def configure(rows=None, cols=None, x_top=None, xm_knots=None):
    global ROWS, COLS, X_TOP, X_KNOTS, XM_KNOTS, NX
    if rows is not None:
        ROWS, COLS = [float(v) for v in rows], [float(v) for v in cols]
    if x_top is not None:
        X_TOP = float(x_top)
        # the knot ratio of the 1-100 table (100^(1/32) = 1.155) or finer
        NX = 1 + int(math.ceil(32 * math.log(X_TOP) / math.log(100.0) - 1e-9))
        X_KNOTS = np.exp(np.linspace(0.0, math.log(X_TOP), NX))
        X_KNOTS[0], X_KNOTS[-1] = 1.0, X_TOP
    if xm_knots is not None:
        XM_KNOTS = np.array([float(v) for v in xm_knots])
S_KNOTS = np.linspace(0.0, 1.0, NS)
DEG = 7


# ------------------------------------------------------------------------------------------------ loading trend
def fit_psi(x, f):
    """psi(l) = sum_{k=2..DEG} c_k l^k, least squares over the virgin points with x >= 1 (psi(0) = psi'(0) = 0)."""
    s = x >= 1.0
    lx = np.log(x[s]); ly = np.log(f[s]) - 1.5 * lx
    A = np.vstack([lx ** k for k in range(2, DEG + 1)]).T
    co = np.linalg.lstsq(A, ly, rcond=None)[0]
    return co


def psi_poly(co, l):
    l = np.asarray(l, float)
    return sum(c * l ** k for k, c in zip(range(2, DEG + 1), co))


def dpsi_poly(co, l):
    l = np.asarray(l, float)
    return sum(k * c * l ** (k - 1) for k, c in zip(range(2, DEG + 1), co))


def hermite_knots(xk, y, dy):
    """Limit exact slopes dy (df/dx) of increasing knots to the Fritsch-Carlson region, interval by interval.
    Works on the scaled slopes h*dy so that the region test is alpha = h dy_k / (y_{k+1} - y_k)."""
    dy = np.array(dy, float)
    for k in range(len(xk) - 1):
        h = xk[k + 1] - xk[k]
        d = y[k + 1] - y[k]
        if d <= 0:
            raise SystemExit('non-increasing knots')
        a, b = max(dy[k] * h / d, 0.0), max(dy[k + 1] * h / d, 0.0)
        r = a * a + b * b
        if r > 9.0:
            t = 3.0 / math.sqrt(r)
            dy[k], dy[k + 1] = t * a * d / h, t * b * d / h
        else:
            dy[k], dy[k + 1] = a * d / h, b * d / h
    return dy


def hermite_eval(xk, y, m, x):
    """Cubic Hermite on knots xk (values y, slopes m) at x within [xk[0], xk[-1]]: value and derivative."""
    x = np.atleast_1d(np.asarray(x, float))
    i = np.clip(np.searchsorted(xk, x, side='right') - 1, 0, len(xk) - 2)
    h = xk[i + 1] - xk[i]
    t = (x - xk[i]) / h
    h00 = (1 + 2 * t) * (1 - t) ** 2; h10 = t * (1 - t) ** 2; h01 = t * t * (3 - 2 * t); h11 = t * t * (t - 1)
    v = h00 * y[i] + h10 * h * m[i] + h01 * y[i + 1] + h11 * h * m[i + 1]
    d00 = 6 * t * (t - 1); d10 = (1 - t) * (1 - 3 * t); d01 = -d00; d11 = t * (3 * t - 2)
    dv = (d00 * y[i] + d01 * y[i + 1]) / h + d10 * m[i] + d11 * m[i + 1]
    return v, dv


def butland_slopes(xk, y, left=None):
    """PCHIP (Fritsch-Butland weighted harmonic mean, as scipy) slopes; optional fixed left-end slope."""
    p = PchipInterpolator(xk, y)
    m = p.derivative()(xk)
    if left is not None:
        m[0] = left
    return hermite_knots(xk, y, m)


# ------------------------------------------------------------------------------------------------ per case
def case_data(c):
    h = c['hdr']
    dy, Fy = h['delta_y_m'], h['F_y_N']
    x, f = io.virgin(c)
    if KAPPA is not None:   # the table holds the curve without the finite-sphere term (Law.virgin puts it back)
        f = f / (1.0 + kappa_at(float(h['nu'])) * math.sqrt(dy / h['R_m']) * size_shape(x))
    co = fit_psi(x, f)
    l_end = math.log(x.max())
    unl = []
    for seg in io.unload_segments(c):
        if not seg['full'] or seg['dres'] is None:
            continue
        dm, Fm, dres = seg['dmax'], seg['Fmax'], seg['dres']
        r = (seg['ud'] - dres) / (dm - dres)
        g = seg['uF'] / Fm
        keep = (r > 0) & (g > 0)
        s = np.r_[0.0, np.sqrt(r[keep])[::-1], 1.0]
        gg = np.r_[0.0, g[keep][::-1], 1.0]
        o = np.argsort(s)
        s, gg = s[o], gg[o]
        uniq = np.r_[True, np.diff(s) > 1e-9]
        s, gg = s[uniq], np.maximum.accumulate(gg[uniq])
        p = PchipInterpolator(s, gg)
        unl.append(dict(xm=dm / dy, rho=dres / dm, g=p(S_KNOTS)))
    return dict(tag=c['tag'], E_over_sy=float(h['E_over_sigma_y']), nu=float(h['nu']), co=co, l_end=l_end,
                unl=unl, case=c)


def unload_at_knots(cd):
    """rho and g at XM_KNOTS within the case's maxima (None beyond its last maximum)."""
    pts = [(1.0, 0.0, S_KNOTS ** 3)] + [(u['xm'], u['rho'], u['g']) for u in cd['unl']]
    pts.sort(key=lambda p: p[0])
    out = []
    for xm in XM_KNOTS:
        if xm > pts[-1][0] * 1.06:  # beyond the last FEM maximum (6 %: 100 vs 95-104 counts as reached)
            out.append(None)
            continue
        if xm >= pts[-1][0]:
            out.append((pts[-1][1], pts[-1][2].copy()))
            continue
        k = max(i for i, p in enumerate(pts) if p[0] <= xm)
        a, b = pts[k], pts[k + 1]
        w = math.log(xm / a[0]) / math.log(b[0] / a[0])
        out.append(((1 - w) * a[1] + w * b[1], (1 - w) * a[2] + w * b[2]))
    return out


def build(cases):
    grid = {}
    for cd in cases:
        i = ROWS.index(cd['E_over_sy']); j = COLS.index(cd['nu'])
        grid[(i, j)] = cd
    L = np.log(X_KNOTS)
    LD = np.linspace(0.0, math.log(X_TOP), 2001)  # dense, for checks and continuation
    psi = {}; unl = {}; filled = {}
    # 1. FEM cells on the dense grid, continued beyond their data by the next larger E/sigma_y (same nu).
    # The nu = 0.3 column first (a short case of another column may lean on it), each column from the top row down.
    j0 = COLS.index(0.3)
    for (i, j) in sorted(grid, key=lambda ij: (ij[1] != j0, -ij[0])):
        cd = grid[(i, j)]
        p = psi_poly(cd['co'], LD)
        le = cd['l_end']
        nb = next((ii for ii in range(i + 1, len(ROWS)) if (ii, j) in psi), None)
        if le < math.log(X_TOP) - 1e-3 and le < math.log(0.95 * X_TOP) and nb is None and (i, j0) in psi:
            # No larger E/sigma_y at this nu, but the nu = 0.3 case of the row: its (continued) curve plus the
            # nu-effect at the end of the data, held constant.
            pe = psi_poly(cd['co'], le)
            p0 = psi[(i, j0)]
            p = np.where(LD <= le, p, p0 + (pe - np.interp(le, LD, p0)))
            filled.setdefault((i, j), []).append(
                'loading beyond x = %.1f: nu = 0.3 case of the row + the nu-effect at x = %.1f held' % (
                    math.exp(le), math.exp(le)))
        elif le < math.log(X_TOP) - 1e-3 and le < math.log(0.95 * X_TOP) and nb is None:
            # No larger E/sigma_y at this nu (the top row): psi continued linearly in ln x with the secant slope of
            # the case's own trend over the last factor 2 of its data.
            dl = math.log(2.0)
            pe = psi_poly(cd['co'], le)
            slope = (pe - psi_poly(cd['co'], le - dl)) / dl
            p = np.where(LD <= le, p, pe + slope * (LD - le))
            filled.setdefault((i, j), []).append(
                'loading beyond x = %.1f: own trend continued linearly in ln x (slope %.4f of psi)' % (
                    math.exp(le), slope))
        elif (le < math.log(X_TOP) - 1e-3 and le < math.log(0.95 * X_TOP) and BLEND == 'eps'
              and (i + 2, j) in psi and nb == i + 1):
            # Two harder rows at this nu: psi extrapolated linearly in eps = delta_y/R from them (the finite-size
            # deficit psi - psi_rigid grows like eps at a given x in the FEM: r100 and r300 bracket r150 within
            # 0.3 % that way), shifted to join the case's own trend at the end of its data.
            e = lambda ii: math.exp(-BLEND_POWER * col_lambda(j)[ii])
            t = (e(i) - e(i + 1)) / (e(i + 1) - e(i + 2))
            ext = psi[(i + 1, j)] + t * (psi[(i + 1, j)] - psi[(i + 2, j)])
            pe = psi_poly(cd['co'], le)
            ext = ext + (pe - np.interp(le, LD, ext))
            # never softer than a force constant in x beyond the data (psi slope >= -1.5 + margin)
            dext = np.maximum(np.gradient(ext, LD), -1.2)
            tail = LD > le
            ext_t = pe + np.concatenate([[0.0], np.cumsum(0.5 * (dext[tail][1:] + dext[tail][:-1]) * np.diff(LD[tail]))])
            ext_t = ext_t + dext[tail][0] * (LD[tail][0] - le)
            p = p.copy(); p[tail] = ext_t
            filled.setdefault((i, j), []).append(
                'loading beyond x = %.1f: linear in eps from E/sigma_y = %g and %g, joined to the data' % (
                    math.exp(le), ROWS[i + 1], ROWS[i + 2]))
        elif le < math.log(X_TOP) - 1e-3 and le < math.log(0.95 * X_TOP):
            pe = psi_poly(cd['co'], le)
            pn = psi[(nb, j)]
            pnb_end = np.interp(le, LD, pn)
            # Offset from the neighbour D = psi - psi_nb, continued linearly in ln x with its secant slope over
            # the last factor 2 of the data, clamped to OFFSET_SLOPE, [-0.1, 0] for table 1 (the FEM: a lower E/sigma_y gives a lower force,
            # the gap growing with x, a finite-size effect; r100 vs r500: D = -0.008 at x = 20, -0.030 at 40).
            dl = math.log(2.0)
            slope = ((pe - pnb_end) - (psi_poly(cd['co'], le - dl) - np.interp(le - dl, LD, pn))) / dl
            slope = min(max(slope, OFFSET_SLOPE[0]), OFFSET_SLOPE[1])
            p = np.where(LD <= le, p, pn + (pe - pnb_end) + slope * (LD - le))
            filled.setdefault((i, j), []).append(
                'loading beyond x = %.1f: E/sigma_y = %g + offset continued with slope %.4f in ln x' % (
                    math.exp(le), ROWS[nb], slope))
        psi[(i, j)] = p
        u = unload_at_knots(cd)
        for k in range(len(XM_KNOTS)):
            if u[k] is None:
                nb = next((ii for ii in range(i + 1, len(ROWS)) if (ii, j) in unl), None)
                if nb is None and (i, j0) in unl and j != j0:
                    nb_u, xl = unl[(i, j0)], cd['unl'][-1]['xm']
                    lk = np.log(XM_KNOTS)
                    kk = min(max(np.searchsorted(XM_KNOTS, xl) - 1, 0), len(XM_KNOTS) - 2)
                    w = (math.log(xl) - lk[kk]) / (lk[kk + 1] - lk[kk])
                    r_l = (1 - w) * nb_u[kk][0] + w * nb_u[kk + 1][0]
                    g_l = (1 - w) * nb_u[kk][1] + w * nb_u[kk + 1][1]
                    u[k] = (cd['unl'][-1]['rho'] + nb_u[k][0] - r_l,
                            np.clip(cd['unl'][-1]['g'] + nb_u[k][1] - g_l, 0.0, 1.0))
                    filled.setdefault((i, j), []).append(
                        'unloading at x_max = %g: nu = 0.3 case of the row + the nu-effect at its last maximum' % XM_KNOTS[k])
                    continue
                if nb is None:  # the top row: the last FEM shape held
                    rl, xl = cd['unl'][-1]['rho'], cd['unl'][-1]['xm']
                    if BLEND == 'eps' and len(cd['unl']) >= 2:
                        # 1 - rho decaying as a power of x_max, the exponent from the last two FEM maxima (as the
                        # law does beyond its last knot)
                        rp, xp = cd['unl'][-2]['rho'], cd['unl'][-2]['xm']
                        beta = max(math.log((1 - rp) / (1 - rl)) / math.log(xl / xp), 0.0)
                        rl = 1 - (1 - rl) * (XM_KNOTS[k] / xl) ** -beta
                    u[k] = (rl, cd['unl'][-1]['g'].copy())
                    filled.setdefault((i, j), []).append('unloading at x_max = %g: the last FEM shape held' % XM_KNOTS[k])
                    continue
                kl = max(kk for kk in range(k) if u[kk] is not None)
                xl = cd['unl'][-1]['xm']
                # neighbour's rho and g at the case's last maximum xl and at the knot
                nb_u = unl[(nb, j)]
                how = 'continued with E/sigma_y = %g' % ROWS[nb]
                if BLEND == 'eps' and nb == i + 1 and (i + 2, j) in unl:
                    # as the loading: the change since the last maximum of the two harder rows, extrapolated
                    # linearly in eps = delta_y/R
                    e = lambda ii: math.exp(-BLEND_POWER * col_lambda(j)[ii])
                    t = (e(i) - e(i + 1)) / (e(i + 1) - e(i + 2))
                    # (rho only; the shape, whose differences an extrapolation by a factor ~10 would turn into
                    # noise, takes the change of the next harder row)
                    nb_u = [(a[0] + t * (a[0] - b[0]), a[1]) for a, b in zip(unl[(i + 1, j)], unl[(i + 2, j)])]
                    how = ('residual linear in eps from E/sigma_y = %g and %g, shape continued with E/sigma_y = %g'
                           % (ROWS[i + 1], ROWS[i + 2], ROWS[i + 1]))
                def nb_at(x):
                    lk = np.log(XM_KNOTS)
                    kk = min(max(np.searchsorted(XM_KNOTS, x) - 1, 0), len(XM_KNOTS) - 2)
                    w = (math.log(x) - lk[kk]) / (lk[kk + 1] - lk[kk])
                    return ((1 - w) * nb_u[kk][0] + w * nb_u[kk + 1][0], (1 - w) * nb_u[kk][1] + w * nb_u[kk + 1][1])
                r_nb_l, g_nb_l = nb_at(xl)
                r_nb_k, g_nb_k = nb_u[k]
                last = (cd['unl'][-1]['rho'], cd['unl'][-1]['g'])
                rk = last[0] + r_nb_k - r_nb_l
                if BLEND == 'eps':  # rho below 0.98 and non-decreasing in x_max
                    rk = min(max(rk, u[k - 1][0]), 0.98)
                u[k] = (rk, np.clip(last[1] + g_nb_k - g_nb_l, 0.0, 1.0))
                filled.setdefault((i, j), []).append('unloading at x_max = %g %s' % (XM_KNOTS[k], how))
                del kl
        unl[(i, j)] = u
    # 2. Cells without FEM: nu = 0.3 curve of the row plus the nu-effect of the nearest row(s) having it.
    mirrored = set()
    for i, j in sorted(((i, j) for i in range(len(ROWS)) for j in range(len(COLS))),
                       key=lambda ij: NU_FILL == 'row' and not (len(COLS) - 1 - ij[1] != j0 and (ij[0], len(COLS) - 1 - ij[1]) in grid)):
        if True:
            if (i, j) in grid:
                continue
            # The row's own nu-effect on the other side of nu = 0.3, extrapolated linearly in nu (mirrored), when
            # the row has it and the table asks for it (NU_FILL = 'row').
            jm = len(COLS) - 1 - j
            if NU_FILL == 'row' and jm != j0 and (i, jm) in grid and abs(COLS[j] + COLS[jm] - 2 * COLS[j0]) < 1e-9:
                psi[(i, j)] = 2 * psi[(i, j0)] - psi[(i, jm)]
                u = []
                for k in range(len(XM_KNOTS)):
                    u.append((2 * unl[(i, j0)][k][0] - unl[(i, jm)][k][0],
                              np.clip(2 * unl[(i, j0)][k][1] - unl[(i, jm)][k][1], 0.0, 1.0)))
                unl[(i, j)] = u
                filled[(i, j)] = ['FILLED (no FEM case): linear in nu through the nu = %g and 0.3 cells of this row' % COLS[jm]]
                mirrored.add((i, j))
                continue
            have = [ii for ii in range(len(ROWS)) if ((ii, j) in grid or (ii, j) in mirrored) and (ii, j0) in grid]
            dist = [abs(math.log(ROWS[ii] / ROWS[i])) for ii in have]
            dmin = min(dist)
            src = [ii for ii, d in zip(have, dist) if d <= dmin + 1e-12]
            dp = np.mean([psi[(ii, j)] - psi[(ii, j0)] for ii in src], axis=0)
            psi[(i, j)] = psi[(i, j0)] + dp
            u = []
            for k in range(len(XM_KNOTS)):
                dr = np.mean([unl[(ii, j)][k][0] - unl[(ii, j0)][k][0] for ii in src])
                dg = np.mean([unl[(ii, j)][k][1] - unl[(ii, j0)][k][1] for ii in src], axis=0)
                u.append((unl[(i, j0)][k][0] + dr, np.clip(unl[(i, j0)][k][1] + dg, 0.0, 1.0)))
            unl[(i, j)] = u
            filled[(i, j)] = ['FILLED (no FEM case): nu = 0.3 cell of this row + nu-effect of E/sigma_y = %s' % (
                ', '.join('%g' % ROWS[ii] for ii in src))]
    # 3. Knots.
    cells = {}
    for (i, j), p in psi.items():
        dp = np.gradient(p, LD)
        pk = np.interp(L, LD, p); pk[0] = 0.0
        dpk = np.interp(L, LD, dp); dpk[0] = 0.0
        f = X_KNOTS ** 1.5 * np.exp(pk)
        df = f / X_KNOTS * (1.5 + dpk)       # d/dx of x^1.5 e^psi(ln x)
        df[0] = 1.5                          # Hertz slope at x = 1 (psi'(0) = 0)
        df = hermite_knots(X_KNOTS, f, df)
        rho = np.array([u[0] for u in unl[(i, j)]])
        rho[0] = 0.0
        g = np.array([u[1] for u in unl[(i, j)]])
        g[:, 0] = 0.0; g[:, -1] = 1.0
        for k in range(len(XM_KNOTS)):
            # never below half the Hertz opening s^3 (a continued or filled shape could reach 0 near s = 0)
            g[k] = np.maximum.accumulate(np.maximum(g[k], 0.5 * S_KNOTS ** 3))
        g[0] = S_KNOTS ** 3
        dg = np.array([butland_slopes(S_KNOTS, g[k], left=0.0) for k in range(len(XM_KNOTS))])
        # First interval a pure cubic, g = g_1 (s/s_1)^3 ~ r^{3/2}: the branch opens like Hertz (the FEM's local
        # exponent there is 1.3-1.5), with no r-linear term, so that the force one rounding step above delta_res is
        # negligible (a g ~ r start gives ~1e-16 F_max/(1-rho) there) and the stiffness goes to 0 at separation.
        dg[:, 1] = 3.0 * g[:, 1] / (S_KNOTS[1] - S_KNOTS[0])
        dg = np.array([hermite_knots(S_KNOTS, g[k], dg[k]) for k in range(len(XM_KNOTS))])
        dg[0] = 3 * S_KNOTS ** 2             # exact: s^3 is a cubic
        cells[(i, j)] = dict(f=f, df=df, rho=rho, g=g, dg=dg, psi_dense=p, note='; '.join(filled.get((i, j), [])),
                             tag=grid[(i, j)]['tag'] if (i, j) in grid else None)
    return cells, LD


# ------------------------------------------------------------------------------------------------ the kernel in Python
class Law:
    """Python mirror of FemTable (fem_table.hpp) for the checks: same blending, same formulas."""

    def __init__(self, cells, E_over_sy, nu):
        lam = math.log(E_over_sy / (1 - nu * nu))
        self.w = weights(lam, nu)
        # finite-sphere term: F = F_y f(x) (1 + K sqrt(x)), K = kappa(nu) sqrt(eps), eps = delta_y/R
        self.size_K = 0.0
        if KAPPA is not None:
            eps = (math.pi * 1.295 * math.exp(0.736 * nu) / (2.0 * E_over_sy / (1 - nu * nu))) ** 2
            self.size_K = kappa_at(nu) * math.sqrt(eps)
        self.f = sum(w * cells[c]['f'] for c, w in self.w)
        self.df = sum(w * cells[c]['df'] for c, w in self.w)
        self.rho = sum(w * cells[c]['rho'] for c, w in self.w)
        self.g = sum(w * cells[c]['g'] for c, w in self.w)
        self.dg = sum(w * cells[c]['dg'] for c, w in self.w)

    def virgin(self, x):
        x = np.asarray(x, float)
        out = np.where(x <= 1, x ** 1.5, 0.0)
        mid = (x > 1) & (x <= X_TOP)
        if mid.any():
            out[mid] = hermite_eval(X_KNOTS, self.f, self.df, x[mid])[0]
        hi = x > X_TOP
        out[hi] = self.f[-1] + self.df[-1] * (x[hi] - X_TOP)
        return out * (1.0 + self.size_K * size_shape(x))

    def turning(self, xm):
        if xm <= 1:
            return 0.0, None
        lk = np.log(XM_KNOTS)
        if xm >= XM_KNOTS[-1]:
            # beyond the last knot: 1 - rho decays as a power of x_m, C1 in ln x_m with the last interval's
            # slope (never reaches 1: an unloading branch always recovers something)
            rN, rP = self.rho[-1], self.rho[-2]
            beta = max((rN - rP) / math.log(XM_KNOTS[-1] / XM_KNOTS[-2]) / (1 - rN), 0.0)
            return 1 - (1 - rN) * (xm / XM_KNOTS[-1]) ** (-beta), (len(XM_KNOTS) - 2, 1.0)
        k = int(np.searchsorted(XM_KNOTS, xm, side='right') - 1)
        w = (math.log(xm) - lk[k]) / (lk[k + 1] - lk[k])
        return (1 - w) * self.rho[k] + w * self.rho[k + 1], (k, w)

    def unload(self, xm, x, cap=True):
        """F/F_max on the unloading branch from x_m at x (arrays)."""
        rho, (k, w) = self.turning(xm)
        r = np.clip((x - rho * xm) / (xm - rho * xm), 0, 1)
        s = np.sqrt(r)
        ga = hermite_eval(S_KNOTS, self.g[k], self.dg[k], s)[0]
        gb = hermite_eval(S_KNOTS, self.g[k + 1], self.dg[k + 1], s)[0]
        g = np.where(r > 0, (1 - w) * ga + w * gb, 0.0)
        if cap and CAP_UNLOADING and xm > 1:  # F = min(F_unl, F_virgin)
            g = np.minimum(g, self.virgin(np.maximum(np.asarray(x, float), 0.0)) / self.virgin(np.array([xm]))[0])
        return g




def size_shape(x):
    """x-dependence of the finite-sphere term, F = F_y f(x) (1 + K size_shape(x)), K = kappa sqrt(delta_y/R):
    sqrt(x) (a/R) below yield; beyond it either sqrt(x) on ('sqrt') or 1.5 - 0.5/x ('saturating': C1 at x = 1,
    bounded by 1.5, i.e. the elastic-range offset carried into the plastic range without growing with a/R)."""
    x = np.asarray(x, float)
    if SIZE_SHAPE == 'sqrt':
        return np.sqrt(x)
    return np.where(x <= 1.0, np.sqrt(np.minimum(x, 1.0)), 1.5 - 0.5 / np.maximum(x, 1.0))


def fit_kappa(cases):
    """kappa per nu column of the finite-sphere term F/F_Hertz - 1 = kappa a/R below yield, a/R = sqrt(eps x),
    eps = delta_y/R: least squares (through 0) over the elastic points 0.2 <= x <= 1 of the fit cases of that column
    (below 0.2 delta_y the contact spans too few elements). Hard materials (a/R < 0.01) carry little weight."""
    out = []
    for nu in COLS:
        q, g = [], []
        for c in cases:
            if abs(float(c['hdr']['nu']) - nu) > 1e-9:
                continue
            x, f = io.virgin(c)
            s = (x >= 0.2) & (x <= 1.0 + 1e-9)
            q.append(np.sqrt(c['hdr']['delta_y_m'] / c['hdr']['R_m'] * x[s]))
            g.append(f[s] / x[s] ** 1.5 - 1.0)
        q, g = np.concatenate(q), np.concatenate(g)
        out.append(float(np.dot(q, g) / np.dot(q, q)))
    return out


def kappa_at(nu):
    """The finite-sphere coefficient, linear in nu between the columns (clamped), as the weights blend cells."""
    nu = min(max(nu, COLS[0]), COLS[-1])
    return float(np.interp(nu, COLS, KAPPA))


def col_lambda(j):
    return np.log(np.array(ROWS) / (1 - COLS[j] ** 2))


def weights(lam, nu):
    """[(cell, weight)]: linear in nu between the bracketing columns (clamped to 0.2-0.4), along each column linear
    in lambda between the bracketing rows (clamped to the column's range)."""
    nu = min(max(nu, COLS[0]), COLS[-1])
    j = min(int(np.searchsorted(COLS, nu, side='right') - 1), len(COLS) - 2)
    wn = (nu - COLS[j]) / (COLS[j + 1] - COLS[j])
    out = []
    for jj, wj in ((j, 1 - wn), (j + 1, wn)):
        lk = col_lambda(jj)
        l = min(max(lam, lk[0]), lk[-1])
        i = min(int(np.searchsorted(lk, l, side='right') - 1), len(ROWS) - 2)
        if BLEND == 'eps':  # linear in eps = delta_y/R, i.e. in exp(-2 lambda) along a column
            wl = (math.exp(-BLEND_POWER * l) - math.exp(-BLEND_POWER * lk[i])) / (math.exp(-BLEND_POWER * lk[i + 1]) - math.exp(-BLEND_POWER * lk[i]))
        else:
            wl = (l - lk[i]) / (lk[i + 1] - lk[i])
        out += [((i, jj), wj * (1 - wl)), ((i + 1, jj), wj * wl)]
    return out


# ------------------------------------------------------------------------------------------------ report and checks
def errors(law, cd):
    c = cd['case'] if 'case' in cd else cd
    h = c['hdr']
    x, f = io.virgin(c)
    s = (x >= 1) & (x <= 1.01 * X_TOP)
    raw = np.abs(law.virgin(x[s]) / f[s] - 1)
    sm = io.smooth_virgin(x, f)
    smooth = np.abs(law.virgin(x[s]) / sm[s] - 1)
    res, shape = [], []
    for seg in io.unload_segments(c):
        xm = seg['dmax'] / h['delta_y_m']
        if seg['full'] and seg['dres'] is not None:
            rho, _ = law.turning(xm)
            res.append(abs(rho * seg['dmax'] / seg['dres'] - 1))
        if xm > 1:
            g = law.unload(xm, seg['ud'] / h['delta_y_m'])
            shape.append(np.max(np.abs(g - seg['uF'] / seg['Fmax'])))
    return raw.max(), np.sqrt(np.mean(raw ** 2)), smooth.max(), max(res), max(shape)


def self_checks(cells):
    """Monotone loading, unloading below the virgin curve and monotone, over a dense set of materials."""
    worst_mono, worst_below, worst_unl_mono = math.inf, -1.0, 0.0
    xs = np.exp(np.linspace(0, math.log(400), 4000))
    for eos in np.exp(np.linspace(math.log(30), math.log(4000), 23)):
        for nu in np.linspace(0.15, 0.45, 7):
            law = Law(cells, eos, nu)
            v = law.virgin(xs)
            worst_mono = min(worst_mono, np.min(np.diff(v)))
            for xm in np.r_[1.0001, 1.01, 1.05, 1.2, np.exp(np.linspace(0.3, math.log(300), 25))]:
                xu = np.linspace(0, xm, 400)[1:-1]
                fm = law.virgin(np.array([xm]))[0]
                fu = fm * law.unload(xm, xu, cap=False)
                above = np.max((fu - law.virgin(xu)) / fm)
                if above > worst_below:
                    worst_below = above
                    self_checks.where = (eos, nu, xm, xu[np.argmax(fu - law.virgin(xu))])
                worst_unl_mono = min(worst_unl_mono, np.min(np.diff(fu)) / fm)
    return worst_mono, worst_below, worst_unl_mono


# ------------------------------------------------------------------------------------------------ header
def fmt(a):
    return ', '.join('%.17g' % v for v in a)


def write_header(cells, cases, path, data_dir, held_out, number):
    """The table of calibration `number` as one struct, FemTableData<number> (laws/fem_table.hpp reads it)."""
    L = []
    L.append('// GENERATED by core/calibration/make_fem_table.py -- do not edit by hand.')
    L.append('// Table %d of the fem_table law (core/include/epcontact/core/laws/fem_table.hpp): epcontact\'s OWN CalculiX FEM of an' % number)
    h0 = cases[0]['case']['hdr']
    L.append('// elastic-perfectly plastic sphere on a rigid flat (core/calibration/%s, generator %s, ccx %s),' % (
        os.path.basename(os.path.normpath(data_dir)), os.path.basename(h0['generator']), h0['ccx_version']))
    L.append('// normalised: x = delta/delta_y, f = F/F_y, lambda = ln(E\'/sigma_y), E\' = E/(1-nu^2).')
    L.append('// Inputs (role fit only; the held-out %s are NOT in this table): ' % ' and '.join(held_out) +
             ', '.join(cd['tag'] for cd in cases) + '.')
    L.append('// Method, fills and extrapolations: the docstring of make_fem_table.py; law: fem_table.hpp.')
    L.append('#pragma once')
    L.append('')
    L.append('namespace epcontact::calibration {')
    L.append('')
    L.append('struct FemTableData%d {' % number)
    L.append('    static constexpr const char* source = "core/calibration/%s, %s";' % (
        os.path.basename(os.path.normpath(data_dir)), os.path.basename(h0['generator'])))
    L.append('    static constexpr int rows = %d;  // E/sigma_y values' % len(ROWS))
    L.append('    static constexpr int cols = %d;  // nu values' % len(COLS))
    L.append('    static constexpr int nx = %d;    // loading knots, uniform in ln x on [1, %g]' % (NX, X_TOP))
    L.append('    static constexpr int nxm = %d;   // turning-point knots' % len(XM_KNOTS))
    L.append('    static constexpr int ns = %d;    // unloading-shape knots, uniform in s = sqrt(r) on [0, 1]' % NS)
    L.append('    static constexpr double e_over_sigma_y[rows] = {%s};' % fmt(ROWS))
    L.append('    static constexpr double nu[cols] = {%s};' % fmt(COLS))
    if SIZE_SHAPE == 'sqrt':
        L.append('    // finite-sphere term of the virgin curve per nu column: F = F_y f(x) (1 + kappa a/R), a/R = sqrt(eps x);')
        L.append('    // f below is the curve without it (f = x^1.5 below yield). 0: no such term.')
    else:
        L.append('    // finite-sphere term of the virgin curve per nu column: F = F_y f(x) (1 + kappa sqrt(eps) h(x)), eps = delta_y/R')
        L.append('    // of the flat problem, h = sqrt(x) below yield (kappa a/R) and 1.5 - 0.5/x beyond (C1, bounded);')
        L.append('    // f below is the curve without it (f = x^1.5 below yield). Material weights linear in eps along a column.')
    L.append('    static constexpr double kappa[cols] = {%s};' % fmt(KAPPA if KAPPA is not None else [0.0] * len(COLS)))
    L.append('    // x knots: x[k] = exp(k * ln(%g)/(nx-1)); x[0] = 1, x[nx-1] = %g exactly' % (X_TOP, X_TOP))
    L.append('    static constexpr double x[nx] = {%s};' % fmt(X_KNOTS))
    L.append('    static constexpr double xm[nxm] = {%s};' % fmt(XM_KNOTS))
    L.append('    struct Cell {')
    L.append('        double f[nx];       // F/F_y at x (f[0] = 1: Hertz at yield)')
    L.append('        double df[nx];      // d(F/F_y)/dx there (df[0] = 1.5: Hertz slope)')
    L.append('        double rho[nxm];    // delta_res/delta_max at xm (rho[0] = 0)')
    L.append('        double g[nxm][ns];  // F/F_max on unloading vs s = sqrt(r) (g[0] = s^3: Hertz)')
    L.append('        double dg[nxm][ns]; // dg/ds')
    L.append('    };')
    L.append('    // [row][col]: row = E/sigma_y index, col = nu index')
    L.append('    static constexpr Cell cells[rows][cols] = {')
    for i in range(len(ROWS)):
        L.append('      {')
        for j in range(len(COLS)):
            c = cells[(i, j)]
            src = ('FEM case ' + c['tag']) if c['tag'] else 'no FEM case'
            L.append('        // E/sigma_y = %g, nu = %g: %s%s' % (ROWS[i], COLS[j], src, ('; ' + c['note']) if c['note'] else ''))
            L.append('        {{%s},' % fmt(c['f']))
            L.append('         {%s},' % fmt(c['df']))
            L.append('         {%s},' % fmt(c['rho']))
            L.append('         {%s},' % ', '.join('{%s}' % fmt(r) for r in c['g']))
            L.append('         {%s}},' % ', '.join('{%s}' % fmt(r) for r in c['dg']))
        L.append('      },')
    L.append('    };')
    L.append('};')
    L.append('')
    L.append('}  // namespace epcontact::calibration')
    with open(path, 'w') as fh:
        fh.write('\n'.join(L) + '\n')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--number', type=int, default=1,
                    help='the table written: core/include/epcontact/core/calibration/fem_table_data_<n>.hpp')
    ap.add_argument('--data', default=None, help='FEM folder (default: that of the table number, TABLES)')
    ap.add_argument('--grid-from-data', action='store_true', default=None,
                    help='rows and columns from the fitted cases (default: that of the table number)')
    ap.add_argument('--x-top', type=float, default=None, help='largest loading knot (default 100)')
    ap.add_argument('--xm-knots', type=float, nargs='*', default=None, help='turning-point knots (default 1 5 10 20 50 100)')
    ap.add_argument('--size-term', action='store_true', default=None,
                    help='tabulate without the finite-sphere term kappa a/R and store kappa per column (data with the '
                         'centre approach)')
    a = ap.parse_args()
    preset = TABLES.get(a.number, TABLES[max(TABLES)])
    data = a.data or os.path.join(HERE, preset['data'])
    grid_from_data = preset['grid_from_data'] if a.grid_from_data is None else a.grid_from_data
    size_term = preset['size_term'] if a.size_term is None else a.size_term
    global OFFSET_SLOPE, SIZE_SHAPE, NU_FILL, BLEND, CAP_UNLOADING
    if preset['offset_slope'] is not None:
        OFFSET_SLOPE = tuple(preset['offset_slope'])
    SIZE_SHAPE, NU_FILL, BLEND = preset['size_shape'], preset['nu_fill'], preset['blend']
    CAP_UNLOADING = preset['cap_unloading']
    a.data = data
    allc = io.load_all(data)
    # Fit cases: role fit, and for the data sets that say so, the cyclic grid runs (not the refinement checks).
    fit = [c for t, c in sorted(allc.items()) if c['hdr'].get('role') == 'fit' and c['hdr'].get('kind', 'cyclic') == 'cyclic'
           and (preset.get('cases') is None or t in preset['cases'])]
    held = [c for t, c in sorted(allc.items()) if c['hdr'].get('role') == 'holdout']
    if grid_from_data:
        configure(rows=sorted({float(c['hdr']['E_over_sigma_y']) for c in fit}),
                  cols=sorted({float(c['hdr']['nu']) for c in fit}))
    configure(x_top=a.x_top if a.x_top is not None else preset['x_top'],
              xm_knots=a.xm_knots if a.xm_knots is not None else preset['xm_knots'])
    if size_term:
        global KAPPA
        KAPPA = fit_kappa(fit)
        print('finite-sphere term kappa per column:', ', '.join('nu %g: %.4f' % (nu, k) for nu, k in zip(COLS, KAPPA)))
    cases = [case_data(c) for c in fit]
    cells, _ = build(cases)
    print('case        role     E/sy   nu    load max raw  rms raw  vs smooth  residual  unl. shape (of F_max)')
    for c in fit + held:
        h = c['hdr']
        law = Law(cells, h['E_over_sigma_y'], h['nu'])
        e = errors(law, dict(case=c))
        print('%-11s %-8s %5g  %.2f  %6.2f%%      %5.2f%%   %5.2f%%     %5.2f%%    %5.2f%%' % (
            c['tag'], h['role'], h['E_over_sigma_y'], h['nu'], 100 * e[0], 100 * e[1], 100 * e[2], 100 * e[3],
            100 * e[4]))
    mono, below, unl_mono = self_checks(cells)
    print('self-checks over E/sy 30-4000, nu 0.15-0.45: min virgin increment %.3g (must be > 0), max (F_unl - F_virgin)/F_max '
          'below delta_max %.3g (must be <= 0), min unloading increment %.3g (must be >= 0)' % (mono, below, unl_mono))
    if below > 0:
        print('  unloading branch above the virgin curve by %.3g F_max at E/sy %.4g, nu %.3g, x_max %.4g, x %.4g%s' % (
            below, *self_checks.where, ' (the law caps it: F = min(F_unl, F_virgin))' if CAP_UNLOADING else ''))
    if not (mono > 0 and (below <= 1e-12 or CAP_UNLOADING) and unl_mono >= 0):
        raise SystemExit('self-checks failed: no table written')
    out = os.path.join(GENERATED, 'fem_table_data_%d.hpp' % a.number)
    write_header(cells, cases, out, a.data, [c['tag'] for c in held], a.number)
    print('wrote', out)


if __name__ == '__main__':
    main()
