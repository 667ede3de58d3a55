"""The learned-agents page names the families trained on base gains a retuning has moved since."""

from __future__ import annotations

import pytest

from baselines import ControllerGains, gains_from_dict
from experiments import learned
from experiments.protocol import RUNS


def test_a_family_whose_recorded_base_is_not_the_shipped_one_is_named(monkeypatch: pytest.MonkeyPatch) -> None:
    families = {"residual_sac": [RUNS / "residual_sac" / "seed_0"], "pure_ppo": [RUNS / "pure_ppo" / "seed_0"]}
    recorded = gains_from_dict(learned.description(families["residual_sac"][0])["base_controller"]["gains"],
                               ControllerGains())
    monkeypatch.setattr(learned, "default_gains", lambda name: recorded)  # shipped = what it was trained on
    files = learned.base_gains_files(families)
    assert learned.on_earlier_gains(families, files) == [] and learned.moved_note([]) == ""
    monkeypatch.setattr(learned, "default_gains", lambda name: ControllerGains())  # a retuning moved them
    assert learned.on_earlier_gains(families, files) == ["residual_sac"]  # pure_ppo has no base
    assert "since residual_sac was trained: it builds on an earlier antsmc_ndo" in learned.moved_note(["residual_sac"])
