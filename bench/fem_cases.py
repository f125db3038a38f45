"""FEM reference curves: the CSV files of core/calibration/fem_hemisphere (the default: whole hemisphere, finite
strain, overlap = approach of the centre) or core/calibration/fem_data (truncated region, small strain,
compliance-corrected overlap); both are a sphere on a rigid flat and share one format.

A file has `# key: value` header lines (E, nu, sigma_y, R, delta_y, F_y, ... in SI units; the names may carry a unit
suffix such as E_Pa or R_m) and the columns overlap_m, force_N, phase (loading, unloading, reloading; more columns
are ignored). Rows are in the order the FEM applied them, so the file is one overlap history. Pairs of two
deformable spheres (core/calibration/fem_pairs, kind `pair`) carry both materials (E1_Pa, nu1, sigma_y1_Pa, ...;
`elastic` for a sphere that does not yield) and the pair's R_star_m. The header's `role`
says what a case is for: `fit` (a fitted law has seen it), `holdout` (no fit has), `check` (mesh, increment and
contact-stiffness variants of a grid material); its `kind` what was run: `cyclic`, `mono`, `conv` (a refinement run)
or `elastic` (a purely elastic material, the FEM's own check against Hertz: no reference for an elastic-plastic law,
so load_cases leaves it out).
"""
import ast
import copy
import csv
import glob
import math
import os

import numpy as np

# Header names we accept for each quantity, first match wins.
ALIASES = {
    "E": ("E_Pa", "E", "youngs_modulus"),
    "nu": ("nu", "poisson_ratio"),
    "sigma_y": ("sigma_y_Pa", "sigma_y", "yield_stress"),
    "R": ("R_m", "R", "radius"),
    "delta_y": ("delta_y_m", "delta_y"),
    "F_y": ("F_y_N", "F_y"),
    "density": ("density_kg_m3", "rho", "density"),
}


def _value(text):
    text = text.strip()
    try:
        return float(text)
    except ValueError:
        pass
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


class FemCase:
    def __init__(self, path):
        self.path = path
        self.meta = {}
        rows = []
        with open(path, newline="") as f:
            data_lines = []
            for line in f:
                if line.startswith("#"):
                    key, sep, value = line[1:].partition(":")
                    if sep:
                        self.meta[key.strip()] = _value(value)
                elif line.strip():
                    data_lines.append(line)
        reader = csv.DictReader(data_lines)
        missing = {"overlap_m", "force_N", "phase"} - set(reader.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: missing columns {sorted(missing)}")
        for row in reader:
            rows.append((float(row["overlap_m"]), float(row["force_N"]), row["phase"].strip()))
        if not rows:
            raise ValueError(f"{path}: no data rows")
        self.overlap = np.array([r[0] for r in rows])
        self.force = np.array([r[1] for r in rows])
        self.phase = [r[2] for r in rows]
        self.name = str(self.meta.get("tag", os.path.splitext(os.path.basename(path))[0]))
        self.role = str(self.meta.get("role", ""))
        self.kind = str(self.meta.get("kind", ""))
        self.radius_ratio = None
        self.materials = self._pair_materials() if self.kind == "pair" else None
        for quantity, names in ALIASES.items():
            setattr(self, quantity, next((float(self.meta[n]) for n in names if n in self.meta), None))
        for quantity in ("E", "nu", "sigma_y", "R"):
            if getattr(self, quantity) is None:
                raise ValueError(f"{path}: header has no {quantity} (any of {', '.join(ALIASES[quantity])})")
        if self.delta_y is None:  # the project default A_y(nu) (docs/physics.md "Yield"), rigid flat: E* = E/(1-nu^2)
            e_star = self.E / (1.0 - self.nu ** 2)
            p_y = 1.295 * math.exp(0.736 * self.nu) * self.sigma_y
            self.delta_y = self.R * (math.pi * p_y / (2.0 * e_star)) ** 2

    def _pair_materials(self):
        """Two deformable spheres (core/calibration/fem_pairs): ((E, nu, sigma_y) of sphere 1, of sphere 2), an
        elastic sphere's sigma_y set to its E (its A_y sigma_y is then far above the other's, so it never yields
        first, which is what the laws' pair rule asks). R is the pair's R*; E, nu and sigma_y name sphere 1."""
        bodies = []
        for k in "12":
            E = float(self.meta[f"E{k}_Pa"])
            sy = self.meta[f"sigma_y{k}_Pa"]
            bodies.append((E, float(self.meta[f"nu{k}"]), E if sy == "elastic" else float(sy)))
        self.meta.setdefault("R_m", self.meta["R_star_m"])
        self.radius_ratio = float(self.meta["R1_m"]) / float(self.meta["R2_m"])   # R1/R2
        for key, value in zip(("E_Pa", "nu", "sigma_y_Pa"), bodies[0]):
            self.meta.setdefault(key, value)
        return tuple(bodies)

    def segments(self):
        """[(phase, start, stop)]: maximal runs of rows with the same phase label, in file order."""
        runs, start = [], 0
        for i in range(1, len(self.phase) + 1):
            if i == len(self.phase) or self.phase[i] != self.phase[start]:
                runs.append((self.phase[start], start, i))
                start = i
        return runs

    def peak_row(self, start):
        """The row an unloading that begins at row `start` starts from: the row before it when that one is the
        maximum (files differ on whether the peak row is labelled loading or unloading)."""
        if start > 0 and self.overlap[start - 1] >= self.overlap[start]:
            return start - 1
        return start

    def truncated(self, max_ratio):
        """The same case up to the first row whose overlap exceeds max_ratio * delta_y (the path before that row is
        unchanged, so errors on it are errors on the first part of the full history); None if it never gets there."""
        beyond = np.nonzero(self.overlap > max_ratio * self.delta_y * (1 + 1e-9))[0]
        if len(beyond) == 0:
            return self
        stop = int(beyond[0])
        part = copy.copy(self)
        part.overlap, part.force, part.phase = self.overlap[:stop], self.force[:stop], self.phase[:stop]
        return part

    def mass(self, default_density=7850.0):
        density = self.density if self.density else default_density
        return density * 4.0 / 3.0 * math.pi * self.R ** 3


def load_cases(folder):
    """(cases, problems): every readable CSV of the folder but the elastic-material checks, and a message per file
    that could not be read or is left out."""
    cases, problems = [], []
    for path in sorted(glob.glob(os.path.join(folder, "*.csv"))):
        try:
            case = FemCase(path)
        except (OSError, ValueError, KeyError) as e:
            problems.append(f"{os.path.basename(path)}: {e}")
            continue
        if case.kind == "elastic":
            problems.append(f"{os.path.basename(path)}: left out (kind elastic: a purely elastic material, the FEM's "
                            "check against Hertz)")
            continue
        cases.append(case)
    return cases, problems


def fitted_range(cases):
    """The largest delta_max/delta_y of a fit case (None without fit cases): beyond it a held-out case is an
    extrapolation of every fitted law in delta/delta_y."""
    fit = [c.overlap.max() / c.delta_y for c in cases if c.role == "fit"]
    return max(fit) if fit else None


def residual_overlap(overlap, force, reference_force):
    """Overlap where a decreasing branch's force reaches zero, interpolated.

    Near the residual overlap delta_r a Hertzian unloading curve goes as F ~ (delta - delta_r)^{3/2}, so F^{2/3} is
    linear in delta there: extrapolate F^{2/3} through the last two points with force > 1e-6 reference_force, and keep
    the result between the first zero-force point and the last positive one. None if the branch never reaches zero.
    """
    positive = force > 1e-6 * reference_force
    if positive.all() or not positive.any():
        return None
    first_zero = int(np.argmax(~positive & (np.arange(len(force)) > np.argmax(positive))))
    if first_zero == 0:
        return None
    last = first_zero - 1
    if last >= 1 and positive[last - 1]:
        a1, a2 = force[last - 1] ** (2 / 3), force[last] ** (2 / 3)
        d1, d2 = overlap[last - 1], overlap[last]
        estimate = d2 - a2 * (d1 - d2) / (a1 - a2) if a1 != a2 else d2
    else:
        estimate = overlap[last]
    low, high = sorted((overlap[first_zero], overlap[last]))
    return float(min(max(estimate, low), high))
