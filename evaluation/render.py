"""A short closed-loop rollout of a controller as an animated GIF or an MP4.

Both need the ``eval`` extra: matplotlib draws the frames (Pillow, which it brings, writes the
GIF) and the MP4 is encoded by the ffmpeg binary that imageio-ffmpeg ships, so no system
ffmpeg is needed.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

import pipe_robot_env  # noqa: F401  (registers PipeRobot-v0)
from agents.registry import make_controller
from evaluation.plots import pyplot
from evaluation.results import write_atomic
from pipe_robot_env.config import check_writable
from pipe_robot_env.presets import resolve_scenario


def _frame(env: gym.Env) -> NDArray[np.uint8]:
    """The env's RGB frame: ``Env.render`` is typed for every render mode, narrowed here to rgb_array's."""
    frame = env.render()
    if not isinstance(frame, np.ndarray):
        raise TypeError(f"PipeRobot-v0 rendered a {type(frame).__name__}, not an RGB array")
    return frame


def render_rollout(controller: str, scenario: str, seed: int, seconds: float, fps: int, out: Path) -> Path:
    if not 0 < seconds <= 60:
        raise ValueError(f"--seconds must be in (0, 60], got {seconds}")
    if not 1 <= fps <= 60:
        raise ValueError(f"--fps must be in [1, 60], got {fps}")
    if seed < 0:
        raise ValueError(f"--seed must be >= 0, got {seed}")
    if out.suffix not in (".gif", ".mp4"):
        raise ValueError(f"--out must end in .gif or .mp4, got {out.name!r}")
    check_writable(out, "--out")  # before the rollout, not after it
    if out.suffix == ".mp4" and importlib.util.find_spec("imageio_ffmpeg") is None:
        raise ValueError('MP4 needs imageio-ffmpeg: pip install "pipe-robot-gym[eval]"; or write a .gif')
    sc = resolve_scenario(scenario).replace(decision_period=1, episode_time=max(seconds, 0.01))
    policy = make_controller(controller, sc)
    env = gym.make("PipeRobot-v0", scenario=sc, render_mode="rgb_array")
    obs, _ = env.reset(seed=seed)
    every = max(1, round(1.0 / (fps * sc.control_dt)))
    frames = [_frame(env)]
    start = np.array([True])
    for tick in range(sc.episode_ticks):
        action, _ = policy.predict(obs, episode_start=start)
        start[:] = False
        obs, _, terminated, truncated, _ = env.step(action)
        if (tick + 1) % every == 0 or terminated:
            frames.append(_frame(env))
        if terminated or truncated:
            break
    env.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    write = _write_gif if out.suffix == ".gif" else _write_mp4
    write_atomic(out, lambda tmp: write(frames, fps, tmp))
    return out


def _write_gif(frames: list[NDArray[np.uint8]], fps: int, path: Path) -> None:
    from PIL import Image

    images = [Image.fromarray(f) for f in frames]
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0)


def _write_mp4(frames: list[NDArray[np.uint8]], fps: int, path: Path) -> None:
    import imageio_ffmpeg
    import matplotlib
    from matplotlib import animation

    plt = pyplot()
    fig = plt.figure(figsize=(frames[0].shape[1] / 100, frames[0].shape[0] / 100), dpi=100)
    image = fig.figimage(frames[0])
    # yuv420p: the pixel format every player decodes
    writer = animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    with matplotlib.rc_context({"animation.ffmpeg_path": imageio_ffmpeg.get_ffmpeg_exe()}), \
            writer.saving(fig, str(path), dpi=100):
        for frame in frames:
            image.set_data(frame)
            writer.grab_frame()
    plt.close(fig)
