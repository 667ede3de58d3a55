"""Every experiments module imports (the package resolves its own imports, with no path set by
hand), uses only the library's public names, and reads its seeds from the one protocol."""

from __future__ import annotations

import ast
import importlib
import pkgutil
from pathlib import Path

import pytest

import experiments

MODULES = sorted(m.name for m in pkgutil.iter_modules(experiments.__path__))
LIBRARY = ("pipe_robot_env", "baselines", "agents", "evaluation")


def test_the_package_holds_the_page_generators() -> None:
    assert {"learned", "ladder", "reports", "release", "protocol", "tuning", "worst_case"} <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_module_imports(name: str) -> None:
    module = importlib.import_module(f"experiments.{name}")
    assert module.__doc__, f"experiments.{name} has no docstring to say what it makes"


@pytest.mark.parametrize("name", MODULES)
def test_module_uses_public_names_only(name: str) -> None:
    tree = ast.parse((Path(experiments.__path__[0]) / f"{name}.py").read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] in LIBRARY + ("experiments",):
            private = [part for part in node.module.split(".") if part.startswith("_")]
            private += [alias.name for alias in node.names if alias.name.startswith("_")]
            assert not private, f"experiments.{name} imports private {private} from {node.module}"


@pytest.mark.parametrize("name", MODULES)
def test_no_module_sets_its_own_path_or_seed_block(name: str) -> None:
    source = (Path(experiments.__path__[0]) / f"{name}.py").read_text()
    assert "sys.path" not in source
    tree = ast.parse(source)
    for node in tree.body:
        if isinstance(node, ast.Assign):
            for target in node.targets:
                if isinstance(target, ast.Name) and target.id.endswith("_SEED") and name != "protocol":
                    pytest.fail(f"experiments.{name} defines {target.id}: import it from experiments.protocol")


def test_every_kept_run_is_in_its_familys_registry_with_its_weights_hash() -> None:
    """The registries are what ``python -m experiments.registry`` writes from the kept runs and the
    learned-agents pages: a run added, removed or retrained without it fails here."""
    from experiments.protocol import RUNS
    from experiments.registry import PAGES, REGISTRY_FILE, page_figures, registry

    figures = {seeds: page_figures(page) for seeds, page in PAGES.items()}
    families = sorted(p for p in RUNS.iterdir() if p.is_dir())
    assert len(families) >= 4
    for family in families:
        assert (family / REGISTRY_FILE).read_text() == registry(family, figures), \
            f"{family / REGISTRY_FILE} is stale: run python -m experiments.registry"
