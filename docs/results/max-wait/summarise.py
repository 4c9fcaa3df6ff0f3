#!/usr/bin/env python3
"""The max-wait measurement's tables, from the folders run.sh wrote.

  docs/results/max-wait/summarise.py OUT > table.md

For each map and maximum wait: per policy the mean total wait per episode (an abandoned
request counts the maximum wait), the wait per request, p90 wait, empty km, the shares of
requests abandoned and served; then rollout-ce's gain over its base (auction) when its
planning model knows the maximum wait and when it does not (--unplanned-max-wait), on the
same episodes (the seeds are checked), and the aware rollout's gain over the unaware one,
each with the standard error of the paired differences.
"""
import csv
import math
import os
import re
import sys


def read(folder):
    rows = {}
    with open(os.path.join(folder, "results.csv")) as f:
        for r in csv.DictReader(f):
            rows[(r["policy"], int(r["episode"]))] = r
    with open(os.path.join(folder, "fleet.csv")) as f:
        for r in csv.DictReader(f):
            key = (r["policy"], int(r["episode"]))
            if key in rows:
                rows[key].update({"fleet_" + k: v for k, v in r.items()})
    return rows


def paired_gain(base, other):
    """1 - mean(other) / mean(base) over the episodes both have, and its standard error."""
    keys = sorted(set(base) & set(other))
    for k in keys:
        if base[k]["seed"] != other[k]["seed"]:
            sys.exit("episode %d: different seeds, not the same episodes" % k)
    xa = [float(base[k]["total_wait_min"]) for k in keys]
    xb = [float(other[k]["total_wait_min"]) for k in keys]
    n = len(keys)
    ma, mb = sum(xa) / n, sum(xb) / n
    r = mb / ma
    se = math.sqrt(sum((b - r * a) ** 2 for a, b in zip(xa, xb)) / max(1, n - 1) / n) / ma if n > 1 else float("nan")
    return 1 - r, se, n


def by_policy(rows, policy):
    return {e: r for (p, e), r in rows.items() if p == policy}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    runs = {}
    for name in sorted(os.listdir(out)):
        m = re.fullmatch(r"(.+)-w(\d+)(-unplanned)?", name)
        if m and os.path.exists(os.path.join(out, name, "results.csv")):
            runs.setdefault((m.group(1), int(m.group(2))), {})["unplanned" if m.group(3) else "aware"] = read(
                os.path.join(out, name))
    gains = []
    for (mapname, w) in sorted(runs, key=lambda k: (k[0], k[1])):
        rows = runs[(mapname, w)].get("aware")
        if not rows:
            continue
        policies = []
        for p, _ in rows:
            if p not in policies:
                policies.append(p)
        print("### %s, maximum wait %d min\n" % (mapname, w))
        print("| Policy | Episodes | Total wait (min) | Wait per request (min) | p90 wait (min) | Empty km | Abandoned | Served |")
        print("|---|---|---|---|---|---|---|---|")
        for p in policies:
            eps = by_policy(rows, p).values()
            n = len(eps)
            total = sum(float(r["total_wait_min"]) for r in eps)
            requests = sum(int(r["requests"]) for r in eps)
            served = sum(int(r["served"]) for r in eps)
            abandoned = sum(int(r.get("fleet_abandoned", 0)) for r in eps)
            p90 = sum(float(r["p90_wait_min"]) for r in eps) / n
            empty = sum(float(r.get("fleet_empty_km", "nan")) for r in eps) / n
            print("| %s | %d | %.2f | %.2f | %.2f | %.2f | %.1f%% | %.1f%% |" % (
                p, n, total / n, total / max(1, requests), p90, empty, 100.0 * abandoned / max(1, requests),
                100.0 * served / max(1, requests)))
        print()
        base = by_policy(rows, "auction")
        aware = by_policy(rows, "rollout-ce")
        unplanned = by_policy(runs[(mapname, w)].get("unplanned", {}), "rollout-ce")
        if base and aware:
            g, se, n = paired_gain(base, aware)
            line = "| %s | %d | %d | %.1f%% ± %.1f%% |" % (mapname, w, n, 100 * g, 100 * se)
            if unplanned:
                g2, se2, n2 = paired_gain(base, unplanned)
                g3, se3, _ = paired_gain(unplanned, aware)
                line += " %.1f%% ± %.1f%% (%d) | %.1f%% ± %.1f%% |" % (100 * g2, 100 * se2, n2, 100 * g3, 100 * se3)
            else:
                line += " not run | |"
            gains.append(line)
    if gains:
        print("### rollout-ce's gain over auction (1 - its total wait / auction's, same episodes)\n")
        print("| Map | Max wait (min) | Episodes | Model knows the max wait | Model does not (episodes) | Knowing it, over not |")
        print("|---|---|---|---|---|---|")
        print("\n".join(gains))


if __name__ == "__main__":
    main()
