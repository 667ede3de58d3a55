"""The light core install: what importing the env pulls in, the extras, and the CLI without them."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("torch", "stable_baselines3", "matplotlib", "tensorboard", "tqdm", "rich", "ray", "optuna", "casadi", "daqp")


def _python(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_importing_and_stepping_the_env_and_controllers_pulls_in_no_optional_dependency() -> None:
    done = _python(
        "import sys\n"
        "import gymnasium as gym\n"
        "import pipe_robot_env, baselines, agents\n"
        "env = gym.make('PipeRobot-v0', scenario='randomized')\n"
        "obs, _ = env.reset(seed=0)\n"
        "action, _ = baselines.make_controller('antsmc_ndo', 'randomized').predict(obs)\n"
        "env.step(action)\n"
        "gym.make('agents:PipeRobotResidual-v0').reset(seed=0)\n"
        f"print(sorted(m for m in {HEAVY!r} if m in sys.modules))\n")
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == "[]"


def test_core_dependencies_are_the_light_four_and_the_extras_cover_the_rest() -> None:
    tomllib = pytest.importorskip("tomllib")
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]

    def names(requirements: list[str]) -> set[str]:
        return {r.split("[")[0].split(">")[0].split("<")[0].split("=")[0].strip() for r in requirements}

    assert names(project["dependencies"]) == {"numpy", "numba", "gymnasium", "pyyaml"}
    extras = project["optional-dependencies"]
    assert {"stable-baselines3", "torch", "tensorboard"} <= names(extras["rl"])
    assert {"matplotlib", "optuna", "tqdm", "rich", "imageio-ffmpeg"} <= names(extras["eval"])
    assert names(extras["ray"]) == {"ray"}
    assert names(extras["sysid"]) == {"scipy", "matplotlib"}
    assert names(extras["control"]) == {"casadi", "daqp"}
    assert "daqp" in names(extras["eval"])  # the benchmark runs the mpc rungs
    assert extras["all"] == ["pipe-robot-gym[rl,eval,ray,sysid,control]"]
    assert "pipe-robot-gym[all,experiments,docs]" in extras["dev"]
    assert "scipy" in names(extras["experiments"])  # the chattering split's filters
    assert {"mkdocs", "mkdocs-material", "mkdocstrings"} <= names(extras["docs"])
    assert {"pytest", "pytest-xdist", "hypothesis", "sympy", "ruff", "mypy"} <= names(extras["dev"])
    assert any(r.startswith("torch>=2.3") for r in extras["rl"])


def test_package_data_ships_weights_only_agents() -> None:
    tomllib = pytest.importorskip("tomllib")
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]["agents"]
    assert "pretrained/*/policy.yaml" in data and "pretrained/*/policy.safetensors" in data
    assert not [pattern for pattern in data if pattern.endswith((".zip", ".pkl", ".pt"))]


@pytest.mark.parametrize(("argv", "hidden", "extra"), [
    (["train", "--out", "{tmp}/run"], "stable_baselines3", "rl"),
    (["train", "--out", "{tmp}/run"], "torch", "rl"),
    (["render", "--out", "{tmp}/x.gif"], "matplotlib", "eval"),
    (["plot", "{tmp}"], "matplotlib", "eval"),
    (["benchmark", "--quick", "--out", "{tmp}/bench"], "tqdm", "eval"),
    (["tune", "pid", "--out", "{tmp}/tune"], "optuna", "eval"),
    (["identify", "{tmp}", "--out", "{tmp}/plant.yaml"], "scipy", "sysid"),
    (["evaluate", "--scenario", "nominal", "--controllers", "pid", "--seeds", "1", "--out", "{tmp}/ray",
      "--backend", "ray"], "ray", "ray"),
    (["evaluate", "--scenario", "nominal", "--controllers", "pid,mpc", "--seeds", "1", "--out", "{tmp}/mpc"],
     "daqp", "control"),
    (["tune", "mpc_ndo", "--out", "{tmp}/tune"], "daqp", "control"),
])
def test_a_command_without_its_extra_fails_with_one_line_naming_it(argv: list[str], hidden: str, extra: str,
                                                                   tmp_path: Path) -> None:
    args = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    done = _python(f"import sys\nsys.modules[{hidden!r}] = None\nfrom evaluation.cli import main\n"
                   f"sys.exit(main({args!r}))\n")
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and f"[{extra}]" in lines[0] and hidden in lines[0], done.stderr[-2000:]
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # failed before writing anything
