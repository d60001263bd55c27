"""Writes ``maze-32.map`` (a 32 × 32 Moving AI maze with corridors 2 cells wide, walls 1 cell thick) and
``maze-32.scen`` (10 seeded start/goal rows with their optimal octile lengths, no corner cutting, found
here by a plain Dijkstra search independent of manoa). Run from anywhere: ``python make_maze.py``; the same
seed gives the same files."""

import heapq
import math
import random
from pathlib import Path

SIZE, CORRIDOR, SEED, ROWS = 32, 2, 7, 10


def maze(seed: int = SEED):
    """Rows of ``.``/``@`` (top row first): a depth-first maze on a lattice of 2-wide corridors."""
    step = CORRIDOR + 1
    n = (SIZE + 1) // step  # corridor cells per side: 11 for 32
    grid = [["@"] * SIZE for _ in range(SIZE)]

    def carve(r0, c0, r1, c1):
        for r in range(r0, r1):
            for c in range(c0, c1):
                grid[r][c] = "."

    rng, seen, stack = random.Random(seed), {(0, 0)}, [(0, 0)]
    carve(0, 0, CORRIDOR, CORRIDOR)
    while stack:
        r, c = stack[-1]
        nxt = [(r + dr, c + dc) for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0))
               if 0 <= r + dr < n and 0 <= c + dc < n and (r + dr, c + dc) not in seen]
        if not nxt:
            stack.pop()
            continue
        nr, nc = rng.choice(nxt)
        carve(min(r, nr) * step, min(c, nc) * step, max(r, nr) * step + CORRIDOR, max(c, nc) * step + CORRIDOR)
        seen.add((nr, nc))
        stack.append((nr, nc))
    return ["".join(row) for row in grid]


def octile(rows, start, goal):
    """Optimal 8-connected length from ``start`` to ``goal`` (``(x, y)`` cells, y from the top), no corner
    cutting: a diagonal step needs both cells beside it free."""
    free = lambda x, y: 0 <= x < SIZE and 0 <= y < SIZE and rows[y][x] == "."  # noqa: E731
    dist, heap = {start: 0.0}, [(0.0, start)]
    while heap:
        d, (x, y) = heapq.heappop(heap)
        if (x, y) == goal:
            return d
        if d > dist[(x, y)]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if (dx or dy) and free(x + dx, y + dy) and (not (dx and dy) or (free(x + dx, y) and free(x, y + dy))):
                    nd = d + (math.sqrt(2) if dx and dy else 1.0)
                    if nd < dist.get((x + dx, y + dy), math.inf):
                        dist[(x + dx, y + dy)] = nd
                        heapq.heappush(heap, (nd, (x + dx, y + dy)))
    return None


def main() -> None:
    here = Path(__file__).resolve().parent
    rows = maze()
    (here / "maze-32.map").write_text(f"type octile\nheight {SIZE}\nwidth {SIZE}\nmap\n" + "\n".join(rows) + "\n")
    rng = random.Random(SEED)
    cells = [(x, y) for y in range(SIZE) for x in range(SIZE) if rows[y][x] == "."]
    lines = ["version 1"]
    while len(lines) <= ROWS:
        a, b = rng.sample(cells, 2)
        opt = octile(rows, a, b)
        lines.append(f"{int(opt // 4)}\tmaze-32.map\t{SIZE}\t{SIZE}\t{a[0]}\t{a[1]}\t{b[0]}\t{b[1]}\t{opt:.8f}")
    (here / "maze-32.scen").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
