"""Restitution, the DEM-level check: the FEM cycles' energy balance against each compiled law.

FEM reference (quasi-static, rate-independent material): for every FEM unloading from delta_max that reaches zero
force, W_load = integral of F d(delta) along the virgin-loading envelope from 0 to delta_max (rows that set a new
maximum overlap), W_unload = integral along that unloading down to the residual overlap, and
e_FEM^2 = W_unload / W_load. A sphere of mass m (density from the header, else 7850 kg/m^3) hitting the flat at
v = sqrt(2 W_load / m) reaches delta_max, so e_FEM is the reference restitution at that impact velocity.
Each law: its quasi-static e^2 from the same two integrals on its own curve (fine monotone sweeps to the same
delta_max and back), and its dynamic e from epc_normal_impact at the same v (the library's velocity Verlet).
The time-step study repeats epc_normal_impact at one velocity with dt = t_contact / n, n = 20 ... 2000.
"""
import math

import numpy as np

from fem_cases import residual_overlap

SWEEP_POINTS = 2001
STEPS_PER_CONTACT = (20, 50, 100, 200, 500, 1000, 2000)


def _work(overlap, force):
    return abs(float(np.trapz(force, overlap)))


def fem_events(case):
    """[{max_overlap, w_load, w_unload, e, velocity}] for each FEM unloading that reaches zero force."""
    events = []
    for phase, start, stop in case.segments():
        if phase != "unloading":
            continue
        start = case.peak_row(start)
        seen = np.r_[0.0, case.overlap[: start + 1]]
        running = np.maximum.accumulate(seen)
        new_max = np.r_[True, seen[1:] > running[:-1]]
        env_overlap = np.r_[0.0, case.overlap[: start + 1]][new_max]
        env_force = np.r_[0.0, case.force[: start + 1]][new_max]
        peak = float(case.force[start])
        residual = residual_overlap(case.overlap[start:stop], case.force[start:stop], peak)
        if residual is None or peak <= 0:
            continue
        down = case.overlap[start:stop]
        keep = down > residual
        un_overlap = np.r_[down[keep], residual]
        un_force = np.r_[case.force[start:stop][keep], 0.0]
        w_load, w_unload = _work(env_overlap, env_force), _work(un_overlap, un_force)
        events.append({"max_overlap": float(case.overlap[start]), "w_load": w_load, "w_unload": w_unload,
                       "e": math.sqrt(w_unload / w_load), "velocity": math.sqrt(2.0 * w_load / case.mass())})
    return events


def quasi_static_e(law, radius, max_overlap):
    """e from the law's own loading to max_overlap and unloading to zero overlap (fresh contact)."""
    contact = law.contact(radius)
    up = np.linspace(0.0, max_overlap, SWEEP_POINTS)
    down = up[::-1]
    w_load = _work(up, np.array(contact.path(up)))
    w_unload = _work(down, np.array(contact.path(down)))
    return math.sqrt(w_unload / w_load) if w_load > 0 else float("nan")


def impact_e(law, radius, mass, velocity, time_step=0.0):
    try:
        return law.impact(radius, mass, velocity, time_step).restitution
    except RuntimeError:
        return float("nan")


def law_against_events(law, case, events):
    """Per FEM event: the law's quasi-static e and impact e, and the errors against e_FEM."""
    rows = []
    for ev in events:
        qs = quasi_static_e(law, case.R, ev["max_overlap"])
        dyn = impact_e(law, case.R, case.mass(), ev["velocity"])
        rows.append({"max_overlap": ev["max_overlap"] / case.delta_y, "velocity": ev["velocity"], "e_fem": ev["e"],
                     "e_quasi_static": qs, "e_impact": dyn, "error_impact": abs(dyn - ev["e"]),
                     "error_quasi_static": abs(qs - ev["e"])})
    return rows


def velocity_curve(law, radius, mass, velocities):
    return [impact_e(law, radius, mass, v) for v in velocities]


def time_step_study(law, radius, mass, velocity):
    """[(n, e)] with dt = t_contact / n, t_contact from a run at the library's default dt."""
    try:
        contact_time = law.impact(radius, mass, velocity).contact_time
    except RuntimeError:
        return []
    return [(n, impact_e(law, radius, mass, velocity, contact_time / n)) for n in STEPS_PER_CONTACT]
