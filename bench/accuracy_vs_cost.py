#!/usr/bin/python3
"""Accuracy versus cost of every compiled law: one command builds and runs the benchmarks, compares each law with
the FEM reference curves, and writes accuracy_vs_cost.md, accuracy_vs_cost.png, restitution.png and sticking.png (adhesion).

  /usr/bin/python3 bench/accuracy_vs_cost.py --build build            # build, benchmark (~15 min busy machine), report
  /usr/bin/python3 bench/accuracy_vs_cost.py --build build --quick    # a minute: tiny sizes, few repetitions
  /usr/bin/python3 bench/accuracy_vs_cost.py --build build --laws-json L.json --effects-json E.json   # reuse runs
  /usr/bin/python3 bench/accuracy_vs_cost.py --build build --no-bench # accuracy only

A full run also runs the DEM validation tests (build/tests/dem/epc_dem_tests, if built) and rewrites the README's
DEM figures from them (--no-dem: not). Every run appends "What the peers' mixing costs" (bench/pair_mixing.py: the
laws on the pair FEM of --pairs-dir with the project's pair mapping and with the peers' plain mixing; on its own:
/usr/bin/python3 bench/pair_mixing.py).

The laws are always the compiled ones (libepcontact.so.1 through ctypes, epc_ctypes.py). Method: bench/README.md.
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import cost  # noqa: E402
import dem_summary  # noqa: E402
import epc_ctypes  # noqa: E402
import fem_cases  # noqa: E402
import force_errors  # noqa: E402
import pair_mixing  # noqa: E402
import readme_summary  # noqa: E402
import report  # noqa: E402
import restitution  # noqa: E402
import sticking  # noqa: E402

REPO = os.path.dirname(HERE)
# The benchmark material (bench/catalogue.cpp) for the restitution curves when there is no FEM data.
NO_FEM_MATERIAL = dict(E=200e9, nu=0.3, sigma_y=1e9, R=1e-3, density=7850.0)


def log(message):
    print(message, file=sys.stderr, flush=True)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=os.path.join(REPO, "build"), help="CMake build directory (default: build)")
    p.add_argument("--out", default=os.path.join(HERE, "results"), help="output directory (default: bench/results)")
    p.add_argument("--fem-dir", default=os.path.join(REPO, "core", "calibration", "fem_hemisphere"),
                   help="FEM reference CSVs (default: core/calibration/fem_hemisphere, the whole-hemisphere finite-"
                        "strain FEM; core/calibration/fem_data is the truncated-region small-strain one)")
    p.add_argument("--pairs-dir", default=os.path.join(REPO, "core", "calibration", "fem_pairs"),
                   help="pair FEM CSVs for the mixing section (default: core/calibration/fem_pairs)")
    p.add_argument("--library", help="libepcontact.so.1 to load (default: found in --build)")
    p.add_argument("--laws-json", help="existing epc_bench_laws JSON output: do not run it")
    p.add_argument("--effects-json", help="existing epc_bench_effects JSON output: do not run it")
    p.add_argument("--no-bench", action="store_true", help="accuracy only, no cost")
    p.add_argument("--no-build", action="store_true", help="do not run cmake --build")
    p.add_argument("--repetitions", type=int, default=9)
    p.add_argument("--min-time", type=float, default=0.2, help="seconds of CPU time per repetition")
    p.add_argument("--sizes", default="10000,100000,1000000", help="contact counts of the law benchmarks")
    p.add_argument("--effects-size", type=int, default=100000)
    p.add_argument("--effects-repetitions", type=int, default=20,
                   help="more, shorter repetitions than the laws: the effects' ratios to 1 are the point")
    p.add_argument("--effects-min-time", type=float, default=0.05)
    p.add_argument("--reference-size", type=int, default=100000, help="contact count of the main table")
    p.add_argument("--history-mib", type=float, default=64.0)
    p.add_argument("--readme", default=os.path.join(REPO, "README.md"),
                   help="README whose generated table (between its markers) a full run rewrites")
    p.add_argument("--no-readme", action="store_true", help="leave the README alone")
    p.add_argument("--no-dem", action="store_true",
                   help="do not run the DEM validation tests (tests/dem) for the DEM figures")
    p.add_argument("--quick", action="store_true", help="3 repetitions, 0.02 s, 10000 contacts (a smoke run)")
    args = p.parse_args(argv)
    if args.quick:
        args.repetitions, args.min_time, args.sizes, args.effects_size, args.history_mib = 3, 0.02, "10000", 10000, 8
        args.effects_repetitions, args.effects_min_time, args.reference_size = 3, 0.02, 10000
    return args


def find_binary(build, name):
    for candidate in (os.path.join(build, "bench", name), os.path.join(build, name)):
        if os.path.exists(candidate):
            return candidate
    for root, _, files in os.walk(build):
        if name in files:
            return os.path.join(root, name)
    raise FileNotFoundError(f"{name} not found below {build}: configure with the bench/ folder (EPC_BUILD_BENCH=ON)")


def build(args):
    if not os.path.exists(os.path.join(args.build, "CMakeCache.txt")):
        log(f"configuring {args.build}")
        subprocess.run(["cmake", "-S", REPO, "-B", args.build, "-DCMAKE_BUILD_TYPE=Release", "-DEPC_BUILD_BENCH=ON"],
                       check=True)
    targets = ["epcontact", "epc_bench_laws", "epc_bench_effects"]
    if not args.no_dem:  # the DEM figures need the DEM tests, when the build has them (EPC_BUILD_TESTS)
        listing = subprocess.run(["cmake", "--build", args.build, "--target", "help"], capture_output=True, text=True)
        if "epc_dem_tests" in listing.stdout:
            targets.append("epc_dem_tests")
    log("building " + ", ".join(targets))
    subprocess.run(["cmake", "--build", args.build, "-j2", "--target"] + targets, check=True)


def run_benchmark(args, name, sizes, repetitions, min_time):
    binary = find_binary(args.build, name)
    out_dir = os.path.join(args.build, "bench", "results")
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, f"{name}.json")
    command = [binary, f"--epc_sizes={sizes}", f"--epc_history_mib={args.history_mib}",
               f"--benchmark_repetitions={repetitions}", f"--benchmark_min_time={min_time}",
               "--benchmark_enable_random_interleaving=true", f"--benchmark_out={out}",
               "--benchmark_out_format=json"]
    log("running " + " ".join(command))
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return out


def law_accuracy(library, law_id, name, cases):
    """force_errors and restitution of one law on every case; failures are recorded, not raised."""
    result = {"cases": [], "restitution": {}, "time_step_by_case": {}}
    curves = {}
    for case in cases:
        try:
            law = library.law(law_id, case.E, case.nu, case.sigma_y)
            result["cases"].append(force_errors.force_errors(law, case))
            events = restitution.fem_events(case)
            result["restitution"][case.name] = restitution.law_against_events(law, case, events)
            if events:
                velocities = np.geomspace(min(e["velocity"] for e in events) / 2,
                                          max(e["velocity"] for e in events) * 2, 24)
                curves[case.name] = (velocities, restitution.velocity_curve(law, case.R, case.mass(), velocities))
                middle = events[len(events) // 2]
                result["time_step_by_case"][case.name] = {
                    "case": case.name, "velocity": middle["velocity"], "e_ref": middle["e"],
                    "points": restitution.time_step_study(law, case.R, case.mass(), middle["velocity"])}
        except (RuntimeError, ValueError) as e:
            result["cases"].append({"case": case.name, "error": str(e)})
    if not cases:
        m = NO_FEM_MATERIAL
        law = library.law(law_id, m["E"], m["nu"], m["sigma_y"])
        mass = m["density"] * 4 / 3 * math.pi * m["R"] ** 3
        velocities = np.geomspace(0.05, 20.0, 24)
        key = "benchmark material (no FEM data)"
        curves[key] = (velocities, restitution.velocity_curve(law, m["R"], mass, velocities))
        points = restitution.time_step_study(law, m["R"], mass, 1.0)
        if points:
            result["time_step_by_case"][key] = {"case": key, "velocity": 1.0, "e_ref": points[-1][1],
                                                "points": points}
    # The markdown's time-step table: the first holdout case if any, else the first case.
    studies = result["time_step_by_case"]
    holdout = [c.name for c in cases if c.role == "holdout" and c.name in studies]
    pick = holdout[0] if holdout else next(iter(studies), None)
    result["time_step"] = studies.get(pick) if cases else None
    # The held-out cases cut at the fitted range (the largest maximum of a fit case): where a held-out case runs
    # further than any fit case, its last cycle is an extrapolation in delta/delta_y, reported apart.
    limit = fem_cases.fitted_range(cases)
    result["in_range"] = {"cases": [], "restitution": {}, "limit": limit}
    for case in cases:
        if case.role != "holdout" or limit is None:
            continue
        part = case.truncated(limit)
        try:
            law = library.law(law_id, part.E, part.nu, part.sigma_y)
            result["in_range"]["cases"].append(force_errors.force_errors(law, part))
            result["in_range"]["restitution"][part.name] = restitution.law_against_events(
                law, part, restitution.fem_events(part))
        except (RuntimeError, ValueError) as e:
            result["in_range"]["cases"].append({"case": part.name, "error": str(e)})
    return result, curves


def main(argv=None):
    args = parse_args(argv)
    laws_json, effects_json = args.laws_json, args.effects_json
    if not args.no_bench and not (laws_json and effects_json):
        if not args.no_build:
            build(args)
        if not laws_json:
            laws_json = run_benchmark(args, "epc_bench_laws", args.sizes, args.repetitions, args.min_time)
        if not effects_json:
            effects_json = run_benchmark(args, "epc_bench_effects", str(args.effects_size), args.effects_repetitions,
                                         args.effects_min_time)

    library = epc_ctypes.Library(args.library or epc_ctypes.find_library(args.build))
    catalogue = library.catalogue()
    laws = [name for _, name, _ in catalogue]
    cases, problems = fem_cases.load_cases(args.fem_dir) if os.path.isdir(args.fem_dir) else ([], [])
    if not cases:
        log(f"{report.NO_FEM}: no readable CSV in {args.fem_dir}")
    accuracy, curves = {}, {}
    for law_id, name, _ in catalogue:
        log(f"accuracy of {name} on {len(cases)} FEM cases")
        accuracy[name], curves[name] = law_accuracy(library, law_id, name, cases)

    laws_cost = cost.load(laws_json) if laws_json and not args.no_bench else None
    effects_cost = cost.load(effects_json) if effects_json and not args.no_bench else None
    settings = {"version": library.version(), "library": os.path.relpath(library.path, REPO),
                "fem_dir": os.path.relpath(args.fem_dir, REPO), "repetitions": args.repetitions,
                "min_time": args.min_time, "reference_size": args.reference_size,
                "effects_repetitions": args.effects_repetitions, "effects_min_time": args.effects_min_time}
    log("sticking/bouncing map of the laws with adhesion")
    stick = sticking.sticking_map(library, catalogue)
    md, _, _, readme_text = report.write(args.out, laws, accuracy, cases, problems, laws_cost, effects_cost, settings,
                                         curves, stick)
    log(f"wrote {md}, accuracy_vs_cost.png, restitution.png, sticking.png")
    pairs = fem_cases.load_cases(args.pairs_dir)[0] if os.path.isdir(args.pairs_dir) else []
    pairs = [c for c in pairs if c.kind == "pair"]
    log(f"the peers' mixing on {len(pairs)} pair FEM cases")
    with open(md, "a") as f:
        f.write("\n" + "\n".join(pair_mixing.markdown(pair_mixing.table(library, pairs), pairs)))
    dem_text = None
    dem_binary = None if args.no_dem else dem_summary.find_binary(args.build)
    if dem_binary:
        log(f"running {os.path.relpath(dem_binary, REPO)} for the DEM figures")
        dem_rows, dem_passed = dem_summary.run(dem_binary)
        with open(md, "a") as f:
            f.write("\n" + "\n".join(dem_summary.markdown(dem_rows, dem_passed)))
        dem_text = dem_summary.paragraph(dem_rows, dem_passed) if dem_rows else None
    elif not args.no_dem:
        log(f"no tests/dem/epc_dem_tests below {args.build}: DEM figures not updated")
    if readme_text and not args.no_readme and not args.quick:
        if readme_summary.update(args.readme, readme_text):
            log(f"updated the accuracy-versus-cost table in {args.readme}")
        else:
            log(f"{args.readme} has no {readme_summary.BEGIN!r} marker: not updated")
    if dem_text and not args.no_readme and not args.quick:
        if dem_summary.update(args.readme, dem_text):
            log(f"updated the DEM figures in {args.readme}")
        else:
            log(f"{args.readme} has no {dem_summary.BEGIN!r} marker: DEM figures not updated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
