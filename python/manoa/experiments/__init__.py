"""The experiment registry: suite name → :class:`~manoa.experiments.runner.Suite`."""

from __future__ import annotations

from typing import Dict

from .runner import Suite, run_suite, trial_seed
from . import planners as _planners
from . import table2 as _table2
from . import table3 as _table3
from . import table4 as _table4
from . import fig6 as _fig6
from . import fleet as _fleet
from . import fig6_conflict as _fig6_conflict

SUITES: Dict[str, Suite] = {
    _planners.SUITE.name: _planners.SUITE,
    _table2.SUITE.name: _table2.SUITE,
    _table2.SUITE_MOVINGAI.name: _table2.SUITE_MOVINGAI,
    _table3.SUITE.name: _table3.SUITE,
    _table4.SUITE.name: _table4.SUITE,
    _fig6.SUITE.name: _fig6.SUITE,
    _fig6_conflict.SUITE.name: _fig6_conflict.SUITE,
    _fleet.SUITE.name: _fleet.SUITE,
}

__all__ = ["SUITES", "Suite", "run_suite", "trial_seed"]
