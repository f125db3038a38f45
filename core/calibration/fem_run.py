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
