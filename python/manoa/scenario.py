"""Scenario files in YAML: parsed with their line marks, validated in Rust, errors naming file, line and key.

A scenario (see ``examples/scenarios/*.yaml``)::

    map: open-22.map                 # a map file, relative to this YAML file, or a generated map:
    # map: {width: 22, height: 22, coverage: 0.1, seed: 3, resolution_m: 1.0}
    robots:
      - start: [1.5, 1.5, 0.785]     # x, y (m), heading (rad)
        goal: [20.5, 20.5]           # x, y (m)
        max_speed_mps: 0.5           # optional limits (defaults: the paper notes)
        radius_m: 0.3
    obstacles: {count: 20, radius_m: 0.3, speed_mps: [0.2, 0.4], seed: 7}
    planner: {name: idwa, weights: {danger_zone: 3.0}}
    sim: {dt_s: 0.1, max_time_s: 300}

The YAML is composed with pyyaml (keeping every node's line), converted to JSON and handed to
``manoa_core::sim::Scenario::from_json`` (serde types with unknown keys rejected) and its
``validate``; a Rust error names a key path (``robots[0].radius_m``) or a JSON line, which is mapped
back to the YAML line. Every error is a :class:`ScenarioError` (a ``manoa.Error``) reading
``FILE:LINE: KEY = VALUE: reason``.
"""

from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import yaml

from . import _native
from ._native import GridMap
from .exceptions import Error

__all__ = ["Scenario", "ScenarioError", "load_scenario", "parse_scenario"]

PathKey = Tuple[Union[str, int], ...]


class ScenarioError(Error):
    """A scenario file that cannot be used; the message names the file, the line and the key."""


class BenchmarkMapMissing(ScenarioError):
    """A scenario's ``movingai:NAME`` map is absent: the benchmark folder is not on this machine (a suite's
    rows say ``skipped`` with this message)."""

    def __init__(self, error: ScenarioError) -> None:
        super().__init__(str(error))


#: The local planner name of ORCA, the peer the Python front runs (:attr:`Scenario.is_orca`).
ORCA = "orca"
#: The core planner of the world an ORCA scenario is built from (guides and obstacle tracks; not driven).
ORCA_REFERENCE = "idwa-plus"
#: The prefix of a map in the Moving AI benchmark folder: ``map: movingai:warehouse-10-20-10-2-1.map``.
MOVINGAI_PREFIX = "movingai:"


def _key_text(path: PathKey) -> str:
    out = ""
    for p in path:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + p
    return out


class _Loader(yaml.SafeLoader):
    """A safe loader that also reads ``1e-3`` (no dot) as a float, as JSON and YAML 1.2 do."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                  |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                  |\.[0-9_]+(?:[eE][-+][0-9]+)?
                  |[-+]?\.(?:inf|Inf|INF)
                  |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)


def _compose(text: str, name: str):
    try:
        loader = _Loader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                raise ScenarioError(f"{name}:1: empty scenario")
            return loader, node
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark is not None else 1
        raise ScenarioError(f"{name}:{line}: not valid YAML: {e.problem or e}") from None
    except yaml.YAMLError as e:
        raise ScenarioError(f"{name}: not valid YAML: {e}") from None


def _convert(loader, node, path: PathKey, lines: Dict[PathKey, int], ends: Dict[PathKey, int], name: str) -> Any:
    """The Python value of ``node``, recording each key path's line (1-based) in ``lines``."""
    lines[path] = node.start_mark.line + 1
    ends[path] = node.end_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out: Dict[str, Any] = {}
        for knode, vnode in node.value:
            key = loader.construct_object(knode, deep=True)
            if not isinstance(key, str):
                raise ScenarioError(f"{name}:{knode.start_mark.line + 1}: {_key_text(path) or 'scenario'}: "
                                    f"key {key!r} is not a name")
            if key in out:
                raise ScenarioError(f"{name}:{knode.start_mark.line + 1}: {_key_text(path + (key,))}: duplicate key")
            out[key] = _convert(loader, vnode, path + (key,), lines, ends, name)
            lines[path + (key,)] = knode.start_mark.line + 1
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(loader, v, path + (i,), lines, ends, name) for i, v in enumerate(node.value)]
    try:
        return loader.construct_object(node, deep=True)
    except yaml.YAMLError as e:
        raise ScenarioError(f"{name}:{node.start_mark.line + 1}: {_key_text(path)}: {e}") from None


def _check_json_values(v: Any, path: PathKey, line_of, name: str) -> None:
    """Rejects values JSON cannot carry (dates, NaN/inf, binary)."""
    if isinstance(v, dict):
        for k, x in v.items():
            _check_json_values(x, path + (k,), line_of, name)
    elif isinstance(v, list):
        for i, x in enumerate(v):
            _check_json_values(x, path + (i,), line_of, name)
    elif isinstance(v, float) and not math.isfinite(v):
        raise ScenarioError(f"{name}:{line_of(path)}: {_key_text(path)} = {v}: must be finite")
    elif v is not None and not isinstance(v, (str, int, float, bool)):
        raise ScenarioError(f"{name}:{line_of(path)}: {_key_text(path)} = {v!r}: expected a number, a string, "
                            f"a list or a mapping")


class _JsonWriter:
    """Pretty JSON with one scalar per line, recording the key path of every output line."""

    def __init__(self) -> None:
        self.parts: List[str] = []
        self.line_paths: List[PathKey] = [()]  # line_paths[k] = path of JSON line k + 1

    def _newline(self, path: PathKey) -> None:
        self.parts.append("\n")
        self.line_paths.append(path)

    def write(self, v: Any, path: PathKey, indent: int) -> None:
        pad = "  " * (indent + 1)
        if isinstance(v, dict):
            self.parts.append("{")
            for k, (key, x) in enumerate(v.items()):
                self._newline(path + (key,))
                self.parts.append(pad + json.dumps(key) + ": ")
                self.write(x, path + (key,), indent + 1)
                if k + 1 < len(v):
                    self.parts.append(",")
            self._newline(path)
            self.parts.append("  " * indent + "}")
        elif isinstance(v, list):
            self.parts.append("[")
            for i, x in enumerate(v):
                self._newline(path + (i,))
                self.parts.append(pad)
                self.write(x, path + (i,), indent + 1)
                if i + 1 < len(v):
                    self.parts.append(",")
            self._newline(path)
            self.parts.append("  " * indent + "]")
        else:
            self.parts.append(json.dumps(v))

    def text(self) -> str:
        return "".join(self.parts)


_SERDE_AT = re.compile(r"^(?:scenario(?::\d+)?: )?(?P<msg>.*?) at line (?P<line>\d+) column (?P<col>\d+)$", re.S)
_KEY_PATH = re.compile(r"^(?P<key>[A-Za-z_][\w]*(?:\[\d+\]|\.[A-Za-z_]\w*)*)(?P<rest>(?: = | \(|: ).*)$", re.S)
_TOKEN = re.compile(r"\[(\d+)\]|\.?([A-Za-z_]\w*)")

_FRIENDLY = {
    "MapSpec": "expected a map file path or a mapping {width, height, coverage, seed}",
    "SpeedSpec": "expected a speed in m/s or a range [lo, hi]",
    "Radii": "expected a number or a list of numbers",
    "ParamValue": "expected a number or true/false",
}


def _parse_key(text: str) -> PathKey:
    out: List[Union[str, int]] = []
    for m in _TOKEN.finditer(text):
        out.append(int(m.group(1)) if m.group(1) is not None else m.group(2))
    return tuple(out)


@dataclass
class Scenario:
    """A validated scenario: its data (as handed to Rust), its file, and its static map.

    Examples
    --------
    >>> import manoa
    >>> s = manoa.load_scenario("examples/scenarios/idwa-20.yaml")   # doctest: +SKIP
    >>> s.planner, len(s.robots)                                       # doctest: +SKIP
    ('idwa', 1)
    """

    data: Dict[str, Any]
    source: str = "scenario"
    base_dir: Path = field(default_factory=Path.cwd)
    lines: Dict[PathKey, int] = field(default_factory=dict, repr=False)
    ends: Dict[PathKey, int] = field(default_factory=dict, repr=False)
    _map: Optional[GridMap] = field(default=None, repr=False)

    # -- accessors -------------------------------------------------------------------------
    @property
    def robots(self) -> List[Dict[str, Any]]:
        """The robot entries."""
        return self.data["robots"]

    @property
    def planner(self) -> str:
        """The planner name (``dwa`` or ``idwa``)."""
        return str(self.data["planner"]["name"])

    @property
    def seed(self) -> int:
        """The obstacles' seed (``--seed`` overrides it)."""
        return int(self.data.get("obstacles", {}).get("seed", 0))

    @property
    def map(self) -> GridMap:
        """The static map (loaded from the file, or generated)."""
        if self._map is None:
            self._map = self._load_map()
        return self._map

    def to_json(self) -> str:
        """The scenario's data as JSON (the data itself: ``planner: {name: orca}`` included; see
        :attr:`is_orca`)."""
        w = _JsonWriter()
        w.write(self.data, (), 0)
        return w.text()

    @property
    def is_orca(self) -> bool:
        """Whether the scenario's local planner is ``orca``: ORCA (RVO2 via the optional ``pyrvo``,
        :mod:`manoa.experiments.orca`), a peer the Python front runs, not a planner of the core. The core
        sees such a scenario with IDWA+ and no coordination in its place: the world it builds (guides,
        moving obstacles' tracks) is the one ORCA drives in."""
        p = self.data.get("planner")
        return isinstance(p, dict) and p.get("name") == ORCA

    def with_seed(self, seed: int) -> "Scenario":
        """A copy whose obstacles use ``seed``."""
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0 or seed >= 2 ** 64:
            raise ScenarioError(f"seed = {seed!r}: expected a whole number in [0, 2⁶⁴)")
        data = json.loads(json.dumps(self.data))
        data.setdefault("obstacles", {"count": 0})["seed"] = seed
        return Scenario(data, self.source, self.base_dir, self.lines, self.ends, self._map)

    # -- errors ----------------------------------------------------------------------------
    def line_of(self, path: PathKey) -> int:
        """The YAML line of a key path (or of its nearest recorded parent)."""
        return line_at(self.lines, path)

    def error(self, path: PathKey, message: str) -> ScenarioError:
        """A :class:`ScenarioError` ``FILE:LINE: message`` at ``path``."""
        return ScenarioError(f"{self.source}:{self.line_of(path)}: {message}")

    def remap(self, e: Exception, json_paths: Optional[List[PathKey]] = None) -> ScenarioError:
        """Maps a Rust error (naming a key path or a JSON line) to one naming the YAML line."""
        msg = str(e)
        m = _SERDE_AT.match(msg)
        if m and json_paths is not None:
            jline = int(m.group("line"))
            path = json_paths[min(max(jline - 1, 0), len(json_paths) - 1)]
            detail = m.group("msg")
            mm = re.match(r"missing field `(\w+)`", detail)
            if mm:
                return self.error(path, f"{_key_text(path + (mm.group(1),))}: missing key")
            mm = re.match(r"unknown field `(\w+)`, expected (.*)", detail, re.S)
            if mm:
                return self.error(path, f"{_key_text(path)}: unknown key (expected {mm.group(2)})")
            mm = re.match(r"data did not match any variant of untagged enum (\w+)", detail)
            if mm:
                detail = _FRIENDLY.get(mm.group(1), detail)
            val = _get(self.data, path)
            shown = f" = {json.dumps(val)}" if not isinstance(val, (dict, list)) or len(json.dumps(val)) < 40 else ""
            return self.error(path, f"{_key_text(path) or 'scenario'}{shown}: {detail}")
        k = _KEY_PATH.match(msg)
        if k:
            return self.error(_parse_key(k.group("key")), msg)
        return ScenarioError(f"{self.source}: {msg}")

    # -- building --------------------------------------------------------------------------
    def _json(self) -> Tuple[str, List[PathKey]]:
        """The JSON the core reads (``orca``: the reference world, see :attr:`is_orca`) and each line's key path."""
        data = self.data
        if self.is_orca:
            extra = [k for k in data["planner"] if k != "name"]
            if extra:
                raise self.error(("planner", extra[0]), f"planner.{extra[0]}: the planner orca takes no other keys "
                                                        f"(its parameters are manoa.experiments.orca's)")
            data = {k: ({"name": ORCA_REFERENCE} if k == "planner" else v) for k, v in data.items()
                    if k != "coordination"}
        w = _JsonWriter()
        w.write(data, (), 0)
        return w.text(), w.line_paths

    def _check_map_key(self) -> None:
        m = self.data.get("map")
        if m is None:
            return  # serde names the missing key
        if isinstance(m, str):
            if not m.strip():
                raise self.error(("map",), "map = \"\": expected a map file path")
            return
        if not isinstance(m, dict):
            raise self.error(("map",), f"map = {json.dumps(m)}: expected a map file path or a mapping "
                                       f"{{width, height, coverage, seed}}")
        known = {"width": int, "height": int, "coverage": float, "seed": int, "resolution_m": float,
                 "max_block_cells": int, "keep_free": list}
        for k, v in m.items():
            if k not in known:
                raise self.error(("map", k), f"map.{k}: unknown key (expected one of {', '.join(known)})")
            want = known[k]
            if want is list:  # rectangles [x_min, y_min, x_max, y_max]: types and values checked in Rust
                if not isinstance(v, list):
                    raise self.error(("map", k), f"map.{k} = {json.dumps(v)}: expected a list of "
                                                 f"[x_min, y_min, x_max, y_max] rectangles (m)")
                continue
            ok = (isinstance(v, int) and not isinstance(v, bool) and v >= 0) if want is int else (
                isinstance(v, (int, float)) and not isinstance(v, bool))
            if not ok:
                kind = "a whole number ≥ 0" if want is int else "a number"
                raise self.error(("map", k), f"map.{k} = {json.dumps(v)}: expected {kind}")
        for k in ("width", "height", "coverage", "seed"):
            if k not in m:
                raise self.error(("map",), f"map.{k}: missing key")

    def validate(self) -> "Scenario":
        """Validates the keys and values in Rust; raises :class:`ScenarioError`."""
        self._check_map_key()
        text, paths = self._json()
        try:
            _native.scenario_check(text)
        except Error as e:
            raise self.remap(e, paths) from None
        return self

    def map_path(self) -> Optional[Path]:
        """The map file (``None`` for a generated map): a relative path is relative to the scenario's folder;
        ``movingai:NAME`` is ``NAME`` in the Moving AI benchmark folder (``MANOA_MOVINGAI``, else
        ``../shared/benchmarks/movingai`` beside the working folder or the package)."""
        m = self.data.get("map")
        if not isinstance(m, str):
            return None
        if m.startswith(MOVINGAI_PREFIX):
            from .experiments.table2 import movingai_dir

            return movingai_dir() / m[len(MOVINGAI_PREFIX):]
        p = Path(m)
        return p if p.is_absolute() else self.base_dir / p

    def _load_map(self) -> GridMap:
        m = self.data["map"]
        text, paths = self._json()
        if isinstance(m, str):
            p = self.map_path()
            assert p is not None
            if m.startswith(MOVINGAI_PREFIX) and not p.exists():
                raise BenchmarkMapMissing(self.error(("map",), f"map = {json.dumps(m)}: the Moving AI benchmark "
                                                               f"map is absent ({p}; set MANOA_MOVINGAI)"))
            if not p.exists():
                raise self.error(("map",), f"map = {json.dumps(m)}: no such file ({p})")
            try:
                return GridMap.load(os.fspath(p))
            except Error as e:
                raise self.error(("map",), f"map = {json.dumps(m)}: {e}") from None
        try:
            g = _native.scenario_generated_map(text)
        except Error as e:
            raise self.remap(e, paths) from None
        assert g is not None
        return g

    def check_world(self) -> "Scenario":
        """Builds the world once (starts and goals on the map, obstacles spawned); raises
        :class:`ScenarioError` for a start inside an obstacle or too many obstacles."""
        text, paths = self._json()
        grid = self.map  # a missing or bad map file raises its own error, naming the file once
        try:
            _native.scenario_build_check(text, grid)
        except Error as e:
            raise self.remap(e, paths) from None
        return self


def line_at(lines: Dict[PathKey, int], path: PathKey) -> int:
    """The line recorded for ``path`` in ``lines``, or for its nearest recorded parent (1 without any)."""
    p = tuple(path)
    while p and p not in lines:
        p = p[:-1]
    return lines.get(p, 1)


def _get(data: Any, path: PathKey) -> Any:
    for p in path:
        try:
            data = data[p]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def parse_scenario(text: str, source: str = "scenario", base_dir: Optional[Union[str, os.PathLike]] = None,
                   check_world: bool = True) -> Scenario:
    """A validated :class:`Scenario` from YAML text.

    Parameters
    ----------
    text : the YAML document.
    source : the name used in error messages (the file name).
    base_dir : the folder a relative ``map`` path is resolved against (default: the working folder).
    check_world : also build the world once (map loaded, starts checked, obstacles spawned).

    Examples
    --------
    >>> from manoa.scenario import parse_scenario
    >>> s = parse_scenario('''
    ... map: {width: 12, height: 12, coverage: 0.0, seed: 1}
    ... robots: [{start: [1.5, 1.5, 0.0], goal: [10.5, 10.5]}]
    ... obstacles: {count: 2, radius_m: 0.3, speed_mps: 0.3, seed: 4}
    ... planner: {name: idwa}
    ... ''')
    >>> s.planner
    'idwa'
    """
    loader, node = _compose(text, source)
    lines: Dict[PathKey, int] = {}
    ends: Dict[PathKey, int] = {}
    data = _convert(loader, node, (), lines, ends, source)
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}:1: expected a mapping of map, robots, planner (and obstacles, sim, ...)")
    s = Scenario(data, source, Path(base_dir) if base_dir is not None else Path.cwd(), lines, ends)
    _check_json_values(data, (), s.line_of, source)
    s.validate()
    if check_world:
        s.check_world()
    return s


#: Largest scenario file, bytes (a scenario is a few kilobytes; 16 MiB leaves room for long guides).
MAX_SCENARIO_BYTES = 16 * 2 ** 20


def load_scenario(path: Union[str, os.PathLike], check_world: bool = True) -> Scenario:
    """Loads and validates a YAML scenario file (a relative ``map`` path is relative to the file).

    Raises :class:`ScenarioError` (a ``manoa.Error``) naming the file, the line and the key.

    Examples
    --------
    >>> import manoa
    >>> s = manoa.load_scenario("examples/scenarios/idwa-20.yaml")   # doctest: +SKIP
    >>> s.seed                                                        # doctest: +SKIP
    7
    """
    p = Path(path)
    text = read_limited(p, ScenarioError, "scenario file", "no such file")
    return parse_scenario(text, source=str(path), base_dir=p.resolve().parent, check_world=check_world)


def read_limited(p: Path, error: type, kind: str, missing: str) -> str:
    """The text of a YAML input file of at most :data:`MAX_SCENARIO_BYTES`; raises ``error`` (a ``manoa.Error``
    class) naming the file: too large (``kind`` in the message), ``missing``, or unreadable."""
    try:
        size = p.stat().st_size
        if size > MAX_SCENARIO_BYTES:
            raise error(f"{p}: {size} bytes, more than the limit of {MAX_SCENARIO_BYTES} for a {kind}")
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error(f"{p}: {missing}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise error(f"{p}: cannot read ({e})") from None
