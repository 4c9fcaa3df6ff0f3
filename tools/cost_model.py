#!/usr/bin/env python3
"""The cost model of a decision (issue 39): exponents of decision time in m, R and n.

  build/bench/cost_model --benchmark_out=cm.json --benchmark_out_format=json
  tools/cost_model.py cm.json OUT_DIR

Reads bench/cost_model.cc's results (CPU time per decision), fits log(time) = a + b log(x)
by least squares along each sweep (m at R = m and R at m = 15 on the SF large cut, n over
four maps at m = R = 15) for each policy, and writes OUT_DIR/cost_model.md (the exponents and
the points), cost_model.dat and, with gnuplot, cost_model.png (the three log-log charts).
Rollout-ce's times are per 100 trajectories (its time is linear in them).
"""
import json
import math
import os
import subprocess
import sys

POLICIES = {0: "auction", 1: "greedy", 2: "rollout-ce over auction"}
MAPS = {0: "default grid", 1: "SF small", 2: "SF large", 3: "SF whole"}
LARGE = 2


def fit(points):
    """Least-squares slope and intercept of log y on log x."""
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return b, my - b * mx


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, out = sys.argv[1:3]
    with open(path) as f:
        runs = json.load(f)["benchmarks"]
    rows = []  # (map, m, r, policy, n, microseconds per decision, per 100 trajectories for rollout)
    for b in runs:
        if b.get("run_type") != "iteration" or "error_occurred" in b:
            continue
        parts = b["name"].split("/")
        mp, m, r, pol = (int(v) for v in parts[1:5])
        us = b["cpu_time"] * {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        if b.get("samples", 0) > 0:
            us *= 100.0 / b["samples"]
        rows.append((mp, m, r, pol, int(b["n"]), us))
    sweeps = {
        "m (R = m, SF large)": lambda row: row[0] == LARGE and row[1] == row[2],
        "R (m = 15, SF large)": lambda row: row[0] == LARGE and row[1] == 15,
        "n (m = R = 15, four maps)": lambda row: row[1] == 15 and row[2] == 15,
    }
    axis = {"m (R = m, SF large)": 1, "R (m = 15, SF large)": 2, "n (m = R = 15, four maps)": 4}
    os.makedirs(out, exist_ok=True)
    md = ["# Decision time against m, R and n", "",
          "CPU time of one decision (bench/cost_model.cc: synthetic states, half the taxis free;",
          "rollout-ce per 100 trajectories x t = 10, one thread), fitted as time ~ x^b along each sweep.", "",
          "| policy | sweep | exponent b | points (x: time) |", "|---|---|---|---|"]
    dat = []
    for pol, name in POLICIES.items():
        for sweep, keep in sweeps.items():
            pts = sorted((row[axis[sweep]], row[5]) for row in rows if row[3] == pol and keep(row))
            if len(pts) < 2:
                continue
            b, _ = fit(pts)
            unit = "ms" if pol == 2 else "us"
            shown = ", ".join("%d: %.3g" % (x, y / 1000 if pol == 2 else y) for x, y in pts)
            md.append("| %s | %s | %.2f | %s (%s) |" % (name, sweep, b, shown, unit))
            for x, y in pts:
                dat.append("%d %d %g %g" % (pol, list(sweeps).index(sweep), x, y))
    with open(os.path.join(out, "cost_model.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, "cost_model.dat"), "w") as f:
        f.write("# policy sweep x microseconds\n" + "\n".join(dat) + "\n")
    plots = []
    for i, sweep in enumerate(sweeps):
        series = ", ".join(
            "'cost_model.dat' using ($1==%d && $2==%d ? $3 : 1/0):4 with linespoints title '%s'" % (pol, i, name)
            for pol, name in POLICIES.items())
        plots.append("set title '%s'; set xlabel '%s'; plot %s" % (sweep, sweep.split()[0], series))
    script = ("set terminal png size 1500,450; set output 'cost_model.png'; set multiplot layout 1,3; "
              "set logscale xy; set ylabel 'microseconds a decision'; set key top left; " + "; ".join(plots) +
              "; unset multiplot")
    try:
        subprocess.run(["gnuplot", "-e", script], cwd=out, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print("no chart (gnuplot: %s)" % e, file=sys.stderr)
    print("wrote %s/cost_model.md, cost_model.dat%s" % (out, ", cost_model.png" if os.path.exists(
        os.path.join(out, "cost_model.png")) else ""))


if __name__ == "__main__":
    main()
