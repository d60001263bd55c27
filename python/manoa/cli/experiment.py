"""``manoa experiment NAME | FILE.yaml``: run (or resume, or grow) a built-in suite or a suite file;
``manoa experiment paper`` runs the paper's four experiment sets and writes ``paper.md``."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Dict

from ._args import EXIT_INTERRUPTED, EXIT_OK, BadInput, _nonneg_int, _pos_int


def add_experiment(sub) -> None:
    """Registers the ``experiment`` sub-command on ``sub``."""
    from ..experiments import SUITES

    p = sub.add_parser("experiment", help="run an experiment suite",
                       description="Run (or resume) an experiment suite: " + ", ".join(
                           f"{n} ({s.description})" for n, s in SUITES.items()) + f"; {PAPER} runs "
                       + ", ".join(PAPER_SUITES) + " in turn and writes paper.md")
    p.add_argument("name", help="suite: " + " | ".join([*SUITES, PAPER]) + " | a suite file FILE.yaml (README "
                                "\"Writing a suite\")")
    p.add_argument("--runs", type=_pos_int, default=None, help="trials per configuration (default: the suite's)")
    p.add_argument("--seed", type=_nonneg_int, default=None,
                   help="master seed (default: a suite file's `seed`, else 0)")
    p.add_argument("--out", default="results", help="output folder (default ./results)")
    p.add_argument("--jobs", type=_pos_int, default=None, help="parallel trials (default: all cores)")
    p.add_argument("--fresh", action="store_true", help="discard an earlier run in the folder and start afresh")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--trace", action="store_true", help="also write each trial's trace (suites that support it)")
    p.add_argument("--dask", default=None, metavar="ADDRESS",
                   help="run the trials on a Dask cluster: a scheduler address (tcp://host:8786) or 'local' "
                        "(a LocalCluster of --jobs workers); pip install \"manoa[dask]\"")
    p.add_argument("--scenes", default=None,
                   help="comma-separated subset of a suite's scenes (fleet); a later run without it adds the rest")
    p.set_defaults(func=cmd_experiment)


def cmd_experiment(args) -> int:
    """Runs ``manoa experiment``; returns the exit status."""
    from ..experiments import SUITES
    from ..experiments.runner import run_suite

    from ..experiments.suite_file import is_suite_file, load_suite_file
    from ..experiments.user_suite import make_suite

    suites = dict(SUITES)
    seed = args.seed
    if args.name not in SUITES and args.name != PAPER and is_suite_file(args.name):
        if args.scenes:
            raise BadInput("experiment: --scenes chooses among the fleet suite's scenes; a suite file says its "
                           "scenes in `vary`")
        spec = load_suite_file(args.name)
        suites = {args.name: make_suite(spec)}
        seed = spec.seed if seed is None else seed
    elif args.name != PAPER and args.name not in SUITES:
        raise BadInput(f"experiment: unknown suite {args.name!r} (known: {', '.join(SUITES)}, {PAPER}, or a suite "
                       f"file FILE.yaml)")
    seed = 0 if seed is None else seed
    names = PAPER_SUITES if args.name == PAPER else [args.name]
    for name in names:
        opts: Dict[str, Any] = {}
        if args.trace:
            opts["trace"] = True
        if args.scenes:
            opts["scenes"] = [x.strip() for x in args.scenes.split(",") if x.strip()]
        summary = run_suite(suites[name], Path(args.out), runs=args.runs, seed=seed, jobs=args.jobs,
                            fresh=args.fresh, progress=not args.no_progress, options=opts or None,
                            dask=args.dask)
        if summary["interrupted"]:
            print(f"interrupted: {summary['completed']}/{summary['trials']} trials kept in {summary['folder']}/runs.csv; "
                  f"run the same command again to finish", file=sys.stderr)
            return EXIT_INTERRUPTED
        print(f"{summary['suite']}: {summary['completed']}/{summary['trials']} trials "
              f"({summary['ran_now']} run now, {summary['wall_s']} s) in {summary['folder']}")
        for o in summary["outputs"]:
            print(f"  {o}")
    if args.name == PAPER:
        print(f"  {_write_paper_summary(Path(args.out))}")
    return EXIT_OK


#: ``manoa experiment paper``: the paper's experiment sets, in order.
PAPER = "paper"
PAPER_SUITES = ["table2", "table3", "table4", "fig6"]
_PAPER_TITLES = {"table2": "Experiment 1 — global planning (Table 2, Figure 3)",
                 "table3": "Experiment 2 — local planning among moving obstacles (Table 3, Figure 4)",
                 "table4": "Experiment 3 — the fusion (Table 4, Figure 5)",
                 "fig6": "Experiment 4 — several robots by priority (Figure 6)"}


#: The further tables of each experiment that ``paper.md`` carries after its main one (with their notes).
_PAPER_EXTRA = {"table2": ["budget", "ablation"], "table3": ["ablation"], "table4": ["conditions"], "fig6": []}


def _write_paper_summary(out: Path) -> Path:
    """``OUT/paper.md``: each experiment's table with its notes, then its ablation and control tables, in the
    paper's order."""
    parts = ["# The paper's experiments, reproduced by `manoa experiment paper`\n",
             "The paper's methods (MANOA, IDWA, and its stacks) and ours (MANOA+, IDWA+) side by side, with the "
             "controls that separate them; see the README's \"The paper's methods and ours\".\n"]
    for name in PAPER_SUITES:
        table = out / name / "table.md"
        body = table.read_text(encoding="utf-8").split("\n", 1)[-1] if table.exists() else "(not run)\n"
        parts.append(f"## {_PAPER_TITLES[name]}\n\nFolder `{name}/` (runs, figures, manifest).\n{body}")
        for stem in _PAPER_EXTRA[name]:
            extra = out / name / f"{stem}.md"
            if extra.exists():
                text = extra.read_text(encoding="utf-8")
                title, _, rest = text.partition("\n")
                parts.append(f"### {title.lstrip('# ').strip()}\n{rest}")
    p = out / "paper.md"
    p.write_text("\n".join(parts), encoding="utf-8")
    return p
