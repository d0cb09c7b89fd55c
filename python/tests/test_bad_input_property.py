"""Arbitrary input to every public function, in a child process with a wall-clock limit: an
abort or a hang there is a failed test here, not a dead test run (``bad_input_driver.py`` says
what each call must do)."""

import os
import subprocess
import sys

import pytest

pytest.importorskip("hypothesis")

DRIVER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bad_input_driver.py")
BUDGET = 90  # seconds of property testing; the child is killed at twice that


def test_no_input_panics_aborts_hangs_or_gives_non_finite_numbers():
    try:
        run = subprocess.run([sys.executable, DRIVER, str(BUDGET)], capture_output=True, text=True, timeout=2 * BUDGET)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"the driver hung (killed after {2 * BUDGET} s); its output:\n{e.stdout}\n{e.stderr}")
    assert run.returncode == 0, f"exit {run.returncode} (a negative code is a signal: an abort)\n{run.stdout}\n{run.stderr[-5000:]}"
    assert run.stdout.strip().endswith("passed, 0 failed"), run.stdout
