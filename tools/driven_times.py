#!/usr/bin/env python3
"""How long SUMO's vehicles take to drive the routes its router plans, against the router's
free-flow estimate and against that estimate plus each traffic light's mean wait (what
fleetplay plans with `[sumo] signal_delays = true`).

  tools/driven_times.py NET.net.xml [--trips N] [--seed S] [--vtype-file F --vtype T]
                        [--tls-programs ADD.xml ...]

N random routes between drivable streets (findRoute, free flow over 30 s), one vehicle each,
departing 10 s apart on an otherwise empty net so they hardly meet; their tripinfo durations
are compared with the route's free-flow time and with it plus, for every traffic light the
route passes, sum over the link's non-green spans d of d^2 / (2 C) (the mean wait of an
arrival at a random time of the cycle C). Prints the median, p10 and p90 of driven / planned.
Each light runs the program loaded last, as in SUMO: the net's last, or the last of the
--tls-programs files (additional files SUMO loads too, e.g. a scenario's own programs).
Needs SUMO's python tools (SUMO_HOME or /usr/share/sumo/tools).
"""
import argparse
import os
import random
import sys
import tempfile
import xml.etree.ElementTree as ET

SUMO_HOME = os.environ.get("SUMO_HOME", "/usr/share/sumo")
sys.path.insert(0, os.path.join(SUMO_HOME, "tools"))
import sumolib  # noqa: E402
import traci  # noqa: E402


def last_programs(net, program_files):
    """tl id -> [(duration, state)] of the program SUMO runs: the one loaded last."""
    programs = {}
    for tls in net.getTrafficLights():
        loaded = list(tls.getPrograms().values())
        if loaded:
            programs[tls.getID()] = [(p.duration, p.state) for p in loaded[-1].getPhases()]
    for f in program_files:
        for tl in ET.parse(f).getroot().iter("tlLogic"):
            programs[tl.get("id")] = [(float(ph.get("duration")), ph.get("state")) for ph in tl.iter("phase")]
    return programs


def link_waits(programs):
    """(tl id, link index) -> mean wait at the light."""
    waits = {}
    for tl_id, phases in programs.items():
        cycle = sum(d for d, _ in phases)
        if cycle <= 0:
            continue
        links = max(len(s) for _, s in phases)
        for link in range(links):
            red = [link < len(s) and s[link] in "ryu" for _, s in phases]
            # rotate so that the cycle starts with a green phase: every red span is then whole
            if all(red):
                waits[(tl_id, link)] = cycle / 2
                continue
            start = red.index(False)
            order = list(range(start, len(phases))) + list(range(start))
            total, span = 0.0, 0.0
            for i in order:
                if red[i]:
                    span += phases[i][0]
                else:
                    total += span * span
                    span = 0.0
            total += span * span
            waits[(tl_id, link)] = total / (2 * cycle)
    return waits


def route_signal_wait(net, waits, edges):
    total = 0.0
    for a, b in zip(edges, edges[1:]):
        best = None
        for c in net.getEdge(a).getConnections(net.getEdge(b)):
            w = waits.get((c.getTLSID(), c.getTLLinkIndex()), 0.0) if c.getTLSID() else 0.0
            best = w if best is None else min(best, w)
        total += best or 0.0
    return total


def quantiles(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2], xs[n // 10], xs[9 * n // 10]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("net")
    ap.add_argument("--trips", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--vtype-file", default="")
    ap.add_argument("--vtype", default="DEFAULT_VEHTYPE")
    ap.add_argument("--tls-programs", nargs="*", default=[], help="additional files with <tlLogic> programs")
    args = ap.parse_args()
    net = sumolib.net.readNet(args.net, withPrograms=True, withConnections=True)
    waits = link_waits(last_programs(net, args.tls_programs))
    streets = [e for e in net.getEdges() if e.allows("passenger") and e.getLength() > 20]
    rng = random.Random(args.seed)
    out = tempfile.mkdtemp(prefix="driven_times_")
    trips_xml = os.path.join(out, "trips.xml")
    cmd = ["sumo", "-n", args.net, "--tripinfo-output", trips_xml, "--no-step-log", "--no-warnings"]
    additional = ([args.vtype_file] if args.vtype_file else []) + args.tls_programs
    if additional:
        cmd += ["-a", ",".join(additional)]
    traci.start(cmd)
    planned, signals = {}, {}
    depart = 0
    while len(planned) < args.trips:
        a, b = rng.sample(streets, 2)
        r = traci.simulation.findRoute(a.getID(), b.getID(), vType=args.vtype)
        if not r.edges or r.travelTime <= 30:
            continue
        vid = "v%d" % len(planned)
        traci.route.add("r" + vid, r.edges)
        traci.vehicle.add(vid, "r" + vid, typeID=args.vtype, depart=str(depart), departPos="0", arrivalPos="max")
        planned[vid] = r.travelTime
        signals[vid] = route_signal_wait(net, waits, list(r.edges))
        depart += 10
    while traci.simulation.getTime() < depart or traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()
        if traci.simulation.getTime() > depart + 3600:
            break
    traci.close()
    free, with_signals = [], []
    for ti in ET.parse(trips_xml).getroot():
        vid, duration = ti.get("id"), float(ti.get("duration"))
        free.append(duration / planned[vid])
        with_signals.append(duration / (planned[vid] + signals[vid]))
    print("routes       %d driven of %d (%s)" % (len(free), len(planned), args.net))
    print("driven / free flow:               median %.2f, p10 %.2f, p90 %.2f" % quantiles(free))
    print("driven / free flow + signal waits: median %.2f, p10 %.2f, p90 %.2f" % quantiles(with_signals))


if __name__ == "__main__":
    main()
