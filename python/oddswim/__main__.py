"""``python -m oddswim reproduce [--out DIR] [--grid N]``: the main job; ``python -m oddswim optimise``: one optimal stroke."""

import sys

from .reproduce import main

if __name__ == "__main__":
    sys.exit(main())
