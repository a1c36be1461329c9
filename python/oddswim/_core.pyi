"""Type stubs for the compiled extension oddswim._core."""

from typing import Any

import numpy as np
import numpy.typing as npt

__version__: str

class Swimmer:
    def __init__(self, nu: float = 2.0, k: float = 1.0, ko: float = 0.0) -> None: ...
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
    def det_l_dd(self, alpha: npt.NDArray[np.float64]) -> tuple[float, float]: ...
    def det_l_grid(
        self, alpha_m1: npt.NDArray[np.float64], alpha_p1: npt.NDArray[np.float64]
    ) -> npt.NDArray[np.float64]: ...
    def sigma_point(
        self, a: npt.NDArray[np.float64], b: npt.NDArray[np.float64], tol: float = 0.0
    ) -> tuple[npt.NDArray[np.float64], float, float]: ...
    def trace_sigma(self, grid: int = 256) -> dict[str, Any]: ...
    def simulate(
        self,
        omega: float,
        mean: npt.NDArray[np.float64],
        harmonics: npt.NDArray[np.float64],
        t_end: float,
        q0: npt.NDArray[np.float64],
        method: str,
        steps: int,
        rtol: float,
        atol: float,
        t_eval: npt.NDArray[np.float64] | None = None,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def steady_cycle(
        self,
        omega: float,
        mean: npt.NDArray[np.float64],
        harmonics: npt.NDArray[np.float64],
        method: str,
        steps: int,
        rtol: float,
        atol: float,
    ) -> dict[str, Any]: ...
    def steady_orbit(
        self,
        omega: float,
        mean: npt.NDArray[np.float64],
        harmonics: npt.NDArray[np.float64],
        method: str,
        steps: int,
        rtol: float,
        atol: float,
        n: int,
    ) -> npt.NDArray[np.float64]: ...
    def transient(
        self,
        omega: float,
        mean: npt.NDArray[np.float64],
        harmonics: npt.NDArray[np.float64],
        cycles: int,
        method: str,
        steps: int,
        rtol: float,
        atol: float,
    ) -> dict[str, Any]: ...
    def singular_values(self, alpha: npt.NDArray[np.float64], degree: int = 3) -> npt.NDArray[np.float64]: ...

def det_l_straight_exact(nu: str, k: str, ko: str) -> tuple[str, str]: ...
def bracket_column_names() -> list[str]: ...
def gait_u(
    omega: float, mean: npt.NDArray[np.float64], harmonics: npt.NDArray[np.float64], t: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]: ...
