"""What the fleet bench scripts share: run a scenario text with its trace, check the trace independently and
tally the runs (``fleet_heldout.py``, ``fleet_realmap.py``)."""

from __future__ import annotations

import math
from pathlib import Path

import manoa
from manoa.experiments.events import home_and_contacts
from manoa.scenario import parse_scenario


class Tally:
    """Runs with every robot home without contact (by the trace checker), robots home, makespans of those runs,
    the failed runs' statuses, and the simulation's CPU (``wall_ms``) over its robot-steps."""

    def __init__(self) -> None:
        self.all_home = self.home = self.robots = self.robot_steps = 0
        self.wall_ms = self.global_ms = 0.0
        self.makespans: list = []
        self.fails: list = []

    def run(self, text: str, source: str, base_dir: Path, trace_path: Path, label) -> "manoa.SimulationResult":
        """Simulates scenario `text` (its files relative to `base_dir`), writes its trace to `trace_path` and
        counts it; `label` names the run among the failures."""
        r = manoa.simulate(parse_scenario(text, source=source, base_dir=base_dir), trace=True)
        trace_path.write_text("\n".join(r.trace_lines) + "\n")
        self.wall_ms += r.wall_ms
        self.robot_steps += r.robot_steps
        self.global_ms += r.global_ms
        home, contacts = home_and_contacts(trace_path)
        ok = home == len(r.robots) and contacts == 0
        self.all_home += ok
        self.home += home
        self.robots += len(r.robots)
        if ok:
            self.makespans.append(max(x.moving_time_s for x in r.robots))
        else:
            self.fails.append((label, [x.status for x in r.robots]))
        return r

    @property
    def makespan_s(self) -> float:
        return sum(self.makespans) / len(self.makespans) if self.makespans else math.nan

    @property
    def us_per_robot_step(self) -> float:
        return 1e3 * self.wall_ms / max(self.robot_steps, 1)
