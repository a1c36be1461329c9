//! Tests of `svd`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::svd::*;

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
