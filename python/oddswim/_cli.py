"""The `oddswim` command installed by pip: the Rust command line, run inside the extension."""

import sys

from . import _core


def main() -> None:
    # The optimiser drives scipy and the curvature maps numpy's FFT, so those subcommands live in
    # Python; the rest is the Rust CLI.
    if sys.argv[1:2] == ["optimise"]:
        from .optimal import main as optimise

        raise SystemExit(optimise(sys.argv[2:]))
    if sys.argv[1:2] == ["curvature"]:
        from .connection import main as curvature

        raise SystemExit(curvature(sys.argv[2:]))
    raise SystemExit(_core.cli_main(["oddswim", *sys.argv[1:]]))


if __name__ == "__main__":
    main()
