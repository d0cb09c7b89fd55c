"""Shared fixtures: random configurations and the example-robot-data URDFs (installed from PyPI
at test time; the wheel carries only data, under cmeel.prefix)."""

import os
import site

import numpy as np
import pytest


def robots_dir():
    for base in site.getsitepackages():
        path = os.path.join(base, "cmeel.prefix", "share", "example-robot-data", "robots")
        if os.path.isdir(path):
            return path
    pytest.skip("example-robot-data is not installed")


@pytest.fixture
def rng():
    return np.random.default_rng(20261215)


@pytest.fixture
def robots():
    return robots_dir()
