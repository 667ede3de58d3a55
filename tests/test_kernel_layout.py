"""The column layouts: every column name is handed out by its array's ``Columns`` (so none
overlaps another or leaves a gap), and the widths declared are the ones the code reads."""

from __future__ import annotations

import re
from pathlib import Path
from types import ModuleType

import pytest

from agents import layout as A
from baselines import layout as B
from pipe_robot_env import layout as L
from pipe_robot_env.layout import Columns

# (the array's Columns, its module, the prefixes of its column names, the name of its size)
ARRAYS = [
    (L.PARAM_COLUMNS, L, ("P_", "N_", "F_", "A_", "S_", "D_", "E_", "R_", "K_"), "P_SIZE"),
    (L.STATE_COLUMNS, L, ("X_",), "S_SIZE"),
    (L.REF_COLUMNS, L, ("REF_",), "REF_SEGMENTS"),
    (L.IMPACT_COLUMNS, L, ("IMP_",), "IMP_SIZE"),
    (L.OUT_COLUMNS, L, ("O_",), "OUT_SIZE"),
    (L.OBSERVATION_COLUMNS, L, ("OBS_",), "OBS_FULL"),
    (B.GAIN_COLUMNS, B, ("G_",), "G_SIZE"),
    (B.CONTROL_COLUMNS, B, ("C_",), "C_SIZE"),
    (A.ESTIMATE_COLUMNS, A, ("EST_",), "EST_SIZE"),
    (A.AGENT_COLUMNS, A, ("AG_",), "AG_SIZE"),
    (A.FEATURE_COLUMNS, A, ("FEAT_",), "N_FEATURES"),
    (A.ESTIMATE_ENTRY_COLUMNS, A, ("ESTIMATE_",), "N_ESTIMATE"),
    (A.RESIDUAL_ACTION_COLUMNS, A, ("RA_",), "RA_SIZE"),
    (A.GAIN_ACTION_COLUMNS, A, ("GA_",), "N_GAIN_ACTIONS"),
]
ALIASES = {L: "L", B: "B", A: "A"}
"""How the code names each layout module."""
# integers that share a prefix without being a column's first
NOT_COLUMNS = {size for *_, size in ARRAYS} | {"OBS_BASE", "N_SINES"}
# scalars the kernels read as a pair with the scalar declared after them: (X_POS, X_TH) is q
READ_AS_PAIRS = {"X_POS": "X_TH", "X_VEL": "X_THD"}
PACKAGES = ("pipe_robot_env", "baselines", "agents", "evaluation")
ROOT = Path(__file__).resolve().parents[1]


def columns(module: ModuleType, prefixes: tuple[str, ...]) -> dict[str, int]:
    return {name: value for name, value in vars(module).items()
            if name.startswith(prefixes) and name not in NOT_COLUMNS and type(value) is int}


def widths() -> dict[tuple[str, str], int]:
    """Each column name's width, as its array's ``Columns`` handed it out, by (module alias, name)."""
    found: dict[tuple[str, str], int] = {}
    for cols, module, prefixes, _ in ARRAYS:
        alias = ALIASES[module]
        found.update({(alias, name): cols.widths[first] for name, first in columns(module, prefixes).items()
                      if first in cols.widths})
    return found


@pytest.mark.parametrize(("cols", "module", "prefixes", "size"), ARRAYS, ids=[a[3] for a in ARRAYS])
def test_every_column_is_handed_out_once(cols: Columns, module: ModuleType, prefixes: tuple[str, ...],
                                         size: str) -> None:
    named = columns(module, prefixes)
    numbered_by_hand = {name for name, first in named.items() if first not in cols.widths}
    assert not numbered_by_hand, f"{sorted(numbered_by_hand)} are not handed out by the array's Columns"
    assert sorted(named.values()) == sorted(cols.widths), "a field without a name, or two names for one"
    assert getattr(module, size) == cols.size


def test_the_code_reads_pairs_where_pairs_are_declared() -> None:
    """``NAME + 1``, ``NAME + j`` and ``NAME : NAME + 2`` read two columns: NAME must be a pair."""
    known = widths()
    reads: set[tuple[str, str]] = set()
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            text = path.read_text()
            reads |= set(re.findall(r"\b([LBA])\.([A-Z][A-Z0-9_]*) ?\+ ?(?:1|j)\b", text))
            reads |= {(a, n) for a, n, a2, n2 in re.findall(r"\b([LBA])\.(\w+) ?: ?([LBA])\.(\w+) ?\+ ?2\b", text)
                      if (a, n) == (a2, n2)}
    reads &= known.keys()
    assert len(reads) > 60, "the scan found too few reads to check anything"
    for alias, name in sorted(reads):
        if name in READ_AS_PAIRS:
            assert getattr(L, READ_AS_PAIRS[name]) == getattr(L, name) + 1, f"{name} is read with its partner"
        else:
            assert known[alias, name] == 2, f"{alias}.{name} is read as a pair but declared one column wide"


def test_the_plain_observation_ends_where_the_true_state_starts() -> None:
    assert L.OBS_BASE == L.OBS_TRUE_Q and L.OBS_FULL == L.OBS_TRUE_QD + 2


def test_friction_codes_name_their_models() -> None:
    assert [L.FRICTION_MODELS[c] for c in (L.FRICTION_NONE, L.FRICTION_COULOMB_VISCOUS, L.FRICTION_STRIBECK,
                                           L.FRICTION_LUGRE)] == ["none", "coulomb_viscous", "stribeck", "lugre"]
