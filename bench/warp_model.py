#!/usr/bin/python3
"""What a warp of 32 lockstep threads executes in the 3D fluid sweep, for three candidate loops.

A model, not a benchmark: it decides which sweep variants are worth a GPU's time (bench/README.md).
Particles on a jittered cubic lattice (dp = 1, h = sqrt(3) dp, cells of half a support, as the 3D dam
break), sorted by cell as the CUDA backend sorts them; a warp is 32 consecutive interior particles. In
one row of adjacent cells the threads of a warp run the candidate loop together: it takes as many
iterations as its longest thread, and an iteration runs the pair sums whenever at least one thread
accepts its candidate. Counted per warp:
  plain      the row sweep of neighbours/neighbour_loop.hpp (every candidate of the row's cells);
  x-order    the x-ordered walk (--x-order): forward and backward from the own column, each stopping
             at the first candidate past the row's reach along x;
  row masks  (--row-masks): the row's candidates tested 32 at a time into a mask, then one sum per set
             bit, as many as the thread with the most;
  one by one each thread searching on to its next accepted candidate before each sum (what batching
             pairs one at a time would cost: the warp waits for its longest search);
  cluster    the warp as one cluster of i-particles: it loads the candidates of the rows around all of
             its cells 32 at a time, every thread tests every candidate (one broadcast each, no
             divergence), keeps its accepted pairs in a queue of Q slots, and the warp sums the queues
             in rounds when one could overflow. Printed apart: tests per warp, and rounds per warp
             with the lanes busy in them.
  paired     two particles per thread (2t and 2t + 1 of 64 consecutive ones): one x-ordered walk over
             the union of their rows, each candidate loaded once and tested for both, a sum for
             either particle whenever one of the warp's threads accepts for it. Counted against the
             x-ordered walk of the same 64 particles by two warps, on groups whose pairs each share a
             row of cells (the others would need a second walk); printed apart, on a lattice long in x
             as the dam break's rows are.
Run with Debian's python3 (numpy): /usr/bin/python3 bench/warp_model.py
"""
import math

import numpy as np

DP = 1.0
H = math.sqrt(3.0) * DP
SUPPORT = 2.0 * H
REACH = 2
CELL = SUPPORT / REACH
LIMIT2 = SUPPORT * SUPPORT * (1.0 + 1.0 / 1024.0)  # the culling margin of neighbour_loop.hpp
X_BITS = 8


def gap(k, x):
    """Distance along one axis from x (0 <= x < CELL in its cell) to the cell k cells away."""
    if k > 0:
        return k * CELL - x
    if k < 0:
        return x - (k + 1) * CELL
    return 0.0


def lattice(n=36, seed=2, shape=None):
    rng = np.random.default_rng(seed)
    axes = [np.arange(k) for k in (shape or (n, n, n))]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3) * DP + 0.5 * DP
    pos = g + rng.normal(0.0, 0.05 * DP, g.shape)
    cell = np.floor(pos / CELL).astype(int)
    return pos, cell


class Sorted:
    def __init__(self, pos, cell, x_order):
        nc = cell.max(0) + 1
        key = cell[:, 0] + nc[0] * (cell[:, 1] + nc[1] * cell[:, 2])
        rel = pos - cell * CELL
        q = np.minimum((rel[:, 0] / CELL * 2**X_BITS).astype(int), 2**X_BITS - 1)
        order = np.lexsort((q, key)) if x_order else np.argsort(key, kind="stable")
        self.pos, self.cell, self.rel, self.nc = pos[order], cell[order], rel[order], nc
        self.begin = np.searchsorted(key[order], np.arange(nc.prod() + 1))

    def warps(self, stride=7):
        inner = np.nonzero(np.all((self.cell >= 3) & (self.cell <= self.nc - 4), axis=1))[0]
        return [inner[i : i + 32] for i in range(0, len(inner) - 32, 32 * stride)]

    def accepted(self, i, j):
        return j != i and float(((self.pos[i] - self.pos[j]) ** 2).sum()) < SUPPORT * SUPPORT

    def rows(self, i):
        """(row key, cx, lo, hi, across2) of every row of adjacent cells particle i can reach."""
        r = self.rel[i]
        cx, cy, cz = self.cell[i]
        for dz in range(-REACH, REACH + 1):
            for dy in range(-REACH, REACH + 1):
                across2 = gap(dz, r[2]) ** 2 + gap(dy, r[1]) ** 2
                if across2 > LIMIT2:
                    yield None
                    continue
                lo, hi = -REACH, REACH
                while lo < 0 and across2 + gap(lo, r[0]) ** 2 > LIMIT2:
                    lo += 1
                while hi > 0 and across2 + gap(hi, r[0]) ** 2 > LIMIT2:
                    hi -= 1
                yield self.nc[0] * ((cy + dy) + self.nc[1] * (cz + dz)), cx, lo, hi, across2

    def plain(self, i, row):
        key, cx, lo, hi, _ = row
        return [[self.accepted(i, j) for j in range(self.begin[key + cx + lo], self.begin[key + cx + hi + 1])]]

    def x_ordered(self, i, row):
        key, cx, lo, hi, across2 = row
        along = reach_along(across2)
        forward, backward = [], []
        for j in range(self.begin[key + cx], self.begin[key + cx + hi + 1]):
            forward.append(self.accepted(i, j))
            if self.pos[j, 0] - self.pos[i, 0] > along:
                break
        for j in range(self.begin[key + cx] - 1, self.begin[key + cx + lo] - 1, -1):
            backward.append(self.accepted(i, j))
            if self.pos[i, 0] - self.pos[j, 0] > along:
                break
        return [forward, backward]


def reach_along(across2):
    """How far along x the x-ordered walk goes in a row across2 (squared) away, with the slack of x order."""
    return math.sqrt(max(LIMIT2 - across2, 0.0)) + CELL / 2**X_BITS


def lockstep(loops):
    """Iterations and iterations with a sum of one loop run by a warp (loops: per thread, accepted flags)."""
    length = max((len(s) for s in loops), default=0)
    sums = sum(any(len(s) > t and s[t] for s in loops) for t in range(length))
    return length, sums


def warp_count(sweep, w, walk):
    """Iterations and iterations with a sum of the warp of particles w, row by row and part by part."""
    iters = sums = 0
    per_thread = [list(sweep.rows(i)) for i in w]
    for r in range(len(per_thread[0])):
        loops = [walk(i, rows[r]) if rows[r] else [] for i, rows in zip(w, per_thread)]
        for part in range(max(len(lp) for lp in loops)):
            it, su = lockstep([lp[part] if part < len(lp) else [] for lp in loops])
            iters, sums = iters + it, sums + su
    return iters, sums


def count(sweep, walk):
    warps = sweep.warps()
    iters, sums = np.sum([warp_count(sweep, w, walk) for w in warps], axis=0)
    return iters / len(warps), sums / len(warps)


def count_masks(sweep, chunk=32):
    iters = sums = 0
    warps = sweep.warps()
    for w in warps:
        per_thread = [list(sweep.rows(i)) for i in w]
        for r in range(len(per_thread[0])):
            loops = [sweep.plain(i, rows[r])[0] if rows[r] else [] for i, rows in zip(w, per_thread)]
            length = max(len(s) for s in loops)
            for c in range(0, length, chunk):
                iters += min(chunk, length - c)
                sums += max(sum(s[c : c + chunk]) for s in loops)
    return iters / len(warps), sums / len(warps)


def count_one_by_one(sweep):
    tests = sums = 0
    warps = sweep.warps()
    for w in warps:
        streams = []
        for i in w:
            flags = []
            for row in sweep.rows(i):
                if row:
                    flags += sweep.plain(i, row)[0]
            streams.append(flags)
        at = [0] * len(streams)
        while True:
            searched, holding = [], False
            for t, s in enumerate(streams):
                start = at[t]
                while at[t] < len(s) and not s[at[t]]:
                    at[t] += 1
                if at[t] < len(s):
                    holding = True
                    at[t] += 1
                searched.append(at[t] - start)
            if not holding:
                break
            tests, sums = tests + max(searched), sums + 1
    return tests / len(warps), sums / len(warps)


def count_cluster(sweep, queue=16, sub=8):
    """Per warp: candidates (each tested by all 32 threads), pushes into the queues and sum rounds,
    with the lanes busy in the rounds; the candidates are those of the rows around the warp's box of
    cells, trimmed along x to the warp's reach."""
    cands = pushes = rounds = busy = 0
    warps = sweep.warps()
    for w in warps:
        lo, hi = sweep.cell[w].min(0), sweep.cell[w].max(0)
        xmin, xmax = sweep.pos[w, 0].min(), sweep.pos[w, 0].max()
        order = []
        for z in range(lo[2] - REACH, hi[2] + REACH + 1):
            for y in range(lo[1] - REACH, hi[1] + REACH + 1):
                gy = max(0, lo[1] - y - 1, y - hi[1] - 1) * CELL
                gz = max(0, lo[2] - z - 1, z - hi[2] - 1) * CELL
                if gy * gy + gz * gz > LIMIT2:
                    continue
                along = math.sqrt(LIMIT2 - gy * gy - gz * gz)
                key = sweep.nc[0] * (y + sweep.nc[1] * z)
                for j in range(sweep.begin[key + lo[0] - REACH], sweep.begin[key + hi[0] + REACH + 1]):
                    if xmin - along <= sweep.pos[j, 0] <= xmax + along:
                        order.append(j)
        acc = np.array([[sweep.accepted(i, j) for j in order] for i in w], dtype=int)
        fill = np.zeros(len(w), int)
        for s in range(0, len(order), sub):
            if fill.max() + sub > queue:
                rounds, busy, fill[:] = rounds + fill.max(), busy + fill.sum(), 0
            add = acc[:, s : s + sub].sum(1)
            pushes, fill = pushes + add.max(), fill + add
        rounds, busy, cands = rounds + fill.max(), busy + fill.sum(), cands + len(order)
    n = len(warps)
    return cands / n, pushes / n, rounds / n, busy / max(rounds, 1)


def paired_walk(sweep, a, b, row_a, row_b):
    """The x-ordered walk of two particles of one row of cells over the union of their reach: forward
    from the lower own column, backward from the column before it, each stopping once a candidate lies
    beyond both particles' reach along x. Per iteration, whether a and b accept the candidate."""
    rows = [r for r in (row_a, row_b) if r]
    if not rows:
        return [[], []]
    key = rows[0][0]
    cx = min(sweep.cell[a][0], sweep.cell[b][0])
    lo = min(r[1] + r[2] for r in rows)
    hi = max(r[1] + r[3] for r in rows)
    reach = [(i, reach_along(r[4])) for i, r in ((a, row_a), (b, row_b)) if r]
    flags = lambda j: (bool(row_a) and sweep.accepted(a, j), bool(row_b) and sweep.accepted(b, j))
    forward, backward = [], []
    for j in range(sweep.begin[key + cx], sweep.begin[key + hi + 1]):
        forward.append(flags(j))
        if all(sweep.pos[j, 0] - sweep.pos[i, 0] > along for i, along in reach):
            break
    for j in range(sweep.begin[key + cx] - 1, sweep.begin[key + lo] - 1, -1):
        backward.append(flags(j))
        if all(sweep.pos[i, 0] - sweep.pos[j, 0] > along for i, along in reach):
            break
    return [forward, backward]


def count_paired(sweep, stride=3):
    """Per group of 64 particles whose pairs (2t, 2t + 1) each share a row of cells: iterations and sums
    of the x-ordered walk by two warps, then of the paired walk by one (its sums for the first and the
    second particle apart); the share of such pairs in different cells, and of groups left out."""
    inner = np.nonzero(np.all((sweep.cell >= 3) & (sweep.cell <= sweep.nc - 4), axis=1))[0]
    groups = [inner[i : i + 64] for i in range(0, len(inner) - 64, 64 * stride)]
    single = np.zeros(2)
    paired = np.zeros(3)
    kept = straddling = 0
    for w in groups:
        pairs = list(zip(w[0::2], w[1::2]))
        if not all((sweep.cell[a][1:] == sweep.cell[b][1:]).all() for a, b in pairs):
            continue
        kept += 1
        straddling += sum(int(sweep.cell[a][0] != sweep.cell[b][0]) for a, b in pairs)
        for half in (w[:32], w[32:]):
            single += warp_count(sweep, half, sweep.x_ordered)
        rows = [(list(sweep.rows(a)), list(sweep.rows(b))) for a, b in pairs]
        for r in range(len(rows[0][0])):
            loops = [paired_walk(sweep, a, b, ra[r], rb[r]) for (a, b), (ra, rb) in zip(pairs, rows)]
            for part in range(2):
                walks = [lp[part] for lp in loops]
                length = max(len(s) for s in walks)
                paired[0] += length
                for k in range(2):
                    paired[1 + k] += sum(any(len(s) > t and s[t][k] for s in walks) for t in range(length))
    return single / kept, paired / kept, straddling / (32 * kept), 1 - kept / len(groups)


def main():
    pos, cell = lattice()
    plain = Sorted(pos, cell, x_order=False)
    ordered = Sorted(pos, cell, x_order=True)
    rows = {
        "plain": count(plain, plain.plain),
        "x-order": count(ordered, ordered.x_ordered),
        "row masks": count_masks(plain),
        "one by one": count_one_by_one(plain),
    }
    # instructions per candidate test and per pair sum (3D Verlet dam-break sweep, SASS: about 94 per sum)
    test_cost, sum_cost = 20, 94
    extra = {"row masks": (2, 8), "one by one": (4, 0)}
    base = rows["plain"][0] * test_cost + rows["plain"][1] * sum_cost
    print("loop        iterations/warp  sums/warp  work vs plain (%d per test, %d per sum)" % (test_cost, sum_cost))
    for name, (iters, sums) in rows.items():
        dt, ds = extra.get(name, (0, 0))
        work = iters * (test_cost + dt) + sums * (sum_cost + ds)
        print("%-11s %15.0f %10.0f  %.3f" % (name, iters, sums, work / base))
    tests, pushes, rounds, lanes = count_cluster(ordered)
    # a broadcast test about 11 instructions, a push 11, a round the sum and 10 for its queue slot
    work = tests * 11 + pushes * 11 + rounds * (sum_cost + 10)
    print("cluster     %15.0f tests, %.0f pushes, %.0f rounds of %.1f lanes: %.3f of plain" % (tests, pushes, rounds, lanes, work / base))
    # the profiled costs of the dam break's x-ordered sweep (bench/RESULTS.md 2026-12-23): 25 instructions
    # per candidate, 58 per sum; the second particle's distance test and select about 8 more per candidate
    pos, cell = lattice(shape=(120, 14, 14))
    (iters, sums), (p_iters, p_first, p_second), straddle, left = count_paired(Sorted(pos, cell, x_order=True))
    single_work = iters * 25 + sums * 58
    paired_work = p_iters * (25 + 8) + (p_first + p_second) * 58
    print("paired      64 particles: x-order %.0f iterations and %.0f sums, paired %.0f and %.0f + %.0f: %.3f of "
          "the candidates' and sums' work (%.0f %% of pairs in two cells, %.0f %% of groups left out)"
          % (iters, sums, p_iters, p_first, p_second, paired_work / single_work, 100 * straddle, 100 * left))


if __name__ == "__main__":
    main()
