"""The import graph of crosswind_cli (part 9): no import circles between its modules, every
import (module level or inside a function) counted. Read from the source by ``ast``."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2] / "crosswind_cli"

# circles still to break (part 9 is under way); the list may only shrink
KNOWN_CIRCLES = [{"crosswind_cli.bridge.modes", "crosswind_cli.bridge.user_files"}]


def import_graph() -> dict[str, set[str]]:
    mods = {}
    for p in ROOT.rglob("*.py"):
        name = ".".join(p.relative_to(ROOT.parent).with_suffix("").parts)
        mods[name.removesuffix(".__init__")] = p
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, p in mods.items():
        package = m.split(".") if p.name == "__init__.py" else m.split(".")[:-1]
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            targets = []
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package[: len(package) - (node.level - 1)]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                targets = [target] + [f"{target}.{a.name}" for a in node.names]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            graph[m].update(t for t in targets if t in mods and t != m)
            if isinstance(node, ast.ImportFrom) and (node.level or targets[0].startswith("crosswind_cli")):
                folder = ROOT.parent.joinpath(*targets[0].split("."))
                if targets[0] not in mods and not folder.is_dir():  # a module, or a (namespace) package
                    UNRESOLVED.append(f"{m}: {targets[0]}")
    return graph


UNRESOLVED: list[str] = []


def circles(graph: dict[str, set[str]]) -> list[set[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[set[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(comp)

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_graph_is_read():
    graph = import_graph()
    assert "crosswind_cli.simulation" in graph
    assert "crosswind_cli.vehicle.simulate" in graph["crosswind_cli.simulation"]


def test_every_import_of_the_package_resolves():
    """An import of a module of crosswind_cli that does not exist (e.g. a relative import left
    one level short after a move) fails only when its function runs: catch it here."""
    UNRESOLVED.clear()
    import_graph()
    assert not UNRESOLVED, UNRESOLVED


def test_no_new_import_circles():
    found = circles(import_graph())
    unexpected = [sorted(c) for c in found if c not in KNOWN_CIRCLES]
    assert not unexpected, f"import circles: {unexpected}"


def test_physics_does_not_import_the_runner_or_the_sweep_above_it():
    graph = import_graph()
    for m, deps in graph.items():
        if m.startswith(("crosswind_cli.vehicle.", "crosswind_cli.coupling.")):
            assert "crosswind_cli.simulation" not in deps, m
