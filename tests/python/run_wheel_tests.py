#!/usr/bin/python3
"""The ctest `python_wheel`: build the epcontact wheel offline, install it into a fresh venv, and run the pytest
suite against the installed package from outside the source tree.

  1. copy python/ into the work directory (pip builds in the tree it is given: the source tree stays clean)
  2. pip wheel --no-build-isolation --no-deps (Debian's setuptools, wheel, pybind11; no network), linking the
     libepcontact.a of this CMake build (--static-library) or, without it, letting setup.py build one with CMake
  3. python -m venv --system-site-packages (numpy, pytest, hypothesis, matplotlib come from Debian)
  4. pip install --no-index --no-deps the wheel
  5. cd to an empty directory and run pytest on tests/python with the installed package
Extra arguments after `--` go to pytest.
"""
from __future__ import annotations

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
NEEDED = {"numpy": "python3-numpy", "pytest": "python3-pytest", "hypothesis": "python3-hypothesis",
          "matplotlib": "python3-matplotlib", "pybind11": "python3-pybind11 pybind11-dev",
          "setuptools": "python3-setuptools", "wheel": "python3-wheel", "pip": "python3-pip", "ensurepip": "python3-venv"}


def step(title: str, command, **kwargs) -> None:
    print(f"\n== {title}\n$ {' '.join(map(str, command))}", flush=True)
    start = time.monotonic()
    result = subprocess.run([str(c) for c in command], **kwargs)
    print(f"== {title}: exit {result.returncode} after {time.monotonic() - start:.1f} s", flush=True)
    if result.returncode != 0:
        sys.exit(result.returncode)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--source-root", type=Path, default=HERE.parent.parent)
    parser.add_argument("--work-dir", type=Path, required=True)
    parser.add_argument("--static-library", help="libepcontact.a to link (default: setup.py builds it)")
    parser.add_argument("--c-library", help="libepcontact.so: the ctypes reference of the tests")
    parser.add_argument("--cli", help="the C++ epcontact binary: the CLI reference of the tests")
    parser.add_argument("pytest_args", nargs="*")
    args = parser.parse_args()
    root, work = args.source_root.resolve(), args.work_dir.resolve()

    missing = []
    for module, package in NEEDED.items():
        if subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True).returncode != 0:
            missing.append(package)
    if missing:
        print(f"python_wheel: {sys.executable} lacks modules; install the Debian packages: {' '.join(missing)}")
        return 1

    if work.exists():
        shutil.rmtree(work)
    source, dist, venv, run_dir = work / "python", work / "dist", work / "venv", work / "run"
    shutil.copytree(root / "python", source, ignore=shutil.ignore_patterns(
        "build", "dist", "*.egg-info", "_bin", "__pycache__", "*.so"))
    run_dir.mkdir()

    env = dict(os.environ, EPC_SOURCE_ROOT=str(root), PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               PYTHONDONTWRITEBYTECODE="1")
    if args.static_library:
        env["EPC_STATIC_LIBRARY"] = args.static_library
    step("build the wheel", [sys.executable, "-m", "pip", "wheel", "--no-build-isolation", "--no-deps", "-w", dist,
                             source], env=env, cwd=work)
    wheels = glob.glob(str(dist / "epcontact-*.whl"))
    if len(wheels) != 1:
        print(f"python_wheel: expected one wheel in {dist}, found {wheels}")
        return 1
    step("make a fresh venv", [sys.executable, "-m", "venv", "--system-site-packages", venv], env=env)
    python = venv / "bin" / "python"
    step("install the wheel", [python, "-m", "pip", "install", "--no-index", "--no-deps", wheels[0]], env=env)

    test_env = dict(env, MPLBACKEND="Agg", EPC_REQUIRE_REFERENCE="1")
    if args.c_library:
        test_env["EPC_C_LIBRARY"] = args.c_library
    if args.cli:
        test_env["EPC_CLI"] = args.cli
    else:
        test_env.pop("EPC_REQUIRE_REFERENCE")  # no C++ CLI in this build (EPC_BUILD_CLI=OFF): skip those tests
    test_env.pop("PYTHONPATH", None)
    print(f"\n== pytest from {run_dir} (outside the source tree)", flush=True)
    # Echo pytest's output and check that its summary says "N passed": a run that collected nothing, or died
    # before the summary, must not count as a success.
    pytest = subprocess.Popen([str(python), "-m", "pytest", "-c", str(HERE / "pytest.ini"), "--rootdir", str(HERE),
                               str(HERE), *args.pytest_args], env=test_env, cwd=run_dir, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
    summary = ""
    for line in pytest.stdout:
        sys.stdout.write(line)
        if re.search(r"\b\d+ passed\b", line):
            summary = line
    code = pytest.wait()
    if code == 0 and not summary:
        print("python_wheel: pytest printed no 'N passed' summary")
        return 1
    return code


if __name__ == "__main__":
    sys.exit(main())
