"""The column layouts fill their arrays exactly: every column once, none twice, no gap."""

from __future__ import annotations

from types import ModuleType

import pytest

from baselines import layout as B
from pipe_robot_env import layout as L

# (module, the prefixes of one array's columns, the name of its size)
ARRAYS = [
    (L, ("P_", "N_", "F_", "A_", "S_", "D_", "E_", "R_", "K_"), "P_SIZE"),
    (L, ("X_",), "S_SIZE"),
    (L, ("O_",), "OUT_SIZE"),
    (L, ("OBS_",), "OBS_FULL"),
    (B, ("G_",), "G_SIZE"),
    (B, ("C_",), "C_SIZE"),
]
# constants that share a prefix without being a column
NOT_COLUMNS = {"P_SIZE", "S_SIZE", "OUT_SIZE", "OBS_FULL", "OBS_BASE", "G_SIZE", "C_SIZE", "N_SINES"}


def columns(module: ModuleType, prefixes: tuple[str, ...]) -> dict[str, range]:
    return {name: range(value, value + (2 if name in module.PAIRED else 1))
            for name, value in vars(module).items()
            if name.startswith(prefixes) and name not in NOT_COLUMNS and type(value) is int}


@pytest.mark.parametrize(("module", "prefixes", "size"), ARRAYS, ids=[a[2] for a in ARRAYS])
def test_columns_fill_the_array_without_overlap(module: ModuleType, prefixes: tuple[str, ...], size: str) -> None:
    owner: dict[int, str] = {}
    for name, cols in columns(module, prefixes).items():
        for col in cols:
            assert col not in owner, f"{name} and {owner[col]} share column {col}"
            owner[col] = name
    assert sorted(owner) == list(range(getattr(module, size))), f"gaps or overflow in {size}"


def test_paired_names_are_columns() -> None:
    """A name in PAIRED that is not a column would leave the test above blind to its width."""
    for module in (L, B):
        known = {name for _, prefixes, _ in ARRAYS for name in columns(module, prefixes)}
        assert module.PAIRED <= known


def test_the_plain_observation_ends_where_the_true_state_starts() -> None:
    assert L.OBS_BASE == L.OBS_TRUE_Q and L.OBS_FULL == L.OBS_TRUE_QD + 2


def test_friction_codes_name_their_models() -> None:
    assert [L.FRICTION_MODELS[c] for c in (L.FRICTION_NONE, L.FRICTION_COULOMB_VISCOUS, L.FRICTION_STRIBECK,
                                           L.FRICTION_LUGRE)] == ["none", "coulomb_viscous", "stribeck", "lugre"]
