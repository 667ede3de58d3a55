"""Per-episode metrics of closed-loop traces, from every control tick on the true state.

Units: errors in m and rad; ``energy`` = integral of sum_j (tau_j / tau_max_j)^2 dt [s] (both
joints on one scale); ``chattering`` = total variation of tau_j / tau_max_j per second, summed
over joints [1/s], with the per-joint total variation in N/s and N m/s beside it;
``saturation`` = fraction of ticks where a joint's command exceeded its limit; ``iae`` and
``itae`` the integrals of |e| and t |e| [m s, rad s; m s^2, rad s^2]; ``settling`` the time after
which |e| stays inside ``SETTLING_BAND`` for good [s], None if it never does;
``compute_us_per_tick`` the policy's wall time per env and tick [us] (a measurement: the one
field that differs between two runs of the same episodes).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from baselines.rollout import Traces

NDO_SETTLE = 0.2
"""[s] skipped before the disturbance observer's error is measured (8 / L at the default L)."""
SETTLING_BAND = (0.002, 0.01)
"""[m, rad]: the error band of the settling time."""


def episode_metrics(traces: Traces, tau_max: tuple[float, float], dt: float,
                    has_disturbance_estimate: bool) -> list[dict[str, Any]]:
    """One dict per episode (env) of the batch; ticks after a failure are left out."""
    limit = np.asarray(tau_max, dtype=float)
    rows = []
    for i, seed in enumerate(traces.seeds):
        valid = np.isfinite(traces.q[:, i, 0])
        err = traces.error[valid, i]
        tau = traces.tau[valid, i]
        command = traces.tau_command[valid, i]
        duration = valid.sum() * dt
        variation = np.abs(np.diff(tau, axis=0)).sum(axis=0) if len(tau) > 1 else np.zeros(2)
        t = traces.time[valid]
        row: dict[str, Any] = {
            "seed": int(seed),
            "rmse_x": _rms(err[:, 0]), "rmse_theta": _rms(err[:, 1]),
            "max_err_x": float(np.abs(err[:, 0]).max()), "max_err_theta": float(np.abs(err[:, 1]).max()),
            "energy": float(np.sum((tau / limit) ** 2) * dt),
            "chattering": float(np.sum(variation / limit) / duration),
            "chattering_x": float(variation[0] / duration), "chattering_theta": float(variation[1] / duration),
            "saturation": float(np.mean(np.any(np.abs(command) > limit, axis=1))),
            "failed": bool(traces.failed[i]),
            "duration": float(duration),
            "compute_us_per_tick": 1e6 * traces.compute_seconds / (len(traces.seeds) * len(traces.time)),
        }
        for j, joint in enumerate(("x", "theta")):
            row[f"iae_{joint}"] = float(np.sum(np.abs(err[:, j])) * dt)
            row[f"itae_{joint}"] = float(np.sum(t * np.abs(err[:, j])) * dt)
            row[f"settling_{joint}"] = settling_time(t, err[:, j], SETTLING_BAND[j])
        if has_disturbance_estimate:
            settled = int(round(NDO_SETTLE / dt))
            d_err = traces.d_hat[valid, i][settled:] - traces.disturbance[valid, i][settled:]
            row["ndo_rmse_x"], row["ndo_rmse_theta"] = _rms(d_err[:, 0]), _rms(d_err[:, 1])
            d = traces.disturbance[valid, i][settled:]
            row["d_rms_x"], row["d_rms_theta"] = _rms(d[:, 0]), _rms(d[:, 1])
        rows.append(row)
    return rows


def settling_time(t: NDArray[np.float64], error: NDArray[np.float64], band: float) -> float | None:
    """The first time from which |error| stays within ``band``; None if the last tick is outside."""
    outside = np.flatnonzero(np.abs(error) > band)
    if outside.size == 0:
        return 0.0
    if outside[-1] == len(error) - 1:
        return None
    return float(t[outside[-1] + 1])


def _rms(x: NDArray[np.float64]) -> float:
    return float(np.sqrt(np.mean(np.square(x)))) if len(x) else float("nan")
