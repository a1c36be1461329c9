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

#: The longest test files, longest first (their test time in one run of the suite, in s). Under
#: pytest-xdist's --dist loadfile a file runs whole on one worker; xdist hands the files out by
#: their number of tests, so the main job's file (11 tests, 147 s) could come late and leave
#: the other worker idle at the end. Handing out the longest files first, and then the rest in
#: the order of collection, lets the short ones fill the gaps. The order changes no test's
#: outcome: every file builds its own fixtures.
LONGEST_FIRST = ("test_reproduce.py",       # 147: the main job again, its rows and certificates
                 "test_examples.py",        # 104: every example script
                 "test_certificate_file.py",  # 74: the committed range proofs re-checked
                 "test_steer.py",           # 71
                 "test_docs.py")            # 67: every docstring example, the site build


def pytest_configure(config):
    # xdist's own reordering (by number of tests) would undo the one below; older xdists have
    # no such option and keep the order of collection.
    if hasattr(config.option, "loadscopereorder"):
        config.option.loadscopereorder = False


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    # sorted() is stable: within a file, and among the other files, the order stays.
    items[:] = sorted(items, key=lambda item: rank.get(item.path.name, len(rank)))
