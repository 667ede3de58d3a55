"""The observers on their own: high-gain state observer and nonlinear disturbance observer.

They are the ones inside the controllers (same kernel), exposed for users who pair them with
their own control law, and for the tests that check them against the true plant.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from baselines import layout as B
from baselines.classical import ClassicalController
from baselines.gains import ControllerGains
from baselines.kernel import observe_batch
from pipe_robot_env.scenario import Scenario


class HighGainObserver:
    """Khalil's high-gain observer (docs/model.md section 4): encoder positions -> position and velocity
    estimates, on the nominal model of ``scenario``, for ``num_envs`` envs.

    Call :meth:`update` once per control period with the new measurement and the saturated
    torque applied since the previous one. The first call after :meth:`reset` starts the
    estimate at the measurement with zero velocity, which bounds the peaking.
    """

    _with_ndo = False

    def __init__(self, scenario: Scenario | str | Path = "nominal", num_envs: int = 1,
                 gains: ControllerGains | None = None, control_period: float | None = None):
        # the controller's parameter row and checks, without its control law
        kind = B.NTSMC_NDO if self._with_ndo else B.NTSMC
        host = ClassicalController("observer", kind, scenario, num_envs, gains, control_period=control_period)
        self.num_envs = num_envs
        self.dt = host.dt
        self._g = host.arrays.gains
        self._c = np.zeros((num_envs, B.C_SIZE))

    def reset(self, indices: NDArray[np.int64] | list[int] | None = None) -> None:
        if indices is None:
            self._c[:] = 0.0
        else:
            self._c[np.asarray(indices, dtype=np.int64)] = 0.0

    def update(self, q_measured: NDArray[Any], tau_applied: NDArray[Any], inclination: NDArray[Any] | float
               ) -> dict[str, NDArray[np.float64]]:
        """Advance one period; ``q_measured`` and ``tau_applied`` have shape (N, 2), ``inclination``
        (the told one) is a float or shape (N,). Returns the estimates (copies)."""
        y = np.asarray(q_measured, dtype=np.float64).reshape(self.num_envs, 2)
        tau = np.asarray(tau_applied, dtype=np.float64).reshape(self.num_envs, 2)
        alpha = np.broadcast_to(np.asarray(inclination, dtype=np.float64), (self.num_envs,))
        if not (np.isfinite(y).all() and np.isfinite(tau).all() and np.isfinite(alpha).all()):
            raise ValueError("q_measured, tau_applied and inclination must be finite")
        observe_batch(self._g, self._c, y, tau, np.ascontiguousarray(alpha), self._with_ndo)
        return self.estimates

    @property
    def estimates(self) -> dict[str, NDArray[np.float64]]:
        c = self._c
        out = {"q_hat": c[:, B.C_QH : B.C_QH + 2].copy(), "v_hat": c[:, B.C_VH : B.C_VH + 2].copy()}
        if self._with_ndo:
            out["d_hat"] = c[:, B.C_DH : B.C_DH + 2].copy()
        return out


class DisturbanceObserver(HighGainObserver):
    """The nonlinear disturbance observer (docs/model.md section 5) with the high-gain observer it needs for
    velocities: estimate dynamics dh' = L (d - dh) for the lumped disturbance d of docs/model.md section 3.
    :meth:`update` also returns ``d_hat``."""

    _with_ndo = True
