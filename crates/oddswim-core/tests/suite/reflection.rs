//! Sigma through the shapes fixed by the reflection, where the step is 5.

use num_rational::BigRational;
use oddswim_core::brackets::family;
use oddswim_core::reflection::{degree_five_singular_values, locate, sign_change, FIXED_SHAPES};
use oddswim_core::Params;
use std::f64::consts::PI;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(n.into(), d.into())
}

#[test]
fn odd_brackets_lie_in_x_zero_and_even_ones_on_the_x_axis() {
    // The parity the reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha) forces at its
    // fixed shapes, for any k and ko (the model's symmetry, not the code's).
    for (nu, k, ko) in [(2.0, 1.0, 0.0), (1.3, 0.7, 0.4), (5.0, 2.0, -1.5)] {
        let p = Params::new(nu, k, ko).unwrap().to_scalar::<f64>();
        for shape in FIXED_SHAPES {
            let alpha = shape.map(|m| m as f64 * PI);
            let cols = family(&p, &alpha, 4).unwrap();
            let scale = cols.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            for (j, col) in cols.iter().enumerate() {
                let odd = matches!(j, 0 | 1 | 3 | 4);
                for (c, v) in col.iter().enumerate() {
                    if (c == 0) == odd {
                        assert!(
                            v.abs() <= 1e-12 * scale,
                            "nu {nu} {shape:?} col {j} comp {c}: {v}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn sigma_crosses_0_pi_near_nu_1_1984_and_the_step_there_is_5() {
    // The crossing: nu* = 1.19844697342195 by scipy's brentq on the f64 det L at (0, pi)
    // (an independent root finder on the generic f64 code), and by the bisection here in
    // double-double.
    let nu_star = locate(1.0, 0.0, [0, 1], 1.19, 1.21).unwrap();
    assert!((nu_star - 1.198_446_973_421_95).abs() < 1e-11, "{nu_star}");
    // Proved by enclosures: a sign change for nu in [1.1984, 1.1985] at (0, pi) and (pi, 0),
    // for k = 1 and for an odd modulus (the K-scaling lemma: the zero does not move).
    for (k, ko) in [(q(1, 1), q(0, 1)), (q(1, 2), q(3, 5))] {
        for shape in [[0, 1], [1, 0]] {
            let s = sign_change(&q(11984, 10000), &q(11985, 10000), &k, &ko, shape).unwrap();
            assert!(s.is_some(), "{shape:?}");
        }
        // No sign change at the other two fixed shapes (det L keeps its sign there).
        for shape in [[0, 0], [1, 1]] {
            assert!(
                sign_change(&q(11984, 10000), &q(11985, 10000), &k, &ko, shape)
                    .unwrap()
                    .is_none()
            );
        }
    }
    // A range that misses nu* has no proved sign change.
    assert!(sign_change(&q(2, 1), &q(3, 1), &q(1, 1), &q(0, 1), [0, 1])
        .unwrap()
        .is_none());
    // At nu*, the degree-4 family has rank 4 at (0, pi) (s5/s1 at round-off), and the degree-5
    // brackets restore rank 5: the step there is exactly 5. Away from nu* it is 4.
    let p = Params::new(nu_star, 1.0, 0.0).unwrap();
    let [s4, s5] = degree_five_singular_values(&p, [0.0, PI]).unwrap();
    assert!(s4[4] / s4[0] < 1e-12, "{s4:?}");
    assert!(s5[4] / s5[0] > 1e-6, "{s5:?}");
    let p = Params::new(1.19, 1.0, 0.0).unwrap();
    let [s4, _] = degree_five_singular_values(&p, [0.0, PI]).unwrap();
    assert!(s4[4] / s4[0] > 1e-6, "{s4:?}");
}

#[test]
fn bad_input_is_named() {
    assert!(locate(1.0, 0.0, [0, 2], 1.1, 1.3)
        .unwrap_err()
        .to_string()
        .contains("shape"));
    let e = locate(1.0, 0.0, [0, 1], 2.0, 3.0).unwrap_err().to_string();
    assert!(e.contains("opposite signs"), "{e}");
    assert!(sign_change(&q(2, 1), &q(1, 1), &q(1, 1), &q(0, 1), [0, 1]).is_err());
}
