"""Suite files: a user's experiment as YAML — a scenario template, a grid of variations, trials, a seed rule.

A suite file (README "Writing a suite", ``examples/suites/``)::

    name: crowd-sweep                 # optional: the folder DIR/NAME (default: the file's stem)
    description: DWA and IDWA among 10 and 20 moving obstacles
    runs: 5                           # optional: trials per combination (default 10; --runs overrides)
    seed: 0                           # optional: master seed (default 0; --seed overrides)
    scenario:                         # the template: a scenario as `manoa simulate` reads it, or its file
      map: {width: 22, height: 22, coverage: 0.1, seed: 5}
      robots: [{start: [1.5, 1.5, 0.785], goal: [20.5, 20.5]}]
      obstacles: {count: 10, radius_m: 0.3, speed_mps: [0.2, 0.4], seed: 0}
      planner: {name: idwa}
    vary:                             # the grid: every combination × trials; each name is a runs.csv column
      planner:                        # labelled values: label → {key path: value}
        DWA: {planner.name: dwa}
        IDWA: {planner.name: idwa}
      obstacles: {key: obstacles.count, values: [10, 20]}   # one key path, its values
    seeds:                            # the seed rule
      from: [obstacles]               # the variations the trial seed depends on, with the trial index
      set: [obstacles.seed]           # key paths that take it (the first the seed itself)
      # names: labels                 # optional: name a trial by its labels alone ("20"), not "obstacles=20"
      # set: [{obstacles.seed: [obstacles]}, {robots[0].global_seed: [global]}]   # derive_seed(seed, names)
    figures:                          # optional: driven paths of one trial, one line per planner
      - {name: paths-20, compare: planner, at: {obstacles: 20}, trial: 0}

Loading checks the file's own keys and then builds and validates every combination's scenario (the
Rust validation that ``manoa simulate`` uses, and the world built once), so a bad value anywhere fails
before any trial runs. Every error is a :class:`SuiteFileError` naming the file, the line and the key.
"""

from __future__ import annotations

import copy
import itertools
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

from ..scenario import (BenchmarkMapMissing, PathKey, Scenario, ScenarioError, _check_json_values, _compose, _convert, _key_text,
                        line_at, load_scenario, read_limited)
from .runner import ExperimentError

#: Default trials per combination of a suite file without ``runs``.
DEFAULT_RUNS = 10
#: Most combinations of a suite's grid (each combination's scenario is validated when the file loads).
MAX_COMBINATIONS = 10_000
#: The columns every row of a suite file's ``runs.csv`` carries after its variation columns.
RESULT_COLUMNS = ["trial", "seed", "status", "robot_count", "reached", "collision", "no_path", "deadlock", "timeout",
                  "robot_success_rate", "path_length_m", "moving_time_s", "smoothness", "min_clearance_m",
                  "makespan_s", "global_length_m", "growth_rate", "mean_deviation_m", "max_deviation_m", "yields",
                  "wait_time_s", "recoveries", "collision_obstacle", "collision_robot", "collision_static", "events",
                  "moving_obstacles", "robot_steps", "us_per_robot_step", "global_ms", "wall_ms", "note"]

#: The result columns that are wall times (they differ between runs of the same trial; every other column is the
#: same for the same seed).
TIMING_COLUMNS = ["us_per_robot_step", "global_ms", "wall_ms"]

_TOP_KEYS = ("name", "description", "runs", "seed", "scenario", "vary", "seeds", "figures")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._+-]*$")
_COLUMN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_PATH = re.compile(r"^[A-Za-z_][\w-]*(?:\[\d+\]|\.[A-Za-z_][\w-]*)*$")
_PATH_TOKEN = re.compile(r"\[(\d+)\]|\.?([A-Za-z_][\w-]*)")
_WILD_PATH = re.compile(r"^[A-Za-z_][\w-]*(?:\[(?:\d+|\*)\]|\.[A-Za-z_][\w-]*)*$")
#: The token of ``[*]`` in a parsed ``seeds.set`` path: every entry of that list.
EVERY = "*"


class SuiteFileError(ExperimentError):
    """A suite file that cannot be used; the message reads ``FILE:LINE: KEY: reason``."""


@dataclass(frozen=True)
class Variation:
    """One axis of the grid: a ``runs.csv`` column and its labelled values, each a patch of the template."""

    name: str
    labels: List[str]
    patches: List[Dict[PathKey, Any]]  # per label: key path → value (None: remove the key)
    lines: List[int]  # per label: its line in the suite file


@dataclass(frozen=True)
class Combination:
    """One cell of the grid: its label per variation and its scenario (validated, seeds from the template)."""

    labels: Dict[str, str]
    scenario: Scenario


@dataclass(frozen=True)
class Figure:
    """A figure the suite names: the driven paths of one trial, one line per label of ``compare`` (or the robots of
    one combination in their own colours), the other variations fixed at ``at``."""

    name: str
    compare: Optional[str]
    at: Dict[str, str]
    trial: int


@dataclass(frozen=True)
class SuiteFile:
    """A loaded, validated suite file."""

    path: Path
    name: str
    description: str
    runs: int
    seed: int
    template: Dict[str, Any]
    template_base: Path
    variations: List[Variation]
    seed_from: List[str]
    seed_set: List[PathKey]
    combinations: List[Combination]
    figures: List[Figure]
    #: How a trial is named in its seed: ``column=label`` (default) or ``labels`` (the label alone).
    seed_names: str = "column=label"
    #: Per ``seed_set`` entry: the names of ``derive_seed(seed, names)``, or ``None`` for the default rule (the
    #: first path the seed itself, each further one ``derive_seed(seed, [PATH])``).
    seed_derive: Optional[List[Optional[List[str]]]] = None

    def seed_rule(self) -> List[Tuple[str, Optional[List[str]]]]:
        """``seeds.set`` as (key path text, derivation names or ``None``)."""
        derive = self.seed_derive or [None] * len(self.seed_set)
        return [(seed_path_text(p), d) for p, d in zip(self.seed_set, derive)]

    def config(self) -> Dict[str, Any]:
        """The resolved configuration, for the manifest (a changed file is a different run)."""
        rule: Dict[str, Any] = {"from": self.seed_from,
                                "set": [t if d is None else {t: d} for t, d in self.seed_rule()]}
        if self.seed_names != "column=label":
            rule["names"] = self.seed_names
        return {"scenario": self.template,
                "vary": {v.name: {lab: {_key_text(k): val for k, val in p.items()} for lab, p in zip(v.labels, v.patches)}
                         for v in self.variations},
                "seeds": rule}


def parse_key_path(text: Any) -> Optional[PathKey]:
    """``planner.gate.tiered`` → ``("planner", "gate", "tiered")``; ``robots[0].goal`` → ``("robots", 0, "goal")``;
    ``None`` when ``text`` is not a key path."""
    if not isinstance(text, str) or not _PATH.match(text):
        return None
    return tuple(int(m.group(1)) if m.group(1) is not None else m.group(2) for m in _PATH_TOKEN.finditer(text))


def parse_seed_path(text: Any) -> Optional[PathKey]:
    """A ``seeds.set`` key path, where ``[*]`` (:data:`EVERY`) stands for every entry of a list:
    ``robots[*].global_seed`` → ``("robots", "*", "global_seed")``; ``None`` when not a key path."""
    if not isinstance(text, str) or not _WILD_PATH.match(text):
        return None
    return tuple(EVERY if tok == "[*]" else (int(tok[1:-1]) if tok.startswith("[") else tok.lstrip("."))
                 for tok in re.findall(r"\[\*\]|\[\d+\]|\.?[A-Za-z_][\w-]*", text))


def seed_path_text(path: PathKey) -> str:
    """The spelling of a ``seeds.set`` path (``[*]`` for :data:`EVERY`)."""
    return _key_text(tuple(-1 if p == EVERY else p for p in path)).replace("[-1]", "[*]")


def expand_seed_path(data: Dict[str, Any], path: PathKey) -> List[Tuple[PathKey, List[int]]]:
    """The concrete paths of a ``seeds.set`` path in ``data``: each ``[*]`` replaced by every index of the list
    there (none when the list is missing), with the indices chosen."""
    if EVERY not in path:
        return [(path, [])]
    k = path.index(EVERY)
    cur: Any = data
    for p in path[:k]:
        cur = cur.get(p) if isinstance(cur, dict) else (cur[p] if isinstance(cur, list) and isinstance(p, int)
                                                        and p < len(cur) else None)
        if cur is None:
            return []
    if not isinstance(cur, list):
        return []
    out = []
    for i in range(len(cur)):
        for rest, idx in expand_seed_path(data, path[:k] + (i,) + path[k + 1:]):
            out.append((rest, [i, *idx]))
    return out


def apply_patch(data: Dict[str, Any], path: PathKey, value: Any) -> Optional[str]:
    """Sets ``path`` in ``data`` to a copy of ``value`` (``None`` removes the key), creating missing mappings on
    the way; returns why it cannot (a list index past the end, a step into a number), else ``None``."""
    cur: Any = data
    for i, p in enumerate(path[:-1]):
        nxt = path[i + 1]
        if isinstance(p, int):
            if not isinstance(cur, list) or p >= len(cur):
                n = len(cur) if isinstance(cur, list) else 0
                return f"{_key_text(path[:i + 1])}: the template has {n} entries there"
            cur = cur[p]
        else:
            if not isinstance(cur, dict):
                return f"{_key_text(path[:i])} is not a mapping in the template"
            if cur.get(p) is None:
                if isinstance(nxt, int):
                    return f"{_key_text(path[:i + 1])}: not a list in the template"
                cur[p] = {}
            cur = cur[p]
    last = path[-1]
    if isinstance(last, int):
        if not isinstance(cur, list) or last >= len(cur):
            n = len(cur) if isinstance(cur, list) else 0
            return f"{_key_text(path)}: the template has {n} entries there"
        if value is None:
            return f"{_key_text(path)}: a list entry cannot be removed (give the whole list)"
        cur[last] = copy.deepcopy(value)
        return None
    if not isinstance(cur, dict):
        return f"{_key_text(path[:-1])} is not a mapping in the template"
    if value is None:
        cur.pop(last, None)
    else:
        cur[last] = copy.deepcopy(value)
    return None


class _ComboScenario(Scenario):
    """A combination's scenario: errors at a patched key name the suite file's line of that patch, others the
    template's file and line."""

    patched: Dict[PathKey, Tuple[str, int]] = {}
    where: str = ""

    def error(self, path: PathKey, message: str) -> ScenarioError:
        p = tuple(path)
        for k, (src, line) in self.patched.items():
            if p[:len(k)] == k:
                return ScenarioError(f"{src}:{line}: {message} (in {self.where})")
        return ScenarioError(f"{self.source}:{self.line_of(path)}: {message} (in {self.where})")


def _combo_scenario(data: Dict[str, Any], source: str, base: Path, lines: Dict[PathKey, int],
                    patched: Dict[PathKey, Tuple[str, int]], where: str) -> Scenario:
    s = _ComboScenario(data, source, base, lines)
    s.patched = patched
    s.where = where
    return s


class _Reader:
    """The suite file's values and lines, and its error messages."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.source = str(path)
        text = read_limited(path, SuiteFileError, "suite file", "no such suite file")
        try:
            loader, node = _compose(text, self.source)
            self.lines: Dict[PathKey, int] = {}
            self.data = _convert(loader, node, (), self.lines, {}, self.source)
        except ScenarioError as e:
            raise SuiteFileError(str(e).replace("empty scenario", "empty suite file")) from None
        if not isinstance(self.data, dict):
            raise SuiteFileError(f"{self.source}:1: expected a mapping of {', '.join(_TOP_KEYS)}")

    def line(self, path: PathKey) -> int:
        return line_at(self.lines, path)

    def fail(self, path: PathKey, message: str) -> SuiteFileError:
        return SuiteFileError(f"{self.source}:{self.line(path)}: {_key_text(path) or 'suite'}: {message}")


def _whole(r: _Reader, key: str, lo: int, hi: int, default: int) -> int:
    v = r.data.get(key, default)
    if not isinstance(v, int) or isinstance(v, bool) or not lo <= v <= hi:
        raise r.fail((key,), f"{json.dumps(v)}: expected a whole number in [{lo}, {hi}]")
    return v


def _template(r: _Reader) -> Tuple[Dict[str, Any], str, Path, Dict[PathKey, int]]:
    """The template's data, its source file, its base folder (for a relative map path) and its lines."""
    if "scenario" not in r.data:
        raise r.fail(("scenario",), "missing key (the scenario template, a mapping or a scenario file)")
    t = r.data["scenario"]
    if isinstance(t, str):
        p = Path(t) if Path(t).is_absolute() else r.path.resolve().parent / t
        if not p.is_file():
            raise r.fail(("scenario",), f"{json.dumps(t)}: no such scenario file ({p})")
        try:
            s = load_scenario(p, check_world=False)
        except ScenarioError as e:
            raise SuiteFileError(f"{e} (the template of {r.source})") from None
        return s.data, str(p), p.resolve().parent, s.lines
    if not isinstance(t, dict):
        raise r.fail(("scenario",), "expected a scenario (a mapping) or the path of a scenario file")
    lines = {k[1:]: v for k, v in r.lines.items() if k[:1] == ("scenario",)}
    return copy.deepcopy(t), r.source, r.path.resolve().parent, lines


def _variations(r: _Reader) -> List[Variation]:
    vary = r.data.get("vary", {})
    if not isinstance(vary, dict):
        raise r.fail(("vary",), "expected a mapping: column name → {key: PATH, values: [...]} or {LABEL: {PATH: value}}")
    out = []
    for name, spec in vary.items():
        at = ("vary", name)
        if not _COLUMN.match(name) or name in RESULT_COLUMNS:
            raise r.fail(at, f"{json.dumps(name)} cannot name a column (letters, digits, _; not one of the result "
                             f"columns {', '.join(RESULT_COLUMNS)})")
        labels: List[str] = []
        patches: List[Dict[PathKey, Any]] = []
        lines: List[int] = []
        if isinstance(spec, dict) and set(spec) == {"key", "values"}:
            key = parse_key_path(spec["key"])
            if key is None:
                raise r.fail(at + ("key",), f"{json.dumps(spec['key'])}: expected a key path such as obstacles.count "
                                            f"or robots[0].max_speed_mps")
            values = spec["values"]
            if not isinstance(values, list) or not values:
                raise r.fail(at + ("values",), "expected a non-empty list of values")
            for i, v in enumerate(values):
                if isinstance(v, (dict, list)) or v is None:
                    raise r.fail(at + ("values", i), f"{json.dumps(v)[:60]}: a listed value must be a number, a string "
                                                     f"or a boolean (name a mapping or list with a label: "
                                                     f"{{LABEL: {{{spec['key']}: ...}}}})")
                labels.append(json.dumps(v) if isinstance(v, bool) else str(v))
                patches.append({key: v})
                lines.append(r.line(at + ("values", i)))
        elif isinstance(spec, dict) and spec:
            for label, patch in spec.items():
                if not isinstance(patch, dict) or not patch:
                    raise r.fail(at + (label,), "expected a mapping of key paths to values, e.g. {planner.name: dwa}")
                one: Dict[PathKey, Any] = {}
                for k, v in patch.items():
                    key = parse_key_path(k)
                    if key is None:
                        raise r.fail(at + (label, k), "not a key path (such as planner.name or robots[0].goal)")
                    one[key] = v
                labels.append(str(label))
                patches.append(one)
                lines.append(r.line(at + (label,)))
        else:
            raise r.fail(at, "expected {key: PATH, values: [...]} or a mapping of labels to {PATH: value}")
        if len(set(labels)) != len(labels):
            raise r.fail(at, f"two values have the same label ({', '.join(labels)})")
        out.append(Variation(name=name, labels=labels, patches=patches, lines=lines))
    return out


#: The spellings of ``seeds.names``.
SEED_NAMES = ("column=label", "labels")


def _seed_rule(r: _Reader, variations: List[Variation]
               ) -> Tuple[List[str], List[PathKey], List[Optional[List[str]]], str]:
    rule = r.data.get("seeds", {})
    if not isinstance(rule, dict):
        raise r.fail(("seeds",), "expected a mapping {from: [variations], set: [key paths], names}")
    for k in rule:
        if k not in ("from", "set", "names"):
            raise r.fail(("seeds", k), "unknown key (expected from, set, names)")
    names_rule = rule.get("names", "column=label")
    if names_rule not in SEED_NAMES:
        raise r.fail(("seeds", "names"), f"{json.dumps(names_rule)}: expected one of {', '.join(SEED_NAMES)}")
    names = [v.name for v in variations]
    frm = rule.get("from", names)
    if not isinstance(frm, list) or any(f not in names for f in frm):
        raise r.fail(("seeds", "from"), f"{json.dumps(frm)}: expected a list of the variations ({', '.join(names)})")
    if len(set(frm)) != len(frm):
        raise r.fail(("seeds", "from"), "a variation is listed twice")
    st = rule.get("set", ["obstacles.seed"])
    if not isinstance(st, list) or not st:
        raise r.fail(("seeds", "set"), "expected a non-empty list of key paths such as obstacles.seed, map.seed")
    paths: List[PathKey] = []
    derive: List[Optional[List[str]]] = []
    for i, p in enumerate(st):
        names_of: Optional[List[str]] = None
        if isinstance(p, dict):
            if len(p) != 1:
                raise r.fail(("seeds", "set", i), "expected one key path and its derivation names, e.g. "
                                                  "{obstacles.seed: [obstacles]}")
            (p, names_of), = p.items()
            if not isinstance(names_of, list) or not all(isinstance(x, (str, int)) and not isinstance(x, bool)
                                                         for x in names_of):
                raise r.fail(("seeds", "set", i, p), f"{json.dumps(names_of)}: expected a list of names (the "
                                                     f"seed given to the key is derive_seed(trial seed, names); [] "
                                                     f"the trial seed itself)")
            names_of = [str(x) for x in names_of]
        key = parse_seed_path(p)
        if key is None:
            raise r.fail(("seeds", "set", i), f"{json.dumps(p)}: not a key path (such as obstacles.seed, or "
                                              f"robots[*].global_seed for every robot)")
        if EVERY in key and names_of is None:
            raise r.fail(("seeds", "set", i), f"{json.dumps(p)}: a path with [*] needs its derivation names, "
                                              f"with * for the index: {{{p}: [NAME, \"*\"]}}")
        if key in paths:
            raise r.fail(("seeds", "set", i), f"{json.dumps(p)}: listed twice")
        paths.append(key)
        derive.append(names_of)
    return [n for n in names if n in frm], paths, derive, names_rule


def _figures(r: _Reader, variations: List[Variation]) -> List[Figure]:
    figs = r.data.get("figures", [])
    if not isinstance(figs, list):
        raise r.fail(("figures",), "expected a list of {name, compare, at, trial}")
    by_name = {v.name: v for v in variations}
    out: List[Figure] = []
    for i, f in enumerate(figs):
        at_key = ("figures", i)
        if not isinstance(f, dict):
            raise r.fail(at_key, "expected a mapping {name, compare, at, trial}")
        for k in f:
            if k not in ("name", "compare", "at", "trial"):
                raise r.fail(at_key + (k,), "unknown key (expected name, compare, at, trial)")
        name = f.get("name")
        if not isinstance(name, str) or not _NAME.match(name) or name in ("table", "runs", "manifest"):
            raise r.fail(at_key + ("name",), f"{json.dumps(name)}: expected a file name (letters, digits, . _ + -; "
                                             f"not table, runs, manifest)")
        if any(g.name == name for g in out):
            raise r.fail(at_key + ("name",), f"{json.dumps(name)}: two figures with this name")
        compare = f.get("compare")
        if compare is not None and compare not in by_name:
            raise r.fail(at_key + ("compare",), f"{json.dumps(compare)}: expected one of the variations "
                                                f"({', '.join(by_name)})")
        at = f.get("at", {})
        if not isinstance(at, dict):
            raise r.fail(at_key + ("at",), "expected a mapping of the other variations to one of their labels")
        fixed: Dict[str, str] = {}
        for v in variations:
            if v.name == compare:
                if v.name in at:
                    raise r.fail(at_key + ("at", v.name), "the compared variation cannot be fixed too")
                continue
            if v.name not in at and len(v.labels) == 1:
                fixed[v.name] = v.labels[0]
                continue
            if v.name not in at:
                raise r.fail(at_key + ("at",), f"{v.name}: missing (one of {', '.join(v.labels)})")
            val = at[v.name]
            label = json.dumps(val) if isinstance(val, bool) else str(val)
            if label not in v.labels:
                raise r.fail(at_key + ("at", v.name), f"{json.dumps(val)}: not a label of {v.name} "
                                                      f"({', '.join(v.labels)})")
            fixed[v.name] = label
        for k in at:
            if k not in by_name:
                raise r.fail(at_key + ("at", k), f"not a variation ({', '.join(by_name) or 'none'})")
        trial = f.get("trial", 0)
        if not isinstance(trial, int) or isinstance(trial, bool) or trial < 0:
            raise r.fail(at_key + ("trial",), f"{json.dumps(trial)}: expected a trial index ≥ 0")
        out.append(Figure(name=name, compare=compare, at=fixed, trial=trial))
    return out


def load_suite_file(path: Union[str, Path], check_world: bool = True, validate: bool = True) -> SuiteFile:
    """Loads and validates a suite file (every combination's scenario included); raises :class:`SuiteFileError`.
    ``validate=False`` skips the scenarios' Rust validation (and the world), for the package's own files, checked by
    the tests: a limit such as ``MANOA_MAX_CELLS`` then applies when a trial runs, not at every import."""
    p = Path(path)
    r = _Reader(p)
    for k in r.data:
        if k not in _TOP_KEYS:
            raise r.fail((k,), f"unknown key (expected one of {', '.join(_TOP_KEYS)})")
    name = r.data.get("name", p.stem)
    if not isinstance(name, str) or not _NAME.match(name):
        raise r.fail(("name",), f"{json.dumps(name)}: expected a folder name (letters, digits, . _ + -)")
    desc = r.data.get("description", f"suite file {p.name}")
    if not isinstance(desc, str):
        raise r.fail(("description",), "expected a string")
    runs = _whole(r, "runs", 1, 10_000, DEFAULT_RUNS)
    seed = _whole(r, "seed", 0, 2 ** 64 - 1, 0)
    template, tsource, tbase, tlines = _template(r)
    try:
        _check_json_values(r.data, (), r.line, r.source)
    except ScenarioError as e:
        raise SuiteFileError(str(e)) from None
    variations = _variations(r)
    seed_from, seed_set, seed_derive, seed_names = _seed_rule(r, variations)
    figures = _figures(r, variations)
    count = 1
    for v in variations:
        count *= len(v.labels)
    if count > MAX_COMBINATIONS:
        raise r.fail(("vary",), f"{count} combinations: more than the limit of {MAX_COMBINATIONS}")
    combos = []
    built: set = set()
    for picks in itertools.product(*[range(len(v.labels)) for v in variations]):
        labels = {v.name: v.labels[i] for v, i in zip(variations, picks)}
        where = ", ".join(f"{k}={x}" for k, x in labels.items()) or "the template"
        data = copy.deepcopy(template)
        patched: Dict[PathKey, Tuple[str, int]] = {}
        for v, i in zip(variations, picks):
            for key, val in v.patches[i].items():
                why = apply_patch(data, key, val)
                if why is not None:
                    raise SuiteFileError(f"{r.source}:{v.lines[i]}: vary.{v.name}.{v.labels[i]}: {why}")
                patched[key] = (r.source, v.lines[i])
        for k, key in enumerate(seed_set):
            for concrete, _ in expand_seed_path(data, key):
                why = apply_patch(data, concrete, 0)
                if why is not None:
                    raise r.fail(("seeds", "set", k), why)
        s = _combo_scenario(data, tsource, tbase, tlines, patched, where)
        try:
            _check_json_values(data, (), s.line_of, tsource)
            if validate:
                s.validate()
            if validate and check_world:
                # the world of the map, robots and obstacles, once per distinct one: planners and coordination
                # do not change whether it can be built (prioritized coordination plans every robot in
                # space-time, minutes for 64 robots: that is done when a trial runs)
                world = {k: v for k, v in data.items() if k not in ("coordination", "planner")}
                key = json.dumps(world, sort_keys=True)
                if key not in built:
                    built.add(key)
                    Scenario({**world, "planner": {"name": "idwa"}}, s.source, s.base_dir, s.lines,
                             s.ends).check_world()
        except BenchmarkMapMissing:
            pass  # its trials' rows say `skipped` with the reason (the benchmark folder is not here)
        except ScenarioError as e:
            raise SuiteFileError(str(e)) from None
        combos.append(Combination(labels=labels, scenario=s))
    return SuiteFile(path=p, name=name, description=desc, runs=runs, seed=seed, template=template,
                     template_base=tbase, variations=variations, seed_from=seed_from, seed_set=seed_set,
                     combinations=combos, figures=figures, seed_names=seed_names, seed_derive=seed_derive)


def is_suite_file(name: str) -> bool:
    """Whether ``manoa experiment NAME`` names a suite file (``.yaml``/``.yml``, or an existing file)."""
    return name.lower().endswith((".yaml", ".yml")) or Path(name).is_file()
