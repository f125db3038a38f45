"""`python -m epcontact` is the epcontact command-line tool: the same output, errors and exit codes as the C++
binary of the CMake build, and CSV numbers equal to the binding's."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

import epcontact as ec
from epcontact.__main__ import executable, main
from epcontact.plot import force_overlap_curve

STEEL_FLAGS = ["--youngs-modulus", "210e9", "--poisson-ratio", "0.3", "--yield-stress", "1e9", "--radius", "5e-3"]

COMMANDS = [
    ["laws"],
    ["curve", *STEEL_FLAGS, "--path", "0,10dy,4dy,20dy,0", "--points-per-segment", "20"],
    ["curve", "--law", "hertz", *STEEL_FLAGS, "--path", "0,1e-5,2e-6"],
    ["curve", *STEEL_FLAGS, "--second-body", "sphere", "--radius2", "2e-3", "--youngs-modulus2", "8e9",
     "--poisson-ratio2", "0.25", "--yield-stress2", "6e7", "--path", "0,30dy,0", "--points-per-segment", "5"],
    ["restitution", *STEEL_FLAGS, "--density", "7850", "--velocities", "0.01,0.1,1,5"],
    ["restitution", *STEEL_FLAGS, "--density", "7850", "--velocities", "2", "--time-step", "1e-8",
     "--second-body", "sphere"],
    # errors: the library's message on stderr, exit code 2; flag errors: CLI11's exit codes
    ["curve", "--youngs-modulus", "-1", "--poisson-ratio", "0.3", "--yield-stress", "1e9", "--radius", "5e-3",
     "--path", "0,1e-6"],
    ["curve", *STEEL_FLAGS, "--law", "nope", "--path", "0,1e-6"],
    ["curve", *STEEL_FLAGS, "--path", "0,1e-6,abc"],
    ["curve", *STEEL_FLAGS, "--path", "0,2"],
    ["restitution", *STEEL_FLAGS, "--density", "-3", "--velocities", "1"],
    ["restitution", *STEEL_FLAGS, "--density", "7850", "--velocities", "0"],
    ["curve", *STEEL_FLAGS],
    ["frobnicate"],
    [],
    ["--help"],
    ["curve", "--help"],
    ["--version"],
]


def run_module(args):
    return subprocess.run([sys.executable, "-m", "epcontact", *args], capture_output=True, text=True, timeout=120)


def run_reference(cli, args):
    return subprocess.run(["epcontact", *args], executable=str(cli), capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("args", COMMANDS, ids=[" ".join(c)[:60] or "no-args" for c in COMMANDS])
def test_same_as_the_cpp_cli(reference_cli, args):
    got, want = run_module(args), run_reference(reference_cli, args)
    assert (got.returncode, got.stdout, got.stderr) == (want.returncode, want.stdout, want.stderr)


def test_exit_codes_and_messages():
    ok = run_module(["laws"])
    assert ok.returncode == 0 and ok.stdout.splitlines()[0] == "name,state_doubles,evaluation,source"
    assert [line.split(",")[0] for line in ok.stdout.splitlines()[1:]] == list(ec.law_names())
    bad = run_module(COMMANDS[6])
    assert bad.returncode == 2 and bad.stdout == ""
    assert bad.stderr.strip() == "epcontact: law: material1.youngs_modulus = -1: must be finite and > 0"
    assert run_module(["--version"]).stdout.strip() == ec.__version__
    assert run_module([]).returncode != 0


def _csv(text):
    lines = text.strip().splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def test_curve_numbers_equal_the_binding():
    out = run_module(COMMANDS[1])
    header, rows = _csv(out.stdout)
    assert header == ["overlap_m", "force_N", "branch"]
    law = ec.Law("thornton", ec.Material(210e9, 0.3, 1e9))
    curve = force_overlap_curve(law, 5e-3, [0, 10, 4, 20, 0], unit="dy", points_per_segment=20)
    # %.17g round-trips, so float(text) recovers the CLI's double exactly.
    assert np.array_equal([float(r[0]) for r in rows], curve.overlap)
    assert np.array_equal([float(r[1]) for r in rows], curve.force)
    assert [r[2] for r in rows] == curve.branch
    assert {"elastic", "plastic", "unloading", "reloading", "separated"} == set(curve.branch)


def test_restitution_numbers_equal_the_binding():
    out = run_module(COMMANDS[4])
    header, rows = _csv(out.stdout)
    assert header == ["impact_velocity_m_s", "restitution", "max_overlap_m", "max_force_N", "contact_time_s"]
    law = ec.Law("thornton", ec.Material(210e9, 0.3, 1e9))
    mass = 7850 * 4.0 / 3.0 * math.pi * math.pow(5e-3, 3)  # as the CLI computes it
    for row in rows:
        r = law.normal_impact(5e-3, mass, float(row[0]))
        assert [float(x) for x in row[1:]] == [r.restitution, r.max_overlap, r.max_force, r.contact_time]


def test_main_function_returns_the_exit_code(capfd):
    assert main(["laws"]) == 0
    assert "thornton" in capfd.readouterr().out
    assert main(["curve", "--path", "0,1"]) != 0
    assert executable().is_file()
