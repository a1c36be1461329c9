"""Rational arguments for the exact paths: ints, Fractions, or strings like '3/5'."""

from __future__ import annotations

from fractions import Fraction
from typing import Tuple, Union

RationalLike = Union[int, Fraction, str]


def as_fraction(name: str, value: RationalLike) -> Fraction:
    """``value`` as a Fraction; a ValueError names ``name`` for anything else (floats included,
    since a float is rarely the rational the user meant)."""
    if isinstance(value, bool):
        raise ValueError(f"{name} must be an int, a Fraction or a string like '3/5', got {value!r}")
    if isinstance(value, (int, Fraction)):
        return Fraction(value)
    if isinstance(value, str):
        try:
            return Fraction(value.strip())
        except (ValueError, ZeroDivisionError):
            raise ValueError(f"{name} must be a rational like '3/5', got {value!r}") from None
    raise ValueError(f"{name} must be an int, a Fraction or a string like '3/5', got {value!r}")


def fraction_pair(*values: Fraction) -> Tuple[str, ...]:
    """Fractions as the 'n/d' strings the extension parses."""
    return tuple(f"{v.numerator}/{v.denominator}" for v in values)


def from_pair(pair) -> Fraction:
    """A (numerator, denominator) pair of decimal strings from the extension."""
    return Fraction(int(pair[0]), int(pair[1]))
