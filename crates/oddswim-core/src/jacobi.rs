//! Jacobi fields along the full model's normal extremals from the straight shape at rest, and
//! their first conjugate times: the swimmer's side of the optimal synthesis, with the drift.
//!
//! At a fixed horizon t the exponential map is p0 -> q(t), and t is conjugate where its
//! differential dq(t)/dp0 is singular. The extremal is integrated with its variational
//! equation, driven by the exact gradient and Hessian of H* ([`crate::steer`]'s order-2 jet),
//! so that the Jacobi fields come with it.
//!
//! **In the dilation's variables.** Near q_e that differential is badly conditioned in the
//! swimmer's coordinates: its rows of weight 3 are eps^2 below those of weight 1 at amplitude
//! eps, and an integrator's relative tolerance on q cannot resolve them. So the flow is
//! integrated in Y = E^-1 L^-1 q, Pi = D^-1 L^T p and tau = t / eps, with L the adapted frame
//! at q_e, E = diag(eps^w) and D = diag(eps^(1 - w)) for the weights w = (1, 1, 2, 3, 3). There
//! every component is of order one, and as eps -> 0 the flow tends to the nilpotent model's.
//! Only the derivatives in the initial Pi are carried: dZ/dP, 10 x 5.

use crate::cancel::par_map;
use crate::dd::DD;
use crate::error::{check_finite, check_positive, Error, Result};
use crate::linalg::{signed_determinant, unit_columns, unit_rows};
use crate::ode::{Pair, Step};
use crate::params::{FromF64, Params, ParamsS};
use crate::scalar::Scalar;
use crate::steer::hamiltonian_jet;
use crate::structure::WEIGHTS;
use crate::synthesis::cartan::Trajectory;
use nalgebra::Matrix5;

/// Z = (Y, Pi) and dZ/dP (10 x 5, row by row).
pub const N: usize = 60;

fn mat_mul<S: Working, const A: usize, const B: usize, const C: usize>(
    x: &[[S; B]; A],
    y: &[[S; C]; B],
) -> [[S; C]; A] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut acc = S::zero();
            for k in 0..B {
                acc = acc + x[i][k] * y[k][j];
            }
            acc
        })
    })
}

/// The arithmetic of the dilated right-hand side: f64 or double-double.
pub trait Working: Scalar + FromF64 + Copy {}
impl<T: Scalar + FromF64 + Copy> Working for T {}

/// L^-1 in double-double for the f64 matrix L: the f64 inverse, then two Newton steps
/// X <- X (2 I - L X), each of which squares the relative error.
fn inverse_dd(l: &[[f64; 5]; 5]) -> Result<[[DD; 5]; 5]> {
    let inv = Matrix5::from_fn(|r, c| l[r][c])
        .try_inverse()
        .ok_or(Error::Singular("the adapted frame L"))?;
    let l_dd: [[DD; 5]; 5] = l.map(|row| row.map(DD::from_f64));
    let mut x: [[DD; 5]; 5] =
        std::array::from_fn(|r| std::array::from_fn(|c| DD::from_f64(inv[(r, c)])));
    for _ in 0..2 {
        let lx = mat_mul(&l_dd, &x);
        let two_minus: [[DD; 5]; 5] = std::array::from_fn(|r| {
            std::array::from_fn(|c| {
                let id = if r == c { DD::from_f64(2.0) } else { DD::ZERO };
                id - lx[r][c]
            })
        });
        x = mat_mul(&x, &two_minus);
    }
    Ok(x)
}

/// The change of variables (q, p) = S (Y, Pi) at amplitude eps and its inverse, in the working
/// arithmetic S: double-double (`Dilation::new`) or f64 ([`Dilation::to_double`]). The swimmer's
/// q holds the weight-3 part of Y only eps^2 below its weight-1 part, so in f64 the rounding of
/// q, of the fields and of S^-1 would reach the dilated flow at about 1e-13 / eps^2: above any
/// tight tolerance for eps below 1e-2, where the integrator then stalls on the noise. In
/// double-double that floor is about 1e-29 / eps^2. See [`Precision`] for the choice.
///
/// S is block-diagonal, q = L E Y and p = L^-T D Pi, so only its two 5 x 5 blocks are kept.
pub struct Dilation<S = DD> {
    s: [Block<S>; 2],
    s_inv: [Block<S>; 2],
    eps: S,
}

type Block<S> = [[S; 5]; 5];

impl Dilation<DD> {
    /// From the adapted frame L at q_e (its columns f1, f2, [f1, f2] and the two brackets of
    /// length 3) and the amplitude eps > 0.
    pub fn new(l: &[[f64; 5]; 5], eps: f64) -> Result<Self> {
        for v in l.iter().flatten() {
            check_finite("adapted frame L", *v)?;
        }
        check_positive("eps", eps)?;
        let l_inv = inverse_dd(l)?;
        let e = DD::from_f64(eps);
        let pow = |n: i32| {
            let mut x = DD::ONE;
            for _ in 0..n.unsigned_abs() {
                x = if n > 0 { x * e } else { x / e };
            }
            x
        };
        let mut s = [[[DD::ZERO; 5]; 5]; 2];
        let mut s_inv = [[[DD::ZERO; 5]; 5]; 2];
        for r in 0..5 {
            for c in 0..5 {
                let w = i32::from(WEIGHTS[c]);
                // q = L E Y, p = L^-T D Pi; Y = E^-1 L^-1 q, Pi = D^-1 L^T p
                s[0][r][c] = DD::from_f64(l[r][c]) * pow(w);
                s[1][r][c] = l_inv[c][r] * pow(1 - w);
                let wr = i32::from(WEIGHTS[r]);
                s_inv[0][r][c] = pow(-wr) * l_inv[r][c];
                s_inv[1][r][c] = pow(wr - 1) * DD::from_f64(l[c][r]);
            }
        }
        Ok(Dilation { s, s_inv, eps: e })
    }

    /// The same change of variables rounded to f64, for the f64 right-hand side.
    pub fn to_double(&self) -> Dilation<f64> {
        let round = |b: &[Block<DD>; 2]| b.map(|m| m.map(|row| row.map(|v| v.to_f64())));
        Dilation {
            s: round(&self.s),
            s_inv: round(&self.s_inv),
            eps: self.eps.to_f64(),
        }
    }
}

impl<S: Working> Dilation<S> {
    /// (q, p) of (Y, Pi).
    pub fn to_swimmer(&self, z: &[f64; 10]) -> [S; 10] {
        std::array::from_fn(|i| {
            let (b, r) = (i / 5, i % 5);
            let mut acc = S::zero();
            for k in 0..5 {
                acc = acc + self.s[b][r][k] * S::from_f64_exact(z[5 * b + k]);
            }
            acc
        })
    }

    /// (Y, Pi) of (q, p).
    pub fn to_dilated(&self, y: &[S; 10]) -> [f64; 10] {
        self.to_dilated_exact(y).map(|v| v.to_f64())
    }

    fn to_dilated_exact(&self, y: &[S; 10]) -> [S; 10] {
        std::array::from_fn(|i| {
            let (b, r) = (i / 5, i % 5);
            let mut acc = S::zero();
            for k in 0..5 {
                acc = acc + self.s_inv[b][r][k] * y[5 * b + k];
            }
            acc
        })
    }

    /// dZ/dtau = eps S^-1 (Js grad H*) and its Jacobian eps S^-1 (Js Hess H*) S, with the
    /// derivatives dZ/dP carried along.
    fn rhs(&self, ps: &ParamsS<S>, winv: &[[f64; 2]; 2], z: &[f64; N]) -> Result<[f64; N]> {
        let y = self.to_swimmer(&std::array::from_fn(|k| z[k]));
        let ham = hamiltonian_jet(ps, &y, winv)?;
        let grad = ham.gradient();
        let hess: [[S; 10]; 10] = std::array::from_fn(|i| ham.deriv(i).gradient());
        let flow: [S; 10] = std::array::from_fn(|i| if i < 5 { grad[5 + i] } else { -grad[i - 5] });
        // Js Hess H* by blocks: (q, p) rows are (Hess_pq, Hess_pp) and -(Hess_qq, Hess_qp).
        let block = |bi: usize, bj: usize| -> Block<S> {
            std::array::from_fn(|r| {
                std::array::from_fn(|c| {
                    let v = hess[5 * (1 - bi) + r][5 * bj + c];
                    if bi == 0 {
                        v
                    } else {
                        -v
                    }
                })
            })
        };
        let mut out = [0.0; N];
        let dz = self.to_dilated_exact(&flow);
        // The dilated Jacobian is of order one: the derivatives dZ/dP need no double-double.
        let mut a = [[0.0; 10]; 10];
        for bi in 0..2 {
            out[5 * bi..5 * bi + 5]
                .iter_mut()
                .zip(&dz[5 * bi..5 * bi + 5])
                .for_each(|(o, v)| *o = (*v * self.eps).to_f64());
            for bj in 0..2 {
                let m = mat_mul(&mat_mul(&self.s_inv[bi], &block(bi, bj)), &self.s[bj]);
                for r in 0..5 {
                    for c in 0..5 {
                        a[5 * bi + r][5 * bj + c] = (m[r][c] * self.eps).to_f64();
                    }
                }
            }
        }
        for i in 0..10 {
            for j in 0..5 {
                out[10 + 5 * i + j] = (0..10).map(|k| a[i][k] * z[10 + 5 * k + j]).sum();
            }
        }
        Ok(out)
    }
}

/// The determinant of dY/dP, equilibrated: three sweeps that scale every row, then every
/// column, to unit length. The scalings are positive, so the sign is that of dq(t)/dp0's. The
/// flag says whether the value is above rounding.
pub fn scaled_determinant(z: &[f64; N]) -> (f64, bool) {
    let mut a = Matrix5::from_fn(|r, c| z[10 + 5 * r + c]);
    for _ in 0..3 {
        unit_rows(&mut a);
        unit_columns(&mut a);
    }
    signed_determinant(&a)
}

/// The arithmetic of the right-hand side. f64 rounding reaches the dilated flow at about
/// 1e-13 / eps^2 (see [`Dilation`]): as the extremal shrinks the integrator stalls on that noise
/// (the steps multiply) long before the time moves. [`Precision::for_extremal`] chooses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    Double,
    DoubleDouble,
}

/// The smallest amplitude ([`amplitude`]) integrated in f64 by default. On 60 extremals of
/// random covectors at nu = 2, chi = 0.6, those from 0.01 up had the double-double time to
/// 7e-12, six times faster; at amplitude 0.011 and five other (nu, k_o), to 7e-11. Below 0.01,
/// f64 differed by up to 2e-10 and slowed as the integrator met its rounding
/// (docs/synthesis.md).
pub const DOUBLE_FROM: f64 = 0.01;

/// The extremal's amplitude eps / rho(P), with rho = max(|P3| / s, (|P4| / s)^(1/2),
/// (|P5| / s)^(1/2)) and s = |(P1, P2)|: the length over which it turns (on the Cartan group,
/// c0 and alpha^(1/2) of its pendulum). It is the same for every description (P, eps) of one
/// extremal, since the dilation that rescales eps rescales P3 by its inverse and P4, P5 by its
/// inverse square, and under P -> lam P, which only reparametrises time. Zero where s = 0.
pub fn amplitude(cov: &[f64; 5], eps: f64) -> f64 {
    let s = cov[0].hypot(cov[1]);
    if s == 0.0 {
        return 0.0;
    }
    let rho = (cov[2].abs() / s)
        .max((cov[3].abs() / s).sqrt())
        .max((cov[4].abs() / s).sqrt());
    eps / rho
}

impl Precision {
    /// f64 from the amplitude [`DOUBLE_FROM`] up, double-double below.
    pub fn for_extremal(cov: &[f64; 5], eps: f64) -> Self {
        if amplitude(cov, eps) >= DOUBLE_FROM {
            Precision::Double
        } else {
            Precision::DoubleDouble
        }
    }
}

/// The first conjugate time, in tau = t / eps, of the normal extremal from q_e with the
/// covector p0 = L^-T diag(eps^(1 - w)) P, in (tau_min, tau_max], or None. Below tau_min no zero
/// is sought (t = 0 is a zero of the unscaled determinant). With eps = 1, P = L^T p0 is the
/// covector in the adapted coordinates and tau = t. `winv` is W^-1 of the cost. The arithmetic
/// is [`Precision::for_extremal`]'s.
pub fn conjugate_time(
    p: &Params,
    cov: [f64; 5],
    eps: f64,
    winv: [[f64; 2]; 2],
    l: &[[f64; 5]; 5],
    tau_min: f64,
    tau_max: f64,
) -> Result<Option<f64>> {
    let precision = Precision::for_extremal(&cov, eps);
    conjugate_time_in(p, cov, eps, winv, l, (tau_min, tau_max), precision)
}

/// [`conjugate_time`] in the given arithmetic: the first of [`determinant_zeros`].
pub fn conjugate_time_in(
    p: &Params,
    cov: [f64; 5],
    eps: f64,
    winv: [[f64; 2]; 2],
    l: &[[f64; 5]; 5],
    window: (f64, f64),
    precision: Precision,
) -> Result<Option<f64>> {
    let zeros = determinant_zeros(p, cov, eps, winv, l, window, precision, Zeros::First)?;
    Ok(zeros.first().copied())
}

/// Which zeros of dq(t)/dp0 [`determinant_zeros`] looks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zeros {
    /// The first conjugate time: the integration stops after its sign change.
    First,
    /// Every sign change in the window, integrated to its end.
    All,
}

/// The tau in the window (tau_min, tau_max] where dq(t)/dp0 changes sign, in order, in the given
/// arithmetic: the first alone, or all of them (see [`Zeros`]). Arguments as [`conjugate_time`].
#[allow(clippy::too_many_arguments)]
pub fn determinant_zeros(
    p: &Params,
    cov: [f64; 5],
    eps: f64,
    winv: [[f64; 2]; 2],
    l: &[[f64; 5]; 5],
    (tau_min, tau_max): (f64, f64),
    precision: Precision,
    which: Zeros,
) -> Result<Vec<f64>> {
    for v in cov.iter().chain(winv.iter().flatten()) {
        check_finite("extremal input", *v)?;
    }
    check_positive("tau_min", tau_min)?;
    check_positive("tau_max", tau_max)?;
    if tau_min >= tau_max {
        return Err(Error::InvalidParameter {
            name: "tau_min",
            requirement: "below tau_max",
            value: format!("{tau_min} (tau_max = {tau_max})"),
        });
    }
    let dil = Dilation::new(l, eps)?;
    let window = (tau_min, tau_max);
    match precision {
        Precision::DoubleDouble => zeros_along(&dil, Pair::Dop853, p, cov, winv, window, which),
        Precision::Double => {
            zeros_along(&dil.to_double(), Pair::Dopri5, p, cov, winv, window, which)
        }
    }
}

/// Z at tau = 0: Y = 0, Pi = P, and dZ/dP = (0, I).
fn initial_state(cov: &[f64; 5]) -> [f64; N] {
    let mut z0 = [0.0; N];
    z0[5..10].copy_from_slice(cov);
    for j in 0..5 {
        z0[10 + 5 * (5 + j) + j] = 1.0;
    }
    z0
}

/// The pair: DOP853 in double-double, whose right-hand side is smooth to far below the
/// tolerance; Dormand-Prince 5(4) in f64, whose rounding (about 1e-13 / eps^2 in the flow, more
/// in the Hessian's block d^2H*/dp^2, which the dilation multiplies by eps^-4) DOP853's larger
/// weights amplify: at amplitude 0.011 to 0.02 it kept the double-double times only to 1e-10
/// against 1e-11 for the 5(4) pair (docs/synthesis.md).
fn zeros_along<S: Working>(
    dil: &Dilation<S>,
    pair: Pair,
    p: &Params,
    cov: [f64; 5],
    winv: [[f64; 2]; 2],
    (tau_min, tau_max): (f64, f64),
    which: Zeros,
) -> Result<Vec<f64>> {
    let ps = p.to_scalar::<S>();
    let z0 = initial_state(&cov);
    // For the first zero alone, stop at the first step end past tau_min whose trusted sign
    // differs from the first such end's: the zero search then has a sign change among its own
    // samples (it samples every step end too), and the steps before are those of the whole
    // window, so it finds the same first zero.
    let mut first_sign = None;
    let stop = |s: &Step<N>| {
        // the step end as `Trajectory::zeros` computes it
        let end = s.t0() + (s.t1() - s.t0());
        if which == Zeros::All || end <= tau_min {
            return false;
        }
        let (det, trusted) = scaled_determinant(&s.eval(end));
        if !trusted {
            return false;
        }
        let sign = det < 0.0;
        *first_sign.get_or_insert(sign) != sign
    };
    let traj = Trajectory::until(
        pair,
        |z: &[f64; N]| dil.rhs(&ps, &winv, z),
        z0,
        tau_max,
        stop,
    )?;
    traj.zeros(&|_t, z: &[f64; N]| scaled_determinant(z), tau_min)
}

/// [`conjugate_time`] for many (P, eps), in parallel, in the given arithmetic or (None) each in
/// [`Precision::for_extremal`]'s. Each is integrated alone, so the result does not depend on
/// the number of threads.
pub fn conjugate_times(
    p: &Params,
    covs: &[([f64; 5], f64)],
    winv: [[f64; 2]; 2],
    l: &[[f64; 5]; 5],
    (tau_min, tau_max): (f64, f64),
    precision: Option<Precision>,
) -> Result<Vec<Option<f64>>> {
    if covs.is_empty() {
        return Err(Error::Empty("the covectors"));
    }
    par_map(covs.len(), |i| {
        let (cov, eps) = covs[i];
        let prec = precision.unwrap_or_else(|| Precision::for_extremal(&cov, eps));
        conjugate_time_in(p, cov, eps, winv, l, (tau_min, tau_max), prec)
    })
}
