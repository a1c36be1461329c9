"""mkdocs hook: the pages made from the code itself, so that they cannot drift from it.

- ``cli.md``: every ``<!-- cli-help: ARGS -->`` marker becomes the help text of
  ``oddswim ARGS --help``, as clap (or argparse, for ``python -m oddswim``) prints it;
- ``examples.md``: every ``<!-- example: NAME -->`` marker becomes the source of
  ``examples/NAME.py``.

A command that fails, or an example that does not exist, is an error: the build stops.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CLI = re.compile(r"<!-- cli-help: ?(.*?) -->")
EXAMPLE = re.compile(r"<!-- example: (\w+) -->")


def _help(args: str) -> str:
    words = args.split()
    if words and words[0] == "python-m":
        cmd = [sys.executable, "-m", "oddswim", *words[1:], "--help"]
    else:
        cmd = [sys.executable, "-m", "oddswim._cli", *words, "--help"]
    run = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {run.returncode}: {run.stderr}")
    return "```text\n" + run.stdout.rstrip() + "\n```"


def _example(name: str) -> str:
    path = ROOT / "examples" / f"{name}.py"
    if not path.is_file():
        raise FileNotFoundError(f"examples.md names examples/{name}.py, which does not exist")
    return f"`examples/{name}.py`:\n\n```python\n" + path.read_text().rstrip() + "\n```"


def on_page_markdown(markdown: str, page, config, files) -> str:
    markdown = CLI.sub(lambda m: _help(m.group(1)), markdown)
    return EXAMPLE.sub(lambda m: _example(m.group(1)), markdown)
