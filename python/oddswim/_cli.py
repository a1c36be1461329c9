"""The `oddswim` command installed by pip: the Rust command line, run inside the extension."""

import sys

from . import _core


def main() -> None:
    raise SystemExit(_core.cli_main(["oddswim", *sys.argv[1:]]))


if __name__ == "__main__":
    main()
