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


def wilcoxon_signed_rank(a: Sequence[float], b: Sequence[float]) -> float:
    """One-sided p-value of the Wilcoxon signed-rank test that the paired values ``a`` tend to be
    smaller than ``b``.

    Zero differences are dropped (Wilcoxon's rule); ties among the others get mid-ranks. With at most 25
    non-zero pairs the p-value is exact (the distribution of the rank sum by enumeration over the ranks
    as given, doubled to keep mid-ranks integral); above that, the normal approximation with a continuity
    correction. ``nan`` when every pair is tied.

    >>> round(wilcoxon_signed_rank([1, 2, 3, 4, 5, 6], [2, 3, 4, 5, 6, 7]), 4)  # all six smaller
    0.0156
    """
    d = [float(y) - float(x) for x, y in zip(a, b) if float(y) != float(x)]
    n = len(d)
    if n == 0:
        return float("nan")
    order = sorted(range(n), key=lambda i: abs(d[i]))
    ranks = [0.0] * n
    i = 0
    while i < n:
        j = i
        while j + 1 < n and abs(d[order[j + 1]]) == abs(d[order[i]]):
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2 + 1
        i = j + 1
    w_plus = sum(r for r, x in zip(ranks, d) if x > 0)  # pairs where a is smaller
    if n <= 25:
        twice = [int(round(2 * r)) for r in ranks]
        total = sum(twice)
        counts = [0] * (total + 1)
        counts[0] = 1
        for r in twice:
            for s in range(total, r - 1, -1):
                counts[s] += counts[s - r]
        need = int(round(2 * w_plus))
        return sum(counts[need:]) / 2 ** n
    mu = n * (n + 1) / 4
    sigma = math.sqrt(sum(r * r for r in ranks) / 4)
    z = (w_plus - mu - 0.5) / sigma
    return 0.5 * math.erfc(z / math.sqrt(2))
