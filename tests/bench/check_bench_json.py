#!/usr/bin/python3
"""Runs one benchmark binary for milliseconds and checks what its JSON output says (never how fast anything was).

  check_bench_json.py laws|effects BINARY OUT.json

laws:    batch/<law>/N and handle/<law>/N for every law of the library's catalogue (read here through ctypes, not
         through the binary), state_bytes = 8 x the catalogue's state size, branch fractions in [0, 1] summing to 1,
         every yielding law's history mixing separated, plastic, unloading and re-loading steps (the benchmark's
         purpose), Hertz never plastic nor unloading, a bound/ entry for every traffic used, and the divider
         floors of Hertz and rathbone with their counts.
effects: every variant, with the state bytes the C header documents for each effect (tangential spring: 3 force
         components + previous contact radius; EPSD rolling: 3 torque components; damping and constant-torque rolling:
         none), and no failed entry.
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.environ["EPC_BENCH_SOURCES"])
import epc_ctypes  # noqa: E402

CONTACTS = 500
failures, passed = [], 0


def expect(condition, message):
    global passed
    if condition:
        passed += 1
    else:
        failures.append(message)


def run(binary, out):
    # A window of 8 steps and ~1 ms per benchmark: the warm-start restore after each window runs too.
    subprocess.run([binary, f"--epc_sizes={CONTACTS}", "--epc_history_mib=0.01", "--benchmark_min_time=0.001",
                    "--benchmark_repetitions=1", f"--benchmark_out={out}", "--benchmark_out_format=json"],
                   check=True, stdout=subprocess.DEVNULL, timeout=240)
    with open(out) as f:
        return {b["name"]: b for b in json.load(f)["benchmarks"]}


def check_mix(name, b):
    fractions = [b.get(k) for k in ("f_sep", "f_ela", "f_pla", "f_unl", "f_rel")]
    expect(all(f is not None and 0.0 <= f <= 1.0 for f in fractions), f"{name}: branch fractions {fractions}")
    expect(abs(sum(f or 0 for f in fractions) - 1.0) < 1e-9, f"{name}: branch fractions sum to {sum(fractions)}")


def check_laws(entries, catalogue):
    for _, law, state_size in catalogue:
        for path in ("batch", "handle"):
            name = f"{path}/{law}/{CONTACTS}"
            b = entries.get(name)
            expect(b is not None, f"{name}: missing from the output")
            if b is None:
                continue
            expect(not b.get("error_occurred"), f"{name}: {b.get('error_message')}")
            expect(b.get("iterations", 0) >= 1, f"{name}: no iteration")
            expect(b.get("state_bytes") == 8 * state_size,
                   f"{name}: state_bytes {b.get('state_bytes')}, catalogue says {state_size} doubles")
            expect(b.get("contacts") == CONTACTS, f"{name}: contacts {b.get('contacts')}")
            check_mix(name, b)
            if law == "hertz":
                expect(b["f_pla"] == 0 and b["f_unl"] == 0 and b["f_rel"] == 0, f"{name}: elastic law off elastic")
            elif state_size > 0:
                expect(min(b["f_sep"], b["f_pla"], b["f_unl"], b["f_rel"]) > 0,
                       f"{name}: history does not mix branches: {[b[k] for k in ('f_sep', 'f_pla', 'f_unl', 'f_rel')]}")
            bound = f"bound/r2_s{state_size}_w1/{CONTACTS}"
            expect(bound in entries and not entries[bound].get("error_occurred"), f"{name}: no {bound}")
    # The divider floors (what rathbone's closed form cannot do without): Hertz's one square root; rathbone's two and one division
    # (bench/divider_floor.cpp argues the counts), each on its law's own traffic.
    for law, roots, divisions, slots in (("hertz", 1, 0, 0), ("rathbone", 2, 1, 3)):
        name = f"floor/{law}/{CONTACTS}"
        b = entries.get(name)
        expect(b is not None and not b.get("error_occurred"), f"{name}: missing or failed")
        if b is not None:
            expect((b.get("square_roots"), b.get("divisions"), b.get("state_bytes")) == (roots, divisions, 8 * slots),
                   f"{name}: counters {b.get('square_roots')}, {b.get('divisions')}, {b.get('state_bytes')}")


def check_effects(entries, catalogue):
    tangential, rolling_epsd = 4, 3  # doubles, as epcontact.h / the effect headers document them
    expected = {"hertz": 0, "hertz+damping": 0, "thornton": 2, "thornton_with_unused_arrays": 2,
                "thornton+damping": 2, "thornton+tangential": 2 + tangential,
                "thornton+tangential+rolling_constant": 2 + tangential,
                "thornton+tangential+rolling_epsd": 2 + tangential + rolling_epsd,
                "thornton+damping+tangential+rolling_epsd": 2 + tangential + rolling_epsd}
    for _, law, state_size in catalogue:
        if law not in ("hertz", "thornton"):
            expected[law] = state_size
            expected[f"{law}+tangential+rolling_epsd"] = state_size + tangential + rolling_epsd
    for variant, doubles in expected.items():
        name = f"effects/{variant}/{CONTACTS}"
        b = entries.get(name)
        expect(b is not None, f"{name}: missing from the output")
        if b is None:
            continue
        expect(not b.get("error_occurred"), f"{name}: {b.get('error_message')}")
        expect(b.get("state_bytes") == 8 * doubles, f"{name}: state_bytes {b.get('state_bytes')}, expected {8 * doubles}")
        check_mix(name, b)
    for name, b in entries.items():
        expect(not b.get("error_occurred"), f"{name}: {b.get('error_message')}")


def main():
    kind, binary, out = sys.argv[1:4]
    catalogue = epc_ctypes.Library(os.environ["EPCONTACT_LIBRARY"]).catalogue()
    entries = run(binary, out)
    (check_laws if kind == "laws" else check_effects)(entries, catalogue)
    for f in failures:
        print("FAILED:", f)
    print(f"{passed} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
