"""Frames of ``PipeRobot-v0``: a side view of the crawler and its arm in the inclined pipe.

:class:`PipeRobotRenderer` draws with matplotlib's Agg canvas (headless, no pyplot state) into
an RGB array. The figure and its artists are built once. The first frame renders the parts
that never change (titles, legend, the torque axes) and keeps them as a background; every
later frame restores it and draws only the moving artists (blitting).

The picture, in (horizontal, vertical) world coordinates centred on the crawler:

* the pipe as a band between two walls at the true inclination alpha, a ruler of the axial
  position under the lower wall and, when the episode has them, the weld seams on both walls;
* the crawler body on the axis with wheels pressed against both walls, and the arm (pivot at
  the body centre, tip at ``2 l_com``, dot at its centre of mass);
* the reference pose ``(x_d, theta_d)`` as a dashed ghost;
* an arrow for gravity with the inclination in degrees, and a side panel with time, state,
  tracking errors and the applied torques, also as bars in units of ``tau_max``.

The model has no pipe radius or body size: they are drawn in proportion to the nominal
``l_com``, so that the picture stays readable for any robot.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
from gymnasium.error import DependencyNotInstalled
from numpy.typing import ArrayLike, NDArray

from pipe_robot_env import layout as L
from pipe_robot_env.core import BatchCore
from pipe_robot_env.params import as_float
from pipe_robot_env.scenario import Scenario

if TYPE_CHECKING:
    from matplotlib.artist import Artist
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.image import AxesImage

ArtistT = TypeVar("ArtistT", bound="Artist")

# Geometry in units of the nominal l_com (0.12 m by default).
PIPE_RADIUS = 3.0
WALL_THICKNESS = 0.25
BODY_HALF_LENGTH, BODY_HALF_HEIGHT = 1.0, 0.45
WHEEL_RADIUS, WHEEL_OFFSET = 0.35, 0.7  # wheel axles at +-WHEEL_OFFSET along the axis
VIEW_HALF_WIDTH = 5.0  # half the side of the square view: +-0.6 m by default
PIPE_HALF_LENGTH = 1.5 * VIEW_HALF_WIDTH  # covers the view's diagonal at any inclination
SEAM_HEIGHT = 0.3
RULER_TICK = 0.15

WIDTH_PX, HEIGHT_PX, DPI = 600, 400, 100
SCENE_FRACTION = HEIGHT_PX / WIDTH_PX  # the square scene on the left, the panel on the right

COLOR_PIPE, COLOR_WALL, COLOR_SEAM = "#e9eef2", "#7d8790", "#b5651d"
COLOR_BODY, COLOR_EDGE, COLOR_WHEEL = "#3f6fa8", "#1f3b5c", "#2b2b2b"
COLOR_ARM, COLOR_COM, COLOR_REFERENCE = "#e07b24", "#7a2e00", "#2a9d4b"
COLOR_TORQUE, COLOR_SATURATED, COLOR_LABEL = "#3f6fa8", "#c0392b", "#555555"

# the panel's readout, one line per (name, number format, unit)
READOUT = (("t", ".3f", "s"), ("x", "+.4f", "m"), ("x_d", "+.4f", "m"), ("e_x", "+.2f", "mm"),
           ("θ", "+.3f", "rad"), ("θ_d", "+.3f", "rad"), ("e_θ", "+.3f", "rad"), ("F", "+.1f", "N"),
           ("τ", "+.2f", "N m"))

# corners of a rectangle, counter-clockwise, in units of its half sizes
BOX_ALONG, BOX_ACROSS = np.array([-1.0, 1.0, 1.0, -1.0]), np.array([-1.0, -1.0, 1.0, 1.0])


def require_matplotlib() -> None:
    """Raise ``DependencyNotInstalled`` with an install hint when matplotlib is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as err:
        raise DependencyNotInstalled(
            'rendering PipeRobot-v0 needs matplotlib: pip install "pipe-robot-gym[eval]" (or "matplotlib>=3.8")'
        ) from err


def nice_step(span: float) -> float:
    """The largest 1-2-5 step not above ``span`` (spacing of the axial ruler)."""
    decade = 10.0 ** math.floor(math.log10(span))
    return max(m * decade for m in (1.0, 2.0, 5.0) if m * decade <= span)


class PipeFrame:
    """The pipe's axis ``a`` and normal ``n`` at inclination ``alpha``, in world coordinates."""

    def __init__(self, alpha: float):
        self.axis = np.array([math.cos(alpha), math.sin(alpha)])
        self.normal = np.array([-math.sin(alpha), math.cos(alpha)])

    def place(self, along: ArrayLike, across: ArrayLike) -> NDArray[np.float64]:
        """Points ``along a + across n``, shape ``(..., 2)`` (the arguments broadcast)."""
        s = np.asarray(along, dtype=float)[..., None]
        r = np.asarray(across, dtype=float)[..., None]
        return s * self.axis + r * self.normal


class PipeRobotRenderer:
    """Renders env ``i`` of a :class:`~pipe_robot_env.core.BatchCore` as an RGB frame.

    Args:
        scenario: the env's scenario (nominal ``l_com`` sets the scale, ``control_dt`` the time).
        human: also show every frame in a pyplot window; with a non-interactive backend such as
            Agg no window appears, and nothing fails.
    """

    def __init__(self, scenario: Scenario, *, human: bool = False):
        require_matplotlib()
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.scenario = scenario
        self.unit = as_float(scenario.nominal.robot.l_com)  # metres per geometry unit
        self.ruler_step = nice_step(VIEW_HALF_WIDTH * self.unit / 5.0)
        self.human = human
        self.figure = Figure(figsize=(WIDTH_PX / DPI, HEIGHT_PX / DPI), dpi=DPI)
        self.canvas = FigureCanvasAgg(self.figure)
        self._moving: list[Artist] = []
        self._build_scene(self.figure.add_axes((0.0, 0.0, SCENE_FRACTION, 1.0)))
        self._build_panel()
        self._moving.sort(key=lambda artist: artist.get_zorder())
        self._background: object | None = None  # Agg's BufferRegion, a type its stubs do not name
        self._window: Figure | None = None
        self._window_image: AxesImage | None = None

    def __getstate__(self) -> dict[str, Any]:
        """Pickle only the arguments: the figure and its cached background are rebuilt."""
        return {"scenario": self.scenario, "human": self.human}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(state["scenario"], human=state["human"])  # type: ignore[misc]

    def _moves(self, artist: ArtistT) -> ArtistT:
        """Register an artist that is redrawn on every frame (left out of the background).

        In the scene that is all of them: the static pipe walls change with each episode's
        inclination, and the fixed pivot marker must stay on top of the arm.
        """
        artist.set_animated(True)
        self._moving.append(artist)
        return artist

    def _add(self, ax: Axes, artist: ArtistT) -> ArtistT:
        """Add a patch or a collection to ``ax`` and register it as moving; returned with its
        own type (``Axes.add_patch`` returns it typed as a plain ``Patch``, without ``set_xy``)."""
        from matplotlib.collections import Collection
        from matplotlib.patches import Patch

        if isinstance(artist, Patch):
            ax.add_patch(artist)
        elif isinstance(artist, Collection):
            ax.add_collection(artist)
        else:
            raise TypeError(f"not a patch or a collection: {type(artist).__name__}")
        return self._moves(artist)

    def _build_scene(self, ax: Axes) -> None:
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Circle, Polygon

        half = VIEW_HALF_WIDTH * self.unit
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_axis_off()
        corners = np.zeros((4, 2))  # every shape is placed on each frame
        moves, add = self._moves, self._add

        self.pipe_inside = add(ax, Polygon(corners, facecolor=COLOR_PIPE, linewidth=0, zorder=0))
        self.walls = [add(ax, Polygon(corners, facecolor=COLOR_WALL, linewidth=0, zorder=1))
                      for _ in range(2)]
        self.seams = add(ax, LineCollection([], colors=COLOR_SEAM, linewidths=4, zorder=2))
        self.ruler = add(ax, LineCollection([], colors=COLOR_WALL, linewidths=1, zorder=1))
        n_labels = int(PIPE_HALF_LENGTH * self.unit / self.ruler_step) + 2  # one label per two ticks
        self.ruler_labels = [moves(ax.text(0, 0, "", fontsize=7, color=COLOR_LABEL, ha="center", va="center",
                                           clip_on=True, zorder=1)) for _ in range(n_labels)]

        self.legs = add(ax, LineCollection([], colors=COLOR_WHEEL, linewidths=2, zorder=4))
        self.wheels = [add(ax, Circle((0, 0), WHEEL_RADIUS * self.unit, facecolor="#9aa3ab",
                                                 edgecolor=COLOR_WHEEL, linewidth=1.5, zorder=5))
                       for _ in range(4)]
        self.spokes = add(ax, LineCollection([], colors=COLOR_WHEEL, linewidths=1, zorder=6))
        self.body = add(ax, Polygon(corners, facecolor=COLOR_BODY, edgecolor=COLOR_EDGE,
                                               linewidth=1.5, zorder=7))
        (self.arm,) = ax.plot([], [], color=COLOR_ARM, linewidth=6, solid_capstyle="round", zorder=8,
                              label="arm (true)")
        (self.pivot,) = ax.plot([0.0], [0.0], "o", color="white", markeredgecolor=COLOR_EDGE, markersize=5,
                                zorder=9)
        (self.com,) = ax.plot([], [], "o", color=COLOR_COM, markersize=7, zorder=9, label="arm CoM")
        # the ghost goes on top: the reference is often only millimetres off the crawler
        ghost: dict[str, Any] = {"color": COLOR_REFERENCE, "alpha": 0.85, "linestyle": "--", "zorder": 10}
        self.ghost_body = add(ax, Polygon(corners, fill=False, linewidth=1.5, **ghost))
        (self.ghost_arm,) = ax.plot([], [], linewidth=2, label="reference pose", **ghost)
        for line in (self.arm, self.pivot, self.com, self.ghost_arm):
            moves(line)

        # gravity and inclination, in axes coordinates (the corner is chosen per frame)
        on_axes: dict[str, Any] = {"transform": ax.transAxes, "zorder": 11}
        (self.gravity_shaft,) = ax.plot([], [], color="black", linewidth=1.5, **on_axes)
        (self.gravity_head,) = ax.plot([], [], "v", color="black", markersize=7, **on_axes)
        self.gravity_label = ax.text(0, 0, "g", fontsize=11, fontweight="bold", ha="center", va="bottom",
                                     **on_axes)
        self.inclination = ax.text(0, 0, "", fontsize=9, ha="center", va="top", **on_axes)
        for artist in (self.gravity_shaft, self.gravity_head, self.gravity_label, self.inclination):
            moves(artist)

    def _build_panel(self) -> None:
        fig = self.figure
        left = SCENE_FRACTION + 0.02
        fig.text(left, 0.965, "PipeRobot-v0", fontsize=10, fontweight="bold", va="top")
        fig.text(left, 0.915, f"scenario: {self.scenario.name}", fontsize=8, va="top", color=COLOR_LABEL)
        # the readout: names and units are static, only the numbers are redrawn
        top, size, spacing = 0.85, 8, 1.35
        readout: dict[str, Any] = {"fontsize": size, "family": "monospace", "va": "top", "linespacing": spacing}
        fig.text(left, top, "\n".join(name for name, _, _ in READOUT), **readout)
        fig.text(left + 0.17, top, "\n".join(unit for _, _, unit in READOUT), **readout)
        self.readout = self._moves(fig.text(left + 0.16, top, "", ha="right", **readout))
        below = top - len(READOUT) * size * spacing / 72 * DPI / HEIGHT_PX  # under the readout's last line
        self.ending = self._moves(fig.text(left, below, "", color=COLOR_SATURATED, **readout))
        fig.legend(handles=[self.arm, self.com, self.ghost_arm], loc="upper left", fontsize=8,
                   bbox_to_anchor=(left - 0.01, below - 0.035), frameon=False, handlelength=2.2)

        bars = fig.add_axes((left + 0.05, 0.07, 0.24, 0.14))
        bars.set_xlim(-1.0, 1.0)
        bars.set_ylim(-0.6, 1.6)
        bars.axvline(0.0, color="black", linewidth=0.8)
        bars.set_yticks([1.0, 0.0], ["F", "τ"], fontsize=8)
        bars.set_xticks([-1.0, 0.0, 1.0], ["-max", "0", "+max"], fontsize=7)
        bars.tick_params(length=2, pad=2)
        bars.set_title("applied torque / tau_max", fontsize=8, pad=3)
        self.torque_bars = [self._moves(bar) for bar in bars.barh([1.0, 0.0], [0.0, 0.0], height=0.7)]

    def draw(self, core: BatchCore, i: int) -> NDArray[np.uint8]:
        """Draw env ``i`` of ``core``; the frame as a (height, width, 3) uint8 array."""
        params, state, out = core.params[i], core.state[i], core.out[i]
        alpha = float(params[L.P_ALPHA])
        x, theta = float(state[L.X_POS]), float(state[L.X_TH])
        x_ref, theta_ref = float(out[L.O_REF]), float(out[L.O_REF + 1])
        pipe = PipeFrame(alpha)
        place = pipe.place
        self._update_pipe(pipe, x, alpha, params)
        self._update_crawler(pipe, x)

        arm_length = 2.0 * float(params[L.P_L_COM])
        tip = place(arm_length * math.sin(theta), arm_length * math.cos(theta))
        self.arm.set_data([0.0, tip[0]], [0.0, tip[1]])
        self.com.set_data([0.5 * tip[0]], [0.5 * tip[1]])
        offset = x_ref - x  # of the reference pose along the axis
        u = self.unit
        self.ghost_body.set_xy(place(offset + BODY_HALF_LENGTH * u * BOX_ALONG, BODY_HALF_HEIGHT * u * BOX_ACROSS))
        ghost_arm = place([offset, offset + arm_length * math.sin(theta_ref)], [0.0, arm_length * math.cos(theta_ref)])
        self.ghost_arm.set_data(ghost_arm[:, 0], ghost_arm[:, 1])
        self._update_panel(core, i, x, theta, x_ref, theta_ref)

        if self._background is None:
            self.canvas.draw()  # the static parts only: animated artists are left out
            self._background = self.canvas.copy_from_bbox(self.figure.bbox)
        else:
            self.canvas.restore_region(self._background)
        for artist in self._moving:
            self.figure.draw_artist(artist)
        frame = np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()
        if self.human:
            self._show(frame)
        return frame

    def _update_pipe(self, pipe: PipeFrame, x: float, alpha: float, params: NDArray[np.float64]) -> None:
        place, u = pipe.place, self.unit
        ends = PIPE_HALF_LENGTH * u * BOX_ALONG
        radius = PIPE_RADIUS * u
        self.pipe_inside.set_xy(place(ends, radius * BOX_ACROSS))
        for wall, side in zip(self.walls, (1.0, -1.0), strict=True):
            wall.set_xy(place(ends, side * (radius + WALL_THICKNESS * u * (BOX_ACROSS + 1.0) / 2.0)))

        # the ruler under the lower wall: a tick per step of x, a label per two steps
        step = self.ruler_step
        first_label = math.ceil((x - PIPE_HALF_LENGTH * u) / (2.0 * step))
        labelled = (first_label + np.arange(len(self.ruler_labels))) * 2.0 * step
        ticks = np.concatenate([labelled, labelled + step]) - x
        outer = -radius - WALL_THICKNESS * u
        # set_segments takes a (n, 2, 2) array, but its stubs ask for a sequence: one list() of views
        self.ruler.set_segments(list(np.stack([place(ticks, outer), place(ticks, outer - RULER_TICK * u)], axis=1)))
        rotation = math.degrees(alpha)
        label_positions = place(labelled - x, outer - 3.0 * RULER_TICK * u)
        shown = np.all(np.abs(label_positions) < 1.05 * VIEW_HALF_WIDTH * u, axis=1)  # skip the unseen
        for label, mark, at, visible in zip(self.ruler_labels, labelled, label_positions, shown, strict=True):
            label.set_visible(bool(visible))
            label.set_position(at)
            label.set_text(f"{round(mark, 6) + 0.0:g} m")  # + 0.0 turns -0.0 into 0.0
            label.set_rotation(rotation)

        # weld seams: the bumps are centred at phase + (k + 1/2) spacing (see kernel.external_wrench)
        seams = np.zeros((0, 2, 2))
        if params[L.D_SEAM_FORCE] > 0.0:
            spacing, phase = float(params[L.D_SEAM_SPACING]), float(params[L.D_SEAM_PHASE])
            reach = PIPE_HALF_LENGTH * u
            k = np.arange(math.ceil((x - reach - phase) / spacing - 0.5), math.floor((x + reach - phase) / spacing))
            along = phase + (k + 0.5) * spacing - x
            seams = np.concatenate([np.stack([place(along, side * radius),
                                              place(along, side * (radius - SEAM_HEIGHT * u))], axis=1)
                                    for side in (1.0, -1.0)])
        self.seams.set_segments(list(seams))

        # gravity in an upper corner the pipe leaves free: the left one when uphill is to the right
        corner = 0.09 if alpha >= 0.0 else 0.91
        self.gravity_shaft.set_data([corner, corner], [0.93, 0.83])
        self.gravity_head.set_data([corner], [0.83])
        self.gravity_label.set_position((corner, 0.935))
        self.inclination.set_position((corner + (0.04 if alpha >= 0.0 else -0.04), 0.80))
        self.inclination.set_text(f"α = {math.degrees(alpha):+.1f}°")

    def _update_crawler(self, pipe: PipeFrame, x: float) -> None:
        place, u = pipe.place, self.unit
        self.body.set_xy(place(BODY_HALF_LENGTH * u * BOX_ALONG, BODY_HALF_HEIGHT * u * BOX_ACROSS))
        wall_side = np.array([1.0, 1.0, -1.0, -1.0])  # two wheels on the upper wall, two on the lower
        axle_along = WHEEL_OFFSET * u * np.array([-1.0, 1.0, -1.0, 1.0])
        axles = place(axle_along, wall_side * (PIPE_RADIUS - WHEEL_RADIUS) * u)
        self.legs.set_segments(list(np.stack([place(axle_along, wall_side * BODY_HALF_HEIGHT * u), axles], axis=1)))
        for wheel, axle in zip(self.wheels, axles, strict=True):
            wheel.set_center(axle)
        # two crossed spokes per wheel; rolling without slip turns the two walls' wheels oppositely
        turn = (x / (WHEEL_RADIUS * u) * wall_side)[:, None] + np.array([0.0, 0.5 * math.pi])
        spoke = place(WHEEL_RADIUS * u * np.cos(turn), WHEEL_RADIUS * u * np.sin(turn))  # (wheel, spoke, 2)
        spokes = np.stack([axles[:, None] - spoke, axles[:, None] + spoke], axis=2).reshape(-1, 2, 2)
        self.spokes.set_segments(list(spokes))

    def _update_panel(self, core: BatchCore, i: int, x: float, theta: float, x_ref: float, theta_ref: float
                      ) -> None:
        time = core.state[i, L.X_TICK] * self.scenario.control_dt
        tau = core.out[i, L.O_TAU : L.O_TAU + 2]
        values = (time, x, x_ref, 1e3 * (x - x_ref), theta, theta_ref, theta - theta_ref, tau[0], tau[1])
        self.readout.set_text("\n".join(format(v, spec) for v, (_, spec, _) in zip(values, READOUT, strict=True)))
        self.ending.set_text(f"ended: {L.TERMINATION_REASONS[core.flags[i]]}" if core.flags[i] != L.OK else "")
        tau_max = core.params[i, L.A_TAU_MAX : L.A_TAU_MAX + 2]
        for bar, fraction in zip(self.torque_bars, tau / tau_max, strict=True):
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
        """Close the pyplot window, if one was opened; safe to call more than once."""
        if self._window is not None:
            import matplotlib.pyplot as plt

            plt.close(self._window)
            self._window = None
            self._window_image = None
