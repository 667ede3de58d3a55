"""The reward: its tracking term is a mean over the decision period's ticks, so ending early never pays."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from baselines import make_controller
from pipe_robot_env import TERMINATION_REASONS
from pipe_robot_env.config import Range
from pipe_robot_env.presets import get_preset
from pipe_robot_env.scenario import DisturbanceConfig, ReferenceConfig, Scenario, SensorConfig

PERIOD = 10
# at rest on a level pipe with a still reference, until a 3 kN push (above the 250 N actuator) at
# 52.5 ms throws the crawler out of a 2 mm envelope a few ticks into a decision period
PUSHED = get_preset("nominal").replace(
    reference=ReferenceConfig(amplitude_x=Range.fixed(0.0), amplitude_theta=Range.fixed(0.0)),
    sensors=SensorConfig(noise_x=Range.fixed(0.0), noise_theta=Range.fixed(0.0)),
    disturbances=DisturbanceConfig(step_x=Range.fixed(3000.0), step_time=Range.fixed(0.0525)),
    envelope_x=2e-3, episode_time=1.0, decision_period=PERIOD)


def tick_tracking(error: np.ndarray, sc: Scenario) -> float:
    """The tracking reward of one tick, from its true error: mean of exp(-(e / scale)^2) over the joints."""
    return float(0.5 * np.exp(-(error[0] / sc.reward.scale_x) ** 2)
                 + 0.5 * np.exp(-(error[1] / sc.reward.scale_theta) ** 2))


def ticks_of(sc: Scenario, action: np.ndarray) -> list[dict]:
    """The same episode tick by tick (decision period 1): per-tick infos until it ends."""
    env = gym.make("PipeRobot-v0", scenario=sc.replace(decision_period=1))
    env.reset(seed=0)
    infos = []
    while True:
        _, _, terminated, truncated, info = env.step(action)
        infos.append(info)
        if terminated or truncated:
            return infos


def test_an_early_end_pays_only_the_ticks_it_survived() -> None:
    zero = np.zeros(2, np.float32)
    ticks = ticks_of(PUSHED, zero)
    for info in ticks:
        assert info["reward_tracking"] == pytest.approx(tick_tracking(info["tracking_error"], PUSHED), rel=1e-12)
    survived = len(ticks) % PERIOD
    reason = TERMINATION_REASONS[int(ticks[-1]["termination_reason"])]
    assert reason == "left_envelope_x" and 1 <= survived <= PERIOD - 2  # mid-period

    env = gym.make("PipeRobot-v0", scenario=PUSHED)
    env.reset(seed=0)
    rewards = []
    while True:
        _, reward, terminated, truncated, info = env.step(zero)
        rewards.append(info["reward_tracking"])
        if terminated or truncated:
            break
    assert terminated and len(rewards) == len(ticks) // PERIOD + 1
    last = [t["reward_tracking"] for t in ticks[-survived:]]
    assert rewards[-1] == pytest.approx(sum(last) / PERIOD, rel=1e-12)
    # never more than a period of perfect tracking would have paid for those ticks, and less than
    # the full periods that went on tracking well
    assert rewards[-1] <= survived / PERIOD
    assert rewards[-1] < min(rewards[:-1]) and min(rewards[:-1]) > 0.99
    for k, reward in enumerate(rewards[:-1]):  # the full periods: the mean of their ten ticks
        window = [t["reward_tracking"] for t in ticks[k * PERIOD : (k + 1) * PERIOD]]
        assert reward == pytest.approx(np.mean(window), rel=1e-12)


def test_truncation_mid_period_also_divides_by_the_period() -> None:
    """An episode of 25 ticks with decision period 10: the last step holds 5 ticks, paid as 5 / 10."""
    sc = PUSHED.replace(disturbances=DisturbanceConfig(), episode_time=0.025)
    env = gym.make("PipeRobot-v0", scenario=sc)
    env.reset(seed=0)
    rewards = []
    truncated = False
    while not truncated:
        _, _, terminated, truncated, info = env.step(np.zeros(2, np.float32))
        assert not terminated
        rewards.append(info["reward_tracking"])
    assert len(rewards) == 3
    # nearly at rest on a still reference (the arm, balanced upright, starts to tip): about 1 per tick
    np.testing.assert_allclose(rewards, [1.0, 1.0, 0.5], rtol=0.01)


def test_residual_env_pays_an_early_end_the_same_way() -> None:
    """Zero residual: the residual env is the base controller; its last reward is the sum of the
    base controller's per-tick tracking over the survived ticks, divided by the period."""
    controller = make_controller("antsmc_ndo", PUSHED)
    plain = gym.make("PipeRobot-v0", scenario=PUSHED.replace(decision_period=1))
    obs, _ = plain.reset(seed=0)
    ticks = []
    for k in range(PUSHED.episode_ticks):
        action, _ = controller.predict(obs, episode_start=np.array([k == 0]))
        obs, _, terminated, truncated, info = plain.step(action)
        ticks.append(info["reward_tracking"])
        if terminated or truncated:
            break
    survived = len(ticks) % PERIOD
    assert terminated and 1 <= survived <= PERIOD - 2

    residual = gym.make("agents:PipeRobotResidual-v0", scenario=PUSHED)
    residual.reset(seed=0)
    rewards = []
    while True:
        _, _, terminated, truncated, info = residual.step(np.zeros(2, np.float32))
        rewards.append(info["reward_tracking"])
        if terminated or truncated:
            break
    assert terminated and len(rewards) == len(ticks) // PERIOD + 1
    assert rewards[-1] == pytest.approx(sum(ticks[-survived:]) / PERIOD, rel=1e-12)
    assert rewards[-1] <= survived / PERIOD < min(rewards[:-1])


def _with_torque_variation(weight: float) -> dict:
    return {"base": "randomized", "episode_time": 0.5, "reward": {"torque_variation_weight": weight}}


def test_the_torque_variation_term_is_the_applied_torques_total_variation_tick_by_tick() -> None:
    env = gym.make("PipeRobot-v0", scenario=_with_torque_variation(2.0), decision_period=1)
    rng = np.random.default_rng(0)
    tau_max = np.array(env.unwrapped.scenario.actuators.tau_max)
    _, info = env.reset(seed=1)
    previous = info["tau_applied"]  # zero at the start
    for _ in range(100):
        _, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        variation = float(np.sum(np.abs(info["tau_applied"] - previous) / tau_max))
        assert info["reward_torque_variation"] == pytest.approx(-2.0 * variation, rel=1e-12, abs=1e-15)
        assert reward == pytest.approx(info["reward_tracking"] + info["reward_effort"] + info["reward_smoothness"]
                                       + info["reward_torque_variation"], rel=1e-12)
        previous = info["tau_applied"]
        if terminated or truncated:
            break


@pytest.mark.parametrize("env_id", ["PipeRobot-v0", "agents:PipeRobotResidual-v0", "agents:PipeRobotGains-v0"])
def test_a_decisions_torque_variation_sums_its_ticks(env_id: str) -> None:
    """A decision period of 10 ticks holds the action: its term is the sum of ten 1-tick ones."""
    long = gym.make(env_id, scenario=_with_torque_variation(1.0), decision_period=10)
    short = gym.make(env_id, scenario=_with_torque_variation(1.0), decision_period=1)
    long.reset(seed=3)
    short.reset(seed=3)
    action = np.full(long.action_space.shape, 0.4, np.float32)
    total = 0.0
    for _ in range(20):
        _, _, terminated, truncated, info = long.step(action)
        ticks = []
        for _ in range(10):
            _, _, short_ended, short_truncated, short_info = short.step(action)
            ticks.append(short_info["reward_torque_variation"])
            if short_ended or short_truncated:
                break
        assert info["reward_torque_variation"] == pytest.approx(sum(ticks), rel=1e-9, abs=1e-15)
        total += info["reward_torque_variation"]
        if terminated or truncated:
            break
    assert total < 0.0  # the torques moved: the comparison is not of zeros


def test_the_quadratic_part_keeps_the_squared_errors_slope_and_stays_bounded() -> None:
    weight = 3.0
    scenario = {"base": "randomized", "episode_time": 0.3,
                "reward": {"scale_x": 0.001, "scale_theta": 0.005, "quadratic_weight": weight}}
    env = gym.make("PipeRobot-v0", scenario=scenario, decision_period=1)
    sc = env.unwrapped.scenario
    controller = make_controller("antsmc_ndo", sc)
    obs, _ = env.reset(seed=4)
    reach = 10.0  # error scales: the quadratic part is zero beyond
    seen_far, seen_near = False, False
    for k in range(sc.episode_ticks):
        obs, _, terminated, truncated, info = env.step(controller.predict(obs, episode_start=np.array([k == 0]))[0])
        r = info["tracking_error"] / np.array([sc.reward.scale_x, sc.reward.scale_theta])
        quadratic = 1.0 - float(np.mean(np.minimum(r**2, reach**2))) / reach**2
        assert info["reward_tracking"] == pytest.approx(tick_tracking(info["tracking_error"], sc) + weight * quadratic,
                                                        rel=1e-12)
        assert 0.0 <= quadratic <= 1.0
        seen_far |= bool(np.max(np.abs(r)) > 2.0)  # where exp(-r^2) is flat and only this part has a slope
        seen_near |= bool(np.max(np.abs(r)) < 1.0)
        if terminated or truncated:
            break
    assert seen_far and seen_near
    with pytest.raises(ValueError, match=r"reward.quadratic_weight"):
        gym.make("PipeRobot-v0", scenario={"base": "nominal", "reward": {"quadratic_weight": -1.0}})
