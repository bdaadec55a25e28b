#!/usr/bin/env python3
"""Check that the C core is layered: no file of core/ is part of an include or call cycle.

Each core/NAME.c is a module; NAME.h, where it exists, is its header.  Module A depends on B
when A.c (or A.h) includes B.h, or when A's object file refers to a global symbol that B's
object file defines (from `nm`, so calls through any header count).  The modules must form a
directed acyclic graph; every strongly connected component of more than one module is printed
with the edges that close it, and the exit status is 1.

Usage: python3 scripts/check_core_layers.py [--cc CC] [--core DIR] [--graph]
  --core   the folder of C files (default: the project's core/);
  --graph  also print each module's dependencies, lowest layer first.
Needs a C compiler, nm and pkg-config's hdf5 flags (as the build does).
"""
from __future__ import annotations

import argparse
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

CORE = Path(__file__).resolve().parents[1] / "core"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def includes(path: Path) -> set[str]:
    return set(INCLUDE.findall(path.read_text())) if path.exists() else set()


def symbols(obj: Path) -> tuple[set[str], set[str]]:
    """(defined, undefined) global symbols of an object file."""
    out = subprocess.run(["nm", "-g", str(obj)], capture_output=True, text=True, check=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] == "U":
            undefined.add(parts[1])
        elif len(parts) == 3 and parts[1] not in "Uw":
            defined.add(parts[2])
    return defined, undefined


def dependency_graph(cc: str, core: Path = CORE) -> dict[str, dict[str, list[str]]]:
    """module -> {module it depends on: the reasons (an include or the symbols used)}."""
    modules = sorted(p.stem for p in core.glob("*.c"))
    cflags = shlex.split(subprocess.run(["pkg-config", "--cflags", "hdf5"], capture_output=True, text=True,
                                        check=True).stdout)
    defined, used = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for m in modules:
            obj = Path(tmp) / f"{m}.o"
            subprocess.run([cc, "-std=c99", "-fopenmp", "-c", str(core / f"{m}.c"), "-o", str(obj),
                            f"-I{core}", *cflags], check=True)
            defined[m], used[m] = symbols(obj)
    owner = {sym: m for m in modules for sym in defined[m]}
    graph: dict[str, dict[str, list[str]]] = {m: {} for m in modules}
    for m in modules:
        for h in includes(core / f"{m}.c") | includes(core / f"{m}.h"):
            dep = Path(h).stem
            if dep in graph and dep != m:
                graph[m].setdefault(dep, []).append(f'#include "{h}"')
        for sym in sorted(used[m]):
            dep = owner.get(sym)
            if dep and dep != m:
                graph[m].setdefault(dep, []).append(sym)
    return graph


def cycles(graph) -> list[list[str]]:
    """Strongly connected components of more than one node of ``graph`` (node -> the nodes it
    depends on, any iterable), each sorted (Tarjan).  Also used by check_python_imports.py."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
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
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def layers(graph: dict[str, dict]) -> list[list[str]]:
    """Modules by layer: layer 0 depends on nothing, layer k on layers below k only."""
    depth: dict[str, int] = {}

    def d(v):
        if v not in depth:
            depth[v] = 0
            depth[v] = 1 + max((d(w) for w in graph[v]), default=-1)
        return depth[v]

    for v in graph:
        d(v)
    out = [[] for _ in range(max(depth.values()) + 1)]
    for v in sorted(graph):
        out[depth[v]].append(v)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cc", default="cc")
    ap.add_argument("--core", type=Path, default=CORE)
    ap.add_argument("--graph", action="store_true")
    args = ap.parse_args(argv)
    graph = dependency_graph(args.cc, args.core)
    found = cycles(graph)
    for comp in found:
        print(f"cycle: {', '.join(comp)}")
        for a in comp:
            for b in comp:
                if b in graph[a]:
                    print(f"  {a} -> {b}: {', '.join(graph[a][b][:6])}")
    if found:
        print(f"check_core_layers: {len(found)} cycle(s) among the core files", file=sys.stderr)
        return 1
    if args.graph:
        for k, layer in enumerate(layers(graph)):
            for m in layer:
                print(f"layer {k}: {m} -> {', '.join(sorted(graph[m])) or '-'}")
    print(f"check_core_layers: {len(graph)} files in {args.core}, no include or call cycle")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
