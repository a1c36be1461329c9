"""What the Python subcommands share: rows of numbers read from repeated options and a file,
and JSON written to a file or to standard output."""

from __future__ import annotations

import json
import math
from typing import List, Optional, Sequence


def json_time(t: float) -> Optional[float]:
    """A time as JSON: null where there is none (inf) or none is known (NaN)."""
    return None if not math.isfinite(t) else float(t)


def emit_json(doc, out: Optional[str], indent: int = 1) -> int:
    """Write doc as JSON to the file out, or print it when out is None; the exit status 0."""
    text = json.dumps(doc, indent=indent)
    if out:
        with open(out, "w") as f:
            f.write(text + "\n")
    else:
        print(text)
    return 0


def read_rows(texts: Sequence[str], file: Optional[str], option: str, fields: str) -> List[List[float]]:
    """The rows given as comma-separated ``option`` values, then those of a text file (one row
    of numbers a line), each of len(fields.split(",")) numbers; ValueError naming the option,
    or the file, for a bad row, and when there is no row at all."""
    import numpy as np

    width = len(fields.split(","))
    rows = []
    for text in texts:
        try:
            row = [float(p) for p in text.split(",")]
        except ValueError:
            row = []
        if len(row) != width:
            raise ValueError(f"{option} takes {width} numbers {fields}, got {text!r}")
        rows.append(row)
    if file:
        table = np.loadtxt(file, ndmin=2)
        if table.shape[1] != width:
            raise ValueError(f"--file {file}: rows of {width} numbers expected, got {table.shape[1]}")
        rows.extend(table.tolist())
    if not rows:
        raise ValueError(f"no {option.lstrip('-')}: give {option} or --file")
    return rows
