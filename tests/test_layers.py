"""The package's rooms and their layers (the package docstring): no module imports a room above its
own, and no import circle, neither between modules nor between rooms (function-level imports
count: they are imports all the same)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "intruders"

#: room -> layer; the top-level modules are the ground
LAYERS = {"ground": 0, "kernel": 1, "simulate": 2, "analysis": 3, "figures": 3, "studies": 4,
          "config": 5, "store": 5, "schedule": 5}
#: at most this many modules at the top level, beside the rooms
TOP_LEVEL_MAX = 10


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PACKAGE.rglob("*.py")}


def _room(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1:
        return "package"
    return parts[1] if (PACKAGE / parts[1]).is_dir() else "ground"


def _imports(path: Path, modules: set[str]) -> set[str]:
    """The package's modules that ``path`` imports, anywhere in it."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        for name in names:
            while name and name not in modules:
                name = name.rpartition(".")[0]
            if name.startswith("intruders.") or name == "intruders":
                found.add(name)
    return found


def _graph() -> dict[str, set[str]]:
    modules = _modules()
    names = set(modules)
    graph = {}
    for name, path in modules.items():
        # a package's own __init__ is not an import of its submodules' parent by them
        graph[name] = {m for m in _imports(path, names) if m != name and m != "intruders"}
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        state[node] = 2
        stack.pop()
        return None

    for node in sorted(graph):
        if node not in state and (found := visit(node)):
            return found
    return None


def test_every_room_has_a_layer_and_the_top_level_stays_small():
    rooms = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert rooms == set(LAYERS) - {"ground"}
    top = [p.name for p in PACKAGE.glob("*.py") if p.name != "__init__.py"]
    assert len(top) <= TOP_LEVEL_MAX, sorted(top)


def test_no_module_imports_a_room_above_its_own():
    upward = []
    for module, imported in _graph().items():
        room = _room(module)
        if room == "package":
            continue
        for other in imported:
            if LAYERS[_room(other)] > LAYERS[room]:
                upward.append(f"{module} ({room}) imports {other} ({_room(other)})")
    assert upward == []


def test_no_import_circle_between_modules():
    assert _cycle(_graph()) is None


def test_no_import_circle_between_rooms():
    rooms: dict[str, set[str]] = {}
    for module, imported in _graph().items():
        room = _room(module)
        rooms.setdefault(room, set()).update(_room(m) for m in imported if _room(m) != room)
    assert _cycle(rooms) is None


@pytest.mark.parametrize("graph, circle", [({"a": {"b"}, "b": {"a"}}, True),
                                           ({"a": {"b"}, "b": {"c"}, "c": set()}, False)])
def test_the_circle_finder_finds_a_circle(graph, circle):
    assert (_cycle(graph) is not None) == circle
