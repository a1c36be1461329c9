"""``oddswim cartan``: the Cartan group's strata, Maxwell, cut and conjugate times as JSON."""

from __future__ import annotations

from .._output import emit_json, json_time, read_rows
from .cartan import cartan_stratum, cartan_times, sachkov_maxwell_time_z  # noqa: F401 (the doctest's)

__all__ = ["main"]

def add_arguments(ap) -> None:
    """The options of ``oddswim cartan``."""
    ap.add_argument("--covector", action="append", default=[], metavar="THETA0,C0,ALPHA,BETA",
                    help="one pendulum at t = 0 (repeat for more)")
    ap.add_argument("--file", help="a text file of covectors, one row 'theta0 c0 alpha beta' per line")
    ap.add_argument("--t-max", type=float, help="one horizon for all (default: each covector's own)")
    ap.add_argument("--out", help="write the JSON here (default: standard output)")


def run_cli(args) -> int:
    """``oddswim cartan``: the strata, Maxwell, conjugate and cut times of Cartan geodesics, as
    JSON (``null`` for none within the horizon); exit status 2 for bad input."""
    import sys

    try:
        rows = read_rows(args.covector, args.file, "--covector", "theta0,c0,alpha,beta")
        r = cartan_times(rows, args.t_max)
        strata = [cartan_stratum(*row) for row in rows]
    except (ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    doc = [{"covector": row, "stratum": s, "k": k, "maxwell_z": json_time(z), "maxwell_v": json_time(v),
            "cut": json_time(c), "conjugate": json_time(j), "horizon": json_time(h)}
           for row, (s, k), z, v, c, j, h in zip(rows, strata, r.maxwell_z, r.maxwell_v, r.cut, r.conjugate, r.horizon)]
    return emit_json(doc, args.out)


def main(argv=None) -> int:
    """``oddswim cartan`` as a program.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default: the command line's).

    Returns
    -------
    int
        The exit status: 0, or 2 for bad input.

    Raises
    ------
    SystemExit
        From argparse, for unknown options.

    Examples
    --------
    >>> import json, os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "times.json")
    >>> main(["--covector", "0,0.5,1,0", "--out", path])
    0
    >>> row = json.load(open(path))[0]
    >>> row["stratum"], abs(row["cut"] - sachkov_maxwell_time_z(row["k"], 1.0)) < 1e-8
    ('C1', True)
    """
    import argparse

    ap = argparse.ArgumentParser(prog="oddswim cartan", description="Sub-Riemannian geodesics of the Cartan group "
                                 "(pendulum theta' = c, c' = -alpha sin(theta - beta)): their stratum, the first "
                                 "Maxwell times of the reflections z and V, the cut time and the first conjugate "
                                 "time, as JSON.",
                                 epilog="Example: oddswim cartan --covector 0,0.5,1,0 --covector 0,3,1,0")
    add_arguments(ap)
    return run_cli(ap.parse_args(argv))
