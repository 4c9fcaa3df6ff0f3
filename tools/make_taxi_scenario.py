#!/usr/bin/env python3
"""A taxi scenario made the way SUMO users make one: persons asking for taxi rides from
SUMO's randomTrips.py (--personrides taxi) and a fleet of taxis (vehicles with
has.taxi.device) on a net, beside whatever traffic an existing configuration already has.
Persons and taxis are kept only on streets where a taxi may drive, stop and leave again
(SUMO's router finds a way there and back from the net's busiest street).

  tools/make_taxi_scenario.py --net NET [--sumocfg BASE.sumocfg] --out DIR
      [--taxis 10] [--period 40] [--begin 0] [--end 3600] [--seed 42]

writes DIR/taxis.rou.xml, DIR/persons.rou.xml and DIR/run.sumocfg (the base configuration's
routes and additional files, paths relative to DIR, with these two route files added)."""
import argparse
import os
import random
import subprocess
import sys
import xml.etree.ElementTree as ET

SUMO_HOME = os.environ.get("SUMO_HOME", "/usr/share/sumo")
sys.path.append(os.path.join(SUMO_HOME, "tools"))
import sumolib  # noqa: E402


def taxi_edges(net):
    """Streets a taxi may use whose both ends the net's busiest street reaches and is reached from."""
    usable = [e for e in net.getEdges() if e.allows("taxi") and e.getFunction() == "" and e.getLength() > 20]
    hub = max(usable, key=lambda e: len(e.getOutgoing()) + len(e.getIncoming()))
    def connected(e):
        return e == hub or (net.getShortestPath(hub, e, vClass="taxi")[0] and net.getShortestPath(e, hub, vClass="taxi")[0])
    return [e for e in usable if connected(e)]


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--net", required=True)
    a.add_argument("--sumocfg", help="an existing configuration whose traffic and additional files to keep")
    a.add_argument("--out", required=True)
    a.add_argument("--taxis", type=int, default=10)
    a.add_argument("--period", type=float, default=40, help="seconds between persons (randomTrips -p)")
    a.add_argument("--begin", type=float, default=0)
    a.add_argument("--end", type=float, default=3600)
    a.add_argument("--seed", type=int, default=42)
    o = a.parse_args()
    os.makedirs(o.out, exist_ok=True)
    net = sumolib.net.readNet(o.net)
    good = taxi_edges(net)
    ok = set(e.getID() for e in good)
    raw = os.path.join(o.out, "persons.raw.xml")
    subprocess.check_call([sys.executable, os.path.join(SUMO_HOME, "tools", "randomTrips.py"), "-n", o.net,
                           "--personrides", "taxi", "-b", str(o.begin), "-e", str(o.end), "-p", str(o.period),
                           "--seed", str(o.seed), "-o", raw], stdout=subprocess.DEVNULL)
    kept = dropped = 0
    with open(os.path.join(o.out, "persons.rou.xml"), "w") as out:
        out.write("<routes>\n")
        for p in ET.parse(raw).getroot().iter("person"):
            ride = p.find("ride")
            if ride is None or ride.get("from") not in ok or ride.get("to") not in ok or ride.get("from") == ride.get("to"):
                dropped += 1
                continue
            kept += 1
            out.write('    <person id="%s" depart="%s"><ride from="%s" to="%s" lines="taxi"/></person>\n'
                      % (p.get("id"), p.get("depart"), ride.get("from"), ride.get("to")))
        out.write("</routes>\n")
    os.remove(raw)
    rng = random.Random(o.seed)
    with open(os.path.join(o.out, "taxis.rou.xml"), "w") as out:
        out.write('<routes>\n    <vType id="taxi" vClass="taxi"><param key="has.taxi.device" value="true"/></vType>\n')
        for i, e in enumerate(rng.sample(good, o.taxis)):
            lane = next(l.getIndex() for l in e.getLanes() if l.allows("taxi"))
            out.write('    <trip id="taxi_%d" type="taxi" depart="%s" from="%s" to="%s" line="taxi">'
                      '<stop lane="%s_%d" triggered="person"/></trip>\n' % (i, o.begin, e.getID(), e.getID(), e.getID(), lane))
        out.write("</routes>\n")
    routes, additional = [], []
    if o.sumocfg:
        base = ET.parse(o.sumocfg).getroot().find("input")
        folder = os.path.dirname(os.path.abspath(o.sumocfg))
        def files(option):
            node = base.find(option)
            return [os.path.relpath(os.path.join(folder, f), os.path.abspath(o.out))
                    for f in (node.get("value").replace(",", " ").split() if node is not None else [])]
        routes, additional = files("route-files"), files("additional-files")
    routes = ["taxis.rou.xml"] + routes + ["persons.rou.xml"]
    net_path = os.path.relpath(os.path.abspath(o.net), os.path.abspath(o.out))
    with open(os.path.join(o.out, "run.sumocfg"), "w") as out:
        out.write('<configuration>\n  <input>\n    <net-file value="%s"/>\n    <route-files value="%s"/>\n' % (net_path, ",".join(routes)))
        if additional:
            out.write('    <additional-files value="%s"/>\n' % ",".join(additional))
        out.write('  </input>\n  <time><begin value="%s"/><end value="%s"/></time>\n</configuration>\n' % (o.begin, o.end + 1800))
    print("%s: %d taxis, %d persons asking for a taxi (%d dropped on streets taxis cannot serve)" % (o.out, o.taxis, kept, dropped))


if __name__ == "__main__":
    main()
