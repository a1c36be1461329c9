//! Jacobi fields and the first conjugate time of a Cartan geodesic.
//!
//! The endpoint map on the cylinder {H = 1/2} x (0, inf) is (theta0, c0, h4, h5, t) -> q(t).
//! Its differential is [dq/d(theta0, c0, h4, h5) | qdot]: the four Jacobi fields, carried as
//! order-1 jets through the integrator, and the velocity. A conjugate time is a zero of its
//! determinant.

use super::cartan::{initial_state, rhs, Covector, Trajectory};
use crate::error::{check_positive, Result};
use crate::jet::Jet;
use crate::linalg::{signed_determinant, unit_columns};
use crate::structure::WEIGHTS;
use nalgebra::Matrix5;

type J = Jet<f64, 4, 1, 5>;

/// The state with its Jacobi fields: 7 jets of 5 coefficients (value, then d/d(theta0, c0, h4, h5)).
pub const N: usize = 35;

/// One evaluation of the flow's right-hand side.
type Derivative = Result<[f64; N]>;

fn unflatten(y: &[f64; N]) -> [J; 7] {
    std::array::from_fn(|k| Jet {
        c: std::array::from_fn(|m| y[5 * k + m]),
    })
}

/// The integrated geodesic with its Jacobi fields over [0, t_end].
pub fn jacobi_trajectory(
    cov: &Covector,
    t_end: f64,
) -> Result<Trajectory<N, impl Fn(&[f64; N]) -> Derivative>> {
    check_positive("t_end", t_end)?;
    let h = cov.h45();
    let h45 = [J::variable(2, h[0]), J::variable(3, h[1])];
    let f = move |y: &[f64; N]| -> Derivative {
        let d = rhs(&h45, &unflatten(y))?;
        let mut out = [0.0; N];
        for k in 0..7 {
            out[5 * k..5 * k + 5].copy_from_slice(&d[k].c);
        }
        Ok(out)
    };
    let mut y0 = [0.0; N];
    for (k, v) in initial_state(cov).iter().enumerate() {
        y0[5 * k] = *v;
    }
    y0[1] = 1.0; // d theta / d theta0
    y0[5 + 2] = 1.0; // d c / d c0
    Trajectory::new(f, y0, t_end)
}

/// The differential of the endpoint map at t, rows (x, y, z, v, w), columns d/d(theta0, c0, h4,
/// h5) and d/dt.
pub fn endpoint_differential(y: &[f64; N]) -> [[f64; 5]; 5] {
    let s = unflatten(y);
    let (sn, cs) = s[0].c[0].sin_cos();
    let (x, yy) = (s[2].c[0], s[3].c[0]);
    let r2 = x * x + yy * yy;
    let qdot = [
        cs,
        sn,
        0.5 * (x * sn - yy * cs),
        0.5 * r2 * sn,
        -0.5 * r2 * cs,
    ];
    std::array::from_fn(|r| {
        std::array::from_fn(|c| if c < 4 { s[2 + r].c[1 + c] } else { qdot[r] })
    })
}

/// The determinant of the differential at t, made homogeneous under the dilations: row i
/// divided by t^(1, 1, 2, 3, 3), the columns of c0, (h4, h5) and t multiplied by t^-1, t^-2
/// and t, then every column scaled to unit length. As t -> 0 it tends to the determinant of the
/// straight line's differential, which is not zero, so near 0 its sign is not lost. The flag
/// says whether it is above rounding.
pub fn scaled_determinant(t: f64, y: &[f64; N]) -> (f64, bool) {
    let m = endpoint_differential(y);
    let col = [0, -1, -2, -2, 1];
    let mut a = Matrix5::from_fn(|r, c| m[r][c] * t.powi(col[c] - i32::from(WEIGHTS[r])));
    unit_columns(&mut a);
    signed_determinant(&a)
}

/// The time below which no zero is sought: t = 0 is a zero of every Maxwell function and of
/// the unscaled determinant. Conjugate and Maxwell times are of the order of the pendulum's
/// time scale 1 / max(|c0|, sqrt(alpha)), far above this.
pub fn time_floor(cov: &Covector) -> f64 {
    0.1 * cov.time_scale()
}

/// The first conjugate time in (0, t_max], or None: the first sign change of the determinant.
/// Straight lines (alpha = c0 = 0) have none.
pub fn conjugate_time(cov: &Covector, t_max: f64) -> Result<Option<f64>> {
    check_positive("t_max", t_max)?;
    if cov.is_line(1e-12) {
        return Ok(None);
    }
    let traj = jacobi_trajectory(cov, t_max)?;
    let zeros = traj.zeros(&scaled_determinant, time_floor(cov))?;
    Ok(zeros.first().copied())
}
