"""Typed, frozen configuration dataclasses, loadable from plain dicts (YAML).

``from_dict`` is strict: an unknown field, a wrong type or a value out of range raises a
ValueError that names the field (with its path, e.g. ``plant.m_body.low``) and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal, TypeVar

import numpy as np
from numpy.typing import ArrayLike

T = TypeVar("T")


@dataclass(frozen=True)
class Range:
    """A uniform range, drawn once per episode.

    ``kind: absolute`` draws the value itself from [low, high]; ``kind: relative`` draws
    u from [low, high] and uses ``nominal * (1 + u)``. A fixed value is a range with
    low == high. In YAML: ``{low: -0.3, high: 0.3, kind: relative}`` (``kind`` is required, so a
    file always says which) or a bare number (an absolute fixed value).
    """

    low: float
    high: float
    kind: Literal["absolute", "relative"] = "absolute"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.low) and math.isfinite(self.high)):
            raise ValueError(f"low and high must be finite, got low={self.low}, high={self.high}")
        if self.low > self.high:
            raise ValueError(f"low must be <= high, got low={self.low} > high={self.high}")
        if self.kind not in ("absolute", "relative"):
            raise ValueError(f"kind must be 'absolute' or 'relative', got {self.kind!r}")

    @classmethod
    def fixed(cls, value: float) -> Range:
        return cls(value, value)

    @classmethod
    def relative(cls, low: float, high: float) -> Range:
        return cls(low, high, "relative")

    @property
    def is_fixed(self) -> bool:
        return self.low == self.high

    def at(self, u: float, nominal: float | None = None) -> float:
        """The value at quantile ``u`` in [0, 1) of the range (a uniform u gives a uniform draw)."""
        value = self.low + (self.high - self.low) * u
        if self.kind == "absolute":
            return value
        if nominal is None:
            raise ValueError("a relative range needs a nominal value")
        return nominal * (1.0 + value)

    def draw(self, rng: np.random.Generator, nominal: float | None = None) -> float:
        return self.at(float(rng.random()), nominal)

    def bounds(self, nominal: float | None = None) -> tuple[float, float]:
        """The smallest and largest value a draw can take."""
        if self.kind == "absolute":
            return self.low, self.high
        if nominal is None:
            raise ValueError("a relative range needs a nominal value")
        ends = (nominal * (1.0 + self.low), nominal * (1.0 + self.high))
        return min(ends), max(ends)


def check_range(
    path: str, r: Range, low: float, high: float, nominal: float | None = None, low_open: bool = False
) -> None:
    """Refuse a range whose draws can leave [low, high] (or (low, high] if ``low_open``)."""
    lo, hi = r.bounds(nominal)
    bad_low = lo <= low if low_open else lo < low
    if bad_low or hi > high:
        left = "(" if low_open else "["
        detail = f" (nominal {nominal:g}, kind {r.kind})" if r.kind == "relative" else ""
        raise ValueError(
            f"{path}: values must stay in {left}{low:g}, {high:g}], "
            f"but the range [{r.low:g}, {r.high:g}]{detail} reaches [{lo:g}, {hi:g}]"
        )


def check_value(path: str, value: float, low: float, high: float, low_open: bool = False) -> None:
    bad_low = value <= low if low_open else value < low
    if not math.isfinite(value) or bad_low or value > high:
        left = "(" if low_open else "["
        raise ValueError(f"{path} must be in {left}{low:g}, {high:g}], got {value!r}")


def from_dict(cls: type[T], data: Mapping[str, Any], path: str = "", base: T | None = None) -> T:
    """Build dataclass ``cls`` from a mapping; fields not given come from ``base`` or defaults."""
    if not isinstance(data, Mapping):
        raise ValueError(f"{path or cls.__name__} must be a mapping, got {type(data).__name__}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    unknown = sorted(set(data) - set(fields))
    if unknown:
        where = path or cls.__name__
        raise ValueError(f"{where}: unknown field(s) {unknown}; allowed: {sorted(fields)}")
    values: dict[str, Any] = {}
    for name, value in data.items():
        sub_path = f"{path}.{name}" if path else name
        sub_base = getattr(base, name) if base is not None else None
        values[name] = _convert(hints[name], value, sub_path, sub_base)
    try:
        if base is not None:
            return dataclasses.replace(base, **values)  # type: ignore[type-var]
        return cls(**values)
    except (TypeError, ValueError) as err:
        message = str(err)
        if path and not message.startswith(path):
            message = f"{path}: {message}"
        raise ValueError(message) from None


def _convert(hint: Any, value: Any, path: str, base: Any) -> Any:
    origin = typing.get_origin(hint)
    if hint is Range:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return Range.fixed(float(value))
        if isinstance(value, Mapping) and "kind" not in value:
            raise ValueError(f"{path}: say kind: absolute or kind: relative (to the nominal value)")
        return from_dict(Range, value, path)
    if dataclasses.is_dataclass(hint):
        return from_dict(hint, value, path, base)  # type: ignore[arg-type]
    if origin is Literal:
        allowed = typing.get_args(hint)
        if value not in allowed:
            raise ValueError(f"{path} must be one of {list(allowed)}, got {value!r}")
        return value
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, (list, tuple)) or len(value) != len(args):
            raise ValueError(f"{path} must be a list of {len(args)} numbers, got {value!r}")
        return tuple(_convert(a, v, f"{path}[{i}]", None) for i, (a, v) in enumerate(zip(args, value, strict=True)))
    if hint is ArrayLike:  # RobotParams fields: a number in a config (arrays come from draws)
        return _convert(float, value, path, base)
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(hint) if a is not type(None)]
        if value is None:
            return None
        return _convert(options[0], value, path, base)
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{path} must be a number, got {value!r}")
        return float(value)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{path} must be an integer, got {value!r}")
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ValueError(f"{path} must be true or false, got {value!r}")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ValueError(f"{path} must be a string, got {value!r}")
        return value
    raise TypeError(f"{path}: unsupported field type {hint!r}")


def to_dict(obj: Any) -> Any:
    """A plain, YAML-ready representation of a config (the inverse of ``from_dict``)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_dict(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, tuple):
        return [to_dict(v) for v in obj]
    return obj
