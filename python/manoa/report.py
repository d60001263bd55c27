"""Tables as Markdown and CSV, and small statistics helpers for the experiment reports."""

from __future__ import annotations

import csv
import math
import statistics
from pathlib import Path
from typing import Any, List, Sequence


def fmt(v: Any, digits: int = 3) -> str:
    """A table cell: floats to ``digits`` significant decimals, NaN as an em dash."""
    if v is None:
        return "—"
    if isinstance(v, float):
        if math.isnan(v):
            return "—"
        if v != 0 and (abs(v) >= 1e5 or abs(v) < 1e-3):
            return f"{v:.{digits}e}"
        return f"{v:.{digits}f}"
    return str(v)


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[Any]], digits: int = 3) -> str:
    """A GitHub-flavoured Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(fmt(v, digits) for v in r) + " |")
    return "\n".join(lines) + "\n"


def write_table(folder: Path, header: Sequence[str], rows: Sequence[Sequence[Any]], stem: str = "table",
                title: str = "", notes: str = "", digits: int = 3) -> List[Path]:
    """Writes ``stem.md`` (title, table, notes) and ``stem.csv`` into ``folder``; returns both paths."""
    folder.mkdir(parents=True, exist_ok=True)
    md = folder / f"{stem}.md"
    text = (f"# {title}\n\n" if title else "") + markdown_table(header, rows, digits) + (f"\n{notes}\n" if notes else "")
    md.write_text(text, encoding="utf-8")
    cs = folder / f"{stem}.csv"
    with open(cs, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            w.writerow(["" if (isinstance(v, float) and math.isnan(v)) else v for v in r])
    return [md, cs]


def median(xs: Sequence[float]) -> float:
    return statistics.median(xs) if xs else float("nan")


def mean(xs: Sequence[float]) -> float:
    return statistics.fmean(xs) if xs else float("nan")


def std(xs: Sequence[float]) -> float:
    return statistics.pstdev(xs) if len(xs) > 1 else (0.0 if xs else float("nan"))
