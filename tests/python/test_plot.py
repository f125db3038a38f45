"""Plot helpers and the README demo: figures are written, branches get their colours, data are the library's."""
from __future__ import annotations

import struct

import numpy as np
import pytest
from matplotlib.colors import to_rgba

import epcontact as ec
from epcontact.demo import DEMO_MATERIALS, demo
from epcontact.plot import BRANCH_COLOURS, force_overlap_curve, plot_force_overlap, plot_restitution, restitution_curve
from conftest import RADIUS, STEEL


def _png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", data[16:24])


def test_demo_writes_the_readme_figures(tmp_path):
    written = demo(tmp_path / "figures")
    names = sorted(p.name for p in written)
    assert names == sorted(f"{k}_{kind}.png" for k in DEMO_MATERIALS for kind in ("force_overlap", "restitution"))
    for path in written:
        width, height = _png_size(path)
        assert width > 400 and height > 300 and path.stat().st_size > 10_000


def test_branches_are_coloured():
    law = ec.Law("thornton", STEEL)
    ax = plot_force_overlap(law, RADIUS, [0, 10, 4, 20, 0], unit="dy", points_per_segment=50)
    by_label = {line.get_label(): to_rgba(line.get_color()) for line in ax.get_lines()
                if not line.get_label().startswith("_")}
    assert set(by_label) == {"elastic", "plastic", "unloading", "reloading", "separated"}
    for label, colour in by_label.items():
        assert colour == to_rgba(BRANCH_COLOURS[label])
    # The drawn points are the library's curve (in µm and N), without gaps between branches.
    curve = force_overlap_curve(law, RADIUS, [0, 10, 4, 20, 0], unit="dy", points_per_segment=50)
    xs = np.concatenate([line.get_xdata() for line in ax.get_lines()])
    assert set(np.round(xs, 12)) == set(np.round(curve.overlap * 1e6, 12))


def test_normalised_curve_ends_at_one_at_yield():
    law = ec.Law("thornton", STEEL)
    ax = plot_force_overlap(law, RADIUS, [0, 1], unit="dy", points_per_segment=10, normalise=True)
    line = ax.get_lines()[-1]
    assert line.get_xdata()[-1] == pytest.approx(1.0, rel=1e-12)
    assert line.get_ydata()[-1] == pytest.approx(1.0, rel=1e-12)


def test_restitution_plot_is_the_library_result():
    law = ec.Law("thornton", STEEL)
    mass = 7850 * 4 / 3 * np.pi * RADIUS ** 3
    v = [0.01, 0.1, 1.0]
    ax = plot_restitution(law, RADIUS, mass, v)
    (line,) = ax.get_lines()
    expected = [law.normal_impact(RADIUS, mass, x).restitution for x in v]
    assert list(line.get_ydata()) == expected == [r.restitution for r in restitution_curve(law, RADIUS, mass, v)]
    assert expected[0] > expected[1] > expected[2]  # more plastic work at higher speed


def test_curve_argument_errors():
    law = ec.Law("hertz", STEEL)
    with pytest.raises(ValueError, match="has no yield overlap"):
        force_overlap_curve(law, RADIUS, [0, 1], unit="dy")
    with pytest.raises(ValueError, match="at least two"):
        force_overlap_curve(law, RADIUS, [0])
    with pytest.raises(ec.OverlapRange):
        force_overlap_curve(law, RADIUS, [0, 1.0])


