"""A property of the whole command line: whatever the arguments and whatever state the files it
reads are in, ``pipe-robot`` ends without a traceback, with exit status 0, 2 or 130; a refusal
(2) is one line and leaves its output as it was; and no command changes the files it reads.

Each example starts from a working command line of one subcommand, kept cheap (one seed, short
episodes, one trial), and applies one to three mutations: a value swapped for a bad one, a token
dropped, an unknown flag, or one of the files in play damaged (truncated, a garbage line, valid
YAML or JSON with missing, extra or mistyped fields, a YAML tag, a header nested 100 000 deep, a
file over the size limits). Derandomized, so CI runs the same examples every time;
PIPE_ROBOT_CLI_EXAMPLES=500 runs more of them.
"""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import struct
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agents.registry import PRETRAINED_DIR
from evaluation.cli import main

ROOT = Path(__file__).parents[1]
BAD_VALUES = ["-1", "0", "nan", "inf", "-inf", "1e400", "abc", "", "5-3", "1,1", "3-", "-", "0x10", "9" * 40,
              "1.5", "--", "pid,nope", "../../nowhere", "/dev/null", "=", "a=b"]
"""Values that no flag of any command accepts as they stand (each may be a valid *form*, such as
1.5, where the flag wants another)."""


def _fixture(folder: Path) -> None:
    """The files the commands read: scenarios, gains, agents, and a finished evaluation, search,
    study and run folder."""
    (folder / "nominal.yaml").write_text("base: nominal\nepisode_time: 0.2\n")
    (folder / "randomized.yaml").write_text("base: randomized\nepisode_time: 0.2\n")
    (folder / "gains.yaml").write_text("pid: {kp: [3000.0, 30.0]}\n")
    for name, source in (("agent", PRETRAINED_DIR / "residual_sac"),
                         *((f"m{k}", ROOT / "experiments" / "runs" / "residual_ppo_phi1.1" / f"seed_{k}")
                           for k in (0, 1))):
        (folder / name).mkdir()
        for file in ("policy.yaml", "policy.safetensors"):
            shutil.copy(source / file, folder / name / file)
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
            assert main(_base("evaluate", folder)) == 0
            assert main(_base("falsify", folder)) == 0
            assert main(_base("tune", folder)) == 0
    finally:
        os.chdir(cwd)
    (folder / "run").mkdir()
    (folder / "run" / "config.yaml").write_text("config:\n  algo: sac\n  env: residual\n")


def _base(command: str, d: Path) -> list[str]:
    """A working, cheap command line of ``command`` on the fixture in ``d``."""
    return {
        "evaluate": ["evaluate", "--scenario", f"{d}/nominal.yaml", "--controllers", f"pid,{d}/agent", "--seeds", "1",
                     "--episode-time", "0.2", "--gains", f"pid={d}/gains.yaml", "--out", f"{d}/results",
                     "--no-progress", "--workers", "1"],
        "benchmark": ["benchmark", "--quick", "--episode-time", "0.2", "--gains", f"pid={d}/gains.yaml", "--out",
                      f"{d}/bench", "--no-progress", "--workers", "1"],
        "plot": ["plot", f"{d}/results"],
        "render": ["render", "--controller", "pid", "--scenario", f"{d}/nominal.yaml", "--seconds", "0.1",
                   "--fps", "5", "--out", f"{d}/roll.gif"],
        "tune": ["tune", "pid", "--scenario", f"{d}/randomized.yaml", "--seeds", "0-0", "--holdout-seeds", "1-1",
                 "--trials", "1", "--out", f"{d}/study", "--no-progress"],
        "falsify": ["falsify", "pid", "--scenario", f"{d}/randomized.yaml", "--budget", "8", "--popsize", "4",
                    "--gains", f"pid={d}/gains.yaml", "--out", f"{d}/search"],
        "ensemble": ["ensemble", f"{d}/m0", f"{d}/m1", "--out", f"{d}/ensemble"],
        "train": ["train", "--out", f"{d}/run", "--scenario", f"{d}/nominal.yaml", "--timesteps", "40",
                  "--eval-freq", "0", "--checkpoint-freq", "0", "--no-progress", "--hyperparams", "learning_starts=10",
                  "batch_size=8", "buffer_size=100", "n_envs=1", "policy_kwargs={'net_arch': [4]}"],
        "scenarios": ["scenarios"],
        "controllers": ["controllers"],
    }[command]


KEEP = {"evaluate": {"--seeds", "--episode-time", "--controllers", "--workers"}, "benchmark": {"--quick",
        "--episode-time", "--workers"}, "tune": {"--trials", "--seeds", "--holdout-seeds", "--scenario"},
        "falsify": {"--budget", "--popsize", "--scenario"}, "render": {"--seconds"},
        "train": {"--timesteps", "--hyperparams", "--checkpoint-freq", "--eval-freq"}}
"""Flags (with their values) never dropped, so that an example that still runs stays cheap."""
READS = {"evaluate": ["nominal.yaml", "gains.yaml", "agent/*", "results/manifest.json", "results/parts/*"],
         "benchmark": ["gains.yaml"], "plot": ["results/*.jsonl", "results/parts/*"], "render": ["nominal.yaml"],
         "tune": ["randomized.yaml", "study/study.db"], "falsify": ["randomized.yaml", "gains.yaml", "search/*.json*"],
         "ensemble": ["m0/*", "m1/*"], "train": ["nominal.yaml", "run/config.yaml"]}
"""The files each command reads, the ones its examples damage."""
MUST_BREAK = {"benchmark", "train"}
"""Commands whose every example swaps a value for a bad one (a working run of them takes long)."""


def _damage(path: Path, how: int) -> None:
    """One of the ways a file is found damaged."""
    data = path.read_bytes()
    text_like = path.suffix in (".yaml", ".yml", ".json", ".jsonl", ".csv", ".md")
    if how == 0:
        path.write_bytes(data[: len(data) // 2])
    elif how == 1:
        path.write_bytes(data + b"\x00\xff garbage: [ {\n")
    elif how == 2 and text_like:  # valid, but missing every field
        path.write_text("{}\n")
    elif how == 3 and text_like:  # valid, with a field too many
        path.write_text(data.decode(errors="replace").rstrip("\n") + ("\n" if path.suffix != ".jsonl" else "")
                        + ('{"extra": 1}\n' if path.suffix in (".json", ".jsonl") else "extra_field: 1\n"))
    elif how == 4 and text_like:
        path.write_text("!!python/object/apply:os.system ['true']\n")
    elif how == 5:  # nested far beyond any limit
        nested = b"[" * 100_000 + b"]" * 100_000
        path.write_bytes(struct.pack("<Q", len(nested)) + nested if path.suffix == ".safetensors" else nested)
    elif how == 6:  # over the size limits
        path.write_bytes(data + b"#" * 2_000_000)
    elif how == 7 and text_like:  # valid, the wrong types
        path.write_text('[1, "two", null, {"seed": "x", "failed": "no"}]\n')
    else:
        path.write_bytes(b"")


def _snapshot(folder: Path, skip: Path | None) -> dict[str, bytes]:
    out = {}
    for p in sorted(folder.rglob("*")):
        if p.is_file() and (skip is None or (p != skip and skip not in p.parents)):
            out[str(p.relative_to(folder))] = p.read_bytes()
    return out


def _output(argv: list[str], d: Path) -> Path | None:
    """Where the command writes, as its arguments say (relative paths land in ``d``)."""
    if argv[0] == "plot":
        return d / argv[1] if len(argv) > 1 and not argv[1].startswith("-") else None
    defaults = {"render": "rollout.gif", "benchmark": "results/benchmark"}
    for k, token in enumerate(argv[:-1]):
        if token == "--out":
            return d / argv[k + 1]
    return d / defaults[argv[0]] if argv[0] in defaults else None


@pytest.fixture(scope="module")
def fixture_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("fixture")
    _fixture(folder)
    return folder


Mutation = tuple[str, int, int]
COMMANDS = [*["evaluate", "plot", "tune", "falsify", "ensemble"] * 3, "benchmark", "render", "train", "scenarios",
            "controllers"]
"""Each command, those that read files three times over."""
mutations = st.lists(st.tuples(st.sampled_from(["file", "file", "file", "value", "drop", "flag"]),
                               st.integers(0, 10_000), st.integers(0, 10_000)), min_size=1, max_size=3)
"""Damaged files half the time: each is a path through a command that arguments do not reach."""


def _mutate(argv: list[str], command: str, changes: list[Mutation], d: Path) -> list[str]:
    argv = list(argv)
    if command in MUST_BREAK and not any(kind == "value" for kind, _, _ in changes):
        changes = [("value", 1, 0), *changes]
    files = sorted(p for pattern in READS.get(command, []) for p in d.glob(pattern) if p.is_file())
    for kind, a, b in changes:
        values = [k for k in range(1, len(argv)) if not argv[k].startswith("--")]
        if kind == "value" and values:
            argv[values[a % len(values)]] = BAD_VALUES[b % len(BAD_VALUES)]
        elif kind == "drop" and len(argv) > 1:
            k = 1 + a % (len(argv) - 1)
            flag = argv[k] if argv[k].startswith("--") else argv[k - 1]
            if flag not in KEEP.get(command, set()) and not (argv[k] == argv[k - 1] == flag):
                del argv[k]
        elif kind == "flag":
            argv.insert(1 + a % len(argv), ["--no-such-flag", "--out", "--seeds", "-x", "--help"][b % 5])
        elif kind == "file" and files:
            _damage(files[a % len(files)], b % 9)
    return argv


@settings(max_examples=int(os.environ.get("PIPE_ROBOT_CLI_EXAMPLES", 50)), derandomize=True, deadline=None,
          database=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(command=st.sampled_from(COMMANDS), changes=mutations)
def test_no_command_fails_badly_on_any_input(fixture_folder: Path, command: str, changes: list[Mutation]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "d"
        shutil.copytree(fixture_folder, d)
        argv = _mutate(_base(command, d), command, changes, d)
        out = _output(argv, d)
        inputs = _snapshot(d, out)
        before = _snapshot(out, None) if out is not None and out.is_dir() else None
        existed = out is not None and out.exists()
        err, cwd = io.StringIO(), os.getcwd()
        os.chdir(d)
        try:
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
                try:
                    code = main(argv)
                except SystemExit as stop:  # argparse: --help (0) or a bad flag (2)
                    code = stop.code if isinstance(stop.code, int) else 2
        finally:
            os.chdir(cwd)
        text = err.getvalue()
        assert "Traceback" not in text, (argv, text)
        assert code in (0, 2, 130), (argv, code, text)
        assert _snapshot(d, out) == inputs, f"{argv} changed the files it read"
        if code == 2:
            errors = [line for line in text.splitlines() if ": error: " in line]
            assert len(errors) == 1 and errors[0].startswith("pipe-robot"), (argv, text)
            if out is not None:
                assert out.exists() == existed, f"{argv} left {out} behind after refusing"
                if before is not None:
                    assert _snapshot(out, None) == before, f"{argv} changed {out} before refusing"
