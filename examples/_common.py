"""Where the examples write their figures: the directory given as the first argument, or '.'."""

import pathlib
import sys


def out_path(name: str) -> pathlib.Path:
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    out.mkdir(parents=True, exist_ok=True)
    return out / name
