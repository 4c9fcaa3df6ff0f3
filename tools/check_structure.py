#!/usr/bin/env python3
"""Checks what the compiler cannot: the layers of src/ (no folder includes a higher one), the
size of source files (none over 450 lines without a reason at its top), and that what the
sources and docs/design.md point to exists.  Usage: tools/check_structure.py [REPO]"""
import os
import re
import sys

# Each folder of src/ and the folders it may include from (besides itself): a DAG from the
# bottom up. docs/design.md draws it.
LAYERS = {
    "util": [],
    "sumo_files": ["util"],
    "graph": ["util", "sumo_files"],
    "demand": ["util", "graph"],
    "model": ["util", "graph", "demand"],
    "policy": ["util", "graph", "demand", "model"],
    "learn": ["util", "graph", "demand", "model", "policy"],
    "config": ["util", "sumo_files", "graph", "demand", "model", "policy"],
    "scenario": ["util", "sumo_files", "graph", "demand", "model", "policy", "config"],
    "sumo": ["util"],
    "run": ["util", "sumo_files", "graph", "demand", "model", "policy", "config", "scenario", "sumo"],
    "app": ["util", "sumo_files", "graph", "demand", "model", "policy", "learn", "config", "scenario", "sumo", "run"],
}
MAX_LINES = 450
LONG_REASON = "Longer than 450 lines because"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')
# Documents a source comment may point to: docs/NAME.md, README.md, BENCHMARKS.md.
DOC_REF = re.compile(r'\b(docs/[A-Za-z0-9_./-]+\.md|README\.md|BENCHMARKS\.md)')


def self_test():
    """The check on a tiny repository that breaks each rule once: it must find all three."""
    import tempfile
    with tempfile.TemporaryDirectory() as repo:
        os.makedirs(os.path.join(repo, "src", "graph"))
        os.makedirs(os.path.join(repo, "src", "util"))
        with open(os.path.join(repo, "src", "util", "a.h"), "w") as f:
            f.write('#include "graph/street_graph.h"\n// see docs/missing.md\n')
        with open(os.path.join(repo, "src", "graph", "long.cc"), "w") as f:
            f.write("int x;\n" * (MAX_LINES + 1))
        found = check(repo)
    expected = ["util includes graph/", "docs/missing.md", "over 450"]
    missed = [e for e in expected if not any(e in p for p in found)]
    for m in missed:
        print(f"self-test: the check missed '{m}'")
    print("self-test: the check finds what it should" if not missed else "self-test failed")
    return 1 if missed else 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--self-test":
        return self_test()
    repo = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    problems = check(repo)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} structure problem(s)")
        return 1
    print("structure: layers, file sizes and references hold")
    return 0


def check(repo):
    src = os.path.join(repo, "src")
    problems = []
    for layer in sorted(os.listdir(src)):
        folder = os.path.join(src, layer)
        if not os.path.isdir(folder):
            continue
        if layer not in LAYERS:
            problems.append(f"src/{layer}/: a folder no layer rule names (add it to LAYERS in tools/check_structure.py)")
            continue
        allowed = set(LAYERS[layer]) | {layer}
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, repo)
            with open(path, encoding="utf-8") as f:
                lines = f.read().split("\n")
            for number, line in enumerate(lines, 1):
                m = INCLUDE.match(line)
                if m and m.group(1) in LAYERS and m.group(1) not in allowed:
                    problems.append(f"{rel}:{number}: {layer} includes {m.group(1)}/, a layer above it")
                for doc in DOC_REF.findall(line):
                    if not os.path.exists(os.path.join(repo, doc.rstrip("."))):
                        problems.append(f"{rel}:{number}: points to {doc}, which does not exist")
                if re.search(r"\bDESIGN\b", line):
                    problems.append(f"{rel}:{number}: points to a DESIGN document the repository does not hold")
            count = len(lines) - (1 if lines and lines[-1] == "" else 0)
            if count > MAX_LINES and not any(LONG_REASON in l for l in lines[:12]):
                problems.append(f"{rel}: {count} lines, over {MAX_LINES} without '{LONG_REASON} ...' at its top")
    design = os.path.join(repo, "docs", "design.md")
    if os.path.exists(design):
        with open(design, encoding="utf-8") as f:
            text = f.read()
        # Every path a recipe names exists (a recipe lists the files to touch).
        for path in sorted(set(re.findall(r"`((?:src|tests|tools|bench)/[A-Za-z0-9_./-]+\.(?:h|cc|py|sh|txt))`", text))):
            if not os.path.exists(os.path.join(repo, path)):
                problems.append(f"docs/design.md names {path}, which does not exist")
    return problems


if __name__ == "__main__":
    sys.exit(main())
