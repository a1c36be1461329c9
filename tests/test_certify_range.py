"""Certificates over a range of nu (slabs, nu a variable of the Taylor models): what must fail
fails, the file round-trips through the checker, and bad input is rejected. The certified case
(a thin slab at nu = 2, covered box by box) is a Rust test, where it runs once; here only cheap
searches at coarse levels run."""

import json
import subprocess
import sys
from fractions import Fraction

import pytest

from oddswim import certify

CLI = [sys.executable, "-m", "oddswim._cli"]
COARSE = dict(start_level=2, max_level=3, minors=2, halvings=1)


def test_a_range_holding_nu_one_is_refused_and_a_failing_range_checks(tmp_path):
    # det L and every minor vanish at nu = 1: a range that holds it is refused with the reason
    # (no slab holding it can ever certify, however often halved).
    with pytest.raises(ValueError, match="vanish identically"):
        certify.certify_range(1, "9/8", **COARSE)
    # Boxes of side pi/2 and pi/4 (levels 2 and 3) decide nothing: every slab fails.
    out = tmp_path / "range.json"
    r = certify.certify_range("9/8", "5/4", **COARSE, out=out)
    assert not r.certified
    assert r.slabs[0][0] == Fraction(9, 8) and r.slabs[-1][1] == Fraction(5, 4)
    # The slabs tile [9/8, 5/4]: each starts where the last ended.
    assert all(a[1] == b[0] for a, b in zip(r.slabs, r.slabs[1:]))
    assert (Fraction(9, 8), r.slabs[0][1]) in r.failed()
    again = certify.check_range(out)
    assert not again.certified
    assert [s[:2] for s in again.slabs] == [s[:2] for s in r.slabs]
    # A gap between slabs is caught by the tiling check, whatever the boxes say.
    d = json.loads(out.read_text())
    d["slabs"] = d["slabs"][1:]
    bad = tmp_path / "gap.json"
    bad.write_text(json.dumps(d))
    assert not certify.check_range(bad).certified
    cli = subprocess.run([*CLI, "certify", "--check", str(out)], capture_output=True, text=True)
    assert cli.returncode == 1 and "not certified" in cli.stdout


@pytest.mark.parametrize("args, match", [
    (dict(nu=2, nu_max=2), "nu_max must be above"),
    (dict(nu=2, nu_max=1.5), "nu_max"),
    (dict(nu=0, nu_max=1), "nu"),
    (dict(nu=2, nu_max=3, halvings=-1), "halvings"),
])
def test_bad_ranges_are_value_errors(args, match):
    with pytest.raises(ValueError, match=match):
        certify.certify_range(**{**COARSE, **args})


def test_cli_range_exit_codes(tmp_path):
    out = tmp_path / "range.json"
    r = subprocess.run([*CLI, "certify", "--nu", "9/8", "--nu-max", "5/4", "--start-level", "2",
                        "--max-level", "3", "--halvings", "1", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 1 and "slabs not certified" in r.stdout
    # The file is rewritten after every initial slab; at the end it reaches the requested end.
    d = json.loads(out.read_text())
    assert d["complete"] is True and d["nu_max"] == d["requested_nu_max"] == "5/4"
    assert d["slabs"][0]["nu_lo"] == "9/8" and d["slabs"][-1]["nu_hi"] == "5/4"
    assert all(a["nu_hi"] == b["nu_lo"] for a, b in zip(d["slabs"], d["slabs"][1:]))
    r = subprocess.run([*CLI, "certify", "--nu", "2", "--nu-max", "1"], capture_output=True, text=True)
    assert r.returncode == 2 and "nu_max" in r.stderr
    p = tmp_path / "x.json"
    p.write_text('{"format": "oddswim-certificate-range/1", "nu": "2"}')
    r = subprocess.run([*CLI, "certify", "--check", str(p)], capture_output=True, text=True)
    assert r.returncode == 2


def test_cli_sample_check_reports_a_sample_and_refuses_an_empty_one(tmp_path):
    out = tmp_path / "range.json"
    certify.certify_range("9/8", "5/4", **COARSE, out=out, workers=0, progress=False)
    r = subprocess.run([*CLI, "certify", "--check", str(out), "--sample", "0.5", "--seed", "3"],
                       capture_output=True, text=True)
    # Coarse boxes decide nothing: the sample finds the range not certified.
    assert r.returncode == 1 and "a sample of" in r.stdout and "not certified" in r.stdout, r.stdout
    for bad in (["--sample", "0"], ["--sample", "2"], ["--seed", "3"]):
        r = subprocess.run([*CLI, "certify", "--check", str(out), *bad], capture_output=True, text=True)
        assert r.returncode == 2, (bad, r.stderr)
