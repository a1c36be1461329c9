import os
import pathlib
import sys

# The independent NumPy / mpmath baselines live beside the benchmarks.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "benches"))

# hypothesis: random draws on a developer's machine; in CI (.ci/run sets
# ODDSWIM_HYPOTHESIS_PROFILE=ci) the same examples on every run, from a fixed seed, and no
# example database, so that a commit passes or fails the same way on every machine. Failing
# draws found at random are pinned with @example next to their tests.
from hypothesis import settings  # noqa: E402

settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.register_profile("dev", print_blob=True)
settings.load_profile(os.environ.get("ODDSWIM_HYPOTHESIS_PROFILE", "dev"))
