"""Frames of ``PipeRobot-v0``: a side view of the crawler and its arm in the inclined pipe.

:class:`PipeRobotRenderer` draws with matplotlib's Agg canvas (headless, no pyplot state) into
an RGB array. The figure and its artists are built once; each frame only moves them.

The picture, in (horizontal, vertical) world coordinates centred on the crawler:

* the pipe as a band between two walls at the true inclination alpha, a ruler of the axial
  position under the lower wall and, when the scenario has them, the weld seams on both walls;
* the crawler body on the axis with wheels pressed against both walls, and the arm (pivot at
  the body centre, tip at ``2 l_com``, dot at its centre of mass);
* the reference pose ``(x_d, theta_d)`` as a dashed ghost;
* an arrow for gravity with the inclination in degrees, and a side panel with time, state,
  tracking errors and the applied torques as bars in units of ``tau_max``.

The model has no pipe radius or body size: they are drawn in proportion to the nominal
``l_com`` so that the picture stays readable for any robot.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from gymnasium.error import DependencyNotInstalled
from numpy.typing import NDArray

from pipe_robot_env import _layout as L
from pipe_robot_env.core import BatchCore
from pipe_robot_env.scenario import Scenario

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.image import AxesImage

# Geometry in units of the nominal l_com (0.12 m by default).
PIPE_RADIUS = 3.0
WALL_THICKNESS = 0.25
BODY_HALF_LENGTH, BODY_HALF_HEIGHT = 1.0, 0.45
WHEEL_RADIUS, WHEEL_OFFSET = 0.35, 0.7  # wheel axles at +-WHEEL_OFFSET along the axis
VIEW_HALF_WIDTH = 5.0  # half the side of the square view: +-0.6 m by default
PIPE_HALF_LENGTH = 1.5 * VIEW_HALF_WIDTH  # covers the view's diagonal at any inclination
SEAM_HEIGHT = 0.18
RULER_TICK = 0.15

WIDTH_PX, HEIGHT_PX, DPI = 600, 400, 100
SCENE_FRACTION = HEIGHT_PX / WIDTH_PX  # the square scene on the left, the panel on the right

COLOR_PIPE, COLOR_WALL, COLOR_SEAM = "#e9eef2", "#7d8790", "#b5651d"
COLOR_BODY, COLOR_WHEEL, COLOR_ARM, COLOR_COM = "#3f6fa8", "#2b2b2b", "#e07b24", "#7a2e00"
COLOR_REFERENCE = "#2a9d4b"
COLOR_TORQUE, COLOR_SATURATED = "#3f6fa8", "#c0392b"


def require_matplotlib() -> None:
    """Raise ``DependencyNotInstalled`` with an install hint when matplotlib is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as err:
        raise DependencyNotInstalled(
            'rendering PipeRobot-v0 needs matplotlib; install it with `pip install "matplotlib>=3.8"`'
        ) from err


def nice_step(span: float) -> float:
    """The 1-2-5 step closest below ``span`` (spacing of the axial ruler)."""
    decade = 10.0 ** math.floor(math.log10(span))
    return max(m * decade for m in (1.0, 2.0, 5.0) if m * decade <= span)


Coordinates = NDArray[np.float64] | float | list[float]
Placer = Callable[[Coordinates, Coordinates], NDArray[np.float64]]


class PipeFrame:
    """The pipe's axis and normal at inclination ``alpha``, in (horizontal, vertical) coordinates."""

    def __init__(self, alpha: float):
        self.axis = np.array([math.cos(alpha), math.sin(alpha)])
        self.normal = np.array([-math.sin(alpha), math.cos(alpha)])

    def place(self, along: Coordinates, across: Coordinates) -> NDArray[np.float64]:
        """Points (..., 2) at ``along`` the axis and ``across`` it (broadcast against each other)."""
        s = np.asarray(along, dtype=float)[..., None]
        r = np.asarray(across, dtype=float)[..., None]
        return s * self.axis + r * self.normal


class PipeRobotRenderer:
    """Renders env ``i`` of a :class:`~pipe_robot_env.core.BatchCore` as an RGB frame.

    Args:
        scenario: the env's scenario (nominal ``l_com`` for the scale, ``control_dt`` for the time).
        human: also show every frame in a pyplot window (with a non-interactive backend such
            as Agg nothing appears, and nothing fails).
    """

    def __init__(self, scenario: Scenario, *, human: bool = False):
        require_matplotlib()
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.scenario = scenario
        self.unit = float(scenario.nominal.robot.l_com)  # metres per geometry unit
        self.human = human
        self.figure = Figure(figsize=(WIDTH_PX / DPI, HEIGHT_PX / DPI), dpi=DPI)
        self.canvas = FigureCanvasAgg(self.figure)
        self._build_scene(self.figure.add_axes((0.0, 0.0, SCENE_FRACTION, 1.0)))
        self._build_panel()
        self._window: Figure | None = None
        self._window_image: AxesImage | None = None

    # -- building (once) -----------------------------------------------------------------------

    def _build_scene(self, ax: Axes) -> None:
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Circle, Polygon

        self.scene = ax
        half = VIEW_HALF_WIDTH * self.unit
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_axis_off()
        empty = np.zeros((4, 2))
        lw = {"linewidth": 0}
        self.pipe_inside = ax.add_patch(Polygon(empty, facecolor=COLOR_PIPE, zorder=0, **lw))
        self.walls = [ax.add_patch(Polygon(empty, facecolor=COLOR_WALL, zorder=1, **lw)) for _ in range(2)]
        self.seams = ax.add_collection(LineCollection([], colors=COLOR_SEAM, linewidths=3, zorder=2))
        self.ruler = ax.add_collection(LineCollection([], colors=COLOR_WALL, linewidths=1, zorder=1))
        n_labels = int(2 * PIPE_HALF_LENGTH * self.unit / self._ruler_step()) + 2
        self.ruler_labels = [ax.text(0, 0, "", fontsize=7, color="#555555", ha="center", va="center",
                                     clip_on=True, zorder=1) for _ in range(n_labels)]

        # the ghost goes on top: the reference is mostly a few millimetres off the crawler
        ghost = {"color": COLOR_REFERENCE, "alpha": 0.85, "linestyle": "--", "zorder": 10}
        self.ghost_body = ax.add_patch(Polygon(empty, fill=False, linewidth=1.5, **ghost))
        (self.ghost_arm,) = ax.plot([], [], linewidth=2, label="reference pose", **ghost)

        self.legs = ax.add_collection(LineCollection([], colors=COLOR_WHEEL, linewidths=2, zorder=4))
        self.wheels = [ax.add_patch(Circle((0, 0), WHEEL_RADIUS * self.unit, facecolor="#9aa3ab",
                                           edgecolor=COLOR_WHEEL, linewidth=1.5, zorder=5))
                       for _ in range(4)]
        self.spokes = ax.add_collection(LineCollection([], colors=COLOR_WHEEL, linewidths=1, zorder=6))
        self.body = ax.add_patch(Polygon(empty, facecolor=COLOR_BODY, edgecolor="#1f3b5c", linewidth=1.5,
                                         zorder=7))
        (self.arm,) = ax.plot([], [], color=COLOR_ARM, linewidth=6, solid_capstyle="round", zorder=8,
                              label="arm (true)")
        (self.pivot,) = ax.plot([0.0], [0.0], "o", color="white", markeredgecolor="#1f3b5c", markersize=5,
                                zorder=9)
        (self.com,) = ax.plot([], [], "o", color=COLOR_COM, markersize=7, zorder=9, label="arm CoM")

        arrow = {"arrowstyle": "-|>", "color": "black", "linewidth": 1.5}
        self.gravity = ax.annotate("g", xy=(0, 0), xytext=(0, 0), xycoords="axes fraction",
                                   textcoords="axes fraction", fontsize=11, fontweight="bold",
                                   ha="center", va="bottom", arrowprops=arrow)
        self.inclination = ax.text(0, 0, "", transform=ax.transAxes, fontsize=9, va="top")

    def _build_panel(self) -> None:
        fig = self.figure
        left = SCENE_FRACTION + 0.02
        fig.text(left, 0.965, "PipeRobot-v0", fontsize=10, fontweight="bold", va="top")
        fig.text(left, 0.915, f"scenario: {self.scenario.name}", fontsize=8, va="top", color="#555555")
        self.readout = fig.text(left, 0.85, "", fontsize=8, family="monospace", va="top", linespacing=1.35)
        fig.legend(handles=[self.arm, self.com, self.ghost_arm], loc="upper left", fontsize=8,
                   bbox_to_anchor=(left - 0.01, 0.50), frameon=False, handlelength=2.2)

        bars = fig.add_axes((left + 0.05, 0.07, 0.24, 0.14))
        bars.set_xlim(-1.0, 1.0)
        bars.set_ylim(-0.6, 1.6)
        bars.axvline(0.0, color="black", linewidth=0.8)
        bars.set_yticks([1.0, 0.0], ["F", "τ"], fontsize=8)
        bars.set_xticks([-1.0, 0.0, 1.0], ["-max", "0", "+max"], fontsize=7)
        bars.tick_params(length=2, pad=2)
        bars.set_title("applied torque / tau_max", fontsize=8, pad=3)
        self.torque_bars = list(bars.barh([1.0, 0.0], [0.0, 0.0], height=0.7, color=COLOR_TORQUE))

    def _ruler_step(self) -> float:
        return nice_step(VIEW_HALF_WIDTH * self.unit / 5.0)

    # -- per frame -----------------------------------------------------------------------------

    def draw(self, core: BatchCore, i: int) -> NDArray[np.uint8]:
        """Draw env ``i`` of ``core``; the frame as a (height, width, 3) uint8 array."""
        params, state, out = core.params[i], core.state[i], core.out[i]
        alpha = float(params[L.P_ALPHA])
        x, theta = float(state[L.X_POS]), float(state[L.X_TH])
        x_ref, theta_ref = (float(v) for v in out[L.O_REF : L.O_REF + 2])
        place = PipeFrame(alpha).place
        u = self.unit
        self._update_pipe(place, x, alpha, params)
        self._update_crawler(place, x)
        arm_length = 2.0 * float(params[L.P_L_COM])
        arm_tip = place(arm_length * math.sin(theta), arm_length * math.cos(theta))
        self.arm.set_data([0.0, arm_tip[0]], [0.0, arm_tip[1]])
        self.com.set_data([0.5 * arm_tip[0]], [0.5 * arm_tip[1]])

        offset = x_ref - x
        self.ghost_body.set_xy(place(offset + BODY_HALF_LENGTH * u * np.array([-1, 1, 1, -1]),
                                     BODY_HALF_HEIGHT * u * np.array([-1, -1, 1, 1])))
        ghost_arm = place([offset, offset + arm_length * math.sin(theta_ref)], [0.0, arm_length * math.cos(theta_ref)])
        self.ghost_arm.set_data(ghost_arm[:, 0], ghost_arm[:, 1])

        self._update_panel(core, i, x, theta, x_ref, theta_ref, alpha)
        self.canvas.draw()
        frame = np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()
        if self.human:
            self._show(frame)
        return frame

    def _update_pipe(self, place: Placer, x: float, alpha: float, params: NDArray[np.float64]) -> None:
        u = self.unit
        ends = PIPE_HALF_LENGTH * u * np.array([-1, 1, 1, -1])
        radius = PIPE_RADIUS * u
        self.pipe_inside.set_xy(place(ends, radius * np.array([-1, -1, 1, 1])))
        for wall, side in zip(self.walls, (1.0, -1.0)):
            wall.set_xy(place(ends, side * (radius + WALL_THICKNESS * u * np.array([0, 0, 1, 1]))))

        # the ruler: ticks under the lower wall at multiples of the step of the axial position
        step = self._ruler_step()
        first = math.ceil((x - PIPE_HALF_LENGTH * u) / step)
        marks = (first + np.arange(len(self.ruler_labels))) * step
        outer = -radius - WALL_THICKNESS * u
        self.ruler.set_segments(np.stack([place(marks - x, outer), place(marks - x, outer - RULER_TICK * u)], 1))
        label_at = place(marks - x, outer - 3.0 * RULER_TICK * u)
        for label, index, mark, at in zip(self.ruler_labels, first + np.arange(len(marks)), marks, label_at):
            label.set_position(at)
            # every other tick, "+ 0.0" turns -0.0 into 0.0
            label.set_text(f"{round(mark, 6) + 0.0:g} m" if index % 2 == 0 else "")
            label.set_rotation(math.degrees(alpha))

        # weld seams: bump centres at phase + (k + 1/2) spacing (see _kernel.external_wrench)
        seam_segments = np.zeros((0, 2, 2))
        if params[L.D_SEAM_FORCE] > 0.0:
            spacing, phase = float(params[L.D_SEAM_SPACING]), float(params[L.D_SEAM_PHASE])
            reach = PIPE_HALF_LENGTH * u
            k = np.arange(math.ceil((x - reach - phase) / spacing - 0.5), math.floor((x + reach - phase) / spacing))
            along = phase + (k + 0.5) * spacing - x
            seam_segments = np.concatenate([
                np.stack([place(along, side * radius), place(along, side * (radius - SEAM_HEIGHT * u))], 1)
                for side in (1.0, -1.0)
            ])
        self.seams.set_segments(seam_segments)

        # gravity in the upper corner that the pipe leaves free (left when uphill to the right)
        corner = 0.09 if alpha >= 0.0 else 0.78
        self.gravity.xy = (corner, 0.80)
        self.gravity.set_position((corner, 0.93))
        self.inclination.set_position((corner - 0.05, 0.78))
        self.inclination.set_text(f"α = {math.degrees(alpha):+.1f}°")

    def _update_crawler(self, place: Placer, x: float) -> None:
        u = self.unit
        self.body.set_xy(place(BODY_HALF_LENGTH * u * np.array([-1, 1, 1, -1]),
                               BODY_HALF_HEIGHT * u * np.array([-1, -1, 1, 1])))
        axle_along = WHEEL_OFFSET * u * np.array([-1.0, 1.0, -1.0, 1.0])
        axle_across = (PIPE_RADIUS - WHEEL_RADIUS) * u * np.array([1.0, 1.0, -1.0, -1.0])
        axles = place(axle_along, axle_across)
        hips = place(axle_along, np.sign(axle_across) * BODY_HALF_HEIGHT * u)
        self.legs.set_segments(np.stack([hips, axles], 1))
        # rolling without slip: the wheels on the two walls turn in opposite senses
        turn = x / (WHEEL_RADIUS * u) * np.sign(axle_across)
        spokes = []
        for wheel, axle, angle in zip(self.wheels, axles, turn):
            wheel.set_center(axle)
            for spoke_angle in (angle, angle + 0.5 * math.pi):
                s, r = WHEEL_RADIUS * u * math.cos(spoke_angle), WHEEL_RADIUS * u * math.sin(spoke_angle)
                arm = place(s, r) - place(0.0, 0.0)
                spokes.append([axle - arm, axle + arm])
        self.spokes.set_segments(spokes)

    def _update_panel(self, core: BatchCore, i: int, x: float, theta: float, x_ref: float, theta_ref: float,
                      alpha: float) -> None:
        time = core.state[i, L.X_TICK] * self.scenario.control_dt
        tau = core.out[i, L.O_TAU : L.O_TAU + 2]
        lines = [
            f"t     {time:8.3f} s",
            f"x     {x:+8.4f} m",
            f"x_d   {x_ref:+8.4f} m",
            f"e_x   {1e3 * (x - x_ref):+8.2f} mm",
            f"θ     {theta:+8.3f} rad",
            f"θ_d   {theta_ref:+8.3f} rad",
            f"e_θ   {theta - theta_ref:+8.3f} rad",
            f"F     {tau[0]:+8.1f} N",
            f"τ     {tau[1]:+8.2f} N m",
        ]
        if core.flags[i] != L.OK:
            lines.append(f"ended: {L.TERMINATION_REASONS[core.flags[i]]}")
        self.readout.set_text("\n".join(lines))
        tau_max = core.params[i, L.A_TAU_MAX : L.A_TAU_MAX + 2]
        for bar, fraction in zip(self.torque_bars, tau / tau_max):
            bar.set_width(float(np.clip(fraction, -1.0, 1.0)))
            bar.set_color(COLOR_SATURATED if abs(fraction) >= 0.999 else COLOR_TORQUE)

    def _show(self, frame: NDArray[np.uint8]) -> None:
        """Show the frame in a pyplot window, reopened if the user closed it."""
        import matplotlib.pyplot as plt

        if self._window is None or not plt.fignum_exists(self._window.number):
            plt.ion()
            self._window = plt.figure("PipeRobot-v0", figsize=(WIDTH_PX / DPI, HEIGHT_PX / DPI), dpi=DPI)
            ax = self._window.add_axes((0.0, 0.0, 1.0, 1.0))
            ax.set_axis_off()
            self._window_image = ax.imshow(frame)
        else:
            assert self._window_image is not None
            self._window_image.set_data(frame)
        self._window.canvas.draw_idle()
        self._window.canvas.flush_events()

    def close(self) -> None:
        """Close the pyplot window (if any); safe to call more than once."""
        if self._window is not None:
            import matplotlib.pyplot as plt

            plt.close(self._window)
            self._window = None
            self._window_image = None
