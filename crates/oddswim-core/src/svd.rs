//! Singular values of a bracket family through faer's SVD.

use crate::error::{Error, Result};
use faer::Mat;

/// Singular values, largest first, of the 5 x n matrix with the given columns.
pub fn singular_values(cols: &[[f64; 5]]) -> Result<Vec<f64>> {
    let m = Mat::<f64>::from_fn(5, cols.len(), |i, j| cols[j][i]);
    let mut s = m
        .singular_values()
        .map_err(|e| Error::Numerical(format!("SVD did not converge: {e:?}")))?;
    s.sort_by(|a, b| b.total_cmp(a));
    Ok(s)
}
