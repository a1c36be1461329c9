//! The cost of a manoeuvre (Section 6).
//!
//! - Phi, the curvature of the one-form alpha^T J S(alpha)^{-1} dalpha of Theorem thm:cost;
//! - the curvature of the reconstruction connection: the body velocity is A(alpha) alphadot with
//!   A = G_r S^{-1} (G_r: the rigid rows of (g1 g2), S: its shape block);
//! - the small-amplitude expansion of the one-period map in the gait's Fourier coefficients c,
//!   by jets in c carried through the integrator (every RK stage works on jets).
//!
//! Everything is in the physical sign of `fields`; Appendix A's sign flips S, so it flips Phi.

use crate::error::{Error, Result};
use crate::fields::{field_jets, field_jets_of, FieldJet};
use crate::jet::Jet;
use crate::ode::{solve, Integrator};
use crate::params::{Params, ParamsS};
use crate::scalar::Scalar;

/// S^{-1} as jets, with S[c][i] = g_i[3 + c] (columns are the fields).
fn shape_inverse<S: Scalar, const ORD: usize, const LEN: usize>(
    g: &[FieldJet<S, ORD, LEN>; 2],
) -> [[Jet<S, 2, ORD, LEN>; 2]; 2] {
    let s = |c: usize, i: usize| &g[i][3 + c];
    let det = s(0, 0).mul_jet(s(1, 1)) - s(0, 1).mul_jet(s(1, 0));
    let inv_det = det.recip();
    [
        [s(1, 1).mul_jet(&inv_det), -s(0, 1).mul_jet(&inv_det)],
        [-s(1, 0).mul_jet(&inv_det), s(0, 0).mul_jet(&inv_det)],
    ]
}

/// Phi(alpha) = d_{alpha_-1} w_2 - d_{alpha_+1} w_1 for w = alpha^T J S^{-1} dalpha, J = [[0,1],[-1,0]].
pub fn phi<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2]) -> Result<S> {
    let g = field_jets::<S, 1, 3>(p, alpha)?;
    let inv = shape_inverse(&g);
    let a0 = Jet::<S, 2, 1, 3>::variable(0, alpha[0].clone());
    let a1 = Jet::<S, 2, 1, 3>::variable(1, alpha[1].clone());
    // w_i = sum_j alpha_j (J S^{-1})_{j i} = alpha_0 (S^{-1})_{1 i} - alpha_1 (S^{-1})_{0 i}
    let w: [Jet<S, 2, 1, 3>; 2] =
        std::array::from_fn(|i| a0.mul_jet(&inv[1][i]) - a1.mul_jet(&inv[0][i]));
    Ok(w[1].deriv(0).c[0].clone() - w[0].deriv(1).c[0].clone())
}

/// Phi in f64 at a validated shape, with an error instead of a non-finite value.
pub fn phi_f64(p: &Params, alpha: [f64; 2]) -> Result<f64> {
    crate::error::check_finite("alpha_m1", alpha[0])?;
    crate::error::check_finite("alpha_p1", alpha[1])?;
    let v = phi(&p.to_scalar::<f64>(), &alpha)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::OutOfRange(format!(
            "Phi at alpha = ({:?}, {:?}) is outside the range of f64 for nu = {:?}, k = {:?}, ko = {:?}",
            alpha[0],
            alpha[1],
            p.nu(),
            p.k(),
            p.ko()
        )))
    }
}

/// The reconstruction connection's curvature at a shape, body frame, components (x, y, theta).
#[derive(Clone, Debug, PartialEq)]
pub struct Curvature<S> {
    /// dA = d_{alpha_-1} A_2 - d_{alpha_+1} A_1, per component.
    pub d_a: [S; 3],
    /// The se(2) bracket [A_1, A_2] at the shape (zero in theta: se(2)'s bracket has no
    /// rotation part).
    pub bracket: [S; 3],
    /// The curvature dA + [A_1, A_2]: a small closed shape loop of signed area `a` moves the
    /// swimmer by `a * total` in the body frame of its start, to leading order (the bracket
    /// term is the second-order Magnus term of h' = h A alphadot).
    pub total: [S; 3],
}

pub fn reconstruction_curvature<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2]) -> Result<Curvature<S>> {
    let g = field_jets::<S, 1, 3>(p, alpha)?;
    let inv = shape_inverse(&g);
    // A[r][j] = sum_i g_i[r] (S^{-1})_{i j}, r = x, y, theta.
    let a: [[Jet<S, 2, 1, 3>; 2]; 3] = std::array::from_fn(|r| {
        std::array::from_fn(|j| g[0][r].mul_jet(&inv[0][j]) + g[1][r].mul_jet(&inv[1][j]))
    });
    let d_a: [S; 3] =
        std::array::from_fn(|r| a[r][1].deriv(0).c[0].clone() - a[r][0].deriv(1).c[0].clone());
    let v = |j: usize| std::array::from_fn(|r| a[r][j].c[0].clone());
    Ok(Curvature::new(d_a, v(0), v(1)))
}

impl<S: Scalar> Curvature<S> {
    /// From dA and the connection's two columns A_1, A_2 (each (x, y, theta)) at the shape.
    pub fn new(d_a: [S; 3], a1: [S; 3], a2: [S; 3]) -> Curvature<S> {
        let [x1, y1, w1] = a1;
        let [x2, y2, w2] = a2;
        // [(v1, w1), (v2, w2)] = (w1 J0 v2 - w2 J0 v1, 0) with J0 (x, y) = (-y, x).
        let bracket = [
            -(w1.clone() * y2) + w2.clone() * y1,
            w1 * x2 - w2 * x1,
            S::zero(),
        ];
        let total = std::array::from_fn(|r| d_a[r].clone() + bracket[r].clone());
        Curvature {
            d_a,
            bracket,
            total,
        }
    }
}

/// Outputs of the one-period map, in this order.
pub const COMPONENTS: [&str; 6] = ["x", "y", "theta", "alpha_m1", "alpha_p1", "area"];

/// A component of the one-period map as a polynomial in the n gait coefficients c:
/// value = linear . c + c^T Q c + T[c, c, c] + ..., with Q (n x n) and T (n x n x n) symmetric,
/// row-major.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Form {
    /// The value at the base gait (zero at c = 0 for every motion).
    pub value: f64,
    pub linear: Vec<f64>,
    pub quadratic: Vec<f64>,
    /// Empty unless the expansion went to order 3.
    pub cubic: Vec<f64>,
}

/// The expansion of the one-period map in c, per component of [`COMPONENTS`].
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodForms {
    /// Number of coefficients: 4 per harmonic, laid out as (harmonic, joint, (cos, sin)).
    pub n: usize,
    pub order: usize,
    pub period: f64,
    /// From rest at the straight shape (false), or on the steady periodic orbit (true), whose
    /// start alpha*(c) is the fixed point of the shape map, found degree by degree.
    pub steady: bool,
    pub components: Vec<Form>,
}

/// Expand the one-period map to `order` (2 or 3) in the coefficients of a gait with
/// `harmonics` harmonics (1-3 at order 2, 1-2 at order 3) at frequency omega, about c = 0. The
/// placement starts at zero; the motion is in the frame of the start.
pub fn period_forms(
    p: &Params,
    omega: f64,
    harmonics: usize,
    order: usize,
    steady: bool,
    method: Integrator,
) -> Result<PeriodForms> {
    if !(1..=3).contains(&harmonics) {
        return Err(Error::InvalidParameter {
            name: "harmonics",
            requirement: "1, 2 or 3",
            value: harmonics.to_string(),
        });
    }
    if order < 2 {
        return Err(Error::InvalidParameter {
            name: "order",
            requirement: "2 or 3",
            value: order.to_string(),
        });
    }
    period_forms_at(
        p,
        omega,
        &vec![0.0; 4 * harmonics],
        order,
        steady,
        method,
        None,
    )
}

/// The same expansion about the gait with coefficients `base` (4 per harmonic, zero mean):
/// order 1 gives the exact gradient of every per-cycle quantity at a finite-amplitude gait.
/// On the steady orbit the start alpha*(base) is found by Newton first, and the expansion
/// moves it with c (the implicit function theorem, degree by degree); `guess` is a start for
/// that Newton iteration (the start of a nearby gait).
pub fn period_forms_at(
    p: &Params,
    omega: f64,
    base: &[f64],
    order: usize,
    steady: bool,
    method: Integrator,
    guess: Option<[f64; 2]>,
) -> Result<PeriodForms> {
    crate::error::check_finite("omega", omega)?;
    if omega <= 0.0 || !(2.0 * std::f64::consts::PI / omega).is_finite() {
        return Err(Error::InvalidParameter {
            name: "omega",
            requirement: "positive, with a finite period 2 pi / omega",
            value: format!("{omega:?}"),
        });
    }
    for &v in base {
        crate::error::check_finite("coeffs", v)?;
    }
    method.validate()?;
    let harmonics = base.len() / 4;
    if !base.len().is_multiple_of(4) || !(1..=3).contains(&harmonics) {
        return Err(Error::BadLength {
            what: "gait coefficients (4 per harmonic, 1-3 harmonics)",
            got: base.len(),
            expected: 4 * harmonics.clamp(1, 3),
        });
    }
    type Run = fn(&Params, f64, &[f64], bool, Integrator, Option<[f64; 2]>) -> Result<PeriodForms>;
    let run: Run = match (harmonics, order) {
        (1, 1) => expand::<6, 1, 7, 42>,
        (2, 1) => expand::<10, 1, 11, 66>,
        (3, 1) => expand::<14, 1, 15, 90>,
        (1, 2) => expand::<6, 2, 28, 168>,
        (2, 2) => expand::<10, 2, 66, 396>,
        (3, 2) => expand::<14, 2, 120, 720>,
        (1, 3) => expand::<6, 3, 84, 504>,
        (2, 3) => expand::<10, 3, 286, 1716>,
        (3, 3) => {
            return Err(Error::InvalidParameter {
                name: "harmonics",
                requirement: "1 or 2 at order 3",
                value: harmonics.to_string(),
            })
        }
        _ => {
            return Err(Error::InvalidParameter {
                name: "order",
                requirement: "1, 2 or 3",
                value: order.to_string(),
            })
        }
    };
    run(p, omega, base, steady, method, guess)
}

/// Variables 0 and 1 are the initial shape alpha(0); variables 2.. are c. The state is
/// (x, y, theta, alpha_m1, alpha_p1, area) as jets, flattened for the f64 integrators.
fn expand<const NV: usize, const ORD: usize, const LEN: usize, const FLAT: usize>(
    p: &Params,
    omega: f64,
    base: &[f64],
    steady: bool,
    method: Integrator,
    guess: Option<[f64; 2]>,
) -> Result<PeriodForms> {
    type J<const NV: usize, const ORD: usize, const LEN: usize> = Jet<f64, NV, ORD, LEN>;
    const { assert!(FLAT == 6 * LEN) };
    let harmonics = (NV - 2) / 4;
    let ps = p.to_scalar::<f64>();
    let period = 2.0 * std::f64::consts::PI / omega;
    let unflatten = |y: &[f64; FLAT]| -> [J<NV, ORD, LEN>; 6] {
        std::array::from_fn(|k| Jet {
            c: std::array::from_fn(|m| y[k * LEN + m]),
        })
    };
    let rhs = |t: f64, y: &[f64; FLAT]| -> Result<[f64; FLAT]> {
        let st = unflatten(y);
        let (a, b) = (&st[3], &st[4]);
        let mut u = [J::<NV, ORD, LEN>::zero(), J::zero()];
        for n in 0..harmonics {
            let (s, c) = ((n + 1) as f64 * omega * t).sin_cos();
            for (j, uj) in u.iter_mut().enumerate() {
                // degree-1 monomial of variable v sits at index 1 + v
                uj.c[3 + 4 * n + 2 * j] = c;
                uj.c[4 + 4 * n + 2 * j] = s;
                uj.c[0] += base[4 * n + 2 * j] * c + base[4 * n + 2 * j + 1] * s;
            }
        }
        let v = [u[0].clone() - a.clone(), u[1].clone() - b.clone()];
        let g = field_jets_of(&ps, a, b)?;
        let loc: [J<NV, ORD, LEN>; 5] =
            std::array::from_fn(|c| g[0][c].mul_jet(&v[0]) + g[1][c].mul_jet(&v[1]));
        let (s, c) = st[2].sin_cos()?;
        let d = [
            c.mul_jet(&loc[0]) - s.mul_jet(&loc[1]),
            s.mul_jet(&loc[0]) + c.mul_jet(&loc[1]),
            loc[2].clone(),
            loc[3].clone(),
            loc[4].clone(),
            (a.mul_jet(&loc[4]) - b.mul_jet(&loc[3])).scale(&0.5),
        ];
        let mut out = [0.0; FLAT];
        for (k, dk) in d.iter().enumerate() {
            out[k * LEN..(k + 1) * LEN].copy_from_slice(&dk.c);
        }
        Ok(out)
    };
    // The initial shape: variables 0 and 1 about the straight shape (from rest), or about the
    // steady orbit's start of the base gait.
    let start = if steady {
        let gait = crate::gait::Gait::from_coefficients(omega, [0.0; 2], base)?;
        crate::simulate::steady_start(p, &gait, method, guess)?
    } else {
        [0.0; 2]
    };
    let mut y0 = [0.0; FLAT];
    y0[3 * LEN] = start[0];
    y0[4 * LEN] = start[1];
    y0[3 * LEN + 1] = 1.0; // alpha_m1(0) = start + variable 0
    y0[4 * LEN + 2] = 1.0; // alpha_p1(0) = start + variable 1
    let end = unflatten(&solve(rhs, y0, period, method)?);
    // The initial shape as a function of c: zero from rest, the fixed point alpha*(c) on the
    // steady orbit. With M = I - dP/dalpha0, alpha* = M^{-1} (P(alpha*, c) - dP/dalpha0 alpha*)
    // gains one exact degree per pass (the right side sees alpha* only at higher degree).
    let vars: [J<NV, ORD, LEN>; NV] = std::array::from_fn(|v| {
        if v < 2 {
            J::zero()
        } else {
            J::variable(v, 0.0)
        }
    });
    let mut args = vars.clone();
    if steady {
        let pa = [[end[3].c[1], end[3].c[2]], [end[4].c[1], end[4].c[2]]];
        let m = [[1.0 - pa[0][0], -pa[0][1]], [-pa[1][0], 1.0 - pa[1][1]]];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        if !det.is_finite() || det.abs() < 1e-300 {
            return Err(Error::Numerical(
                "the one-period shape map has no isolated fixed point near the straight shape"
                    .into(),
            ));
        }
        let minv = [
            [m[1][1] / det, -m[0][1] / det],
            [-m[1][0] / det, m[0][0] / det],
        ];
        // In deviations from the base: d = P(start + d, base + dc) - P(start, base). Dropping the
        // value keeps the base's own fixed-point residual (Newton's, ~1e-14) out of the expansion.
        for _ in 0..ORD {
            let r: [J<NV, ORD, LEN>; 2] = std::array::from_fn(|c| {
                let mut v =
                    end[3 + c].compose(&args) - args[0].scale(&pa[c][0]) - args[1].scale(&pa[c][1]);
                v.c[0] = 0.0;
                v
            });
            let next: [J<NV, ORD, LEN>; 2] =
                std::array::from_fn(|c| r[0].scale(&minv[c][0]) + r[1].scale(&minv[c][1]));
            args[0] = next[0].clone();
            args[1] = next[1].clone();
        }
    }
    let components = end.iter().map(|j| dense_form(&j.compose(&args))).collect();
    Ok(PeriodForms {
        n: NV - 2,
        order: ORD,
        period,
        steady,
        components,
    })
}

/// Symmetric dense coefficients of a jet in the variables 2.. (variables 0, 1 must be absent).
fn dense_form<const NV: usize, const ORD: usize, const LEN: usize>(
    j: &Jet<f64, NV, ORD, LEN>,
) -> Form {
    let n = NV - 2;
    let mut form = Form {
        value: j.c[0],
        linear: vec![0.0; n],
        quadratic: if ORD >= 2 { vec![0.0; n * n] } else { vec![] },
        cubic: if ORD >= 3 {
            vec![0.0; n * n * n]
        } else {
            vec![]
        },
    };
    for (m, e) in Jet::<f64, NV, ORD, LEN>::EXPONENTS.iter().enumerate() {
        let coeff = j.c[m];
        if coeff == 0.0 {
            continue;
        }
        // The monomial as a sorted list of coefficient indices, with repetition.
        let mut idx = vec![];
        for (v, &k) in e.iter().enumerate().skip(2) {
            idx.extend(std::iter::repeat_n(v - 2, k as usize));
        }
        match idx.len() {
            0 => {}
            1 => form.linear[idx[0]] = coeff,
            2 => {
                let (i, k) = (idx[0], idx[1]);
                let share = if i == k { coeff } else { coeff / 2.0 };
                form.quadratic[i * n + k] = share;
                form.quadratic[k * n + i] = share;
            }
            3 => {
                let perms = permutations(&idx);
                let share = coeff / perms.len() as f64;
                for [a, b, c] in perms {
                    form.cubic[(a * n + b) * n + c] = share;
                }
            }
            _ => {}
        }
    }
    form
}

/// The distinct orderings of three indices.
fn permutations(idx: &[usize]) -> Vec<[usize; 3]> {
    let mut out: Vec<[usize; 3]> = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ]
    .iter()
    .map(|p| [idx[p[0]], idx[p[1]], idx[p[2]]])
    .collect();
    out.sort_unstable();
    out.dedup();
    out
}
