"""manoa — fast multi-robot path planning (MANOA, NOA and peers, A*, Theta*, exact optima, DWA/IDWA).

Coordinate convention: metres in the map frame, x right, y up; the map's lower-left corner lies at
``GridMap.origin`` (a ROS map's YAML ``origin``; ``(0, 0)`` for Moving AI, ASCII and arrays unless given).
Cell (i, j) is column i, row j counted from the bottom, with its centre at
origin + ((i + 0.5)·res, (j + 0.5)·res). Traces keep positions relative to the lower-left corner and carry
the origin in their header (``map.origin``).
Arrays (``GridMap.to_array``/``from_array``) use the image layout: row 0 is the top row.
"""

from . import _native
from ._native import GridMap
from .exceptions import Error, MapError, ParameterError, PointError
from . import optim
from .planning import Plan, plan
from .scenario import Scenario, ScenarioError, load_scenario
from .simulate import SimulationResult, simulate

__version__ = _native.__version__

__all__ = ["optim", "Error", "GridMap", "MapError", "ParameterError", "Plan", "PointError", "plan", "Scenario", "ScenarioError", "SimulationResult", "load_scenario", "simulate",
           "__version__"]
