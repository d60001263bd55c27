"""Continuous optimizers (NOA, MANOA's weighted NOA, HHO, WOABAT, FHO, SO) in the spirit of ``scipy.optimize``.

The optimizers live in Rust (``manoa-optim``); this module validates arguments and wraps the result.

Example
-------
>>> import numpy as np
>>> from manoa.optim import minimize
>>> res = minimize(lambda x: float(np.sum((x - 1.0) ** 2)), [(-5, 5)] * 3, fe_budget=2000, seed=1)
>>> res.nfev <= 2000 and res.fun < 1e-2
True
>>> res2 = minimize("shifted_rastrigin", [(-100, 100)] * 10, algorithm="so", fe_budget=3000, seed=1)
>>> res2.algorithm, res2.nfev
('so', 3000)
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from .exceptions import ParameterError

__all__ = ["OptimizeResult", "TestFunction", "algorithm_names", "function_names", "minimize", "test_function"]

TestFunction = _native.TestFunction

_STOP_MESSAGES = {
    "budget": "the FE budget is used up",
    "target": "the target cost was reached",
    "max_iterations": "the maximum number of passes was reached",
}


@dataclass(frozen=True)
class OptimizeResult:
    """The outcome of :func:`minimize` (attribute names as in ``scipy.optimize.OptimizeResult``).

    Attributes
    ----------
    x : numpy.ndarray
        Best point found (over every evaluation), shape ``(D,)``.
    fun : float
        The objective's value at ``x``, exactly as it was returned when ``x`` was evaluated (NaN only if
        every evaluation returned NaN or no number).
    nfev : int
        Evaluations used, the initial population included (``nfev <= fe_budget``).
    nit : int
        Passes (iterations) of the algorithm.
    history : numpy.ndarray
        Shape ``(k, 2)``: rows ``(FEs used, best cost so far)``, one per improvement of the best point plus
        a last row at ``nfev``; FEs strictly increase and the cost never increases.
    algorithm : str
        Registry name of the algorithm.
    seed : int
        The run's seed.
    success : bool
        Whether a finite best cost was found.
    message : str
        Why the run stopped.
    function_seed : int or None
        For a built-in function, the seed of its shift and rotation.

    Example
    -------
    >>> res = minimize("sphere", [(-100, 100)] * 2, fe_budget=500)
    >>> bool(res.history[-1, 0] == res.nfev)
    True
    """

    x: np.ndarray
    fun: float
    nfev: int
    nit: int
    history: np.ndarray
    algorithm: str
    seed: int
    success: bool
    message: str
    function_seed: Optional[int] = None

    def __getitem__(self, key: str) -> Any:  # scipy-style ``res["x"]``
        return getattr(self, key)


def algorithm_names() -> List[str]:
    """Names accepted by ``minimize(algorithm=...)``: ``noa``, ``noa-seed``, ``manoa-weight``, ``hho``, …

    >>> "hho" in algorithm_names()
    True
    """
    return list(_native.algorithm_names())


def function_names() -> List[str]:
    """Names of the built-in test functions, ``[shifted_][rotated_]<base>`` (base: sphere, rastrigin, ackley,
    rosenbrock, bent_cigar, schwefel).

    >>> "shifted_rotated_rastrigin" in function_names()
    True
    """
    return list(_native.function_names())


def test_function(name: str, dim: int, seed: int = 0) -> "TestFunction":
    """A built-in test function as a Python callable on a 1-D array (evaluated in Rust).

    ``seed`` draws the shift and the rotation; the minimum value is 0 at ``f.optimum()``.

    >>> f = test_function("shifted_rotated_ackley", 5, seed=3)
    >>> abs(f(f.optimum())) < 1e-9
    True
    """
    return _native.TestFunction(name, int(dim), int(seed))


test_function.__test__ = False  # not a pytest test


def _whole(name: str, value: Any, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(f"{name} = {value!r}: expected a whole number")
    if value < minimum:
        raise ParameterError(f"{name} = {value}: must be at least {minimum}")
    return int(value)


def _bounds(bounds: Any) -> Tuple[List[float], List[float]]:
    try:
        b = np.asarray(bounds, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError("bounds: expected a sequence of (low, high) pairs") from None
    if b.size == 0:
        raise ParameterError("bounds: empty; give one (low, high) pair per dimension")
    if b.ndim != 2 or b.shape[1] != 2:
        raise ParameterError(f"bounds: expected a sequence of (low, high) pairs, got shape {b.shape}")
    for j, (lo, hi) in enumerate(b):
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise ParameterError(f"bounds[{j}] = ({lo}, {hi}): not finite")
        if lo >= hi:
            raise ParameterError(f"bounds[{j}] = ({lo}, {hi}): low must be below high")
    return b[:, 0].tolist(), b[:, 1].tolist()


def minimize(
    fun: Union[str, Callable[[np.ndarray], float]],
    bounds: Sequence[Tuple[float, float]],
    algorithm: str = "noa",
    population: int = 30,
    fe_budget: int = 15000,
    seed: int = 0,
    vectorized: bool = False,
    *,
    function_seed: Optional[int] = None,
    **params: float,
) -> OptimizeResult:
    """Minimises ``fun`` over the box ``bounds`` with a metaheuristic.

    Parameters
    ----------
    fun : callable or str
        A Python callable ``fun(x) -> float`` on a 1-D float array of length ``D`` (a fresh array per call,
        so it may be kept); with ``vectorized=True``, ``fun(X) -> costs`` on a 2-D array with one candidate
        per row, returning a 1-D array of ``len(X)`` costs. NaN, ``-inf`` and results that are not numbers
        count as the worst cost (never the best). Or the **name** of a built-in function (see
        :func:`function_names`), of dimension ``len(bounds)``; the run then stays in Rust with the GIL
        released.
    bounds : sequence of (low, high)
        One finite interval ``low < high`` per dimension. Points are clipped into it before evaluation.
    algorithm : str
        One of :func:`algorithm_names`: ``noa`` (default), ``noa-seed``, ``manoa-weight``, ``hho``,
        ``woabat``, ``fho``, ``so``, ``random``.
    population : int
        Number of agents (``>= 2``; the registry's ``pop_size``).
    fe_budget : int
        Function evaluations allowed, the initial population included (``>= population``); never exceeded.
    seed : int
        Seed of the run: the same seed gives a bit-identical result.
    vectorized : bool
        Call ``fun`` on batches (2-D arrays). Evaluations happen in the same order, so a row-wise ``fun``
        gives the same result as with ``vectorized=False``.
    function_seed : int, optional
        For a built-in function, the seed of its shift and rotation; defaults to ``seed`` (pass a fixed
        value to compare several seeds on the same function).
    **params : float
        The algorithm's named parameters (e.g. ``p_a2=0.4`` for NOA, ``levy_scale=0.01`` for HHO).

    Returns
    -------
    OptimizeResult

    Raises
    ------
    manoa.ParameterError
        (a ``ValueError``) for bad arguments, naming the argument: empty, inverted or NaN bounds,
        ``population < 2``, ``fe_budget < population``, an unknown algorithm, parameter or function name.
    Exception
        Whatever ``fun`` raises propagates unchanged; the run stops at that evaluation.

    Examples
    --------
    >>> import numpy as np
    >>> res = minimize(lambda x: float(x @ x), [(-1, 2)] * 4, algorithm="hho", fe_budget=1000, seed=3)
    >>> res.fun == float(res.x @ res.x)
    True
    >>> batch = minimize(lambda X: (X * X).sum(axis=1), [(-1, 2)] * 4, algorithm="hho", fe_budget=1000,
    ...                  seed=3, vectorized=True)
    >>> batch.fun == res.fun
    True
    """
    low, high = _bounds(bounds)
    population = _whole("population", population, 2)
    fe_budget = _whole("fe_budget", fe_budget, 1)
    if fe_budget < population:
        raise ParameterError(f"fe_budget = {fe_budget}: must be at least the population ({population})")
    seed = _whole("seed", seed, 0)
    if function_seed is not None:
        function_seed = _whole("function_seed", function_seed, 0)
    if not isinstance(algorithm, str):
        raise ParameterError(f"algorithm = {algorithm!r}: expected a name (one of {', '.join(algorithm_names())})")
    if not isinstance(fun, str) and not callable(fun):
        raise ParameterError(f"fun: expected a callable or a built-in function name, got {type(fun).__name__}")
    clean: Dict[str, float] = {}
    for k, v in params.items():
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            raise ParameterError(f"{k} = {v!r}: expected a number")
        clean[k] = float(v)
    d = _native.minimize(fun, low, high, algorithm, population, fe_budget, seed, bool(vectorized), clean,
                         function_seed)
    fun_value = float(d["fun"])
    return OptimizeResult(
        x=d["x"], fun=fun_value, nfev=int(d["nfev"]), nit=int(d["nit"]), history=d["history"],
        algorithm=d["algorithm"], seed=seed, success=math.isfinite(fun_value),
        message=_STOP_MESSAGES.get(d["stop"], d["stop"]), function_seed=d["function_seed"],
    )
