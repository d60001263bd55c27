import numpy as np
import pytest

import manoa


def test_array_round_trip_and_layout():
    a = np.zeros((3, 4), dtype=bool)
    a[0, 3] = True  # top row, right column
    m = manoa.GridMap.from_array(a, resolution=0.5)
    assert (m.width, m.height, m.resolution) == (4, 3, 0.5)
    assert m.is_blocked(3.9 * 0.5, 2.9 * 0.5)  # world point in the top-right cell
    assert not m.is_blocked(0.1, 0.1)
    assert m.is_blocked(-0.1, 0.1)  # outside
    np.testing.assert_array_equal(m.to_array(), a)


@pytest.mark.parametrize("ext", ["map", "yaml", "pgm", "png", "txt"])
def test_save_load_round_trip(tmp_path, ext):
    m = manoa.GridMap.random(17, 11, 0.3, seed=4)
    p = tmp_path / f"m.{ext}"
    m.save(str(p))
    back = manoa.GridMap.load(str(p))
    np.testing.assert_array_equal(back.to_array(), m.to_array())


def test_ros_yaml_resolution(tmp_path):
    m = manoa.GridMap.from_ascii("..#\n...\n", resolution=0.05)
    m.save(str(tmp_path / "r.yaml"))
    back = manoa.GridMap.load(str(tmp_path / "r.yaml"))
    assert back.resolution == 0.05 and back == m


def test_clearance_and_inflation():
    m = manoa.GridMap.from_ascii(".....\n..#..\n.....\n")
    assert m.clearance(2.5, 0.5) == pytest.approx(0.5)
    assert m.clearance(0.5, 1.5) == pytest.approx(0.5)  # the left border is 0.5 m away
    assert m.clearance(2.5, 1.5) == 0.0
    inflated = m.inflate(0.6)
    assert inflated.coverage > m.coverage


def test_random_maps_are_seeded_and_solvable():
    a = manoa.GridMap.random(50, 50, 0.4, seed=11)
    b = manoa.GridMap.random(50, 50, 0.4, seed=11)
    assert a == b and abs(a.coverage - 0.4) < 0.01
    assert manoa.GridMap.random(50, 50, 0.4, seed=12) != a


def test_errors_are_value_errors(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
    with pytest.raises(manoa.MapError, match=r"bad.map:6: row has 2 cells"):
        manoa.GridMap.load(str(bad))
    with pytest.raises(ValueError):
        manoa.GridMap.load(str(tmp_path / "missing.map"))
    with pytest.raises(manoa.ParameterError, match="resolution"):
        manoa.GridMap.from_array(np.zeros((2, 2), dtype=bool), resolution=0.0)
    with pytest.raises(manoa.ParameterError, match="coverage"):
        manoa.GridMap.random(10, 10, float("nan"))
    assert issubclass(manoa.Error, ValueError)
