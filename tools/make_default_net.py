#!/usr/bin/env python3
"""Writes the embedded default map: a synthetic downtown grid of 6 x 7 junctions.

Blocks are 100 m; streets are one lane at 50 km/h. Two avenues (rows 1 and 4) and one
street (column 3) are one-way, in alternating directions, so the graph keeps one-way
streets like the paper's map while staying strongly connected: 71 street segments,
17 of them one-way, give 142 - 17 = 125 directed edges on 42 nodes.

Usage: make_default_net.py OUT_DIR   (writes downtown.nod.xml and downtown.edg.xml;
tools/build_default_net.sh runs netconvert on them).
"""
import os
import sys

ROWS, COLS, BLOCK_M, SPEED_MS = 6, 7, 100.0, 13.89
ONE_WAY_ROWS = {1: +1, 4: -1}  # +1 eastbound, -1 westbound
ONE_WAY_COLS = {3: +1}         # +1 northbound


def node_id(r, c):
    return f"n{r}_{c}"


def main(out_dir):
    nodes, edges = [], []
    for r in range(ROWS):
        for c in range(COLS):
            nodes.append(f'    <node id="{node_id(r, c)}" x="{c * BLOCK_M:.1f}" y="{r * BLOCK_M:.1f}" type="priority"/>')

    def street(a, b):
        edges.append(f'    <edge id="{a}_to_{b}" from="{a}" to="{b}" numLanes="1" speed="{SPEED_MS}" priority="1"/>')

    for r in range(ROWS):
        for c in range(COLS - 1):
            west, east = node_id(r, c), node_id(r, c + 1)
            direction = ONE_WAY_ROWS.get(r, 0)
            if direction >= 0:
                street(west, east)
            if direction <= 0:
                street(east, west)
    for c in range(COLS):
        for r in range(ROWS - 1):
            south, north = node_id(r, c), node_id(r + 1, c)
            direction = ONE_WAY_COLS.get(c, 0)
            if direction >= 0:
                street(south, north)
            if direction <= 0:
                street(north, south)

    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "downtown.nod.xml"), "w") as f:
        f.write("<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
    with open(os.path.join(out_dir, "downtown.edg.xml"), "w") as f:
        f.write("<edges>\n" + "\n".join(edges) + "\n</edges>\n")
    print(f"{len(nodes)} nodes, {len(edges)} directed edges")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "nets")
