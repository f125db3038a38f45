"""Python threads on one law with the GIL released (Law.batch_update releases it around epc_batch_update).

Run by tests/sanitize.sh tsan against an extension built with ThreadSanitizer (the interpreter gets the TSan
runtime preloaded); also runs against any installed epcontact: python3 tests/threads/python_threads.py.
Checks, bit for bit against the same calls made one after the other:
  - threads with arrays of their own, all calling batch_update on one law at once;
  - threads updating disjoint row slices of ONE state array and one force array (views, no copies);
  - the law with every effect, its vector inputs broadcast from one shared read-only array.
Exits 1 with a message on any difference.
"""
from __future__ import annotations

import sys
import threading

import numpy as np

import epcontact as ec

THREADS = 8
STEEL = ec.Material(210e9, 0.30, 1.0e9)
RADIUS = 2.5e-3


def make_law(name, **effects):
    return ec.Law(name, STEEL, **effects)


def overlaps(law, count, steps, seed):
    scale = law.scales(RADIUS)[2] or 1e-4 * RADIUS
    return np.random.default_rng(seed).uniform(-2, 30, size=(steps, count)) * scale


def run(law, path, state, force, **extra):
    for row in path:
        law.batch_update(row, RADIUS, state, force, **extra)
    return state, force


def in_threads(work):
    errors = []

    def guarded(t):
        try:
            work(t)
        except Exception as e:  # reported from the main thread
            errors.append(f"thread {t}: {e!r}")

    pool = [threading.Thread(target=guarded, args=(t,)) for t in range(THREADS)]
    for p in pool:
        p.start()
    for p in pool:
        p.join()
    return errors


def same(a, b):
    return np.array_equal(np.asarray(a).view(np.uint64), np.asarray(b).view(np.uint64))


def main() -> int:
    failures = []
    for name in [info.name for info in ec.laws()]:
        law = make_law(name)
        count, steps = 64, 30
        paths = [overlaps(law, count, steps, seed) for seed in range(THREADS)]
        serial = [run(law, p, law.new_state(count), np.empty(count)) for p in paths]

        own = [None] * THREADS

        def own_arrays(t):
            own[t] = run(law, paths[t], law.new_state(count), np.empty(count))

        failures += in_threads(own_arrays)
        for t in range(THREADS):
            if own[t] is None or not (same(own[t][0], serial[t][0]) and same(own[t][1], serial[t][1])):
                failures.append(f"{name}: thread {t} with its own arrays differs from the serial run")

        # One state and one force array for everybody: thread t owns rows [t*count, (t+1)*count).
        state, force = law.new_state(THREADS * count), np.empty(THREADS * count)

        def slices(t):
            rows = slice(t * count, (t + 1) * count)
            run(law, paths[t], state[rows], force[rows])

        failures += in_threads(slices)
        for t in range(THREADS):
            rows = slice(t * count, (t + 1) * count)
            if not (same(state[rows], serial[t][0]) and same(force[rows], serial[t][1])):
                failures.append(f"{name}: slice {t} of the shared arrays differs from the serial run")

    # Every effect; the vector inputs are one array shared (read-only) by all threads.
    law = make_law("rathbone", effects=("damping", "tangential", "rolling"), restitution=0.6,
                   friction_coefficient=0.3, rolling_friction=0.02)
    count, steps = 64, 30
    rng = np.random.default_rng(7)
    normal = rng.normal(size=(count, 3))
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    inputs = dict(effective_mass=1.6e-4, normal=normal, tangential_increment=rng.normal(size=(count, 3)) * 1e-8,
                  rotation_increment=rng.normal(size=(count, 3)) * 1e-4)
    for a in inputs.values():
        if isinstance(a, np.ndarray):
            a.flags.writeable = False
    paths = [overlaps(law, count, steps, seed) for seed in range(THREADS)]

    def with_effects(path):
        state, force = law.new_state(count), np.empty(count)
        tangential, torque = np.empty((count, 3)), np.empty((count, 3))
        for row in path:
            law.batch_update(row, RADIUS, state, force, overlap_rate=np.full(count, 0.1), tangential_force=tangential,
                             rolling_torque=torque, **inputs)
        return state, force, tangential, torque

    serial = [with_effects(p) for p in paths]
    own = [None] * THREADS

    def effects_thread(t):
        own[t] = with_effects(paths[t])

    failures += in_threads(effects_thread)
    for t in range(THREADS):
        if own[t] is None or not all(same(a, b) for a, b in zip(own[t], serial[t])):
            failures.append(f"rathbone with every effect: thread {t} differs from the serial run")
    return report(failures)


def report(failures):
    for f in failures:
        print("python_threads:", f, file=sys.stderr)
    print(f"python_threads: {len(failures)} differences over {len(ec.laws())} laws x {THREADS} threads "
          f"(extension {ec._core.__file__})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
