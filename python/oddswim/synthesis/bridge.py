"""The bridge from the swimmer to the Cartan group: the exact graded isomorphism from the
nilpotent model at the straight shape (:func:`oddswim.structure.nilpotent`) onto the canonical
Cartan frame, the metric's scale in chi, the nilpotent model's own geodesics and the dilations.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import math
from fractions import Fraction
from typing import Dict, List, Tuple

import numpy as np

from .. import structure
from .._args import RationalLike, _floats, as_fraction

__all__ = ["CartanIsomorphism", "cartan_isomorphism", "nilpotent_geodesic", "chi_frame_change", "dilate",
           "WEIGHTS"]

# The weights of (x, y, z, v, w) under the dilations are those of the adapted coordinates.
WEIGHTS = structure.WEIGHTS
Polynomial = Dict[Tuple[int, ...], Fraction]   # structure.Polynomial, with exponents built at run time


def _monomials(weight: int) -> List[Tuple[int, ...]]:
    return [e for e in itertools.product(range(4), repeat=5) if sum(a * w for a, w in zip(e, WEIGHTS)) == weight]


def _cartan_frame(x, y) -> list:
    """X1, ..., X5 of the canonical model at (x, y), in any arithmetic (sympy, Fraction, float)."""
    r2 = x * x + y * y
    return [[1, 0, -y / 2, 0, -r2 / 2], [0, 1, x / 2, r2 / 2, 0], [0, 0, 1, x, y], [0, 0, 0, 1, 0], [0, 0, 0, 0, 1]]


def _sympy_monomial(y, e):
    import sympy as sp

    return sp.Mul(*[v ** a for v, a in zip(y, e)])


@dataclasses.dataclass(frozen=True)
class CartanIsomorphism:
    """The graded isomorphism Psi from the swimmer's nilpotent model at q_e onto the canonical
    Cartan frame: Psi_* f1hat = X1 and Psi_* f2hat = X2, hence the same for every bracket.

    ``components[j]`` is Psi_j(y1, ..., y5), of weighted degree WEIGHTS[j], as {exponents:
    coefficient} with exact Fractions; y are the model's adapted coordinates y = L^-1 (q - q_e).
    Its linear part is the identity, so a covector p at y = 0 is the Cartan covector
    (h1, ..., h5) = p. The model's metric makes f1, f2 orthonormal (W = I); in a fixed frame a
    change of chi = ko/k multiplies the co-metric, and so the Hamiltonian, by 1 + chi^2.
    """

    nu: Fraction
    k: Fraction
    ko: Fraction
    components: Tuple[Polynomial, ...]

    def __call__(self, y) -> np.ndarray:
        """Psi at points of the adapted coordinates.

        Parameters
        ----------
        y : array_like, shape (..., 5)
            Points (y1, ..., y5).

        Returns
        -------
        numpy.ndarray, shape (..., 5)
            Their images (x, y, z, v, w) in the canonical coordinates.

        Raises
        ------
        ValueError
            If the last axis is not of length 5 or a value is not finite.

        Examples
        --------
        >>> psi = cartan_isomorphism(2, 1, 0)
        >>> psi([0.0, 0.0, 1.0, 2.0, 3.0])       # the identity on the top layers at y1 = y2 = 0
        array([0., 0., 1., 2., 3.])
        """
        pts = _points5("y", y)
        return np.stack([_evaluate(c, pts) for c in self.components], axis=-1)

    def inverse(self, q) -> np.ndarray:
        """Psi^-1: canonical coordinates back to the adapted ones, layer by layer (Psi_j is y_j
        plus a polynomial in coordinates of lower weight).

        Parameters
        ----------
        q : array_like, shape (..., 5)
            Points (x, y, z, v, w).

        Returns
        -------
        numpy.ndarray, shape (..., 5)
            The points y with Psi(y) = q.

        Raises
        ------
        ValueError
            If the last axis is not of length 5 or a value is not finite.

        Examples
        --------
        >>> psi = cartan_isomorphism(2, 1, 0)
        >>> q = np.array([0.3, -0.2, 0.1, 0.05, -0.02])
        >>> np.allclose(psi(psi.inverse(q)), q, atol=1e-15)
        True
        """
        pts = _points5("q", q)
        y = np.zeros_like(pts)
        for j, comp in enumerate(self.components):
            own = tuple(int(m == j) for m in range(5))
            rest = {e: c for e, c in comp.items() if e != own}
            y[..., j] = (pts[..., j] - _evaluate(rest, y)) / float(comp[own])
        return y

    def covector(self, p) -> Tuple[Tuple[float, float, float, float], float]:
        """The Cartan geodesic of a covector of the model at y = 0: its pendulum at t = 0 and
        its speed s, so that the model's geodesic of p at time t is the unit-speed Cartan
        geodesic at arc length s t (through Psi).

        Parameters
        ----------
        p : array_like, shape (5,)
            A covector at y = 0, with (p1, p2) != 0.

        Returns
        -------
        (theta0, c0, alpha, beta), s

        Raises
        ------
        ValueError
            If p is not five finite numbers or (p1, p2) = 0 (an abnormal direction).

        Examples
        --------
        >>> cov, s = cartan_isomorphism(2, 1, 0).covector([0.0, 2.0, 1.0, 0.0, -2.0])
        >>> [round(v, 12) for v in cov], s
        ([1.570796326795, 0.5, 1.0, 0.0], 2.0)
        """
        h = _covector5(p)
        s = math.hypot(h[0], h[1])
        if s == 0:
            raise ValueError(f"p must have (p1, p2) != 0 (the normal geodesics), got {list(h)}")
        alpha = math.hypot(h[3], h[4]) / s
        beta = math.atan2(h[3], -h[4]) if alpha > 0 else 0.0
        return (math.atan2(h[1], h[0]), float(h[2] / s), alpha, beta), s


def _points5(name: str, value) -> np.ndarray:
    pts = _floats(name, value)
    if pts.shape[-1:] != (5,) or not np.all(np.isfinite(pts)):
        raise ValueError(f"{name} must be finite points of shape (..., 5), got shape {pts.shape}")
    return pts


def _covector5(value) -> np.ndarray:
    p = _floats("p", value)
    if p.shape != (5,) or not np.all(np.isfinite(p)):
        raise ValueError(f"p must be five finite numbers, got {value!r}")
    return p


def _evaluate(poly: Polynomial, pts: np.ndarray) -> np.ndarray:
    out = np.zeros(pts.shape[:-1])
    for e, c in poly.items():
        out = out + float(c) * np.prod(pts ** np.array(e), axis=-1)
    return out


@functools.lru_cache(maxsize=32)
def _isomorphism(nu: Fraction, k: Fraction, ko: Fraction) -> Tuple[Polynomial, ...]:
    import sympy as sp  # exact linear algebra over the rationals

    y, f = _sympy_fields(structure.nilpotent(nu, k, ko))
    unknowns = [sp.symbols(f"c{j}_0:{len(_monomials(w))}") for j, w in enumerate(WEIGHTS)]
    psi = [sum((c * _sympy_monomial(y, e) for c, e in zip(cs, _monomials(w))), sp.Integer(0))
           for cs, w in zip(unknowns, WEIGHTS)]
    frame = _cartan_frame(psi[0], psi[1])   # X1, X2 at Psi(y)
    solved: dict = {}
    # Psi_* fi = Xi, layer by layer: each layer's equations are linear once the lower ones are known.
    for layer in ((0, 1), (2,), (3, 4)):
        eqs = []
        for j in layer:
            for i in range(2):
                lhs = sum(sp.diff(psi[j], y[m]) * f[i][m] for m in range(5))
                eqs += sp.Poly(sp.expand(sp.sympify(lhs - frame[i][j]).subs(solved)), *y).coeffs()
        names = [c for j in layer for c in unknowns[j]]
        found = sp.linsolve(eqs, names)
        if len(found) != 1:
            raise RuntimeError(f"no graded isomorphism at (nu, k, ko) = ({nu}, {k}, {ko}) in layer {layer}")
        values = next(iter(found))
        if any(v.free_symbols for v in values):
            raise RuntimeError(f"the graded isomorphism is not unique in layer {layer}")
        solved.update(zip(names, values))
    out = []
    for j in range(5):
        poly = sp.Poly(sp.expand(psi[j].subs(solved)), *y)
        out.append({tuple(int(a) for a in e): Fraction(int(c.p), int(c.q)) for e, c in zip(poly.monoms(), poly.coeffs())})
    return tuple(out)


def cartan_isomorphism(nu: RationalLike = 2, k: RationalLike = 1, ko: RationalLike = 0) -> CartanIsomorphism:
    """The exact graded isomorphism from the swimmer's nilpotent model at q_e onto the Cartan group.

    The nilpotent fields f1hat, f2hat of :func:`oddswim.structure.nilpotent` generate a free
    nilpotent Lie algebra of step 3 and growth (2, 3, 5), like the canonical fields
    X1 = d_x - y/2 d_z - (x^2 + y^2)/2 d_w and X2 = d_y + x/2 d_z + (x^2 + y^2)/2 d_v. The map
    Psi with Psi_* fi_hat = Xi is solved for exactly, weight by weight (it is unique, and the
    identity plus polynomial terms of the same weight).

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals, nu > 0, nu != 1 and k > 0.

    Returns
    -------
    CartanIsomorphism

    Raises
    ------
    ValueError
        For a float or a malformed rational, nu <= 0, nu = 1 or k <= 0.

    Examples
    --------
    >>> psi = cartan_isomorphism(2, 1, 0)
    >>> sorted(psi.components[2].items())          # z = y3 + 17/20 (y1^2 - y2^2)
    [((0, 0, 1, 0, 0), Fraction(1, 1)), ((0, 2, 0, 0, 0), Fraction(-17, 20)), ((2, 0, 0, 0, 0), Fraction(17, 20))]
    """
    nu_f, k_f, ko_f = as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko)
    return CartanIsomorphism(nu_f, k_f, ko_f, _isomorphism(nu_f, k_f, ko_f))


def chi_frame_change(k: RationalLike, ko: RationalLike) -> Tuple[Tuple[Fraction, ...], ...]:
    """The change of adapted coordinates between odd modulus ko and 0: y_0 = A y_chi, exactly.

    With chi = ko / k the fields are f(chi) = f(0) M, M = [[1, chi], [-chi, 1]], so that
    L(chi) = L(0) A with A = diag(M, 1 + chi^2, (1 + chi^2) M) (a bracket of degree d picks up
    det M = 1 + chi^2 per degree above 1). M M^T = (1 + chi^2) I: the co-metric, and with it the
    Hamiltonian of every covector, is 1 + chi^2 times its chi = 0 value. A geodesic of covector p
    at chi is the chi = 0 geodesic of p run 1 + chi^2 times faster, and its conjugate and cut
    times are 1 / (1 + chi^2) of the chi = 0 ones, in the model's time (1 / sqrt(1 + chi^2) in arc
    length): chi is a metric scale of the nilpotent problem.

    Parameters
    ----------
    k, ko : int, Fraction or str
        The even and odd moduli, k > 0.

    Returns
    -------
    tuple of 5 rows of 5 Fractions

    Raises
    ------
    ValueError
        For a float or a malformed rational, or k <= 0.

    Examples
    --------
    >>> A = chi_frame_change(1, "1/2")
    >>> [str(v) for v in A[0]], str(A[2][2]), [str(v) for v in A[3]]
    (['1', '1/2', '0', '0', '0'], '5/4', ['0', '0', '0', '5/4', '5/8'])
    """
    k_f, ko_f = as_fraction("k", k), as_fraction("ko", ko)
    if k_f <= 0:
        raise ValueError(f"k must be positive, got {k}")
    chi = ko_f / k_f
    d = 1 + chi * chi
    zero, one = Fraction(0), Fraction(1)
    return ((one, chi, zero, zero, zero), (-chi, one, zero, zero, zero), (zero, zero, d, zero, zero),
            (zero, zero, zero, d, d * chi), (zero, zero, zero, -d * chi, d))


def _sympy_fields(n: "structure.Nilpotent"):
    import sympy as sp

    y = sp.symbols("y1:6")
    f = [[sum((sp.Rational(c.numerator, c.denominator) * _sympy_monomial(y, e)
               for e, c in n.hat[i][j].items()), sp.Integer(0)) for j in range(1, 6)] for i in (1, 2)]
    return y, f


@functools.lru_cache(maxsize=32)
def _nilpotent_hamiltonian_flow(nu: Fraction, k: Fraction, ko: Fraction):
    """(q, p)' of H = (<p, f1hat>^2 + <p, f2hat>^2) / 2, as a numpy function made by sympy."""
    import sympy as sp

    y, f = _sympy_fields(structure.nilpotent(nu, k, ko))
    p = sp.symbols("p1:6")
    h = [sum(pi * fi for pi, fi in zip(p, f[i])) for i in range(2)]
    ham = (h[0] ** 2 + h[1] ** 2) / 2
    field = sp.lambdify([y, p], [sp.diff(ham, v) for v in p] + [-sp.diff(ham, v) for v in y], "numpy")
    return lambda _t, state: np.array(field(state[:5], state[5:]), dtype=float)


def nilpotent_geodesic(nu: RationalLike, k: RationalLike, ko: RationalLike, p, t) -> np.ndarray:
    """A normal geodesic of the swimmer's nilpotent model at q_e, in its adapted coordinates.

    The Hamiltonian is H = (h1^2 + h2^2) / 2 with hi = <p, fi_hat(y)> (the energy problem with
    W = I, without its drift), integrated from y = 0 by scipy's DOP853 at rtol 1e-13.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        The model's rational parameters.
    p : array_like, shape (5,)
        The covector at y = 0.
    t : array_like, shape (m,)
        Increasing times >= 0.

    Returns
    -------
    numpy.ndarray, shape (m, 5)
        y at the times.

    Raises
    ------
    ValueError
        For bad parameters, a p that is not five finite numbers, or times not increasing.

    Examples
    --------
    >>> y = nilpotent_geodesic(2, 1, 0, [1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 2.0])
    >>> q = cartan_isomorphism(2, 1, 0)(y[1])       # the line x = t, with w' = -x^2 / 2
    >>> np.allclose(q, [2.0, 0.0, 0.0, 0.0, -4 / 3], atol=1e-12)
    True
    """
    from scipy.integrate import solve_ivp

    p0 = _covector5(p)
    times = np.asarray(t, dtype=float).ravel()
    if times.size == 0 or not np.all(np.isfinite(times)) or times[0] < 0 or np.any(np.diff(times) < 0):
        raise ValueError(f"t must be finite, non-negative and sorted, got {t!r}")
    rhs = _nilpotent_hamiltonian_flow(as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko))
    if times[-1] == 0:
        return np.zeros((times.size, 5))
    sol = solve_ivp(rhs, (0.0, times[-1]), np.concatenate([np.zeros(5), p0]), method="DOP853", rtol=1e-13,
                    atol=1e-15, t_eval=times)
    if not sol.success:
        raise RuntimeError(f"DOP853 failed: {sol.message}")
    return sol.y[:5].T


def dilate(q, lam: float) -> np.ndarray:
    """The Cartan group's dilation (x, y, z, v, w) -> (l x, l y, l^2 z, l^3 v, l^3 w).

    It maps the geodesic of (theta0, c0, alpha, beta) to that of (theta0, c0 / l, alpha / l^2,
    beta), with arc lengths multiplied by l.

    Parameters
    ----------
    q : array_like, shape (..., 5)
        Points in the canonical coordinates.
    lam : float or array_like
        The factor l > 0, one for all points or one per point (shape (...)).

    Returns
    -------
    numpy.ndarray, shape (..., 5)

    Raises
    ------
    ValueError
        If the last axis of q is not of length 5, a value is not finite, or a factor is not
        positive.

    Examples
    --------
    >>> dilate([1.0, 1.0, 1.0, 1.0, 1.0], 2.0)
    array([2., 2., 4., 8., 8.])
    """
    pts = _points5("q", q)
    lam_a = _floats("lam", lam)
    if not np.all(lam_a > 0) or not np.all(np.isfinite(lam_a)):
        raise ValueError(f"lam must be positive and finite, got {lam!r}")
    return pts * lam_a[..., None] ** np.array(WEIGHTS, dtype=float)


