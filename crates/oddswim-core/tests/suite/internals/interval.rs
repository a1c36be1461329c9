//! Tests of `interval`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use oddswim_core::interval::*;
use oddswim_core::scalar::Scalar;

#[test]
fn sin_cos_enclose_libm_and_are_tight() {
    // Reference: libm's sin/cos, accurate to 1 ulp, widened by 2 ulps.
    for k in -400..=400 {
        let x = k as f64 * 0.0157;
        for w in [0.0, 1e-9, 1e-3, 0.3] {
            let (s, c) = sin_cos_interval(Iv::new(x - w, x + w).0);
            for y in [x - w, x, x + w] {
                let (ls, lc) = y.sin_cos();
                let tol = 4.0 * f64::EPSILON;
                assert!(s.inf() <= ls + tol && ls - tol <= s.sup(), "sin {y}");
                assert!(c.inf() <= lc + tol && lc - tol <= c.sup(), "cos {y}");
            }
            // Width: about 2w for the first derivative, plus w^2 and rounding.
            assert!(s.wid() <= 2.0 * w + w * w + 4e-15, "{x} {w} {}", s.wid());
        }
    }
}

#[test]
fn division_by_an_interval_holding_zero_is_everything() {
    assert_eq!(Iv::one() / Iv::new(-1.0, 2.0), Iv::ENTIRE);
    assert_eq!(Iv::one() / Iv::zero(), Iv::ENTIRE);
}

#[test]
fn rationals_are_enclosed() {
    use num_bigint::BigInt;
    // 1/3 is not a float: the enclosure must be strict and one or two ulps wide.
    let third = BigRational::new(BigInt::from(1), BigInt::from(3));
    let e = Iv::from_rational(&third);
    assert!(e.inf() < 1.0 / 3.0 + 1e-16 && e.sup() > 1.0 / 3.0 - 1e-16);
    assert!(e.inf() < e.sup() && e.sup() - e.inf() < 1e-15);
    // 2^60 + 1 is not an f64 either.
    let big = BigInt::from(2u64.pow(60) + 1);
    let e = Iv::from_rational(&BigRational::from_integer(big));
    assert!(e.inf() <= 2f64.powi(60) && e.sup() > 2f64.powi(60));
}
