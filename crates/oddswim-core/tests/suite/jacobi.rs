//! The full model's first conjugate times (jacobi): the same extremal described at two
//! amplitudes, and the dilation against its inverse. The exact symmetries (reflection, mirror,
//! K-scaling) are tested from Python, tests/test_synthesis_full.py.

use oddswim_core::jacobi::{
    amplitude, conjugate_time, conjugate_time_in, determinant_zeros, Dilation, Precision, Zeros,
};
use oddswim_core::structure::WEIGHTS;
use oddswim_core::{Params, Result};

/// The adapted frame at the straight shape for (nu, k, k_o) = (2, 1, 3/5), from the exact
/// nilpotent model (structure.nilpotent), as floats: its columns f1, f2, [f1, f2] and the two
/// brackets of length 3. Any invertible frame gives the same times in exact arithmetic; the
/// adapted one makes every dilated component of order one, which the integrator needs.
const L: [[f64; 5]; 5] = [
    [0.0, 0.0, 4.08, 0.0, 0.0],
    [0.8, -0.2, 0.0, -23.59872, -94.39488],
    [-1.68, -6.72, 0.0, -77.55264, 19.38816],
    [5.64, 12.36, 0.0, 31.72608, -412.43904],
    [0.84, 13.56, 0.0, 222.08256, 348.98688],
];
const ID: [[f64; 2]; 2] = [[1.0, 0.0], [0.0, 1.0]];

#[test]
fn one_extremal_at_two_amplitudes_has_one_conjugate_time() -> Result<()> {
    // p0 = L^-T diag(eps^(1 - w)) P at eps, or with eps = 1 and the covector diag(eps^(1 - w)) P:
    // the same extremal, so tau_c(eps) eps = t_c. The first in double-double, the second in f64.
    let p = Params::new(2.0, 1.0, 0.6)?;
    let cov = [0.6, 0.8, 0.5, 0.3, -0.2];
    let eps = 0.02;
    let tau = conjugate_time_in(&p, cov, eps, ID, &L, (0.5, 40.0), Precision::DoubleDouble)?
        .expect("a conjugate time");
    let scaled: [f64; 5] = std::array::from_fn(|k| cov[k] * eps.powi(1 - i32::from(WEIGHTS[k])));
    let window = (0.5 * eps, 40.0 * eps);
    let t = conjugate_time_in(&p, scaled, 1.0, ID, &L, window, Precision::Double)?
        .expect("a conjugate time");
    assert!((tau * eps - t).abs() < 1e-8 * t, "{} vs {t}", tau * eps);
    // The default arithmetic is chosen from the extremal, not from its description.
    let (a, b) = (amplitude(&cov, eps), amplitude(&scaled, 1.0));
    assert!((a - b).abs() < 1e-15 * a, "{a} vs {b}");
    assert_eq!(Precision::for_extremal(&cov, eps), Precision::Double);
    let auto = conjugate_time(&p, cov, eps, ID, &L, 0.5, 40.0)?.expect("a conjugate time");
    assert!((auto - tau).abs() < 1e-8 * tau, "{auto} vs {tau}");
    Ok(())
}

#[test]
fn the_dilation_and_its_inverse_are_inverse() -> Result<()> {
    let d = Dilation::new(&L, 1e-3)?;
    let z = [0.3, -0.2, 0.7, 1.1, -0.4, 0.5, 0.9, -1.3, 0.2, 0.6];
    let back = d.to_dilated(&d.to_swimmer(&z));
    for k in 0..10 {
        assert!(
            (back[k] - z[k]).abs() < 1e-14,
            "{k}: {} vs {}",
            back[k],
            z[k]
        );
    }
    Ok(())
}

#[test]
fn f64_and_double_double_give_one_time_at_finite_amplitude() -> Result<()> {
    // Two arithmetics of one formula: from the amplitude where the default is f64 (0.01) they
    // must agree to the accuracy of the integration; far below it f64 is not used by default.
    let p = Params::new(2.0, 1.0, 0.6)?;
    for cov in [
        [0.6, 0.8, 0.5, 0.3, -0.2],
        [-0.952, 0.306, -0.805, 0.872, 0.547],
    ] {
        for eps in [0.01, 0.03] {
            assert_eq!(Precision::for_extremal(&cov, eps), Precision::Double);
            let t: Vec<f64> = [Precision::Double, Precision::DoubleDouble]
                .into_iter()
                .map(|prec| {
                    conjugate_time_in(&p, cov, eps, ID, &L, (0.5, 25.0), prec)?
                        .ok_or(oddswim_core::Error::Numerical("no conjugate time".into()))
                })
                .collect::<Result<_>>()?;
            assert!(
                (t[0] - t[1]).abs() < 1e-11 * t[1],
                "{cov:?} at {eps}: {t:?}"
            );
        }
        assert_eq!(
            Precision::for_extremal(&cov, 0.002),
            Precision::DoubleDouble
        );
    }
    Ok(())
}

#[test]
fn stopping_at_the_first_zero_finds_the_zero_of_the_whole_window() -> Result<()> {
    // The first conjugate time stops the integration after the first sign change; over the
    // whole window (which here holds more than one zero) the first zero must be the same, bit
    // for bit, in either arithmetic.
    let p = Params::new(2.0, 1.0, 0.6)?;
    let cases = [
        ([0.6, 0.8, 0.5, 0.3, -0.2], 0.03, Precision::Double),
        (
            [-0.952, 0.306, -0.805, 0.872, 0.547],
            0.05,
            Precision::Double,
        ),
        ([0.6, 0.8, 0.5, 0.3, -0.2], 0.004, Precision::DoubleDouble),
    ];
    for (cov, eps, prec) in cases {
        let window = (0.5, 30.0);
        let first = conjugate_time_in(&p, cov, eps, ID, &L, window, prec)?;
        let all = determinant_zeros(&p, cov, eps, ID, &L, window, prec, Zeros::All)?;
        assert!(all.len() > 1, "{cov:?} at {eps}: {all:?}");
        assert_eq!(first, Some(all[0]), "{cov:?} at {eps}");
    }
    Ok(())
}
