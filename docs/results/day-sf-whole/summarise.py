#!/usr/bin/env python3
"""The whole-SF day's table and fleet-size chart, from the folders run.sh wrote.

  docs/results/day-sf-whole/summarise.py OUT > OUT/table.md   (and OUT/fleet-size.png)

Per fleet size and policy: requests, served share, mean and p90 wait per request (a request
still waiting at the end counts its wait so far), km driven empty, with a passenger; the
mean wait against SUMO's greedyClosest on the same requests; the run's CPU and wall time and
its peak resident memory (from its log: /usr/bin/time and the hourly lines). Then the
hourly resident memory and CPU time of each run, and a chart of mean and p90 wait against
taxis, one curve a policy (gnuplot, when installed).
"""
import csv
import os
import re
import shutil
import subprocess
import sys


def one_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows[0] if rows else None


def log_facts(path):
    facts = {"hours": []}
    if not os.path.exists(path):
        return facts
    with open(path) as f:
        for line in f:
            m = re.match(r"hour\s+(\d\d):00-\d\d:00\s+(\d+) requests .*RSS ([\d.]+) MiB\s+([\d.]+) s wall(?:\s+([\d.]+) s CPU)?", line)
            if m:
                facts["hours"].append((m.group(1), int(m.group(2)), float(m.group(3)), float(m.group(4)),
                                       float(m.group(5)) if m.group(5) else None))
            m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", line)
            if m:
                facts["max_rss_mib"] = int(m.group(1)) / 1024
            m = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", line)
            if m:
                parts = [float(p) for p in m.group(1).split(":")]
                facts["wall_s"] = sum(p * 60 ** (len(parts) - 1 - i) for i, p in enumerate(parts))
            m = re.search(r"Command being timed: (.*)", line)
            if m:  # the policy's parameters, named in the table
                facts["params"] = re.findall(r"--param [\w-]+?\.(\S+?)[\"']?(?=\s|$)", m.group(1))
            m = re.search(r"User time \(seconds\): ([\d.]+)", line)
            if m:
                facts["user_s"] = float(m.group(1))
            m = re.search(r"System time \(seconds\): ([\d.]+)", line)
            if m:
                facts["sys_s"] = float(m.group(1))
    return facts


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    runs = {}
    for sub in sorted(os.listdir(out)):
        m = re.fullmatch(r"t(\d+)", sub)
        if not m or not os.path.isdir(os.path.join(out, sub)):
            continue
        taxis = int(m.group(1))
        for name in sorted(os.listdir(os.path.join(out, sub))):
            folder = os.path.join(out, sub, name)
            results = os.path.join(folder, "results.csv")
            if not os.path.isdir(folder) or not os.path.exists(results):
                continue
            r = one_row(results)
            fleet = one_row(os.path.join(folder, "fleet.csv")) if os.path.exists(os.path.join(folder, "fleet.csv")) else {}
            runs[(taxis, r["policy"])] = (r, fleet or {}, log_facts(folder + ".log"))
    if not runs:
        sys.exit(f"no finished runs under {out}")
    print("# The whole SF extract's real day in SUMO (issue 39)\n")
    print("| taxis | policy | requests | served | mean wait (min) | p90 wait (min) | vs greedyClosest | empty km | occupied km | decision mean / max (ms) | CPU (min) | wall (min) | peak RSS (MiB) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (taxis, policy) in sorted(runs, key=lambda k: (k[0], k[1])):
        r, fleet, facts = runs[(taxis, policy)]
        gc = runs.get((taxis, "sumo:greedyClosest"))
        mean = float(r["mean_wait_min"])
        vs = f"{mean / float(gc[0]['mean_wait_min']):.2f}x" if gc and policy != "sumo:greedyClosest" else "–"
        cpu = facts.get("user_s", 0) + facts.get("sys_s", 0)
        served = int(r["served"]) / max(1, int(r["requests"]))
        label = policy + (f" ({', '.join(facts['params'])})" if facts.get("params") else "")
        decisions = ("–" if policy.startswith("sumo:")
                     else f"{float(r['decision_ms_mean']):.1f} / {float(r['decision_ms_max']):.0f}")
        print(f"| {taxis} | {label} | {r['requests']} | {100 * served:.1f}% | {mean:.2f} | {float(r['p90_wait_min']):.2f} | {vs} | "
              f"{float(fleet.get('empty_km', 'nan')):.0f} | {float(fleet.get('occupied_km', 'nan')):.0f} | {decisions} | "
              f"{cpu / 60:.1f} | {facts.get('wall_s', float('nan')) / 60:.1f} | {facts.get('max_rss_mib', float('nan')):.0f} |")
    print("\nPer simulated hour (RSS in MiB at the hour's end; CPU seconds spent in the hour, where the log has them):\n")
    for (taxis, policy) in sorted(runs, key=lambda k: (k[0], k[1])):
        hours = runs[(taxis, policy)][2]["hours"]
        if not hours:
            continue
        cells, last = [], 0.0
        for h, n, rss, wall, cpu in hours:
            spent = "" if cpu is None else f", {cpu - last:.0f} s"
            if cpu is not None:
                last = cpu
            cells.append(f"{h}h {n} req {rss:.0f}{spent}")
        print(f"- {taxis} taxis, {policy}: " + "; ".join(cells))
    dat = os.path.join(out, "fleet-size.dat")
    policies = sorted({p for _, p in runs})
    with open(dat, "w") as f:
        for p in policies:
            f.write(f"# {p}\n")
            for taxis in sorted({t for t, q in runs if q == p}):
                r = runs[(taxis, p)][0]
                f.write(f"{taxis} {r['mean_wait_min']} {r['p90_wait_min']}\n")
            f.write("\n\n")
    if shutil.which("gnuplot"):
        plots = ", ".join(f"'{dat}' index {i} using 1:2 with linespoints title '{p} mean', "
                          f"'{dat}' index {i} using 1:3 with linespoints dashtype 2 title '{p} p90'"
                          for i, p in enumerate(policies))
        script = (f"set terminal pngcairo size 900,540; set output '{os.path.join(out, 'fleet-size.png')}';"
                  "set xlabel 'taxis'; set ylabel 'wait per request (min)'; set logscale y; set key outside;"
                  f"set title 'Whole SF extract, 23 May 2008 04:00 to 04:00, in SUMO'; plot {plots}")
        subprocess.run(["gnuplot", "-e", script], check=True)
        print(f"\n![wait against taxis](fleet-size.png)")


if __name__ == "__main__":
    main()
