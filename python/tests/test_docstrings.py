"""The examples in the modules' documentation run and print what they show."""

import doctest

import pytest

import cdts
import cdts.cooperative
import cdts.dqrobotics


@pytest.mark.parametrize("module", [cdts, cdts.dq, cdts.cga, cdts.pga, cdts.cooperative, cdts.dqrobotics])
def test_module_examples_run(module):
    failed, attempted = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert attempted > 0 and failed == 0, module.__name__
