"""Shared fixtures of the binding tests.

Environment (set by run_wheel_tests.py / the ctest):
  EPC_C_LIBRARY   libepcontact.so of the CMake build: the ctypes reference (c_reference.py)
  EPC_CLI         the C++ `epcontact` binary of the CMake build: the CLI reference
  EPC_SOURCE_ROOT the project's source tree, to check that the package is *not* imported from it
  EPC_REQUIRE_REFERENCE=1 turns a missing reference into a failure instead of a skip
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

import epcontact as ec
from c_reference import CError, CLibrary

# Reproducible in CI: the same examples on every run, no example database written anywhere.
settings.register_profile("ci", derandomize=True, deadline=None, database=None, max_examples=60,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")

#: Every law in the catalogue: tests parametrised over it cover a new law without being edited.
LAW_NAMES = [info.name for info in ec.laws()]

STEEL = ec.Material(210e9, 0.30, 1.0e9)
MCC = ec.Material(8e9, 0.30, 60e6)
RADIUS = 5e-3


def require_reference() -> bool:
    return os.environ.get("EPC_REQUIRE_REFERENCE") == "1"


def missing(what: str):
    if require_reference():
        pytest.fail(f"{what} is required (EPC_REQUIRE_REFERENCE=1) but not available")
    pytest.skip(f"{what} not available")


@pytest.fixture(scope="session")
def clib() -> CLibrary:
    path = os.environ.get("EPC_C_LIBRARY")
    if not path or not Path(path).is_file():
        missing("EPC_C_LIBRARY (libepcontact.so of the CMake build)")
    return CLibrary(path)


@pytest.fixture(scope="session")
def reference_cli() -> Path:
    path = os.environ.get("EPC_CLI")
    if not path or not Path(path).is_file():
        missing("EPC_CLI (the C++ epcontact binary)")
    return Path(path)


@pytest.fixture(params=LAW_NAMES)
def law_name(request) -> str:
    return request.param


def make_law(name: str, material: ec.Material = STEEL, **kwargs) -> ec.Law:
    return ec.Law(name, material, **kwargs)


def yield_overlap(law: ec.Law, radius: float = RADIUS) -> float:
    """δ_y of the law, or a tenth of its range for laws that never yield (a scale for test paths)."""
    s = law.scales(radius)
    return s.yield_overlap if s.yield_overlap > 0 else 1e-3 * radius


def hertz_modulus(m1: ec.Material, m2: ec.Material | None = None) -> float:
    """E* from 1/E* = (1−ν1²)/E1 + (1−ν2²)/E2 (docs/physics.md "Conventions"); a rigid flat adds nothing."""
    c = (1 - m1.poisson_ratio ** 2) / m1.youngs_modulus
    if m2 is not None:
        c += (1 - m2.poisson_ratio ** 2) / m2.youngs_modulus
    return 1.0 / c


def default_yield_pressure(m: ec.Material) -> float:
    """p_y = 1.295 exp(0.736 ν) σ_y, the project default (docs/physics.md "Yield")."""
    return 1.295 * math.exp(0.736 * m.poisson_ratio) * m.yield_stress


EXPECTED_CLASS = {
    -1: ec.NullPointer, -2: ec.StructSize, -3: ec.InvalidArgument, -4: ec.UnknownLaw, -5: ec.OverlapRange,
    -6: ec.InvalidState, -7: ec.AbiVersion, -8: ec.Unsupported, -9: ec.Capacity, -10: ec.OutOfMemory,
    -11: ec.NoConvergence, -99: ec.InternalError,
}


def same_error(binding_call, c_call):
    """Runs both; asserts the binding raised the class of the C status with exactly the C message."""
    with pytest.raises(CError) as c_info:
        c_call()
    with pytest.raises(ec.EpcError) as py_info:
        binding_call()
    c_err, py_err = c_info.value, py_info.value
    assert type(py_err) is EXPECTED_CLASS[c_err.status]
    assert py_err.status == c_err.status
    assert str(py_err) == c_err.message
    assert py_err.status_name.startswith(ec._core.status_string(c_err.status).split(":")[0])
    return py_err


def bits(a) -> np.ndarray:
    """The raw bits of a float array: equality of bits is bit-identity (also -0.0 vs 0.0 and NaN payloads)."""
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


# The laws whose fits the vector batch kernel computes with its own exp, log and pow (docs/architecture.md, "The
# vector batch kernel"): there the batch is within a bound of the handle, measured on each contact's largest
# magnitude so far (near the opening point the force tends to zero, its few-ulp difference does not) — 1e-14 for the
# force; 1e-12 for the stiffness and 1e-13 for the contact radius, whose sensitivity to the residual overlap grows
# there (tests/support/vector_bound.hpp); bit for bit for the other laws, and for these on the scalar kernel.
VECTOR_MATH = {"jackson_green", "kogut_etsion"}
VECTOR_BOUND = {"force": 1e-14, "stiffness": 1e-12, "contact_radius": 1e-13}


def batch_agrees(got, want, scale, bound):
    """Bit for bit (bound None), or |got - want| <= bound * max(|want|, scale) element by element."""
    if bound is None:
        return np.array_equal(bits(got), bits(want))
    got, want = np.asarray(got, dtype=np.float64), np.asarray(want, dtype=np.float64)
    return bool(np.all(np.abs(got - want) <= bound * np.maximum(np.abs(want), scale)))
