//! Singular values of a bracket family through faer's SVD.

use crate::error::{Error, Result};
use faer::Mat;

/// Singular values, largest first, of the 5 x n matrix with the given columns. The matrix is
/// scaled by a power of two (exact) so that its largest entry is near 1: the bracket columns of
/// extreme parameters span many decades, and their squares would leave f64 inside the SVD.
pub fn singular_values(cols: &[[f64; 5]]) -> Result<Vec<f64>> {
    let big = cols.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if !big.is_finite() {
        return Err(Error::OutOfRange(format!(
            "the matrix has a non-finite entry ({big}); its singular values are undefined"
        )));
    }
    let scale = if big > 0.0 {
        2f64.powi(-(big.log2().ceil() as i32))
    } else {
        1.0
    };
    let m = Mat::<f64>::from_fn(5, cols.len(), |i, j| cols[j][i] * scale);
    let mut s = m
        .singular_values()
        .map_err(|e| Error::Numerical(format!("SVD did not converge: {e:?}")))?;
    for v in &mut s {
        *v /= scale;
    }
    s.sort_by(|a, b| b.total_cmp(a));
    Ok(s)
}
