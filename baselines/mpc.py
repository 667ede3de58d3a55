"""Nonlinear MPC on the nominal model: the ``mpc`` and ``mpc_ndo`` rungs.

Every ``solve_period`` the controller solves one QP per env, a real-time iteration (RTI) of
sequential quadratic programming: the previous solution, shifted by one step, is simulated
forward from the current estimate on the nominal model (RK4 with substeps of at most 2 ms),
linearized along the way with its exact Jacobians, condensed to the torques alone, and the
box-constrained QP in the torques is solved by DAQP, an exact active-set solver (the torque
limits are hard constraints). The first torque is held until the next solve, as the
prediction assumes.

The linearization and condensing run compiled (``baselines.rti``, Numba), several times faster
than CasADi's virtual machine evaluates the same computation as an expression graph with
algorithmic differentiation. That graph is :func:`build_qp_data` (on the symbolic model,
``pipe_robot_env.symbolic``), and the tests hold the compiled QP to it. DAQP is called through
its own package: CasADi's ``conic`` interface to the same solver spends most of a solve
converting the QP's arrays (``benchmarks/bench_mpc.py --solvers`` compares the two, and other
QP solvers, on recorded problems).

The cost, over the horizon: dt (e' Q e + w' R w) per step, e the error of position and
velocity from the previewed reference, w = (tau - tau_ff) / tau_max, tau_ff the nominal
inverse dynamics of the reference (less the disturbance estimate), so that tracking costs no
torque; closed by each joint's LQR cost-to-go as a double integrator (``baselines.gains.MpcGains``).

The reference preview: the env observes only the reference's value, velocity and
acceleration now; the controller extrapolates them over the horizon by Taylor's cubic, its
jerk the difference of the observed accelerations between ticks (zero at an episode's first
tick). It cannot see the scenario's reference function, whose draws are the episode's.

Velocities are not measured: the high-gain observer of the ladder (``baselines.observers``,
the same kernel) estimates them from the encoders and the torque applied; ``mpc_ndo`` runs the
ladder's disturbance observer too and takes its estimate d_hat as a known disturbance, held
over the horizon (offset-free MPC). ``mpc`` has no integral action: on a wrong model it keeps
an offset.

Where the rungs do not fit: the residual and gains envs' ``base=`` fuses a classical rung's
control law with the plant in one Numba kernel, tick by tick (``agents._kernel``); an MPC
solve calls CasADi's QP solver and cannot be inside it, so those envs refuse ``base=mpc``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numba
import numpy as np
from numpy.typing import NDArray

from baselines import layout as B
from baselines.classical import ClassicalController, InvalidPolicy
from baselines.gains import ControllerGains
from baselines.kernel import observe_batch
from baselines.rti import RtiModel, condensed_qps, condensed_qps_parallel
from pipe_robot_env import OBS
from pipe_robot_env.core import resolve_threads
from pipe_robot_env.params import as_float
from pipe_robot_env.scenario import Scenario

MAX_SUBSTEP = 2e-3
"""[s]: the longest RK4 substep of the prediction. The nominal friction's slope near zero
velocity over the arm's inertia is about 1100 1/s; RK4 is stable below 2.78 / 1100 s."""
_NX, _NU = 4, 2


def _casadi() -> Any:
    try:
        import casadi
    except ImportError:
        raise ImportError("the QP as a CasADi function needs CasADi: pip install 'pipe-robot-gym[control]'") from None
    return casadi


def _daqp() -> Any:
    try:
        import daqp
    except ImportError:
        raise ImportError("the mpc rungs need DAQP: pip install 'pipe-robot-gym[control]'") from None
    return daqp


def joint_cost_to_go(inertia: tuple[float, float], tau_max: NDArray[np.float64], position: tuple[float, float],
                     velocity: tuple[float, float], torque: tuple[float, float]) -> NDArray[np.float64]:
    """The 4 x 4 terminal weight on (x, theta, x_dot, theta_dot): per joint, the LQR value
    matrix of the double integrator qdd = (tau_max / inertia) u under q_p e^2 + q_v ed^2 + r u^2,
    in closed form: P = r / b^2 [[k1 k2, k1], [k1, k2]], k1 = b sqrt(q_p / r), k2 = sqrt(b^2 q_v / r + 2 k1)."""
    P = np.zeros((_NX, _NX))
    for j in range(2):
        b = tau_max[j] / inertia[j]
        r = torque[j]
        k1 = b * math.sqrt(position[j] / r)
        k2 = math.sqrt(b * b * velocity[j] / r + 2.0 * k1)
        scale = r / (b * b)
        P[j, j], P[j, j + 2] = scale * k1 * k2, scale * k1
        P[j + 2, j], P[j + 2, j + 2] = scale * k1, scale * k2
    return P


def solve_ticks(gains: ControllerGains, control_dt: float) -> int:
    """Control ticks between solves: ``gains.mpc.solve_period`` in whole control periods, at least one."""
    return max(1, round(gains.mpc.solve_period / control_dt))


def rti_model(scenario: Scenario, gains: ControllerGains, control_dt: float) -> RtiModel:
    """The RTI step's model, steps and weights for ``gains.mpc`` at the control period ``control_dt``."""
    mg = gains.mpc
    h = solve_ticks(gains, control_dt) * control_dt
    nominal = scenario.nominal
    robot = nominal.robot
    tau_max = np.array(scenario.actuators.tau_max, dtype=float)
    Q = h * np.diag(np.array([*mg.position, *mg.velocity], dtype=float))
    R = h * np.diag(np.array(mg.torque, dtype=float))
    inertia = (as_float(robot.total_mass), as_float(robot.inertia_pivot))
    Q_end = Q + joint_cost_to_go(inertia, tau_max, mg.position, mg.velocity, mg.torque)
    return RtiModel(robot=np.array([robot.m_body, robot.m_arm, robot.inertia_arm, robot.l_com, robot.gravity],
                                   dtype=float),
                    friction=np.array([*nominal.coulomb, *nominal.viscous, nominal.v_eps], dtype=float),
                    tau_max=tau_max, step=h, substeps=max(1, math.ceil(h / MAX_SUBSTEP - 1e-9)), Q=Q, R=R,
                    Q_end=Q_end)


def horizon_steps(gains: ControllerGains, control_dt: float) -> int:
    """The horizon's steps: ``gains.mpc.horizon`` in whole solve periods, at least one."""
    return max(1, round(gains.mpc.horizon / (solve_ticks(gains, control_dt) * control_dt)))


def build_qp_data(scenario: Scenario, gains: ControllerGains, control_dt: float) -> Any:
    """The condensed QP of one env's RTI step as a ``casadi.Function`` on the symbolic model
    ``qp_data(x0[4], plan[2, N], ref[8], inclination, disturbance[2]) -> (H[2N, 2N], g[2N], predicted[4, N])``:
    minimize 1/2 du' H du + g' du over the change du of the plan (``plan`` the normalized
    torques tau / tau_max of the N steps, ``ref`` the reference's position, velocity,
    acceleration and jerk pairs now). What ``baselines.rti.condensed_qp`` computes compiled."""
    ca = _casadi()
    from pipe_robot_env import symbolic

    model = rti_model(scenario, gains, control_dt)
    h, n, substeps, tau_max = model.step, horizon_steps(gains, control_dt), model.substeps, model.tau_max
    nominal = scenario.nominal
    robot = nominal.robot
    friction = {"coulomb": nominal.coulomb, "viscous": nominal.viscous, "v_eps": nominal.v_eps}
    step = symbolic.discrete_step(nominal, h, substeps)

    x, u, alpha, d = ca.SX.sym("x", _NX), ca.SX.sym("u", _NU), ca.SX.sym("alpha"), ca.SX.sym("d", 2)
    x_next = step(x, u * tau_max, alpha, d)
    lin = ca.Function("lin", [x, u, alpha, d], [x_next, ca.jacobian(x_next, x), ca.jacobian(x_next, u)])

    x0, plan, ref = ca.SX.sym("x0", _NX), ca.SX.sym("plan", _NU, n), ca.SX.sym("ref", 8)
    p = symbolic.RobotSymbols(robot.m_body, robot.m_arm, robot.inertia_arm, robot.l_com, robot.gravity, alpha)

    def preview(s: float) -> tuple[Any, Any, Any]:
        r0, v0, a0, j0 = ref[0:2], ref[2:4], ref[4:6], ref[6:8]
        return (r0 + v0 * s + a0 * (s * s / 2) + j0 * (s**3 / 6), v0 + a0 * s + j0 * (s * s / 2), a0 + j0 * s)

    def feedforward(s: float) -> Any:
        """The reference's nominal inverse dynamics at s ahead, over tau_max."""
        q_r, qd_r, qdd_r = preview(s)
        tau = (symbolic.mass_matrix(q_r, p) @ qdd_r + symbolic.coriolis_matrix(q_r, qd_r, p) @ qd_r
               + symbolic.gravity_vector(q_r, p) + symbolic.nominal_friction(qd_r, **friction) - d)
        return tau / tau_max

    Q, R, Q_end = model.Q, model.R, model.Q_end

    # the trajectory of the plan from x0 and its sensitivities: x_{k+1} = A_k x_k + B_k u_k
    As, Bs, Xs, errors = [], [], [], []
    xk = x0
    for k in range(n):
        xk, A, B = lin(xk, plan[:, k], alpha, d)
        As.append(A)
        Bs.append(B)
        Xs.append(xk)
        q_r, qd_r, _ = preview((k + 1) * h)
        errors.append(xk - ca.vertcat(q_r, qd_r))
    # condensing in O(N^2): W_k = Q_k + A_k' W_{k+1} A_k, H_ij = B_i' W_{i+1} G_{i+1,j} with
    # G_{k,j} = dx_k / du_j, and the gradient by the adjoint w_k = Q_k e_k + A_k' w_{k+1}
    Qs = [Q] * (n - 1) + [Q_end]
    W: list[Any] = [None] * (n + 1)
    w: list[Any] = [None] * (n + 1)
    W[n], w[n] = Qs[n - 1], Qs[n - 1] @ errors[n - 1]
    for k in range(n - 1, 0, -1):
        W[k] = Qs[k - 1] + As[k].T @ W[k + 1] @ As[k]
        w[k] = Qs[k - 1] @ errors[k - 1] + As[k].T @ w[k + 1]
    H = ca.SX.zeros(_NU * n, _NU * n)
    g = ca.SX.zeros(_NU * n)
    for j in range(n):
        G = Bs[j]  # G_{j+1, j}
        for i in range(j, n):
            if i > j:
                G = As[i] @ G  # G_{i+1, j}
            block = Bs[i].T @ W[i + 1] @ G if i > j else Bs[i].T @ W[i + 1] @ Bs[i] + R
            H[_NU * i : _NU * i + 2, _NU * j : _NU * j + 2] = block
            if i > j:
                H[_NU * j : _NU * j + 2, _NU * i : _NU * i + 2] = block.T
        g[_NU * j : _NU * j + 2] = Bs[j].T @ w[j + 1] + R @ (plan[:, j] - feedforward(j * h))
    return ca.Function("qp_data", [x0, plan, ref, alpha, d], [H, g, ca.horzcat(*Xs)])


class MpcController:
    """Nonlinear MPC for ``num_envs`` envs of one scenario, behind stable-baselines3's ``predict``.

    Call it every control tick (an env with ``decision_period=1``): it observes every tick and
    solves every ``gains.mpc.solve_period``. ``on_invalid``, ``control_period`` and
    ``num_threads`` as for ``ClassicalController`` (threads share the envs' solves).
    """

    def __init__(self, name: str, scenario: Scenario | str | Path, num_envs: int = 1,
                 gains: ControllerGains | None = None, on_invalid: InvalidPolicy = "raise",
                 control_period: float | None = None, num_threads: int | None = None, *, use_ndo: bool = False):
        # the ladder's observers come with a host rung: its gain row, its checks of the arguments
        # and of the observers' sampling, without its control law
        host = ClassicalController(name, B.NTSMC_NDO if use_ndo else B.NTSMC, scenario, num_envs, gains, on_invalid,
                                   control_period)
        self.name, self.scenario, self.num_envs, self.gains = name, host.scenario, num_envs, host.gains
        self.on_invalid, self.dt, self.use_ndo = on_invalid, host.dt, use_ndo
        if self.gains.mpc.solve_period < self.dt * (1 - 1e-9):
            raise ValueError(f"mpc.solve_period must be >= the control period ({self.dt:g} s), "
                             f"got {self.gains.mpc.solve_period:g}")
        self._observer_gains = host.arrays.gains
        self._observer = np.zeros((num_envs, B.C_SIZE))
        self.tau_max = np.array(self.scenario.actuators.tau_max, dtype=float)
        self.period_ticks = solve_ticks(self.gains, self.dt)
        self.horizon_steps = horizon_steps(self.gains, self.dt)
        self._model = rti_model(self.scenario, self.gains, self.dt)
        self._daqp = _daqp()
        self._no_rows = np.zeros((0, _NU * self.horizon_steps))  # the QP has bounds only
        self.num_threads, self.parallel = resolve_threads(num_envs, num_threads)
        self._plan = np.zeros((num_envs, _NU, self.horizon_steps))
        self._ticks = np.zeros(num_envs, dtype=np.int64)  # since the episode's start
        self._applied = np.zeros((num_envs, 2))  # the saturated torque of the last tick [N, N m]
        self._command = np.zeros((num_envs, 2))  # the QP's torque before the clip to the limits
        self._last_acc = np.zeros((num_envs, 2))
        self._estimates: dict[str, NDArray[np.float64]] = {"q_hat": np.zeros((num_envs, 2)),
                                                           "v_hat": np.zeros((num_envs, 2)),
                                                           "d_hat": np.zeros((num_envs, 2))}

    @property
    def has_disturbance_observer(self) -> bool:
        return self.use_ndo

    def reset(self, indices: NDArray[np.int64] | list[int] | None = None) -> None:
        """Start new episodes (all envs, or those in ``indices``): observers from the next
        measurement, the first solve linearized about zero torque."""
        rows = slice(None) if indices is None else np.asarray(indices, dtype=np.int64)
        self._observer[rows] = 0.0
        self._ticks[rows] = 0
        self._plan[rows] = 0.0
        self._applied[rows] = 0.0
        self._command[rows] = 0.0

    def predict(self, observation: NDArray[Any], state: Any = None, episode_start: NDArray[np.bool_] | None = None,
                deterministic: bool = True) -> tuple[NDArray[np.float32], None]:
        """stable-baselines3's policy protocol: ``episode_start[i]`` resets env i first."""
        obs = np.asarray(observation, dtype=np.float64)
        single = obs.ndim == 1
        if single:
            obs = obs[None, :]
        if episode_start is not None:
            started = np.flatnonzero(np.asarray(episode_start, dtype=bool).reshape(-1))
            if started.size:
                self.reset(started)
        actions = self.act(obs)
        return (actions[0] if single else actions), None

    def act(self, obs: NDArray[np.float64]) -> NDArray[np.float32]:
        """Normalized torques (N, 2) for a batch of observations (N, obs_dim)."""
        if obs.ndim != 2 or obs.shape[0] != self.num_envs or obs.shape[1] < OBS["inclination"] + 1:
            raise ValueError(f"observations must have shape ({self.num_envs}, >= {OBS['inclination'] + 1}), "
                             f"got {obs.shape}")
        read = obs[:, : OBS["prev_action"]]
        valid = np.isfinite(read).all(axis=1) & np.isfinite(obs[:, OBS["inclination"]])
        if not valid.all():
            if self.on_invalid == "raise":
                raise ValueError(f"{self.name}: non-finite observation for env {int(np.flatnonzero(~valid)[0])}; "
                                 f"use on_invalid='hold' to hold the last safe torque instead")
            obs = obs.copy()
            obs[~valid] = 0.0  # placeholders: these envs hold their torque and state below
        held = ~valid
        q_meas = obs[:, OBS["q_measured"] : OBS["q_measured"] + 2]
        alpha = obs[:, OBS["inclination"]]
        ref = obs[:, OBS["ref"] : OBS["ref"] + 2]
        ref_vel = obs[:, OBS["ref_vel"] : OBS["ref_vel"] + 2]
        ref_acc = obs[:, OBS["ref_acc"] : OBS["ref_acc"] + 2]
        # the observers see only the envs with a valid measurement; the others hold their state
        c = self._observer[valid] if held.any() else self._observer
        observe_batch(self._observer_gains, c, np.ascontiguousarray(q_meas[valid]), self._applied[valid],
                      np.ascontiguousarray(alpha[valid]), self.use_ndo)
        if held.any():
            self._observer[valid] = c
        state = self._observer
        estimates = {"q_hat": state[:, B.C_QH : B.C_QH + 2].copy(), "v_hat": state[:, B.C_VH : B.C_VH + 2].copy(),
                     "d_hat": state[:, B.C_DH : B.C_DH + 2].copy()}
        jerk = np.where((self._ticks > 0)[:, None], (ref_acc - self._last_acc) / self.dt, 0.0)
        due = valid & (self._ticks % self.period_ticks == 0)
        if due.any():
            self._solve(np.flatnonzero(due), estimates, np.hstack([ref, ref_vel, ref_acc, jerk]), alpha,
                        first=self._ticks == 0)
        self._last_acc = np.where(valid[:, None], ref_acc, self._last_acc)
        self._ticks += valid
        self._command = np.where(valid[:, None], self._plan[:, :, 0] * self.tau_max, self._command)
        self._applied = np.clip(self._command, -self.tau_max, self.tau_max)  # the solver's rounding
        self._estimates = estimates
        return (self._applied / self.tau_max).astype(np.float32)

    def _solve(self, rows: NDArray[np.int64], estimates: dict[str, NDArray[np.float64]], ref: NDArray[np.float64],
               alpha: NDArray[np.float64], first: NDArray[np.bool_]) -> None:
        """One RTI for each env in ``rows``, from its plan shifted by a step (zero at an episode's start)."""
        x0 = np.hstack([estimates["q_hat"], estimates["v_hat"]])
        d_hat = estimates["d_hat"]  # zero without the disturbance observer
        shifted = np.concatenate([self._plan[:, :, 1:], self._plan[:, :, -1:]], axis=2)
        shifted[first] = 0.0
        m, n = rows.size, self.horizon_steps
        H, g, predicted = np.empty((m, _NU * n, _NU * n)), np.empty((m, _NU * n)), np.empty((m, _NX, n))
        if self.parallel:
            numba.set_num_threads(self.num_threads)
        build = condensed_qps_parallel if self.parallel else condensed_qps
        build(self._model, x0[rows], shifted[rows], ref[rows], alpha[rows], d_hat[rows], H, g, predicted)
        flat = shifted[rows].transpose(0, 2, 1).reshape(m, _NU * n)  # du[2k + j] moves plan[j, k]
        step, ok = np.zeros_like(flat), np.ones(m, dtype=bool)
        for k in range(m):
            du, _, exitflag, _ = self._daqp.solve(H[k], g[k], self._no_rows, 1.0 - flat[k], -1.0 - flat[k])
            step[k], ok[k] = du, exitflag >= 1 and np.isfinite(du).all()
        new = (flat + step).reshape(m, n, _NU).transpose(0, 2, 1)
        # a failed QP (none in the tests) keeps the shifted plan rather than emit NaN; the plan is
        # the QP's solution unclipped, so ``signals["tau"]`` shows whether it kept the limits
        self._plan[rows] = np.where(ok[:, None, None], new, shifted[rows])

    @property
    def signals(self) -> dict[str, NDArray[np.float64]]:
        """As ``ClassicalController.signals``: ``q_hat``, ``v_hat``, ``d_hat`` (zero for ``mpc``),
        ``tau`` (the QP's torque), ``tau_s`` (applied); ``s`` and ``k_hat`` are zero (no surface)."""
        zeros = np.zeros((self.num_envs, 2))
        return {"q_hat": self._estimates["q_hat"].copy(), "v_hat": self._estimates["v_hat"].copy(),
                "d_hat": self._estimates["d_hat"].copy(), "s": zeros, "k_hat": zeros.copy(),
                "tau": self._command.copy(), "tau_s": self._applied.copy()}
