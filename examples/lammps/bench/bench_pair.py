#!/usr/bin/env python3
"""Pair time per contact of pair_style epcontact against LAMMPS's pair_style granular hertz/material, on the same
settled packing, on 1 and 2 MPI ranks; and of every law of the library (Thornton, Rathbone-type, ... as far as
the library ships them) against Hertz.
Not a test: prints a table. Usage:
    bench_pair.py BUILD_DIR [--layers 20] [--steps 2000] [--repeat 3]
BUILD_DIR is the CMake build with examples/lammps (lmp_epcontact) in it. The machine's load moves the figures;
the best of --repeat runs is reported, runs of the models are interleaved so that a load change hits all, and
the Pair time is CPU time (LAMMPS `timer full`: wall x %CPU), summed over ranks. Contacts are counted with
compute contact/atom (averaged over the run), so ns/contact compares styles that do the same work per pair."""
import argparse
import ctypes
import os
import re
import subprocess
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
INPUTS = HERE.parent / "inputs"


class LawInfo(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("law", ctypes.c_int32), ("closed_form", ctypes.c_int32),
                ("state_size", ctypes.c_int64), ("name", ctypes.c_char_p), ("source", ctypes.c_char_p)]


def run(driver, args, cwd, ranks):
    cmd = [driver] + args + ["-log", "none", "-echo", "none", "-screen", "screen.txt"]
    if ranks > 1:
        cmd = ["mpirun", "-n", str(ranks), "--oversubscribe", "--bind-to", "none", "--mca", "mpi_yield_when_idle",
               "1"] + (["--allow-run-as-root"] if os.geteuid() == 0 else []) + cmd
    subprocess.run(cmd, cwd=cwd, check=True, env=dict(os.environ, OMP_NUM_THREADS="1"), capture_output=True)
    return (Path(cwd) / "screen.txt").read_text()


def pair_seconds_and_contacts(screen, ranks):
    # `timer full`: Pair | min | avg | max | %varavg | %CPU | %total. On a shared machine the wall time includes
    # time the rank waited for a core; wall x %CPU is the CPU time the rank spent in Pair. Summed over ranks.
    fields = [f.strip() for f in re.findall(r"^Pair\s*\|.*$", screen, re.M)[-1].split("|")]
    pair = float(fields[2]) * float(fields[5]) / 100.0 * ranks
    rows = [l.split() for l in screen.splitlines() if re.match(r"^\s*\d+\s+\d+\s+[\d.e+-]+\s+[\d.e+-]+\s*$", l)]
    # contact/atom counts each contact at both atoms; the mean over the run (a frictionless packing rearranges)
    contacts = sum(float(r[3]) for r in rows) / len(rows) / 2
    return pair, contacts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--layers", type=int, default=20)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    driver = str(Path(a.build) / "examples/lammps/lmp_epcontact")
    work = Path(tempfile.mkdtemp(prefix="epc_bench_"))
    # The packing: settle.in with `layers` lattice layers of 10 x 10 spheres, written to a restart file.
    top = a.layers + 2
    run(driver, ["-in", str(INPUTS / "settle.in"), "-var", "steps", "15000", "-var", "every", "5000",
                 "-var", "write_restart", "1", "-var", "restart_out", "packing.restart", "-var", "fill_top",
                 str(a.layers), "-var", "box_top", str(top)], work, 1)
    # (label, model, law): every law of the library against Hertz, and Hertz against LAMMPS's own.
    library = ctypes.CDLL(str(Path(a.build) / "capi/libepcontact.so"))
    names = []
    for index in range(library.epc_law_count()):
        info = LawInfo(struct_size=ctypes.sizeof(LawInfo))
        library.epc_law_info_get(index, ctypes.byref(info))
        names.append(info.name.decode())
    models = [("granular hertz/material", "granular", "hertz"), ("granular hertz/material +fric+damp",
                                                                  "granular_full", "hertz")]
    models += [(f"epcontact {n}", "epcontact", n) for n in names]
    models += [(f"epcontact {n} +fric+damp", "epcontact_full", n) for n in ("hertz", "thornton")]
    best = {}
    for ranks in (1, 2):
        for _ in range(a.repeat):
            for label, model, law in models:
                try:
                    screen = run(driver, ["-in", str(HERE / "bench_pair.in"), "-var", "model", model, "-var", "law",
                                          law, "-var", "steps", str(a.steps), "-var", "restart_in",
                                          str(work / "packing.restart")], work, ranks)
                except subprocess.CalledProcessError:
                    print(f"{label}: failed on {ranks} rank(s), left out")
                    continue
                pair, contacts = pair_seconds_and_contacts(screen, ranks)
                m = label
                per_contact = pair / (a.steps * contacts) * 1e9
                key = (ranks, m)
                if key not in best or per_contact < best[key][0]:
                    best[key] = (per_contact, pair, contacts)
    print(f"packing: {10 * 10 * a.layers} spheres, {a.steps} steps; Pair CPU time (all ranks) per contact per step, "
          f"best of {a.repeat}")
    print(f"{'ranks':>5} {'model':<36} {'ns/contact':>11} {'Pair CPU s':>10} {'contacts':>9}")
    for (ranks, m), (pc, pair, contacts) in sorted(best.items()):
        print(f"{ranks:>5} {m:<36} {pc:>11.1f} {pair:>10.3f} {contacts:>9.0f}")
    for ranks in (1, 2):
        def ratio(x, y):
            if (ranks, x) not in best or (ranks, y) not in best:
                return float("nan")
            return best[(ranks, x)][0] / best[(ranks, y)][0]
        print(f"ranks {ranks}: epcontact hertz / granular hertz/material = "
              f"{ratio('epcontact hertz', 'granular hertz/material'):.2f}; with friction and damping "
              f"{ratio('epcontact hertz +fric+damp', 'granular hertz/material +fric+damp'):.2f}")
        print(f"ranks {ranks}: law / hertz inside LAMMPS: " + ", ".join(
            f"{n} {ratio('epcontact ' + n, 'epcontact hertz'):.2f}" for n in names if n != "hertz") +
            f"; thornton+fric+damp / hertz+fric+damp {ratio('epcontact thornton +fric+damp', 'epcontact hertz +fric+damp'):.2f}")


if __name__ == "__main__":
    main()
