"""The classical controllers' batched shell: observers, integrators and adaptive gains per env,
the ladder's laws in the Numba control kernel, behind stable-baselines3's ``predict``. The
registry (``baselines.controllers``) builds one per rung; the MPC rungs use one as the host of
their observers.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

import numba
import numpy as np
from numpy.typing import NDArray

from baselines import layout as B
from baselines.gains import ControllerGains, default_gains, lqr_feedback
from baselines.kernel import Control, control_batch, control_batch_parallel, control_batch_rows
from pipe_robot_env import OBS
from pipe_robot_env.core import resolve_threads
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.scenario import Scenario

InvalidPolicy = Literal["raise", "hold"]
# observation fields the controllers read: a non-finite value in one of them is refused or held
_READ = {"measured position": OBS["q_measured"], "reference": OBS["ref"], "reference velocity": OBS["ref_vel"],
         "reference acceleration": OBS["ref_acc"]}


class ClassicalController:
    """A rung of the ladder for ``num_envs`` envs of one scenario.

    The control period is the scenario's control tick ``control_dt`` unless ``control_period``
    says otherwise: call it every tick (an env with ``decision_period=1``), as the paper does.
    ``on_invalid``: a non-finite measurement or
    reference raises ``ValueError`` (``"raise"``) or makes that env hold its last saturated
    torque without updating its state (``"hold"``). ``num_threads`` share a batch's envs among
    threads, with the same results bit for bit (default: ``pipe_robot_env.core.resolve_threads``).
    """

    def __init__(self, name: str, kind: int, scenario: Scenario | str | Path, num_envs: int = 1,
                 gains: ControllerGains | None = None, on_invalid: InvalidPolicy = "raise",
                 control_period: float | None = None, num_threads: int | None = None):
        if on_invalid not in ("raise", "hold"):
            raise ValueError(f"on_invalid must be 'raise' or 'hold', got {on_invalid!r}")
        if num_envs < 1:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        self.name = name
        self.kind = kind
        self.scenario = resolve_scenario(scenario)
        self.num_envs = num_envs
        self.gains = gains or default_gains(name)
        self.on_invalid = on_invalid
        self.dt = self.scenario.control_dt if control_period is None else float(control_period)
        if not self.dt > 0:
            raise ValueError(f"control_period must be > 0, got {control_period}")
        self.tau_max = np.array(self.scenario.actuators.tau_max)
        self._check_sampling()
        self.num_threads, self.parallel = resolve_threads(num_envs, num_threads)
        self.arrays = Control(kind, self._gain_row(), np.zeros((num_envs, B.C_SIZE)))
        """The arrays the control kernel reads and writes (``baselines.kernel.Control``), for
        kernels that fuse this controller with a plant; ``state`` is their read-only view."""
        self._actions = np.zeros((num_envs, 2))
        self._no_extra = np.zeros((num_envs, 2))
        self._all_valid = np.zeros(num_envs, dtype=bool)

    def _check_sampling(self) -> None:
        """The observers are integrated by explicit Euler at the control period: refuse gains
        too fast for it (named, with the bound) rather than let them diverge."""
        eps = self.gains.observer.eps
        if eps < 2.0 * self.dt:
            raise ValueError(f"observer.eps must be >= 2 control periods ({2 * self.dt:g} s) for the explicit "
                             f"Euler observer, got {eps:g}")
        if self.kind in (B.NTSMC_NDO, B.ANTSMC_NDO) and self.gains.ndo.gain * self.dt >= 0.5:
            raise ValueError(f"ndo.gain must be < 0.5 / control period ({0.5 / self.dt:g} 1/s), "
                             f"got {self.gains.ndo.gain:g}")

    def _gain_row(self) -> NDArray[np.float64]:
        gn, sc = self.gains, self.scenario
        g = np.zeros(B.G_SIZE)
        g[B.G_A1], g[B.G_A2], g[B.G_EPS], g[B.G_NDO] = gn.observer.a1, gn.observer.a2, gn.observer.eps, gn.ndo.gain
        sl = gn.sliding
        g[B.G_K1 : B.G_K1 + 2], g[B.G_K2 : B.G_K2 + 2] = sl.k1, sl.k2
        g[B.G_GAMMA], g[B.G_MU] = sl.gamma, sl.mu
        g[B.G_REACH : B.G_REACH + 2], g[B.G_PHI : B.G_PHI + 2] = sl.reaching, sl.phi
        g[B.G_SWITCH : B.G_SWITCH + 2] = sl.switching
        ad = gn.adaptive
        g[B.G_ETA], g[B.G_K_MIN], g[B.G_K_MAX] = ad.eta, ad.k_min, ad.k_max
        g[B.G_K_INIT : B.G_K_INIT + 2] = ad.k_init
        if self.kind == B.PID:
            g[B.G_KP : B.G_KP + 2], g[B.G_KI : B.G_KI + 2], g[B.G_KD : B.G_KD + 2] = gn.pid.kp, gn.pid.ki, gn.pid.kd
        elif self.kind == B.LQR:
            g[B.G_KI : B.G_KI + 2], g[B.G_KP : B.G_KP + 2], g[B.G_KD : B.G_KD + 2] = lqr_feedback(gn.lqr)
        else:
            g[B.G_KP : B.G_KP + 2], g[B.G_KD : B.G_KD + 2] = gn.ctc.kp, gn.ctc.kd
        robot = sc.nominal.robot
        g[B.G_M_BODY], g[B.G_M_ARM], g[B.G_INERTIA] = robot.m_body, robot.m_arm, robot.inertia_arm
        g[B.G_L_COM], g[B.G_GRAVITY] = robot.l_com, robot.gravity
        g[B.G_COULOMB : B.G_COULOMB + 2], g[B.G_VISCOUS : B.G_VISCOUS + 2] = sc.nominal.coulomb, sc.nominal.viscous
        g[B.G_V_EPS] = sc.nominal.v_eps
        g[B.G_TAU_MAX : B.G_TAU_MAX + 2] = self.tau_max
        g[B.G_DT] = self.dt
        g[B.G_K_SCALE : B.G_K_SCALE + 2] = 1.0  # x * 1.0 == x: the law's numbers are unchanged
        return g

    def reset(self, indices: NDArray[np.int64] | list[int] | None = None) -> None:
        """Start new episodes (all envs, or those in ``indices``): observers restart from the
        next measurement, integrators and adaptive gains from their initial values."""
        if indices is None:
            self.arrays.state[:] = 0.0
        else:
            self.arrays.state[np.asarray(indices, dtype=np.int64)] = 0.0

    def act(self, observations: NDArray[Any], extra: NDArray[Any] | None = None,
            gain_rows: NDArray[Any] | None = None) -> NDArray[np.float32]:
        """Normalized torques (N, 2) for a batch of observations (N, obs_dim); ``extra`` (N, 2) is
        a torque [N, N m] added to the law's before saturation (a residual agent's);
        ``gain_rows`` (N, G_SIZE) replace the shared gain row ``arrays.gains``, one per env (a
        gain-scheduling agent's)."""
        obs = np.asarray(observations, dtype=np.float64)
        if obs.ndim != 2 or obs.shape[0] != self.num_envs or obs.shape[1] < OBS["inclination"] + 1:
            raise ValueError(f"observations must have shape ({self.num_envs}, >= {OBS['inclination'] + 1}), "
                             f"got {obs.shape}")
        skip = self.invalid(obs)
        added = self._no_extra if extra is None else np.asarray(extra, dtype=np.float64).reshape(self.num_envs, 2)
        if gain_rows is not None:
            rows = np.ascontiguousarray(gain_rows, dtype=np.float64)
            if rows.shape != (self.num_envs, B.G_SIZE):
                raise ValueError(f"gain_rows must have shape ({self.num_envs}, {B.G_SIZE}), got {rows.shape}")
            control_batch_rows(self.arrays, rows, obs, skip, added, self._actions)
        elif self.parallel:
            numba.set_num_threads(self.num_threads)
            control_batch_parallel(self.arrays, obs, skip, added, self._actions)
        else:
            control_batch(self.arrays, obs, skip, added, self._actions)
        return self._actions.astype(np.float32)

    def invalid(self, obs: NDArray[np.float64]) -> NDArray[np.bool_]:
        """The envs whose observations (N, obs dim) hold a non-finite value the law reads: refused
        in one ``ValueError`` naming the field (``on_invalid="raise"``), else returned (N,), to hold
        their torque."""
        finite = np.isfinite(obs[:, : OBS["prev_action"]]).all(axis=1) & np.isfinite(obs[:, OBS["inclination"]])
        if finite.all():
            return self._all_valid
        bad = ~finite
        if self.on_invalid == "raise":
            i = int(np.flatnonzero(bad)[0])
            fields = [name for name, col in _READ.items() if not np.isfinite(obs[i, col : col + 2]).all()]
            fields += [] if np.isfinite(obs[i, OBS["inclination"]]) else ["inclination"]
            raise ValueError(f"{self.name}: non-finite {', '.join(fields) or 'observation'} for env {i}; "
                             f"use on_invalid='hold' to hold the last safe torque instead")
        return bad

    def predict(self, observation: NDArray[Any], state: Any = None, episode_start: NDArray[np.bool_] | None = None,
                deterministic: bool = True) -> tuple[NDArray[np.float32], None]:
        """stable-baselines3's policy protocol: ``episode_start[i]`` resets env i first."""
        obs = np.asarray(observation)
        single = obs.ndim == 1
        if single:
            obs = obs[None, :]
        if episode_start is not None:
            started = np.asarray(episode_start, dtype=bool).reshape(-1)
            if started.any():
                self.reset(np.flatnonzero(started))
        actions = self.act(obs)
        return (actions[0] if single else actions), None

    @property
    def has_disturbance_observer(self) -> bool:
        """Whether ``signals["d_hat"]`` is an estimate of the lumped disturbance (the NDO rungs)."""
        return self.kind in (B.NTSMC_NDO, B.ANTSMC_NDO)

    @property
    def state(self) -> NDArray[np.float64]:
        """The per-env state and signals (N, ``baselines.layout.C_SIZE``) as the last tick left
        them, laid out as the ``C_`` columns of ``baselines.layout``: a read-only view."""
        view = self.arrays.state.view()
        view.flags.writeable = False
        return view

    @property
    def signals(self) -> dict[str, NDArray[np.float64]]:
        """Internal signals per env (copies), each of shape (N, 2): estimates ``q_hat`` and
        ``v_hat``, disturbance estimate ``d_hat`` (zero without an NDO), sliding variable ``s``,
        adaptive gain ``k_hat``, unsaturated torque ``tau`` (with any residual added) and applied
        torque ``tau_s``."""
        c = self.arrays.state
        return {
            "q_hat": c[:, B.C_QH : B.C_QH + 2].copy(), "v_hat": c[:, B.C_VH : B.C_VH + 2].copy(),
            "d_hat": c[:, B.C_DH : B.C_DH + 2].copy(), "s": c[:, B.C_S : B.C_S + 2].copy(),
            "k_hat": c[:, B.C_KH : B.C_KH + 2].copy(), "tau": c[:, B.C_TAU : B.C_TAU + 2].copy(),
            "tau_s": c[:, B.C_TAU_S : B.C_TAU_S + 2].copy(),
        }
