"""Size limits (issue 13 item 1, issue 12 item 4): every size, budget and count a user can give is refused
beyond its limit (``manoa_core::limits``, ``manoa_optim::limits``) quickly, with exit status 2 and one line naming
the key and the limit — no hang, traceback, panic or abort."""

import json
import struct
import time
import zlib

import pytest

import manoa

#: Every hard input below must end within this many seconds (the issue's bound is 30 s).
BOUND_S = 20


def refused(cli, *args, names, limit=None, cwd=None):
    """Runs the CLI, checks exit 2 within BOUND_S with one stderr line naming ``names`` (and ``limit``)."""
    t0 = time.monotonic()
    r = cli(*args, cwd=cwd, timeout=60)
    dt = time.monotonic() - t0
    assert r.returncode == 2, (r.returncode, r.stdout[-500:], r.stderr[-2000:])
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    msg = lines[0]
    assert "Traceback" not in msg and "panic" not in msg.lower(), msg
    for n in names:
        assert n in msg, msg
    if limit is not None:
        assert str(limit) in msg, msg
    assert dt < BOUND_S, f"took {dt:.1f} s: {msg}"
    return msg


def png_header(width, height):
    """A PNG whose IHDR declares ``width × height`` grey pixels (and one empty IDAT)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"")) + chunk(b"IEND", b"")


# ---------------------------------------------------------------- maps (plan)

def test_movingai_header_beyond_the_cell_limit(cli, tmp_path):
    p = tmp_path / "big.map"
    p.write_text("type octile\nheight 20000\nwidth 20000\nmap\n.\n")
    refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["big.map:", "20000×20000"],
            limit=16777216)


def test_movingai_side_beyond_the_side_limit(cli, tmp_path):
    p = tmp_path / "long.map"
    p.write_text("type octile\nheight 1\nwidth 100000\nmap\n.\n")
    refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 0.5, names=["long.map", "100000×1"], limit=32768)


def test_pgm_header_beyond_the_cell_limit(cli, tmp_path):
    p = tmp_path / "big.pgm"
    p.write_bytes(b"P5\n30000 30000\n255\n\x00")
    refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["big.pgm", "30000×30000"],
            limit=16777216)


def test_png_header_beyond_the_cell_limit(cli, tmp_path):
    p = tmp_path / "big.png"
    p.write_bytes(png_header(20000, 20000))
    refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["big.png", "20000×20000"],
            limit=16777216)


def test_ros_yaml_resolution_out_of_range(cli, tmp_path):
    (tmp_path / "m.pgm").write_bytes(b"P5\n3 2\n255\n" + bytes([254] * 6))
    y = tmp_path / "m.yaml"
    y.write_text("image: m.pgm\nresolution: 1.0e-300\n")
    refused(cli, "plan", y, "--start", 0.5, 0.5, "--goal", 1.5, 0.5, names=["m.yaml:2", "resolution"], limit="0.0001")


def test_ascii_row_beyond_the_side_limit(cli, tmp_path):
    p = tmp_path / "wide.txt"
    p.write_text("." * 40000 + "\n")
    refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 0.5, names=["wide.txt:1"], limit=32768)


def test_a_file_beyond_the_size_limit_is_not_read(cli, tmp_path):
    p = tmp_path / "huge.txt"
    with open(p, "wb") as f:
        f.truncate(300 << 20)  # sparse: no disk space used
    refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 0.5, names=["huge.txt"], limit=256 << 20)


def test_python_api_refuses_a_huge_random_map():
    t0 = time.monotonic()
    with pytest.raises(manoa.Error, match="16777216"):
        manoa.GridMap.random(20000, 20000, 0.3)
    with pytest.raises(manoa.Error, match="resolution"):
        manoa.GridMap.random(10, 10, 0.3, resolution=1e-300)
    assert time.monotonic() - t0 < BOUND_S


def test_a_large_generated_map_at_an_unreachable_coverage_ends(cli, tmp_path):
    """4096 × 4096 (the cell limit) at 90 % blocks: refused for the coverage, within the generator's proposal bound."""
    t0 = time.monotonic()
    with pytest.raises(manoa.Error, match="coverage"):
        manoa.GridMap.random(4096, 4096, 0.9, style="blocks", max_side=3)
    assert time.monotonic() - t0 < 60


# ---------------------------------------------------------------- scenarios (simulate)

def scenario(tmp_path, **changes):
    s = {"map": {"width": 12, "height": 10, "coverage": 0.0, "seed": 3},
         "robots": [{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}],
         "obstacles": {"count": 2, "radius_m": 0.3, "speed_mps": 0.3, "seed": 1},
         "planner": {"name": "dwa"}, "sim": {"dt_s": 0.1, "max_time_s": 30}}
    for path, value in changes.items():
        node = s
        keys = path.split("__")
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    p = tmp_path / "s.yaml"
    p.write_text(json.dumps(s))  # JSON is YAML
    return p


def test_scenario_tiny_resolution_does_not_hang(cli, tmp_path):
    p = scenario(tmp_path, map__resolution_m=1.0e-300)
    refused(cli, "simulate", p, names=["map.resolution_m"], limit="0.0001")


def test_scenario_generated_map_beyond_the_cell_limit(cli, tmp_path):
    p = scenario(tmp_path, map__width=20000, map__height=20000)
    refused(cli, "simulate", p, names=["map.width × map.height", "20000×20000"], limit=16777216)


def test_scenario_obstacle_count_beyond_the_limit(cli, tmp_path):
    p = scenario(tmp_path, obstacles__count=10 ** 9)
    refused(cli, "simulate", p, names=["obstacles.count"], limit=10000)


def test_scenario_robot_count_beyond_the_limit(cli, tmp_path):
    p = scenario(tmp_path, robots=[{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}] * 300)
    refused(cli, "simulate", p, names=["robots"], limit=256)


def test_scenario_steps_beyond_the_limit(cli, tmp_path):
    p = scenario(tmp_path, sim__max_time_s=1.0e6)
    refused(cli, "simulate", p, names=["sim.max_time_s"])
    p = scenario(tmp_path, sim__max_time_s=1.0e5)
    refused(cli, "simulate", p, names=["sim.max_time_s", "1000000 steps"], limit=100000)
    p = scenario(tmp_path, sim__max_time_s=5.0e3,
                 robots=[{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}] * 201)
    refused(cli, "simulate", p, names=["sim.max_time_s", "robot-steps"], limit=1000000)


def test_scenario_local_planner_window_beyond_the_limit(cli, tmp_path):
    for window in ({"v_resolution_mps": 1e-12}, {"predict_time_s": 1e6}):
        p = scenario(tmp_path, planner__window=window)
        refused(cli, "simulate", p, names=["planner.window", "predicted poses per step"], limit="1e6")
    p = scenario(tmp_path, planner={"name": "idwa", "gate": {"extension_s": 1e9}})
    refused(cli, "simulate", p, names=["planner.gate.extension_s", "predicted poses per step"], limit="1e6")


# ---------------------------------------------------------------- optimizers (optimize)

def test_optimize_rotated_dimension_beyond_the_limit(cli):
    refused(cli, "optimize", "--function", "rotated_rastrigin", "--dim", 200000,
            names=["--dim", "200000", "limit of 1000 dimensions"])


def test_optimize_dimension_beyond_the_limit(cli):
    refused(cli, "optimize", "--function", "sphere", "--dim", 10 ** 7, names=["--dim"], limit=100000)
    refused(cli, "optimize", "--function", "sphere", "--dim", 10 ** 30, names=["--dim"])


def test_optimize_population_beyond_the_limit(cli):
    refused(cli, "optimize", "--function", "sphere", "--algorithms", "noa", "--population", 10 ** 9,
            "--fe-budget", 10 ** 9, "--dim", 2, "--seeds", 1, names=["population"], limit=100000)


def test_optimize_fe_budget_beyond_the_limit(cli):
    refused(cli, "optimize", "--function", "sphere", "--algorithms", "noa", "--fe-budget", 10 ** 12, "--seeds", 1,
            names=["--fe-budget"])


def test_optimize_total_work_beyond_the_limit(cli):
    refused(cli, "optimize", "--function", "sphere", "--seeds", 10 ** 6, names=["--seeds"])


def test_python_minimize_refuses_a_huge_population():
    t0 = time.monotonic()
    with pytest.raises(manoa.Error, match="population"):
        manoa.optim.minimize("sphere", [(-1, 1)] * 2, population=10 ** 9, fe_budget=10 ** 9)
    with pytest.raises(manoa.Error, match="fe_budget"):
        manoa.optim.minimize("sphere", [(-1, 1)] * 2, fe_budget=10 ** 12)
    with pytest.raises(manoa.Error, match="dim"):
        manoa.optim.test_function("shifted_rotated_rastrigin", 200000)
    assert time.monotonic() - t0 < BOUND_S
