"""Type stubs for the compiled extension oddswim._core."""

from typing import Any, Callable, Literal, Optional, final, overload

import numpy as np
import numpy.typing as npt
from typing_extensions import TypeAlias

__all__ = [
    "Swimmer",
    "det_l_straight_exact",
    "bracket_column_names",
    "gait_u",
    "cli_main",
    "growth_vector",
    "abnormal_basis_exact",
    "drift_brackets",
    "nilpotent_exact",
    "phi",
    "phi_exact",
    "reconstruction_curvature",
    "connection_grid",
    "connection_points",
    "connection_exact",
    "rotator",
    "curvature_exact",
    "period_forms",
    "one_period",
    "simulate_piecewise",
    "steer_segments",
    "extremal",
    "steer_segments_hessians",
    "extremal_flows",
    "CertifySearch",
    "check_certificate",
    "check_certificate_range",
    "check_folder",
    "sigma_structure",
    "range_cuts",
    "certify_cut",
    "write_range",
    "read_range_parts",
    "fixed_shape_sign_change",
    "fixed_shape_locate",
    "degree_five_singular_values",
    "cartan_geodesic",
    "cartan_times",
    "cartan_exponential",
    "cartan_candidates",
    "cartan_stratum",
    "full_conjugate_times",
    "__version__",
]

__version__: str

# (omega, mean (2,), harmonics (H, 2, 2) flattened) and (method, steps, rtol, atol)
_GaitSpec: TypeAlias = tuple[float, npt.NDArray[np.float64], npt.NDArray[np.float64]]
# (method, steps, rtol, atol); steady_cycle also takes method "spectral", which ignores the rest.
_MethodSpec: TypeAlias = tuple[str, int, float, float]
# an exact rational as (numerator, denominator) decimal strings
_Frac: TypeAlias = tuple[str, str]

@final
class Swimmer:
    def __new__(cls, nu: float = 2.0, k: float = 1.0, ko: float = 0.0) -> Swimmer: ...
    @property
    def nu(self) -> float: ...
    @property
    def k(self) -> float: ...
    @property
    def ko(self) -> float: ...
    def resistance(self, q: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def resistance_quadrature(self, q: npt.NDArray[np.float64], n: int = 4) -> npt.NDArray[np.float64]: ...
    def control_fields(self, q: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def drift(self, q: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def bracket_matrix(
        self,
        alpha: npt.NDArray[np.float64],
        degree: int = 3,
        method: str = "jet",
        order: int = 8,
        step: float | None = None,
    ) -> npt.NDArray[np.float64]: ...
    def det_l(self, alpha: npt.NDArray[np.float64]) -> float: ...
    def det_l_gradient(self, alpha: npt.NDArray[np.float64]) -> tuple[float, npt.NDArray[np.float64]]: ...
    def det_l_dd(self, alpha: npt.NDArray[np.float64]) -> tuple[float, float]: ...
    def det_l_grid(
        self, alpha_m1: npt.NDArray[np.float64], alpha_p1: npt.NDArray[np.float64], reference: bool = False
    ) -> npt.NDArray[np.float64]: ...
    def sigma_point(
        self, a: npt.NDArray[np.float64], b: npt.NDArray[np.float64], tol: float = 0.0
    ) -> tuple[npt.NDArray[np.float64], float, float]: ...
    def trace_sigma(self, grid: int = 256) -> dict[str, Any]: ...
    def simulate(
        self,
        gait: _GaitSpec,
        t_end: float,
        q0: npt.NDArray[np.float64],
        method: _MethodSpec,
        t_eval: npt.NDArray[np.float64] | None = None,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def steady_cycle(self, gait: _GaitSpec, method: _MethodSpec) -> dict[str, Any]: ...
    def steady_orbit(self, gait: _GaitSpec, method: _MethodSpec, n: int) -> npt.NDArray[np.float64]: ...
    def transient(self, gait: _GaitSpec, cycles: int, method: _MethodSpec) -> dict[str, Any]: ...
    def singular_values(self, alpha: npt.NDArray[np.float64], degree: int = 3) -> npt.NDArray[np.float64]: ...
    def singular_values_many(self, alphas: npt.NDArray[np.float64], degree: int = 3) -> npt.NDArray[np.float64]: ...

def det_l_straight_exact(nu: str, k: str, ko: str) -> _Frac: ...
def growth_vector(
    sw: Swimmer, alpha: npt.NDArray[np.float64], rel_tol: float
) -> tuple[list[int], list[list[float]]]: ...
def abnormal_basis_exact(nu: str, k: str, ko: str) -> list[list[_Frac]]: ...
def drift_brackets(sw: Swimmer, alpha: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
def nilpotent_exact(nu: str, k: str, ko: str, words: list[list[int]]) -> dict[str, Any]: ...
def phi(sw: Swimmer, alpha: npt.NDArray[np.float64]) -> float: ...
def phi_exact(nu: str, k: str, ko: str) -> _Frac: ...
def reconstruction_curvature(sw: Swimmer, alpha: npt.NDArray[np.float64]) -> dict[str, list[float]]: ...
def curvature_exact(nu: str, k: str, ko: str) -> list[list[_Frac]]: ...
def connection_grid(
    sw: Swimmer, alpha_m1: npt.NDArray[np.float64], alpha_p1: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def connection_points(
    sw: Swimmer, alphas: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def connection_exact(
    nu: str, trig_m1: tuple[str, str], trig_p1: tuple[str, str]
) -> tuple[list[list[_Frac]], list[list[_Frac]], list[list[_Frac]]]: ...
def rotator(
    sw: Swimmer,
    gait: _GaitSpec,
    t_end: float,
    y0: npt.NDArray[np.float64],
    method: _MethodSpec,
    t_eval: Optional[npt.NDArray[np.float64]] = None,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def period_forms(
    sw: Swimmer,
    omega: float,
    base: npt.NDArray[np.float64],
    order: int,
    steady: bool,
    method: _MethodSpec,
    guess: tuple[float, float] | None = None,
) -> dict[str, Any]: ...
def one_period(
    sw: Swimmer, gait: _GaitSpec, alpha0: npt.NDArray[np.float64], method: _MethodSpec
) -> npt.NDArray[np.float64]: ...
def bracket_column_names() -> list[str]: ...
def gait_u(gait: _GaitSpec, t: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
def cli_main(args: list[str]) -> int: ...
@final
class CertifySearch:
    def __new__(
        cls, nu: str, k: str, ko: str, start_level: int, max_level: int, minors: int, symmetry: str,
        degree: int, max_boxes: Optional[int] = None, exhaustive: bool = False,
        frame: str = "body",
    ) -> CertifySearch: ...
    def step(self, batch: int) -> tuple[int, float, int, bool]: ...
    def finish(self, out: Optional[str] = None) -> dict[str, Any]: ...
def check_certificate(path: str) -> dict[str, Any]: ...
def check_certificate_range(
    path: str, reference: bool = True, sample: Optional[float] = None, seed: int = 0
) -> dict[str, Any]: ...
def check_folder(
    directory: str,
    reference: bool = True,
    sample: Optional[float] = None,
    seed: int = 0,
    progress: Optional[Callable[[str, int, int], None]] = None,
) -> dict[str, Any]: ...
def sigma_structure(
    nu: str,
    k: str,
    ko: str,
    start_level: int = 5,
    max_level: int = 12,
    reference: bool = False,
    symmetry: str = "reflection-and-swap",
) -> dict[str, Any]: ...
def range_cuts(nu: str, nu_max: str, frame: str = "body") -> list[tuple[str, str]]: ...
def certify_cut(
    nu: str,
    nu_max: str,
    k: str,
    ko: str,
    start_level: int,
    max_level: int,
    minors: int,
    halvings: int,
    symmetry: str,
    degree: int,
    max_boxes: Optional[int] = None,
    exhaustive: bool = False,
    frame: str = "body",
) -> str: ...
def write_range(
    parts: list[str],
    nu: str,
    nu_max: str,
    requested: str,
    k: str,
    ko: str,
    symmetry: str,
    seconds: float,
    out: Optional[str] = None,
    frame: str = "body",
) -> dict[str, Any]: ...
def read_range_parts(path: str) -> dict[str, Any]: ...
def simulate_piecewise(
    sw: Swimmer,
    times: npt.NDArray[np.float64],
    values: npt.NDArray[np.float64],
    t_end: float,
    q0: npt.NDArray[np.float64],
    method: _MethodSpec,
    t_eval: npt.NDArray[np.float64] | None = None,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
@overload
def steer_segments(
    sw: Swimmer,
    q: npt.NDArray[np.float64],
    u: npt.NDArray[np.float64],
    h: float,
    method: _MethodSpec,
    jacobian: Literal[True] = True,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
@overload
def steer_segments(
    sw: Swimmer,
    q: npt.NDArray[np.float64],
    u: npt.NDArray[np.float64],
    h: float,
    method: _MethodSpec,
    jacobian: bool,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64] | None]: ...
def extremal(
    sw: Swimmer,
    q0: npt.NDArray[np.float64],
    p0: npt.NDArray[np.float64],
    t_end: float,
    winv: npt.NDArray[np.float64],
    method: _MethodSpec,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def steer_segments_hessians(
    sw: Swimmer,
    q: npt.NDArray[np.float64],
    u: npt.NDArray[np.float64],
    h: float,
    method: _MethodSpec,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def extremal_flows(
    sw: Swimmer,
    y: npt.NDArray[np.float64],
    h: float,
    winv: npt.NDArray[np.float64],
    method: _MethodSpec,
    jacobian: bool = True,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64] | None]: ...
def fixed_shape_sign_change(
    nu_lo: str, nu_hi: str, k: str, ko: str, shape: tuple[int, int]
) -> Optional[tuple[tuple[float, float], tuple[float, float]]]: ...
def fixed_shape_locate(k: float, ko: float, shape: tuple[int, int], lo: float, hi: float) -> float: ...
def degree_five_singular_values(
    sw: Swimmer, alpha: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def cartan_geodesic(
    theta0: float, c0: float, alpha: float, beta: float, times: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]: ...
def cartan_exponential(
    covectors: npt.NDArray[np.float64], times: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]: ...
def cartan_times(
    covectors: npt.NDArray[np.float64], t_max: Optional[float] = None
) -> list[npt.NDArray[np.float64]]: ...
def cartan_candidates(
    theta0: float, c0: float, alpha: float, beta: float, t_max: Optional[float] = None
) -> tuple[float, list[tuple[float, str, str, Optional[float]]]]: ...
def cartan_stratum(theta0: float, c0: float, alpha: float, beta: float) -> tuple[str, Optional[float]]: ...
def full_conjugate_times(
    sw: Swimmer,
    covectors: npt.NDArray[np.float64],
    eps: npt.NDArray[np.float64],
    winv: npt.NDArray[np.float64],
    l: npt.NDArray[np.float64],
    tau_min: float,
    tau_max: float,
    precision: str = "auto",
) -> npt.NDArray[np.float64]: ...
