//! Tests of `ode`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::error::Result;
use oddswim_core::ode::*;

// y' = [y1, -y0], y(0) = (0, 1): y0 = sin t.
fn harmonic(_t: f64, y: &[f64; 2]) -> [f64; 2] {
    [y[1], -y[0]]
}

#[test]
fn rk4_is_fourth_order() {
    let err =
        |n| (rk4(&mut harmonic, 0.0, [0.0, 1.0], 1.0, n, &mut |_, _| {})[0] - 1f64.sin()).abs();
    let ratio = err(20) / err(40);
    assert!((ratio - 16.0).abs() < 1.0, "ratio {ratio}");
}

#[test]
fn dopri_meets_its_tolerance() -> Result<()> {
    let mut n = 0;
    let y = dopri(
        &mut harmonic,
        0.0,
        [0.0, 1.0],
        10.0,
        1e-10,
        1e-12,
        &mut |_| {
            n += 1;
            false
        },
    )?;
    assert!((y[0] - 10f64.sin()).abs() < 1e-8);
    assert!(n > 10);
    Ok(())
}

#[test]
fn dense_output_is_fourth_order() {
    // The interpolant's error at mid-step is O(h^5) (ratio 32 per halving); a cubic
    // interpolant would give O(h^4) (ratio 16), and wrong weights O(h^3) or worse.
    let mid_err = |h: f64| {
        let y0 = [0.3f64.sin(), 0.3f64.cos()];
        let k1 = harmonic(0.3, &y0);
        let (s, _, _) = dopri_step(&mut harmonic, 0.3, &y0, &k1, h);
        (s.eval(0.3 + 0.37 * h)[0] - (0.3 + 0.37 * h).sin()).abs()
    };
    let ratio = mid_err(0.4) / mid_err(0.2);
    assert!(ratio > 26.0 && ratio < 40.0, "ratio {ratio}");
}
