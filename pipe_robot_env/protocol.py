"""The seed protocol: which episode seeds serve which purpose, defined once.

Every block is disjoint from the others, so a seed used to choose something (gains, an agent,
a hyperparameter) is never the seed it is judged on. An episode's seed fixes its plant draw,
its disturbances, its noise and its reference, whatever controller runs it.
"""

from __future__ import annotations

BENCHMARK_SEED = 0
"""First seed of ``pipe-robot benchmark`` and ``evaluate`` (a count N means seeds 0..N-1)."""
LADDER_SEED = 1000
"""First seed of the ladder's page (docs/ladder.md)."""
AGENT_TEST_SEED = 10_000
"""First seed of the learned agents' final comparison (the test seeds), read once per choice."""
AGENT_VALIDATION_SEED = 20_000
"""First seed of the evaluations during training and of choosing among trained agents."""
TUNING_SEEDS = tuple(range(30_000, 30_020))
"""The seeds ``pipe-robot tune`` searches on by default."""
TUNING_HOLDOUT_SEEDS = tuple(range(31_000, 31_020))
"""Seeds the tuned gains are checked on afterwards, never seen by the search."""
CROSS_CHECK_SEARCH_SEEDS = tuple(range(32_000, 32_020))
"""The second search's own seeds (a different method, checking that the tuning converged)."""
CROSS_CHECK_SEEDS = tuple(range(33_000, 33_200))
"""The seeds the second search's gains and the shipped gains are compared on: seen by neither
search, and enough that one episode near failure does not decide the comparison."""
TUNING_TRIALS = 2500
"""The tuning budget of every rung: trials, each one batch of the tuning seeds."""
IDENTIFICATION_PLANT_SEED = 40_000
"""First seed of the plants the identification's validation draws from ``randomized``
(experiments/identify_validation.py)."""
IDENTIFICATION_LOG_SEED = 41_000
"""First seed of the episodes recorded on those plants."""
IDENTIFICATION_HELD_OUT_SEED = 42_000
"""First seed of the true-plant episodes on which gains tuned on an identified scenario and on
the true plant are compared (experiments/identify_closed_loop.py)."""
IDENTIFICATION_CALIBRATION_PLANT_SEED = 43_000
"""First seed of the plants on which the identification's ranges are calibrated
(experiments/identify_calibration.py): drawn like the validation's, never the same plants."""
IDENTIFICATION_CALIBRATION_LOG_SEED = 44_000
"""First seed of the episodes recorded on the calibration plants (plants x logs below 1000)."""
