"""How the epcontact wheel is built (metadata lives in pyproject.toml).

The wheel is self-contained: it holds no libepcontact.so.
  - epcontact._core (pybind11, ext/*.cpp) is linked against the static C library libepcontact.a. That archive is
    position-independent (the project sets CMAKE_POSITION_INDEPENDENT_CODE), and the extension's version script
    (ext/core.map) exports nothing but PyInit__core, so the C API inside stays private to the extension.
  - epcontact/_bin/epcontact is the project's own command-line tool, compiled from capi/cli/*.cpp and linked
    against the same archive; `python -m epcontact` runs it, so the Python CLI and the C++ CLI are one program.

Where libepcontact.a comes from:
  - EPC_STATIC_LIBRARY=/path/to/libepcontact.a: an archive an existing CMake build made (the ctest does this), or
  - otherwise CMake builds the target epcontact_static from the source tree into the setuptools build directory,
    so sources, flags and dependencies of the C library are defined in one place, the project's CMakeLists.txt.
EPC_SOURCE_ROOT points at the project root when this directory is built from a copy (default: the parent).
"""
import os
import re
import shutil
import subprocess
from pathlib import Path

from pybind11.setup_helpers import ParallelCompile, Pybind11Extension
from setuptools import setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
ROOT = Path(os.environ.get("EPC_SOURCE_ROOT", HERE.parent)).resolve()
HEADER = ROOT / "capi" / "include" / "epcontact" / "epcontact.h"

# Compile the binding and CLI sources in parallel (EPC_BUILD_JOBS, default: all cores).
ParallelCompile("EPC_BUILD_JOBS").install()


def header_version() -> str:
    """The version is the C library's, defined once in epcontact.h."""
    if not HEADER.is_file():
        raise SystemExit(f"epcontact: {HEADER} not found; set EPC_SOURCE_ROOT to the project root")
    text = HEADER.read_text()
    return ".".join(re.search(rf"#define EPC_VERSION_{part} (\d+)", text).group(1) for part in ("MAJOR", "MINOR", "PATCH"))


class BuildExt(build_ext):
    """build_ext that first gets libepcontact.a, links it in, then builds the bundled CLI."""

    def build_extensions(self):
        archive = self.static_library()
        for ext in self.extensions:
            ext.extra_objects = [str(archive)]
        super().build_extensions()
        self.build_cli(archive)

    def static_library(self) -> Path:
        given = os.environ.get("EPC_STATIC_LIBRARY")
        if given:
            path = Path(given).resolve()
            if not path.is_file():
                raise SystemExit(f"epcontact: EPC_STATIC_LIBRARY={given} does not exist")
            return path
        cmake = shutil.which("cmake")
        if cmake is None:
            raise SystemExit("epcontact: cmake is needed to build libepcontact.a (or set EPC_STATIC_LIBRARY)")
        build_dir = Path(self.build_temp).resolve() / "cmake"
        lib_dir = build_dir / "lib"
        subprocess.check_call([
            cmake, "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
            "-DEPC_BUILD_TESTS=OFF", "-DEPC_BUILD_CLI=OFF", "-DEPC_BUILD_FORTRAN=OFF", "-DEPC_BUILD_EXAMPLES=OFF",
            f"-DCMAKE_ARCHIVE_OUTPUT_DIRECTORY={lib_dir}",
        ])
        jobs = os.environ.get("EPC_BUILD_JOBS") or str(os.cpu_count() or 1)
        subprocess.check_call([cmake, "--build", str(build_dir), "--target", "epcontact_static", "--parallel", jobs])
        return lib_dir / "libepcontact.a"

    def build_cli(self, archive: Path) -> None:
        sources = sorted(str(p) for p in (ROOT / "capi" / "cli").glob("*.cpp"))
        objects = self.compiler.compile(
            sources, output_dir=os.path.join(self.build_temp, "cli"), include_dirs=[str(ROOT / "capi" / "include")],
            macros=[("EPC_STATIC", None), ("NDEBUG", None)], extra_postargs=["-std=c++17", "-O2", "-g0"])
        package_dir = HERE / "src" / "epcontact" if self.inplace else Path(self.build_lib) / "epcontact"
        self.compiler.link_executable(objects + [str(archive)], "epcontact", output_dir=str(package_dir / "_bin"),
                                      target_lang="c++")


extension = Pybind11Extension(
    "epcontact._core",
    sorted(str(p.relative_to(HERE)) for p in (HERE / "ext").glob("*.cpp")),
    include_dirs=[str(ROOT / "capi" / "include")],
    define_macros=[("EPC_STATIC", None)],
    extra_link_args=[f"-Wl,--version-script={HERE / 'ext' / 'core.map'}"],
    depends=[str(HEADER), str(HERE / "ext" / "core.hpp"), str(HERE / "ext" / "core.map")],
    cxx_std=17,
)

setup(version=header_version(), ext_modules=[extension], cmdclass={"build_ext": BuildExt})
