"""The cost of a manoeuvre: Section 6 of the paper (Theorem thm:cost, Remark rem:isotropiccost,
Table 2), computed on the full model.

* :func:`phi`, :func:`phi_exact`: the curvature Phi of the one-form alpha^T J S^-1 d alpha.
* :func:`reconstruction_curvature`, :func:`curvature_exact`: the curvature of the connection
  that reconstructs the rigid motion from the shape loop (x, y and the reorientation theta).
* :func:`closed_form`, :func:`closed_form_full`: eq. (closedform) with an isotropic C0, and the
  same ratio from the spectral radius of the area form with the model's full C0.
* :func:`small_amplitude`, :func:`table2`: the small-amplitude expansion of the one-period map in
  the Fourier coefficients c of the rest angles (closure map B, quadratic forms Q), by jets
  carried through the integrator, and the optimal cost ratio mu(0)/mu(chi).
* :func:`turn`, :func:`turn_table`: the leading (cubic) order of the reorientation, where the
  quadratic form vanishes, and the minimal energy of a fixed turn.
* :func:`mirror_permutation`: the front-back mirror of the coefficients (k_o -> -k_o).

Signs: the physical sign of the package (``(-R) qdot = B K (u - alpha)``). Appendix A's
negative-definite convention flips S, hence Phi.

Coefficients c are laid out as in :meth:`oddswim.Gait.fourier`: index ``4 n + 2 j + s`` for
harmonic n + 1, joint j (0: alpha_-1, 1: alpha_+1), s = 0 (cos) or 1 (sin). The control energy of
a zero-mean gait is J = (1/2) int_0^T |u|^2 dt = (T/4) |c|^2.
"""

from __future__ import annotations

import dataclasses
import os
from fractions import Fraction
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from . import Swimmer, _core, _count, _floats, _real, _vector
from ._args import RationalLike, as_fraction, fraction_strings, from_pair

__all__ = ["phi", "phi_exact", "phi0_paper", "Curvature", "reconstruction_curvature", "curvature_exact",
           "closed_form", "closed_form_slope", "shape_block", "area_form_radius", "closed_form_full",
           "SmallAmplitude", "small_amplitude", "mu_extremes", "table2", "TurnCost", "turn", "turn_table", "mirror_permutation",
           "COMPONENTS"]

#: The net motions whose quadratic forms :func:`small_amplitude` returns.
COMPONENTS: Tuple[str, ...] = ("x", "y", "theta", "area")

_J = np.array([[0.0, 1.0], [-1.0, 0.0]])


def _map(fn, values) -> list:
    """fn over values on a thread per core: the expansions release the GIL, and each value is
    computed on its own, so the results do not depend on the number of threads."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=max(1, os.cpu_count() or 1)) as pool:
        return list(pool.map(fn, values))


def _swimmer(swimmer) -> Swimmer:
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    return swimmer


def _positive(name: str, value) -> float:
    v = _real(name, value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be positive and finite, got {value!r}")
    return v


def _chis(chis) -> np.ndarray:
    c = np.atleast_1d(_floats("chis", chis))
    if c.ndim != 1 or c.size == 0 or not np.all(np.isfinite(c)):
        raise ValueError(f"chis must be a non-empty 1-D array of finite numbers, got {chis!r}")
    return c


# ----------------------------------------------------------------------------------------- Phi

def phi(swimmer: Swimmer, alpha) -> float:
    """Phi(alpha) = d_(alpha_-1) w_2 - d_(alpha_+1) w_1 for w = alpha^T J S(alpha)^-1 d alpha.

    From exact jets, in the physical sign; S is the shape block of the control fields.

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
    >>> abs(phi(Swimmer(nu=2.0), [0.0, 0.0]) - float(phi_exact(2, 1, 0))) < 1e-13
    True
    """
    return _core.phi(_swimmer(swimmer)._core, _vector("alpha", alpha, 2))


def phi_exact(nu: RationalLike, k: RationalLike, ko: RationalLike) -> Fraction:
    """Phi at the straight shape, exactly: tr S0^-1 = 16 nu k / (81 (k^2 + ko^2)).

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals, nu > 0 and k > 0.

    Returns
    -------
    fractions.Fraction

    Raises
    ------
    ValueError
        For a float or a malformed rational, nu <= 0 or k <= 0.

    Examples
    --------
    >>> phi_exact(2, 1, 0)
    Fraction(32, 81)
    """
    fr = [as_fraction(n, v) for n, v in (("nu", nu), ("k", k), ("ko", ko))]
    return from_pair(_core.phi_exact(*fraction_strings(*fr)))


def phi0_paper(nu: RationalLike, k: RationalLike) -> Fraction:
    """The paper's printed Phi(0) = -16 eta / (81 xi k) (xi = 1), in its negative-definite sign.

    Parameters
    ----------
    nu, k : int, Fraction or str
        Rationals.

    Returns
    -------
    fractions.Fraction

    Raises
    ------
    ValueError
        For a float or a malformed rational.

    Examples
    --------
    >>> phi0_paper(2, 1) == -phi_exact(2, 1, 0)    # the same number in the other sign
    True
    """
    return -16 * as_fraction("nu", nu) / (81 * as_fraction("k", k))


# ------------------------------------------------------------------------------------ curvature

@dataclasses.dataclass(frozen=True)
class Curvature:
    """Curvature of the reconstruction connection, components (x, y, theta) in the body frame.

    The body velocity is A(alpha) alphadot. ``d_a`` is dA = d_{alpha_-1} A_2 - d_{alpha_+1} A_1,
    ``bracket`` the se(2) bracket [A_1, A_2] (no theta part), ``total = d_a + bracket``: a small
    closed loop of signed area a moves the swimmer by a * total to leading order.
    """

    d_a: tuple
    bracket: tuple
    total: tuple


def reconstruction_curvature(swimmer: Swimmer, alpha) -> Curvature:
    """The curvature of the reconstruction connection at the shape ``alpha``, in f64.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    alpha : array_like, shape (2,)
        The shape (alpha_m1, alpha_p1).

    Returns
    -------
    Curvature

    Raises
    ------
    ValueError
        If alpha is not two finite numbers.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> c = reconstruction_curvature(Swimmer(nu=2.0), [0.0, 0.0])
    >>> exact = curvature_exact(2, 1, 0)
    >>> abs(c.total[2] - float(exact.total[2])) < 1e-13
    True
    """
    d = _core.reconstruction_curvature(_swimmer(swimmer)._core, _vector("alpha", alpha, 2))
    return Curvature(tuple(d["d_a"]), tuple(d["bracket"]), tuple(d["total"]))


def curvature_exact(nu: RationalLike, k: RationalLike, ko: RationalLike) -> Curvature:
    """The reconstruction curvature at the straight shape, exactly. Its theta part is the F of the
    paper's eq. (phase).

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals, nu > 0 and k > 0.

    Returns
    -------
    Curvature
        With Fraction components.

    Raises
    ------
    ValueError
        For a float or a malformed rational, nu <= 0 or k <= 0.

    Examples
    --------
    >>> c = curvature_exact(2, 1, 0)
    >>> c.total[1]      # no lateral part at the straight shape, by the reflection
    Fraction(0, 1)
    """
    fr = [as_fraction(n, v) for n, v in (("nu", nu), ("k", k), ("ko", ko))]
    rows = _core.curvature_exact(*fraction_strings(*fr))
    return Curvature(*(tuple(from_pair(p) for p in row) for row in rows))


# --------------------------------------------------------------------------------- closed forms

def closed_form(chi, a: float, omega: float):
    """Eq. (closedform): J*(chi)/J*(0) = (a^2 + (omega - a|chi|)^2) / ((1 + chi^2)(a^2 + omega^2)).

    Parameters
    ----------
    chi : float or array_like
        Odd ratios.
    a, omega : float
        The relaxation rate c0 k and the gait's frequency, positive.

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    ValueError
        If a or omega is not positive and finite, or chi is not finite.

    Examples
    --------
    >>> closed_form([0.0, 1.0], 1.0, 1.0).tolist()
    [1.0, 0.25]
    """
    a, omega = _positive("a", a), _positive("omega", omega)
    c = np.abs(_floats("chi", chi))
    if not np.all(np.isfinite(c)):
        raise ValueError(f"chi must be finite, got {chi!r}")
    # Scaled so that no square overflows: a, omega by their larger, and everything by max(1, |chi|).
    s = max(a, omega)
    a, omega = a / s, omega / s
    m = np.maximum(1.0, c)
    return ((a / m) ** 2 + (omega / m - a * (c / m)) ** 2) / (((1 / m) ** 2 + (c / m) ** 2) * (a**2 + omega**2))


def closed_form_slope(a: float, omega: float) -> float:
    """dJ*/dchi at 0+ of eq. (closedform): -2 a omega / (a^2 + omega^2).

    Parameters
    ----------
    a, omega : float
        Positive.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If a or omega is not positive and finite.

    Examples
    --------
    >>> closed_form_slope(1.0, 1.0)
    -1.0
    """
    a, omega = _positive("a", a), _positive("omega", omega)
    return -2 * a * omega / (a**2 + omega**2)


def shape_block(swimmer: Swimmer) -> np.ndarray:
    """C0: the shape block of (-R)^-1 at the straight shape, so that the linearised shape dynamics
    is alphadot = C0 K (u - alpha).

    Parameters
    ----------
    swimmer : Swimmer
        The model.

    Returns
    -------
    numpy.ndarray, shape (2, 2)
        Symmetric positive definite.

    Raises
    ------
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> import numpy as np
    >>> from oddswim import Swimmer
    >>> c0 = shape_block(Swimmer(nu=2.0))
    >>> bool(np.allclose(c0, c0.T)), bool(np.all(np.linalg.eigvalsh(c0) > 0))
    (True, True)
    """
    s = _swimmer(swimmer)
    f = Swimmer(s.nu, s.k, 0.0).control_fields(np.zeros(5))
    return f[3:, :] / s.k


def area_form_radius(c0, k: float, chi: float, omega: float) -> float:
    """Lambda(chi): the spectral radius of H = M^dagger J M / 2i with M = (i omega + C0 K)^-1 C0 K,
    the reorientation (area) per unit energy of a harmonic gait (Remark rem:isotropiccost).

    Parameters
    ----------
    c0 : array_like, shape (2, 2)
        A shape block of (-R)^-1, symmetric positive definite.
    k : float
        Stiffness, positive.
    chi : float
        Odd ratio.
    omega : float
        The gait's frequency, positive.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If c0 is not symmetric positive definite, k or omega is not positive, or omega is so
        large that Lambda underflows.

    Examples
    --------
    >>> import numpy as np
    >>> lam0 = area_form_radius(np.eye(2), 1.0, 0.0, 1.0)
    >>> round(lam0 / area_form_radius(np.eye(2), 1.0, 1.0, 1.0), 12)   # closed_form(1, 1, 1)
    0.25
    """
    c0 = _floats("c0", c0)
    if c0.shape != (2, 2) or not np.all(np.isfinite(c0)):
        raise ValueError(f"c0 must be a finite 2 x 2 matrix, got {c0.tolist()}")
    # C0 is a shape block of (-R)^-1: symmetric positive definite; anything else (a zero matrix,
    # say) has no area form to speak of.
    if abs(c0[0, 1] - c0[1, 0]) > 1e-12 * np.abs(c0).max() or not (c0[0, 0] > 0 and np.linalg.det(c0) > 0):
        raise ValueError(f"c0 must be symmetric positive definite (a shape block of (-R)^-1), got {c0.tolist()}")
    kmat = _positive("k", k) * (np.eye(2) + float(chi) * _J)
    a = c0 @ kmat
    m = np.linalg.solve(1j * _positive("omega", omega) * np.eye(2) + a, a)
    h = m.conj().T @ _J @ m / 2j
    lam = float(np.max(np.abs(np.linalg.eigvalsh((h + h.conj().T) / 2))))
    if not np.isfinite(lam) or lam == 0:
        raise ValueError(f"omega = {omega!r} is too large: Lambda, which falls like 1/omega^2, is outside the "
                         f"range of f64 (chi = {chi!r})")
    return lam


def closed_form_full(swimmer: Swimmer, omega: float, chis) -> np.ndarray:
    """The ratio J*(chi)/J*(0) = Lambda(0)/Lambda(chi) of Remark rem:isotropiccost with the model's
    full (non-isotropic) C0 in place of c0 I.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
        It supplies nu and k.
    omega : float
        The gait's frequency, positive.
    chis : array_like
        Odd ratios, non-empty and finite.

    Returns
    -------
    numpy.ndarray, shape (len(chis),)

    Raises
    ------
    ValueError
        For bad chis or omega.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> closed_form_full(Swimmer(nu=2.0), 1.0, [0.0]).tolist()
    [1.0]
    """
    s = _swimmer(swimmer)
    c0 = shape_block(s)
    base = area_form_radius(c0, s.k, 0.0, omega)
    return np.array([base / area_form_radius(c0, s.k, c, omega) for c in _chis(chis)])


# ------------------------------------------------------------------------ small-amplitude forms

def mirror_permutation(harmonics: int) -> np.ndarray:
    """The front-back mirror on the gait coefficients: it swaps the joints, index 4n + 2j + s goes
    to 4n + 2(1 - j) + s. With it, swimmer(chi) under c is swimmer(-chi) under c[perm], with x,
    y and the area reversed and theta kept. It raises nothing.

    Parameters
    ----------
    harmonics : int
        Harmonics per joint.

    Returns
    -------
    numpy.ndarray of int, shape (4 harmonics,)

    Examples
    --------
    >>> mirror_permutation(1).tolist()
    [2, 3, 0, 1]
    """
    idx = np.arange(4 * int(harmonics))
    n, j, s = idx // 4, (idx // 2) % 2, idx % 2
    return 4 * n + 2 * (1 - j) + s


def _method(method: str, steps: int, rtol: float, atol: float):
    return Swimmer._method(method, steps, rtol, atol)


@dataclasses.dataclass(frozen=True)
class SmallAmplitude:
    """The one-period map of the gait coefficients c, expanded at c = 0.

    From rest (``steady=False``): one period from the straight shape at rest, motion in the lab
    frame of the start (theta = 0). ``B`` is the closure map, alpha(T) = B c + O(|c|^3).
    On the steady orbit (``steady=True``): the per-cycle motion of the steady periodic orbit in
    the body frame of the cycle's start; every steady cycle is closed, and ``B`` is the linear
    part of the steady orbit's start alpha*(c).

    ``linear[m]`` and ``Q[m]`` give value_m = linear . c + c^T Q c + O(|c|^3) for m in
    :data:`COMPONENTS`; ``cubic[m]`` (order 3 only) the symmetric cubic tensor.
    """

    nu: float
    k: float
    ko: float
    omega: float
    harmonics: int
    steady: bool
    period: float
    B: np.ndarray
    linear: Dict[str, np.ndarray]
    Q: Dict[str, np.ndarray]
    cubic: Optional[Dict[str, np.ndarray]]

    @property
    def n(self) -> int:
        return 4 * self.harmonics

    @property
    def energy_per_norm2(self) -> float:
        """J / |c|^2 = T/4 for a zero-mean gait."""
        return self.period / 4

    def constraint_basis(self) -> np.ndarray:
        """Orthonormal columns spanning the admissible coefficients: ker B from rest (gaits closed to
        first order), every c on the steady orbit. It raises nothing.

        Returns
        -------
        numpy.ndarray, shape (n, dim)

        Examples
        --------
        >>> from oddswim import Swimmer
        >>> sa = small_amplitude(Swimmer(nu=2.0), 1.0, harmonics=1)
        >>> sa.constraint_basis().shape     # B has rank 2 on the 4 coefficients
        (4, 2)
        """
        if self.steady:
            return np.eye(self.n)
        _, s, vt = np.linalg.svd(self.B)
        rank = int(np.sum(s > 1e-12 * s[0]))
        return vt[rank:].T.copy()

    def restricted(self, component: str) -> np.ndarray:
        """The quadratic form of ``component`` restricted to the admissible coefficients.

        Parameters
        ----------
        component : str
            One of ``COMPONENTS`` (or ``"alpha_m1"``, ``"alpha_p1"``).

        Returns
        -------
        numpy.ndarray, shape (dim, dim)

        Raises
        ------
        ValueError
            For an unknown component.

        Examples
        --------
        >>> from oddswim import Swimmer
        >>> small_amplitude(Swimmer(nu=2.0), 1.0, harmonics=1).restricted("x").shape
        (2, 2)
        """
        z = self.constraint_basis()
        return z.T @ self._q(component) @ z

    def _q(self, component: str) -> np.ndarray:
        if component not in self.Q:
            raise ValueError(f"component must be one of {sorted(self.Q)}, got {component!r}")
        return self.Q[component]

    def mu(self, component: str = "x") -> Tuple[float, float]:
        """(lowest, highest) eigenvalue of Q restricted to the admissible subspace: the extreme net
        motion per |c|^2 of a closed gait (per unit energy: divide by T/4).

        Parameters
        ----------
        component : str
            One of ``COMPONENTS``.

        Returns
        -------
        lowest, highest : float

        Raises
        ------
        ValueError
            For an unknown component.

        Examples
        --------
        >>> from oddswim import Swimmer
        >>> lo, hi = small_amplitude(Swimmer(nu=2.0), 1.0, harmonics=1).mu("x")
        >>> lo <= hi
        True
        """
        ev = np.linalg.eigvalsh(self.restricted(component))
        return float(ev[0]), float(ev[-1])

    def optimal_coefficients(self, component: str = "x") -> np.ndarray:
        """The unit coefficient vector attaining the highest eigenvalue of :meth:`mu`.

        Parameters
        ----------
        component : str
            One of ``COMPONENTS``.

        Returns
        -------
        numpy.ndarray, shape (n,)

        Raises
        ------
        ValueError
            For an unknown component.

        Examples
        --------
        >>> import numpy as np
        >>> from oddswim import Swimmer
        >>> c = small_amplitude(Swimmer(nu=2.0), 1.0, harmonics=1).optimal_coefficients("x")
        >>> round(float(np.linalg.norm(c)), 12)
        1.0
        """
        w, v = np.linalg.eigh(self.restricted(component))
        return self.constraint_basis() @ v[:, -1]


def small_amplitude(swimmer: Swimmer, omega: float, harmonics: int = 2, steady: bool = False, order: int = 2,
                    method: str = "dopri", steps: int = 2000, rtol: float = 1e-12, atol: float = 1e-12) -> SmallAmplitude:
    """Expand the one-period map in the gait coefficients c to ``order``, by jets in c carried
    through the integrator. Runs with the GIL released.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    omega : float
        The gaits' angular frequency, positive.
    harmonics : int
        Harmonics per joint in the coefficients c (1-3 at order 2, 1-2 at order 3).
    steady : bool
        Expand the steady orbit's per-cycle motion (True) or one period from rest (False).
    order : int
        2 (quadratic forms), or 3 (with the cubic forms).
    method : {"dopri", "rk4"}
        The integrator the jets are carried through.
    steps : int
        RK4's steps per period.
    rtol, atol : float
        Dormand-Prince's tolerances.

    Returns
    -------
    SmallAmplitude

    Raises
    ------
    ValueError
        For omega not positive, harmonics outside 1-3, order below 2, or a bad method.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> sa = small_amplitude(Swimmer(nu=2.0), 1.0, harmonics=1)
    >>> sa.B.shape, sa.Q["x"].shape
    ((2, 4), (4, 4))
    """
    s = _swimmer(swimmer)
    omega = _positive("omega", omega)
    harmonics, order = _count("harmonics", harmonics, 1), _count("order", order, 1)
    if not 1 <= harmonics <= 3:
        raise ValueError(f"harmonics must be 1, 2 or 3, got {harmonics}")
    if order < 2:
        raise ValueError(f"order must be 2 or 3, got {order}")
    d = _core.period_forms(s._core, omega, np.zeros(4 * harmonics), order, bool(steady),
                           _method(method, steps, rtol, atol))
    comps = d["components"]
    B = np.vstack([comps["alpha_m1"][1], comps["alpha_p1"][1]])
    lin = {m: comps[m][1] for m in COMPONENTS + ("alpha_m1", "alpha_p1")}
    Q = {m: comps[m][2] for m in COMPONENTS + ("alpha_m1", "alpha_p1")}
    cubic = {m: comps[m][3] for m in COMPONENTS + ("alpha_m1", "alpha_p1")} if d["order"] >= 3 else None
    return SmallAmplitude(s.nu, s.k, s.ko, omega, harmonics, bool(steady), d["period"], B, lin, Q, cubic)


def mu_extremes(nu: float, k: float, omega: float, chis, component: str = "x", harmonics: int = 2,
                steady: bool = False, **method) -> np.ndarray:
    """(lowest, highest) eigenvalue of the restricted form of ``component`` at chi = 0 and at each
    of ``chis`` (ko = chi k). One expansion per chi serves a target of fixed sign and one of
    either sign (:func:`table2`).

    Parameters
    ----------
    nu, k : float
        Drag ratio and stiffness.
    chis : array_like
        Odd ratios, non-empty and finite.
    component : str
        One of ``COMPONENTS``.
    omega : float
        The gaits' angular frequency, positive.
    harmonics : int
        Harmonics per joint in the coefficients c (1-3 at order 2, 1-2 at order 3).
    steady : bool
        Expand the steady orbit's per-cycle motion (True) or one period from rest (False).
    **method
        Keywords of :func:`small_amplitude`.

    Returns
    -------
    numpy.ndarray, shape (1 + len(chis), 2)

    Raises
    ------
    ValueError
        For bad chis, component or expansion arguments.

    Examples
    --------
    >>> mu_extremes(2.0, 1.0, 1.0, [0.3], harmonics=1).shape
    (2, 2)
    """
    axis = np.concatenate([[0.0], _chis(chis)])
    return np.array(_map(lambda chi: small_amplitude(Swimmer(nu, k, chi * k), omega, harmonics, steady,
                                                     **method).mu(component), axis))


def table2(nu: float, k: float, omega: float, chis, component: str = "x", harmonics: int = 2,
           steady: bool = False, magnitude: bool = False, **method) -> np.ndarray:
    """J*(chi)/J*(0) = mu(0)/mu(chi) for a fixed small net motion ``component`` (Table 2).

    mu is the highest eigenvalue of Q restricted to the admissible gaits (``magnitude=True``:
    the largest absolute eigenvalue, a target of either sign).

    Parameters
    ----------
    nu, k : float
        Drag ratio and stiffness.
    omega : float
        The gaits' frequency, positive.
    chis : array_like
        Odd ratios, non-empty and finite.
    component : str
        One of ``COMPONENTS``.
    harmonics : int
        Harmonics per joint.
    steady : bool
        Per cycle on the steady orbit (True) or one period from rest.
    magnitude : bool
        A target of either sign.
    **method
        Keywords of :func:`small_amplitude`.

    Returns
    -------
    numpy.ndarray, shape (len(chis),)

    Raises
    ------
    ValueError
        If the form has no positive direction at chi = 0 (use magnitude=True), or for bad
        arguments.

    Examples
    --------
    >>> ratio = table2(2.0, 1.0, 4.0, [0.3])
    >>> bool(0 < ratio[0] < 1)      # odd elasticity lowers the cost of a translation
    True
    """
    ext = mu_extremes(nu, k, omega, chis, component, harmonics, steady, **method)
    mus = np.abs(ext).max(axis=1) if magnitude else ext[:, 1]
    if mus[0] <= 0:
        raise ValueError(f"the {component} form has no positive direction at chi = 0 (mu = {mus[0]:.3g}); "
                         "use magnitude=True or another component")
    return mus[0] / mus[1:]


# ------------------------------------------------------------------------------ the cubic turn

@dataclasses.dataclass(frozen=True)
class TurnCost:
    """The leading order of the reorientation of a closed gait: theta = T[c, c, c] + O(|c|^5).

    ``tensor`` is the cubic form on the admissible subspace (coordinates in ``basis``), ``tau``
    its maximum on the unit sphere, ``coefficients`` the maximiser as a full c. The cubic form is
    odd, so a turn of either sign costs the same. ``energy(dtheta)`` is the minimal energy of a
    turn by dtheta: (T/4) (|dtheta| / tau)^(2/3).
    """

    tensor: np.ndarray
    basis: np.ndarray
    tau: float
    coefficients: np.ndarray
    period: float
    optimiser_runs: int
    optimiser_agreeing: int

    def energy(self, dtheta: float) -> float:
        """The minimal energy of a turn by dtheta: (T/4) (|dtheta| / tau)^(2/3).

        Parameters
        ----------
        dtheta : float
            The turn, in radians.

        Returns
        -------
        float

        Raises
        ------
        TypeError
            If dtheta is not a real number.

        Examples
        --------
        >>> from oddswim import Swimmer
        >>> t = turn(Swimmer(nu=2.0, ko=0.5), 1.0, harmonics=1, steady=True, starts=4)
        >>> t.energy(-0.01) == t.energy(0.01)     # the cubic form is odd
        True
        """
        return self.period / 4 * (abs(float(dtheta)) / self.tau) ** (2.0 / 3.0)


def _cubic(t: np.ndarray, z: np.ndarray) -> float:
    return float(np.einsum("ijk,i,j,k->", t, z, z, z))


def _max_on_sphere(t: np.ndarray, starts: int, seed: int):
    """Maximise T[z, z, z] / |z|^3 by BFGS from several random starts (scipy)."""
    from scipy.optimize import minimize

    n = t.shape[0]

    def f(z):
        r = np.linalg.norm(z)
        tz = np.einsum("ijk,j,k->i", t, z, z)
        val = tz @ z
        grad = 3 * tz / r**3 - 3 * val * z / r**5
        return -val / r**3, -grad

    rng = np.random.default_rng(seed)
    runs = [minimize(f, rng.standard_normal(n), jac=True, method="BFGS", options={"gtol": 1e-12})
            for _ in range(max(1, starts))]
    values = np.array([-r.fun for r in runs])
    best = int(np.argmax(values))
    agreeing = int(np.sum(np.abs(values - values[best]) <= 1e-8 * abs(values[best])))
    return float(values[best]), runs[best].x / np.linalg.norm(runs[best].x), agreeing


def turn(swimmer: Swimmer, omega: float, harmonics: int = 2, steady: bool = False, starts: int = 24,
         seed: int = 0, **method) -> TurnCost:
    """The cubic reorientation form of closed gaits, and the cheapest turn.

    On the steady orbit every cycle is closed and theta per cycle is the cubic form over all c.
    From rest the gait must close exactly: alpha(T) = B c + B3[c] (odd in c by the reflection
    symmetry), and a closing correction of order |c|^3 shifts theta by the linear part
    lambda . B; so the turn of a closed gait is the cubic part of theta - lambda . alpha(T) on
    ker B, with lambda solving B^T lambda = linear['theta']. The maximum on the sphere is found
    by BFGS (scipy) from several random starts.

    Parameters
    ----------
    swimmer : Swimmer
        The model.
    omega : float
        The gaits' angular frequency, positive.
    harmonics : int
        Harmonics per joint in the coefficients c (1-3 at order 2, 1-2 at order 3).
    steady : bool
        Expand the steady orbit's per-cycle motion (True) or one period from rest (False).
    starts : int
        Random starts of the maximisation.
    seed : int
        Their seed.
    **method
        Keywords of :func:`small_amplitude`.

    Returns
    -------
    TurnCost

    Raises
    ------
    ValueError
        For bad expansion arguments.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> t = turn(Swimmer(nu=2.0, ko=0.5), 1.0, harmonics=1, steady=True, starts=4)
    >>> t.tau > 0 and t.optimiser_agreeing >= 1
    True
    """
    sa = small_amplitude(swimmer, omega, harmonics, steady, order=3, **method)
    if sa.cubic is None:  # order 3 always carries them; a guard that survives python -O
        raise RuntimeError("the order-3 expansion returned no cubic forms")
    t = sa.cubic["theta"]
    if not steady:
        lam = np.linalg.lstsq(sa.B.T, sa.linear["theta"], rcond=None)[0]
        t = t - lam[0] * sa.cubic["alpha_m1"] - lam[1] * sa.cubic["alpha_p1"]
    z = sa.constraint_basis()
    tz = np.einsum("abc,ai,bj,ck->ijk", t, z, z, z)
    tau, best, agreeing = _max_on_sphere(tz, int(starts), int(seed))
    return TurnCost(tz, z, tau, z @ best, sa.period, int(starts), agreeing)


def turn_table(nu: float, k: float, omega: float, chis, harmonics: int = 2, steady: bool = False, **kw) -> np.ndarray:
    """J*(chi)/J*(0) for a fixed small turn: (tau(0)/tau(chi))^(2/3).

    Parameters
    ----------
    nu, k : float
        Drag ratio and stiffness.
    omega : float
        The gaits' frequency, positive.
    chis : array_like
        Odd ratios, non-empty and finite.
    harmonics : int
        Harmonics per joint.
    steady : bool
        Per cycle on the steady orbit (True) or from rest.
    **kw
        Keywords of :func:`turn`.

    Returns
    -------
    numpy.ndarray, shape (len(chis),)

    Raises
    ------
    ValueError
        For bad chis or expansion arguments.

    Examples
    --------
    >>> turn_table(2.0, 1.0, 1.0, [0.5], harmonics=1, steady=True, starts=4).shape
    (1,)
    """
    taus = _map(lambda chi: turn(Swimmer(nu, k, chi * k), omega, harmonics, steady, **kw).tau,
                np.concatenate([[0.0], _chis(chis)]))
    return np.array([(taus[0] / t) ** (2.0 / 3.0) for t in taus[1:]])
