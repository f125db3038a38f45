#!/usr/bin/env python3
"""Run a CalculiX deck and parse the .dat output (total reaction on the remote arc vs its displacement)."""
import os
import re
import shutil
import subprocess
import time

import numpy as np

CCX = shutil.which('ccx') or '/usr/bin/ccx'


def ccx_version():
    try:
        out = subprocess.run([CCX, '-v'], capture_output=True, text=True, timeout=30).stdout
        m = re.search(r'Version\s+([\d.]+)', out)
        return m.group(1) if m else 'unknown'
    except Exception:
        return 'unknown'


def run(inp_text, workdir, name='job', timeout=3000):
    """Write deck, run ccx single-threaded & niced, return (wall_time_s, returncode)."""
    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, name + '.inp'), 'w') as f:
        f.write(inp_text)
    env = dict(os.environ, OMP_NUM_THREADS='1', CCX_NPROC_EQUATION_SOLVER='1')
    t0 = time.time()
    with open(os.path.join(workdir, name + '.log'), 'w') as log:
        p = subprocess.run(['nice', '-n', '10', CCX, '-i', name], cwd=workdir, env=env,
                           stdout=log, stderr=subprocess.STDOUT, timeout=timeout)
    return time.time() - t0, p.returncode


_num = r'[-+]?\d*\.?\d+(?:[EeDd][-+]?\d+)?'


def parse_dat(path):
    """Return arrays time, Fz_total (reaction z on NTOP), Uz_ref (displacement z of NREF)."""
    rf, uz = {}, {}
    mode, t = None, None
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith('total force (fx,fy,fz) for set NTOP'):
                mode, t = 'rf', float(s.split()[-1]); continue
            if s.startswith('displacements (vx,vy,vz) for set NREF'):
                mode, t = 'u', float(s.split()[-1]); continue
            if mode == 'rf':
                v = s.split()
                try:
                    vals = [float(x) for x in v[-3:]]
                except ValueError:
                    mode = None; continue
                rf[t] = vals[1]; mode = None
            elif mode == 'u':
                v = s.split()
                try:
                    vals = [float(x) for x in v[1:4]]
                except ValueError:
                    mode = None; continue
                uz[t] = vals[1]; mode = None
    ts = sorted(set(rf) & set(uz))
    return np.array(ts), np.array([rf[x] for x in ts]), np.array([uz[x] for x in ts])


# ------------------------------------------------------------------------------------------------ resumable runs
# A long run is a sequence of ccx jobs in one folder: job (the whole deck), then job1, job2, ... each continuing from
# the restart file its predecessor wrote at the end of its last completed step (*RESTART, WRITE, OVERLAY in every
# step), so that a run stopped part-way (a machine shut down, a session ended) goes on where it stopped instead of
# from the start. ccx's restart continues bit for bit: the forces and displacements printed by a run split at a
# step are those of the same run in one piece (measured, E/sigma_y = 30, 57 steps split after 30).
RESTART_CARD = '*RESTART, WRITE, FREQUENCY=1, OVERLAY'


def split_steps(text):
    """(model lines, [lines of each *STEP ... *END STEP])."""
    lines = text.split('\n')
    idx = [i for i, l in enumerate(lines) if l.upper().startswith('*STEP')]
    steps = [lines[a:b] for a, b in zip(idx, idx[1:] + [len(lines)])]
    return lines[:idx[0]], steps


def with_restart_write(step):
    k = max(i for i, l in enumerate(step) if l.upper().startswith('*END STEP'))
    return step[:k] + [RESTART_CARD] + step[k:]


def part_names(workdir):
    names = ['job']
    while os.path.exists(os.path.join(workdir, 'job%d.inp' % len(names))):
        names.append('job%d' % len(names))
    return names


def completed_steps(workdir, name):
    """Steps a part finished, from its status file (.sta, one line per increment attempt): every step it lists but
    the last, and the last one too once ccx reports the job finished. The printed results cannot tell: ccx prints the
    end of a step's last increment and may then still fail on a remainder increment of the same step, and its
    restart file holds finished steps only."""
    p = os.path.join(workdir, name + '.sta')
    if not os.path.exists(p):
        return 0
    listed = [int(a[0]) for a in (line.split() for line in open(p)) if len(a) >= 7 and a[0].isdigit()]
    if not listed:
        return 0
    return listed[-1] if ccx_completed(workdir, name) else listed[-1] - 1


def restart_step(workdir, name):
    """The step a part continued from (*RESTART, READ, STEP=n), or 0 for the first part."""
    m = re.search(r'STEP=(\d+)', open(os.path.join(workdir, name + '.inp')).readline())
    return int(m.group(1)) if m else 0


def with_increments(step, n):
    """The step with its *STATIC period divided into n equal increments (initial = largest increment = 1/n)."""
    k = next(i for i, l in enumerate(step) if l.upper().startswith('*STATIC')) + 1
    a = [v.strip() for v in step[k].split(',')]
    return step[:k] + ['%.6g, %s, %s, %.6g' % (float(a[0]) / n, a[1], a[2], float(a[3]) / n)] + step[k + 1:]


def step_target(step):
    """The prescribed displacement of a step (the value of its first *BOUNDARY line)."""
    k = next(i for i, l in enumerate(step) if l.upper().startswith('*BOUNDARY')) + 1
    return float(step[k].split(',')[3])


def with_target(step, value):
    """The step with its prescribed displacement replaced by value."""
    k = next(i for i, l in enumerate(step) if l.upper().startswith('*BOUNDARY')) + 1
    a = [v.strip() for v in step[k].split(',')]
    return step[:k] + ['%s, %s, %s, %.12e' % (a[0], a[1], a[2], value)] + step[k + 1:]


HELD_FILE = 'held_steps.txt'


def held_steps(workdir):
    """{step: displacement it was held at} of a run (see run_resumable)."""
    p = os.path.join(workdir, HELD_FILE)
    if not os.path.exists(p):
        return {}
    return {int(a): float(b) for a, b in (line.split() for line in open(p) if line.strip())}


def printed_records(workdir, names):
    """(t, F) of every record the parts printed, later parts overriding earlier ones at the same time."""
    rec = {}
    for n in names:
        p = os.path.join(workdir, n + '.dat')
        if os.path.exists(p):
            t, F, _ = parse_dat(p)
            rec.update(zip(np.round(t, 9), F))
    return rec


def separated_at(workdir, names, step, steps):
    """True when the bodies are apart at the end of `step` (its last printed force below 1e-3 of the largest) and
    the step after it moves them further apart."""
    rec = printed_records(workdir, names)
    if not rec or step < 1 or step >= len(steps):
        return False
    Fmax = max(abs(v) for v in rec.values())
    last = [v for k, v in rec.items() if abs(k - step) < 1e-6]
    if not last or Fmax <= 0:
        return False
    apart = abs(step_target(steps[step])) < abs(step_target(steps[step - 1]))
    return abs(last[0]) <= 1e-3 * Fmax and apart


def run_resumable(text, workdir, timeout=6 * 3600, _fresh=False):
    """Run the deck `text` in workdir, continuing a stopped run of the same deck if there is one (a finished one is
    only read again). Returns (wall_time_s of the parts run now or logged, completed, t, F, U), the printed records
    of all parts joined.

    A part that stops (the machine shut down, a session ended) is continued by the next from the last step its
    restart file holds. A part that fails inside a step (ccx: increment size smaller than minimum, too many
    cutbacks) is continued from the step before with that step's increments halved, up to 8 per step: ccx can fail
    on the remainder increment it appends to a step's end (step time 0.999999 after an increment of 1), or on a
    single increment that opens the whole contact at once, and a step's own increments are a finer path through the
    same contact loss or re-contact.

    A step that fails while the bodies are already apart (zero force at its start) and moves them further apart is
    held instead: its displacement is set to where it starts. Apart, the force is zero whatever the distance, so the
    only points lost are zero-force ones, and the next step continues from a state that differs from the designed
    one by a rigid translation. ccx (2.20) can fail in such a step at any increment size: with no contact force left,
    its convergence measures are relative to a force that has vanished. The held steps are listed in
    held_steps.txt of the folder (held_steps())."""
    head, steps = split_steps(text)
    full = '\n'.join(head + sum([with_restart_write(s) for s in steps], [])) + '\n'
    marker = os.path.join(workdir, 'full.inp')
    if not (os.path.exists(marker) and open(marker).read() == full):
        if os.path.isdir(workdir):
            shutil.rmtree(workdir)
        os.makedirs(workdir)
        with open(marker, 'w') as f:
            f.write(full)
    names = [n for n in part_names(workdir) if os.path.exists(os.path.join(workdir, n + '.inp'))]
    wall = 0.0
    if not names:
        wt, _ = run(full, workdir, 'job', timeout)
        wall += wt
        names = ['job']
    else:
        wall += sum(logged_time(workdir, n) for n in names if np.isfinite(logged_time(workdir, n)))
    split = {}                  # step number -> increments it is divided into by the parts that follow
    held = held_steps(workdir)  # step number -> displacement it is held at (apart, see above)
    last = names[-1]
    if (not ccx_completed(workdir, last) and '*ERROR' in open(os.path.join(workdir, last + '.log')).read()):
        done = max(completed_steps(workdir, n) for n in names)
        if done + 1 not in held and separated_at(workdir, names, done, steps):
            held[done + 1] = step_target(steps[done - 1])     # an earlier call's last part failed there, apart
            with open(os.path.join(workdir, HELD_FILE), 'a') as f:
                f.write('%d %.12e\n' % (done + 1, held[done + 1]))
    for _ in range(8):          # each attempt continues from the last completed step
        if ccx_completed(workdir, names[-1]) and max(completed_steps(workdir, n) for n in names) >= len(steps):
            break
        # the part whose restart file holds the most steps (each overlays its last finished step)
        done, base = max((completed_steps(workdir, n), k) for k, n in enumerate(names)
                         if os.path.exists(os.path.join(workdir, n + '.rout')) or completed_steps(workdir, n) == 0)
        rout = os.path.join(workdir, names[base] + '.rout')
        if done < 1 or not os.path.exists(rout):
            if _fresh:                  # a fresh run that stopped before its first step: report it as not completed
                break
            shutil.rmtree(workdir)      # nothing to continue from: start again
            return run_resumable(text, workdir, timeout, _fresh=True)
        name = 'job%d' % len(names)
        shutil.copyfile(rout, os.path.join(workdir, name + '.rin'))
        rest = [with_target(s, held[k]) if k in held else with_increments(s, split.get(k, 1))
                for k, s in enumerate(steps[done:], start=done + 1)]
        deck = '\n'.join(['*RESTART, READ, STEP=%d' % done] + sum([with_restart_write(s) for s in rest], []))
        wt, rc = run(deck + '\n', workdir, name, timeout)
        wall += wt
        names.append(name)
        log = open(os.path.join(workdir, name + '.log')).read()
        if not ccx_completed(workdir, name) and completed_steps(workdir, name) <= done:
            if 'not in the restart file' in log:
                # the restart file does not hold step `done` (stopped while writing it): start again
                if _fresh:
                    break
                shutil.rmtree(workdir)
                return run_resumable(text, workdir, timeout, _fresh=True)
            if '*ERROR' not in log:
                break                   # stopped from outside: the next call continues from here
            if done + 1 not in held and separated_at(workdir, names, done, steps):
                held[done + 1] = step_target(steps[done - 1])     # apart already: stay where the step starts
                with open(os.path.join(workdir, HELD_FILE), 'a') as f:
                    f.write('%d %.12e\n' % (done + 1, held[done + 1]))
                continue
            split[done + 1] = 2 * split.get(done + 1, 1)   # failed inside step done + 1: finer increments there
            if split[done + 1] > 8:
                break
    # join: each part's records up to where a later part that printed anything took over
    ts, Fs, Us = [], [], []
    parts = [n for n in names if os.path.exists(os.path.join(workdir, n + '.dat'))
             and len(parse_dat(os.path.join(workdir, n + '.dat'))[0])]
    for k, n in enumerate(parts):
        t, F, U = parse_dat(os.path.join(workdir, n + '.dat'))
        if k + 1 < len(parts):
            keep = t <= min(restart_step(workdir, m) for m in parts[k + 1:]) + 1e-9
            t, F, U = t[keep], F[keep], U[keep]
        ts.append(t); Fs.append(F); Us.append(U)
    t, F, U = np.concatenate(ts), np.concatenate(Fs), np.concatenate(Us)
    ok = ccx_completed(workdir, names[-1]) and max(completed_steps(workdir, n) for n in names) >= len(steps)
    return wall, ok, t, F, U


def ccx_completed(workdir, name='job'):
    p = os.path.join(workdir, name + '.log')
    if not os.path.exists(p):
        return False
    txt = open(p).read()
    return 'Job finished' in txt


def logged_time(workdir, name='job'):
    """Wall time recorded by a previous run (seconds), from the ccx log ('Total CalculiX Time')."""
    try:
        txt = open(os.path.join(workdir, name + '.log')).read()
        m = re.findall(r'Total CalculiX Time:\s*([\d.Ee+-]+)', txt)
        return float(m[-1]) if m else float('nan')
    except OSError:
        return float('nan')
