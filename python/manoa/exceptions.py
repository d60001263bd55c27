"""manoa's exception hierarchy. ``Error`` derives from ``ValueError``."""

from ._native import Error, MapError, ParameterError, PointError

__all__ = ["Error", "MapError", "ParameterError", "PointError"]
