"""The installed package: version, self-containment, exports, stubs, reprs."""
from __future__ import annotations

import ast
import ctypes
import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import epcontact as ec
from epcontact import _core
from conftest import STEEL, MCC


def test_version_is_the_c_library_version(clib):
    assert ec.__version__ == clib.version_string()
    assert ec.__version__ == importlib.metadata.version("epcontact")
    assert ec.abi_version == clib.lib.epc_abi_version()
    major, minor, patch = (int(x) for x in ec.__version__.split("."))
    assert _core.version_number() == major * 10000 + minor * 100 + patch == _core.HEADER_VERSION_NUMBER


def test_version_matches_the_header_in_the_source_tree():
    root = os.environ.get("EPC_SOURCE_ROOT")
    if not root:
        pytest.skip("EPC_SOURCE_ROOT not set")
    text = (Path(root) / "capi/include/epcontact/epcontact.h").read_text()
    parts = [re.search(rf"#define EPC_VERSION_{p} (\d+)", text).group(1) for p in ("MAJOR", "MINOR", "PATCH")]
    assert ec.__version__ == ".".join(parts)


def test_imported_from_the_installed_wheel_not_the_source_tree():
    package = Path(ec.__file__).resolve().parent
    root = os.environ.get("EPC_SOURCE_ROOT")
    if root:
        sources = Path(root).resolve() / "python"
        assert sources not in package.parents, f"epcontact imported from the source tree: {package}"
    assert Path(sys.prefix).resolve() in package.parents or "site-packages" in package.parts


def test_extension_exports_only_its_init_function():
    # The C API is linked in statically and kept private (python/ext/core.map): no epc_* symbol leaks, so a
    # libepcontact.so loaded by a host process can never interpose on the extension's copy.
    lib = ctypes.CDLL(_core.__file__)
    assert hasattr(lib, "PyInit__core")
    for name in ("epc_law_create", "epc_batch_update", "epc_version_string"):
        assert not hasattr(lib, name), name


def _needed(path: Path):
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.skip("readelf not available")
    out = subprocess.run([readelf, "-d", str(path)], capture_output=True, text=True, check=True).stdout
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)


def test_wheel_is_self_contained():
    package = Path(ec.__file__).resolve().parent
    binaries = [Path(_core.__file__), package / "_bin" / "epcontact"]
    for binary in binaries:
        needed = _needed(binary)
        assert needed, binary
        assert not any("epcontact" in lib for lib in needed), (binary, needed)
    assert os.access(binaries[1], os.X_OK), "the bundled CLI lost its executable bit"
    assert not list(package.rglob("libepcontact*")), "no separate C library should be shipped"


def test_typing_files_are_installed_and_match_the_extension():
    package = Path(ec.__file__).resolve().parent
    assert (package / "py.typed").is_file()
    stub = ast.parse((package / "_core.pyi").read_text())
    names = set()
    for node in stub.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    public = {n for n in dir(_core) if not n.startswith("_")}
    assert names == public


def test_law_repr_shows_law_and_parameters_and_round_trips():
    law = ec.Law("thornton", STEEL)
    assert repr(law) == ("Law('thornton', Material(youngs_modulus=2.1e+11, poisson_ratio=0.3, yield_stress=1e+09), "
                         "second_body='flat')")
    pair = ec.Law("thornton", STEEL, MCC, yield_pressure_factor=1.6)
    text = repr(pair)
    assert "second_body='sphere'" in text and "yield_stress=6e+07" in text and "yield_pressure_factor=1.6" in text
    for each in (law, pair, ec.Law("hertz", MCC, second_body="sphere")):
        again = eval(repr(each), {"Law": ec.Law, "Material": ec.Material})
        assert repr(again) == repr(each)
        assert again.scales(1e-3) == each.scales(1e-3)


def test_contact_repr_shows_branch_and_state():
    law = ec.Law("thornton", STEEL)
    contact = ec.Contact(law, 5e-3)
    contact.update(3 * law.scales(5e-3).yield_overlap)
    text = repr(contact)
    assert text.startswith("<Contact thornton effective_radius=0.005")
    assert "branch=PLASTIC" in text and "max_overlap_m=" in text and "max_force_N=" in text


def test_public_names():
    for name in ec.__all__:
        assert hasattr(ec, name), name
