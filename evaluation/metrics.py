"""Per-episode metrics of closed-loop traces, from every control tick on the true state.

**Failures.** A failed episode is scored over the whole horizon as if, from its failure on, the
error sat at the envelope bound and both actuators at their limits. Its tracking metrics are
those of an error at the bound on every tick (``rmse = envelope``, ``iae = envelope * T``,
``itae = envelope * T^2 / 2``, never settled): no completed episode can score worse, since it
never left the envelope, so a failure never looks better than a completed episode. Energy and
saturation count the lost ticks at the limits. ``failed``, ``failure_time`` and
``termination_reason`` say what happened and when. A state that ran away before its episode
ended (errors of 1e200) leaves every field finite: the RMS are taken without overflow, and the
observer's figures are None (as ``settling``) when it had no settled, finite stretch to measure.

Units: errors in m and rad; ``energy`` = integral of sum_j (tau_j / tau_max_j)^2 dt [s] (both
joints on one scale); ``chattering`` = total variation of tau_j / tau_max_j per second of the
survived ticks, summed over joints [1/s], with the per-joint total variation in N/s and N m/s
beside it; ``saturation`` = fraction of ticks where a joint's command exceeded its limit;
``iae`` and ``itae`` the integrals of |e| and t |e| [m s, rad s; m s^2, rad s^2]; ``settling``
the time after which |e| stays inside ``SETTLING_BAND`` for good [s], None if it never does;
``nrmse`` the mean over joints of RMSE / ``ERROR_SCALE`` (the headline score, dimensionless).
``compute_us_*`` are the policy's wall time per env and tick [us]: median and 10th/90th
percentiles over the ticks of the batch (measurements, the only fields that differ between two
runs of the same episodes).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from evaluation.rollout import Traces

NDO_SETTLE = 0.2
"""[s] skipped before the disturbance observer's error is measured (8 / L at the default L)."""
SETTLING_BAND = (0.002, 0.01)
"""[m, rad]: the error band of the settling time."""
ERROR_SCALE = (0.001, 0.005)
"""[m, rad]: one unit of ``nrmse`` per joint, about a good controller's RMSE on the randomized
preset (the arm's errors run five times the crawler's)."""
MEASURED = ("compute_us_per_tick", "compute_us_p10", "compute_us_p90", "compute_us_mean")
"""The fields that are measurements, not functions of the seed."""


def normalized_rmse(rmse_x: float, rmse_theta: float) -> float:
    return 0.5 * (rmse_x / ERROR_SCALE[0] + rmse_theta / ERROR_SCALE[1])


def episode_metrics(traces: Traces) -> list[dict[str, Any]]:
    """One dict per episode (env) of the batch."""
    limit = np.asarray(traces.tau_max, dtype=float)
    bound = np.asarray(traces.envelope, dtype=float)
    dt = traces.dt
    ticks = len(traces.time)
    horizon = ticks * dt
    compute = _compute_spread(traces)
    rows = []
    for i, seed in enumerate(traces.seeds):
        valid = np.isfinite(traces.q[:, i, 0])
        survived = int(valid.sum())
        lost = ticks - survived
        err = traces.error[valid, i]
        tau = traces.tau[valid, i]
        command = traces.tau_command[valid, i]
        t = traces.time[valid]
        failed = bool(traces.failed[i])
        variation = np.abs(np.diff(tau, axis=0)).sum(axis=0) if survived > 1 else np.zeros(2)
        duration = max(survived, 1) * dt
        row: dict[str, Any] = {
            "seed": int(seed),
            "failed": failed,
            "failure_time": float(survived * dt) if failed else None,
            "termination_reason": traces.termination_reason[i],
            "duration": float(survived * dt),
            "energy": float((np.sum((tau / limit) ** 2) + 2.0 * lost) * dt),
            "chattering": float(np.sum(variation / limit) / duration),
            "chattering_x": float(variation[0] / duration), "chattering_theta": float(variation[1] / duration),
            "saturation": float((np.sum(np.any(np.abs(command) > limit, axis=1)) + lost) / ticks),
            **compute,
        }
        for j, joint in enumerate(("x", "theta")):
            if failed:
                observed = float(np.abs(err[:, j]).max()) if survived else 0.0
                row[f"rmse_{joint}"] = float(bound[j])
                row[f"max_err_{joint}"] = max(float(bound[j]), observed)
                row[f"iae_{joint}"] = float(bound[j] * horizon)
                row[f"itae_{joint}"] = float(bound[j] * horizon**2 / 2)
                row[f"settling_{joint}"] = None
            else:
                row[f"rmse_{joint}"] = _rms(err[:, j])
                row[f"max_err_{joint}"] = float(np.abs(err[:, j]).max())
                row[f"iae_{joint}"] = float(np.sum(np.abs(err[:, j])) * dt)
                row[f"itae_{joint}"] = float(np.sum(t * np.abs(err[:, j])) * dt)
                row[f"settling_{joint}"] = settling_time(t, err[:, j], SETTLING_BAND[j])
        row["nrmse"] = normalized_rmse(row["rmse_x"], row["rmse_theta"])
        if traces.has_disturbance_observer:
            settled = int(round(NDO_SETTLE / dt))
            d = traces.disturbance[valid, i][settled:]
            d_err = traces.d_hat[valid, i][settled:] - d
            if len(d) and np.isfinite(d_err).all():
                row["ndo_rmse_x"], row["ndo_rmse_theta"] = _rms(d_err[:, 0]), _rms(d_err[:, 1])
                row["d_rms_x"], row["d_rms_theta"] = _rms(d[:, 0]), _rms(d[:, 1])
            else:  # failed before the observer settled, or its estimate blew up: nothing to measure
                row["ndo_rmse_x"] = row["ndo_rmse_theta"] = row["d_rms_x"] = row["d_rms_theta"] = None
        rows.append(row)
    return rows


def _compute_spread(traces: Traces) -> dict[str, float]:
    per_env_tick = 1e6 * traces.tick_seconds[np.isfinite(traces.tick_seconds)] / len(traces.seeds)
    if per_env_tick.size == 0:
        return dict.fromkeys(MEASURED, float("nan"))
    p10, median, p90 = np.percentile(per_env_tick, [10, 50, 90])
    # the mean counts every tick's share: an MPC that solves one tick in ten has a cheap median tick
    return {"compute_us_per_tick": float(median), "compute_us_p10": float(p10), "compute_us_p90": float(p90),
            "compute_us_mean": float(per_env_tick.mean())}


def settling_time(t: NDArray[np.float64], error: NDArray[np.float64], band: float) -> float | None:
    """The first time from which |error| stays within ``band``; None if the last tick is outside."""
    outside = np.flatnonzero(np.abs(error) > band)
    if outside.size == 0:
        return 0.0
    if outside[-1] == len(error) - 1:
        return None
    return float(t[outside[-1] + 1])


def _rms(x: NDArray[np.float64]) -> float:
    """The root mean square. The samples of a state that ran away before its episode ended
    (1e200 and up) overflow ``x**2`` into inf, though their RMS, never above their largest
    magnitude, is a finite float: then it is taken on the samples scaled by that magnitude."""
    if not len(x):
        return float("nan")
    with np.errstate(over="ignore"):
        rms = float(np.sqrt(np.mean(np.square(x))))
    peak = float(np.max(np.abs(x)))
    if np.isfinite(rms) or not np.isfinite(peak):
        return rms
    return peak * float(np.sqrt(np.mean(np.square(x / peak))))
