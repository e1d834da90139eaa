#!/usr/bin/env python3
"""Checks that the folders of cdprbound include one another in one direction only.

Reads every #include "..." of the library and command-line sources (tests and benchmarks sit on
top and may include anything), and fails when
  - an include names no file of the project,
  - a folder includes a folder of a higher layer than its own (LAYERS, bottom first), or a
    folder that LAYERS does not list,
  - the folders' include graph has a cycle (which the layers already forbid; said separately,
    with the cycle, so that a wrong LAYERS list cannot hide one).
Usage: check_layers.py [ROOT]   (ROOT: the checkout, default: this script's parent folder)
"""
import os
import re
import sys

# Bottom first; folders in one entry are peers and must not include one another.
LAYERS = [
    ["model"],
    ["parallel", "interval", "runtime"],
    ["kinematics"],
    ["problem"],
    ["certify"],
    ["solvers"],
    ["solvers/formulations"],
    ["solvers/vertex"],
    ["solvers/certified", "solvers/ipopt", "solvers/nlopt", "solvers/ceres"],
    ["solvers/registry"],
    ["io"],
    ["arena", "maps", "caspr"],
    ["api"],
    ["cli", "fuzz", "python"],
]
SKIPPED = {"tests", "benches", "build", "scripts", "data", "docs", ".git", ".ci"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def sources(root):
    for folder, dirs, files in os.walk(root):
        rel = os.path.relpath(folder, root)
        if rel.split(os.sep)[0] in SKIPPED or rel.startswith("build"):
            dirs[:] = []
            continue
        dirs[:] = [d for d in dirs if not d.startswith(".")]
        for f in files:
            if f.endswith((".hpp", ".cpp", ".h", ".cc")):
                yield os.path.normpath(os.path.join(rel, f))


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(__file__))
    rank = {folder: r for r, peers in enumerate(LAYERS) for folder in peers}
    problems, edges = [], {}
    for path in sorted(sources(root)):
        folder = os.path.dirname(path).replace(os.sep, "/")
        if folder not in rank:
            problems.append(f"{path}: folder {folder}/ is not in the layers of {__file__}")
            continue
        text = open(os.path.join(root, path), encoding="utf-8").read()
        for included in INCLUDE.findall(text):
            target = os.path.normpath(included)
            if not os.path.isfile(os.path.join(root, target)):
                problems.append(f"{path}: includes \"{included}\", which is no file of the project")
                continue
            to = os.path.dirname(target).replace(os.sep, "/")
            if to == folder:
                continue
            edges.setdefault(folder, set()).add(to)
            if to not in rank:
                problems.append(f"{path}: includes {included} from folder {to}/, not in the layers")
            elif rank[to] >= rank[folder]:
                problems.append(f"{path}: includes {included}, of layer {rank[to]} ({to}/), from "
                                f"layer {rank[folder]} ({folder}/): layers point down only")
    # Cycles between folders, by depth-first search.
    state, stack = {}, []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                cycle = stack[stack.index(nxt):] + [nxt]
                problems.append("cycle between folders: " + " -> ".join(c + "/" for c in cycle))
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = 2

    for node in sorted(edges):
        if node not in state:
            visit(node)
    for p in problems:
        print(p)
    count = sum(len(v) for v in edges.values())
    print(f"layers: {len(edges)} folders, {count} folder-to-folder includes, "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
