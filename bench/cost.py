"""Cost from Google Benchmark JSON output (--benchmark_format=json or --benchmark_out): medians over repetitions.

Entry names (bench_laws.cpp, bench_effects.cpp): <kind>/<label>/<contacts>, kind one of batch, handle, effects,
bound. One iteration of every benchmark is one step over all `contacts` contacts, so ns per contact is the
iteration's CPU time divided by contacts (CPU time, not wall time: on a shared machine it does not count the time
the process waited for a core). Ratios come with a bootstrap interval (resampling each side's repetitions), which is
what "within the repetition spread" means in the report.
"""
import json

import numpy as np

TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


class Measurement:
    def __init__(self, kind, label, contacts):
        self.kind, self.label, self.contacts = kind, label, contacts
        self.samples = []  # ns per contact, one per repetition
        self.counters = {}
        self.error = None

    @property
    def median(self):
        return float(np.median(self.samples)) if self.samples else float("nan")

    @property
    def spread(self):
        """Half the interquartile range, relative to the median."""
        if len(self.samples) < 2:
            return float("nan")
        q1, q3 = np.percentile(self.samples, [25, 75])
        return float(0.5 * (q3 - q1) / self.median)


def load(path):
    """{(kind, label, contacts): Measurement} and the JSON's context."""
    with open(path) as f:
        data = json.load(f)
    found = {}
    for entry in data.get("benchmarks", []):
        if entry.get("run_type", "iteration") != "iteration":
            continue
        parts = entry.get("run_name", entry["name"]).split("/")
        if len(parts) < 3:
            continue
        kind, label, contacts = parts[0], "/".join(parts[1:-1]), int(parts[-1])
        m = found.setdefault((kind, label, contacts), Measurement(kind, label, contacts))
        if entry.get("error_occurred"):
            m.error = entry.get("error_message", "error")
            continue
        m.samples.append(entry["cpu_time"] * TO_NS[entry.get("time_unit", "ns")] / contacts)
        m.counters = {k: v for k, v in entry.items() if isinstance(v, (int, float))}
    return found, data.get("context", {})


def ratio(a, b, resamples=2000, seed=1):
    """(median(a) / median(b), low, high): the ratio and its 90 % bootstrap interval."""
    a, b = np.asarray(a), np.asarray(b)
    if len(a) == 0 or len(b) == 0:
        return float("nan"), float("nan"), float("nan")
    value = float(np.median(a) / np.median(b))
    if len(a) < 2 or len(b) < 2:
        return value, float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    ra = np.median(rng.choice(a, (resamples, len(a))), axis=1)
    rb = np.median(rng.choice(b, (resamples, len(b))), axis=1)
    low, high = np.percentile(ra / rb, [5, 95])
    return value, float(low), float(high)


def bound_for(measurements, m):
    """The bandwidth-bound measurement of m's traffic (its reads/state_bytes/writes counters) and contact count."""
    c = m.counters
    if not {"reads", "writes", "state_bytes"} <= set(c):
        return None
    label = f"r{int(c['reads'])}_s{int(round(c['state_bytes'] / 8))}_w{int(c['writes'])}"
    return measurements.get(("bound", label, m.contacts))
