"""accuracy_vs_cost.py end to end on the smoke benchmark JSON (no timing is checked): with the FEM data present,
and with none ("no FEM data" said clearly)."""
import os

import pytest

import accuracy_vs_cost
import epc_ctypes
import readme_summary

LIBRARY = os.environ["EPCONTACT_LIBRARY"]
JSON = ["--laws-json", os.environ["EPC_BENCH_LAWS_JSON"], "--effects-json", os.environ["EPC_BENCH_EFFECTS_JSON"]]


def run(tmp_path, fem_dir, readme=None):
    out = tmp_path / "report"
    readme = readme or tmp_path / "README.md"  # never the repository's own README
    if not readme.exists():
        readme.write_text("x\n")
    assert accuracy_vs_cost.main(["--library", LIBRARY, "--out", str(out), "--fem-dir", str(fem_dir),
                                  "--reference-size", "500", "--repetitions", "1", "--readme", str(readme), "--no-dem"] + JSON) == 0
    for name in ("accuracy_vs_cost.png", "restitution.png", "sticking.png"):
        assert (out / name).stat().st_size > 1000
    return (out / "accuracy_vs_cost.md").read_text()


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """report(fem_dir) -> (report text, README after the run): one run per FEM directory for all the tests of this
    file that read it (the runs are most of its time). The README given has the markers, so the same run shows the
    table rewritten between them; the README never changes the report."""
    done = {}

    def get(fem_dir):
        if fem_dir not in done:
            tmp_path = tmp_path_factory.mktemp("report")
            readme = tmp_path / "README.md"
            readme.write_text(f"before\n{readme_summary.BEGIN}\nstale table\n{readme_summary.END}\nafter\n")
            text = run(tmp_path, fem_dir, readme)
            done[fem_dir] = text, readme.read_text()
        return done[fem_dir]
    return get


@pytest.mark.parametrize("fem_dir", [os.environ["EPC_FEM_DATA"], os.environ["EPC_FEM_DATA_OLD"]],
                         ids=["fem_hemisphere", "fem_data"])
def test_report_names_every_law_and_path(report, fem_dir):
    text = report(fem_dir)[0]
    for _, law, _ in epc_ctypes.Library(LIBRARY).catalogue():
        assert f"| {law} | batch |" in text and f"| {law} | handle |" in text
    assert "Cost of the effects" in text and "thornton_with_unused_arrays" in text
    assert "Sticking and bouncing" in text and "| thornton+adhesion |" in text
    assert "Which law is cheapest for a given tolerance" in text
    assert "Divider floor" in text and "| rathbone | 2 + 1 |" in text and "| hertz | 1 + 0 |" in text
    assert "## What the peers' mixing costs" in text and "| same_r1_e300 | rathbone |" in text
    has_csv = os.path.isdir(fem_dir) and any(n.endswith(".csv") for n in os.listdir(fem_dir))
    assert ("no FEM data" in text) != has_csv
    if has_csv:  # the held-out cases are named, and the main table is judged on them
        import fem_cases
        held_out = [c.name for c in fem_cases.load_cases(fem_dir)[0] if c.role == "holdout"]
        assert held_out and f"Errors: worst of the held-out FEM cases ({', '.join(held_out)}" in text


def test_default_reference_is_the_whole_hemisphere_fem():
    args = accuracy_vs_cost.parse_args([])
    assert os.path.normpath(args.fem_dir).endswith(os.path.join("core", "calibration", "fem_hemisphere"))


def test_report_without_fem_data_says_so(tmp_path):
    empty = tmp_path / "no_fem"
    empty.mkdir()
    text = run(tmp_path, empty)
    assert "**no FEM data**" in text
    assert "cannot be answered: no FEM data" in text


def test_held_out_cases_beyond_the_fitted_range_get_their_own_table(report):
    import fem_cases
    cases = fem_cases.load_cases(os.environ["EPC_FEM_DATA"])[0]
    limit = fem_cases.fitted_range(cases)
    longest = max(c.overlap.max() / c.delta_y for c in cases if c.role == "holdout")
    text = report(os.environ["EPC_FEM_DATA"])[0]
    assert (f"## Held-out cases within the fitted range (δ ≤ {limit:.0f} δ_y)" in text) == (longest > 1.1 * limit)
    old = report(os.environ["EPC_FEM_DATA_OLD"])[0]
    assert "within the fitted range" not in old  # fem_data: its held-out cases stop at the grid's 100 δ_y (104 vs 102)


def test_readme_table_is_rewritten_between_its_markers_only(report):
    text = report(os.environ["EPC_FEM_DATA"])[1]
    assert text.startswith("before\n") and text.endswith("after\n") and "stale table" not in text
    for _, law, _ in epc_ctypes.Library(LIBRARY).catalogue():
        assert f"| `{law}` |" in text
    assert "Latest run:" in text and "held-out" in text and "Which law is cheapest" in text
