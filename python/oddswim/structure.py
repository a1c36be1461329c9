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
from ._args import RationalLike, as_fraction, fraction_pair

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
    """The growth vector of D at the shape ``alpha`` (theta plays no role).

    A singular value counts towards the rank when it exceeds ``rel_tol`` times the largest
    singular value of its family. On Sigma the degree-3 family has s5/s1 at rounding level
    (about 1e-16), off Sigma at least about 1e-4 on the paper's parameters.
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
    rows = _core.abnormal_basis_exact(*fraction_pair(nu, k, ko))
    return tuple(tuple(Fraction(int(n), int(d)) for n, d in row) for row in rows)


def abnormal_basis(nu: RationalLike, k: RationalLike, ko: RationalLike,
                   check_ko: Sequence[RationalLike] = (0, 1, "-7/3")) -> AbnormalBasis:
    """The exact abnormal covectors at the straight shape, for rational ``nu > 0``, ``k > 0``, ``ko``.

    Computed from the exact rational jets of f1, f2 and [f1, f2] at q_e. The basis is
    recomputed at every ``ko`` of ``check_ko`` to show that it does not depend on the odd
    modulus (Theorem thm:rigidity).
    """
    nu_f, k_f, ko_f = as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko)
    v1, v2 = _basis_exact(nu_f, k_f, ko_f)
    others = tuple(as_fraction("check_ko", c) for c in check_ko)
    same = all(_basis_exact(nu_f, k_f, c) == (v1, v2) for c in others)
    return AbnormalBasis(v1, v2, same, others)


def annihilator(swimmer: Swimmer, alpha, rel_tol: float = 1e-9) -> np.ndarray:
    """An orthonormal basis (rows) of the annihilator of span{f1, f2, [f1, f2]} at ``alpha``.

    Its dimension is 5 minus the rank of the flag: 2 wherever the flag has rank 3.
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
    """[f0, f1] and [f0, f2] at the shape ``alpha``: the columns of a (5, 2) array."""
    return _core.drift_brackets(_swimmer(swimmer)._core, _vector("alpha", alpha, 2))


def leibniz_residual(swimmer: Swimmer, alpha) -> float:
    """How far [f0, f1] and [f0, f2] are from span{f1, f2, [f1, f2]}: the largest norm of the
    component orthogonal to the flag, relative to the bracket's own norm."""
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


def _rank(vectors: List[List[Fraction]]) -> int:
    """Exact rank by Gaussian elimination over the rationals."""
    rows = [list(v) for v in vectors]
    rank, col, n = 0, 0, len(rows[0]) if rows else 0
    while rank < len(rows) and col < n:
        pivot = next((r for r in range(rank, len(rows)) if rows[r][col] != 0), None)
        if pivot is None:
            col += 1
            continue
        rows[rank], rows[pivot] = rows[pivot], rows[rank]
        for r in range(len(rows)):
            if r != rank and rows[r][col] != 0:
                f = rows[r][col] / rows[rank][col]
                rows[r] = [a - f * b for a, b in zip(rows[r], rows[rank])]
        rank += 1
        col += 1
    return rank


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

    def value_at_origin(self, word: Tuple[int, ...]) -> List[Fraction]:
        field = self.brackets[tuple(word)]
        return [field[j].get((0, 0, 0, 0, 0), Fraction(0)) for j in range(1, 6)]

    @property
    def growth(self) -> Tuple[int, int, int]:
        """Exact ranks at y = 0 of {f1hat, f2hat}, with [f1hat, f2hat], with the degree-3 brackets."""
        vals = [self.value_at_origin(w) for w in _FREE_WORDS]
        return (_rank(vals[:2]), _rank(vals[:3]), _rank(vals[:5]))

    @property
    def length4_vanish(self) -> bool:
        """Every bracket [f_i, [f_j, [f_k, f_l]]] of the nilpotent fields is identically zero."""
        return all(not any(self.brackets[w][j] for j in range(1, 6)) for w in _LENGTH4)

    def lower_weight_terms(self) -> Dict[Tuple[int, int], Polynomial]:
        """Terms of the adapted fields below the homogeneous weight (w_j - 1 in component j):
        they are what makes linearly adapted coordinates non-privileged. Empty if privileged."""
        out: Dict[Tuple[int, int], Polynomial] = {}
        for i in (1, 2):
            for j in range(1, 6):
                low = {m: c for m, c in self.adapted[i][j].items() if _weight(m) < WEIGHTS[j - 1] - 1}
                if low:
                    out[(i, j)] = low
        return out


def nilpotent(nu: RationalLike = 2, k: RationalLike = 1, ko: RationalLike = 0) -> Nilpotent:
    """The nilpotent approximation at the straight shape, for rational parameters (exact)."""
    nu_f, k_f, ko_f = as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko)
    words = _FREE_WORDS[2:] + _LENGTH4
    nu_s, k_s, ko_s = fraction_pair(nu_f, k_f, ko_f)
    d = _core.nilpotent_exact(nu_s, k_s, ko_s, [list(w) for w in words])
    hat = {i + 1: _poly_field(t) for i, t in enumerate(d["hat"])}
    adapted = {i + 1: _poly_field(t) for i, t in enumerate(d["adapted"])}
    brackets: Dict[Tuple[int, ...], Dict[int, Polynomial]] = {(1,): hat[1], (2,): hat[2]}
    brackets.update({w: _poly_field(t) for w, t in zip(words, d["brackets"])})
    L = tuple(tuple(Fraction(int(n), int(dd)) for n, dd in row) for row in d["L"])
    num, den = d["det_at_origin"]
    return Nilpotent(nu_f, k_f, ko_f, L, adapted, hat, brackets, Fraction(int(num), int(den)))


# ------------------------------------------------------------------------------- metric scaling

def metric_scaling(nu: float, k: float, chi: float, alpha) -> Tuple[float, float, float]:
    """How the sub-Riemannian structure at ``alpha`` scales between odd modulus ``chi k`` and 0.

    Returns ``(g, h, residual)``: the metric that makes f1, f2 orthonormal, written in the
    chi = 0 frame, is ``g`` times the identity; the co-metric ``F F^T`` (the quadratic part of the
    Hamiltonian, eq. (H) with W = I) is ``h`` times its chi = 0 value; ``residual`` is the largest
    deviation from exact proportionality. The model gives g = 1/(1 + chi^2), h = 1 + chi^2.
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

    ``alpha`` is one shape (2,) or an array of shapes (..., 2); ``W`` a symmetric positive-definite
    2 x 2 weight (default: the identity). Returns a bool or a boolean array of shape ``alpha.shape[:-1]``.
    """
    a = _floats("alpha", alpha)
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"alpha must have shape (2,) or (..., 2), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("alpha must be finite")
    w = _weight_matrix(W)
    val = np.einsum("...i,ij,...j->...", a, w, a)
    return bool(val < 1) if a.ndim == 1 else val < 1


def _weight_matrix(W) -> np.ndarray:
    w = np.eye(2) if W is None else _floats("W", W)
    if w.shape != (2, 2) or not np.all(np.isfinite(w)):
        raise ValueError(f"W must be a finite 2 x 2 matrix, got {W!r}")
    if not np.allclose(w, w.T, rtol=0, atol=1e-12 * max(1.0, np.abs(w).max())):
        raise ValueError(f"W must be symmetric, got {w.tolist()}")
    if np.linalg.eigvalsh(w).min() <= 0:
        raise ValueError(f"W must be positive definite, got eigenvalues {np.linalg.eigvalsh(w).tolist()}")
    return w


#: The shapes fixed by alpha -> -alpha (mod 2 pi), as multiples of pi.
FIXED_SHAPES: Tuple[Tuple[int, int], ...] = ((0, 0), (0, 1), (1, 0), (1, 1))


def degree_five_singular_values(swimmer: Swimmer, alpha) -> Tuple[np.ndarray, np.ndarray]:
    """Singular values, largest first, of the bracket family up to degree 4 (9 columns) and of
    the same with the eight right-nested degree-5 brackets [f_i,[f_j,[f_k,[f1,f2]]]] (17
    columns), from double-double jets of order 4. The step at ``alpha`` is 5 where the first has
    rank 4 and the second rank 5."""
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
    """Every nu in [nu_min, nu_max] where det L at one of the four reflection-fixed shapes
    changes sign, found on ``samples`` geometrically spaced values of nu, located by bisection in
    double-double, and proved by enclosures of det L at nu -/+ ``width`` (as exact fractions).

    At those shapes the reflection splits the brackets by the parity of their degree, so det L = 0
    there means the degree-4 family has rank 4: the step is at least 5 (docs/structure-and-cost.md). By
    the K-scaling lemma the crossings do not depend on k and ko. A crossing is only reported if
    its sign change is proved; a sign change closer than the sampling step is not seen."""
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
