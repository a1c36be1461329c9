"""The `oddswim` command installed by pip: the Rust command line, run inside the extension."""

import sys

from . import _core


def main() -> None:
    # The optimiser drives scipy, the curvature maps numpy's FFT, the Cartan times scipy's
    # elliptic functions, the target synthesis scipy's optimiser and a range search
    # dask.distributed, so those live in Python; the rest is the Rust CLI.
    if sys.argv[1:2] == ["optimise"]:
        from .optimal import main as optimise

        raise SystemExit(optimise(sys.argv[2:]))
    if sys.argv[1:2] == ["curvature"]:
        from .connection import main as curvature

        raise SystemExit(curvature(sys.argv[2:]))
    if sys.argv[1:2] == ["cartan"]:
        from .synthesis import main as cartan

        raise SystemExit(cartan(sys.argv[2:]))
    if sys.argv[1:2] == ["synthesis"]:
        from .synthesis.targets_cli import synthesis_main

        raise SystemExit(synthesis_main(sys.argv[2:]))
    args = sys.argv[2:]
    if sys.argv[1:2] == ["certify"] and _range_search(args):
        from .certify import main as certify_range

        raise SystemExit(certify_range(args))
    raise SystemExit(_core.cli_main(["oddswim", *sys.argv[1:]]))


def _range_search(args) -> bool:
    """A range search (not a check, not help): its slabs run on dask.distributed, in Python."""
    given = {a.split("=", 1)[0] for a in args}
    return "--nu-max" in given and not given & {"--check", "--check-all", "--help", "-h"}


if __name__ == "__main__":
    main()
