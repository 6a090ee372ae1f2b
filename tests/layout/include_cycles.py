#!/usr/bin/env python3
"""Fails if the folders of the project include each other in a cycle.

Nodes are the folders that hold sources (airspace_sim/world, idl/wire, ...),
edges are their #include "folder/file.h" lines. Two views are checked:
every source folder (no cycle among them at all), and the top-level folders
with the one layering the architecture allows both ways: idl/wire maps
samples to the core's types and the airspace_sim process (airspace_sim/app)
publishes them, so airspace_sim/app is counted as a program above idl, not
as part of the core.

  tests/layout/include_cycles.py [ROOT]     exit 0: no cycle; 1: cycles listed
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SKIP = {".git", "build", "results", "tests", "runs", "node_modules"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
SOURCE = (".h", ".hpp", ".cc", ".cpp")
# Folders counted apart from their top-level folder in the top-level view.
PROGRAMS = {"airspace_sim/app": "airspace_sim(process)"}


def source_folders():
    for dirpath, dirnames, filenames in os.walk(ROOT):
        dirnames[:] = sorted(d for d in dirnames if d not in SKIP and not d.startswith("."))
        rel = os.path.relpath(dirpath, ROOT)
        if rel == ".":
            continue
        files = [f for f in filenames if f.endswith(SOURCE)]
        if files:
            yield rel.replace(os.sep, "/"), [os.path.join(dirpath, f) for f in files]


def graph():
    folders = dict(source_folders())
    edges = {f: {} for f in folders}
    for folder, files in folders.items():
        for path in files:
            with open(path, encoding="utf-8", errors="replace") as fh:
                for inc in INCLUDE.findall(fh.read()):
                    target = os.path.dirname(inc)
                    if target in folders and target != folder:
                        edges[folder].setdefault(target, os.path.relpath(path, ROOT))
    return edges


def top(folder):
    for prefix, name in PROGRAMS.items():
        if folder == prefix or folder.startswith(prefix + "/"):
            return name
    return folder.split("/")[0]


def cycles(edges):
    """Strongly connected components with more than one node (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def main():
    edges = graph()
    tops = {}
    for a, targets in edges.items():
        for b, where in targets.items():
            if top(a) != top(b):
                tops.setdefault(top(a), {}).setdefault(top(b), where)
    bad = 0
    for name, g in (("source folders", edges), ("top-level folders", tops)):
        for comp in cycles(g):
            bad += 1
            print(f"cycle among {name}: {' <-> '.join(comp)}")
            for a in comp:
                for b, where in sorted(g.get(a, {}).items()):
                    if b in comp:
                        print(f"  {a} -> {b}   (first: {where})")
    if bad:
        return 1
    print(f"no include cycle: {len(edges)} source folders, {len(tops)} top-level folders")
    return 0


if __name__ == "__main__":
    sys.exit(main())
