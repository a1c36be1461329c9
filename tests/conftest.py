import pathlib
import sys

# The independent NumPy / mpmath baselines live beside the benchmarks.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "benches"))
