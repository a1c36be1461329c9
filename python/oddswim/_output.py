"""What the Python subcommands share: JSON written to a file or to standard output."""

from __future__ import annotations

import json
import math
from typing import Optional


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
