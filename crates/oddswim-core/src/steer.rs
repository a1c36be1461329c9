//! Point-to-point steering (Problem prob:opt): the pieces a direct multiple-shooting method and
//! the Pontryagin check need, exact to integrator accuracy.
//!
//! - [`segment`]: one shooting segment under a linear control u(t) = ua + (ub - ua) t / h, and
//!   the Jacobian of its end state in (q0, ua, ub), from order-1 jets carried through the
//!   integrator;
//! - [`extremal`]: the normal extremal of the energy problem with weight W, from (q0, p0):
//!   qdot = f(q, u*), pdot = -dH/dq, u* = W^{-1} F(q)^T p, with H = p . (F (u - alpha)) - u^T W u / 2
//!   in the physical sign (eq. (H) up to that sign).

use crate::error::{check_finite, check_positive, Error, Result};
use crate::fields::field_jets_of;
use crate::jet::Jet;
use crate::ode::{solve, Integrator};
use crate::params::{Params, ParamsS};

/// qdot = T(theta) G(alpha) (u - alpha) on jets: the same kinematics as the simulation.
fn qdot_jets<const NV: usize, const LEN: usize>(
    p: &ParamsS<f64>,
    q: &[Jet<f64, NV, 1, LEN>; 5],
    u: &[Jet<f64, NV, 1, LEN>; 2],
) -> Result<[Jet<f64, NV, 1, LEN>; 5]> {
    let g = field_jets_of(p, &q[3], &q[4])?;
    let v = [u[0].clone() - q[3].clone(), u[1].clone() - q[4].clone()];
    let loc: [Jet<f64, NV, 1, LEN>; 5] =
        std::array::from_fn(|c| g[0][c].mul_jet(&v[0]) + g[1][c].mul_jet(&v[1]));
    let (s, c) = q[2].sin_cos()?;
    Ok([
        c.mul_jet(&loc[0]) - s.mul_jet(&loc[1]),
        s.mul_jet(&loc[0]) + c.mul_jet(&loc[1]),
        loc[2].clone(),
        loc[3].clone(),
        loc[4].clone(),
    ])
}

/// End state of a segment of length h from q0 under u = ua + (ub - ua) t / h, and its
/// Jacobian (5 x 9) in (q0, ua, ub).
pub fn segment(
    p: &Params,
    q0: [f64; 5],
    ua: [f64; 2],
    ub: [f64; 2],
    h: f64,
    method: Integrator,
) -> Result<([f64; 5], [[f64; 9]; 5])> {
    for v in q0.iter().chain(&ua).chain(&ub) {
        check_finite("segment input", *v)?;
    }
    check_positive("h", h)?;
    type J = Jet<f64, 9, 1, 10>;
    let ps = p.to_scalar::<f64>();
    let unflatten = |y: &[f64; 50]| -> [J; 5] {
        std::array::from_fn(|k| Jet {
            c: std::array::from_fn(|m| y[10 * k + m]),
        })
    };
    let rhs = |t: f64, y: &[f64; 50]| -> Result<[f64; 50]> {
        let q = unflatten(y);
        let s = t / h;
        let u: [J; 2] = std::array::from_fn(|j| {
            let mut uj = J::zero();
            uj.c[0] = ua[j] + s * (ub[j] - ua[j]);
            uj.c[1 + 5 + j] = 1.0 - s; // d u / d ua_j
            uj.c[1 + 7 + j] = s; // d u / d ub_j
            uj
        });
        let d = qdot_jets(&ps, &q, &u)?;
        let mut out = [0.0; 50];
        for (k, dk) in d.iter().enumerate() {
            out[10 * k..10 * k + 10].copy_from_slice(&dk.c);
        }
        Ok(out)
    };
    let mut y0 = [0.0; 50];
    for k in 0..5 {
        y0[10 * k] = q0[k];
        y0[10 * k + 1 + k] = 1.0;
    }
    let y = solve(rhs, y0, h, method)?;
    let q1 = std::array::from_fn(|k| y[10 * k]);
    let jac = std::array::from_fn(|k| std::array::from_fn(|v| y[10 * k + 1 + v]));
    Ok((q1, jac))
}

/// Every segment k of a multiple-shooting grid, from the node states q[k] under the linear
/// control from u[k] to u[k + 1], in parallel (independent, so thread-count independent).
pub type SegmentResult = ([f64; 5], [[f64; 9]; 5]);

pub fn segments(
    p: &Params,
    q: &[[f64; 5]],
    u: &[[f64; 2]],
    h: f64,
    method: Integrator,
) -> Result<Vec<SegmentResult>> {
    use rayon::prelude::*;
    if u.len() != q.len() || q.len() < 2 {
        return Err(Error::BadLength {
            what: "control nodes (one per state node, at least two)",
            got: u.len(),
            expected: q.len().max(2),
        });
    }
    let flag = crate::cancel::current();
    (0..q.len() - 1)
        .into_par_iter()
        .map(|k| crate::cancel::with_flag_of(&flag, || segment(p, q[k], u[k], u[k + 1], h, method)))
        .collect()
}

/// The normal extremal from (q0, p0) over [0, t_end] with W^{-1} = `winv`: returns
/// (q(t_end), p(t_end)).
pub fn extremal(
    p: &Params,
    q0: [f64; 5],
    p0: [f64; 5],
    t_end: f64,
    winv: [[f64; 2]; 2],
    method: Integrator,
) -> Result<([f64; 5], [f64; 5])> {
    for v in q0.iter().chain(&p0).chain(winv.iter().flatten()) {
        check_finite("extremal input", *v)?;
    }
    check_positive("t_end", t_end)?;
    type J = Jet<f64, 5, 1, 6>;
    let ps = p.to_scalar::<f64>();
    let rhs = |_t: f64, y: &[f64; 10]| -> Result<[f64; 10]> {
        let q: [J; 5] = std::array::from_fn(|k| J::variable(k, y[k]));
        let costate = &y[5..];
        // F(q) as jets in q; u* = W^{-1} F^T p uses the values.
        let g = field_jets_of(&ps, &q[3], &q[4])?;
        let (s, c) = q[2].sin_cos()?;
        let rotate = |f: &[J; 5]| -> [J; 5] {
            [
                c.mul_jet(&f[0]) - s.mul_jet(&f[1]),
                s.mul_jet(&f[0]) + c.mul_jet(&f[1]),
                f[2].clone(),
                f[3].clone(),
                f[4].clone(),
            ]
        };
        let fields = [rotate(&g[0]), rotate(&g[1])];
        let h: [f64; 2] =
            std::array::from_fn(|i| (0..5).map(|k| costate[k] * fields[i][k].c[0]).sum());
        let u = [
            winv[0][0] * h[0] + winv[0][1] * h[1],
            winv[1][0] * h[0] + winv[1][1] * h[1],
        ];
        // H(q) at fixed (p, u*) = sum_k p_k sum_i f_i,k (u_i - alpha_i); by the envelope
        // theorem dH/dq at u* is the gradient of this jet.
        let v = [
            J::constant(u[0]) - q[3].clone(),
            J::constant(u[1]) - q[4].clone(),
        ];
        let mut ham = J::zero();
        let mut qdot = [0.0; 5];
        for k in 0..5 {
            let fk = fields[0][k].mul_jet(&v[0]) + fields[1][k].mul_jet(&v[1]);
            qdot[k] = fk.c[0];
            ham = ham + fk.scale(&costate[k]);
        }
        let grad = ham.gradient();
        let mut out = [0.0; 10];
        out[..5].copy_from_slice(&qdot);
        for k in 0..5 {
            out[5 + k] = -grad[k];
        }
        Ok(out)
    };
    let mut y0 = [0.0; 10];
    y0[..5].copy_from_slice(&q0);
    y0[5..].copy_from_slice(&p0);
    let y = solve(rhs, y0, t_end, method)?;
    Ok((
        std::array::from_fn(|k| y[k]),
        std::array::from_fn(|k| y[5 + k]),
    ))
}
