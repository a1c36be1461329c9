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
fn fixed_size(cols: &[[f64; 5]]) -> Option<Vec<f64>> {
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

fn by_faer(cols: &[[f64; 5]], big: f64) -> Result<Vec<f64>> {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// nalgebra's and faer's singular values agree to rounding, relative to the largest, on
    /// matrices whose singular values span ten decades (built as U diag(s) V^T from
    /// Householder reflections, so the exact values are known too).
    #[test]
    fn fixed_size_and_faer_agree_with_the_known_values() {
        let reflect = |v: &[f64], x: &mut [f64]| {
            let vv: f64 = v.iter().map(|a| a * a).sum();
            let vx: f64 = v.iter().zip(x.iter()).map(|(a, b)| a * b).sum();
            for (xi, vi) in x.iter_mut().zip(v) {
                *xi -= 2.0 * vx / vv * vi;
            }
        };
        for trial in 0..50 {
            let t = trial as f64;
            let exact: Vec<f64> = (0..5)
                .map(|i| 10f64.powf(-2.5 * i as f64 + (t * 0.3).sin()))
                .collect();
            for n in [5usize, 9] {
                let u: Vec<f64> = (0..5).map(|i| (1.7 * t + i as f64).sin() + 0.1).collect();
                let v: Vec<f64> = (0..n)
                    .map(|j| (0.9 * t + 2.0 * j as f64).cos() + 0.2)
                    .collect();
                // Row-wise: A = U diag(s) [I 0] V^T, with U, V single reflections.
                let mut a = vec![[0.0f64; 5]; n];
                for (i, s) in exact.iter().enumerate() {
                    let mut row = vec![0.0; n];
                    row[i] = *s;
                    reflect(&v, &mut row);
                    for (j, r) in row.iter().enumerate() {
                        a[j][i] = *r;
                    }
                }
                for col in a.iter_mut() {
                    reflect(&u, col);
                }
                let mut fast = fixed_size(&a).expect("nalgebra converges");
                let mut slow = by_faer(&a, 1.0).expect("faer converges");
                fast.sort_by(|x, y| y.total_cmp(x));
                slow.sort_by(|x, y| y.total_cmp(x));
                for ((f, s), e) in fast.iter().zip(&slow).zip(&exact) {
                    assert!(
                        (f - s).abs() < 1e-14 * exact[0],
                        "trial {trial}, n {n}: {f} vs {s}"
                    );
                    assert!(
                        (f - e).abs() < 1e-14 * exact[0],
                        "trial {trial}, n {n}: {f} vs exact {e}"
                    );
                }
                // Far from 1 in either direction, where squares leave f64: the public entry
                // point keeps every value (the scaling is exact, so the bits barely move).
                for power in [-1000, 1000] {
                    let scale = 2f64.powi(power);
                    let scaled: Vec<[f64; 5]> = a.iter().map(|c| c.map(|v| v * scale)).collect();
                    let got = singular_values(&scaled).expect("finite");
                    for (g, f) in got.iter().zip(&fast) {
                        assert!(
                            (g / scale - f).abs() < 1e-14 * exact[0],
                            "2^{power}: {g} vs {f}"
                        );
                    }
                }
            }
        }
    }
}
