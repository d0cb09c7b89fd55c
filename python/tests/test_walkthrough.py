"""The book's walk-through (docs/src/results/walkthrough.md) is what python/examples/walkthrough.py
prints today: each step runs, and its shown output is its real output."""

import os
import subprocess
import sys

import pytest

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_the_books_walkthrough_is_the_scripts_output(robots):
    assert os.path.isdir(robots)
    script = os.path.join(ROOT, "python", "examples", "walkthrough.py")
    printed = subprocess.run([sys.executable, script], capture_output=True, text=True, check=True).stdout
    with open(os.path.join(ROOT, "docs", "src", "results", "walkthrough.md")) as f:
        page = f.read()
    assert printed.rstrip("\n") == page.rstrip("\n"), "docs/src/results/walkthrough.md is stale: run docs/regenerate"
    assert "converged" in page and "CGA -> DQ equal: True" in page
