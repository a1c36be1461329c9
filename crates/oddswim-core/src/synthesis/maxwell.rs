//! Maxwell points of the reflections, and the cut time of a Cartan geodesic.
//!
//! Two symmetries of the problem map a geodesic arc of length T to another arc of length T,
//! both with the time reversed:
//! - the **reversal** runs the controls backwards, u'(s) = u(T - s): a rotation by pi of the
//!   inverse arc. It starts from (theta(T), -c(T)) with the same (alpha, beta), and its end
//!   differs from q(T) only by terms that vanish with z;
//! - the **mirror reversal** also reflects the plane in the line through the origin and the end
//!   point (x(T), y(T)), at angle gamma: it starts from (2 gamma - theta(T), c(T)), with beta
//!   mirrored to 2 gamma - beta. Its end meets q(T) where V = x v + y w - (x^2 + y^2) z / 2
//!   vanishes.
//!
//! So the candidates for Maxwell points are the zeros of the rotation-invariant functions z
//! and V along the geodesic. Not every zero is one: at some the reflected arc is the arc itself
//! (the pendulum's motion over [0, T] is symmetric under that reflection), at others the ends
//! still differ. Each zero is therefore tested by integrating the reflected geodesic, and kept
//! only if it is a different geodesic and ends at the same point.

use super::cartan::{geodesic, initial_state, rhs, Covector, Trajectory};
use super::conjugate::{conjugate_time, time_floor};
use crate::error::{check_positive, Result};

/// Which symmetry gives the second geodesic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reflection {
    Reversal,
    MirrorReversal,
}

/// Which function a candidate is a zero of; each has its own reflection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaxwellFunction {
    Z,
    V,
}

impl MaxwellFunction {
    pub fn reflection(self) -> Reflection {
        match self {
            MaxwellFunction::Z => Reflection::Reversal,
            MaxwellFunction::V => Reflection::MirrorReversal,
        }
    }
}

/// Why a zero is or is not a Maxwell point.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Another geodesic of the same length ends within `gap` of this one ([`end_gap`]).
    Maxwell { gap: f64 },
    /// The reflected geodesic is this one.
    SameGeodesic,
    /// The reflected geodesic ends `gap` away.
    Apart { gap: f64 },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub t: f64,
    pub function: MaxwellFunction,
    pub outcome: Outcome,
}

/// The reflected covector for the arc of length t that ends in `end` = (theta, c, x, y, ...).
pub fn reflect(cov: &Covector, r: Reflection, end: &[f64; 7]) -> Covector {
    match r {
        Reflection::Reversal => Covector {
            theta0: end[0],
            c0: -end[1],
            ..*cov
        },
        Reflection::MirrorReversal => {
            let gamma = end[3].atan2(end[2]);
            Covector {
                theta0: 2.0 * gamma - end[0],
                c0: end[1],
                alpha: cov.alpha,
                beta: 2.0 * gamma - cov.beta,
            }
        }
    }
}

/// V = x v + y w - (x^2 + y^2) z / 2 on a state (theta, c, x, y, z, v, w).
pub fn v_function(y: &[f64; 7]) -> f64 {
    y[2] * y[5] + y[3] * y[6] - 0.5 * (y[2] * y[2] + y[3] * y[3]) * y[4]
}

/// Two covectors give the same geodesic when theta0 agrees modulo 2 pi, and c0 and (h4, h5)
/// agree.
pub fn same_geodesic(a: &Covector, b: &Covector, tol: f64) -> bool {
    let d = (a.theta0 - b.theta0).rem_euclid(std::f64::consts::TAU);
    let d = d.min(std::f64::consts::TAU - d);
    let (ha, hb) = (a.h45(), b.h45());
    let scale = 1.0 + a.c0.abs() + a.alpha;
    d <= tol
        && (a.c0 - b.c0).abs() <= tol * scale
        && (ha[0] - hb[0]).abs().max((ha[1] - hb[1]).abs()) <= tol * scale
}

/// The distance of two end points at time t, made dimensionless by the dilations:
/// max_i |q_i - q'_i| / t^weight_i, weights (1, 1, 2, 3, 3).
pub fn end_gap(a: &[f64; 7], b: &[f64; 7], t: f64) -> f64 {
    let w = [1, 1, 2, 3, 3];
    (0..5)
        .map(|i| (a[2 + i] - b[2 + i]).abs() / t.powi(w[i]))
        .fold(0.0, f64::max)
}

/// A gap below this is a meeting. The integration is good to about 1e-12 of t^weight; two
/// geodesics that do not meet are apart by a fraction of t^weight (0.01 to 1 where a zero is
/// trivial).
pub const MEET_TOL: f64 = 1e-8;

/// Test a zero of `function` at t: is the reflected geodesic another one, ending at q(t)?
pub fn classify(
    cov: &Covector,
    function: MaxwellFunction,
    t: f64,
    end: &[f64; 7],
) -> Result<Outcome> {
    let other = reflect(cov, function.reflection(), end);
    if same_geodesic(cov, &other, 1e-7) {
        return Ok(Outcome::SameGeodesic);
    }
    let gap = end_gap(end, &geodesic(&other, &[t])?[0], t);
    Ok(if gap <= MEET_TOL {
        Outcome::Maxwell { gap }
    } else {
        Outcome::Apart { gap }
    })
}

/// z, and whether it is above rounding (relative to x^2 + y^2, its scale).
fn z_sign(y: &[f64; 7]) -> (f64, bool) {
    let scale = y[2] * y[2] + y[3] * y[3];
    (y[4], y[4].abs() > 1e-8 * scale)
}

/// V, and whether it is above rounding (relative to its terms).
fn v_sign(y: &[f64; 7]) -> (f64, bool) {
    let r2 = y[2] * y[2] + y[3] * y[3];
    let scale = (y[2] * y[5]).abs() + (y[3] * y[6]).abs() + (0.5 * r2 * y[4]).abs();
    let v = v_function(y);
    (v, v.abs() > 1e-8 * scale)
}

/// Every zero of z and V in (0, t_max], in order, each classified. With `first_only`, the
/// search stops once each function has given a Maxwell point.
pub fn candidates(cov: &Covector, t_max: f64, first_only: bool) -> Result<Vec<Candidate>> {
    // A line has no Maxwell point at any horizon, and its default horizon is infinite.
    if cov.is_line(1e-12) && t_max > 0.0 {
        return Ok(Vec::new());
    }
    check_positive("t_max", t_max)?;
    let h = cov.h45();
    let traj = Trajectory::new(|y: &[f64; 7]| rhs(&h, y), initial_state(cov), t_max)?;
    let floor = time_floor(cov);
    let mut zeros: Vec<(f64, MaxwellFunction)> = Vec::new();
    let mut functions = vec![(MaxwellFunction::Z, z_sign as fn(&[f64; 7]) -> (f64, bool))];
    // On a circle (alpha = 0) the mirror reversal maps every arc to itself: V vanishes
    // identically, and its zeros are rounding.
    if cov.alpha > 0.0 {
        functions.push((MaxwellFunction::V, v_sign));
    }
    for (f, g) in functions {
        let g = |_t: f64, y: &[f64; 7]| g(y);
        zeros.extend(traj.zeros(&g, floor)?.into_iter().map(|t| (t, f)));
    }
    zeros.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = Vec::with_capacity(zeros.len());
    let (mut found_z, mut found_v) = (false, cov.alpha == 0.0);
    for (t, function) in zeros {
        if first_only
            && ((function == MaxwellFunction::Z && found_z)
                || (function == MaxwellFunction::V && found_v))
        {
            continue;
        }
        let end = geodesic(cov, &[t])?[0];
        let outcome = classify(cov, function, t, &end)?;
        if matches!(outcome, Outcome::Maxwell { .. }) {
            match function {
                MaxwellFunction::Z => found_z = true,
                MaxwellFunction::V => found_v = true,
            }
        }
        out.push(Candidate {
            t,
            function,
            outcome,
        });
        if first_only && found_z && found_v {
            break;
        }
    }
    Ok(out)
}

/// The first Maxwell time of each function, and the first conjugate time, in (0, t_max]; None
/// where there is none there. Straight lines have none of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Times {
    pub maxwell_z: Option<f64>,
    pub maxwell_v: Option<f64>,
    pub conjugate: Option<f64>,
    pub horizon: f64,
}

impl Times {
    /// The first Maxwell time of the reflections, which Ardentov and Hakavuori prove is the
    /// cut time.
    pub fn maxwell(&self) -> Option<f64> {
        match (self.maxwell_z, self.maxwell_v) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

/// [`Times`] of one geodesic; `t_max` None takes [`Covector::default_horizon`].
pub fn times(cov: &Covector, t_max: Option<f64>) -> Result<Times> {
    let horizon = match t_max {
        Some(t) => check_positive("t_max", t)?,
        None => cov.default_horizon(),
    };
    if cov.is_line(1e-12) {
        return Ok(Times {
            maxwell_z: None,
            maxwell_v: None,
            conjugate: None,
            horizon,
        });
    }
    let found = candidates(cov, horizon, true)?;
    let first = |f: MaxwellFunction| {
        found
            .iter()
            .find(|c| c.function == f && matches!(c.outcome, Outcome::Maxwell { .. }))
            .map(|c| c.t)
    };
    Ok(Times {
        maxwell_z: first(MaxwellFunction::Z),
        maxwell_v: first(MaxwellFunction::V),
        conjugate: conjugate_time(cov, horizon)?,
        horizon,
    })
}

/// [`times`] of many geodesics, in parallel; the order is kept, so the result does not depend
/// on the thread count.
pub fn times_many(covs: &[Covector], t_max: Option<f64>) -> Result<Vec<Times>> {
    crate::cancel::par_map(covs.len(), |i| times(&covs[i], t_max))
}
