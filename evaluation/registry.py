"""The names the evaluation accepts: ``agents.registry`` (classical and shipped agents)."""

from agents.registry import all_controllers, make_controller

__all__ = ["all_controllers", "make_controller"]
