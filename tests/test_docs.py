"""The examples in manoa's docstrings run as tests."""

import doctest
import importlib

import pytest

MODULES = ["manoa.planning", "manoa.optim", "manoa.report", "manoa.experiments.runner"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    mod = importlib.import_module(name)
    failures, _ = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert failures == 0
