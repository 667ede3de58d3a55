"""The batched kernels give the same numbers bit for bit whatever the number of threads."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numba
import numpy as np
import pytest

import agents  # noqa: F401  (registers the residual and gain-scheduling envs)
from agents.registry import make_controller as make_agent
from agents.vec_env import PipeRobotGainsSB3VecEnv, PipeRobotResidualSB3VecEnv
from baselines import make_controller
from pipe_robot_env.core import PARALLEL_MIN_ENVS

pytestmark = pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs 2 Numba threads")
N = 12
STEPS = 70  # episodes of 30 steps: autoresets included
SHORT = {"scenario": "randomized", "episode_time": 0.3}


def vector_rollout(env_id: str, num_threads: int) -> list[Any]:
    env = gym.make_vec(env_id, num_envs=N, vectorization_mode="vector_entry_point", num_threads=num_threads, **SHORT)
    rng = np.random.default_rng(0)
    record: list[Any] = [env.reset(seed=5)]
    for _ in range(STEPS):
        record.append(env.step(rng.uniform(-1.2, 1.2, env.action_space.shape).astype(np.float32)))
    env.close()
    return record


def assert_identical(a: Any, b: Any) -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for key in a:
            assert_identical(a[key], b[key])
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for x, y in zip(a, b, strict=True):
            assert_identical(x, y)
    else:
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("env_id", ["PipeRobot-v0", "PipeRobotResidual-v0", "PipeRobotGains-v0"])
def test_vector_env_is_bit_identical_on_one_and_two_threads(env_id: str) -> None:
    one, two = vector_rollout(env_id, 1), vector_rollout(env_id, 2)
    assert sum((step[2] | step[3]).sum() for step in one[1:]) >= N, "too few autoresets to test that path"
    assert_identical(one, two)


@pytest.mark.parametrize("adapter", [PipeRobotResidualSB3VecEnv, PipeRobotGainsSB3VecEnv])
def test_sb3_learned_vec_envs_are_bit_identical_on_one_and_two_threads(adapter: Any) -> None:
    runs = []
    for threads in (1, 2):
        env = adapter(N, num_threads=threads, **SHORT)
        env.seed(2)
        rng = np.random.default_rng(1)
        record = [env.reset()]
        for _ in range(STEPS):
            obs, rewards, dones, _ = env.step(rng.uniform(-1, 1, (N, *env.action_space.shape)).astype(np.float32))
            record.append((obs, rewards, dones))
        runs.append(record)
    assert_identical(*runs)


def test_controller_batch_is_bit_identical_on_one_and_two_threads() -> None:
    rng = np.random.default_rng(3)
    obs = rng.normal(0.0, 0.1, (40, N, 13))
    actions = []
    for threads in (1, 2):
        controller = make_controller("antsmc_ndo", "randomized", num_envs=N, num_threads=threads)
        actions.append([controller.act(o) for o in obs] + [controller.state.copy()])
    assert_identical(*actions)


@pytest.mark.parametrize("name", ["residual_ppo", "gains_sac"])
def test_a_learned_controllers_batch_is_bit_identical_serial_and_on_threads(name: str) -> None:
    rng = np.random.default_rng(4)
    obs = rng.normal(0.0, 0.1, (30, PARALLEL_MIN_ENVS, 13)).astype(np.float32)
    runs = []
    for parallel in (False, True):
        controller = make_agent(name, "randomized", num_envs=PARALLEL_MIN_ENVS)
        assert controller.base.parallel  # a batch this large shares its envs among the threads
        controller.base.parallel = parallel
        record = [controller.predict(o, episode_start=np.full(PARALLEL_MIN_ENVS, k == 0))[0]
                  for k, o in enumerate(obs)]
        runs.append([*record, controller.base.state.copy()])
    assert_identical(*runs)


@pytest.mark.parametrize("bad", [0, -1, 10_000, 1.5, True])
def test_a_thread_count_out_of_range_is_refused_in_one_line(bad: Any) -> None:
    with pytest.raises(ValueError, match=r"num_threads must be an int in \[1, \d+\]") as error:
        gym.make_vec("PipeRobot-v0", num_envs=2, vectorization_mode="vector_entry_point", num_threads=bad)
    assert "\n" not in str(error.value)


def test_small_batches_take_the_serial_kernel_unless_threads_are_asked_for() -> None:
    def parallel(n: int, threads: int | None = None) -> bool:
        env = gym.make_vec("PipeRobot-v0", num_envs=n, vectorization_mode="vector_entry_point", num_threads=threads)
        return bool(env.unwrapped._core.parallel)

    assert not parallel(PARALLEL_MIN_ENVS - 1) and parallel(PARALLEL_MIN_ENVS)
    assert parallel(2, threads=2) and not parallel(PARALLEL_MIN_ENVS, threads=1)
