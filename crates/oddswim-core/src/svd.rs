//! Singular values of a bracket family: nalgebra's fixed-size SVD for the 5 x 5 and 5 x 9
//! families, faer's for any other width.
//!
//! Both are Householder bidiagonalisation followed by shifted QR on the bidiagonal, so both are
//! backward stable. At these sizes faer's dynamic SVD spends most of its time on set-up (2.9 us
//! for 5 x 9, against 1.3 us for nalgebra's unrolled fixed-size code); it stays the path for the
//! other widths, and the fallback should nalgebra's iteration not converge.

use crate::error::{Error, Result};
use faer::Mat;
use nalgebra::SMatrix;

/// Singular values, largest first, of the 5 x n matrix with the given columns.
pub fn singular_values(cols: &[[f64; 5]]) -> Result<Vec<f64>> {
    let big = cols.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if !big.is_finite() {
        return Err(Error::OutOfRange(format!(
            "the matrix has a non-finite entry ({big}); its singular values are undefined"
        )));
    }
    // nalgebra divides by the largest entry before it squares anything; faer is given the
    // matrix scaled by a power of two (exact) to the same end: the bracket columns of extreme
    // parameters span many decades, and their squares would leave f64 inside the SVD.
    let mut s = match fixed_size(cols) {
        Some(s) => s,
        None => by_faer(cols, big)?,
    };
    s.sort_by(|a, b| b.total_cmp(a));
    Ok(s)
}

/// Iterations allowed to nalgebra's QR sweeps before faer takes over (a 5 x n matrix needs a
/// few dozen; nalgebra's own default, 0, would loop until convergence).
const MAX_ITERATIONS: usize = 500;

/// nalgebra's SVD of the 5 x n matrix for the widths it is compiled for (its dimension traits
/// need each width spelled out); None for other widths, or if the iteration did not converge.
pub fn fixed_size(cols: &[[f64; 5]]) -> Option<Vec<f64>> {
    macro_rules! of_width {
        ($n:literal) => {{
            let m = SMatrix::<f64, 5, $n>::from_fn(|i, j| cols[j][i]);
            nalgebra::SVD::try_new_unordered(m, false, false, 5.0 * f64::EPSILON, MAX_ITERATIONS)
                .map(|svd| svd.singular_values.iter().copied().collect())
        }};
    }
    match cols.len() {
        5 => of_width!(5),
        9 => of_width!(9),
        _ => None,
    }
}

pub fn by_faer(cols: &[[f64; 5]], big: f64) -> Result<Vec<f64>> {
    let scale = if big > 0.0 {
        2f64.powi(-(big.log2().ceil() as i32))
    } else {
        1.0
    };
    let m = Mat::<f64>::from_fn(5, cols.len(), |i, j| cols[j][i] * scale);
    let s = m
        .singular_values()
        .map_err(|e| Error::Numerical(format!("SVD did not converge: {e:?}")))?;
    Ok(s.into_iter().map(|v| v / scale).collect())
}
