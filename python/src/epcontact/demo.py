"""demo(out_dir): force–overlap and restitution figures for two representative materials.

The material values are representative, not measurements; they set the scale of the pictures only.
  - steel: E = 210 GPa, ν = 0.30, ρ = 7850 kg/m³ are the usual handbook values for carbon and low-alloy steels;
    σ_y = 1.0 GPa is a high-strength (quenched and tempered, e.g. AISI 4340-like) steel. R = 5 mm.
  - microcrystalline cellulose (MCC, pharmaceutical excipient): E = 8 GPa and ν = 0.30 are representative of the
    solid fraction (reported Young's moduli of MCC at zero porosity lie around 7–10 GPa); σ_y = 60 MPa is of the
    order of the mean yield pressures that Heckel analyses report for MCC (roughly 50–100 MPa; a representative
    value, not a fitted one); true density 1560 kg/m³; R = 50 µm (a typical granule radius).
Both impact a rigid flat (m* = m of the sphere), with the project's default yield pressure p_y = A_y(ν) σ_y.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Dict, List, NamedTuple, Union

import numpy as np

from .law import Law, Material

__all__ = ["DemoMaterial", "DEMO_MATERIALS", "demo"]


class DemoMaterial(NamedTuple):
    title: str
    material: Material
    radius: float   # m
    density: float  # kg/m³


DEMO_MATERIALS: Dict[str, DemoMaterial] = {
    "steel": DemoMaterial("steel-like (E 210 GPa, ν 0.3, σ_y 1 GPa), R = 5 mm", Material(210e9, 0.30, 1.0e9),
                          5e-3, 7850.0),
    "mcc": DemoMaterial("MCC-like (E 8 GPa, ν 0.3, σ_y 60 MPa), R = 50 µm", Material(8e9, 0.30, 60e6),
                        50e-6, 1560.0),
}

#: Load to 10 δ_y, unload to 4 δ_y, reload past the old maximum to 20 δ_y, unload to separation.
DEMO_PATH = (0.0, 10.0, 4.0, 20.0, 0.0)
DEMO_VELOCITIES = np.logspace(-2, 1, 31)  # m/s; both yield velocities (≈ 0.03–0.05 m/s) lie inside


def demo(out_dir: Union[str, os.PathLike] = "epcontact-demo") -> List[Path]:
    """Writes <material>_force_overlap.png and <material>_restitution.png for steel and MCC; returns the paths."""
    from matplotlib.figure import Figure

    from .plot import plot_force_overlap, plot_restitution, sphere_mass

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: List[Path] = []
    for key, m in DEMO_MATERIALS.items():
        thornton = Law("thornton", m.material)
        fig = Figure(figsize=(6.4, 4.4), layout="constrained")
        ax = plot_force_overlap(thornton, m.radius, DEMO_PATH, unit="dy", points_per_segment=200,
                                ax=fig.add_subplot())
        ax.set_title(f"Thornton, {m.title}", fontsize=9)
        written.append(out / f"{key}_force_overlap.png")
        fig.savefig(written[-1], dpi=120)

        fig = Figure(figsize=(6.4, 4.4), layout="constrained")
        ax = plot_restitution(thornton, m.radius, sphere_mass(m.density, m.radius), DEMO_VELOCITIES,
                              ax=fig.add_subplot(), label="Thornton")
        ax.set_title(f"sphere on a rigid flat, {m.title}", fontsize=9)
        written.append(out / f"{key}_restitution.png")
        fig.savefig(written[-1], dpi=120)
    return written
