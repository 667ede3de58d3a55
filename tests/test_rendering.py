"""Rendering of PipeRobot-v0: frames from rgb_array, the human window under Agg, seams, closing."""

from __future__ import annotations

import pickle
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest

import pipe_robot_env
from pipe_robot_env import layout as L
from pipe_robot_env.config import Range
from pipe_robot_env.core import BatchCore
from pipe_robot_env.rendering import SCENE_FRACTION, PipeFrame, PipeRobotRenderer
from pipe_robot_env.scenario import PlantConfig

PUSH = np.array([0.6, 0.5], dtype=np.float32)


def first_frame(scenario: pipe_robot_env.Scenario | str = "nominal") -> np.ndarray:
    env = gym.make("PipeRobot-v0", scenario=scenario, render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    env.close()
    return frame


def changed_fraction(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.mean(np.any(a != b, axis=-1)))


def test_rgb_array_frame_is_a_picture() -> None:
    frame = first_frame()
    assert isinstance(frame, np.ndarray)
    assert frame.dtype == np.uint8
    assert frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[0] >= 200 and frame.shape[1] >= 300
    colours = np.unique(frame.reshape(-1, 3), axis=0)
    assert len(colours) > 50  # pipe, walls, crawler, arm, text and their anti-aliasing


def test_same_state_gives_the_same_frame() -> None:
    np.testing.assert_array_equal(first_frame(), first_frame())


def test_frame_follows_the_motion() -> None:
    env = gym.make("PipeRobot-v0", scenario="nominal", render_mode="rgb_array")
    env.reset(seed=0)
    before = env.render()
    for _ in range(5):
        env.step(PUSH)
    after = env.render()
    env.close()
    assert after.shape == before.shape
    split = round(before.shape[1] * SCENE_FRACTION)
    assert changed_fraction(before[:, :split], after[:, :split]) > 0.01  # the crawler and arm moved
    assert changed_fraction(before[:, split:], after[:, split:]) > 0.005  # the readout and torque bars


def test_inclination_changes_the_frame() -> None:
    steep = pipe_robot_env.get_preset("nominal").replace(plant=PlantConfig(inclination=Range(-1.2, -1.2)))
    assert changed_fraction(first_frame(), first_frame(steep)) > 0.1


def test_human_mode_under_agg_opens_and_closes_its_window() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    env = gym.make("PipeRobot-v0", scenario="nominal", render_mode="human")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env.reset(seed=0)  # renders
        env.step(PUSH)  # renders
        assert env.render() is None
    assert "PipeRobot-v0" in plt.get_figlabels()
    env.close()
    env.close()
    assert "PipeRobot-v0" not in plt.get_figlabels()


def test_close_twice_in_rgb_array_mode() -> None:
    env = gym.make("PipeRobot-v0", scenario="nominal", render_mode="rgb_array")
    env.reset(seed=0)
    assert env.render() is not None
    env.close()
    env.close()
    with pytest.raises(gym.error.ClosedEnvironmentError):
        env.reset(seed=0)


def test_env_pickles_after_rendering() -> None:
    env = gym.make("PipeRobot-v0", scenario="nominal", render_mode="rgb_array").unwrapped
    env.reset(seed=0)
    env.step(PUSH)
    frame = env.render()
    copy = pickle.loads(pickle.dumps(env))
    np.testing.assert_array_equal(copy.render(), frame)


def test_weld_seams_sit_at_the_bump_centres() -> None:
    scenario = pipe_robot_env.get_preset("disturbed")
    core = BatchCore(scenario, 1)
    core.reset_env(0, np.random.default_rng(0))
    params = core.params[0]
    assert params[L.D_SEAM_FORCE] > 0.0
    renderer = PipeRobotRenderer(scenario)
    renderer.draw(core, 0)
    segments = np.asarray(renderer.seams.get_segments())
    assert len(segments) >= 2
    # back from view coordinates (relative to the crawler) to the axial position of each mark
    along = segments[:, 0] @ PipeFrame(params[L.P_ALPHA]).axis + core.state[0, L.X_POS]
    spacing, phase = params[L.D_SEAM_SPACING], params[L.D_SEAM_PHASE]
    # external_wrench: u = (x - phase) % spacing - spacing / 2 is zero at a bump centre
    u = (along - phase) % spacing - 0.5 * spacing
    np.testing.assert_allclose(u, 0.0, atol=1e-9)
    renderer.close()


def test_no_seams_without_seam_force() -> None:
    scenario = pipe_robot_env.get_preset("nominal")
    core = BatchCore(scenario, 1)
    core.reset_env(0, np.random.default_rng(0))
    renderer = PipeRobotRenderer(scenario)
    renderer.draw(core, 0)
    assert len(renderer.seams.get_segments()) == 0


def test_missing_matplotlib_raises_dependency_not_installed(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # makes `import matplotlib` fail
    with pytest.raises(gym.error.DependencyNotInstalled, match="pip install"):
        PipeRobotRenderer(pipe_robot_env.get_preset("nominal"))


def test_render_writes_an_mp4_without_ffmpeg_on_the_path(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    import shutil

    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    from evaluation.render import render_rollout

    monkeypatch.setenv("PATH", str(tmp_path))  # no system ffmpeg to fall back on
    assert shutil.which("ffmpeg") is None
    out = render_rollout("pid", "nominal", seed=0, seconds=0.5, fps=10, out=tmp_path / "clip.mp4")
    data = out.read_bytes()
    assert data[4:8] == b"ftyp"  # an ISO base media file: its first box is the file type
    frames, _ = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert frames == 6  # the first frame and one every 0.1 s
