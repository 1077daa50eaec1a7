"""The analyses from Python equal the tools' to the last bit: nonaffine, gradient, pairs, grid,
the power-law fit and block errors."""
import numpy as np
import pytest

import kin
from conftest import data, tool


def frames_of(path):
    return list(kin.read(str(path)))


def assert_columns_equal(mine, theirs, columns):
    assert len(mine) == len(theirs)
    for a, b in zip(mine, theirs):
        for c in columns:
            assert np.array_equal(a[c], b[c], equal_nan=True), c


@pytest.mark.parametrize("options,python", [
    ([], {}),
    (["--gdot", "auto"], {"gdot": "auto"}),
    (["--gdot", "0.37"], {"gdot": 0.37}),
])
def test_nonaffine_equals_kin_nonaffine(flow2d, tmp_path, options, python):
    tool("kin-nonaffine", *options, flow2d, "-o", tmp_path / "n.kinf")
    mine = [kin.nonaffine(f, **python) for f in kin.read(flow2d)]
    assert_columns_equal(mine, frames_of(tmp_path / "n.kinf"), ["dvx", "dvy"])
    if "gdot" in python and python["gdot"] != "auto":
        # The frames carry their Lees-Edwards rate (0.1): the one given is the flow's alone.
        assert mine[0].resolved["shear_rate"] == (
            0.37, "--gdot 0.37, the flow subtracted; the images keep the frames' Lees-Edwards rate (0.1)")
        assert mine[0].box.shear_rate == 0.1 and float(mine[0].metadata["affine_shear_rate"]) == 0.37


def test_nonaffine_3d_equals_kin_nonaffine(flow3d, tmp_path):
    tool("kin-nonaffine", "--gdot", "0.5", flow3d, "-o", tmp_path / "n.kinf")
    mine = [kin.nonaffine(f, 0.5) for f in kin.read(flow3d)]
    assert_columns_equal(mine, frames_of(tmp_path / "n.kinf"), ["dvx", "dvy", "dvz"])


GRADIENT_2D = ["Lxx", "Lxy", "Lyx", "Lyy", "eps_s", "w", "eps_v", "neighbours"]


@pytest.mark.parametrize("options,python", [
    ([], {}),
    (["--cutoff", "1.5", "--min-neighbours", "4"], {"cutoff": 1.5, "min_neighbours": 4}),
    (["--diameter", "1.2", "--min-eigen-ratio", "0.05"], {"diameter": 1.2, "min_eigen_ratio": 0.05}),
])
def test_gradient_equals_kin_gradient(flow2d, tmp_path, options, python):
    tool("kin-gradient", *options, flow2d, "-o", tmp_path / "g.kinf")
    mine = [kin.gradient(f, **python) for f in kin.read(flow2d)]
    assert_columns_equal(mine, frames_of(tmp_path / "g.kinf"), GRADIENT_2D)


def test_gradient_3d_equals_kin_gradient(flow3d, tmp_path):
    tool("kin-gradient", "--gdot", "0.5", flow3d, "-o", tmp_path / "g.kinf")
    mine = [kin.gradient(f, 0.5) for f in kin.read(flow3d)]
    names = [c for c in frames_of(tmp_path / "g.kinf")[0].columns if c[0] in "LDW"] + ["eps_s", "w", "eps_v"]
    assert len(names) == 9 + 6 + 3 + 3
    assert_columns_equal(mine, frames_of(tmp_path / "g.kinf"), names)


def test_the_defaults_resolved_are_returned(flow2d):
    frame = kin.gradient(next(kin.read(flow2d)))
    d = 2 * np.mean(frame["radius"])
    assert frame.resolved["diameter"][1] == "the mean of the radius column"
    assert frame.resolved["diameter"][0] == pytest.approx(d, rel=1e-15)
    assert frame.resolved["cutoff"][0] == 2 * frame.resolved["diameter"][0]
    assert frame.resolved["shear_rate"] == (frame.box.shear_rate, "the frame's shear_rate (0.1)")


@pytest.mark.parametrize("path,options,python", [
    ("flow2d.xyz", ["--cutoff", "1.1"], {"cutoff": 1.1}),
    ("flow3d.dump", ["--gdot", "0.5", "--cutoff", "1.0"], {"gdot": 0.5, "cutoff": 1.0}),
])
def test_pairs_equal_kin_pairs(path, options, python, tmp_path):
    (tmp_path / "pairs.tsv").write_bytes(tool("kin-pairs", *options, data(path)))
    table = kin.read_table(tmp_path / "pairs.tsv")
    frames = [kin.pairs(f, **python) for f in kin.read(data(path))]
    for k, pairs in enumerate(frames):
        rows = table[table["frame"] == k]
        for c in pairs.columns:
            assert np.array_equal(rows[c].to_numpy(), pairs[c]), c


def test_grid_equals_kin_grid(flow2d, tmp_path):
    tool("kin-gradient", "-q", flow2d, "-o", tmp_path / "g.xyz")
    (tmp_path / "grid.tsv").write_bytes(tool("kin-grid", "-c", "eps_s", "--cell", "2", tmp_path / "g.xyz"))
    table = kin.read_table(tmp_path / "grid.tsv")
    for k, frame in enumerate(kin.read(str(tmp_path / "g.xyz"))):
        g = kin.grid(frame, "eps_s", cell=2)
        rows = table[table["frame"] == k]
        assert np.array_equal(rows["eps_s"].to_numpy(), g["mean"].ravel(), equal_nan=True)
        assert np.array_equal(rows["count"].to_numpy(), g["count"].ravel())
        assert np.array_equal(rows["x"].to_numpy()[: len(g["x"])], g["x"])


def test_fit_power_law_equals_kin_fit(tmp_path):
    laws = kin.read_table(data("laws.tsv"))
    (tmp_path / "fit.tsv").write_bytes(tool("kin-fit", "-x", "I", "-y", "sigma", "-e", "sigma_error", data("laws.tsv")))
    fit = kin.read_table(tmp_path / "fit.tsv")
    mine = kin.fit_power_law(laws["I"], laws["sigma"], laws["sigma_error"])
    for c in ("prefactor", "exponent", "prefactor_error", "exponent_error", "r_squared", "points"):
        assert fit[c].iloc[0] == mine[c], c


def test_a_power_law_is_fitted_exactly():
    x = np.array([1e-3, 1e-2, 1e-1, 1.0])
    fit = kin.fit_power_law(x, 2.5 * x**0.5)
    assert fit["exponent"] == pytest.approx(0.5, abs=1e-12) and fit["prefactor"] == pytest.approx(2.5, rel=1e-12)


def test_block_errors_of_uncorrelated_values_are_the_standard_error():
    rng = np.random.default_rng(3)
    values = rng.normal(size=100000)
    b = kin.blocks(values, 100)
    assert b["error"] == pytest.approx(1 / np.sqrt(len(values)), rel=0.15)
    assert b["autocorrelation_time"] == pytest.approx(0.5, abs=0.05)
    assert len(b["block_means"]) == 100


@pytest.mark.parametrize("options,python", [
    ([], {}),
    (["--lag", "2", "--convention", "lammps"], {"lag": 2, "convention": "lammps"}),
    (["--reference", "0", "--cutoff", "1.6"], {"reference": 0, "cutoff": 1.6}),
    (["--gdot", "auto"], {"gdot": "auto"}),
])
def test_strain_equals_kin_strain(flow2d, tmp_path, options, python):
    tool("kin-strain", "-q", *options, flow2d, "-o", tmp_path / "s.kinf")
    strain = kin.Strain(**python)
    mine = [f for f in kin.read(flow2d) if strain.add(f)]
    names = ["D2min", "shear_strain", "volumetric_strain", "Fxx", "Fxy", "Fyx", "Fyy", "Exx", "Eyy", "Exy",
             "strain_neighbours"]
    assert_columns_equal(mine, frames_of(tmp_path / "s.kinf"), names)
    assert strain.counts["grains"] == 200 * len(mine)


def test_a_uniform_shear_of_a_lattice_has_its_strain_and_no_d2min():
    # Every grain moved by the affine map x' = x + g y: F = [[1, g], [0, 1]] exactly, D2min 0.
    g = 0.01
    x, y = np.meshgrid(np.arange(10.0), np.arange(10.0))
    r0 = np.column_stack([x.ravel() + 0.5, y.ravel() + 0.5])
    box = kin.Box([10, 10], periodic=(False, False))
    frames = [kin.Frame(r, ids=np.arange(100), radii=np.full(100, 0.5), box=box, step=s, time=float(s))
              for s, r in enumerate([r0, r0 + np.column_stack([g * r0[:, 1], 0 * r0[:, 1]])])]
    strain = kin.Strain(cutoff=1.5)
    assert not strain.add(frames[0]) and strain.add(frames[1])
    inside = frames[1]["strain_neighbours"] >= 2
    assert np.allclose(frames[1]["Fxy"][inside], g, atol=1e-12) and np.allclose(frames[1]["Fxx"][inside], 1)
    assert np.allclose(frames[1]["D2min"][inside], 0, atol=1e-20)
