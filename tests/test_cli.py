"""The command line: every subcommand has an example in its help, --version, and `cycle`."""

import json
import pathlib
import shutil
import subprocess
import sys

import pytest

import oddswim

CLI = [sys.executable, "-m", "oddswim._cli"]


def run(*args):
    return subprocess.run([*CLI, *args], capture_output=True, text=True)


def test_version_is_the_package_version():
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"oddswim {oddswim.__version__}"


@pytest.mark.parametrize("sub", ["detl", "sigma", "exact", "cycle", "certify", "optimise", "curvature", "cartan",
                                 "synthesis"])
def test_every_subcommand_has_an_example(sub):
    r = run(sub, "--help")
    assert r.returncode == 0 and "Example" in r.stdout and f"oddswim {sub}" in r.stdout


def test_cycle_matches_the_python_steady_cycle(tmp_path):
    out = tmp_path / "c.json"
    r = run("cycle", "--ko", "0.6", "--gait", "reciprocal", "--eps", "0.3", "--omega", "4", "--out", str(out))
    assert r.returncode == 0, r.stderr
    got = json.loads(out.read_text())
    want = oddswim.Swimmer(2.0, 1.0, 0.6).steady_cycle(oddswim.Gait.reciprocal(0.3, 4.0))
    for key in ("dx", "dy", "dtheta", "area", "work", "energy"):
        assert got[key] == getattr(want, key), key  # same engine, same integrator: bit for bit


def test_cycle_fourier_and_bad_input():
    r = run("cycle", "--gait", "fourier", "--coeffs", "0,0.3,0,-0.3,0.1,0,0,0.1")
    assert r.returncode == 0 and json.loads(r.stdout)["period"] == pytest.approx(2 * 3.141592653589793 / 4)
    for bad, needle in ((["--coeffs", "1,2,3", "--gait", "fourier"], "--coeffs"), (["--omega", "-1"], "omega"),
                        (["--method", "euler"], "--method"), (["--direction", "1"], "--direction")):
        r = run("cycle", *bad)
        assert r.returncode == 2 and needle in r.stderr, r.stderr


def test_optimise_writes_json(tmp_path):
    out = tmp_path / "s.json"
    r = run("optimise", "--ko", "0.6", "--objective", "x", "--energy", "0.01", "--starts", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    assert doc["converged"] and doc["energy"] == pytest.approx(0.01, rel=1e-9)
    assert doc["value"] == pytest.approx(doc["cycle"]["dx"], rel=1e-8)
    r = run("optimise", "--energy", "-1")
    assert r.returncode == 2 and "energy" in r.stderr


def test_curvature_writes_the_maps(tmp_path):
    import numpy as np

    from oddswim import Swimmer, connection

    out, fig = tmp_path / "m.npz", tmp_path / "m.png"
    r = run("curvature", "--nu", "1.5", "--grid", "16", "--frame", "centroid", "--out", str(out), "--figure", str(fig))
    assert r.returncode == 0, r.stderr
    maps = np.load(out)
    assert maps["curvature"].shape == (16, 16, 3) and fig.stat().st_size > 10_000
    axis = np.linspace(-np.pi, np.pi, 16, endpoint=False)
    want = connection.curvature(Swimmer(nu=1.5), np.stack(np.meshgrid(axis, axis), -1), connection.BodyFrame.centroid())
    assert np.array_equal(maps["curvature"], want)
    for bad, word in ((["--grid", "2"], "grid"), (["--nu", "0"], "nu")):
        r = run("curvature", *bad, "--out", str(out))
        assert r.returncode == 2 and word in r.stderr


def test_check_all_states_the_theorem_last_and_refuses_an_empty_folder(tmp_path):
    from oddswim import certify

    (tmp_path / "proofs").mkdir()
    r = run("certify", "--check-all", str(tmp_path / "proofs"))
    assert r.returncode == 2 and "proves nothing" in r.stderr
    near_one = pathlib.Path(certify.PROOFS) / "range-1-1.1.json.xz"
    shutil.copy(near_one, tmp_path / "proofs")
    r = run("certify", "--check-all", str(tmp_path / "proofs"), "--sample", "0.05", "--arithmetic", "fast")
    lines = r.stdout.strip().splitlines()
    assert r.returncode == 0, r.stderr
    assert lines[0].startswith(str(tmp_path / "proofs" / near_one.name)) and "nu in (1, 11/10]" in lines[0]
    assert lines[-1].startswith("theorem (sampled") and "not covered: (11/10, infinity)" in lines[-1]
    # --check-all is a check: search options are refused beside it.
    r = run("certify", "--check-all", str(tmp_path / "proofs"), "--degree", "5")
    assert r.returncode == 2


def test_cartan_writes_the_times(tmp_path):
    from oddswim import synthesis

    table = tmp_path / "cov.txt"
    table.write_text("0 3 1 0\n0.4 0 0 0\n")
    out = tmp_path / "t.json"
    r = run("cartan", "--covector", "0,0.5,1,0", "--file", str(table), "--out", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    assert [d["stratum"] for d in doc] == ["C1", "C2", "C7"]
    want = synthesis.cartan_times([[0, 0.5, 1, 0], [0, 3, 1, 0]])
    assert [d["cut"] for d in doc[:2]] == list(want.cut) and [d["conjugate"] for d in doc[:2]] == list(want.conjugate)
    assert doc[2]["cut"] is None and doc[2]["conjugate"] is None  # a line: optimal for all time
    for bad, needle in ((["--covector", "0,1,1"], "--covector"), (["--covector", "0,1,x,0"], "--covector"),
                        (["--covector", "0,1,-1,0"], "alpha"), ([], "no covector"),
                        (["--covector", "0,0.5,1,0", "--t-max", "-1"], "t_max")):
        r = run("cartan", *bad)
        assert r.returncode == 2 and needle in r.stderr, (bad, r.stderr)


def test_synthesis_writes_the_cheapest_minimum_found(tmp_path):
    from oddswim import Swimmer, synthesis

    table = tmp_path / "targets.txt"
    table.write_text("0.012 0.001 0 0 0\n")
    out = tmp_path / "s.json"
    r = run("synthesis", "--ko", "0.6", "--T", "1", "--nodes", "6", "--starts", "2", "--target", "0.01,0,0,0,0",
            "--file", str(table), "--out", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    want = synthesis.target_synthesis(Swimmer(2.0, 1.0, 0.6), [[0.01, 0, 0, 0, 0], [0.012, 0.001, 0, 0, 0]], 1.0,
                                      starts=2, nodes=6, progress=False)
    assert [d["cost"] for d in doc] == list(want.cost) and [d["winner"] for d in doc] == want.winner
    assert [d["default_cost"] for d in doc] == list(want.default_cost)
    for bad, needle in ((["--target", "0,1,1"], "--target"), (["--target", "0,1,x,0,0"], "--target"), ([], "no target"),
                        (["--target", "0.01,0,0,0,0", "--T", "-1"], "T"),
                        (["--target", "0.01,0,0,0,0", "--nodes", "2"], "nodes")):
        r = run("synthesis", "--T", "1", *bad) if "--T" not in bad else run("synthesis", *bad)
        assert r.returncode == 2 and needle in r.stderr, (bad, r.stderr)
