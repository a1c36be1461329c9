"""``python -m oddswim reproduce [--out DIR] [--grid N]``: the main job (:mod:`oddswim.reproduce`);
``python -m oddswim optimise``: one energy-optimal stroke, as JSON (:mod:`oddswim.optimal`);
``python -m oddswim curvature``: the connection's curvature maps (:mod:`oddswim.connection`);
``python -m oddswim cartan``: Maxwell, cut and conjugate times on the Cartan group (:mod:`oddswim.synthesis`);
``python -m oddswim synthesis``: the cheapest steering minimum found for each target
(:mod:`oddswim.synthesis.targets_cli`)."""

from __future__ import annotations

import argparse
import pathlib
import sys


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m oddswim",
                                 description="The oddswim engine's main job and its optimiser.")
    sub = ap.add_subparsers(dest="command", required=True)
    rp = sub.add_parser("reproduce", help="write the paper's figures and REPORT.md")
    rp.add_argument("--out", default="oddswim-report", help="output directory (default: %(default)s)")
    rp.add_argument("--grid", type=int, default=512, help="det L heatmap resolution (default: %(default)s)")
    from .optimal import add_arguments, run_cli

    add_arguments(sub.add_parser("optimise", help="one energy-optimal stroke, as JSON"))
    from . import connection

    connection.add_arguments(sub.add_parser("curvature", help="the connection's curvature maps, as .npz"))
    from . import synthesis

    synthesis.add_arguments(sub.add_parser("cartan", help="cut and conjugate times on the Cartan group, as JSON"))
    from .synthesis import targets_cli

    targets_cli.add_arguments(sub.add_parser("synthesis", help="the cheapest steering minimum found for each target, "
                                             "as JSON", description=targets_cli.DESCRIPTION,
                                             epilog=targets_cli.EPILOG))
    args = ap.parse_args(argv)
    if args.command == "optimise":
        return run_cli(args)
    if args.command == "curvature":
        return connection.run_cli(args)
    if args.command == "cartan":
        return synthesis.run_cli(args)
    if args.command == "synthesis":
        return targets_cli.run_cli(args)
    if args.grid < 2:
        ap.error(f"--grid must be at least 2, got {args.grid}")
    from .reproduce import FiguresFailed, reproduce

    try:
        claims = reproduce(args.out, args.grid)
    except FiguresFailed as e:
        print((pathlib.Path(args.out) / "REPORT.md").read_text())
        print(f"error: {e}", file=sys.stderr)
        return 1
    report = (pathlib.Path(args.out) / "REPORT.md").read_text()
    print(report)
    errors = [c.name for c in claims if c.verdict == "error"]
    print(f"wrote {args.out}/REPORT.md, its figures and certificates ({len(claims)} claims)")
    if errors:
        print(f"error: {len(errors)} claim(s) raised: {', '.join(errors)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
