"""Critics as data: ``planner: {critics: {NAME: {weight: W, PARAM: V}}}`` beside today's keys — the
same run as the older spelling, and errors naming file, line and the key path."""

from pathlib import Path

import pytest

import manoa
from manoa.scenario import ScenarioError, load_scenario

BASE = """\
map: {width: 12, height: 12, coverage: 0.0, seed: 1}
robots:
  - start: [1.5, 1.5, 0.785398]
    goal: [10.5, 10.5]
    radius_m: 0.3
obstacles: {count: 12, radius_m: 0.3, speed_mps: 0.3, seed: 8}
planner: {name: idwa-plus}
"""


def write(tmp_path: Path, text: str, name: str = "scene.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def run(tmp_path: Path, planner: str, name: str):
    text = BASE.replace("{name: idwa-plus}", planner)
    return manoa.simulate(load_scenario(write(tmp_path, text, name)), trace=True)


def test_critics_key_runs_as_the_older_keys(tmp_path):
    """A scenario using `critics` gives the run of the same settings spelled with `weights`, `gate`, `beta_*`."""
    new = run(tmp_path, "\n  name: idwa-plus\n  critics:\n    clearance: {tiered: false, extension_s: 0.5}\n"
              "    danger_zone: {weight: 2.0, beta_angle: 0.3}\n    velocity: {weight: 1}", "new.yaml")
    old = run(tmp_path, "{name: idwa-plus, weights: {danger_zone: 2.0, velocity: 1}, beta_angle: 0.3, "
              "gate: {tiered: false, extension_s: 0.5}}", "old.yaml")
    default = run(tmp_path, "{name: idwa-plus}", "default.yaml")
    assert new.trace_lines == old.trace_lines
    assert new.trace_lines != default.trace_lines  # the settings matter in this scene


def test_preset_spelled_out_as_critics_is_the_preset(tmp_path):
    """IDWA+'s preset line for the clearance critic, written out under `critics`, changes nothing."""
    same = run(tmp_path, "{name: idwa-plus, critics: {clearance: {weight: 2.0, span_floor: 1, tiered: true, "
               "extension_s: 2.0, escape: true}, danger_zone: {weight: 3.0}}}", "same.yaml")
    default = run(tmp_path, "{name: idwa-plus}", "default.yaml")
    assert same.trace_lines == default.trace_lines


@pytest.mark.parametrize("planner, expected", [
    ("{name: idwa, critics: {teb: {weight: 1}}}",
     "planner.critics.teb = teb: unknown critic (known: clearance, heading, velocity, path_following, "
     "goal_distance, danger_zone)"),
    ("{name: idwa, critics: {clearance: {tierd: true}}}",
     "planner.critics.clearance.tierd = true: unknown parameter of clearance (known: weight, cap_m, tiered, "
     "tier_tolerance_s, extension_s, reflect, span_floor, growth_mps, escape)"),
    ("{name: idwa, critics: {danger_zone: {beta_angel: 1}}}",
     "planner.critics.danger_zone.beta_angel = 1: unknown parameter of danger_zone (known: weight, "
     "beta_distance, beta_angle, include_static)"),
    ("{name: idwa, critics: {clearance: {extension_s: -1}}}",
     "planner.critics.clearance.extension_s = -1: must be finite and ≥ 0"),
    ("{name: idwa, weights: {heading: 1}, critics: {heading: {weight: 2}}}",
     "planner.critics.heading.weight = 2: planner.weights.heading gives the same weight: keep one of the two"),
    ("{name: idwa, gate: {tiered: true}, critics: {clearance: {tiered: false}}}",
     "planner.critics.clearance.tiered = false: planner.gate.tiered gives the same parameter: keep one of the two"),
    ("{name: dwa, critics: {danger_zone: {beta_angle: 1}}}",
     "planner.critics.danger_zone.weight = (missing): required: danger_zone is not in the dwa preset"),
    ("{name: idwa, critics: {velocity: {weight: fast}}}",
     'planner.critics.velocity = {"weight": "fast"}: expected a number or true/false'),
])
def test_critics_errors_name_file_line_and_key(tmp_path, planner, expected):
    p = write(tmp_path, BASE.replace("{name: idwa-plus}", planner))
    with pytest.raises(ScenarioError) as e:
        load_scenario(p)
    msg = str(e.value)
    assert msg.startswith(f"{p}:7: "), msg
    assert expected in msg, msg
    assert "\n" not in msg


def test_critics_error_cli_exit_2(tmp_path, cli):
    p = write(tmp_path, BASE.replace("{name: idwa-plus}", "{name: idwa, critics: {clearance: {tierd: true}}}"))
    r = cli("simulate", p, "--json")
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith(f"manoa: error: {p}:7: planner.critics.clearance.tierd = true: unknown parameter")
    assert "Traceback" not in r.stderr and "panic" not in r.stderr
