#!/usr/bin/env python3
"""Fails on an #include that points upward through the layers, or on an include cycle.

    scripts/check_layers.py [ROOT]

The layers, lowest first (README "Architecture"); a file may include its own layer and the
layers listed as below it, nothing else:

    core -> operators -> sim -> config, renders (siblings) -> study -> live -> app
                                                                  study -> python (the module)
    core, live -> clients (the device client: the wire format only)
"""
import re
import sys
from pathlib import Path

BELOW = {
    "core": set(),
    "operators": {"core"},
    "sim": {"core", "operators"},
    "config": {"core", "operators", "sim"},
    "renders": {"core", "operators", "sim"},
    "study": {"core", "operators", "sim", "config", "renders"},
    "live": {"core", "operators", "sim", "config", "renders", "study"},
    "app": {"core", "operators", "sim", "config", "renders", "study", "live"},
    "python": {"core", "operators", "sim", "config", "renders", "study"},
    "clients": {"core", "live"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def main() -> int:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
    errors = []
    graph = {}
    for layer in BELOW:
        for f in sorted((root / layer).glob("*.[ch]pp")):
            name = f"{layer}/{f.name}"
            graph[name] = []
            for n, line in enumerate(f.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                to = target.split("/")[0]
                if to not in BELOW:
                    errors.append(f"{name}:{n}: includes \"{target}\", which is in no layer")
                    continue
                graph[name].append(target)
                if to != layer and to not in BELOW[layer]:
                    errors.append(f"{name}:{n}: layer '{layer}' includes \"{target}\": '{to}' is not below '{layer}'")
    # Include cycles among the files (a header including itself through others).
    state = {}

    def visit(node, stack):
        state[node] = 1
        stack.append(node)
        for nxt in graph.get(node, []):
            if state.get(nxt) == 1:
                errors.append("include cycle: " + " -> ".join(stack[stack.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = 2

    for node in graph:
        if node not in state:
            visit(node, [])
    for e in errors:
        print(f"check_layers: {e}", file=sys.stderr)
    if not graph:
        print(f"check_layers: no sources under {root}", file=sys.stderr)
        return 1
    print(f"check_layers: {len(graph)} files, {sum(map(len, graph.values()))} includes, "
          f"{len(errors)} violations")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
