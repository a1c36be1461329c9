//! The reduced orientation model: theta' = A_theta(alpha) alpha', with the shape equation
//! alpha' = S(alpha)(u - alpha). At nu = 1 the links' centroid does not move (docs/connection.md),
//! so this three-dimensional system is the whole motion; at other nu it is still exact for theta,
//! since SE(2)'s rotation part is abelian.

use super::local::connection_value;
use crate::error::{check_finite, check_positive, Result};
use crate::gait::Control;
use crate::ode::Integrator;
use crate::params::Params;
use crate::simulate::{body_velocity, sample, scaled, Rhs};

/// Samples of (theta, alpha_m1, alpha_p1).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RotatorTrajectory {
    pub t: Vec<f64>,
    pub y: Vec<[f64; 3]>,
}

/// Integrate the reduced model from y0 = (theta, alpha_m1, alpha_p1) over [0, t_end], sampled
/// as `simulate::simulate` samples q.
pub fn rotator<C: Control + ?Sized>(
    p: &Params,
    gait: &C,
    y0: [f64; 3],
    t_end: f64,
    method: Integrator,
    t_eval: Option<&[f64]>,
) -> Result<RotatorTrajectory> {
    for (name, v) in ["theta", "alpha_m1", "alpha_p1"].iter().zip(&y0) {
        check_finite(name, *v)?;
    }
    check_positive("t_end", t_end)?;
    method.validate()?;
    let ps = p.to_scalar::<f64>();
    let nu = p.nu();
    let mut rhs = Rhs::new(|t, y: &[f64; 3]| {
        let alpha = [y[1], y[2]];
        // Only the shape rows of the fields: theta's row comes from the connection instead.
        let v = body_velocity(&ps, alpha, gait.u(t))?;
        let a = connection_value(nu, alpha)?;
        Ok([a[2][0] * v[3] + a[2][1] * v[4], v[3], v[4]])
    });
    let method = scaled(method, t_end, gait.period());
    let (t, y) = sample(&mut rhs, y0, t_end, method, t_eval)?;
    Ok(RotatorTrajectory { t, y })
}
