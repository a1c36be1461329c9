//! The four shapes fixed by the reflection, and why the step exceeds 4 where Sigma meets them.
//!
//! The reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha) maps the model to itself,
//! with u -> -u, for any k and ko. It fixes (theta, alpha) = (0, alpha*) when alpha* = -alpha*
//! modulo 2 pi: alpha* in {(0, 0), (0, pi), (pi, 0), (pi, pi)}. At such a shape its linear part
//! M = diag(1, -1, -1, -1, -1) sends f_i to -f_i, so a bracket of degree d to (-1)^d times itself:
//! - odd-degree brackets lie in the 4-space x = 0, even-degree ones on the x axis;
//! - det L = [f1,f2]_x * D4, with D4 = det of (f1, f2, [f1,[f1,f2]], [f2,[f1,f2]]) in that 4-space;
//! - the degree-4 brackets only add to the x axis, so the degree-4 family has rank 5 exactly when
//!   det L does not vanish (when [f1,f2]_x is not 0).
//!
//! So wherever Sigma = {det L = 0} passes through a fixed shape, no degree-4 minor is non-zero
//! there, and the step is at least 5. This module proves that this happens, by enclosures of
//! det L at the shape for two rational nu with opposite signs, and measures the step there with
//! the degree-5 brackets.

use crate::brackets::degree_five;
use crate::certify::enclose;
use crate::error::{Error, Result};
use crate::fields::field_jets;
use crate::interval::Iv;
use crate::params::{Params, ParamsS};
use num_rational::BigRational;

/// The shapes fixed by alpha -> -alpha (mod 2 pi), as multiples of pi.
pub const FIXED_SHAPES: [[u8; 2]; 4] = [[0, 0], [0, 1], [1, 0], [1, 1]];

/// The shape with each angle 0 or pi, as intervals (pi enclosed by inari).
fn shape_iv(shape: [u8; 2]) -> [Iv; 2] {
    shape.map(|m| {
        if m == 0 {
            Iv::point(0.0)
        } else {
            Iv(inari::Interval::PI)
        }
    })
}

fn shape_f64(shape: [u8; 2]) -> [f64; 2] {
    shape.map(|m| m as f64 * std::f64::consts::PI)
}

fn check_shape(shape: [u8; 2]) -> Result<()> {
    if shape.iter().all(|&m| m <= 1) {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "shape",
            requirement: "two multiples of pi, each 0 or 1",
            value: format!("{shape:?}"),
        })
    }
}

/// A rigorous enclosure of det L at a fixed shape, for exact rational parameters.
pub fn det_l_enclosure(p: &ParamsS<BigRational>, shape: [u8; 2]) -> Result<Iv> {
    check_shape(shape)?;
    crate::detl::det_l_generic(&enclose(p), &shape_iv(shape))
}

/// A proved sign change of det L at a fixed shape between nu_lo and nu_hi (k, ko fixed).
#[derive(Clone, Debug)]
pub struct SignChange {
    pub shape: [u8; 2],
    pub nu_lo: BigRational,
    pub nu_hi: BigRational,
    /// Enclosures of det L at the shape for nu_lo and nu_hi: of opposite strict signs.
    pub at_lo: Iv,
    pub at_hi: Iv,
}

/// Some nu in (nu_lo, nu_hi) puts the fixed shape on Sigma, if the enclosures of det L there at
/// the two ends have opposite strict signs (det L is continuous in nu). None if they do not.
pub fn sign_change(
    nu_lo: &BigRational,
    nu_hi: &BigRational,
    k: &BigRational,
    ko: &BigRational,
    shape: [u8; 2],
) -> Result<Option<SignChange>> {
    if nu_hi <= nu_lo {
        return Err(Error::InvalidParameter {
            name: "nu_hi",
            requirement: "above nu_lo",
            value: format!("{nu_hi} (nu_lo {nu_lo})"),
        });
    }
    let at = |nu: &BigRational| {
        det_l_enclosure(
            &ParamsS::rational(nu.clone(), k.clone(), ko.clone())?,
            shape,
        )
    };
    let (at_lo, at_hi) = (at(nu_lo)?, at(nu_hi)?);
    let opposite =
        (at_lo.sup() < 0.0 && at_hi.inf() > 0.0) || (at_lo.inf() > 0.0 && at_hi.sup() < 0.0);
    Ok(opposite.then(|| SignChange {
        shape,
        nu_lo: nu_lo.clone(),
        nu_hi: nu_hi.clone(),
        at_lo,
        at_hi,
    }))
}

/// Where det L at the fixed shape changes sign for nu in [lo, hi], by bisection in
/// double-double (k, ko given): the approximate nu, or an error if the ends have the same sign.
pub fn locate(k: f64, ko: f64, shape: [u8; 2], lo: f64, hi: f64) -> Result<f64> {
    check_shape(shape)?;
    let alpha = shape_f64(shape);
    let f = |nu: f64| -> Result<f64> {
        let p = Params::new(nu, k, ko)?;
        Ok(crate::detl::det_l_dd(&p, alpha)?.hi)
    };
    let (mut a, mut b) = (lo, hi);
    let (fa, fb) = (f(a)?, f(b)?);
    if fa.signum() == fb.signum() {
        return Err(Error::InvalidParameter {
            name: "nu range",
            requirement: "det L at the shape of opposite signs at its two ends",
            value: format!("[{lo}, {hi}]: {fa:e} and {fb:e}"),
        });
    }
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if f(m)?.signum() == fa.signum() {
            a = m;
        } else {
            b = m;
        }
    }
    Ok(0.5 * (a + b))
}

/// Singular values, largest first, of the family up to degree 4 (9 columns) and of the family
/// with the eight right-nested degree-5 brackets [f_i,[f_j,[f_k,[f1,f2]]]] added (17 columns),
/// at a shape, from order-4 jets in double-double.
pub fn degree_five_singular_values(p: &Params, alpha: [f64; 2]) -> Result<[Vec<f64>; 2]> {
    let ps = p.to_scalar::<crate::dd::DD>();
    let a = alpha.map(crate::dd::DD::from_f64);
    let g = field_jets::<crate::dd::DD, 4, 15>(&ps, &a)?;
    let cols = degree_five(&g)?;
    let values: Vec<[f64; 5]> = cols
        .iter()
        .map(|f| std::array::from_fn(|c| f[c].c[0].to_f64()))
        .collect();
    Ok([
        crate::svd::singular_values(&values[..9])?,
        crate::svd::singular_values(&values)?,
    ])
}
