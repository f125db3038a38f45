"""Runs the epcontact LAMMPS driver (or the stock lmp) on an input file and reads its thermo table.

Environment (set by CMake for ctest): EPC_LMP_DRIVER (lmp_epcontact), EPC_LIBRARY (libepcontact.so, the C ABI used
as the reference), EPC_LAMMPS_INPUTS (examples/lammps/inputs), EPC_LAMMPS_PLUGIN (libepcontact_lammps.so),
MPIEXEC (mpirun).
"""
import ctypes
import os
import subprocess
from pathlib import Path

DRIVER = os.environ.get("EPC_LMP_DRIVER", "")
INPUTS = Path(os.environ.get("EPC_LAMMPS_INPUTS", Path(__file__).resolve().parents[2] / "examples/lammps/inputs"))
MPIEXEC = os.environ.get("MPIEXEC", "mpirun")


def mpi_prefix(ranks):
    """mpirun for `ranks` ranks; as root OpenMPI needs --allow-run-as-root, and more ranks than cores
    --oversubscribe (harmless otherwise). On a shared 2-core machine, ranks pinned to cores and spinning while they
    wait for messages lose most of their time to the other jobs (measured 181 s instead of 11 s for settle.in):
    --bind-to none and mpi_yield_when_idle let them give the core back while waiting."""
    if ranks <= 1:
        return []
    prefix = [MPIEXEC, "-n", str(ranks), "--oversubscribe", "--bind-to", "none", "--mca", "mpi_yield_when_idle", "1"]
    if os.geteuid() == 0:
        prefix.insert(1, "--allow-run-as-root")
    return prefix


def preamble(newton="off"):
    """The lines a small test input starts with: SI units, spheres, a box without periodic images, ghost
    velocities."""
    return ("units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
            f"newton {newton}\ncomm_modify vel yes\n")


def run(input_name, workdir, variables=None, ranks=1, executable=None, timeout=600, check=True):
    """Runs an input (a name in INPUTS, or a path) in workdir; returns (screen text, completed process)."""
    exe = executable or DRIVER
    Path(workdir).mkdir(parents=True, exist_ok=True)
    assert exe, "EPC_LMP_DRIVER not set"
    cmd = mpi_prefix(ranks) + [exe, "-in", str(input_name if Path(input_name).is_absolute() else INPUTS / input_name), "-log", "none", "-screen", "screen.txt",
                               "-echo", "none"]
    for name, value in (variables or {}).items():
        cmd += ["-var", name, str(value)]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    proc = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True, timeout=timeout)
    screen_path = Path(workdir) / "screen.txt"
    screen = screen_path.read_text() if screen_path.exists() else ""
    if check and proc.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{screen[-3000:]}\n{proc.stderr[-3000:]}")
    return screen, proc


def thermo_tables(screen):
    """Every thermo table of the screen output, as a list of dicts column -> list of floats."""
    tables, header, rows = [], None, []
    for line in screen.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            header, rows = words, []
            continue
        if header and line.startswith("Loop time"):
            tables.append({name: [r[k] for r in rows] for k, name in enumerate(header)})
            header = None
            continue
        if header and len(words) == len(header):
            try:
                rows.append([float(w) for w in words])
            except ValueError:
                pass
    return tables


def pair_time(screen):
    """Seconds in the Pair section of the last timing breakdown (avg over ranks)."""
    value = None
    for line in screen.splitlines():
        if line.startswith("Pair  ") or line.startswith("Pair |"):
            value = float(line.split("|")[2])
    return value


class Abi:
    """The epcontact C ABI through ctypes: the reference for the LAMMPS results."""

    class Material(ctypes.Structure):
        _fields_ = [("youngs_modulus", ctypes.c_double), ("poisson_ratio", ctypes.c_double),
                    ("yield_stress", ctypes.c_double)]

    class LawConfig(ctypes.Structure):
        pass

    class ImpactResult(ctypes.Structure):
        _fields_ = [("struct_size", ctypes.c_int64), ("restitution", ctypes.c_double),
                    ("max_overlap", ctypes.c_double), ("max_force", ctypes.c_double),
                    ("contact_time", ctypes.c_double), ("time_step", ctypes.c_double), ("steps", ctypes.c_int64)]

    LawConfig._fields_ = [("struct_size", ctypes.c_int64), ("law", ctypes.c_int32), ("second_body", ctypes.c_int32),
                          ("material1", Material), ("material2", Material), ("yield_pressure_factor", ctypes.c_double),
                          ("parameter_count", ctypes.c_int32), ("effects", ctypes.c_int32),
                          ("parameters", ctypes.c_double * 8), ("restitution", ctypes.c_double),
                          ("friction_coefficient", ctypes.c_double), ("rolling_friction", ctypes.c_double),
                          ("rolling_model", ctypes.c_int32), ("limit_damping", ctypes.c_int32)]

    def __init__(self, path=None):
        self.lib = ctypes.CDLL(path or os.environ["EPC_LIBRARY"])
        self.lib.epc_last_error.restype = ctypes.c_char_p

    def check(self, status):
        if status != 0:
            raise RuntimeError(self.lib.epc_last_error().decode())

    def law(self, name, e, nu, sy, second_body=1, effects=0, restitution=1.0, friction=0.0):
        cfg = self.LawConfig()
        self.check(self.lib.epc_law_config_init(ctypes.byref(cfg)))
        law_id = ctypes.c_int32()
        self.check(self.lib.epc_law_from_name(name.encode(), ctypes.byref(law_id)))
        cfg.law = law_id.value
        cfg.second_body = second_body
        cfg.material1 = self.Material(e, nu, sy)
        cfg.material2 = self.Material(e, nu, sy)
        cfg.effects = effects
        cfg.restitution = restitution
        cfg.friction_coefficient = friction
        handle = ctypes.c_void_p()
        self.check(self.lib.epc_law_create(ctypes.byref(cfg), ctypes.byref(handle)))
        return handle

    def normal_impact(self, law, radius, mass, velocity, dt):
        res = self.ImpactResult()
        res.struct_size = ctypes.sizeof(res)
        self.lib.epc_normal_impact.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_double,
                                               ctypes.c_double, ctypes.POINTER(self.ImpactResult)]
        self.check(self.lib.epc_normal_impact(law, radius, mass, velocity, dt, ctypes.byref(res)))
        return res

    def destroy(self, law):
        self.lib.epc_law_destroy(ctypes.byref(law))
