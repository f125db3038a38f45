#!/usr/bin/python3
"""Run the LIGGGHTS peer cases and compare them with closed forms.

Usage (Debian's python3 with numpy not required; only the standard library is used):
    /usr/bin/python3 tests/peers/liggghts/run_liggghts.py [--out DIR] [--steps N] [--check] [--only MODEL]

Writes into DIR (default: a new temporary directory, printed at the end):
    summary.json   every case: inputs, LIGGGHTS properties passed, effective E*/R*/m*, dt, measured
                   restitution / delta_max / force_max / residual overlap, the closed forms, relative errors
    summary.csv    the same, one row a case, scalar columns only
    series/<case>.csv   t, delta, force, v_rel at every time step through the contact
--check: exit 1 if a tolerance below is broken (LIGGGHTS against the closed form of what LIGGGHTS implements).
"""
import argparse
import csv
import json
import math
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liggghts_peer as lp  # noqa: E402

# Aluminium-like sphere, the material the cases use (SI units)
NU = 0.3
SIGMA_Y = 200e6
A_Y = 1.295 * math.exp(0.736 * NU)  # project default A_y(nu) (docs/physics.md "Yield")
BASE = {"radius": 1e-3, "density": 2700.0, "youngs_modulus": 7e10, "poisson_ratio": NU}
P_Y = A_Y * SIGMA_Y

# tolerances for --check (relative)
TOL = {
    "hertz_e": 1e-6, "hertz_delta_max": 1e-5, "hertz_force_max": 1e-5,
    "tn_e_vs_liggghts_form": 2e-3,   # first-order incremental integration, 2000 steps/contact
    "tn_delta_max": 2e-3, "tn_force_max": 1e-4,
    "hh_e": 1e-5, "hh_delta_max": 1e-5, "hh_force_max": 1e-5,
}


def rel(a, b):
    return (a - b) / b if b != 0 else float("nan")


def cases(steps):
    out = []
    for g in ("pair", "wall", "wall_mesh"):
        out.append(("hertz", g, dict(BASE, velocity=1.0, steps_per_contact=steps), {}))
    for g in ("pair", "wall"):
        eff = lp.effective(g, BASE)
        y = lp.thornton_yield(eff["E_star"], eff["R_star"], eff["m_star"], P_Y)
        for ratio in (0.5, 3.0, 10.0, 30.0):
            out.append(("thornton_ning", g,
                        dict(BASE, velocity=ratio * y["V_y"], p_y=P_Y, steps_per_contact=steps),
                        {"V_i/V_y": ratio}))
    for g in ("pair", "wall"):
        eff = lp.effective(g, BASE)
        k1 = lp.hooke_kn(eff["E_star"], eff["R_star"], eff["m_star"], 1.0)  # LIGGGHTS kn for V_char = 1 m/s
        for phiF in (0.005, 0.001, 0.0002):
            out.append(("hooke_hysteresis", g,
                        dict(BASE, velocity=1.0, k1=k1, kn2kcMax=2.0, kn2kc=0.0, phiF=phiF,
                             steps_per_contact=steps), {"phiF": phiF}))
    return out


def compare(model, geometry, params, res, tag):
    eff = res["effective"]
    E, R, m, v = eff["E_star"], eff["R_star"], eff["m_star"], params["velocity"]
    c = {}
    fails = []
    if model == "hertz":
        dm = lp.hertz_delta_max(E, R, m, v)
        fm = 4.0 / 3.0 * E * math.sqrt(R) * dm ** 1.5
        c.update(closed_restitution=1.0, closed_delta_max=dm, closed_force_max=fm,
                 err_restitution=rel(res["restitution"], 1.0), err_delta_max=rel(res["delta_max"], dm),
                 err_force_max=rel(res["force_max"], fm))
        for k, t in (("err_restitution", "hertz_e"), ("err_delta_max", "hertz_delta_max"),
                     ("err_force_max", "hertz_force_max")):
            if abs(c[k]) > TOL[t]:
                fails.append(f"{k}={c[k]:.3g} > {TOL[t]}")
    elif model == "thornton_ning":
        ratio = tag["V_i/V_y"]
        y = lp.thornton_yield(E, R, m, params["p_y"])
        x = lp.thornton_x_from_ratio(ratio)
        if ratio > 1:
            dm, fm = y["delta_y"] * (1 + x), y["F_y"] * (1 + 1.5 * x)
        else:
            dm = lp.hertz_delta_max(E, R, m, v)
            fm = 4.0 / 3.0 * E * math.sqrt(R) * dm ** 1.5
        e_th = lp.thornton_restitution(ratio)
        e_lg = lp.thornton_ning_liggghts_restitution(ratio)
        c.update(V_i_over_V_y=ratio, V_y=y["V_y"], delta_y=y["delta_y"], F_y=y["F_y"],
                 closed_restitution_thornton1997=e_th, closed_restitution_liggghts_unloading=e_lg,
                 closed_delta_max=dm, closed_force_max=fm,
                 closed_residual_thornton1997=lp.thornton_residual_over_delta_y(ratio) * y["delta_y"],
                 closed_residual_liggghts_unloading=lp.thornton_ning_liggghts_residual_over_delta_y(ratio) * y["delta_y"],
                 err_restitution_vs_thornton1997=rel(res["restitution"], e_th),
                 err_restitution_vs_liggghts_form=rel(res["restitution"], e_lg),
                 err_delta_max=rel(res["delta_max"], dm), err_force_max=rel(res["force_max"], fm))
        for k, t in (("err_restitution_vs_liggghts_form", "tn_e_vs_liggghts_form"),
                     ("err_delta_max", "tn_delta_max"), ("err_force_max", "tn_force_max")):
            if ratio > 1 and abs(c[k]) > TOL[t]:
                fails.append(f"{k}={c[k]:.3g} > {TOL[t]}")
    elif model == "hooke_hysteresis":
        k1 = res["liggghts_properties"]["kn (= k1)"]
        L = lp.luding_restitution(k1, params["kn2kcMax"], params["phiF"], R, m, v)
        c.update(k1=k1, k2=L["k2"], delta_star=L["delta_star"], delta_max_over_delta_star=L["delta_max"] / L["delta_star"],
                 closed_restitution=L["restitution"], closed_delta_max=L["delta_max"],
                 closed_force_max=L["force_max"], closed_residual=L["delta_residual"],
                 err_restitution=rel(res["restitution"], L["restitution"]),
                 err_delta_max=rel(res["delta_max"], L["delta_max"]),
                 err_force_max=rel(res["force_max"], L["force_max"]))
        for k, t in (("err_restitution", "hh_e"), ("err_delta_max", "hh_delta_max"),
                     ("err_force_max", "hh_force_max")):
            if abs(c[k]) > TOL[t]:
                fails.append(f"{k}={c[k]:.3g} > {TOL[t]}")
    return c, fails


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", help="output directory (default: new temp dir)")
    ap.add_argument("--steps", type=int, default=2000, help="time steps per estimated contact duration")
    ap.add_argument("--check", action="store_true", help="exit 1 on a broken tolerance")
    ap.add_argument("--only", choices=lp.MODELS, help="run only this model")
    a = ap.parse_args(argv)
    if not lp.liggghts_available():
        print("LIGGGHTS not found (Debian package 'liggghts', binary /usr/bin/liggghts)", file=sys.stderr)
        return 2
    out = a.out or tempfile.mkdtemp(prefix="liggghts_peer_out_")
    os.makedirs(os.path.join(out, "series"), exist_ok=True)
    rows, all_fails, t0 = [], [], time.time()
    hdr = f"{'case':38s} {'e':>10s} {'delta_max':>12s} {'F_max':>12s} {'steps':>6s}  comparison"
    print(hdr)
    for model, geom, params, tag in cases(a.steps):
        if a.only and model != a.only:
            continue
        name = f"{model}_{geom}" + "".join(f"_{k.replace('/', '')}{v:g}" for k, v in tag.items())
        res = lp.run_impact(model, geom, params)
        comp, fails = compare(model, geom, params, res, tag)
        with open(os.path.join(out, "series", name + ".csv"), "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["t", "delta", "force", "v_rel"])
            s = res["series"]
            for row in zip(s["t"], s["delta"], s["force"], s["v_rel"]):
                w.writerow([repr(x) for x in row])
        rec = {k: res[k] for k in ("model", "geometry", "liggghts_model", "params", "liggghts_properties",
                                   "effective", "dt", "n_steps", "steps_in_contact", "t_contact",
                                   "t_contact_estimate", "v_impact", "v_rebound", "restitution",
                                   "delta_max", "force_max", "delta_residual", "delta_residual_bracket")}
        rec.update(case=name, comparison=comp, failures=fails)
        rows.append(rec)
        all_fails += [f"{name}: {f}" for f in fails]
        if model == "thornton_ning":
            note = (f"vs Thornton97 {100 * comp['err_restitution_vs_thornton1997']:+.2f}%  "
                    f"vs LIGGGHTS-unloading form {100 * comp['err_restitution_vs_liggghts_form']:+.3f}%")
        else:
            note = (f"e {100 * comp['err_restitution']:+.2e}%  dmax {100 * comp['err_delta_max']:+.2e}%  "
                    f"Fmax {100 * comp['err_force_max']:+.2e}%")
        print(f"{name:38s} {res['restitution']:10.6f} {res['delta_max']:12.5e} {res['force_max']:12.5e} "
              f"{res['steps_in_contact']:6d}  {note}")
    with open(os.path.join(out, "summary.json"), "w") as fh:
        json.dump({"liggghts_binary": lp.find_liggghts(), "steps_per_contact": a.steps, "p_y": P_Y,
                   "sigma_y": SIGMA_Y, "A_y": A_Y, "cases": rows}, fh, indent=1)
    scal = ["case", "model", "geometry", "dt", "steps_in_contact", "v_impact", "v_rebound", "restitution",
            "delta_max", "force_max", "delta_residual"]
    ckeys = sorted({k for r in rows for k in r["comparison"]})
    with open(os.path.join(out, "summary.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(scal + ckeys)
        for r in rows:
            w.writerow([r[k] for k in scal] + [r["comparison"].get(k, "") for k in ckeys])
    print(f"{len(rows)} runs in {time.time() - t0:.1f} s; output in {out}")
    if all_fails:
        print("FAILED tolerances:\n  " + "\n  ".join(all_fails))
        return 1 if a.check else 0
    print("all tolerances met")
    return 0


if __name__ == "__main__":
    sys.exit(main())
