"""README.md's code runs as pasted: python blocks run, YAML blocks load, pipe-robot lines parse."""

from __future__ import annotations

import dataclasses
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from evaluation.cli import COMMANDS, _parser
from pipe_robot_env.presets import scenario_from_dict

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
BLOCKS = re.findall(r"^```(\w+)\n(.*?)^```", README, flags=re.DOTALL | re.MULTILINE)
PYTHON = [code for lang, code in BLOCKS if lang == "python"]


def test_the_readme_has_the_blocks_this_file_checks() -> None:
    assert len(PYTHON) >= 2 and any(lang == "yaml" for lang, _ in BLOCKS)


@pytest.mark.parametrize("index", range(len(PYTHON)))
def test_python_block_runs_as_pasted(index: int, tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", PYTHON[index]], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, f"README python block {index + 1} failed:\n{PYTHON[index]}\n{done.stderr[-3000:]}"


def test_yaml_blocks_are_valid_scenarios() -> None:
    for lang, code in BLOCKS:
        if lang == "yaml":
            scenario_from_dict(yaml.safe_load(code))


def _command_lines() -> list[list[str]]:
    lines = []
    for lang, code in BLOCKS:
        if lang != "bash":
            continue
        for line in code.replace("\\\n", " ").splitlines():  # a trailing backslash continues the line, as in bash
            for part in line.split("&&"):
                words = shlex.split(part, comments=True)
                if words[:1] == ["pipe-robot"]:
                    lines.append(words[1:])
    return lines


def test_every_pipe_robot_command_in_the_readme_exists_and_its_options_parse() -> None:
    mentioned = set(re.findall(r"`?pipe-robot ([a-z][a-z-]*)", README))
    assert mentioned and mentioned <= set(COMMANDS), sorted(mentioned - set(COMMANDS))
    lines = _command_lines()
    assert len(lines) >= 5
    for words in lines:
        try:
            _parser().parse_args(words)
        except SystemExit:
            pytest.fail(f"README command does not parse: pipe-robot {' '.join(words)}")


def test_the_readmes_training_commands_reproduce_the_shipped_agents_settings() -> None:
    from agents.flags import config_from_args
    from agents.registry import PRETRAINED_DIR
    from agents.train_config import TrainConfig

    checked = []
    for words in _command_lines():
        args = _parser().parse_args(words)
        name = Path(getattr(args, "out", "") or "").name
        # the recipes are the sweeps (--seeds) into a shipped agent's name
        if words[0] != "train" or not args.seeds or not (PRETRAINED_DIR / name / "config.yaml").is_file():
            continue
        readme = dataclasses.asdict(config_from_args(TrainConfig, args))
        shipped = yaml.safe_load((PRETRAINED_DIR / name / "config.yaml").read_text())["config"]
        for key, value in shipped.items():
            if key in ("out", "seed", "progress_bar"):  # where and which seed of the sweep
                continue
            mine = list(readme[key]) if isinstance(readme[key], tuple) else readme[key]
            assert mine == value, f"{name}: the README's command gives {key}={mine!r}, the shipped run had {value!r}"
        checked.append(name)
    assert "residual_ppo" in checked and len(checked) >= 3, checked
