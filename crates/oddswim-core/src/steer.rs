//! Point-to-point steering (Problem prob:opt): the pieces a direct multiple-shooting method and
//! the Pontryagin check need, exact to integrator accuracy.
//!
//! - [`segment`]: one shooting segment under a linear control u(t) = ua + (ub - ua) t / h, and
//!   the Jacobian of its end state in (q0, ua, ub), from order-1 jets carried through the
//!   integrator;
//! - [`extremal`]: the normal extremal of the energy problem with weight W, from (q0, p0):
//!   qdot = f(q, u*), pdot = -dH/dq, u* = W^{-1} F(q)^T p, with H = p . (F (u - alpha)) - u^T W u / 2
//!   in the physical sign (eq. (H) up to that sign).

use crate::cancel::par_map;
use crate::error::{check_finite, check_positive, Error, Result};
use crate::fields::field_jets_of;
use crate::jet::tables::{embedding, monomial_index};
use crate::jet::Jet;
use crate::ode::{solve, Integrator};
use crate::params::{FromF64, Params, ParamsS};
use crate::scalar::Scalar;
use crate::simulate::{body_velocity, world_velocity};

/// qdot = T(theta) G(alpha) (u - alpha) on jets: the same kinematics as the simulation.
fn qdot_jets<const NV: usize, const ORD: usize, const LEN: usize>(
    p: &ParamsS<f64>,
    q: &[Jet<f64, NV, ORD, LEN>; 5],
    u: &[Jet<f64, NV, ORD, LEN>; 2],
) -> Result<[Jet<f64, NV, ORD, LEN>; 5]> {
    let g = field_jets_of(p, &q[3], &q[4])?;
    let v = [u[0].clone() - q[3].clone(), u[1].clone() - q[4].clone()];
    let loc: [Jet<f64, NV, ORD, LEN>; 5] =
        std::array::from_fn(|c| g[0][c].mul_jet(&v[0]) + g[1][c].mul_jet(&v[1]));
    let (s, c) = q[2].sin_cos()?;
    Ok(to_world(&s, &c, &loc))
}

/// A body-frame rate (x, y, theta, alpha) in the world frame: its (x, y) part turned by theta,
/// given sin and cos theta.
fn to_world<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize>(
    s: &Jet<S, NV, ORD, LEN>,
    c: &Jet<S, NV, ORD, LEN>,
    f: &[Jet<S, NV, ORD, LEN>; 5],
) -> [Jet<S, NV, ORD, LEN>; 5] {
    [
        c.mul_jet(&f[0]) - s.mul_jet(&f[1]),
        s.mul_jet(&f[0]) + c.mul_jet(&f[1]),
        f[2].clone(),
        f[3].clone(),
        f[4].clone(),
    ]
}

fn check_segment(q0: &[f64; 5], ua: &[f64; 2], ub: &[f64; 2], h: f64) -> Result<()> {
    for v in q0.iter().chain(ua).chain(ub) {
        check_finite("segment input", *v)?;
    }
    check_positive("h", h).map(drop)
}

/// The end state of a segment of length h from q0 under u = ua + (ub - ua) t / h, as jets in
/// the 9 variables (q0, ua, ub) carried through the integrator (`N` = 5 `LEN` coefficients).
fn segment_jets<const ORD: usize, const LEN: usize, const N: usize>(
    p: &Params,
    q0: [f64; 5],
    ua: [f64; 2],
    ub: [f64; 2],
    h: f64,
    method: Integrator,
) -> Result<[Jet<f64, 9, ORD, LEN>; 5]> {
    debug_assert_eq!(N, 5 * LEN);
    check_segment(&q0, &ua, &ub, h)?;
    type J<const O: usize, const L: usize> = Jet<f64, 9, O, L>;
    let ps = p.to_scalar::<f64>();
    let unflatten = |y: &[f64; N]| -> [J<ORD, LEN>; 5] {
        std::array::from_fn(|k| Jet {
            c: std::array::from_fn(|m| y[LEN * k + m]),
        })
    };
    let rhs = |t: f64, y: &[f64; N]| -> Result<[f64; N]> {
        let q = unflatten(y);
        let s = t / h;
        let u: [J<ORD, LEN>; 2] = std::array::from_fn(|j| {
            let mut uj = J::zero();
            uj.c[0] = ua[j] + s * (ub[j] - ua[j]);
            uj.c[1 + 5 + j] = 1.0 - s; // d u / d ua_j
            uj.c[1 + 7 + j] = s; // d u / d ub_j
            uj
        });
        let d = qdot_jets(&ps, &q, &u)?;
        let mut out = [0.0; N];
        for (k, dk) in d.iter().enumerate() {
            out[LEN * k..LEN * (k + 1)].copy_from_slice(&dk.c);
        }
        Ok(out)
    };
    let mut y0 = [0.0; N];
    for k in 0..5 {
        y0[LEN * k] = q0[k];
        y0[LEN * k + 1 + k] = 1.0;
    }
    Ok(unflatten(&solve(rhs, y0, h, method)?))
}

/// The end state alone of a segment of length h from q0 under u = ua + (ub - ua) t / h, by the
/// f64 field kernel: what a solver needs at a trial point, where no Jacobian is asked, at a
/// fraction of [`segment`]'s cost. Its own step sequence makes it differ from [`segment`]'s
/// end state by the integrator's tolerance.
pub fn segment_end(
    p: &Params,
    q0: [f64; 5],
    ua: [f64; 2],
    ub: [f64; 2],
    h: f64,
    method: Integrator,
) -> Result<[f64; 5]> {
    check_segment(&q0, &ua, &ub, h)?;
    let ps = p.to_scalar::<f64>();
    let rhs = |t: f64, q: &[f64; 5]| {
        let s = t / h;
        let u = std::array::from_fn(|j| ua[j] + s * (ub[j] - ua[j]));
        world_velocity(q[2], body_velocity(&ps, [q[3], q[4]], u)?)
    };
    solve(rhs, q0, h, method)
}

/// A segment's end state and its Jacobian (5 x 9) in (q0, ua, ub).
pub type Segment = ([f64; 5], [[f64; 9]; 5]);

fn value_and_jacobian<const ORD: usize, const LEN: usize>(
    e: &[Jet<f64, 9, ORD, LEN>; 5],
) -> Segment {
    (
        std::array::from_fn(|k| e[k].c[0]),
        std::array::from_fn(|k| e[k].gradient()),
    )
}

/// End state of a segment of length h from q0 under u = ua + (ub - ua) t / h, and its
/// Jacobian in (q0, ua, ub).
pub fn segment(
    p: &Params,
    q0: [f64; 5],
    ua: [f64; 2],
    ub: [f64; 2],
    h: f64,
    method: Integrator,
) -> Result<Segment> {
    Ok(value_and_jacobian(&segment_jets::<1, 10, 50>(
        p, q0, ua, ub, h, method,
    )?))
}

/// A segment's end state and Jacobian, with the Hessians (5 x 9 x 9) of the end state.
pub type SegmentHessians = (Segment, [[[f64; 9]; 9]; 5]);

/// [`segment`] with the Hessians of the end state as well: the second-order information an
/// SQP solver needs for the exact Hessian of the Lagrangian.
pub fn segment_with_hessians(
    p: &Params,
    q0: [f64; 5],
    ua: [f64; 2],
    ub: [f64; 2],
    h: f64,
    method: Integrator,
) -> Result<SegmentHessians> {
    let e = segment_jets::<2, 55, 275>(p, q0, ua, ub, h, method)?;
    let hess = std::array::from_fn(|k| std::array::from_fn(|i| e[k].deriv(i).gradient()));
    Ok((value_and_jacobian(&e), hess))
}

/// Every segment k of a multiple-shooting grid, from the node states q[k] under the linear
/// control from u[k] to u[k + 1]: `segment_fn(q[k], u[k], u[k + 1])` (for instance [`segment`] or
/// [`segment_with_hessians`]) in parallel; independent segments, so thread-count independent.
pub fn on_grid<R: Send>(
    q: &[[f64; 5]],
    u: &[[f64; 2]],
    segment_fn: impl Fn([f64; 5], [f64; 2], [f64; 2]) -> Result<R> + Sync,
) -> Result<Vec<R>> {
    check_grid(q, u)?;
    par_map(q.len() - 1, |k| segment_fn(q[k], u[k], u[k + 1]))
}

fn check_grid(q: &[[f64; 5]], u: &[[f64; 2]]) -> Result<()> {
    if u.len() != q.len() || q.len() < 2 {
        return Err(Error::BadLength {
            what: "control nodes (one per state node, at least two)",
            got: u.len(),
            expected: q.len().max(2),
        });
    }
    Ok(())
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
    // The fields depend on the shape alone (see `hamiltonian_jet`).
    type J2 = Jet<f64, 2, 1, 3>;
    const TABLE: [usize; 3] = embedding::<2, 3, 5, 6>(1, [3, 4]);
    let ps = p.to_scalar::<f64>();
    let rhs = |_t: f64, y: &[f64; 10]| -> Result<[f64; 10]> {
        let q: [J; 5] = std::array::from_fn(|k| J::variable(k, y[k]));
        let costate = &y[5..];
        // F(q) as jets in q; u* = W^{-1} F^T p uses the values.
        let g2 = field_jets_of(&ps, &J2::variable(0, y[3]), &J2::variable(1, y[4]))?;
        let g = g2.map(|f| f.map(|e| e.embed::<5, 6>(&TABLE)));
        let (s, c) = q[2].sin_cos()?;
        let fields = [to_world(&s, &c, &g[0]), to_world(&s, &c, &g[1])];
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

/// The maximised Hamiltonian H*(q, p) = p^T F W^{-1} F^T p / 2 - p^T F alpha as an order-2 jet
/// in the 10 variables (q, p) at the given point: its gradient drives the extremal, its Hessian
/// the variational equation.
pub(crate) fn hamiltonian_jet<S: Scalar + FromF64>(
    p: &ParamsS<S>,
    y: &[S; 10],
    winv: &[[f64; 2]; 2],
) -> Result<Jet<S, 10, 2, 66>> {
    type J<S> = Jet<S, 10, 2, 66>;
    type J3<S> = Jet<S, 3, 2, 10>;
    type J2<S> = Jet<S, 2, 2, 6>;
    // H* depends on q through (theta, alpha) alone and on p through h_i = p . F_i, linearly. So
    // the fields are jets in those 3 variables (the body-frame ones in the shape's 2), and h_i
    // is assembled in all 10 from them: a fraction of the products of the same work in 10.
    const SHAPE_IN_3: [usize; 6] = embedding::<2, 6, 3, 10>(2, [1, 2]);
    const ANGLES_IN_10: [usize; 10] = embedding::<3, 10, 10, 66>(2, [2, 3, 4]);
    // The monomials dp_k and dp_k dx_j, for the 3 angles x_j = (theta, alpha_m1, alpha_p1).
    const DP: [[usize; 4]; 5] = {
        let mut t = [[0; 4]; 5];
        let mut k = 0;
        while k < 5 {
            let mut j = 0;
            while j < 4 {
                let mut e = [0u8; 10];
                e[5 + k] = 1;
                if j > 0 {
                    e[1 + j] = 1;
                }
                t[k][j] = monomial_index::<10, 66>(e, 2);
                j += 1;
            }
            k += 1;
        }
        t
    };
    let g = field_jets_of(
        p,
        &J2::variable(0, y[3].clone()),
        &J2::variable(1, y[4].clone()),
    )?;
    let (s, c) = J3::<S>::variable(0, y[2].clone()).sin_cos()?;
    // h_i = p . (T(theta) g_i): the switching functions.
    let h: [J<S>; 2] = std::array::from_fn(|i| {
        let world = to_world(&s, &c, &g[i].clone().map(|e| e.embed::<3, 10>(&SHAPE_IN_3)));
        let mut at_p = J3::zero();
        for (fk, pk) in world.iter().zip(&y[5..]) {
            at_p = at_p + fk.scale(pk);
        }
        let mut hi = at_p.embed::<10, 66>(&ANGLES_IN_10);
        // dp_k F_ik to order 2: F_ik's value and its gradient in the angles.
        for (fk, dp) in world.iter().zip(&DP) {
            for (m, &to) in dp.iter().enumerate() {
                hi.c[to] = fk.c[m].clone();
            }
        }
        hi
    });
    let v: [J<S>; 2] = std::array::from_fn(|i| J::variable(3 + i, y[3 + i].clone()));
    let cross = h[0].mul_jet(&h[1]);
    let mut ham = J::zero();
    for i in 0..2 {
        for j in 0..2 {
            let hh = if i == j {
                h[i].mul_jet(&h[i])
            } else {
                cross.clone()
            };
            ham = ham + hh.scale(&S::from_f64_exact(0.5 * winv[i][j]));
        }
        ham = ham - h[i].mul_jet(&v[i]);
    }
    Ok(ham)
}

/// The normal extremal from y0 = (q0, p0) over [0, t_end] and its transition matrix
/// d y(t_end) / d y0 (10 x 10), from the variational equation with the exact Hessian of H*:
/// what a Newton method for the Pontryagin boundary-value problem needs.
pub type ExtremalFlow = ([f64; 10], [[f64; 10]; 10]);

pub fn extremal_flow(
    p: &Params,
    y0: [f64; 10],
    t_end: f64,
    winv: [[f64; 2]; 2],
    method: Integrator,
) -> Result<ExtremalFlow> {
    for v in y0.iter().chain(winv.iter().flatten()) {
        check_finite("extremal input", *v)?;
    }
    check_positive("t_end", t_end)?;
    let ps = p.to_scalar::<f64>();
    let rhs = |_t: f64, z: &[f64; 110]| -> Result<[f64; 110]> {
        let y: [f64; 10] = std::array::from_fn(|k| z[k]);
        let ham = hamiltonian_jet(&ps, &y, &winv)?;
        let grad = ham.gradient();
        let hess: [[f64; 10]; 10] = std::array::from_fn(|i| ham.deriv(i).gradient());
        // ydot = Js grad H with Js = [[0, I], [-I, 0]]; its Jacobian is Js Hess H.
        let a: [[f64; 10]; 10] = std::array::from_fn(|i| {
            if i < 5 {
                hess[5 + i]
            } else {
                std::array::from_fn(|j| -hess[i - 5][j])
            }
        });
        let mut out = [0.0; 110];
        for i in 0..5 {
            out[i] = grad[5 + i];
            out[5 + i] = -grad[i];
        }
        for i in 0..10 {
            for j in 0..10 {
                out[10 + 10 * i + j] = (0..10).map(|k| a[i][k] * z[10 + 10 * k + j]).sum();
            }
        }
        Ok(out)
    };
    let mut z0 = [0.0; 110];
    z0[..10].copy_from_slice(&y0);
    for i in 0..10 {
        z0[10 + 11 * i] = 1.0;
    }
    let z = solve(rhs, z0, t_end, method)?;
    Ok((
        std::array::from_fn(|k| z[k]),
        std::array::from_fn(|i| std::array::from_fn(|j| z[10 + 10 * i + j])),
    ))
}

/// The ends of [`extremal`] from every node y = (q, p) of a grid over one step h, in parallel:
/// the residual of the Pontryagin boundary-value problem, without the cost of the transition
/// matrices.
pub fn extremal_ends(
    p: &Params,
    y: &[[f64; 10]],
    h: f64,
    winv: [[f64; 2]; 2],
    method: Integrator,
) -> Result<Vec<[f64; 10]>> {
    par_map(y.len(), |i| {
        let q0 = std::array::from_fn(|k| y[i][k]);
        let p0 = std::array::from_fn(|k| y[i][5 + k]);
        let (q, c) = extremal(p, q0, p0, h, winv, method)?;
        Ok(std::array::from_fn(|k| if k < 5 { q[k] } else { c[k - 5] }))
    })
}

/// [`extremal_flow`] from every node of a multiple-shooting grid over one step h, in parallel.
pub fn extremal_flows(
    p: &Params,
    y: &[[f64; 10]],
    h: f64,
    winv: [[f64; 2]; 2],
    method: Integrator,
) -> Result<Vec<ExtremalFlow>> {
    par_map(y.len(), |i| extremal_flow(p, y[i], h, winv, method))
}
