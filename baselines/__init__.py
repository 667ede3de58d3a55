"""Classical controllers and observers on the nominal model of ``pipe_robot_env``.

``make_controller(name, scenario, num_envs)`` builds a rung of the ladder
(``CONTROLLERS``: pid, ctc, lqr, smc, ntsmc, ntsmc_ndo, antsmc_ndo); each implements
stable-baselines3's ``predict`` so classical and learned policies share one evaluation loop.
"""

from baselines.controllers import CONTROLLERS, ClassicalController, make_controller
from baselines.gains import ControllerGains, default_gains, gains_from_dict, load_gains

__all__ = ["CONTROLLERS", "ClassicalController", "ControllerGains", "default_gains", "gains_from_dict",
           "load_gains", "make_controller"]
