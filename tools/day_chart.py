#!/usr/bin/env python3
"""Wait per hour of a day-long run, several runs side by side, with their network switches.

  tools/day_chart.py OUT START_HOUR LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a `fleetplay run --out` folder (requests.csv, and switches.csv for adaptive
policies); START_HOUR the local hour of day at time 0. Writes OUT/table.md (mean wait per
request for every hour and the day, requests per hour), OUT/day.dat, OUT/day.gp and
OUT/chart.png (gnuplot), the switches marked under each adaptive run's curve.
"""
import csv
import os
import subprocess
import sys


def read_run(run_dir):
    waits = {}  # hour -> [wait_min]
    with open(os.path.join(run_dir, "requests.csv")) as f:
        for row in csv.DictReader(f):
            if row["status"] == "rejected":
                continue
            hour = int(float(row["arrival_s"]) // 3600)
            waits.setdefault(hour, []).append(float(row["wait_min"]))
    switches = []
    path = os.path.join(run_dir, "switches.csv")
    if os.path.exists(path):
        with open(path) as f:
            for row in csv.DictReader(f):
                switches.append((float(row["time_min"]), row["from"], row["to"]))
    return waits, switches


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, start = sys.argv[1], int(sys.argv[2])
    runs = []
    for arg in sys.argv[3:]:
        label, _, run_dir = arg.partition("=")
        if not run_dir:
            sys.exit("expected LABEL=RUN_DIR, got " + arg)
        runs.append((label,) + read_run(run_dir))
    os.makedirs(out, exist_ok=True)
    hours = sorted({h for _, w, _ in runs for h in w})
    with open(os.path.join(out, "table.md"), "w") as t:
        t.write("| hour of day | requests | " + " | ".join(label for label, _, _ in runs) + " |\n")
        t.write("|---" * (len(runs) + 2) + "|\n")
        for h in hours:
            n = len(runs[0][1].get(h, []))
            cells = []
            for _, w, _ in runs:
                v = w.get(h, [])
                cells.append("%.2f" % (sum(v) / len(v)) if v else "-")
            t.write("| %02d:00 | %d | %s |\n" % ((start + h) % 24, n, " | ".join(cells)))
        cells = []
        for _, w, _ in runs:
            v = [x for h in w for x in w[h]]
            cells.append("**%.2f**" % (sum(v) / len(v)) if v else "-")
        total = sum(len(v) for v in runs[0][1].values())
        t.write("| day (mean wait, min) | %d | %s |\n" % (total, " | ".join(cells)))
        for label, _, sw in runs:
            if sw:
                t.write("\n%s switched %d times: %s\n" % (label, len(sw), "; ".join(
                    "%02d:%02d %s -> %s" % (((start * 60 + int(m)) // 60) % 24, int(m) % 60, a, b) for m, a, b in sw)))
    with open(os.path.join(out, "day.dat"), "w") as d:
        d.write("# hour_since_start " + " ".join(label for label, _, _ in runs) + "\n")
        for h in hours:
            vals = []
            for _, w, _ in runs:
                v = w.get(h, [])
                vals.append("%.4f" % (sum(v) / len(v)) if v else "NaN")
            d.write("%d %s\n" % (h, " ".join(vals)))
    marks = []
    for i, (label, _, sw) in enumerate(runs):
        for m, a, b in sw:
            marks.append("set arrow from %.3f, graph %.3f to %.3f, graph %.3f nohead lc %d lw 2" %
                         (m / 60.0, 0.02 * i, m / 60.0, 0.02 * i + 0.05, i + 1))
    xt = ", ".join('"%02d" %d' % ((start + h) % 24, h) for h in range(0, len(hours) + 1, 2))
    plots = ", ".join("'day.dat' using ($1+0.5):%d with linespoints lc %d title '%s'" % (i + 2, i + 1, label)
                      for i, (label, _, _) in enumerate(runs))
    with open(os.path.join(out, "day.gp"), "w") as g:
        g.write("set terminal pngcairo size 1100,500\nset output 'chart.png'\n")
        g.write('set xlabel "hour of day (switches marked at the bottom in the colour of their run)"\n')
        g.write("set ylabel 'mean wait per request (min, log scale)'\nset logscale y\nset key outside right\nset grid\n")
        g.write("set xtics (%s)\n" % xt)
        g.write("\n".join(marks) + "\n")
        g.write("plot " + plots + "\n")
    subprocess.run(["gnuplot", "day.gp"], cwd=out, check=True)
    print("wrote %s/table.md, day.dat, day.gp, chart.png" % out)


if __name__ == "__main__":
    main()
