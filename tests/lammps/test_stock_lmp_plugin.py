"""The epcontact styles inside Debian's stock `lmp` (no driver, no rebuild): the input includes
examples/lammps/epcontact_plugin.lmp, whose `python` command loads libepcontact_lammps.so with ctypes and registers
the styles. Reference: LAMMPS's own pair_style granular hertz/material in the same executable."""
import os
import shutil
from pathlib import Path

import pytest

from lammps_run import INPUTS, run, thermo_tables

STOCK_LMP = os.environ.get("EPC_STOCK_LMP") or shutil.which("lmp")
PLUGIN = os.environ.get("EPC_LAMMPS_PLUGIN", "")
PLUGIN_INPUT = INPUTS.parent / "epcontact_plugin.lmp"

pytestmark = pytest.mark.skipif(not STOCK_LMP or not PLUGIN, reason="stock lmp or plugin not available")


def two_spheres(tmp_path, model, ranks=1):
    tmp_path.mkdir(parents=True, exist_ok=True)
    wrapper = tmp_path / "in.lmp"
    wrapper.write_text(f"include {PLUGIN_INPUT}\ninclude {INPUTS / 'two_spheres.in'}\n")
    screen, _ = run(wrapper, tmp_path, {"epcontact_plugin": PLUGIN, "model": model}, executable=STOCK_LMP,
                    ranks=ranks)
    t = thermo_tables(screen)[-1]
    return max(t["v_fx2"]), t["v_vx2"][-1] - t["v_vx1"][-1]


def test_stock_lmp_runs_epcontact_like_granular_hertz(tmp_path):
    ours = two_spheres(tmp_path / "ours", "epcontact")
    theirs = two_spheres(tmp_path / "theirs", "granular")
    assert ours[0] == pytest.approx(theirs[0], rel=1e-12)
    assert ours[1] == pytest.approx(theirs[1], rel=1e-12)


def test_stock_lmp_plugin_under_mpi(tmp_path):
    # Each rank's embedded Python loads the plugin into its own process.
    ours = two_spheres(tmp_path / "ours", "epcontact", ranks=2)
    theirs = two_spheres(tmp_path / "theirs", "granular", ranks=2)
    assert ours[0] == pytest.approx(theirs[0], rel=1e-12)
