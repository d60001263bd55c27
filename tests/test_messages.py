"""Numbers in error messages: at most 6 significant digits, no float noise (``0.12999999999999942``,
``19.200000000000003``, a 309-digit ``1e308``); a missing map is named once."""

import re

import numpy as np
import pytest

import manoa
from manoa._numbers import fmt, tidy

NOISE = re.compile(r"\d\.\d{7,}|\d{21,}")


@pytest.mark.parametrize("v, text", [(0.12999999999999942, "0.13"), (19.200000000000003, "19.2"), (1e308, "1e308"),
                                     (123456.7, "123457"), (2.5e-7, "2.5e-7"), (-3.0, "-3"), (float("inf"), "inf")])
def test_fmt(v, text):
    assert fmt(v) == text


def test_tidy_leaves_paths_seeds_and_short_numbers():
    msg = "run-0.30000000000000004/x.yaml:3: seed 18446744073709551615, radius 0.25 m"
    assert tidy(msg) == msg
    assert tidy("radius 0.30000000000000004 m") == "radius 0.3 m"


def test_core_messages_have_no_float_noise():
    m = manoa.GridMap.from_array(np.zeros((10, 384), dtype=bool), resolution=0.05)  # 19.200000000000003 m wide
    with pytest.raises(manoa.PointError) as e:
        manoa.plan(m, (100.0, 1e308), (1.0, 0.2))
    assert "[0, 19.2] × [0, 0.5] m" in str(e.value) and "(100, 1e308)" in str(e.value)
    with pytest.raises(manoa.PointError) as e:
        manoa.plan(m, (0.13, 0.25), (1.0, 0.25), clearance=0.2)
    assert not NOISE.search(str(e.value)), str(e.value)


def test_cli_messages_have_no_float_noise(cli, tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text("map: {width: 10, height: 10, coverage: 0.0, seed: 1, resolution_m: 0.1}\n"
                     "robots: [{start: [0.35, 0.35, 0], goal: [0.9, 0.9], radius_m: 1e308}]\n"
                     "obstacles: {count: 0, radius_m: 0.3, speed_mps: 0.3, seed: 1}\nplanner: {name: idwa}\n")
    r = cli("simulate", scene)
    assert r.returncode == 2 and "1e308" in r.stderr and not NOISE.search(r.stderr), r.stderr


def test_missing_map_is_named_once(cli, tmp_path):
    r = cli("plan", tmp_path / "nothere.map", "--start", "1", "1", "--goal", "2", "2")
    assert r.returncode == 2 and r.stderr.count("nothere.map") == 1, r.stderr


def test_docstring_examples_of_the_helpers():
    import doctest

    import manoa._numbers
    import manoa.replay

    for mod in (manoa._numbers, manoa.replay):
        assert doctest.testmod(mod).failed == 0
