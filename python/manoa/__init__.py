"""manoa — fast multi-robot path planning (MANOA, NOA and peers, A*, Theta*, exact optima, DWA/IDWA).

The coordinate convention: world metres, x right, y up, origin at the lower-left corner of the map;
cell (i, j) is column i, row j counted from the bottom; its centre is ((i + 0.5)·res, (j + 0.5)·res).
"""

from . import _native
from .exceptions import Error, MapError, ParameterError, PointError

__version__ = _native.__version__

__all__ = ["Error", "MapError", "ParameterError", "PointError", "__version__"]
