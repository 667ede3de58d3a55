"""Presets and scenario loading live in pipe_robot_env.presets, the schema in pipe_robot_env.scenario;
the package's public names are those objects, and no module imports one that imports it back."""

from __future__ import annotations

import ast
from pathlib import Path

import pipe_robot_env
from pipe_robot_env import presets

ROOT = Path(__file__).parents[1]
PACKAGES = ("pipe_robot_env", "baselines", "agents", "evaluation")


def test_the_package_exports_the_presets_modules_names() -> None:
    for name in ("PRESETS", "get_preset", "load_scenario", "resolve_scenario"):
        assert getattr(pipe_robot_env, name) is getattr(presets, name), name
    assert pipe_robot_env.resolve_scenario("paper") is presets.PRESETS["paper"]


def _imports(path: Path) -> set[str]:
    """Every module a file imports, at its top or inside a function (a deferred import is still a cycle)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


def test_no_module_imports_one_that_imports_it_back() -> None:
    graph = {f"{pkg}.{f.stem}": _imports(f) for pkg in PACKAGES for f in (ROOT / pkg).glob("*.py")
             if f.stem != "__init__"}
    graph = {module: {d for d in deps if d in graph and d != module} for module, deps in graph.items()}
    assert "pipe_robot_env.scenario" in graph["pipe_robot_env.presets"]  # the graph sees real imports

    def cycle_from(start: str) -> list[str] | None:
        path, seen = [start], set()

        def visit(module: str) -> list[str] | None:
            for dep in sorted(graph[module]):
                if dep == start:
                    return [*path, dep]
                if dep not in seen:
                    seen.add(dep)
                    path.append(dep)
                    found = visit(dep)
                    if found:
                        return found
                    path.pop()
            return None

        return visit(start)

    cycles = [cycle for module in graph if (cycle := cycle_from(module))]
    assert not cycles, " ; ".join(" -> ".join(c) for c in cycles)
