"""``python -m oddswim reproduce [--out DIR] [--quick]``: the main job."""

import sys

from .reproduce import main

if __name__ == "__main__":
    sys.exit(main())
