//! Tests of `jet`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use oddswim_core::error::Result;
use oddswim_core::jet::*;
use oddswim_core::scalar::Scalar;

type J23 = Jet<f64, 2, 3, 10>;
type J32 = Jet<f64, 3, 2, 10>;

/// Position of an exponent vector in the layout (out of range, so indexing fails, if absent).
fn index(e: [u8; 2]) -> usize {
    J23::EXPONENTS
        .iter()
        .position(|&f| f == e)
        .unwrap_or(usize::MAX)
}

#[test]
fn layout_is_graded() {
    assert_eq!(J23::EXPONENTS[0], [0, 0]);
    assert_eq!(J23::EXPONENTS[1], [1, 0]);
    assert_eq!(J23::EXPONENTS[2], [0, 1]);
    assert_eq!(J23::DEGREE, [0, 1, 1, 2, 2, 2, 3, 3, 3, 3]);
    assert_eq!(J32::DEGREE, [0, 1, 1, 1, 2, 2, 2, 2, 2, 2]);
}

#[test]
fn product_of_polynomials_matches_hand_expansion() {
    // (1 + x + 2y)(3 - y + x y) = 3 + 3x + 5y + x y... truncated at degree 3:
    // 3 + 3x + 6y - y - xy + x y + x^2 y + 2 x y^2 - 2 y^2
    let x = J23::variable(0, 0.0);
    let y = J23::variable(1, 0.0);
    let one = J23::constant(1.0);
    let a = one.clone() + x.clone() + y.scale(&2.0);
    let b = J23::constant(3.0) - y.clone() + &x * &y;
    let p = &a * &b;
    let get = |e: [u8; 2]| p.c[index(e)];
    assert_eq!(get([0, 0]), 3.0);
    assert_eq!(get([1, 0]), 3.0);
    assert_eq!(get([0, 1]), 5.0);
    assert_eq!(get([1, 1]), 0.0);
    assert_eq!(get([0, 2]), -2.0);
    assert_eq!(get([2, 1]), 1.0);
    assert_eq!(get([1, 2]), 2.0);
}

#[test]
fn sin_cos_are_exact_taylor_coefficients_in_rationals() -> Result<()> {
    type JQ = Jet<BigRational, 1, 5, 6>;
    let two = <BigRational as Scalar>::from_i64(2);
    let x = JQ::variable(0, <BigRational as Scalar>::zero()).scale(&two);
    let (s, c) = x.sin_cos()?;
    // sin 2x = 2x - 8x^3/6 + 32x^5/120, cos 2x = 1 - 2x^2 + 16 x^4/24.
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    assert_eq!(
        s.c.to_vec(),
        vec![q(0, 1), q(2, 1), q(0, 1), q(-4, 3), q(0, 1), q(4, 15)]
    );
    assert_eq!(
        c.c.to_vec(),
        vec![q(1, 1), q(0, 1), q(-2, 1), q(0, 1), q(2, 3), q(0, 1)]
    );
    Ok(())
}

#[test]
fn sin_cos_jet_matches_finite_differences_off_zero() -> Result<()> {
    let a = 0.7;
    let x = J23::variable(0, a) + J23::variable(1, 0.0).scale(&2.0);
    let (s, _) = x.sin_cos()?;
    // d/dy sin(x + 2y) = 2 cos(a); d^2/dx dy = -2 sin(a): coefficient of xy is -2 sin a.
    assert!((s.c[2] - 2.0 * a.cos()).abs() < 1e-15);
    assert!((s.c[4] + 2.0 * a.sin()).abs() < 1e-15);
    // x^3 coefficient of sin: -cos(a)/6
    assert!((s.c[index([3, 0])] + a.cos() / 6.0).abs() < 1e-15);
    Ok(())
}

#[test]
fn reciprocal_times_self_is_one() {
    let x = J23::variable(0, 0.3);
    let y = J23::variable(1, -0.2);
    let p = J23::constant(2.0) + &x * &y + y.clone();
    let one = &p * &p.recip();
    assert!((one.c[0] - 1.0).abs() < 1e-15);
    assert!(one.c[1..].iter().all(|v| v.abs() < 1e-14), "{:?}", one.c);
}

#[test]
fn derivative_lowers_degree() {
    let x = J23::variable(0, 0.0);
    let y = J23::variable(1, 0.0);
    let p = &(&x * &x) * &y; // x^2 y
    let d = p.deriv(0); // 2 x y
    assert_eq!(d.c[index([1, 1])], 2.0);
    assert_eq!(d.c.iter().filter(|v| **v != 0.0).count(), 1);
}

/// f(a, b) = sin(a) b^2 + 1 / (2 + a b): products, a sine and a reciprocal.
fn f<const NV: usize, const LEN: usize>(
    a: &Jet<f64, NV, 2, LEN>,
    b: &Jet<f64, NV, 2, LEN>,
) -> Result<Jet<f64, NV, 2, LEN>> {
    let (s, _) = a.sin_cos()?;
    let two = Jet::constant(2.0);
    Ok(s.mul_jet(b).mul_jet(b) + (two + a.mul_jet(b)).recip())
}

#[test]
fn a_jet_embedded_in_more_variables_is_the_same_function_computed_there() -> Result<()> {
    // Independent method: the same f computed on jets in all 5 variables, with a and b as
    // variables 3 and 1 of them.
    type J2 = Jet<f64, 2, 2, 6>;
    type J5 = Jet<f64, 5, 2, 21>;
    let (a, b) = (0.3, -0.7);
    const TABLE: [usize; 6] = tables::embedding::<2, 6, 5, 21>(2, [3, 1]);
    let small: J5 = f(&J2::variable(0, a), &J2::variable(1, b))?.embed(&TABLE);
    let direct = f(&J5::variable(3, a), &J5::variable(1, b))?;
    for (m, (x, y)) in small.c.iter().zip(&direct.c).enumerate() {
        assert!(
            (x - y).abs() <= 1e-15,
            "monomial {:?}: {x} vs {y}",
            J5::EXPONENTS[m]
        );
    }
    // Monomials in the other three variables are absent, not merely small.
    assert!(direct
        .c
        .iter()
        .zip(&J5::EXPONENTS)
        .all(|(c, e)| { e[0] + e[2] + e[4] == 0 || *c == 0.0 }));
    Ok(())
}

#[test]
#[should_panic(expected = "distinct")]
fn an_embedding_with_a_repeated_variable_is_refused() {
    let _ = tables::embedding::<2, 6, 5, 21>(2, [3, 3]);
}
