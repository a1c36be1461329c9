"""Section 5 and Appendix B: the Leibniz identity, the growth vector, the nilpotent (2,3,5)
approximation and its printed components, and the scaling of the metric with chi."""

from __future__ import annotations

from fractions import Fraction
from typing import Callable

import numpy as np

from .. import Swimmer, paper, structure
from . import CLAIMS, _COST, Claim, claim, judge


@claim()
def leibniz() -> Claim:
    rng = np.random.default_rng(5)
    s = Swimmer(2.0, 1.0, 0.6)
    worst = max(structure.leibniz_residual(s, a) for a in rng.uniform(-np.pi, np.pi, (40, 2)))
    dims = {structure.annihilator(s, a).shape[0] for a in rng.uniform(-np.pi, np.pi, (40, 2))}
    return Claim("Thm. 3.4 (proof)", "[f0, f_i] lies in span{f1, f2, [f1,f2]}; the annihilator has dimension 2",
                 "Leibniz identity; dim A_q = 2 wherever the flag has rank 3",
                 f"largest relative component of [f0, f_i] off the flag {worst:.1e} at 40 random shapes; annihilator "
                 f"dimensions {sorted(dims)}", "relative residual <= 1e-12; every dimension 2",
                 judge(worst <= 1e-12 and dims == {2}))


@claim(cost=0.3)
def growth() -> Claim:
    s = Swimmer(2.0, 1.0, 0.6)
    g_qe = structure.growth_vector(s, [0, 0])
    g_sigma = structure.growth_vector(s, s.sigma_point([0.9, -0.9], [1.2, -1.2]))
    at_qe, on_sigma = g_qe.vector, g_sigma.vector
    # The rank decisions' margins: s5/s1 of the degree-3 family, well above rel_tol at q_e and
    # at rounding level on Sigma.
    margin_qe = float(g_qe.singular_values[2][-1] / g_qe.singular_values[2][0])
    margin_sigma = float(g_sigma.singular_values[2][-1] / g_sigma.singular_values[2][0])
    nil = [structure.nilpotent(*p) for p in ((2, 1, 0), (2, 1, Fraction(3, 5)), (3, Fraction(1, 2), Fraction(-7, 4)))]
    privileged = all(not n.lower_weight_terms() for n in nil)
    # In the adapted coordinates the five fields at the origin are the unit vectors: det = 1.
    unit = all(n.det_at_origin == 1 for n in nil)
    ok = (tuple(at_qe) == (2, 3, 5) and tuple(on_sigma) == (2, 3, 4, 5) and margin_qe > 1e-6
          and margin_sigma <= 1e-12 and unit and all(tuple(n.growth) == (2, 3, 5) and n.length4_vanish for n in nil))
    return Claim("Lemma 5.1, Thm. 5.2, Appendix B", "growth vector (2, 3, 5) at q_e; the nilpotent fields generate "
                 "the free step-3 algebra, every length-4 bracket vanishing identically",
                 "(2, 3, 5) at q_e; (2, 3, 4, 5) on Sigma; length-4 brackets = 0",
                 f"growth vector {tuple(at_qe)} at q_e, {tuple(on_sigma)} on Sigma; nilpotent fields (exact rationals "
                 f"from the jets, 3 parameter sets): growth {tuple(nil[0].growth)}, all 16 right-normed length-4 "
                 f"brackets exactly zero: {all(n.length4_vanish for n in nil)}; terms below the homogeneous weight: "
                 f"{'none' if privileged else 'some'}; degree-3 s5/s1 {margin_qe:.1e} at q_e and {margin_sigma:.0e} on "
                 f"Sigma; det of the adapted fields at the origin = 1 exactly: {unit}",
                 "equal growth vectors, with degree-3 s5/s1 > 1e-6 at q_e and <= 1e-12 on Sigma; exact zeros; the "
                 "adapted frame's det exactly 1", judge(ok),
                 "with no term below the homogeneous weight, the linearly adapted coordinates are privileged"
                 if privileged else "the linearly adapted coordinates have terms below the homogeneous weight")


_APPENDIX_PARAMS = ((2, 1, Fraction(3, 5)), (3, Fraction(1, 2), Fraction(-7, 4)), (Fraction(5, 3), 2, 1))


def _appendix_claim(i: int, j: int) -> Claim:
    """Component j of f_i hat: the engine's exact polynomial against the printed one, which
    :mod:`oddswim.paper` transcribes. "misprint" needs the engine to agree exactly with a
    transcription changed in a named way (k_o -> -k_o, and one sign in f1hat^(5))."""
    name = f"f{i}hat^({j})"
    engines = [structure.nilpotent(*p).hat[i][j] for p in _APPENDIX_PARAMS]
    printed = [paper.appendix_b_coefficients(i, j, *p) for p in _APPENDIX_PARAMS]
    flipped = [paper.appendix_b_coefficients(i, j, nu, k, -ko) for nu, k, ko in _APPENDIX_PARAMS]
    at_zero = structure.nilpotent(2, 1, 0).hat[i][j] == paper.appendix_b_coefficients(i, j, 2, 1, 0)
    tolerance = "exact equality of rational coefficients at 3 (nu, k, k_o)"
    if all(e == p for e, p in zip(engines, printed)):
        return Claim("Appendix B", f"{name} as printed", "printed polynomial",
                     "equal, coefficient by coefficient, at 3 rational (nu, k, k_o)", tolerance, "reproduced")
    if all(e == f for e, f in zip(engines, flipped)):
        return Claim("Appendix B", f"{name} as printed", "printed polynomial",
                     f"differs as printed; equal exactly with k_o -> -k_o (K transposed) at 3 rational (nu, k, k_o); "
                     f"as printed at k_o = 0: {at_zero}", tolerance, "misprint",
                     "the appendix uses the opposite sign of k_o (the transpose of eq. (law)'s K) throughout")
    corrected = [paper.appendix_b_coefficients(i, j, nu, k, -ko, paper.f1hat5_corrected) for nu, k, ko in _APPENDIX_PARAMS]
    if (i, j) == (1, 5) and all(e == c for e, c in zip(engines, corrected)):
        return Claim("Appendix B", f"{name} as printed", "printed polynomial",
                     "differs even with k_o -> -k_o (its y2^2 and y1 y2 terms); equal exactly at 3 rational (nu, k, k_o) "
                     "once the eta^4 factor (15k^2 - 8 k k_o + 15 k_o^2) reads (15k^2 + 8 k k_o + 15 k_o^2)", tolerance,
                     "misprint", "one sign inside the eta^4 term, besides the k_o -> -k_o of the whole appendix")
    return Claim("Appendix B", f"{name} as printed", "printed polynomial", "differs, and no simple correction found",
                 tolerance, "differs")


def _appendix(i: int, j: int) -> Callable[[], Claim]:
    def row() -> Claim:
        return _appendix_claim(i, j)

    row.__name__ = f"appendix_b_f{i}hat{j}"
    return row


for _i, _j in [(1, 3), (1, 4), (1, 5), (2, 3), (2, 4), (2, 5)]:
    _row = _appendix(_i, _j)
    CLAIMS.append(_row)
    _COST[_row.__name__] = 0.2


@claim()
def metric_scaling() -> Claim:
    chis = (0.3, 0.6, 1.0)
    rows = [structure.metric_scaling(2.0, 1.0, chi, [0.4, -0.7]) for chi in chis]
    as_printed = all(abs(g / (1 + c**2) - 1) <= 1e-12 for (g, _, _), c in zip(rows, chis))
    inverse = all(abs(g * (1 + c**2) - 1) <= 1e-12 and abs(h / (1 + c**2) - 1) <= 1e-12
                  for (g, h, _), c in zip(rows, chis))
    return Claim("Thm. 5.2", "the metric on D obeys g_chi = (1 + chi^2) g_0",
                 "g_chi = (1 + chi^2) g_0",
                 "; ".join(f"chi = {c:g}: metric factor {g:.6f}, co-metric factor {h:.6f}" for (g, h, _), c in zip(rows, chis)),
                 "metric factor = 1 + chi^2 to 1e-12 (as printed); the reason: metric factor = 1/(1 + chi^2) and "
                 "co-metric factor = 1 + chi^2, to 1e-12",
                 judge(as_printed, inverse),
                 "with f1, f2 orthonormal the metric scales by 1/(1 + chi^2) (K^T K = k^2 (1 + chi^2) I); the factor "
                 "1 + chi^2 is that of the co-metric, the quadratic part of eq. (H)")
