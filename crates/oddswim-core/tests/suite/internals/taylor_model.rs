//! Tests of `taylor_model`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use num_traits::{FromPrimitive, Signed};
use oddswim_core::interval::Iv;
use oddswim_core::jet::Jet;
use oddswim_core::taylor_model::*;
use std::ops::{Add, Mul, Sub};

type Fast = Tm<f64, 2, 4, 15>;

/// The model at one normalised offset: the polynomial evaluated in inari, plus the
/// remainder.
fn at(t: &Fast, h: [f64; 2]) -> Iv {
    let mut v = t.rem;
    for (m, e) in Jet::<f64, 2, 4, 15>::EXPONENTS.iter().enumerate() {
        let mut term = Iv::point(t.poly.c[m]);
        for (&hv, &ev) in h.iter().zip(e) {
            for _ in 0..ev {
                term = term * Iv::point(hv);
            }
        }
        v = v + term;
    }
    v
}

fn q(x: f64) -> BigRational {
    BigRational::from_f64(x).expect("finite")
}

/// Many additions and products whose rounding accumulates: the recurrence
/// z <- z x - 0.375 y z + 0.1, in f64 Taylor models and in exact rationals at points of
/// the box (the independent value). The constants are floats, so that all the width at a
/// point comes from the rounding bound.
fn recurrence<S: Clone + Add<Output = S> + Sub<Output = S> + Mul<Output = S>>(
    x: S,
    y: S,
    third: S,
    tenth: S,
) -> S {
    let mut z = tenth.clone();
    for _ in 0..40 {
        z = z.clone() * x.clone() - y.clone() * z * third.clone() + tenth.clone();
    }
    z
}

#[test]
fn float_models_enclose_the_exact_value_and_need_their_rounding_bound() {
    let third = Iv::point(0.375);
    for (n, rad) in [[0.0, 0.0], [1e-3, 2e-3], [0.05, 0.05]]
        .into_iter()
        .enumerate()
    {
        let (cx, cy) = (0.7 + 0.01 * n as f64, -0.45);
        let x = Fast::variable(0, cx, rad[0]);
        let y = Fast::variable(1, cy, rad[1]);
        let z = recurrence(x, y, Fast::constant(third), Fast::constant(Iv::point(0.1)));
        assert!(z.rem.sup() > 0.0, "rounding must reach the remainder");
        for h in [[0.0, 0.0], [1.0, -1.0], [-0.3, 0.8], [0.9, 0.9]] {
            // Exact: the f64 inputs as rationals, at centre + rad s.
            let exact = recurrence(
                q(cx) + q(rad[0]) * q(h[0]),
                q(cy) + q(rad[1]) * q(h[1]),
                q(0.375),
                q(0.1),
            );
            let e = at(&z, h);
            let (lo, hi) = (q(e.inf()), q(e.sup()));
            assert!(lo <= exact && exact <= hi, "{exact} outside {e:?} at {h:?}");
            // Without the remainder the polynomial alone misses the exact value at the
            // centre: the enclosure's width there is the rounding bound.
            if h == [0.0, 0.0] {
                let c0 = q(z.poly.c[0]);
                assert!(c0 != exact);
                assert!((c0 - &exact).abs() < q(z.rem.mag()));
            }
        }
    }
}

/// add_up and mul_up bound the exact sum and product from above, against exact rationals,
/// over normal, subnormal, tiny and huge operands; and plain round-to-nearest does not (so
/// the test fails if they lose their rounding).
#[test]
fn rounded_up_operations_bound_the_exact_results() {
    let mut values = vec![
        0.0,
        f64::from_bits(1),
        1e-310,
        f64::MIN_POSITIVE,
        1e-200,
        0.1,
        1.0 / 3.0,
        1.0,
        1.0 + f64::EPSILON,
        3.0,
        1e200,
        f64::MAX,
    ];
    // A fixed linear congruential draw of positive floats over many binades.
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    for _ in 0..200 {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let mantissa = 1.0 + (x >> 11) as f64 / (1u64 << 53) as f64;
        let exponent = ((x >> 3) % 120) as i32 - 60;
        values.push(mantissa * 2f64.powi(exponent));
    }
    let (mut nearest_short, mut cases) = (0, 0);
    for &a in &values {
        for &b in &values {
            let (qa, qb) = (q(a), q(b));
            let sum = add_up(a, b);
            assert!(sum.is_infinite() || q(sum) >= &qa + &qb, "{a:e} + {b:e}");
            let product = mul_up(a, b);
            let exact = &qa * &qb;
            assert!(
                product.is_infinite() || q(product) >= exact,
                "{a:e} * {b:e}"
            );
            if (a * b).is_finite() && q(a * b) < exact {
                nearest_short += 1;
            }
            cases += 1;
        }
    }
    assert!(
        cases > 40_000 && nearest_short > 1000,
        "{nearest_short} of {cases}"
    );
    // Exact zeros stay exact, and what cannot be bounded stays so.
    assert_eq!((mul_up(0.0, 5.0), add_up(0.0, 5.0)), (0.0, 5.0));
    assert!(mul_up(f64::NAN, 2.0).is_nan() && add_up(f64::INFINITY, 1.0).is_infinite());
}
