"""Sigma from Python: the paper's point, its singular values, the traced curves, the sign pattern,
the heatmap, and the CLI's exports."""

import csv
import io
import json
import pathlib
import shutil
import subprocess

import numpy as np
import pytest
from scipy import ndimage

import baselines
import oddswim
from oddswim import Swimmer
from oddswim.report.controllability import components

A_CONVENTIONS = 1.05346493555732  # docs/conventions.md, nu = 2, Appendix A coordinates, on the anti-diagonal
ROOT = pathlib.Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("ko", [0.0, 0.6])
def test_sigma_point_on_antidiagonal(ko):
    s = Swimmer(2.0, 1.0, ko)
    a = s.sigma_point([0.9, -0.9], [1.2, -1.2])
    assert a.shape == (2,)
    assert abs(a[0] - A_CONVENTIONS) < 1e-11 and a[1] == -a[0]
    alpha, residual, grad = s.sigma_point_info([0.9, -0.9], [1.2, -1.2])
    assert abs(residual) < 1e-12 * grad


def test_sigma_is_not_on_the_diagonal_at_the_paper_value():
    # docs/conventions.md: in Appendix A coordinates the paper's point is on the anti-diagonal.
    s = Swimmer(2.0, 1.0, 0.0)
    assert s.det_l([A_CONVENTIONS, A_CONVENTIONS]) < -100  # clearly negative: not on Sigma


def test_paper_singular_values_at_chi_0_6():
    s = Swimmer(2.0, 1.0, 0.6)
    a = [A_CONVENTIONS, -A_CONVENTIONS]
    s3, s4 = s.singular_values(a, 3), s.singular_values(a, 4)
    # Remark 4.3's printed values, each to within one unit of its last digit.
    for got, (v, unit) in zip(s3, [(1.7e2, 10), (29, 1), (8.6, 0.1), (1.8, 0.1)]):
        assert abs(got - v) <= unit
    assert s3[4] / s3[0] <= 1e-10
    for got, (v, unit) in zip(s4, [(1.0e3, 100), (4.2e2, 10), (73, 1), (30, 1), (7.4, 0.1)]):
        assert abs(got - v) <= unit


def test_singular_values_agree_with_mpmath_baseline():
    # Independent: mpmath, 30 digits, nested central differences (the paper's method).
    s = Swimmer(2.0, 1.0, 0.0)
    ref = baselines.singular_values_mpmath(2.0, 1.0, 0.0, A_CONVENTIONS, -A_CONVENTIONS, dps=30, degree=3)
    np.testing.assert_allclose(s.singular_values([A_CONVENTIONS, -A_CONVENTIONS], 3)[:4], ref[:4], rtol=1e-9)


@pytest.fixture(scope="module")
def traced():
    return Swimmer(2.0, 1.0, 0.6).trace_sigma(grid=256)


def test_trace_sigma_curves_and_certificate(traced):
    assert isinstance(traced, list) and len(traced) == 3
    assert traced.n_points > 1000
    h = 2 * np.pi / 256
    for c in traced:
        assert c.closed
        assert c.points.shape == (len(c), 2) and c.sv3.shape == (len(c), 5) and c.sv4.shape == (len(c), 5)
        assert np.all(np.abs(c.det_l) <= 1e-13 * c.grad_norm)
        gaps = np.diff(np.vstack([c.points, c.points[:1]]), axis=0)
        gaps = (gaps + np.pi) % (2 * np.pi) - np.pi
        assert np.hypot(gaps[:, 0], gaps[:, 1]).max() < 2 * h
    assert traced.min_rel_sv4 > 1e-3
    assert traced.rank_drops.shape == (0, 2)
    assert traced.max_rel_sv3 < 1e-12


def test_traced_points_separate_signs(traced):
    s = Swimmer(2.0, 1.0, 0.6)
    rng = np.random.default_rng(0)
    c = traced[0]
    for k in rng.choice(len(c), 20, replace=False):
        p = c.points[k]
        # step along both axes: det L takes both signs within 1e-6 of the point
        vals = [s.det_l(p + d) for d in 1e-6 * np.array([[1, 0], [-1, 0], [0, 1], [0, -1]])]
        assert min(vals) < 0 < max(vals)


def test_sign_pattern_and_lobes():
    # Paper, fig:detL: det L > 0 near the straight shape with its maximum there; negative on four
    # lobes. On the torus the negative set has three components; in the [-pi, pi]^2 picture two of
    # them meet across the corner (pi, pi), and the picture shows four large lobes plus two
    # corner slivers.
    s = Swimmer(2.0, 1.0, 0.6)
    n = 256
    a = -np.pi + 2 * np.pi * np.arange(n) / n
    g = s.det_l_grid(a, a)
    i0 = np.argmax(g)
    assert np.unravel_index(i0, g.shape) == (n // 2, n // 2)  # the maximum is at alpha = (0, 0)
    assert np.all(g[n // 2 - 20:n // 2 + 21, n // 2 - 20:n // 2 + 21] > 0)
    neg = g < 0
    labels, count = ndimage.label(neg)
    sizes = np.bincount(labels.ravel())[1:] / neg.size
    assert np.sum(sizes > 0.01) == 4  # the figure's four lobes
    assert components(neg, periodic=True) == 3
    assert components(~neg, periodic=True) == 1


def test_the_component_count_by_hand():
    # Masks whose components are counted by hand: two blocks on a 6 x 6 grid that meet only
    # across the wrapped edge are one component on the torus, two in the plane; a diagonal
    # touch does not connect (4-neighbours).
    m = np.zeros((6, 6), dtype=bool)
    m[0:2, 0:2] = True
    m[4:6, 0:2] = True
    assert components(m, periodic=False) == 2 and components(m, periodic=True) == 1
    d = np.zeros((4, 4), dtype=bool)
    d[0, 0] = d[1, 1] = True
    assert components(d, periodic=False) == 2
    assert components(np.zeros((3, 3), dtype=bool), periodic=True) == 0
    assert components(m, periodic=True, min_fraction=0.25) == 0  # 8 of 36 cells


def test_heatmap_draws_with_traced_curves(traced, tmp_path):
    from oddswim.plot import det_l_heatmap

    fig = det_l_heatmap(Swimmer(2.0, 1.0, 0.6), n=64, curves=traced)
    ax = fig.axes[0]
    assert len(ax.images) == 1
    assert len(ax.lines) >= len(traced)  # black Sigma curves, split where they wrap
    fig.savefig(tmp_path / "h.png")
    assert (tmp_path / "h.png").stat().st_size > 1000
    with pytest.raises(ValueError, match="n must be"):
        det_l_heatmap(Swimmer(), n=1)


def test_sigma_errors():
    s = Swimmer()
    with pytest.raises(ValueError, match="same sign"):
        s.sigma_point([0, 0], [0.1, 0.1])
    with pytest.raises(ValueError, match="a must have shape"):
        s.sigma_point([0], [0.1, 0.1])
    with pytest.raises(ValueError, match="tol"):
        s.sigma_point([0.9, -0.9], [1.2, -1.2], tol=-1)
    with pytest.raises(ValueError, match="grid"):
        s.trace_sigma(grid=4)
    with pytest.raises(ValueError, match="grid"):
        s.trace_sigma(grid=2.5)


def cli():
    exe = shutil.which("oddswim")
    if exe:
        return [exe]
    built = ROOT / "target" / "release" / "oddswim"
    if not built.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "oddswim-cli"], cwd=ROOT, check=True)
    return [str(built)]


def test_cli_sigma_csv_and_json_agree():
    base = cli() + ["sigma", "--nu", "2", "--k", "1", "--ko", "0.6", "--grid", "64"]
    out_csv = subprocess.run(base + ["--format", "csv"], capture_output=True, text=True, check=True)
    out_json = subprocess.run(base + ["--format", "json"], capture_output=True, text=True, check=True)
    assert "curves" in out_csv.stderr and "min s5/s1" in out_csv.stderr
    rows = list(csv.DictReader(io.StringIO(out_csv.stdout)))
    doc = json.loads(out_json.stdout)
    flat = [(ci, k, *p) for ci, c in enumerate(doc["curves"]) for k, p in enumerate(c["alpha"])]
    assert len(rows) == len(flat) == doc["n_points"]
    for r, (ci, k, a0, a1) in zip(rows, flat):
        assert (int(r["curve"]), int(r["index"])) == (ci, k)
        assert float(r["alpha_m1"]) == a0 and float(r["alpha_p1"]) == a1  # exact round trip
    c0 = doc["curves"][0]
    assert [float(rows[0][f"sv4_{i}"]) for i in range(1, 6)] == c0["sv4"][0]
    # and the Python API gives the same numbers
    py = Swimmer(2.0, 1.0, 0.6).trace_sigma(grid=64)
    np.testing.assert_array_equal(py[0].points, np.array(c0["alpha"]))


def test_cli_errors_exit_2(tmp_path):
    for args in (["sigma", "--nu", "0"], ["sigma", "--grid", "3"], ["detl", "--out", str(tmp_path / "x.txt")],
                 ["exact", "--ko", "abc"], ["nonsense"]):
        r = subprocess.run(cli() + args, capture_output=True, text=True)
        assert r.returncode == 2, args
        assert r.stderr.strip(), args


def test_cli_detl_npy_matches_api(tmp_path):
    out = tmp_path / "m.npy"
    subprocess.run(cli() + ["detl", "--nu", "2", "--ko", "0.6", "--grid", "32", "--out", str(out)], check=True,
                   capture_output=True)
    m = np.load(out)
    a = -np.pi + 2 * np.pi * np.arange(32) / 32
    np.testing.assert_array_equal(m, Swimmer(2.0, 1.0, 0.6).det_l_grid(a, a))


def test_cli_exact():
    r = subprocess.run(cli() + ["exact", "--nu", "2", "--k", "1", "--ko", "3/5"], capture_output=True, text=True,
                       check=True)
    assert r.stdout.strip() == "668046171592224/6103515625"


def test_cli_through_the_python_extension():
    # The command pip installs runs the same Rust CLI inside the extension module.
    import sys

    r = subprocess.run([sys.executable, "-m", "oddswim._cli", "exact", "--ko", "3/5"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "668046171592224/6103515625"
    bad = subprocess.run([sys.executable, "-m", "oddswim._cli", "sigma", "--k", "-1"], capture_output=True, text=True)
    assert bad.returncode == 2 and "k must be positive" in bad.stderr
    helped = subprocess.run([sys.executable, "-m", "oddswim._cli", "sigma", "--help"], capture_output=True, text=True)
    assert helped.returncode == 0 and "--format" in helped.stdout


def test_isotropic_drag_has_no_sigma_curve():
    # det L vanishes on the whole torus at nu = 1; tracing reports it rather than tracing noise.
    with pytest.raises(ValueError, match="whole torus"):
        Swimmer(1.0, 1.0, 0.6).trace_sigma(grid=32)
