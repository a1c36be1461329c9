"""``oddswim synthesis``: the cheapest steering minimum found for each target, beside steer's
default, as JSON (:func:`oddswim.synthesis.target_synthesis`)."""

from __future__ import annotations

from .._output import emit_json, json_time, read_rows

__all__ = ["synthesis_main"]

DESCRIPTION = ("The cheapest steering minimum found for each target, from rest in time T (loops of the control, "
               "continuation from the targets before, and the reflection), beside steer's default, as JSON.")
EPILOG = "Example: oddswim synthesis --ko 0.6 --T 4 --target 0.015,0.004,-0.04,0,0 --target 0.015,-0.004,0.04,0,0"


def add_arguments(ap) -> None:
    """The options of ``oddswim synthesis``.

    Parameters
    ----------
    ap : argparse.ArgumentParser
        The parser (or subparser) to add them to.

    Raises
    ------
    It raises nothing.

    Examples
    --------
    >>> import argparse
    >>> ap = argparse.ArgumentParser()
    >>> add_arguments(ap)
    >>> ap.parse_args(["--T", "4", "--target", "0.015,0.004,-0.04,0,0"]).starts
    6
    """
    ap.add_argument("--nu", type=float, default=2.0, help="drag ratio (default 2)")
    ap.add_argument("--k", type=float, default=1.0, help="joint stiffness (default 1)")
    ap.add_argument("--ko", type=float, default=0.0, help="odd modulus (default 0)")
    ap.add_argument("--T", type=float, required=True, help="the horizon")
    ap.add_argument("--target", action="append", default=[], metavar="X,Y,THETA,AM1,AP1",
                    help="one target state (repeat for more; neighbours one after another)")
    ap.add_argument("--file", help="a text file of targets, five numbers a line")
    ap.add_argument("--starts", type=int, default=6, help="control loops tried at each target (default 6)")
    ap.add_argument("--continuation", type=int, default=2, help="earlier targets whose solutions start each one "
                    "(default 2)")
    ap.add_argument("--nodes", type=int, default=40, help="shooting nodes (default 40)")
    ap.add_argument("--out", help="write the JSON here (default: standard output)")


def run_cli(args) -> int:
    """``oddswim synthesis`` on parsed arguments: the JSON, and exit status 2 for bad input or
    when no start converges.

    Parameters
    ----------
    args : argparse.Namespace
        From a parser with :func:`add_arguments`.

    Returns
    -------
    int
        0, or 2.

    Raises
    ------
    It raises nothing: errors are printed and give status 2.

    Examples
    --------
    >>> import argparse
    >>> ap = argparse.ArgumentParser()
    >>> add_arguments(ap)
    >>> run_cli(ap.parse_args(["--T", "1"]))
    2
    """
    import sys

    from .. import Swimmer
    from .targets import target_synthesis

    try:
        rows = read_rows(args.target, args.file, "--target", "x,y,theta,alpha_m1,alpha_p1")
        r = target_synthesis(Swimmer(args.nu, args.k, args.ko), rows, args.T, starts=args.starts,
                             continuation=args.continuation, nodes=args.nodes)
    except (ValueError, OSError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    doc = [{"target": list(map(float, q)), "cost": float(c), "winner": w, "candidates": int(n),
            "default_cost": float(d), "local": bool(loc), "refined": bool(ref), "conjugate_time": json_time(t)}
           for q, c, w, n, d, loc, ref, t in zip(r.targets, r.cost, r.winner, r.candidates, r.default_cost, r.local,
                                                 r.refined, r.conjugate_time)]
    return emit_json(doc, args.out)


def synthesis_main(argv=None) -> int:
    """``oddswim synthesis`` as a program: from rest, for each target, the cheapest converged
    minimum of the steering problem over ``--starts`` loops, continuation and the reflection,
    beside ``steer``'s default, as JSON (``conjugate_time`` is null where the winner's
    Pontryagin refinement failed).

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default: the command line's).

    Returns
    -------
    int
        The exit status: 0, or 2 for bad input or when no start converges.

    Raises
    ------
    SystemExit
        From argparse, for unknown options.

    Examples
    --------
    >>> import json, os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "synthesis.json")
    >>> synthesis_main(["--target", "0.01,0,0,0,0", "--T", "1", "--nodes", "6", "--starts", "2", "--out", path])
    0
    >>> row = json.load(open(path))[0]
    >>> row["cost"] <= row["default_cost"], row["candidates"]
    (True, 2)
    """
    import argparse

    ap = argparse.ArgumentParser(prog="oddswim synthesis", description=DESCRIPTION, epilog=EPILOG)
    add_arguments(ap)
    return run_cli(ap.parse_args(argv))
