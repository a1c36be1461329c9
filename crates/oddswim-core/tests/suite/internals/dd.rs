//! Tests of `dd`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::dd::*;

#[test]
fn pythagoras_to_double_double_precision() {
    for &x in &[0.1, 0.7, 1.053_464_935_557_32, 2.5, -3.0, 10.0, 123.456] {
        let (s, c) = DD::from_f64(x).sin_cos();
        let one = s * s + c * c;
        assert!((one - DD::ONE).abs().to_f64() < 1e-30, "x={x}: {one}");
    }
}

// The expected words are mpmath's, printed as f64; some round to the f64 of pi/4 or 1/sqrt(2).
#[allow(clippy::approx_constant)]
#[test]
fn sin_cos_match_mpmath_in_both_words() {
    // (x, sin hi, sin lo, cos hi, cos lo): mpmath at 50 digits, split into two f64 words.
    let table = [
        (
            1.0,
            0.8414709848078965,
            1.776845092935536e-18,
            0.5403023058681398,
            -4.760954612604417e-17,
        ),
        (
            2.0,
            0.9092974268256817,
            -1.4020906557816256e-17,
            -0.4161468365471424,
            1.990596398957495e-17,
        ),
        (
            0.5,
            0.479425538604203,
            -5.103969860556013e-18,
            0.8775825618903728,
            -4.2623149864279997e-17,
        ),
        (
            10.0,
            -0.5440211108893698,
            -3.8949898668223557e-17,
            -0.8390715290764524,
            -1.4147119988953418e-17,
        ),
        // The ends of the reduced range and of the series' range, and a large argument.
        (
            -0.7853981633974483,
            -0.7071067811865475,
            -4.1036934489363755e-17,
            0.7071067811865476,
            -2.6687565161377232e-17,
        ),
        (
            3.9269908169872414,
            -0.7071067811865475,
            4.555867113418558e-17,
            -0.7071067811865477,
            5.1114262000343567e-17,
        ),
        (
            100.0,
            -0.5063656411097588,
            -3.050947053792115e-18,
            0.8623188722876839,
            4.334809858136501e-17,
        ),
        (
            0.19634954084936207,
            0.19509032201612825,
            1.2257524332813087e-17,
            0.9807852804032304,
            2.004016961283549e-17,
        ),
    ];
    for (x, sh, sl, ch, cl) in table {
        let (s, c) = DD::from_f64(x).sin_cos();
        assert!(
            (s - DD { hi: sh, lo: sl }).abs().to_f64() < 1e-31,
            "sin({x}) = {s}"
        );
        assert!(
            (c - DD { hi: ch, lo: cl }).abs().to_f64() < 1e-31,
            "cos({x}) = {c}"
        );
    }
}

#[test]
fn division_recovers_the_dividend() {
    let a = DD::from_f64(1.0) / DD::from_f64(3.0);
    let back = a * DD::from_f64(3.0);
    assert!((back - DD::ONE).abs().to_f64() < 1e-32);
    // 1/3 has the low word 1.850371707708594e-17 (exact value of 1/3 - fl(1/3)).
    assert!((a.lo - 1.850_371_707_708_594e-17).abs() < 1e-31);
}
