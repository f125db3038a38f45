"""Force errors of a compiled law against one FEM case, the law driven along the FEM's own overlap history.

The law (a fresh contact of radius R on a rigid flat) goes through every FEM row in order, so it sees the same
loading, unloading, re-loading and separation as the FEM did, and carries its own state along. Errors, per phase:
  loading    |F_law - F_FEM| / F_FEM on virgin-loading rows with delta/delta_y in [lo, hi] (default: from 1 to the case's largest overlap);
  unloading  |F_law - F_FEM| / F_peak, F_peak the FEM force where that unloading started (the force itself goes to
             zero, so a pointwise relative error would be meaningless near the residual overlap);
  reloading  |F_law - F_FEM| / F_peak of the unloading before it;
  cycle      the RMS over all the rows above, pooled: the one number the Pareto figure and the tolerance answer use.
Residual overlap: for every unloading that reaches zero force in the FEM, delta_r,FEM is interpolated
(fem_cases.residual_overlap), and delta_r,law is found the same way on a fine monotone sweep of the law from the
state it had at that unloading's start down to zero overlap; error |delta_r,law - delta_r,FEM| / delta_r,FEM.
"""
import numpy as np

from fem_cases import residual_overlap

SWEEP_POINTS = 4001


def _summary(errors):
    if not errors:
        return None, None
    e = np.asarray(errors)
    return float(e.max()), float(np.sqrt(np.mean(e ** 2)))


def law_residual(contact, state, start_overlap, reference_force):
    """delta_r of the law from `state` (taken at overlap start_overlap) on a fine monotone unloading sweep."""
    contact.set_state(state)
    sweep = np.linspace(start_overlap, 0.0, SWEEP_POINTS)
    forces = np.array(contact.path(sweep))
    return residual_overlap(sweep, forces, reference_force)


def force_errors(law, case, lo=1.0, hi=None):
    contact = law.contact(case.R)
    segments = case.segments()
    unloading_starts = {case.peak_row(start) for phase, start, _ in segments if phase == "unloading"}
    law_force = np.empty(len(case.overlap))
    states = {}
    for i, overlap in enumerate(case.overlap):
        law_force[i] = contact.update(float(overlap))
        if i in unloading_starts:
            states[i] = contact.get_state()

    x = case.overlap / case.delta_y
    errors = {"loading": [], "unloading": [], "reloading": []}
    residuals = []
    peak = None
    for phase, start, stop in segments:
        rows = slice(start, stop)
        fem, ours = case.force[rows], law_force[rows]
        if phase == "loading":
            keep = (x[rows] >= lo) & (x[rows] <= (hi if hi is not None else np.inf)) & (fem > 0)
            errors["loading"] += list(np.abs(ours[keep] - fem[keep]) / fem[keep])
        elif phase == "unloading":
            top = case.peak_row(start)
            peak = float(case.force[top:stop].max())
            errors["unloading"] += list(np.abs(ours - fem) / peak)
            fem_r = residual_overlap(case.overlap[top:stop], case.force[top:stop], peak)
            if fem_r is not None and fem_r > 0:
                ours_r = law_residual(contact, states[top], float(case.overlap[top]), peak)
                residuals.append({"max_overlap": float(case.overlap[top]) / case.delta_y,
                                  "fem": fem_r / case.delta_y,
                                  "law": None if ours_r is None else ours_r / case.delta_y})
        elif phase == "reloading":
            reference = peak if peak else float(fem.max())
            errors["reloading"] += list(np.abs(ours - fem) / reference)

    result = {"case": case.name, "role": case.role, "rows": len(case.overlap)}
    for phase, values in errors.items():
        result[f"{phase}_max"], result[f"{phase}_rms"] = _summary(values)
    _, result["cycle_rms"] = _summary(errors["loading"] + errors["unloading"] + errors["reloading"])
    residual_errors = [abs(r["law"] - r["fem"]) / r["fem"] for r in residuals if r["law"] is not None]
    result["residual_max"] = max(residual_errors) if residual_errors else None
    result["residuals"] = residuals
    return result
