//! det L(alpha) = det(f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]]) at theta = 0. It does not
//! depend on theta: every column carries the same T(theta), and det T = 1.

use crate::brackets::family_from_jets;
use crate::error::{Error, Result};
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
    Ok(det(rows))
}

/// det L and its exact gradient in (alpha_-1, alpha_+1): the degree-3 columns from order-3
/// jets are exact to order 1, and the determinant is taken on those jets.
pub fn det_l_with_gradient<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2]) -> Result<(S, [S; 2])> {
    let g = field_jets::<S, 3, 10>(p, alpha)?;
    let cols = crate::brackets::family_jets(&g, 3)?;
    let rows: [[crate::jet::Jet<S, 2, 3, 10>; 5]; 5] = std::array::from_fn(|i| cols[i].clone());
    let d = det(rows);
    Ok((d.c[0].clone(), d.gradient()))
}

/// det L in f64.
pub fn det_l(p: &Params, alpha: [f64; 2]) -> Result<f64> {
    for (name, a) in [("alpha_m1", alpha[0]), ("alpha_p1", alpha[1])] {
        crate::error::check_finite(name, a)?;
    }
    det_l_generic(&p.to_scalar::<f64>(), &alpha)
}

/// det L in double-double, for shapes near Sigma where f64 cannot resolve the sign.
pub fn det_l_dd(p: &Params, alpha: [f64; 2]) -> Result<crate::dd::DD> {
    use crate::dd::DD;
    for (name, a) in [("alpha_m1", alpha[0]), ("alpha_p1", alpha[1])] {
        crate::error::check_finite(name, a)?;
    }
    det_l_generic(
        &p.to_scalar::<DD>(),
        &[DD::from_f64(alpha[0]), DD::from_f64(alpha[1])],
    )
}

/// The exact det L at the straight shape alpha = (0, 0), for rational parameters.
pub fn det_l_straight_exact(p: &ParamsS<BigRational>) -> Result<BigRational> {
    let zero = <BigRational as Scalar>::zero();
    det_l_generic(p, &[zero.clone(), zero])
}

/// det L on the grid alpha_m1 x alpha_p1, row-major with shape (len(alpha_p1), len(alpha_m1)):
/// entry [i][j] is at (alpha_m1[j], alpha_p1[i]). Points are independent, so the result does
/// not depend on the number of threads.
pub fn det_l_grid(p: &Params, alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<Vec<f64>> {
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
    let ps = p.to_scalar::<f64>();
    let n = alpha_m1.len();
    let mut out = vec![0.0; n * alpha_p1.len()];
    out.par_chunks_mut(n)
        .zip(alpha_p1.par_iter())
        .try_for_each(|(row, &b)| -> Result<()> {
            for (v, &a) in row.iter_mut().zip(alpha_m1) {
                *v = det_l_generic(&ps, &[a, b])?;
            }
            Ok(())
        })?;
    Ok(out)
}
