"""Formulas printed in the paper, transcribed as they stand, so that the engine's results can be
set against them (:mod:`oddswim.reproduce` and the tests). Nothing here is used to compute a result.

The paper: R. Attanasi, G. Napoli, M. Zoppello, "Odd elasticity in a three-link microswimmer:
feedback equivalence, global controllability, and the cost of non-reciprocity". Equation labels
below are the paper's. All functions take exact Fractions (``xi = 1`` gives the package's units,
``eta = nu``).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable, Dict, Optional, Tuple

F = Fraction


def det_l(nu, k, ko) -> Fraction:
    """Eq. (detL) with xi = 1: det L at the straight shape, as printed.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals (anything Fraction accepts).

    Returns
    -------
    Fraction

    Raises
    ------
    ZeroDivisionError
        At nu = 0.

    Examples
    --------
    >>> det_l(2, 1, "3/5")      # the engine's det_l_straight_exact gives the same
    Fraction(668046171592224, 6103515625)
    """
    nu, k, ko = F(nu), F(k), F(ko)
    return 26873856 * (nu - 1) ** 2 * (19 * nu + 45) * (11 * nu**2 - 14 * nu + 11) * (k**2 + ko**2) ** 5 / (625 * nu**12)


#: Table 2's full-model ratios J*(chi)/J*(0) and the closed-form values its caption quotes.
TABLE2_CHI = (0.0, 0.3, 0.6, 1.0)
TABLE2_FULL = (1.000, 0.787, 0.657, 0.571)
TABLE2_CLOSED_FORM = (1.000, 0.79, 0.66, 0.57)


# ------------------------------------------------------------------ Appendix B (eqs. f1hat3-5, f2hat3-5)

def _den3(e, x, k, o):
    return 10 * (k**2 + o**2) * (e - x)


def _den45(e, x, k, o):
    return 600 * (k**2 + o**2) ** 2 * (e - x) * (19 * e + 45 * x) * (11 * e**2 - 14 * e * x + 11 * x**2)


def f1hat3(y1, y2, e, x, k, o):
    """Eq. (f1hat3) as printed: a component of Appendix B's nilpotent fields.

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates the printed component depends on.
    e, x : Fraction
        The drag coefficients eta and xi (the package's units: x = 1, e = nu).
    k, o : Fraction
        The stiffness k and the odd modulus ko.

    Returns
    -------
    Fraction
        (A float if any argument is one.)

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes (e = x, isotropic drag, among them).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> f1hat3(F(1), F(0), F(2), F(1), F(1), F(0))
    Fraction(-17, 10)
    """
    return (y2 * e * (-5 * k**2 + 8 * k * o - 5 * o**2) + y2 * (5 * k**2 + 18 * k * o + 5 * o**2) * x
            - y1 * (k - o) * (k + o) * (4 * e + 9 * x)) / _den3(e, x, k, o)


def f2hat3(y1, y2, e, x, k, o):
    """Eq. (f2hat3) as printed: a component of Appendix B's nilpotent fields.

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates the printed component depends on.
    e, x : Fraction
        The drag coefficients eta and xi (the package's units: x = 1, e = nu).
    k, o : Fraction
        The stiffness k and the odd modulus ko.

    Returns
    -------
    Fraction
        (A float if any argument is one.)

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes (e = x, isotropic drag, among them).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> f2hat3(F(1), F(0), F(2), F(1), F(1), F(0))
    Fraction(1, 2)
    """
    return (y1 * e * (5 * k**2 + 8 * k * o + 5 * o**2) + y1 * (-5 * k**2 + 18 * k * o - 5 * o**2) * x
            + y2 * (k - o) * (k + o) * (4 * e + 9 * x)) / _den3(e, x, k, o)


def f1hat4(y1, y2, e, x, k, o):
    """Eq. (f1hat4) as printed: a component of Appendix B's nilpotent fields.

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates the printed component depends on.
    e, x : Fraction
        The drag coefficients eta and xi (the package's units: x = 1, e = nu).
    k, o : Fraction
        The stiffness k and the odd modulus ko.

    Returns
    -------
    Fraction
        (A float if any argument is one.)

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes (e = x, isotropic drag, among them).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> f1hat4(F(1), F(0), F(2), F(1), F(1), F(0))
    Fraction(13273, 4980)
    """
    kk = (k - o) * (k + o)
    t1 = -y1**2 * kk * (2400 * e**4 * (15 * k**2 - 8 * k * o + 15 * o**2)
                        - e**3 * (1083359 * k**2 + 2249018 * k * o + 1083359 * o**2) * x
                        + 2 * e**2 * (80651 * k**2 + 153002 * k * o + 80651 * o**2) * x**2
                        + e * (2896097 * k**2 + 5414294 * k * o + 2896097 * o**2) * x**3
                        - 40 * (48256 * k**2 + 82687 * k * o + 48256 * o**2) * x**4)
    t2 = y2**2 * kk * (2400 * e**4 * (5 * k**2 - 8 * k * o + 5 * o**2)
                       + e**3 * (846209 * k**2 - 2249018 * k * o + 846209 * o**2) * x
                       + 2 * e**2 * (263599 * k**2 + 153002 * k * o + 263599 * o**2) * x**2
                       + e * (-3466847 * k**2 + 5414294 * k * o - 3466847 * o**2) * x**3
                       + 40 * (52576 * k**2 - 82687 * k * o + 52576 * o**2) * x**4)
    t3 = 2 * y1 * y2 * (-300 * e**4 * (59 * k**4 - 160 * k**3 * o + 246 * k**2 * o**2 - 160 * k * o**3 + 59 * o**4)
                        + e**3 * (974209 * k**4 - 237150 * k**3 * o - 2549618 * k**2 * o**2 - 237150 * k * o**3
                                  + 974209 * o**4) * x
                        + 2 * e**2 * (131399 * k**4 + 344250 * k**3 * o + 568802 * k**2 * o**2 + 344250 * k * o**3
                                      + 131399 * o**4) * x**2
                        - e * (3224047 * k**4 + 570750 * k**3 * o - 4380494 * k**2 * o**2 + 570750 * k * o**3
                               + 3224047 * o**4) * x**3
                        + 20 * (99157 * k**4 + 8640 * k**3 * o - 132434 * k**2 * o**2 + 8640 * k * o**3
                                + 99157 * o**4) * x**4)
    return (t1 + t2 + t3) / _den45(e, x, k, o)


def f1hat5(y1, y2, e, x, k, o):
    """Eq. (f1hat5) as printed: a component of Appendix B's nilpotent fields (it disagrees with the engine where ko != 0: see :func:`f1hat5_corrected`).

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates the printed component depends on.
    e, x : Fraction
        The drag coefficients eta and xi (the package's units: x = 1, e = nu).
    k, o : Fraction
        The stiffness k and the odd modulus ko.

    Returns
    -------
    Fraction
        (A float if any argument is one.)

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes (e = x, isotropic drag, among them).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> f1hat5(F(1), F(0), F(2), F(1), F(1), F(0))
    Fraction(-12623, 4980)
    """
    kk = (k - o) * (k + o)
    t0 = 600 * e**4 * (4 * y1 * kk + y2 * (5 * k**2 - 8 * k * o + 5 * o**2)) * (
        4 * y1 * kk - y2 * (15 * k**2 - 8 * k * o + 15 * o**2))
    t1 = -e**3 * (2 * y1 * y2 * kk * (846209 * k**2 + 2249018 * k * o + 846209 * o**2)
                  + y1**2 * (679609 * k**4 + 3621986 * k**3 * o + 5857254 * k**2 * o**2 + 3621986 * k * o**3
                             + 679609 * o**4)
                  + y2**2 * (980209 * k**4 + 237150 * k**3 * o - 2537618 * k**2 * o**2 + 237150 * k * o**3
                             + 980209 * o**4)) * x
    t2 = -2 * e**2 * (2 * y1 * y2 * kk * (263599 * k**2 - 153002 * k * o + 263599 * o**2)
                      + y2**2 * (33899 * k**4 - 344250 * k**3 * o + 373802 * k**2 * o**2 - 344250 * k * o**3
                                 + 33899 * o**4)
                      + y1**2 * (449699 * k**4 + 710146 * k**3 * o + 593394 * k**2 * o**2 + 710146 * k * o**3
                                 + 449699 * o**4)) * x**2
    t3 = e * (2 * y1 * y2 * kk * (3466847 * k**2 + 5414294 * k * o + 3466847 * o**2)
              + y2**2 * (2949247 * k**4 - 570750 * k**3 * o - 4930094 * k**2 * o**2 - 570750 * k * o**3
                         + 2949247 * o**4)
              + y1**2 * (3983047 * k**4 + 13296638 * k**3 * o + 18794682 * k**2 * o**2 + 13296638 * k * o**3
                         + 3983047 * o**4)) * x**3
    t4 = -80 * (y1**2 * (8 * k**2 + 11 * k * o + 8 * o**2) * (3896 * k**2 + 7517 * k * o + 3896 * o**2)
                + y1 * y2 * kk * (52576 * k**2 + 82687 * k * o + 52576 * o**2)
                + y2**2 * (22933 * k**4 - 2160 * k**3 * o - 36821 * k**2 * o**2 - 2160 * k * o**3
                           + 22933 * o**4)) * x**4
    return (t0 + t1 + t2 + t3 + t4) / _den45(e, x, k, o)


def f1hat5_corrected(y1, y2, e, x, k, o):
    """Eq. (f1hat5) with one sign changed, not as printed: the factor (15k^2 - 8 k k_o + 15 k_o^2)
    of its eta^4 term read as (15k^2 + 8 k k_o + 15 k_o^2). With this change, and k_o -> -k_o
    as for every other component, it equals the engine's truncation exactly (tests).

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates.
    e, x : Fraction
        eta and xi.
    k, o : Fraction
        The stiffness and the odd modulus.

    Returns
    -------
    Fraction

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes.

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> args = (F(0), F(1), F(2), F(1), F(1))
    >>> f1hat5_corrected(*args, F(0)) == f1hat5(*args, F(0))     # the change is odd in ko
    True
    >>> f1hat5_corrected(*args, F(1, 2)) == f1hat5(*args, F(1, 2))
    False
    """
    kk = (k - o) * (k + o)
    wrong = 600 * e**4 * (4 * y1 * kk + y2 * (5 * k**2 - 8 * k * o + 5 * o**2)) * (
        4 * y1 * kk - y2 * (15 * k**2 - 8 * k * o + 15 * o**2))
    right = 600 * e**4 * (4 * y1 * kk + y2 * (5 * k**2 - 8 * k * o + 5 * o**2)) * (
        4 * y1 * kk - y2 * (15 * k**2 + 8 * k * o + 15 * o**2))
    return f1hat5(y1, y2, e, x, k, o) + (right - wrong) / _den45(e, x, k, o)


def f2hat4(y1, y2, e, x, k, o):
    """Eq. (f2hat4) as printed: a component of Appendix B's nilpotent fields.

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates the printed component depends on.
    e, x : Fraction
        The drag coefficients eta and xi (the package's units: x = 1, e = nu).
    k, o : Fraction
        The stiffness k and the odd modulus ko.

    Returns
    -------
    Fraction
        (A float if any argument is one.)

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes (e = x, isotropic drag, among them).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> f2hat4(F(1), F(0), F(2), F(1), F(1), F(0))
    Fraction(17663, 4980)
    """
    kk = (k - o) * (k + o)
    t0 = 600 * e**4 * ((5 * y1 + 4 * y2) * k**2 + 8 * y1 * k * o + (5 * y1 - 4 * y2) * o**2) * (
        (15 * y1 - 4 * y2) * k**2 - 8 * y1 * k * o + (15 * y1 + 4 * y2) * o**2)
    t1 = e**3 * (2 * y1 * y2 * kk * (846209 * k**2 - 2249018 * k * o + 846209 * o**2)
                 + y2**2 * (679609 * k**4 - 3621986 * k**3 * o + 5857254 * k**2 * o**2 - 3621986 * k * o**3
                            + 679609 * o**4)
                 + y1**2 * (980209 * k**4 - 237150 * k**3 * o - 2537618 * k**2 * o**2 - 237150 * k * o**3
                            + 980209 * o**4)) * x
    t2 = 2 * e**2 * (2 * y1 * y2 * kk * (263599 * k**2 + 153002 * k * o + 263599 * o**2)
                     + y1**2 * (33899 * k**4 + 344250 * k**3 * o + 373802 * k**2 * o**2 + 344250 * k * o**3
                                + 33899 * o**4)
                     + y2**2 * (449699 * k**4 - 710146 * k**3 * o + 593394 * k**2 * o**2 - 710146 * k * o**3
                                + 449699 * o**4)) * x**2
    t3 = -e * (2 * y1 * y2 * kk * (3466847 * k**2 - 5414294 * k * o + 3466847 * o**2)
               + y1**2 * (2949247 * k**4 + 570750 * k**3 * o - 4930094 * k**2 * o**2 + 570750 * k * o**3
                          + 2949247 * o**4)
               + y2**2 * (3983047 * k**4 - 13296638 * k**3 * o + 18794682 * k**2 * o**2 - 13296638 * k * o**3
                          + 3983047 * o**4)) * x**3
    t4 = 80 * (y2**2 * (8 * k**2 - 11 * k * o + 8 * o**2) * (3896 * k**2 - 7517 * k * o + 3896 * o**2)
               + y1 * y2 * kk * (52576 * k**2 - 82687 * k * o + 52576 * o**2)
               + y1**2 * (22933 * k**4 + 2160 * k**3 * o - 36821 * k**2 * o**2 + 2160 * k * o**3
                          + 22933 * o**4)) * x**4
    return (t0 + t1 + t2 + t3 + t4) / _den45(e, x, k, o)


def f2hat5(y1, y2, e, x, k, o):
    """Eq. (f2hat5) as printed: a component of Appendix B's nilpotent fields.

    Parameters
    ----------
    y1, y2 : Fraction
        The adapted coordinates the printed component depends on.
    e, x : Fraction
        The drag coefficients eta and xi (the package's units: x = 1, e = nu).
    k, o : Fraction
        The stiffness k and the odd modulus ko.

    Returns
    -------
    Fraction
        (A float if any argument is one.)

    Raises
    ------
    ZeroDivisionError
        Where a printed denominator vanishes (e = x, isotropic drag, among them).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> f2hat5(F(1), F(0), F(2), F(1), F(1), F(0))
    Fraction(-15703, 4980)
    """
    kk = (k - o) * (k + o)
    t1 = y2**2 * kk * (2400 * e**4 * (15 * k**2 + 8 * k * o + 15 * o**2)
                       + e**3 * (-1083359 * k**2 + 2249018 * k * o - 1083359 * o**2) * x
                       + 2 * e**2 * (80651 * k**2 - 153002 * k * o + 80651 * o**2) * x**2
                       + e * (2896097 * k**2 - 5414294 * k * o + 2896097 * o**2) * x**3
                       - 40 * (48256 * k**2 - 82687 * k * o + 48256 * o**2) * x**4)
    t2 = -y1**2 * kk * (2400 * e**4 * (5 * k**2 + 8 * k * o + 5 * o**2)
                        + e**3 * (846209 * k**2 + 2249018 * k * o + 846209 * o**2) * x
                        + 2 * e**2 * (263599 * k**2 - 153002 * k * o + 263599 * o**2) * x**2
                        - e * (3466847 * k**2 + 5414294 * k * o + 3466847 * o**2) * x**3
                        + 40 * (52576 * k**2 + 82687 * k * o + 52576 * o**2) * x**4)
    t3 = 2 * y1 * y2 * (300 * e**4 * (59 * k**4 + 160 * k**3 * o + 246 * k**2 * o**2 + 160 * k * o**3 + 59 * o**4)
                        - e**3 * (974209 * k**4 + 237150 * k**3 * o - 2549618 * k**2 * o**2 + 237150 * k * o**3
                                  + 974209 * o**4) * x
                        - 2 * e**2 * (131399 * k**4 - 344250 * k**3 * o + 568802 * k**2 * o**2 - 344250 * k * o**3
                                      + 131399 * o**4) * x**2
                        + e * (3224047 * k**4 - 570750 * k**3 * o - 4380494 * k**2 * o**2 - 570750 * k * o**3
                               + 3224047 * o**4) * x**3
                        - 20 * (99157 * k**4 - 8640 * k**3 * o - 132434 * k**2 * o**2 - 8640 * k * o**3
                                + 99157 * o**4) * x**4)
    return (t1 + t2 + t3) / _den45(e, x, k, o)


def _one(y1, y2, e, x, k, o):
    return F(1)


def _zero(y1, y2, e, x, k, o):
    return F(0)


#: Appendix B as printed: (field i, component j) -> the printed polynomial in (y1, y2).
APPENDIX_B: Dict[Tuple[int, int], Callable] = {
    (1, 1): _one, (1, 2): _zero, (1, 3): f1hat3, (1, 4): f1hat4, (1, 5): f1hat5,
    (2, 1): _zero, (2, 2): _one, (2, 3): f2hat3, (2, 4): f2hat4, (2, 5): f2hat5,
}


def appendix_b_coefficients(i: int, j: int, nu, k, ko, f: Optional[Callable] = None) -> Dict[Tuple[int, ...], Fraction]:
    """A printed component of Appendix B as its coefficients: {exponents of (y1..y5): coefficient}
    at (eta, xi) = (nu, 1).

    The printed components are polynomials in y1, y2 only (constant, linear or quadratic), so
    their coefficients follow exactly from values at a few points.

    Parameters
    ----------
    i : int
        The field, 1 or 2.
    j : int
        The component, 3, 4 or 5.
    nu, k, ko : int, Fraction or str
        Rationals.
    f : callable, optional
        A polynomial in place of the printed one, with the same signature (such as
        :func:`f1hat5_corrected`).

    Returns
    -------
    dict
        The non-zero coefficients.

    Raises
    ------
    KeyError
        For (i, j) outside Appendix B.

    Examples
    --------
    >>> appendix_b_coefficients(1, 3, 2, 1, 0)
    {(1, 0, 0, 0, 0): Fraction(-17, 10), (0, 1, 0, 0, 0): Fraction(-1, 2)}
    """
    f = APPENDIX_B[(i, j)] if f is None else f
    args = (F(nu), F(1), F(k), F(ko))

    def v(y1, y2):
        return f(F(y1), F(y2), *args)

    c0 = v(0, 0)
    a, b = v(1, 0) - c0, v(0, 1) - c0
    a2, b2 = v(-1, 0) - c0, v(0, -1) - c0  # linear: a2 = -a; quadratic: a2 = a
    lin1, quad1 = (a - a2) / 2, (a + a2) / 2
    lin2, quad2 = (b - b2) / 2, (b + b2) / 2
    mixed = v(1, 1) - c0 - a - b
    out = {(0, 0, 0, 0, 0): c0, (1, 0, 0, 0, 0): lin1, (0, 1, 0, 0, 0): lin2,
           (2, 0, 0, 0, 0): quad1, (0, 2, 0, 0, 0): quad2, (1, 1, 0, 0, 0): mixed}
    return {m: c for m, c in out.items() if c != 0}


def closed_form(chi, a, omega):
    """Eq. (closedform), as printed: J*(chi)/J*(0) = (a^2 + (omega - a|chi|)^2) / ((1 + chi^2)(a^2 + omega^2)).

    Parameters
    ----------
    chi, a, omega : float or Fraction
        The odd ratio, the relaxation rate and the frequency.

    Returns
    -------
    float or Fraction

    Raises
    ------
    ZeroDivisionError
        At a = omega = 0.

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> closed_form(F(1), F(1), F(1))
    Fraction(1, 4)
    """
    c = abs(chi)
    return (a**2 + (omega - a * c) ** 2) / ((1 + chi**2) * (a**2 + omega**2))
