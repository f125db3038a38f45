"""The accuracy-versus-cost report: accuracy_vs_cost.md and the figures accuracy_vs_cost.png, restitution.png
(and sticking.png, the sticking/bouncing map of the laws with adhesion, bench/sticking.py).

Input: `cost` (cost.load of the laws and effects benchmark JSON, or None) and `accuracy` (per law: the
force_errors and restitution results per FEM case), assembled by accuracy_vs_cost.py. Every sentence with a number
is generated from those numbers.
"""
import math
import os

import numpy as np

import cost as cost_mod
import readme_summary
import sticking

TOLERANCES = (0.01, 0.02, 0.05, 0.10, 0.20, 0.50)
NO_FEM = "no FEM data"


def pct(x, digits=1):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:.{digits}f} %"


def num(x, fmt="{:.3g}"):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else fmt.format(x)


def worst(values):
    values = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    return max(values) if values else None


# ---- aggregation --------------------------------------------------------------------------------------------------

def held_out(cases):
    """The names of the cases no fit has seen (role holdout); every case when the data name none."""
    names = [c.name for c in cases if c.role == "holdout"]
    return names or [c.name for c in cases]


def grid(cases):
    """The calibration grid (roles fit and holdout), without the mesh and increment checks of one material."""
    names = [c.name for c in cases if c.role in ("fit", "holdout")]
    return names or [c.name for c in cases]


def aggregate(law_accuracy, names=None):
    """Worst case over the FEM cases (those in `names`, if given) of each error measure of one law."""
    cases = [c for c in law_accuracy["cases"] if "error" not in c and (names is None or c.get("case") in names)]
    out = {k: worst(c.get(k) for c in cases) for k in
           ("loading_max", "loading_rms", "unloading_max", "unloading_rms", "reloading_max", "reloading_rms",
            "cycle_rms", "residual_max")}
    rows = [r for name, case in law_accuracy["restitution"].items() for r in case if names is None or name in names]
    out["restitution"] = worst(r["error_impact"] for r in rows)
    out["restitution_quasi_static"] = worst(r["error_quasi_static"] for r in rows)
    return out


def reference_size(measurements, wanted):
    sizes = sorted({m.contacts for (kind, _, _), m in measurements.items() if kind == "batch"})
    if not sizes:
        return None
    return wanted if wanted in sizes else sizes[-1]


def cost_rows(measurements, laws, size):
    """Per (law, path): median ns/contact, ratio to Hertz (same path and size) with interval, bound fraction."""
    rows = {}
    for path in ("batch", "handle"):
        hertz = measurements.get((path, "hertz", size))
        for law in laws:
            m = measurements.get((path, law, size))
            if m is None:
                continue
            row = {"ns": m.median, "spread": m.spread, "error": m.error, "mix": m.counters}
            row["ratio"] = cost_mod.ratio(m.samples, hertz.samples) if hertz and hertz.samples else (math.nan,) * 3
            bound = cost_mod.bound_for(measurements, m)
            row["bound"] = bound.median / m.median if bound and bound.samples and m.samples else math.nan
            rows[(law, path)] = row
    return rows


def pareto(points):
    """Indices of the points (cost, error) that no other point beats in both (lower is better), by cost."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


# ---- text ----------------------------------------------------------------------------------------------------------

def tolerance_paragraph(laws, agg, rows, have_fem):
    if not have_fem:
        return f"**Which law is cheapest for a given tolerance:** cannot be answered: {NO_FEM}."
    if not rows:
        return "**Which law is cheapest for a given tolerance:** no cost measurement in this report (`--no-bench`)."
    batch = {law: rows[(law, "batch")]["ns"] for law in laws
             if (law, "batch") in rows and not rows[(law, "batch")]["error"]}
    hertz = batch.get("hertz")

    def cheapest(measure, tol):
        ok = [(batch[l], l) for l in batch if agg[l].get(measure) is not None and agg[l][measure] <= tol]
        return min(ok) if ok else None

    sentences = []
    for measure, what, show in (
            ("cycle_rms", "force error (RMS over loading, unloading and re-loading, worst held-out case)",
             lambda t: f"{100 * t:g} %"),
            ("restitution", "restitution error |e − e_FEM| (absolute, worst impact velocity and held-out case)",
             lambda t: f"{t:g}")):
        groups = []  # [(tolerances, answer)], consecutive tolerances with the same answer merged
        for tol in TOLERANCES:
            pick = cheapest(measure, tol)
            answer = ("no law meets it" if pick is None else
                      f"{pick[1]} ({pick[0]:.1f} ns/contact" + (f", {pick[0] / hertz:.2f}× Hertz)" if hertz else ")"))
            if groups and groups[-1][1] == answer:
                groups[-1][0].append(tol)
            else:
                groups.append(([tol], answer))
        parts = [(f"{show(t[0])}" if len(t) == 1 else f"{show(t[0])} to {show(t[-1])}") + f": {a}" for t, a in groups]
        known = [(agg[l][measure], l) for l in batch if agg[l].get(measure) is not None]
        best = (f" The most accurate law on this measure is {min(known)[1]} "
                f"({min(known)[0]:.3f})." if measure == "restitution" else
                f" The most accurate law on this measure is {min(known)[1]} ({pct(min(known)[0])}).") if known else ""
        sentences.append(f"For a {what} tolerance of " + "; ".join(parts) + "." + best)
    return ("**Which law is cheapest for a given tolerance** (batched path; the tolerance must hold on every "
            "held-out FEM case; generated from the table above): " + " ".join(sentences))


def markdown(laws, accuracy, cases, problems, laws_cost, effects_cost, settings, size):
    lines = ["# Accuracy versus cost of the contact laws", "",
             "Generated by `bench/accuracy_vs_cost.py` (see bench/README.md for the method). "
             f"Library {settings['version']} at `{settings['library']}`.", ""]
    have_fem = bool(cases)
    measurements, context = laws_cost if laws_cost else ({}, {})
    if context:
        lines += [f"Machine: {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz, load average "
                  f"{', '.join(f'{x:.1f}' for x in context.get('load_avg', []))} at the start of the run "
                  f"({context.get('date', '')}): shared and busy, so the times below are CPU-time medians over "
                  f"{settings.get('repetitions', '?')} repetitions (min time {settings.get('min_time', '?')} s each), "
                  "and ratios measured in the same run are what to read, not absolute times.", ""]
    if not have_fem:
        lines += [f"**{NO_FEM}**: no readable CSV in `{settings['fem_dir']}`; accuracy columns are empty.", ""]
    else:
        lines += [f"FEM cases ({len(cases)}, `{settings['fem_dir']}`): " +
                  ", ".join(f"{c.name}" + (f" ({c.role})" if c.role else "") +
                            f" E/σ_y = {c.E / c.sigma_y:.0f}, δ_max/δ_y up to {c.overlap.max() / c.delta_y:.0f}"
                            for c in cases) + ". Laws are created with EPC_BODY_RIGID_FLAT, R* = R, the case's E, ν, "
                  "σ_y and the law's default parameters.", ""]
    for p in problems:
        lines.append(f"- FEM file not used: {p}")
    if problems:
        lines.append("")

    # The headline errors are on the held-out cases, the same cases for every law: the fitted laws (rathbone,
    # fem_table) have seen the other cases, the literature laws none, so only the held-out cases compare them fairly.
    holdout = held_out(cases) if have_fem else []
    agg = {law: aggregate(accuracy[law], holdout) for law in laws}
    agg_grid = {law: aggregate(accuracy[law], grid(cases)) for law in laws} if have_fem else {}
    rows = cost_rows(measurements, laws, size) if measurements and size else {}

    lines += [f"## Accuracy and cost per law" + (f" ({size:,} contacts)" if size else ""), "",
              "| law | path | ns/contact | contacts/s | × Hertz [90 % interval] | of bandwidth bound | "
              "loading max / RMS | unloading max / RMS | re-loading max / RMS | residual overlap | restitution | "
              "loading max, whole grid |", "|" + "---|" * 12]
    for law in laws:
        a = agg[law]
        acc = (f"{pct(a['loading_max'])} / {pct(a['loading_rms'])} | {pct(a['unloading_max'])} / "
               f"{pct(a['unloading_rms'])} | {pct(a['reloading_max'])} / {pct(a['reloading_rms'])} | "
               f"{pct(a['residual_max'])} | {num(a['restitution'], '{:.3f}')} | "
               f"{pct(agg_grid[law]['loading_max'])}") if have_fem else \
            f"{NO_FEM} | | | | | "
        for path in ("batch", "handle"):
            r = rows.get((law, path))
            if r is None and path == "handle" and rows:
                continue
            if r is None:
                c = "— | — | — | —"
            elif r["error"]:
                c = f"failed: {r['error']} | | |"
            else:
                ratio, low, high = r["ratio"]
                c = (f"{r['ns']:.2f} | {1e9 / r['ns']:.3g} | {ratio:.2f} [{low:.2f}, {high:.2f}] | "
                     f"{pct(r['bound'], 0)}")
            lines.append(f"| {law} | {path} | {c} | {acc} |")
    lines += ["", f"Errors: worst of the held-out FEM cases ({', '.join(holdout)}: no fit has used them), except "
              f"the last column, the worst loading error over the whole calibration grid ({len(grid(cases))} cases, "
              "which the fitted laws rathbone and fem_table have seen). Loading: |ΔF|/F_FEM on virgin loading, δ/δ_y from 1 "
              "to the case's largest overlap. Unloading and re-loading: |ΔF| / F at the start of the unloading. Residual overlap: "
              "|Δδ_r|/δ_r,FEM after each full unloading. Restitution: |e − e_FEM| of epc_normal_impact (default dt) "
              "at the impact velocity whose kinetic energy is the FEM loading work. Bandwidth bound: time of a "
              "STREAM-like pass moving exactly the bytes of the kernel ÷ the kernel's time (100 % = memory-bound).",
              ""]
    lines += [tolerance_paragraph(laws, agg, rows, have_fem), ""]
    if have_fem:
        lines += _in_range_table(laws, accuracy, cases)

    if measurements:
        lines += _size_table(measurements, laws)
        lines += _floor_table(measurements, size)
        lines += _mix_table(measurements, laws, size)
    if effects_cost:
        lines += _effects_table(*effects_cost, settings)
    if have_fem:
        lines += _case_table(laws, accuracy, cases)
        lines += _restitution_table(laws, accuracy, cases)
        lines += _time_step_table(laws, accuracy)
    lines += ["Figures: `accuracy_vs_cost.png` (error against ns/contact, one point per law and path, Pareto front "
              "marked), `restitution.png` (restitution against impact velocity over the yield velocity V_y, the FEM "
              "reference of every case and the laws on the reference case; and the error against the time step).",
              ""]
    return "\n".join(lines), agg, rows


def _size_table(measurements, laws):
    sizes = sorted({m.contacts for (k, _, _), m in measurements.items() if k == "batch"})
    out = ["## ns per contact by contact count (median; × Hertz of the same path and count; fraction of the "
           "bandwidth bound)", "", "| law | path | " + " | ".join(f"{n:,}" for n in sizes) + " |",
           "|---|---|" + "---|" * len(sizes)]
    for law in laws:
        for path in ("batch", "handle"):
            cells = []
            for n in sizes:
                m, h = measurements.get((path, law, n)), measurements.get((path, "hertz", n))
                if not m or not m.samples:
                    cells.append("—")
                    continue
                b = cost_mod.bound_for(measurements, m)
                cells.append(f"{m.median:.2f} ({m.median / h.median:.2f}×, "
                             f"{pct(b.median / m.median, 0) if b and b.samples else '—'})" if h and h.samples
                             else f"{m.median:.2f}")
            out.append(f"| {law} | {path} | " + " | ".join(cells) + " |")
    handle_batch = []
    for n in sizes:
        r = [measurements[("handle", l, n)].median / measurements[("batch", l, n)].median for l in laws
             if ("handle", l, n) in measurements and ("batch", l, n) in measurements
             and measurements[("handle", l, n)].samples and measurements[("batch", l, n)].samples]
        if r:
            handle_batch.append(f"{n:,} contacts: {min(r):.2f}–{max(r):.2f}")
    out += ["", "Handle / batch time ratio over the laws: " + "; ".join(handle_batch) + ".", ""]
    return out


def _floor_table(measurements, size, target=1.3):
    """The cost target of rathbone (batched ≤ 1.3 × Hertz batched) next to the divider floors (divider_floor.hpp):
    the time of the square roots and divisions each law's closed form cannot do without, on its own traffic."""
    floors = {law: m for (k, law, n), m in measurements.items() if k == "floor" and n == size and m.samples}
    hb, rb = measurements.get(("batch", "hertz", size)), measurements.get(("batch", "rathbone", size))
    hf, rf = floors.get("hertz"), floors.get("rathbone")
    if not (hb and rb and hf and rf and hb.samples and rb.samples):
        return []

    def cell(a, b):
        r, low, high = cost_mod.ratio(a.samples, b.samples)
        return f"{r:.2f} [{low:.2f}, {high:.2f}]" if not math.isnan(low) else f"{r:.2f}"

    out = [f"## Divider floor: what a cost target of 1.3 × Hertz can reach ({size:,} contacts)", "",
           "| law | square roots + divisions | floor ns/contact | kernel ns/contact | kernel / floor |",
           "|---|---|---|---|---|"]
    for law, f in sorted(floors.items()):
        k = measurements.get(("batch", law, size))
        c = f.counters
        out.append(f"| {law} | {int(c.get('square_roots', 0))} + {int(c.get('divisions', 0))} | {f.median:.2f} | "
                   f"{k.median:.2f} | {cell(k, f)} |" if k and k.samples else f"| {law} | | {f.median:.2f} | — | — |")
    out += ["", f"- Target: rathbone batch ≤ {target} × Hertz batch. Measured: rathbone batch / Hertz batch = "
            f"{cell(rb, hb)}.",
            f"- rathbone's floor alone / Hertz batch = {cell(rf, hb)}; the floors' ratio rathbone / Hertz = "
            f"{cell(rf, hf)}. The floor is scalar, branch-free and unvalidated: no scalar kernel of this closed form "
            "(validated or not) is faster, so the target is below what the law's formulas allow whenever the first "
            f"of these ratios exceeds {target}.", ""]
    return out


def _mix_table(measurements, laws, size):
    out = [f"## Branch mix of the benchmark history ({size:,} contacts, fraction of contact-steps)", "",
           "| law | separated | elastic | plastic (new maximum) | unloading | re-loading | state bytes |",
           "|---|---|---|---|---|---|---|"]
    for law in laws:
        m = measurements.get(("batch", law, size))
        if not m or not m.counters:
            continue
        c = m.counters
        out.append(f"| {law} | " + " | ".join(pct(c.get(k, math.nan), 1) for k in
                                               ("f_sep", "f_ela", "f_pla", "f_unl", "f_rel")) +
                   f" | {int(c.get('state_bytes', 0))} |")
    out += ["", "Every law sees the same overlaps (in units of the benchmark material's δ_y, between −2 and a "
            "growing 30…60); which branch a contact-step lands on depends on the law (a law with a large residual "
            "overlap spends more steps separated).", ""]
    return out


def _effects_table(measurements, context, settings):
    sizes = sorted({m.contacts for (k, _, _), m in measurements.items() if k == "effects"})
    out = []
    for n in sizes:
        variants = [m for (k, _, c), m in measurements.items() if k == "effects" and c == n]
        def base(label):
            return label.split("+")[0].replace("_with_unused_arrays", "")
        variants.sort(key=lambda m: (base(m.label), m.label != base(m.label), m.median))
        out += [f"## Cost of the effects (batched, {n:,} contacts, one run, {settings.get('effects_repetitions', '?')} "
                f"repetitions of {settings.get('effects_min_time', '?')} s interleaved at random)", "",
                "| variant | state bytes | ns/contact | × bare law [90 % interval] | of bandwidth bound |",
                "|---|---|---|---|---|"]
        by_label = {m.label: m for m in variants}
        for m in variants:
            if m.error:
                out.append(f"| {m.label} | | failed: {m.error} | | |")
                continue
            base = by_label.get(m.label.split("+")[0].replace("_with_unused_arrays", ""))
            r = cost_mod.ratio(m.samples, base.samples) if base and base is not m else (1.0, math.nan, math.nan)
            b = cost_mod.bound_for(measurements, m)
            interval = f" [{r[1]:.2f}, {r[2]:.2f}]" if not math.isnan(r[1]) else ""
            out.append(f"| {m.label} | {int(m.counters.get('state_bytes', 0))} | {m.median:.2f} | {r[0]:.2f}{interval} | "
                       f"{pct(b.median / m.median, 0) if b and b.samples else '—'} |")
        out += [""] + _zero_cost_checks(by_label) + [""]
    return out


def _zero_cost_checks(by_label):
    """Sentences on the effects a law was not created with: no time, no bytes."""
    out = []

    def bytes_of(label):
        m = by_label.get(label)
        return int(m.counters.get("state_bytes", -1)) if m and m.counters else None

    t, u = by_label.get("thornton"), by_label.get("thornton_with_unused_arrays")
    if t and u and t.samples and u.samples:
        r, low, high = cost_mod.ratio(u.samples, t.samples)
        verdict = "within the repetition spread: no measurable cost" if low <= 1.0 <= high else \
            "outside the repetition spread"
        out.append(f"- Left-out effects cost no time: bare Thornton given every effect array anyway / bare Thornton "
                   f"= {r:.3f} [{low:.3f}, {high:.3f}], {verdict}; state bytes {bytes_of('thornton_with_unused_arrays')}"
                   f" vs {bytes_of('thornton')}.")
    for law in ("hertz", "thornton"):
        a, b = bytes_of(law), bytes_of(f"{law}+damping")
        if a is not None and b is not None:
            out.append(f"- Damping keeps no state: {law} {a} bytes, {law}+damping {b} bytes.")
    a, b = bytes_of("thornton+tangential"), bytes_of("thornton+tangential+rolling_constant")
    if a is not None and b is not None:
        out.append(f"- Constant-torque rolling keeps no state: thornton+tangential {a} bytes, + rolling_constant {b}.")
    return out


def in_range_limit(accuracy, laws, cases):
    """The fitted range (largest δ_max/δ_y of a fit case) when some held-out case goes beyond it by more than the
    10 % that the FEM maxima of one nominal level differ by (the last increment lands where it lands), else None."""
    limit = next((accuracy[l].get("in_range", {}).get("limit") for l in laws), None)
    longest = max((c.overlap.max() / c.delta_y for c in cases if c.role == "holdout"), default=0.0)
    return limit if limit and longest > 1.1 * limit else None


def _in_range_table(laws, accuracy, cases):
    """The held-out errors again, with each held-out path cut where it leaves the fitted range."""
    limit = in_range_limit(accuracy, laws, cases)
    if limit is None:
        return []
    beyond = ", ".join(f"{c.name} to {c.overlap.max() / c.delta_y:.0f} δ_y" for c in cases
                       if c.role == "holdout" and c.overlap.max() > limit * c.delta_y)
    out = [f"## Held-out cases within the fitted range (δ ≤ {limit:.0f} δ_y)", "",
           f"The largest maximum of a fit case is {limit:.0f} δ_y; {beyond} run further, so their last cycle is an "
           "extrapolation of every fitted law. The same measures on the held-out paths cut at the first row beyond "
           f"{limit:.0f} δ_y (loading up to there, the unloadings and restitution events before it):", "",
           "| law | loading max / RMS | unloading max | re-loading max | residual overlap | restitution |",
           "|---|---|---|---|---|---|"]
    for law in laws:
        a = aggregate(accuracy[law]["in_range"])
        out.append(f"| {law} | {pct(a['loading_max'])} / {pct(a['loading_rms'])} | {pct(a['unloading_max'])} | "
                   f"{pct(a['reloading_max'])} | {pct(a['residual_max'])} | {num(a['restitution'], '{:.3f}')} |")
    return out + [""]


def _case_table(laws, accuracy, cases):
    out = ["## Accuracy per FEM case (cycle RMS force error / loading max / residual overlap / restitution)", "",
           "| law | " + " | ".join(f"{c.name}" + (f" ({c.role})" if c.role else "") for c in cases) + " |",
           "|---|" + "---|" * len(cases)]
    for law in laws:
        cells = []
        for c in accuracy[law]["cases"]:
            if "error" in c:
                cells.append(f"failed: {c['error']}")
                continue
            rest = accuracy[law]["restitution"].get(c["case"], [])
            cells.append(f"{pct(c['cycle_rms'])} / {pct(c['loading_max'])} / {pct(c['residual_max'])} / "
                         f"{num(worst(r['error_impact'] for r in rest), '{:.3f}')}")
        out.append(f"| {law} | " + " | ".join(cells) + " |")
    return out + [""]


def _restitution_table(laws, accuracy, cases):
    out = ["## Restitution: e_FEM and each law's epc_normal_impact e (quasi-static e of the law in brackets)", "",
           "| case | δ_max/δ_y | v (m/s) | e_FEM | " + " | ".join(laws) + " |", "|---|---|---|---|" + "---|" * len(laws)]
    for c in cases:
        first = accuracy[laws[0]]["restitution"].get(c.name, [])
        for k, ev in enumerate(first):
            cells = []
            for law in laws:
                rows = accuracy[law]["restitution"].get(c.name, [])
                cells.append(f"{rows[k]['e_impact']:.3f} ({rows[k]['e_quasi_static']:.3f})" if k < len(rows) else "—")
            out.append(f"| {c.name} | {ev['max_overlap']:.1f} | {ev['velocity']:.3g} | {ev['e_fem']:.3f} | " +
                       " | ".join(cells) + " |")
    return out + [""]


def _time_step_table(laws, accuracy):
    study = {law: accuracy[law].get("time_step") for law in laws}
    first = next((s for s in study.values() if s and s["points"]), None)
    if not first:
        return []
    ns = [n for n, _ in first["points"]]
    out = [f"## Restitution error against the time step (case {first['case']}, v = {first['velocity']:.3g} m/s, "
           f"e_FEM = {first['e_ref']:.3f}; dt = t_contact / n)", "",
           "| law | " + " | ".join(f"n = {n}" for n in ns) + " |", "|---|" + "---|" * len(ns)]
    for law in laws:
        s = study[law]
        if not s or not s["points"]:
            continue
        finest = s["points"][-1][1]
        out.append(f"| {law} | " + " | ".join(f"{abs(e - s['e_ref']):.4f} ({abs(e - finest):.1e})"
                                               for _, e in s["points"]) + " |")
    return out + ["", "Cells: |e(dt) − e_FEM| (in brackets the time-step part alone, |e(dt) − e(dt = t_contact/2000)|). "
                  "Where the first number barely changes along a row, the law's model error dominates its time-step "
                  "error at any dt a DEM would use.", ""]


# ---- figures -------------------------------------------------------------------------------------------------------

def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def cost_figure(path, laws, agg, rows, have_fem):
    plt = _plt()
    measures = [("cycle_rms", "force error, cycle RMS (worst case)"),
                ("restitution", "restitution error |e − e_FEM| (worst)")]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    colors = {law: plt.cm.tab10(i % 10) for i, law in enumerate(laws)}
    for ax, (measure, label) in zip(axes, measures):
        pts, names = [], []
        for (law, pth), r in rows.items():
            e = agg[law].get(measure) if have_fem else None
            if e is None or r["error"] or not (r["ns"] > 0) or e <= 0:
                continue
            pts.append((r["ns"], e))
            names.append((law, pth))
            ax.scatter(r["ns"], e, color=colors[law], marker="o" if pth == "batch" else "s",
                       facecolors=colors[law] if pth == "batch" else "none", s=36, zorder=3)
            ax.annotate(law if pth == "batch" else "", (r["ns"], e), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
        if pts:
            front = pareto(pts)
            fx, fy = [pts[i][0] for i in front], [pts[i][1] for i in front]
            ax.step(fx + [fx[-1] * 1.5], fy + [fy[-1]], where="post", color="k", lw=1, ls="--", zorder=2,
                    label="Pareto front")
            ax.scatter(fx, fy, s=110, facecolors="none", edgecolors="k", zorder=4)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.legend(fontsize=7, loc="upper right")
        else:
            ax.text(0.5, 0.5, NO_FEM if not have_fem else "no cost data", ha="center", va="center",
                    transform=ax.transAxes)
        ax.set_xlabel("ns per contact (median; ● batch, □ handle)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("epcontact laws: accuracy against FEM versus cost", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def yield_velocity(case):
    """V_y of a sphere on a rigid flat: (1/2) m V_y^2 = Hertz work to delta_y = (2/5) k delta_y^{5/2},
    k = (4/3) E* sqrt(R), E* = E/(1 - nu^2). Only a normalisation: cases of different E/sigma_y collapse on e(v/V_y)."""
    k = 4.0 / 3.0 * case.E / (1.0 - case.nu ** 2) * math.sqrt(case.R)
    return math.sqrt(0.8 * k * case.delta_y ** 2.5 / case.mass())


def reference_case(cases):
    holdout = [c for c in cases if c.role == "holdout"]
    return holdout[0] if holdout else (cases[0] if cases else None)


def restitution_figure(path, laws, accuracy, cases, curves):
    """(a) e against v/V_y: the FEM energy reference of every case, each law's epc_normal_impact on the reference
    case; (b) for the reference case, |e(dt) - e_FEM| (solid) and the time-step part |e(dt) - e(t_c/2000)| (dashed)."""
    plt = _plt()
    ref = reference_case(cases)
    name = ref.name if ref else "benchmark material (no FEM data)"
    scale = yield_velocity(ref) if ref else 1.0
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4.0))
    colors = {law: plt.cm.tab10(i % 10) for i, law in enumerate(laws)}
    for law in laws:
        v, e = curves[law].get(name, ([], []))
        ax.plot(np.asarray(v) / scale, e, color=colors[law], lw=1.2, label=law)
    markers = "o^sDvP*X"
    shown = [c for c in cases if c.name in grid(cases)]  # the mesh and increment checks would only crowd it
    for i, case in enumerate(shown):
        ev = accuracy[laws[0]]["restitution"].get(case.name, [])
        vy = yield_velocity(case)
        ax.scatter([r["velocity"] / vy for r in ev], [r["e_fem"] for r in ev], marker=markers[i % len(markers)],
                   facecolors="none" if case is not ref else "k", edgecolors="k", s=28, zorder=5,
                   label=f"FEM {case.name}")
    ax.set_xscale("log")
    ax.set_xlabel("impact velocity / V_y" if ref else "impact velocity (m/s)")
    ax.set_ylabel("restitution e")
    ax.set_title(f"laws: epc_normal_impact on {name}" if ref else f"{name}: {NO_FEM}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, ncol=2, loc="lower left")
    for law in laws:
        s = accuracy[law].get("time_step_by_case", {}).get(name)
        if not s or not s["points"]:
            continue
        n = [p[0] for p in s["points"]]
        finest = s["points"][-1][1]
        if ref:
            ax2.plot(n, [max(abs(e - s["e_ref"]), 1e-7) for _, e in s["points"]], "o-", ms=3, color=colors[law], lw=1)
        ax2.plot(n[:-1], [max(abs(e - finest), 1e-7) for _, e in s["points"][:-1]], "x--", ms=3, color=colors[law],
                 lw=0.8)
        velocity = s["velocity"]
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.set_xlabel("t_contact / dt")
    ax2.set_ylabel("— |e(dt) − e_FEM|,  - - |e(dt) − e(t_c/2000)|" if ref else "|e(dt) − e(t_c/2000)|", fontsize=8)
    if ref:
        ax2.set_title(f"time step, {name} at v = {velocity:.3g} m/s", fontsize=9)
    ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def write(out_dir, laws, accuracy, cases, problems, laws_cost, effects_cost, settings, curves, sticking_map=None):
    os.makedirs(out_dir, exist_ok=True)
    measurements = laws_cost[0] if laws_cost else {}
    size = reference_size(measurements, settings.get("reference_size", 100000)) if measurements else None
    text, agg, rows = markdown(laws, accuracy, cases, problems, laws_cost, effects_cost, settings, size)
    if sticking_map and sticking_map["laws"]:
        text += "\n" + "\n".join(sticking.markdown(sticking_map))
        sticking.figure(os.path.join(out_dir, "sticking.png"), sticking_map, _plt())
    md_path = os.path.join(out_dir, "accuracy_vs_cost.md")
    with open(md_path, "w") as f:
        f.write(text)
    cost_figure(os.path.join(out_dir, "accuracy_vs_cost.png"), laws, agg, rows, bool(cases))
    restitution_figure(os.path.join(out_dir, "restitution.png"), laws, accuracy, cases, curves)
    readme_text = None
    if rows and cases:
        state_bytes = {law: int(m.counters.get("state_bytes", 0)) for (kind, law, n), m in measurements.items()
                       if kind == "batch" and n == size and m.counters}
        limit = in_range_limit(accuracy, laws, cases)
        in_range = (limit, {law: aggregate(accuracy[law]["in_range"]) for law in laws}) if limit else None
        readme_text = readme_summary.summary(laws, agg, rows, laws_cost[1], held_out(cases),
                                             tolerance_paragraph(laws, agg, rows, True), size, state_bytes, in_range)
    return md_path, agg, rows, readme_text
