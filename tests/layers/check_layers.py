#!/usr/bin/python3
"""The host's layers against their #includes: every directory under host/ is one CMake target
(host/CMakeLists.txt, furgather_layer), and a file may include headers of its own layer and of
the layers its target links, nothing else. Fails on an include of an undeclared layer (an
upward include) and on a cycle among the declared layers.

  check_layers.py HOST_DIR LAYERS_FILE
LAYERS_FILE (written by CMake): one line per layer, `name: dep dep ...`.
"""
import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.M)


def read_layers(path):
    layers = {}
    for line in Path(path).read_text().splitlines():
        if not line.strip():
            continue
        name, _, deps = line.partition(":")
        layers[name.strip()] = set(deps.split())
    return layers


def find_cycle(graph):
    """A cycle of the graph as a list of nodes, or None (depth-first, three colours)."""
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if state.get(m) is None:
                c = visit(m)
                if c:
                    return c
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if state.get(n) is None:
            c = visit(n)
            if c:
                return c
    return None


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    host, layers = Path(sys.argv[1]), read_layers(sys.argv[2])
    problems = []
    for name, deps in sorted(layers.items()):
        for d in sorted(deps - set(layers)):
            problems.append(f"{sys.argv[2]}: layer {name} links {d}, which is not a layer")
    cycle = find_cycle(layers)
    if cycle:
        problems.append("the layers' links form a cycle: " + " -> ".join(cycle))
    # The include graph itself (what the files do, whatever CMake says).
    used = {}
    for d in sorted(p for p in host.iterdir() if p.is_dir()):
        if d.name not in layers:
            problems.append(f"{d}: a directory that is no layer (add it to host/CMakeLists.txt)")
            continue
        for f in sorted(d.iterdir()):
            if f.suffix not in (".h", ".cpp", ".in"):
                continue
            for lineno, line in enumerate(f.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                if not (host / target).is_dir():
                    continue  # a shaders/shared header or a generated one
                used.setdefault(d.name, set()).add(target)
                if target != d.name and target not in layers[d.name]:
                    problems.append(f"{f}:{lineno}: layer {d.name} includes {target}/, "
                                    f"which its target does not link (upward or undeclared)")
    cycle = find_cycle({k: v - {k} for k, v in used.items()})
    if cycle:
        problems.append("the include graph has a cycle: " + " -> ".join(cycle))
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"{len(layers)} layers, include graph acyclic and within the declared links")
    return 0


if __name__ == "__main__":
    sys.exit(main())
