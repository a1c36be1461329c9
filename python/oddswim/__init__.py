"""oddswim: geometric control of the odd-elastic Purcell three-link microswimmer.

Conventions (see README):

* Configurations are ``q = (x, y, theta, alpha_m1, alpha_p1)`` in Appendix A coordinates: the rear
  link points along ``theta + alpha_m1`` and the front link along ``theta + alpha_p1``.
* Units are Appendix A's: ``xi = L0 = L = 1``, so ``nu = eta / xi`` is the only drag parameter.
* :meth:`Swimmer.resistance` is Appendix A's grand resistance matrix, negative definite.
* The control fields are in the physical sign, ``(f1 f2) = (-R)^{-1} B K``, so that
  ``(-R) qdot = B K (u - alpha)`` relaxes the shape towards the rest angles ``u``.
  Appendix A's sign flips ``f1``, ``f2`` and every odd-degree bracket; ``det L``, spans and
  singular values do not change.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Union

import numpy as np

from . import _core

__all__ = ["Swimmer", "det_l_straight_exact", "BRACKET_COLUMNS", "__version__"]
__version__: str = _core.__version__

#: Column labels of :meth:`Swimmer.bracket_matrix` (degree 4 uses all nine).
BRACKET_COLUMNS: tuple[str, ...] = tuple(_core.bracket_column_names())

RationalLike = Union[int, Fraction, str]


def _vector(name: str, value, n: int) -> np.ndarray:
    arr = np.asarray(value, dtype=np.float64)
    if arr.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr.tolist()}")
    return np.ascontiguousarray(arr)


def _axis(name: str, value) -> np.ndarray:
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got shape {arr.shape}")
    if arr.size == 0:
        raise ValueError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)][0]
        raise ValueError(f"{name} must be finite, got {bad}")
    return np.ascontiguousarray(arr)


class Swimmer:
    """The odd-elastic three-link swimmer.

    Parameters
    ----------
    nu : float
        Drag ratio ``eta / xi > 0`` (``nu = 1`` is isotropic drag).
    k : float
        Joint stiffness, ``k > 0``.
    ko : float
        Odd modulus (any finite value); ``chi = ko / k``.
    """

    __slots__ = ("_core",)

    def __init__(self, nu: float = 2.0, k: float = 1.0, ko: float = 0.0) -> None:
        for name, v in (("nu", nu), ("k", k), ("ko", ko)):
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer, Fraction)):
                raise ValueError(f"{name} must be a real number, got {v!r}")
        self._core = _core.Swimmer(float(nu), float(k), float(ko))

    nu = property(lambda self: self._core.nu, doc="Drag ratio eta/xi.")
    k = property(lambda self: self._core.k, doc="Joint stiffness.")
    ko = property(lambda self: self._core.ko, doc="Odd modulus.")
    chi = property(lambda self: self._core.ko / self._core.k, doc="chi = ko / k.")

    def __repr__(self) -> str:
        return f"Swimmer(nu={self.nu!r}, k={self.k!r}, ko={self.ko!r})"

    def resistance(self, q) -> np.ndarray:
        """Appendix A's grand resistance matrix R(q), shape (5, 5), symmetric negative definite."""
        return self._core.resistance(_vector("q", q, 5))

    def resistance_quadrature(self, q, n: int = 4) -> np.ndarray:
        """R(q) assembled independently from eq. (Rassembly) by n-point Gauss-Legendre quadrature."""
        return self._core.resistance_quadrature(_vector("q", q, 5), int(n))

    def control_fields(self, q) -> np.ndarray:
        """The control fields at q, shape (5, 2), columns f1 and f2 (physical sign)."""
        return self._core.control_fields(_vector("q", q, 5))

    def drift(self, q) -> np.ndarray:
        """The drift f0(q) = -(alpha_m1 f1 + alpha_p1 f2), shape (5,)."""
        return self._core.drift(_vector("q", q, 5))

    def bracket_matrix(self, alpha, degree: int = 3, method: str = "jet", order: int = 8,
                       step: float | None = None) -> np.ndarray:
        """The bracket family at the shape ``alpha`` (theta = 0), as columns.

        degree 2 gives (5, 3): f1, f2, [f1,f2]; degree 3 gives (5, 5), adding [f1,[f1,f2]] and
        [f2,[f1,f2]]; degree 4 gives (5, 9), adding the four brackets [f_i,[f_j,[f1,f2]]] in the
        order of :data:`BRACKET_COLUMNS`. ``method="jet"`` differentiates exactly with Taylor jets;
        ``method="fd"`` uses central differences of the given ``order`` (2, 4, 6, 8) and ``step``
        (default: a step balancing truncation against rounding).
        """
        if method not in ("jet", "fd"):
            raise ValueError(f'method must be "jet" or "fd", got {method!r}')
        if step is not None:
            step = float(step)
        return self._core.bracket_matrix(_vector("alpha", alpha, 2), int(degree), method, int(order), step)

    def det_l(self, alpha) -> float:
        """det L(alpha) = det(f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]]); independent of theta."""
        return self._core.det_l(_vector("alpha", alpha, 2))

    def det_l_dd(self, alpha) -> tuple[float, float]:
        """det L in double-double arithmetic, as its two words (hi, lo)."""
        return self._core.det_l_dd(_vector("alpha", alpha, 2))

    def det_l_grid(self, alpha_m1, alpha_p1) -> np.ndarray:
        """det L on a grid, shape (len(alpha_p1), len(alpha_m1)): entry [i, j] is at
        (alpha_m1[j], alpha_p1[i]). Runs in parallel with the GIL released."""
        return self._core.det_l_grid(_axis("alpha_m1", alpha_m1), _axis("alpha_p1", alpha_p1))

    def singular_values(self, alpha, degree: int = 3) -> np.ndarray:
        """Singular values, largest first, of the degree-3 (5 columns) or degree-4 (9 columns) family."""
        return self._core.singular_values(_vector("alpha", alpha, 2), int(degree))


def _as_fraction(name: str, value: RationalLike) -> Fraction:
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


def det_l_straight_exact(nu: RationalLike, k: RationalLike, ko: RationalLike) -> Fraction:
    """The exact det L at the straight shape, for rational nu > 0, k > 0 and ko.

    Computed by the same jets as :meth:`Swimmer.det_l`, in exact rational arithmetic.
    """
    fr = [_as_fraction(n, v) for n, v in (("nu", nu), ("k", k), ("ko", ko))]
    num, den = _core.det_l_straight_exact(*(f"{f.numerator}/{f.denominator}" for f in fr))
    return Fraction(int(num), int(den))
