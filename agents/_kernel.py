"""A learned agent's side of the control tick, and the learned envs' steps built on it.

An agent's side of a tick (``agent_tick``: its state estimator, the low-pass of the torque it
adds, its base controller acting with the gains it scales) and of a decision (``decide``, and
``agent_entries`` for what it observes) run on one :class:`Agent` record, the same functions in
training and in evaluation: the residual and gain-scheduling envs interleave them with the plant
in one Numba call per step (``residual_env``, ``gains_env``), and ``LearnedController`` calls them
once a tick on ``PipeRobot-v0`` (``agent_ticks``, ``agent_observations``), with the policy's
decision between.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numba
import numpy as np
from numpy.typing import NDArray

from agents import layout as A
from agents.layout import N_ESTIMATE, N_FEATURES, N_GAIN_ACTIONS
from baselines import layout as B
from baselines.kernel import control_env, observe_tick
from pipe_robot_env import layout as L
from pipe_robot_env.kernel import advance_env, key_caches_on_sources

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")
_jit_parallel = numba.njit(cache=True, nogil=True, error_model="numpy", parallel=True)

CHATTER_PRIOR_PER_TICK = 0.0045
"""The prior of the base controller's own torque variation per tick (each joint / tau_max,
summed): antsmc_ndo's median chattering on the randomized preset, 4.5 per second at 1 kHz."""
CHATTER_PRIOR_TICKS = 100
"""Ticks the prior counts for in the running estimate of that variation (0.1 s)."""
N_CHATTER_RATE = 1
"""Entries the base controller's running chattering rate adds last, with the chattering ratio."""

ESTIMATE_VELOCITY_SCALE_X, ESTIMATE_VELOCITY_SCALE_THETA = 0.1, 0.5
"""Scales [m/s, rad/s] of the estimated velocity errors in the observation."""
_FLOAT32_MAX = float(np.finfo(np.float32).max)  # beyond, the float32 observation would be inf


class Agent(NamedTuple):
    """A learned agent's own arrays for N envs, beside its base controller's (``Control``): what
    its side of the tick reads and writes, in training and in evaluation alike."""

    scale: float
    """A residual agent's torque at |a| = 1, as a fraction of tau_max (0 for a gains agent)."""
    keep: float
    """The added torque's low-pass decay per tick and stage, exp(-2 pi f_c dt); 0: no filter."""
    stages: int
    """First-order low-pass stages in cascade, 1 or 2 (the filter's order)."""
    boundary_layer_range: float
    """The multiplier on the base controller's boundary layers at |a| = 1 of a residual action's
    last two entries; 0: the action is the residual alone."""
    boundary_layer_hold: int
    """Decisions each boundary-layer choice holds: the exponents act at the episode's decisions
    0, hold, 2 hold, ... and are ignored in between."""
    gain_range: float
    """A gains agent's multiplier at a = 1 (its inverse at a = -1); 0: a residual agent."""
    estimator_discount: float
    """The alpha-beta state estimator's discount per tick, exp(-2 pi f dt); 0: none."""
    dt: float
    """The control tick [s]."""
    observer_gains: NDArray[np.float64]
    """(G_SIZE,): the gain row of the observer estimator (``observer_tick``); (0,): none."""
    observing: bool
    """Whether the observer estimator runs (``observer_gains`` not empty), a flag so that a tick
    need not take the array out of the record."""
    chattering_rate: bool
    """Whether the agent observes its base controller's running chattering rate (``chatter_rate``)."""
    state: NDArray[np.float64]
    """(N, AG_SIZE): each env's state (``agents.layout``'s ``AG_`` columns): the torque a residual
    agent holds, the low-pass filter's, the base controller's own torque variation summed since
    the episode's start (each joint / the tau_max of its gains) and its own torque at the last
    tick, and the state estimators'."""
    rows: NDArray[np.float64]
    """(N, G_SIZE): each env's gain row, the base controller's with the agent's multipliers (a
    gains agent's, or a residual agent's boundary layers); unused otherwise."""
    multipliers: NDArray[np.float64]
    """(N, N_GAIN_ACTIONS): a gains agent's multipliers in effect, in its action's order."""
    seen: NDArray[np.float64]
    """(N, plant obs dim): scratch, the plant's observation as the base controller reads it."""


@_jit
def alpha_beta(estimate, obs, discount, dt, out):  # type: ignore[no-untyped-def]
    """One tick of the state estimator ``estimate`` on the plant observation ``obs`` (read as
    float32, as through the env's observation space), into ``out``'s estimated state
    (``A.EST_Q``, ``A.EST_V``); ``out`` may be ``estimate`` itself, whose entries of a joint are
    read before they are written. A critically damped alpha-beta filter (alpha = 1 - discount^2,
    beta = (1 - discount)^2) whose prediction follows the reference's acceleration; it starts at
    the first measurement, at rest."""
    alpha, beta = 1.0 - discount * discount, (1.0 - discount) * (1.0 - discount)
    for j in range(2):
        measured = float(np.float32(obs[L.OBS_Q_MEASURED + j]))
        if estimate[A.EST_STARTED] == 0.0:
            out[A.EST_Q + j], out[A.EST_V + j] = measured, 0.0
            continue
        acc = float(np.float32(obs[L.OBS_REF_ACC + j]))
        position = estimate[A.EST_Q + j] + dt * estimate[A.EST_V + j] + 0.5 * dt * dt * acc
        innovation = measured - position
        out[A.EST_Q + j] = position + alpha * innovation
        out[A.EST_V + j] = estimate[A.EST_V + j] + dt * acc + beta / dt * innovation


@_jit
def _estimate_entries(state, obs, features):  # type: ignore[no-untyped-def]
    """The estimator's entries of the agent's observation (``N_ESTIMATE``) from its estimated
    ``state`` (``A.EST_Q``, ``A.EST_V``): the estimated tracking errors, scaled as the plant's,
    and velocity errors / (ESTIMATE_VELOCITY_SCALE_X, _THETA), against the reference in ``obs``."""
    for j in range(2):
        scale = L.OBS_ERROR_SCALE_X if j == 0 else L.OBS_ERROR_SCALE_THETA
        velocity_scale = ESTIMATE_VELOCITY_SCALE_X if j == 0 else ESTIMATE_VELOCITY_SCALE_THETA
        features[A.ESTIMATE_ERROR + j] = (state[A.EST_Q + j] - float(np.float32(obs[L.OBS_REF + j]))) / scale
        features[A.ESTIMATE_VELOCITY_ERROR + j] = ((state[A.EST_V + j] - float(np.float32(obs[L.OBS_REF_VEL + j])))
                                                   / velocity_scale)


@_jit
def estimate_features(estimate, obs, discount, dt, features):  # type: ignore[no-untyped-def]
    """The estimator's entries of the agent's observation after a tick on ``obs``, as
    ``alpha_beta`` computes it, leaving ``estimate`` as it was."""
    state = np.empty(A.EST_SIZE)
    alpha_beta(estimate, obs, discount, dt, state)
    _estimate_entries(state, obs, features)


@_jit
def estimate_tick(estimate, obs, discount, dt):  # type: ignore[no-untyped-def]
    """Advance the estimator ``estimate`` (its state row) by one tick on ``obs``."""
    alpha_beta(estimate, obs, discount, dt, estimate)
    estimate[A.EST_STARTED] = 1.0


@_jit
def observer_tick(g, row, obs, c):  # type: ignore[no-untyped-def]
    """One tick of the observer estimator: the base controller's pair of observers (high-gain
    and disturbance) with the gain row ``g``, on its own state ``row``, fed the measurement in
    ``obs`` (read as float32) and the torque the base controller's row ``c`` applied last."""
    y_x, y_th = float(np.float32(obs[L.OBS_Q_MEASURED])), float(np.float32(obs[L.OBS_Q_MEASURED + 1]))
    observe_tick(g, row, y_x, y_th, c[B.C_TAU_S], c[B.C_TAU_S + 1], float(np.float32(obs[L.OBS_INCLINATION])), True)


@_jit
def _observer_entries(row, obs, features):  # type: ignore[no-untyped-def]
    """The observer estimator's entries of the agent's observation, as ``_estimate_entries``."""
    state = np.empty(A.EST_SIZE)
    for j in range(2):
        state[A.EST_Q + j], state[A.EST_V + j] = row[B.C_QH + j], row[B.C_VH + j]
    _estimate_entries(state, obs, features)


@_jit
def observer_features(g, row, obs, c, features):  # type: ignore[no-untyped-def]
    """The observer estimator's entries after a tick on ``obs``, leaving ``row`` as it was."""
    peek = row.copy()
    observer_tick(g, peek, obs, c)
    _observer_entries(peek, obs, features)


@_jit
def features_env(g, c, plant_obs, features):  # type: ignore[no-untyped-def]
    """The base controller's signals as the residual observation shows them (``BASE_FEATURES``),
    from its state row ``c`` and the plant observation of the same env, into ``features``; all
    zero before its first tick. The reference is read as float32, as the env's observation
    gives it. False if a feature is non-finite or beyond float32."""
    if c[B.C_STARTED] == 0.0:
        features[:] = 0.0
        return True
    ok = True
    for j in range(2):
        ref = float(np.float32(plant_obs[L.OBS_REF + j]))
        scale = L.OBS_ERROR_SCALE_X if j == 0 else L.OBS_ERROR_SCALE_THETA
        features[A.FEAT_ERROR + j] = (c[B.C_QH + j] - ref) / scale
        features[A.FEAT_SLIDING + j] = c[B.C_S + j] / g[B.G_PHI + j]
        features[A.FEAT_D_HAT + j] = c[B.C_DH + j] / g[B.G_TAU_MAX + j]
        features[A.FEAT_K_HAT + j] = c[B.C_KH + j] / max(g[B.G_K_MAX], 1e-9)
        features[A.FEAT_TAU_BASE + j] = (c[B.C_TAU + j] - c[B.C_EXTRA + j]) / g[B.G_TAU_MAX + j]
    for k in range(N_FEATURES):
        ok = ok and abs(features[k]) <= _FLOAT32_MAX
    return ok


@_jit
def own_chatter_tick(g, c, s):  # type: ignore[no-untyped-def]
    """Add the base controller's own torque variation at this tick (its state row ``c``, each
    joint / the tau_max of its gains ``g``) to the agent's state row ``s`` (``A.AG_VARIATION``;
    ``A.AG_OWN_TAU`` holds its own torque of the last tick). The gains' tau_max, not the plant's:
    a deployed agent knows only it."""
    own_x, own_th = c[B.C_TAU] - c[B.C_EXTRA], c[B.C_TAU + 1] - c[B.C_EXTRA + 1]
    s[A.AG_VARIATION] += (abs(own_x - s[A.AG_OWN_TAU]) / g[B.G_TAU_MAX]
                          + abs(own_th - s[A.AG_OWN_TAU + 1]) / g[B.G_TAU_MAX + 1])
    s[A.AG_OWN_TAU], s[A.AG_OWN_TAU + 1] = own_x, own_th


@_jit
def chatter_rate(own_variation, ticks):  # type: ignore[no-untyped-def]
    """The observation's chattering entry: the base controller's own torque variation per tick
    over the episode's ``ticks`` so far (``own_variation`` summed), with the prior's
    ``CHATTER_PRIOR_TICKS`` ticks at ``CHATTER_PRIOR_PER_TICK``, / CHATTER_PRIOR_PER_TICK: about 1
    in a typical episode, less where the encoders are quiet."""
    return ((own_variation + CHATTER_PRIOR_PER_TICK * CHATTER_PRIOR_TICKS)
            / ((ticks + CHATTER_PRIOR_TICKS) * CHATTER_PRIOR_PER_TICK))


@_jit
def scale_boundary_layers(base, a, boundary_layer_range, row):  # type: ignore[no-untyped-def]
    """``row``'s boundary layers = the gain row ``base``'s times ``boundary_layer_range ** a``
    (a: one exponent a joint); its other entries are left as they are."""
    for j in range(2):
        row[B.G_PHI + j] = base[B.G_PHI + j] * boundary_layer_range ** a[j]


@_jit
def scale_gains(base, a, gain_range, row, multipliers):  # type: ignore[no-untyped-def]
    """``row`` = the gain row ``base`` with the multipliers ``gain_range ** a`` (written to
    ``multipliers``) on the reaching rates, boundary layers and switching gains."""
    row[:] = base
    for k in range(N_GAIN_ACTIONS):
        multipliers[k] = gain_range ** a[k]
    for j in range(2):
        row[B.G_REACH + j] = base[B.G_REACH + j] * multipliers[A.GA_REACHING + j]
        row[B.G_PHI + j] = base[B.G_PHI + j] * multipliers[A.GA_PHI + j]
        row[B.G_K_SCALE + j] = base[B.G_K_SCALE + j] * multipliers[A.GA_SWITCHING + j]


@_jit
def decide(agent, control, i, a, decision):  # type: ignore[no-untyped-def]
    """Env i's agent takes the action ``a`` (in [-1, 1]) at its episode's ``decision``-th
    decision (from 0), held until the next. A gains agent's ``a`` (N_GAIN_ACTIONS,) sets the
    multipliers ``gain_range ** a`` on the base controller's reaching rates, boundary layers and
    switching gains (``G_K_SCALE``: k_hat in the law, not its adaptation); a zero action gives
    multipliers of exactly 1, so the base controller's numbers. A residual agent's a[RA_TORQUE]
    is a torque ``a * scale * tau_max`` (the tau_max the base controller knows), and with
    ``boundary_layer_range`` a[RA_BOUNDARY_LAYER] sets the base controller's boundary layers to
    ``boundary_layer_range ** a`` times its own at every ``boundary_layer_hold``-th decision."""
    g = control.gains
    if agent.gain_range > 0.0:
        scale_gains(g, a, agent.gain_range, agent.rows[i], agent.multipliers[i])
        return
    for j in range(2):
        agent.state[i, A.AG_TORQUE + j] = a[A.RA_TORQUE + j] * agent.scale * g[B.G_TAU_MAX + j]
    if agent.boundary_layer_range > 0.0 and decision % agent.boundary_layer_hold == 0:
        scale_boundary_layers(g, a[A.RA_BOUNDARY_LAYER :], agent.boundary_layer_range, agent.rows[i])


@_jit
def scales_gains(agent):  # type: ignore[no-untyped-def]
    """Whether the agent's base controller acts with each env's own gain row (``Agent.rows``)
    rather than the shared one."""
    return agent.gain_range > 0.0 or agent.boundary_layer_range > 0.0


@_jit
def agent_tick(agent, kind, g, c, seen, s, o):  # type: ignore[no-untyped-def]
    """One control tick of an env's agent on the plant's newest observation ``o``: its state
    estimator follows it, the held torque passes the low-pass filter, and the base controller
    (its rung ``kind``, gain row ``g`` and state row ``c``) acts with the filtered torque added
    before saturation. Returns the action for the plant, the saturated torque / tau_max.

    The env's rows (``g``, ``c``, ``seen`` and the agent's state row ``s``) come as arrays, not
    as records: an array taken out of a record, or a row out of a batch, is reference-counted
    in and out, atomically, which over a batch's ticks would cost more than the tick's own
    arithmetic; the callers take them once a decision (training) or once a batch (evaluation).

    The base controller reads the observation rounded to float32 (into ``seen``), and the action
    is rounded to float32, as through ``PipeRobot-v0``'s spaces: inside an env on the plant's
    float64 observation, the numbers are those of a controller driving the plain env. A
    non-finite action leaves the running chattering as it was.
    """
    for k in range(o.shape[0]):
        seen[k] = np.float32(o[k])
    if agent.estimator_discount > 0.0:
        estimate_tick(s[A.AG_ESTIMATE : A.AG_ESTIMATE + A.EST_SIZE], o, agent.estimator_discount, agent.dt)
    elif agent.observing:  # on the torque of the tick before
        observer_tick(agent.observer_gains, s[A.AG_OBSERVER : A.AG_OBSERVER + B.C_SIZE], o, c)
    # the added torque follows the held one through ``stages`` first-order low-pass stages in
    # cascade: with keep = 0 it is the held torque itself
    keep = agent.keep
    drive_x, drive_th = s[A.AG_TORQUE], s[A.AG_TORQUE + 1]
    if agent.stages == 2:
        s[A.AG_FIRST_STAGE] = keep * s[A.AG_FIRST_STAGE] + (1.0 - keep) * drive_x
        s[A.AG_FIRST_STAGE + 1] = keep * s[A.AG_FIRST_STAGE + 1] + (1.0 - keep) * drive_th
        drive_x, drive_th = s[A.AG_FIRST_STAGE], s[A.AG_FIRST_STAGE + 1]
    s[A.AG_ADDED] = keep * s[A.AG_ADDED] + (1.0 - keep) * drive_x
    s[A.AG_ADDED + 1] = keep * s[A.AG_ADDED + 1] + (1.0 - keep) * drive_th
    a_x, a_th = control_env(kind, g, c, seen, s[A.AG_ADDED], s[A.AG_ADDED + 1])
    a_x, a_th = float(np.float32(a_x)), float(np.float32(a_th))
    if np.isfinite(a_x) and np.isfinite(a_th):
        own_chatter_tick(g, c, s)
    return a_x, a_th


@_jit
def agent_entries(agent, control, i, plant_obs, ticks, entries):  # type: ignore[no-untyped-def]
    """Env i's entries of the agent's observation after the plant's ``plant_obs``, into
    ``entries``: the base controller's features (``BASE_FEATURES``), then the state estimator's
    when it runs (as its next tick, on this observation, will leave it), then the base
    controller's running chattering rate over the episode's ``ticks`` so far when observed. A
    block that is non-finite or beyond float32 keeps its last entries; False if one does."""
    ok = True
    features = np.empty(N_FEATURES)
    if features_env(control.gains, control.state[i], plant_obs, features):
        entries[:N_FEATURES] = features
    else:
        ok = False
    start = N_FEATURES
    if agent.estimator_discount > 0.0 or agent.observing:
        estimated = np.empty(N_ESTIMATE)
        s = agent.state[i]
        if agent.observing:
            observer_features(agent.observer_gains, s[A.AG_OBSERVER : A.AG_OBSERVER + B.C_SIZE], plant_obs,
                              control.state[i], estimated)
        else:
            estimate_features(s[A.AG_ESTIMATE : A.AG_ESTIMATE + A.EST_SIZE], plant_obs, agent.estimator_discount,
                              agent.dt, estimated)
        if np.isfinite(estimated).all() and np.abs(estimated).max() <= _FLOAT32_MAX:
            entries[start : start + N_ESTIMATE] = estimated
        else:
            ok = False
        start += N_ESTIMATE
    if agent.chattering_rate:
        rate = chatter_rate(agent.state[i, A.AG_VARIATION], ticks)
        if rate <= _FLOAT32_MAX:
            entries[start] = rate
        else:
            ok = False
    return ok


def reset_agent(agent: Agent, rows: Any, base_gains: NDArray[np.float64]) -> None:
    """Start new episodes for the envs ``rows`` (indices or a slice) of ``agent``: nothing held
    or added, the estimators restart from the next measurement, the gain rows are the base
    controller's ``base_gains``."""
    agent.state[rows] = 0.0
    agent.rows[rows] = base_gains
    agent.multipliers[rows] = 1.0


# Evaluation: ``LearnedController`` on PipeRobot-v0 runs the agent's side alone, one call a tick.


@_jit
def agent_observations(agent, control, plant_obs, ticks, deciding, entries, ok):  # type: ignore[no-untyped-def]
    """``agent_entries`` of the deciding envs: ``plant_obs`` (N, plant obs dim), ``ticks`` (N,)
    their episodes' ticks so far, ``entries`` (N, entries), ``ok`` (N,) whether they kept finite."""
    for i in range(plant_obs.shape[0]):
        if deciding[i]:
            ok[i] = agent_entries(agent, control, i, plant_obs[i], ticks[i], entries[i])


@_jit
def agent_ticks(agent, control, plant_obs, held, decisions, deciding, actions):  # type: ignore[no-untyped-def]
    """One tick of every env's agent: the deciding envs take their new action ``held[i]`` first
    (``decide``, at their episode's decision ``decisions[i]``), then each env's tick
    (``agent_tick``) on ``plant_obs`` (N, plant obs dim) puts its action into ``actions`` (N, 2)."""
    kind, scaled, gains, rows, states = control.kind, scales_gains(agent), control.gains, agent.rows, control.state
    seen, agent_states = agent.seen, agent.state
    for i in range(plant_obs.shape[0]):
        if deciding[i]:
            decide(agent, control, i, held[i], decisions[i])
        g = rows[i] if scaled else gains
        actions[i, 0], actions[i, 1] = agent_tick(agent, kind, g, states[i], seen[i], agent_states[i], plant_obs[i])


@_jit_parallel
def agent_ticks_parallel(agent, control, plant_obs, held, decisions, deciding, actions):  # type: ignore[no-untyped-def]
    """``agent_ticks`` with the envs shared among Numba's threads."""
    kind, scaled, gains, rows, states = control.kind, scales_gains(agent), control.gains, agent.rows, control.state
    seen, agent_states = agent.seen, agent.state
    for i in numba.prange(plant_obs.shape[0]):
        if deciding[i]:
            decide(agent, control, i, held[i], decisions[i])
        g = rows[i] if scaled else gains
        actions[i, 0], actions[i, 1] = agent_tick(agent, kind, g, states[i], seen[i], agent_states[i], plant_obs[i])


# Training: the residual and gain-scheduling envs step the agent's side and the plant together.
# Their records sit beside the ``Agent``, not around it: Numba's parallel loops take no record
# nested in another.


class Residual(NamedTuple):
    """The residual env's arrays beside the plant's, the base controller's and its agent's: what
    its reward and observation need."""

    variation_weight: float
    """Weight of the residual torque's total variation per tick / tau_max in the smoothness term."""
    chattering_ratio_weight: float
    """Weight of the decision's chattering ratio in the smoothness term (``residual_env``); > 0
    also puts the base controller's running chattering rate in the observation."""
    previous: NDArray[np.float64]
    """(N, 2): the previous residual torque action (the smoothness reward's reference)."""
    base_rate: NDArray[np.float64]
    """(N,): the applied torque's variation per tick (each joint / tau_max) over the episode
    with the base controller alone (``base_alone_rate``): the chattering ratio's denominator."""
    obs: NDArray[np.float64]
    """(N, plant obs dim + N_FEATURES, + N_ESTIMATE with an estimator, + N_CHATTER_RATE with the
    chattering ratio): the agent's observation."""


class Gains(NamedTuple):
    """The gain-scheduling env's arrays beside the plant's, the base controller's and its agent's:
    what its reward and observation need."""

    previous: NDArray[np.float64]
    """(N, N_GAIN_ACTIONS): the previous action (the smoothness reward's reference)."""
    obs: NDArray[np.float64]
    """(N, plant obs dim + N_FEATURES): the agent's observation."""


@_jit
def observe_env(plant, control, agent, learned, i):  # type: ignore[no-untyped-def]
    """Env i's agent observation (into ``learned.obs``, a ``Residual``'s or ``Gains``'): the
    plant's, then ``agent_entries``. Entries that overflow end the episode as diverged, and the
    observation keeps its last finite ones."""
    plant_dim = plant.obs.shape[1]
    if not agent_entries(agent, control, i, plant.obs[i], plant.state[i, L.X_TICK],
                         learned.obs[i, plant_dim:]):
        plant.flags[i] = L.DIVERGED
    learned.obs[i, :plant_dim] = plant.obs[i]


@_jit
def base_ticks(plant, cfg, i, control, agent):  # type: ignore[no-untyped-def]
    """One decision period of env i under its agent ``agent`` and base controller ``control``:
    each tick the agent acts on the newest observation (``agent_tick``) and the plant steps one
    tick. Leaves the period's mean tracking term (ticks after a termination count zero) and its
    torque-variation term (the sum over its ticks) in the plant's outputs, and returns the added
    torque's own total variation and the applied torque's over its ticks, each joint / the
    plant's tau_max. A base controller driven to a non-finite torque ends the episode as
    ``DIVERGED`` before the plant sees the torque, so the plant keeps its last finite state.
    """
    p, o, kind = plant.params[i], plant.obs[i], control.kind
    g = agent.rows[i] if scales_gains(agent) else control.gains
    c, seen, s = control.state[i], agent.seen[i], agent.state[i]
    tracking = 0.0
    variation = 0.0
    added_variation = 0.0
    applied_variation = 0.0
    for _ in range(cfg.decision_period):
        last_x, last_th = s[A.AG_ADDED], s[A.AG_ADDED + 1]
        a_x, a_th = agent_tick(agent, kind, g, c, seen, s, o)
        added_variation += (abs(s[A.AG_ADDED] - last_x) / p[L.A_TAU_MAX]
                            + abs(s[A.AG_ADDED + 1] - last_th) / p[L.A_TAU_MAX + 1])
        if not (np.isfinite(a_x) and np.isfinite(a_th)):
            plant.flags[i] = L.DIVERGED
            break
        last_x, last_th = plant.out[i, L.O_TAU], plant.out[i, L.O_TAU + 1]
        advance_env(plant, i, a_x, a_th, 1, cfg)
        applied_variation += (abs(plant.out[i, L.O_TAU] - last_x) / p[L.A_TAU_MAX]
                              + abs(plant.out[i, L.O_TAU + 1] - last_th) / p[L.A_TAU_MAX + 1])
        tracking += plant.out[i, L.O_TRACKING]
        variation += plant.out[i, L.O_TORQUE_VARIATION]
        if plant.flags[i] != L.OK or plant.state[i, L.X_TICK] >= cfg.episode_ticks:
            break
    plant.out[i, L.O_TRACKING] = tracking / cfg.decision_period
    plant.out[i, L.O_TORQUE_VARIATION] = variation
    return added_variation, applied_variation


@_jit
def residual_env(plant, cfg, control, agent, res, i, a):  # type: ignore[no-untyped-def]
    """One decision of env i: the agent's action ``a`` (``decide``) held for the decision period
    (``base_ticks``). Effort and smoothness are on the residual: what a boundary layer costs is
    what it does to the torque, which the chattering ratio measures. The smoothness term adds
    ``variation_weight`` times the residual torque's total variation, and
    ``chattering_ratio_weight`` times the chattering ratio: the applied torque's variation over
    the decision's ticks per tick, divided by the base controller's alone in this episode
    (``Residual.base_rate``), which the agent cannot change.
    """
    p = plant.params[i]
    r_x, r_th = a[A.RA_TORQUE], a[A.RA_TORQUE + 1]
    d_x, d_th = r_x - res.previous[i, A.RA_TORQUE], r_th - res.previous[i, A.RA_TORQUE + 1]
    start = plant.state[i, L.X_TICK]
    decide(agent, control, i, a, int(start) // cfg.decision_period)
    added_variation, applied_variation = base_ticks(plant, cfg, i, control, agent)
    ratio = applied_variation / (max(plant.state[i, L.X_TICK] - start, 1.0) * res.base_rate[i])
    plant.out[i, L.O_EFFORT] = -p[L.R_W_EFFORT] * 0.5 * (r_x * r_x + r_th * r_th)
    plant.out[i, L.O_SMOOTH] = (-p[L.R_W_SMOOTH] * (d_x * d_x + d_th * d_th) - res.variation_weight * added_variation
                                - res.chattering_ratio_weight * ratio)
    res.previous[i, A.RA_TORQUE], res.previous[i, A.RA_TORQUE + 1] = r_x, r_th
    observe_env(plant, control, agent, res, i)


@_jit
def base_alone_rate(plant, first, rest, control):  # type: ignore[no-untyped-def]
    """The applied torque's variation per tick (each joint / tau_max) over env 0's episode in
    ``plant``, fresh from its reset, with the base controller ``control`` (its row 0) alone:
    ``first`` and ``rest`` are the settings with decision periods of one tick and of the
    episode. The first tick's step from rest is left out, as the benchmark's chattering leaves
    it, which divides by all the episode's ticks: per second / 1000, this is that figure for
    that controller on that episode. Floored at a thousandth of the prior, so that the ratio
    stays finite."""
    start = plant.state[0, L.X_TICK]
    none = Agent(0.0, 0.0, 1, 0.0, 1, 0.0, 0.0, first.dt, np.empty(0), False, False, np.zeros((1, A.AG_SIZE)),
                 np.zeros((1, B.G_SIZE)), np.ones((1, N_GAIN_ACTIONS)), np.zeros((1, plant.obs.shape[1])))
    base_ticks(plant, first, 0, control, none)
    applied = 0.0
    if plant.flags[0] == L.OK:
        applied = base_ticks(plant, rest, 0, control, none)[1]
    return max(applied / max(plant.state[0, L.X_TICK] - start, 1.0), 1e-3 * CHATTER_PRIOR_PER_TICK)


# Each env reads and writes only its own rows: the serial and the parallel loop give the same
# results bit for bit, and the serial one spares a single env the threads' start-up.


@_jit
def residual_step_batch(plant, cfg, control, agent, res, residual, active):  # type: ignore[no-untyped-def]
    """``residual_env`` for the active envs, one after the other."""
    for i in range(residual.shape[0]):
        if active[i]:
            residual_env(plant, cfg, control, agent, res, i, residual[i])


@_jit_parallel
def residual_step_batch_parallel(plant, cfg, control, agent, res, residual, active):  # type: ignore[no-untyped-def]
    """``residual_step_batch`` with the envs shared among Numba's threads."""
    for i in numba.prange(residual.shape[0]):
        if active[i]:
            residual_env(plant, cfg, control, agent, res, i, residual[i])


@_jit
def gains_env(plant, cfg, control, agent, gs, i, a):  # type: ignore[no-untyped-def]
    """One decision of env i: the agent's multipliers (``decide``) held for the decision period
    (``base_ticks``, with nothing added to the torque). Effort and smoothness are on the action.
    """
    p = plant.params[i]
    decide(agent, control, i, a, int(plant.state[i, L.X_TICK]) // cfg.decision_period)
    base_ticks(plant, cfg, i, control, agent)
    effort = 0.0
    smooth = 0.0
    for k in range(N_GAIN_ACTIONS):
        d = a[k] - gs.previous[i, k]
        effort += a[k] * a[k]
        smooth += d * d
        gs.previous[i, k] = a[k]
    plant.out[i, L.O_EFFORT] = -p[L.R_W_EFFORT] * effort / N_GAIN_ACTIONS
    plant.out[i, L.O_SMOOTH] = -p[L.R_W_SMOOTH] * smooth
    observe_env(plant, control, agent, gs, i)


@_jit
def gains_step_batch(plant, cfg, control, agent, gs, actions, active):  # type: ignore[no-untyped-def]
    """``gains_env`` for the active envs, one after the other."""
    for i in range(actions.shape[0]):
        if active[i]:
            gains_env(plant, cfg, control, agent, gs, i, actions[i])


@_jit_parallel
def gains_step_batch_parallel(plant, cfg, control, agent, gs, actions, active):  # type: ignore[no-untyped-def]
    """``gains_step_batch`` with the envs shared among Numba's threads."""
    for i in numba.prange(actions.shape[0]):
        if active[i]:
            gains_env(plant, cfg, control, agent, gs, i, actions[i])


key_caches_on_sources(globals(), ("pipe_robot_env", "baselines", "agents"))
