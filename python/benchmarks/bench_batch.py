#!/usr/bin/env python3
"""Benchmark: Law.batch_update from Python against epc_batch_update from C++, on the same 10⁶ contacts.

    python bench_batch.py --cxx BUILD/tests/python/epc_bench_batch [--count 1000000] [--rounds 7] [--repeats 5]

Run it with a Python that has the epcontact wheel installed (e.g. the venv the ctest python_wheel leaves in
BUILD/tests/python/wheel-test/venv). The script writes the contacts to a file, then alternates rounds of the C++
program (epc_bench_batch, linked to libepcontact.so) and of the Python call, so that both see the same machine
load; each timed call starts from the same state. It reports the median wall time of one batched call on each
side and their ratio, and checks that both computed bit-identical forces. Not a test: timings depend on the
machine and its load.
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import epcontact as ec


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cxx", required=True, help="the epc_bench_batch binary of a CMake build")
    parser.add_argument("--count", type=int, default=1_000_000)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--repeats", type=int, default=5, help="timed calls per round and side")
    parser.add_argument("--law", default="thornton")
    args = parser.parse_args()

    material = ec.Material(210e9, 0.3, 1e9)
    law = ec.Law(args.law, material)
    n = args.count
    rng = np.random.default_rng(2024)
    radius = rng.uniform(1e-3, 5e-3, n)
    scale = law.scales(1e-3).yield_overlap or 1e-6
    # A history first (so the timed call meets elastic, plastic, unloading and separated contacts), then new overlaps.
    state0 = law.new_state(n)
    law.batch_update(rng.uniform(0, 30, n) * scale, radius, state0)
    overlap = rng.uniform(-1, 30, n) * scale

    with tempfile.TemporaryDirectory() as tmp:
        data, forces_out = Path(tmp) / "contacts.bin", Path(tmp) / "forces.bin"
        with open(data, "wb") as f:
            np.array([n, law.id], dtype=np.int64).tofile(f)
            np.array(material.as_tuple(), dtype=np.float64).tofile(f)
            overlap.tofile(f)
            radius.tofile(f)
            np.ascontiguousarray(state0).tofile(f)

        state, force = law.new_state(n), np.empty(n)
        cxx_ns, py_ns = [], []
        for _ in range(args.rounds):
            run = subprocess.run([args.cxx, str(data), str(args.repeats), str(forces_out)], capture_output=True,
                                 text=True, check=True)
            cxx_ns += [int(line) for line in run.stdout.split()]
            for _ in range(args.repeats):
                np.copyto(state, state0)
                start = time.perf_counter_ns()
                law.batch_update(overlap, radius, state, force)
                py_ns.append(time.perf_counter_ns() - start)
        cxx_forces = np.fromfile(forces_out, dtype=np.float64)

    identical = np.array_equal(cxx_forces.view(np.uint64), force.view(np.uint64))
    cxx, py = statistics.median(cxx_ns), statistics.median(py_ns)
    print(f"law {law.name}, {n} contacts, {len(py_ns)} timed calls per side in {args.rounds} alternating rounds")
    print(f"C++    epc_batch_update    median {cxx / 1e6:8.3f} ms  (min {min(cxx_ns) / 1e6:.3f} ms)")
    print(f"Python Law.batch_update    median {py / 1e6:8.3f} ms  (min {min(py_ns) / 1e6:.3f} ms)")
    print(f"ratio Python / C++ (medians): {py / cxx:.3f}")
    print(f"forces bit-identical: {identical}")
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
