"""The structure of the distribution D = span{f1, f2}: Sections 3 and 5 and Appendix B of the paper.

* :func:`growth_vector`: ranks of the flags D, D + [D, D], the degree-3 and degree-4 families at
  any shape, with the singular values that decide them.
* :func:`abnormal_basis`: the exact annihilator of span{f1, f2, [f1, f2]} at the straight shape,
  in the paper's normalisation; :func:`annihilator` at any shape.
* :func:`drift_brackets` and :func:`leibniz_residual`: [f0, f_i] lies in the flag.
* :func:`nilpotent`: the nilpotent approximation at q_e in linearly adapted coordinates, with
  exact rational coefficients taken from the rational jets, and its brackets.
* :func:`metric_scaling`: how the sub-Riemannian metric and co-metric scale with chi.
* :func:`weak_drift`: the weak-drift domain U = {alpha^T W alpha < 1}.
* :func:`sigma_through_fixed_shapes`: the values of nu where Sigma passes through a shape fixed by
  the reflection alpha -> -alpha ((0, pi) and (pi, 0) near nu = 1.1984), proved by enclosures;
  the step there is 5, not 4 (docs/structure-and-cost.md).

Fields are in the physical sign (see the package docstring); none of the results here depends on
that choice, except the signs of f1, f2 and the odd-degree brackets.
"""

from __future__ import annotations

import dataclasses
import itertools
from fractions import Fraction
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import Swimmer, _core, _floats, _vector
from ._args import RationalLike, as_fraction, control_weight, fraction_strings

__all__ = ["Growth", "growth_vector", "AbnormalBasis", "abnormal_basis", "annihilator", "drift_brackets",
           "leibniz_residual", "Nilpotent", "nilpotent", "WEIGHTS", "metric_scaling", "weak_drift",
           "FIXED_SHAPES", "FixedShapeCrossing", "sigma_through_fixed_shapes", "degree_five_singular_values"]

#: Bracket weights of the linearly adapted coordinates y = L^{-1}(q - q_e).
WEIGHTS: Tuple[int, ...] = (1, 1, 2, 3, 3)

Monomial = Tuple[int, int, int, int, int]
Polynomial = Dict[Monomial, Fraction]


def _swimmer(swimmer) -> Swimmer:
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    return swimmer


# ------------------------------------------------------------------------------- growth vector

@dataclasses.dataclass(frozen=True)
class Growth:
    """Ranks of the 2-, 3-, 5- and 9-column bracket families and their singular values.

    ``vector`` is the growth vector proper: the ranks up to the first that reaches 5, e.g.
    (2, 3, 5) at the straight shape and (2, 3, 4, 5) on Sigma.
    """

    ranks: Tuple[int, int, int, int]
    singular_values: Tuple[np.ndarray, ...]
    rel_tol: float

    @property
    def vector(self) -> Tuple[int, ...]:
        out = []
        for r in self.ranks:
            out.append(r)
            if r == 5:
                break
        return tuple(out)

    @property
    def step(self) -> Optional[int]:
        """The bracket degree at which the flag fills the tangent space (None: not within degree 4)."""
        return len(self.vector) if self.vector[-1] == 5 else None


def growth_vector(swimmer: Swimmer, alpha, rel_tol: float = 1e-9) -> Growth:
    """The growth vector of the distribution D = span(f1, f2) at the shape ``alpha``.

    A singular value counts towards the rank when it exceeds ``rel_tol`` times the largest
    singular value of its family. On Sigma the degree-3 family has s5/s1 at rounding level
    (about 1e-16), off Sigma at least about 1e-4 on the paper's parameters. Theta plays no role.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    alpha : array_like, shape (2,)
        The shape (alpha_m1, alpha_p1).
    rel_tol : float
        The relative rank threshold, in (0, 1).

    Returns
    -------
    Growth

    Raises
    ------
    ValueError
        If rel_tol is outside (0, 1) or alpha is not two finite numbers.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> growth_vector(Swimmer(nu=2.0), [0.0, 0.0]).vector     # the straight shape (Section 3)
    (2, 3, 5)
    """
    rel_tol = float(rel_tol)
    if not 0 < rel_tol < 1:
        raise ValueError(f"rel_tol must be in (0, 1), got {rel_tol}")
    ranks, sv = _core.growth_vector(_swimmer(swimmer)._core, _vector("alpha", alpha, 2), rel_tol)
    return Growth((ranks[0], ranks[1], ranks[2], ranks[3]), tuple(np.asarray(s) for s in sv), rel_tol)


# ----------------------------------------------------------------------------- abnormal covectors

@dataclasses.dataclass(frozen=True)
class AbnormalBasis:
    """The annihilator of span{f1, f2, [f1, f2]} at q_e, exactly.

    ``v1`` and ``v2`` are covectors (p1, ..., p5) normalised like the paper's:
    v1 has (p4, p5) = (0, 1) and v2 has (p4, p5) = (1, 0). ``ko_independent`` records that the
    same basis comes out at ``ko = 0`` and at every ``ko`` in ``checked_ko``.
    """

    v1: Tuple[Fraction, ...]
    v2: Tuple[Fraction, ...]
    ko_independent: bool
    checked_ko: Tuple[Fraction, ...]


def _basis_exact(nu: Fraction, k: Fraction, ko: Fraction):
    rows = _core.abnormal_basis_exact(*fraction_strings(nu, k, ko))
    return tuple(tuple(Fraction(int(n), int(d)) for n, d in row) for row in rows)


def abnormal_basis(nu: RationalLike, k: RationalLike, ko: RationalLike,
                   check_ko: Sequence[RationalLike] = (0, 1, "-7/3")) -> AbnormalBasis:
    """The exact abnormal covectors at the straight shape: the annihilator of span{f1, f2, [f1, f2]}.

    Computed from the exact rational jets of f1, f2 and [f1, f2] at q_e. The basis is computed
    again at every ``ko`` of ``check_ko``, to show that it does not depend on the odd modulus
    (the paper's rigidity theorem).

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals, nu > 0 and k > 0.
    check_ko : sequence of rationals
        The odd moduli at which the basis is compared.

    Returns
    -------
    AbnormalBasis

    Raises
    ------
    ValueError
        For a float or a malformed rational, nu <= 0 or k <= 0.

    Examples
    --------
    >>> b = abnormal_basis(2, 1, 0)
    >>> b.ko_independent, b.v1[3:], b.v2[3:]
    (True, (Fraction(0, 1), Fraction(1, 1)), (Fraction(1, 1), Fraction(0, 1)))
    """
    nu_f, k_f, ko_f = as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko)
    v1, v2 = _basis_exact(nu_f, k_f, ko_f)
    others = tuple(as_fraction("check_ko", c) for c in check_ko)
    same = all(_basis_exact(nu_f, k_f, c) == (v1, v2) for c in others)
    return AbnormalBasis(v1, v2, same, others)


def annihilator(swimmer: Swimmer, alpha, rel_tol: float = 1e-9) -> np.ndarray:
    """An orthonormal basis (rows) of the annihilator of span{f1, f2, [f1, f2]} at ``alpha``.

    Its dimension is 5 minus the rank of the flag: 2 wherever the flag has rank 3.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    alpha : array_like, shape (2,)
        The shape (alpha_m1, alpha_p1).
    rel_tol : float
        The relative rank threshold for the flag's singular values.

    Returns
    -------
    numpy.ndarray, shape (5 - rank, 5)

    Raises
    ------
    ValueError
        If alpha is not two finite numbers.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> import numpy as np
    >>> from oddswim import Swimmer
    >>> sw = Swimmer(nu=2.0)
    >>> a = annihilator(sw, [0.2, 0.1])
    >>> a.shape, bool(np.abs(a @ sw.bracket_matrix([0.2, 0.1], degree=2)).max() < 1e-12)
    ((2, 5), True)
    """
    cols = _swimmer(swimmer).bracket_matrix(alpha, degree=2)
    u, s, _ = np.linalg.svd(cols)
    rank = int(np.sum(s > rel_tol * s[0]))
    return u[:, rank:].T.copy()


def subspace_distance(a: np.ndarray, b: np.ndarray) -> float:
    """The largest principal-angle sine between the row spaces of two orthonormal bases."""
    if a.shape != b.shape:
        return float("inf")
    return float(np.linalg.norm(a.T @ a - b.T @ b, 2))


def drift_brackets(swimmer: Swimmer, alpha) -> np.ndarray:
    """The brackets [f0, f1] and [f0, f2] of the drift with the control fields at ``alpha``.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    alpha : array_like, shape (2,)
        The shape (alpha_m1, alpha_p1).

    Returns
    -------
    numpy.ndarray, shape (5, 2)

    Raises
    ------
    ValueError
        If alpha is not two finite numbers.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> drift_brackets(Swimmer(), [0.3, -0.1]).shape
    (5, 2)
    """
    return _core.drift_brackets(_swimmer(swimmer)._core, _vector("alpha", alpha, 2))


def leibniz_residual(swimmer: Swimmer, alpha) -> float:
    """How far [f0, f1] and [f0, f2] are from span{f1, f2, [f1, f2]}: the largest norm of the
    component orthogonal to the flag, relative to the bracket's own norm.

    The Leibniz step of the paper puts both drift brackets in the flag, so this is at rounding
    level at every shape.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    alpha : array_like, shape (2,)
        The shape (alpha_m1, alpha_p1).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If alpha is not two finite numbers.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> leibniz_residual(Swimmer(nu=2.0, ko=0.5), [0.7, -1.2]) < 1e-12
    True
    """
    flag = _swimmer(swimmer).bracket_matrix(alpha, degree=2)
    q, _ = np.linalg.qr(flag)
    out = 0.0
    for b in drift_brackets(swimmer, alpha).T:
        r = b - q @ (q.T @ b)
        out = max(out, float(np.linalg.norm(r) / max(np.linalg.norm(b), np.finfo(float).tiny)))
    return out


# --------------------------------------------------------------------------- nilpotent model

def _poly_field(terms) -> Dict[int, Polynomial]:
    out: Dict[int, Polynomial] = {j: {} for j in range(1, 6)}
    for comp, exps, (num, den) in terms:
        out[comp][tuple(exps)] = Fraction(int(num), int(den))
    return out


def _weight(mono: Monomial) -> int:
    return sum(e * w for e, w in zip(mono, WEIGHTS))


#: Right-normed words of the free algebra up to length 3 (L's columns) and all of length 4.
_FREE_WORDS = [(1,), (2,), (1, 2), (1, 1, 2), (2, 1, 2)]
_LENGTH4 = [w for w in itertools.product((1, 2), repeat=4)]


@dataclasses.dataclass(frozen=True)
class Nilpotent:
    """The nilpotent approximation of {f1, f2} at q_e, with exact rational coefficients.

    ``L`` is the 5 x 5 matrix (f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]]) at q_e (as rows of
    Fractions); the adapted coordinates are y = L^{-1}(q - q_e). ``adapted[i][j]`` is component
    j (1-5) of f_i in those coordinates to degree 3, as {exponents of (y1..y5): coefficient};
    ``hat[i][j]`` keeps the monomials of weight w_j - 1 (weights :data:`WEIGHTS`). ``brackets``
    maps right-normed words, (1, 1, 2) for [f1hat, [f1hat, f2hat]], to their exact polynomial
    fields; every word of length 4 is among them.
    """

    nu: Fraction
    k: Fraction
    ko: Fraction
    L: Tuple[Tuple[Fraction, ...], ...]
    adapted: Dict[int, Dict[int, Polynomial]]
    hat: Dict[int, Dict[int, Polynomial]]
    brackets: Dict[Tuple[int, ...], Dict[int, Polynomial]]
    det_at_origin: Fraction
    #: Exact ranks at y = 0 of {f1hat, f2hat}, with [f1hat, f2hat], with the degree-3 brackets
    #: (Gaussian elimination over the rationals, in the engine).
    growth_at_origin: Tuple[int, int, int]

    def value_at_origin(self, word: Tuple[int, ...]) -> List[Fraction]:
        """The value at y = 0 of the bracket of the nilpotent fields named by ``word``.

        Parameters
        ----------
        word : tuple of int
            A right-normed word in the letters 1 and 2: (1, 2) is [f1hat, f2hat].

        Returns
        -------
        list of Fraction
            Five components.

        Raises
        ------
        KeyError
            If the word is not among those computed (lengths 1 to 4).

        Examples
        --------
        >>> n = nilpotent(2, 1, 0)
        >>> n.value_at_origin((1,))
        [Fraction(1, 1), Fraction(0, 1), Fraction(0, 1), Fraction(0, 1), Fraction(0, 1)]
        """
        field = self.brackets[tuple(word)]
        return [field[j].get((0, 0, 0, 0, 0), Fraction(0)) for j in range(1, 6)]

    @property
    def growth(self) -> Tuple[int, int, int]:
        """Exact ranks at y = 0 of {f1hat, f2hat}, with [f1hat, f2hat], with the degree-3 brackets."""
        return self.growth_at_origin

    @property
    def length4_vanish(self) -> bool:
        """Every bracket [f_i, [f_j, [f_k, f_l]]] of the nilpotent fields is identically zero."""
        return all(not any(self.brackets[w][j] for j in range(1, 6)) for w in _LENGTH4)

    def lower_weight_terms(self) -> Dict[Tuple[int, int], Polynomial]:
        """Terms of the adapted fields below the homogeneous weight (w_j - 1 in component j).

        They are what makes linearly adapted coordinates non-privileged; the result is empty if the
        coordinates are privileged. It raises nothing.

        Returns
        -------
        dict
            ``{(i, j): {monomial: coefficient}}`` for field i, component j.

        Examples
        --------
        >>> isinstance(nilpotent(2, 1, 0).lower_weight_terms(), dict)
        True
        """
        out: Dict[Tuple[int, int], Polynomial] = {}
        for i in (1, 2):
            for j in range(1, 6):
                low = {m: c for m, c in self.adapted[i][j].items() if _weight(m) < WEIGHTS[j - 1] - 1}
                if low:
                    out[(i, j)] = low
        return out


def nilpotent(nu: RationalLike = 2, k: RationalLike = 1, ko: RationalLike = 0) -> Nilpotent:
    """The nilpotent approximation at the straight shape, exactly, for rational parameters.

    Linearly adapted coordinates y = L^-1 (q - q_e), the fields' expansions in them, their
    homogeneous parts of weight -1 (the nilpotent fields f1hat, f2hat), and every bracket of
    those up to length 4.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals, nu > 0, nu != 1 and k > 0.

    Returns
    -------
    Nilpotent

    Raises
    ------
    ValueError
        For a float or a malformed rational, nu <= 0, nu = 1 (no adapted frame) or k <= 0.

    Examples
    --------
    >>> n = nilpotent(2, 1, 0)
    >>> n.growth, n.length4_vanish     # the (2, 3, 5) model of Section 5
    ((2, 3, 5), True)
    """
    nu_f, k_f, ko_f = as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko)
    words = _FREE_WORDS[2:] + _LENGTH4
    nu_s, k_s, ko_s = fraction_strings(nu_f, k_f, ko_f)
    d = _core.nilpotent_exact(nu_s, k_s, ko_s, [list(w) for w in words])
    hat = {i + 1: _poly_field(t) for i, t in enumerate(d["hat"])}
    adapted = {i + 1: _poly_field(t) for i, t in enumerate(d["adapted"])}
    brackets: Dict[Tuple[int, ...], Dict[int, Polynomial]] = {(1,): hat[1], (2,): hat[2]}
    brackets.update({w: _poly_field(t) for w, t in zip(words, d["brackets"])})
    L = tuple(tuple(Fraction(int(n), int(dd)) for n, dd in row) for row in d["L"])
    num, den = d["det_at_origin"]
    r2, r3, r5 = (int(r) for r in d["growth_at_origin"])
    growth = (r2, r3, r5)
    return Nilpotent(nu_f, k_f, ko_f, L, adapted, hat, brackets, Fraction(int(num), int(den)), growth)


# ------------------------------------------------------------------------------- metric scaling

def metric_scaling(nu: float, k: float, chi: float, alpha) -> Tuple[float, float, float]:
    """How the sub-Riemannian structure at ``alpha`` scales between odd modulus chi k and 0.

    The metric that makes f1, f2 orthonormal, written in the chi = 0 frame, is ``g`` times the
    identity; the co-metric F F^T (the quadratic part of the Hamiltonian, eq. (H) with W = I) is
    ``h`` times its chi = 0 value. The model gives g = 1/(1 + chi^2) and h = 1 + chi^2.

    Parameters
    ----------
    nu, k : float
        Drag ratio and stiffness.
    chi : float
        The odd ratio ko / k.
    alpha : array_like, shape (2,)
        The shape.

    Returns
    -------
    g, h, residual : float
        ``residual`` is the largest deviation from exact proportionality.

    Raises
    ------
    ValueError
        If chi is too large for the metric to fit in f64, or alpha is not two finite numbers.

    Examples
    --------
    >>> g, h, residual = metric_scaling(2.0, 1.0, 0.5, [0.3, -0.4])
    >>> round(g, 12), round(h, 12), residual < 1e-12
    (0.8, 1.25, True)
    """
    a = _vector("alpha", alpha, 2)
    q = np.array([0.0, 0.0, 0.0, a[0], a[1]])
    f0 = Swimmer(nu, k, 0.0).control_fields(q)
    fc = Swimmer(nu, k, chi * k).control_fields(q)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        coords = np.linalg.lstsq(fc, f0, rcond=None)[0]  # f0 = fc @ coords
        gram = coords.T @ coords
        g = float(np.trace(gram) / 2)
        co0, coc = f0 @ f0.T, fc @ fc.T
        h = float(np.trace(coc) / np.trace(co0))
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        residual = max(float(np.abs(gram - g * np.eye(2)).max() / g),
                       float(np.abs(coc - h * co0).max() / np.abs(coc).max()))
    if not (np.isfinite(g) and np.isfinite(h) and np.isfinite(residual) and g > 0):
        raise ValueError(f"chi = {chi!r} is outside the range where the metric and co-metric fit in f64")
    return g, h, residual


# ------------------------------------------------------------------------------------ weak drift

def weak_drift(alpha, W=None):
    """Whether shapes lie in the weak-drift domain U = {alpha^T W alpha < 1} (eq. (weakdrift)).

    Parameters
    ----------
    alpha : array_like, shape (2,) or (..., 2)
        One shape or an array of shapes.
    W : array_like, shape (2, 2), optional
        A symmetric positive-definite weight (default: the identity).

    Returns
    -------
    bool or numpy.ndarray of bool, shape alpha.shape[:-1]

    Raises
    ------
    ValueError
        If alpha has the wrong shape or is not finite, or W is not symmetric positive definite.

    Examples
    --------
    >>> weak_drift([0.5, 0.5]), weak_drift([[0.5, 0.5], [1.0, 0.5]]).tolist()
    (True, [True, False])
    """
    a = _floats("alpha", alpha)
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"alpha must have shape (2,) or (..., 2), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("alpha must be finite")
    w = control_weight(W)
    val = np.einsum("...i,ij,...j->...", a, w, a)
    return bool(val < 1) if a.ndim == 1 else val < 1


#: The shapes fixed by alpha -> -alpha (mod 2 pi), as multiples of pi.
FIXED_SHAPES: Tuple[Tuple[int, int], ...] = ((0, 0), (0, 1), (1, 0), (1, 1))


def degree_five_singular_values(swimmer: Swimmer, alpha) -> Tuple[np.ndarray, np.ndarray]:
    """Singular values, largest first, of the bracket family up to degree 4 (9 columns) and of the
    same with the eight right-nested degree-5 brackets (17 columns), from double-double jets.

    The step at ``alpha`` is 5 where the first has rank 4 and the second rank 5.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    alpha : array_like, shape (2,)
        The shape (alpha_m1, alpha_p1).

    Returns
    -------
    degree4, degree5 : numpy.ndarray, shape (5,)

    Raises
    ------
    ValueError
        If alpha is not two finite numbers.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> s4, s5 = degree_five_singular_values(Swimmer(nu=2.0), [0.0, 0.0])
    >>> bool(s5[4] >= s4[4])     # more columns never lower a singular value
    True
    """
    return _core.degree_five_singular_values(_swimmer(swimmer)._core, _vector("alpha", alpha, 2))


@dataclasses.dataclass(frozen=True)
class FixedShapeCrossing:
    """Sigma through a reflection-fixed shape: det L there changes sign as nu crosses ``nu``."""

    #: The shape, as multiples of pi: (0, 1) is (alpha_-1, alpha_+1) = (0, pi).
    shape: Tuple[int, int]
    #: The crossing, by bisection in double-double.
    nu: float
    #: Exact ends between which a zero is proved: enclosures of det L there have opposite signs.
    nu_interval: Tuple[Fraction, Fraction]
    #: The two enclosures (lo, hi) of det L at the shape, at the ends of ``nu_interval``.
    enclosures: Tuple[Tuple[float, float], Tuple[float, float]]
    #: s5 / s1 of the degree-4 family at ``nu``: round-off, as the parity argument says.
    degree4_ratio: float
    #: s5 / s1 with the degree-5 brackets: well away from 0 means the step there is 5.
    degree5_ratio: float

    @property
    def step(self) -> Optional[int]:
        """5 if the degree-5 brackets restore rank 5 where degree 4 does not, else None."""
        return 5 if self.degree4_ratio < 1e-10 and self.degree5_ratio > 1e-8 else None


def sigma_through_fixed_shapes(k: RationalLike = 1, ko: RationalLike = 0, nu_min: float = 1.01,
                               nu_max: float = 50.0, samples: int = 2000,
                               width: float = 1e-9) -> List[FixedShapeCrossing]:
    """Every nu in [nu_min, nu_max] where det L at a reflection-fixed shape changes sign.

    Found on ``samples`` geometrically spaced values of nu, located by bisection in
    double-double, and proved by enclosures of det L at nu -/+ ``width`` (exact fractions). At
    those shapes the reflection splits the brackets by the parity of their degree, so det L = 0
    there means the degree-4 family has rank 4: the step is at least 5. By the K-scaling lemma
    the crossings do not depend on k and ko. A crossing is reported only if its sign change is
    proved; a sign change closer than the sampling step is not seen.

    Parameters
    ----------
    k, ko : int, Fraction or str
        Stiffness and odd modulus, rationals.
    nu_min, nu_max : float
        The range of drag ratios, 0 < nu_min < nu_max.
    samples : int
        Values of nu sampled, at least 2.
    width : float
        The half-width of the proved interval, in (0, 1e-3).

    Returns
    -------
    list of FixedShapeCrossing

    Raises
    ------
    ValueError
        For a bad range, sample count or width, or malformed rationals.

    Examples
    --------
    >>> crossings = sigma_through_fixed_shapes(nu_min=1.1, nu_max=1.3, samples=50)
    >>> [(c.shape, round(c.nu, 5), c.step) for c in crossings]    # nu* of the paper, step 5
    [((0, 1), 1.19845, 5), ((1, 0), 1.19845, 5)]
    """
    kf, kof = as_fraction("k", k), as_fraction("ko", ko)
    if not (0 < nu_min < nu_max) or not np.isfinite(nu_max):
        raise ValueError(f"need 0 < nu_min < nu_max (finite), got nu_min={nu_min!r}, nu_max={nu_max!r}")
    if int(samples) != samples or samples < 2:
        raise ValueError(f"samples must be an integer >= 2, got {samples!r}")
    if not (0 < width < 1e-3):
        raise ValueError(f"width must be in (0, 1e-3), got {width!r}")
    nus = np.geomspace(nu_min, nu_max, int(samples))
    out = []
    for shape in FIXED_SHAPES:
        alpha = np.pi * np.array(shape, dtype=float)
        vals = np.array([Swimmer(nu, float(kf), float(kof)).det_l(alpha) for nu in nus])
        for i in np.nonzero(np.sign(vals[1:]) != np.sign(vals[:-1]))[0]:
            nu = _core.fixed_shape_locate(float(kf), float(kof), shape, float(nus[i]), float(nus[i + 1]))
            lo, hi = Fraction(nu - width), Fraction(nu + width)
            proved = _core.fixed_shape_sign_change(str(lo), str(hi), str(kf), str(kof), shape)
            if proved is None:
                continue
            s4, s5 = degree_five_singular_values(Swimmer(nu, float(kf), float(kof)), alpha)
            out.append(FixedShapeCrossing(shape, nu, (lo, hi), proved, float(s4[4] / s4[0]),
                                          float(s5[4] / s5[0])))
    return out
