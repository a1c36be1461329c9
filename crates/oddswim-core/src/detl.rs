//! det L(alpha) = det(f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]]) at theta = 0. It does not
//! depend on theta: every column carries the same T(theta), and det T = 1.

use crate::brackets::family_from_jets;
use crate::detl_kernel::det_l_row;
use crate::error::{Error, Result};
use crate::field_kernel::{angle_trig, KernelParams};
use crate::fields::field_jets;
use crate::linalg::det;
use crate::params::{Params, ParamsS};
use crate::scalar::Scalar;
use num_rational::BigRational;
use rayon::prelude::*;

/// det L at one shape, in any scalar type.
pub fn det_l_generic<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2]) -> Result<S> {
    let g = field_jets::<S, 2, 6>(p, alpha)?;
    let cols = family_from_jets(&g, 3)?;
    // det of the matrix with these columns = det of its transpose, whose rows they are.
    let rows: [[S; 5]; 5] = std::array::from_fn(|i| cols[i].clone());
    if rows.iter().flatten().any(|v| !v.magnitude().is_finite()) {
        // The elimination would take a non-finite pivot for "no pivot" and return 0.
        return Err(Error::OutOfRange("the bracket columns overflow".into()));
    }
    Ok(det(rows))
}

/// det L and its exact gradient in (alpha_-1, alpha_+1): the degree-3 columns from order-3
/// jets are exact to order 1, and the determinant is taken on their order-1 parts (the first
/// three coefficients, value then the two first derivatives: nothing above order 1 reaches
/// the value or the gradient, and order-1 jets cost a sixth of order-3 ones).
pub fn det_l_with_gradient<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2]) -> Result<(S, [S; 2])> {
    let g = field_jets::<S, 3, 10>(p, alpha)?;
    let cols = crate::brackets::family_jets(&g, 3)?;
    let rows: [[crate::jet::Jet<S, 2, 1, 3>; 5]; 5] = std::array::from_fn(|i| {
        std::array::from_fn(|c| crate::jet::Jet {
            c: std::array::from_fn(|m| cols[i][c].c[m].clone()),
        })
    });
    let d = det(rows);
    Ok((d.c[0].clone(), d.gradient()))
}

/// det L and its exact gradient in f64, with the checks of [`det_l`]: a value or gradient out
/// of f64's range (an overflow inside the jets, as for ko = 1e40) is an error, never a NaN.
pub fn det_l_gradient(p: &Params, alpha: [f64; 2]) -> Result<(f64, [f64; 2])> {
    det_l(p, alpha)?;
    let (d, g) = match det_l_with_gradient(&p.to_scalar::<f64>(), &alpha) {
        Ok(v) => v,
        Err(Error::OutOfRange(_)) => (f64::NAN, [f64::NAN; 2]),
        Err(e) => return Err(e),
    };
    let d = in_range(Ok(d), p, alpha)?;
    if g.iter().all(|v| v.is_finite()) {
        return Ok((d, g));
    }
    Err(Error::OutOfRange(format!(
        "the gradient of det L at alpha = ({:?}, {:?}) is outside the range of f64 for nu = {:?}, k = {:?}, \
         ko = {:?} (det L scales like (k^2 + ko^2)^5); keep nu, k and ko within a few decades of 1",
        alpha[0],
        alpha[1],
        p.nu(),
        p.k(),
        p.ko()
    )))
}

/// det L in f64, by the generic code (as [`det_l_grid_reference`]).
pub fn det_l(p: &Params, alpha: [f64; 2]) -> Result<f64> {
    for (name, a) in [("alpha_m1", alpha[0]), ("alpha_p1", alpha[1])] {
        crate::error::check_finite(name, a)?;
    }
    in_range(det_l_generic(&p.to_scalar::<f64>(), &alpha), p, alpha)
}

/// det L scales like (k^2 + ko^2)^5 and, for large nu, like nu^-7: parameters far from order one
/// push it out of f64. A non-finite value, or a subnormal one (precision lost to underflow,
/// including an exact 0 produced by it), is an error that says so rather than a wrong number.
/// An exact zero is kept only where it is the true value: nu = 1 makes det L vanish identically.
pub fn in_range(d: Result<f64>, p: &Params, alpha: [f64; 2]) -> Result<f64> {
    let d = match d {
        Ok(d) => d,
        Err(Error::OutOfRange(_)) => f64::INFINITY,
        Err(e) => return Err(e),
    };
    let underflow = d != 0.0 && d.abs() < f64::MIN_POSITIVE;
    let lost = d == 0.0 && p.nu() != 1.0 && scale_underflows(p);
    if d.is_finite() && !underflow && !lost {
        return Ok(d);
    }
    Err(Error::OutOfRange(format!(
        "det L at alpha = ({:?}, {:?}) is outside the range of f64 for nu = {:?}, k = {:?}, ko = {:?} (it scales \
         like (k^2 + ko^2)^5 and, for large nu, like nu^-7); keep nu, k and ko within a few hundred \
         orders of magnitude of 1 for the product, or use det_l_straight_exact for the exact value at q_e",
        alpha[0],
        alpha[1],
        p.nu(),
        p.k(),
        p.ko()
    )))
}

/// Whether det L's natural scale (k^2 + ko^2)^5 nu^-7 (nu >= 1) or nu^-12 (nu < 1) is below
/// f64's normal range, so that a computed zero may be underflow rather than a zero of det L.
fn scale_underflows(p: &Params) -> bool {
    let log_k = 10.0 * p.k().hypot(p.ko()).log10();
    let log_nu = if p.nu() >= 1.0 { -7.0 } else { -12.0 } * p.nu().log10();
    log_k + log_nu < f64::MIN_POSITIVE.log10() + 20.0
}

/// det L in double-double, for shapes near Sigma where f64 cannot resolve the sign.
pub fn det_l_dd(p: &Params, alpha: [f64; 2]) -> Result<crate::dd::DD> {
    use crate::dd::DD;
    for (name, a) in [("alpha_m1", alpha[0]), ("alpha_p1", alpha[1])] {
        crate::error::check_finite(name, a)?;
    }
    let d = det_l_generic(
        &p.to_scalar::<DD>(),
        &[DD::from_f64(alpha[0]), DD::from_f64(alpha[1])],
    );
    let hi = in_range(d.clone().map(|d| d.hi), p, alpha)?;
    d.map(|d| if hi == 0.0 { DD::ZERO } else { d })
}

/// The exact det L at the straight shape alpha = (0, 0), for rational parameters.
pub fn det_l_straight_exact(p: &ParamsS<BigRational>) -> Result<BigRational> {
    let zero = <BigRational as Scalar>::zero();
    det_l_generic(p, &[zero.clone(), zero])
}

/// det L on the grid alpha_m1 x alpha_p1, row-major with shape (len(alpha_p1), len(alpha_m1)):
/// entry [i][j] is at (alpha_m1[j], alpha_p1[i]). Points are independent, so the result does
/// not depend on the number of threads. This is the fast kernel (`detl_kernel`, on `field_kernel`);
/// [`det_l_grid_reference`] is the generic code it is tested against.
pub fn det_l_grid(p: &Params, alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<Vec<f64>> {
    let kp = KernelParams::of(&p.to_scalar::<f64>());
    // The kernel takes the sines and cosines of each grid line, computed once.
    let ta: Vec<[f64; 4]> = alpha_m1.iter().map(|&a| angle_trig(a)).collect();
    by_rows(alpha_m1, alpha_p1, |row, b| {
        det_l_row(&kp, &ta, &angle_trig(b), row);
        for (v, &a) in row.iter().zip(alpha_m1) {
            in_range(Ok(*v), p, [a, b])?;
        }
        Ok(())
    })
}

/// The grid filled row by row in parallel, `row(values, alpha_p1)` for each row.
fn by_rows(
    alpha_m1: &[f64],
    alpha_p1: &[f64],
    row: impl Fn(&mut [f64], f64) -> Result<()> + Sync,
) -> Result<Vec<f64>> {
    check_grid(alpha_m1, alpha_p1)?;
    let n = alpha_m1.len();
    let mut out = vec![0.0; n * alpha_p1.len()];
    let flag = crate::cancel::current();
    out.par_chunks_mut(n)
        .zip(alpha_p1.par_iter())
        .try_for_each(|(values, &b)| -> Result<()> {
            flag.check()?;
            row(values, b)
        })?;
    Ok(out)
}

fn check_grid(alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<()> {
    if alpha_m1.is_empty() {
        return Err(Error::Empty("alpha_m1"));
    }
    if alpha_p1.is_empty() {
        return Err(Error::Empty("alpha_p1"));
    }
    for &a in alpha_m1 {
        crate::error::check_finite("alpha_m1", a)?;
    }
    for &a in alpha_p1 {
        crate::error::check_finite("alpha_p1", a)?;
    }
    Ok(())
}

/// [`det_l_grid`] by the generic f64 code, point by point: the reference for the kernel.
pub fn det_l_grid_reference(p: &Params, alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<Vec<f64>> {
    let ps = p.to_scalar::<f64>();
    by_rows(alpha_m1, alpha_p1, |row, b| {
        for (v, &a) in row.iter_mut().zip(alpha_m1) {
            *v = in_range(det_l_generic(&ps, &[a, b]), p, [a, b])?;
        }
        Ok(())
    })
}
