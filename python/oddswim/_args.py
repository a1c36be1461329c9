"""Argument checking shared by the package: real numbers, counts, arrays, and the rationals of
the exact paths (ints, Fractions, or strings like '3/5')."""

from __future__ import annotations

from fractions import Fraction
from typing import Tuple, Union

import numpy as np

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


def fraction_strings(*values: Fraction) -> Tuple[str, ...]:
    """Fractions as the 'n/d' strings the extension parses."""
    return tuple(f"{v.numerator}/{v.denominator}" for v in values)


def from_pair(pair) -> Fraction:
    """A (numerator, denominator) pair of decimal strings from the extension."""
    return Fraction(int(pair[0]), int(pair[1]))


class ArgumentTypeError(TypeError, ValueError):
    """An argument of the wrong type. It is both a TypeError and a ValueError, so code that
    catches either (the package has always raised ValueError for bad input) keeps working."""


def _floats(name: str, value) -> np.ndarray:
    """value as a float64 array; anything that is not an array of real numbers names ``name``."""
    if type(value) is np.ndarray and value.dtype == np.float64:
        return value
    if isinstance(value, (str, bytes)) or np.iscomplexobj(value):
        raise ArgumentTypeError(f"{name} must be an array of real numbers, got {value!r}")
    try:
        return np.asarray(value, dtype=np.float64)
    except (ValueError, TypeError, OverflowError):
        raise ArgumentTypeError(f"{name} must be an array of real numbers, got {value!r}") from None


def _count(name: str, value, lowest: int) -> int:
    """An integer argument >= lowest: ValueError naming it otherwise (never an OverflowError)."""
    if type(value) is int and lowest <= value <= 2**62:
        # The common case, without the checks below (np.isfinite on an int costs about 1 us).
        return value
    if isinstance(value, bool) or not isinstance(value, (int, np.integer, float, np.floating)):
        raise ArgumentTypeError(f"{name} must be an integer, got {value!r}")
    if not np.isfinite(value) or int(value) != value:
        raise ValueError(f"{name} must be an integer, got {value!r}")
    if int(value) < lowest:
        raise ValueError(f"{name} must be at least {lowest}, got {value!r}")
    if int(value) > 2**62:
        raise ValueError(f"{name} must be at most 2**62, got {value!r}")
    return int(value)


def control_weight(W) -> np.ndarray:
    """The control weight W of the energy (1/2) int u^T W u dt: the identity for None, otherwise a
    finite symmetric positive definite 2 x 2 matrix (a ValueError names it if not)."""
    w = np.eye(2) if W is None else _floats("W", W)
    if w.shape != (2, 2) or not np.all(np.isfinite(w)):
        raise ValueError(f"W must be a finite 2 x 2 matrix, got {W!r}")
    if not np.allclose(w, w.T, rtol=0, atol=1e-12 * max(1.0, np.abs(w).max())):
        raise ValueError(f"W must be symmetric, got {w.tolist()}")
    if np.linalg.eigvalsh(w).min() <= 0:
        raise ValueError(f"W must be positive definite, got eigenvalues {np.linalg.eigvalsh(w).tolist()}")
    return w


def _real(name: str, value) -> float:
    """A real-number argument: TypeError naming it for anything else."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating, Fraction)):
        raise ArgumentTypeError(f"{name} must be a real number, got {value!r}")
    try:
        return float(value)
    except OverflowError:
        raise ValueError(f"{name} is too large for a float, got {value!r}") from None
