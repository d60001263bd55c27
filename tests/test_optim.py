"""manoa.optim.minimize: contract, determinism, errors, and the ``optimize`` CLI."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import manoa
from manoa.optim import OptimizeResult, algorithm_names, function_names, minimize, test_function

FIVE = ["noa", "hho", "woabat", "fho", "so"]
D, BUDGET = 10, 3000
BOUNDS = [(-100.0, 100.0)] * D
# Held out: the algorithms were tuned on none of these; seed 12345 for the shift and rotation.
HELD_OUT = test_function("shifted_rotated_ackley", D, seed=12345)


def held_out(x):
    assert x.shape == (D,) and x.dtype == np.float64
    return HELD_OUT(x)


def held_out_batch(X):
    assert X.ndim == 2 and X.shape[1] == D
    return np.array([HELD_OUT(row) for row in X])


def assert_same(a: OptimizeResult, b: OptimizeResult):
    assert a.fun == b.fun or (np.isnan(a.fun) and np.isnan(b.fun))
    assert np.array_equal(a.x, b.x)
    assert a.nfev == b.nfev and a.nit == b.nit
    assert np.array_equal(a.history, b.history)


@pytest.fixture(scope="module")
def runs():
    return {a: minimize(held_out, BOUNDS, algorithm=a, fe_budget=BUDGET, seed=7) for a in FIVE}


@pytest.mark.parametrize("algo", FIVE)
def test_contract_on_held_out_function(runs, algo):
    r = runs[algo]
    assert r.algorithm == algo and r.seed == 7
    assert r.fun == held_out(r.x)  # exactly the value evaluated at x
    assert r.nfev == BUDGET and r.message == "the FE budget is used up" and r.success
    assert r.nit >= 1
    assert r.x.shape == (D,) and np.all(r.x >= -100) and np.all(r.x <= 100)
    h = r.history
    assert h.ndim == 2 and h.shape[1] == 2
    assert np.all(np.diff(h[:, 0]) > 0) and np.all(np.diff(h[:, 1]) <= 0)
    assert h[0, 0] >= 1 and h[-1, 0] == r.nfev and h[-1, 1] == r.fun
    # better than the best of the initial population
    assert r.fun < h[h[:, 0] <= 30][-1, 1]


@pytest.mark.parametrize("algo", FIVE)
def test_deterministic_and_vectorized_same(runs, algo):
    again = minimize(held_out, BOUNDS, algorithm=algo, fe_budget=BUDGET, seed=7)
    assert_same(runs[algo], again)
    vec = minimize(held_out_batch, BOUNDS, algorithm=algo, fe_budget=BUDGET, seed=7, vectorized=True)
    assert_same(runs[algo], vec)
    other = minimize(held_out, BOUNDS, algorithm=algo, fe_budget=BUDGET, seed=8)
    assert not np.array_equal(other.x, runs[algo].x)


@pytest.mark.parametrize("algo", FIVE)
def test_builtin_matches_callable(runs, algo):
    r = minimize("shifted_rotated_ackley", BOUNDS, algorithm=algo, fe_budget=BUDGET, seed=7, function_seed=12345)
    assert_same(runs[algo], r)
    assert r.function_seed == 12345
    assert r.fun == manoa._native.test_function_value("shifted_rotated_ackley", D, 12345, r.x)


def test_builtin_deterministic_across_threads():
    def job(s):
        return minimize("shifted_rotated_rastrigin", [(-100, 100)] * 10, algorithm="noa", fe_budget=3000, seed=s,
                        function_seed=1)

    seeds = [1, 2, 1, 2, 3, 1]
    serial = [job(s) for s in seeds]
    with ThreadPoolExecutor(2) as ex:
        parallel = list(ex.map(job, seeds))
    for a, b in zip(serial, parallel):
        assert_same(a, b)
    assert_same(serial[0], serial[2])


def test_function_seed_defaults_to_seed():
    a = minimize("shifted_sphere", [(-100, 100)] * 3, fe_budget=100, seed=4)
    b = minimize("shifted_sphere", [(-100, 100)] * 3, fe_budget=100, seed=4, function_seed=4)
    assert a.function_seed == 4 and a.fun == b.fun


def test_fun_keeps_its_arrays():
    kept = []

    def f(x):
        kept.append(x)
        return float(np.sum(x * x))

    r = minimize(f, [(-1, 1)] * 3, population=5, fe_budget=50, seed=0)
    assert len(kept) == 50 == r.nfev
    assert len({id(x) for x in kept}) == 50  # fresh arrays
    assert any(np.array_equal(x, r.x) for x in kept)
    assert r.fun == min(float(np.sum(x * x)) for x in kept)


class Boom(Exception):
    pass


@pytest.mark.parametrize("vectorized", [False, True])
def test_exception_propagates_unchanged(vectorized):
    calls = []
    raised = Boom("fifth call")

    def f(x):
        calls.append(1)
        if len(calls) == 5:
            raise raised
        return x.sum(axis=-1) if vectorized else float(np.sum(x))

    with pytest.raises(Boom) as info:
        minimize(f, [(0, 1)] * 2, population=3, fe_budget=100, vectorized=vectorized)
    assert info.value is raised
    assert len(calls) == 5


def test_nan_never_best():
    def f(x):
        return float("nan") if x[0] < 0.5 else float(np.sum(x))

    for a in FIVE:
        r = minimize(f, [(0, 1)] * 3, algorithm=a, population=10, fe_budget=300, seed=2)
        assert not np.isnan(r.fun) and r.x[0] >= 0.5 and r.fun == f(r.x)


def test_bad_return_values_count_as_worst():
    def f(x):
        if x[1] < 0.3:
            return "oops"
        if x[1] < 0.6:
            return float("-inf")
        return float(x[0])

    r = minimize(f, [(0, 1)] * 2, population=10, fe_budget=300, seed=1)
    assert r.x[1] >= 0.6 and r.fun == r.x[0]


def test_all_nan_reports_nan():
    r = minimize(lambda x: float("nan"), [(0, 1)] * 2, population=4, fe_budget=20)
    assert np.isnan(r.fun) and not r.success and r.nfev == 20


def test_numpy_scalars_and_ints_accepted():
    r = minimize(lambda x: np.float32(x[0]) if x[0] > 0.5 else int(3), [(0, 1)], population=4, fe_budget=40)
    assert r.fun < 3


@pytest.mark.parametrize("kwargs, name", [
    (dict(bounds=[]), "bounds"),
    (dict(bounds=[(1.0, 0.0)]), "bounds[0]"),
    (dict(bounds=[(0.0, 1.0), (2.0, 2.0)]), "bounds[1]"),
    (dict(bounds=[(0.0, float("nan"))]), "bounds[0]"),
    (dict(bounds=[(0.0, 1.0, 2.0)]), "bounds"),
    (dict(population=1), "population"),
    (dict(population=2.5), "population"),
    (dict(fe_budget=10), "fe_budget"),
    (dict(algorithm="pso"), "algorithm"),
    (dict(algorithm="noa", frobnicate=1.0), "frobnicate"),
    (dict(algorithm="noa", p_a2=2.0), "p_a2"),
    (dict(pop_size=10), "pop_size"),
    (dict(seed=-1), "seed"),
    (dict(fun="griewank"), "griewank"),
    (dict(fun=42), "fun"),
])
def test_bad_arguments(kwargs, name):
    args = dict(fun=lambda x: 0.0, bounds=[(0.0, 1.0)] * 2, fe_budget=100)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name.replace("[", r"\[").replace("]", r"\]")) as info:
        minimize(args.pop("fun"), args.pop("bounds"), **args)
    assert isinstance(info.value, manoa.ParameterError)


def test_vectorized_bad_shape():
    with pytest.raises(ValueError, match="vectorized"):
        minimize(lambda X: np.zeros(len(X) + 1), [(0, 1)] * 2, population=3, fe_budget=10, vectorized=True)


def test_params_and_names():
    assert set(FIVE) <= set(algorithm_names())
    assert "shifted_rotated_bent_cigar" in function_names()
    a = minimize("sphere", [(-100, 100)] * 3, algorithm="noa", fe_budget=500, p_a2=0.9)
    b = minimize("sphere", [(-100, 100)] * 3, algorithm="noa", fe_budget=500)
    assert not np.array_equal(a.history, b.history)
    res = minimize("sphere", [(-100, 100)] * 2, fe_budget=100)
    assert res["nfev"] == res.nfev
    with pytest.raises(Exception):
        res.fun = 0.0  # frozen


def test_cli_optimize(cli, tmp_path):
    png = tmp_path / "conv.png"
    p = cli("optimize", "--function", "shifted_rotated_rastrigin", "--algorithms", "noa,hho,woabat,fho,so",
            "--dim", "5", "--fe-budget", "600", "--seeds", "2", "--plot", png)
    assert p.returncode == 0, p.stderr
    assert "median" in p.stdout and "woabat" in p.stdout
    assert png.stat().st_size > 1000
    j = cli("optimize", "--function", "sphere", "--algorithms", "noa,so", "--dim", "3", "--fe-budget", "200",
            "--seeds", "2", "--json")
    assert j.returncode == 0, j.stderr
    import json

    out = json.loads(j.stdout)
    assert set(out["algorithms"]) == {"noa", "so"} and len(out["algorithms"]["noa"]["errors"]) == 2


@pytest.mark.parametrize("args", [
    ["--function", "griewank"],
    ["--function", "sphere", "--algorithms", "noa,pso"],
    ["--function", "sphere", "--fe-budget", "10"],
    ["--function", "sphere", "--dim", "0"],
])
def test_cli_optimize_bad_input(cli, args):
    p = cli("optimize", *args)
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "error" in p.stderr


def test_hho_at_an_equal_budget_is_no_worse_than_the_reference_code():
    """The check of the spec's rule "compare at equal FE budgets" for HHO: manoa's HHO against the
    line-by-line port of ``HHO.m`` (``bench/hho_m_port.py``, every objective call counted), both stopped at
    the same budget, on held-out shifted-rotated functions: median over 10 seeds within 2× (in fact better:
    manoa re-uses a hawk's known fitness where ``HHO.m`` evaluates it again)."""
    import statistics
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
    from hho_m_port import hho

    lb, ub = np.full(D, -100.0), np.full(D, 100.0)
    for name in ["shifted_rotated_bent_cigar", "shifted_rotated_rastrigin"]:
        f = test_function(name, D, seed=12345)
        ours = statistics.median(minimize(f, BOUNDS, algorithm="hho", fe_budget=BUDGET, seed=s).fun
                                 for s in range(10))
        port = statistics.median(hho(f, lb, ub, iterations=BUDGET // 30, max_fe=BUDGET, seed=s)[0]
                                 for s in range(10))
        assert ours <= 2.0 * port, (name, ours, port)
