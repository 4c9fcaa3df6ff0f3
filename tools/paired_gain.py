#!/usr/bin/env python3
"""Relative improvement of policy B over policy A on the same episodes of an evaluation.

  tools/paired_gain.py results.csv A B [DEMAND]

gain = 1 - mean(total wait of B) / mean(total wait of A) over the episodes both finished
(every policy of an evaluation faces the same episodes), with its standard error from the
paired per-episode differences (delta method) and the share of episodes B waited less.
"""
import csv
import math
import sys


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    path, a, b = sys.argv[1:4]
    demand = sys.argv[4] if len(sys.argv) > 4 else None
    waits = {a: {}, b: {}}
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["policy"] in waits and (demand is None or row["demand"] == demand):
                waits[row["policy"]][(row["demand"], int(row["episode"]))] = float(row["total_wait_min"])
    keys = sorted(set(waits[a]) & set(waits[b]))
    if len(keys) < 2:
        sys.exit("fewer than two episodes with both %s and %s" % (a, b))
    n = len(keys)
    xa = [waits[a][k] for k in keys]
    xb = [waits[b][k] for k in keys]
    ma, mb = sum(xa) / n, sum(xb) / n
    gain = 1 - mb / ma
    # Delta method for the ratio of paired means: var(mb/ma) ~ var(xb - r xa) / (n ma^2).
    r = mb / ma
    resid = [yb - r * ya for ya, yb in zip(xa, xb)]
    var = sum(e * e for e in resid) / (n - 1)
    se = math.sqrt(var / n) / ma
    better = sum(1 for ya, yb in zip(xa, xb) if yb < ya)
    worse = sum(1 for ya, yb in zip(xa, xb) if yb > ya)
    print("%d episodes: %s %.2f min, %s %.2f min per episode (total wait)" % (n, a, ma, b, mb))
    print("relative improvement of %s over %s: %.1f%% +- %.1f%% (standard error)" % (b, a, 100 * gain, 100 * se))
    print("%s waited less in %d episodes, more in %d, the same in %d" % (b, better, worse, n - better - worse))


if __name__ == "__main__":
    main()
