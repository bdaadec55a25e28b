#!/usr/bin/env python3
"""Check that the Python package's imports run one way: no cycle, no import to the right, no
private name of another module.

Every module under python/scoursph (or the package given with --package-dir) is parsed with
``ast``; its imports of the package itself, relative (``from ..engine import reader``) and
absolute (``import scoursph.engine.reader``), wherever they stand (a lazy import inside a
function counts), are resolved to the module they load.  The package's sub-packages form a
stack, left to right:

    scene -> engine -> measure -> study -> bench -> cli

A module may import from its own sub-package and from those to its left, never to its right;
the top-level leaves (errors, reference, constants, kernel, and the compiled extension _core)
may be imported by every module and import only leaves; the package's own ``__init__`` and
``__main__`` sit on top of everything (they may import any module, none may import them).
Offences, each printed as ``path:line: what``, and the exit status is 1:

* an import of a module to the right in the stack (or of the top), or a leaf importing a layer;
* a cycle between modules (a strongly connected component of the import graph, Tarjan);
* ``from X import _name``: a private name (one leading underscore) that another module defines
  (a private *module*, such as the extension ``_core``, is judged by its layer);
* a module that belongs to no layer, or an import of the package that resolves to no module.

Usage: python3 scripts/check_python_imports.py [--package-dir DIR] [--graph]
  --package-dir  the package folder (default: the project's python/scoursph); its folder name is
                 the package name;
  --graph        also print each module's layer and the modules it imports.
Needs only the Python standard library.
"""
from __future__ import annotations

import argparse
import ast
import sys
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from check_core_layers import cycles  # noqa: E402  (Tarjan, shared with the core check)

PACKAGE_DIR = Path(__file__).resolve().parents[1] / "python" / "scoursph"
STACK = ("scene", "engine", "measure", "study", "bench", "cli")   # left to right
LEAVES = ("errors", "reference", "constants", "kernel", "_core", "_build")
EXTENSIONS = ("_core",)   # compiled modules, no .py file (the cffi extension built by _build.py)
TOP = ("__init__", "__main__")


@dataclass(frozen=True)
class Import:
    source: str      # importing module (dotted)
    target: str      # imported module (dotted)
    line: int
    name: str = ""   # the name taken from target (from target import name), "" for a module import


def discover(package_dir: Path) -> tuple[str, dict[str, Path]]:
    """The package name and {dotted module name: file} of every module (a package's __init__.py
    is the package itself; extensions are listed with no file)."""
    pkg = package_dir.name
    modules: dict[str, Path] = {}
    for path in sorted(package_dir.rglob("*.py")):
        if "__pycache__" in path.parts:
            continue
        rel = path.relative_to(package_dir).with_suffix("")
        parts = [pkg, *rel.parts]
        if parts[-1] == "__init__":
            parts.pop()
        modules[".".join(parts)] = path
    for ext in EXTENSIONS:
        modules.setdefault(f"{pkg}.{ext}", None)
    return pkg, modules


def is_package(name: str, modules: dict[str, Path]) -> bool:
    path = modules.get(name)
    return path is not None and path.name == "__init__.py"


def imports_of(name: str, path: Path, pkg: str, modules: dict[str, Path]) -> tuple[list[Import], list[str]]:
    """The package-internal imports of one module, and the offences of the ones that resolve to
    no module of the package."""
    tree = ast.parse(path.read_text(), filename=str(path))
    here = name.split(".") if is_package(name, modules) else name.split(".")[:-1]
    found, bad = [], []

    def module_of(dotted: str) -> str | None:
        """The longest prefix of ``dotted`` that is a module of the package."""
        parts = dotted.split(".")
        for k in range(len(parts), 0, -1):
            if ".".join(parts[:k]) in modules:
                return ".".join(parts[:k])
        return None

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name == pkg or alias.name.startswith(pkg + "."):
                    target = module_of(alias.name)
                    if target != alias.name:
                        bad.append(f"{node.lineno}: import {alias.name}: no such module in the package")
                    if target:
                        found.append(Import(name, target, node.lineno))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if node.level - 1 > len(here) - 1:
                    bad.append(f"{node.lineno}: relative import beyond the top of the package")
                    continue
                base_parts = here[:len(here) - (node.level - 1)] + (node.module.split(".") if node.module else [])
                base = ".".join(base_parts)
            else:
                base = node.module or ""
                if not (base == pkg or base.startswith(pkg + ".")):
                    continue
            if base not in modules:
                bad.append(f"{node.lineno}: from {base} import ...: no such module in the package")
                continue
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                if alias.name != "*" and sub in modules:
                    found.append(Import(name, sub, node.lineno))          # a module of a package
                else:
                    found.append(Import(name, base, node.lineno, alias.name))
    return found, bad


def layer(name: str, pkg: str) -> tuple[str, int | None]:
    """(kind, position): ("top", None), ("leaf", None), ("layer", index in STACK) or ("none", None)."""
    rel = name.split(".")[1:]
    if not rel or rel[0] in TOP:
        return "top", None
    if rel[0] in LEAVES and len(rel) == 1:
        return "leaf", None
    if rel[0] in STACK:
        return "layer", STACK.index(rel[0])
    return "none", None


def layer_name(name: str, pkg: str) -> str:
    kind, k = layer(name, pkg)
    return STACK[k] if kind == "layer" else kind


def offence_of(imp: Import, pkg: str) -> str | None:
    """Why an import breaks the one-way stack (None when it does not)."""
    if imp.source == imp.target:
        return None
    (ka, a), (kb, b) = layer(imp.source, pkg), layer(imp.target, pkg)
    if imp.name.startswith("_") and not imp.name.startswith("__"):
        return f"imports the private name {imp.name} of {imp.target}"
    if ka == "top" or kb == "leaf":
        return None
    if kb == "top":
        return f"imports {imp.target}, the package's top (only its __init__ and __main__ may sit there)"
    if ka == "leaf":
        return f"is a leaf ({', '.join(LEAVES)}) and imports {imp.target} ({layer_name(imp.target, pkg)})"
    if ka == "layer" and kb == "layer" and b > a:
        return (f"imports {imp.target} to its right: {STACK[a]} may import {', '.join(STACK[:a + 1])} "
                f"and the leaves, not {STACK[b]}")
    return None


def cycle_path(comp: list[str], graph: dict[str, set[str]]) -> list[str]:
    """A shortest closed path start -> ... -> start through a strongly connected component."""
    start, inside = comp[0], set(comp)
    prev, todo = {start: None}, [start]
    while todo:                      # breadth first from start, inside the component, back to start
        v = todo.pop(0)
        for w in sorted(graph[v] & inside):
            if w == start:
                path = [v]
                while prev[path[-1]] is not None:
                    path.append(prev[path[-1]])
                return path[::-1] + [start]
            if w not in prev:
                prev[w] = v
                todo.append(w)
    raise AssertionError(f"{comp} is not strongly connected")


def check(package_dir: Path, graph_out: bool = False) -> int:
    pkg, modules = discover(package_dir)
    root = package_dir.parent
    offences: list[str] = []
    graph: dict[str, set[str]] = {m: set() for m in modules}
    where: dict[tuple[str, str], str] = {}
    n_imports = 0
    for name, path in modules.items():
        if path is None:
            continue
        rel = path.relative_to(root)
        if layer(name, pkg)[0] == "none":
            offences.append(f"{rel}:1: {name} belongs to no layer (sub-packages {', '.join(STACK)}; "
                            f"leaves {', '.join(LEAVES)})")
        found, bad = imports_of(name, path, pkg, modules)
        offences += [f"{rel}:{b}" for b in bad]
        for imp in found:
            n_imports += 1
            why = offence_of(imp, pkg)
            if why:
                offences.append(f"{rel}:{imp.line}: {name} {why}")
            if imp.target != name:
                graph[name].add(imp.target)
                where.setdefault((name, imp.target), f"{rel}:{imp.line}")
    for comp in cycles(graph):
        path = cycle_path(comp, graph)
        steps = ", ".join(f"{a} -> {b} ({where[(a, b)]})" for a, b in zip(path, path[1:]))
        offences.append(f"{where[(path[0], path[1])]}: cycle between {', '.join(comp)}: {steps}")
    for line in offences:
        print(line)
    if offences:
        print(f"check_python_imports: {len(offences)} offence(s) in {package_dir}", file=sys.stderr)
        return 1
    if graph_out:
        order = {"leaf": -1, "top": len(STACK)}
        for m in sorted(graph, key=lambda m: (order.get(layer(m, pkg)[0], layer(m, pkg)[1]), m)):
            print(f"{layer_name(m, pkg):>8}: {m} -> {', '.join(sorted(graph[m])) or '-'}")
    print(f"check_python_imports: {sum(p is not None for p in modules.values())} modules, {n_imports} imports "
          f"within {pkg}: one way ({' -> '.join(STACK)}), no cycle, no private name of another module")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--package-dir", type=Path, default=PACKAGE_DIR)
    ap.add_argument("--graph", action="store_true")
    args = ap.parse_args(argv)
    if not (args.package_dir / "__init__.py").is_file():
        print(f"check_python_imports: {args.package_dir} is not a package (no __init__.py)", file=sys.stderr)
        return 2
    return check(args.package_dir.resolve(), args.graph)


if __name__ == "__main__":
    raise SystemExit(main())
