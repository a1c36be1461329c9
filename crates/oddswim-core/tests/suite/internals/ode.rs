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

// DOP853 against the exact solution sin t: the step of order 8 has a local error O(h^9) (ratio
// 512 per halving), its continuous extension of order 7 O(h^8) (ratio 256); a wrong coefficient
// drops either ratio by a factor of 2 or more.
fn dop853_errors(h: f64) -> (f64, f64) {
    let y0 = [0.3f64.sin(), 0.3f64.cos()];
    let k1 = harmonic(0.3, &y0);
    let end = dop853_step(&mut harmonic, 0.3, &y0, &k1, h);
    let step_err = (end[0] - (0.3 + h).sin()).abs();
    let s = dop853_dense_step(&mut harmonic, 0.3, &y0, &k1, h);
    let t = 0.3 + 0.37 * h;
    assert_eq!(s.y1, end);
    (step_err, (s.eval(t)[0] - t.sin()).abs())
}

#[test]
fn dop853_is_eighth_order_with_a_seventh_order_extension() {
    let (s1, d1) = dop853_errors(0.4);
    let (s2, d2) = dop853_errors(0.2);
    let (step, dense) = (s1 / s2, d1 / d2);
    assert!(step > 400.0 && step < 650.0, "step ratio {step}");
    assert!(dense > 200.0 && dense < 350.0, "dense ratio {dense}");
}

#[test]
fn dop853_meets_its_tolerance_in_fewer_steps_than_dopri() -> Result<()> {
    let (mut n8, mut n5) = (0, 0);
    let mut worst_dense = 0.0f64;
    let y = dop853(
        &mut harmonic,
        0.0,
        [0.0, 1.0],
        10.0,
        1e-12,
        1e-13,
        &mut |s| {
            n8 += 1;
            for j in 1..8 {
                let t = s.t0 + (s.t1 - s.t0) * j as f64 / 8.0;
                worst_dense = worst_dense.max((s.eval(t)[0] - t.sin()).abs());
            }
            false
        },
    )?;
    dopri(
        &mut harmonic,
        0.0,
        [0.0, 1.0],
        10.0,
        1e-12,
        1e-13,
        &mut |_| {
            n5 += 1;
            false
        },
    )?;
    assert!(
        (y[0] - 10f64.sin()).abs() < 1e-10,
        "end error {}",
        y[0] - 10f64.sin()
    );
    assert!(worst_dense < 1e-10, "dense error {worst_dense}");
    assert!(
        n8 > 10 && 4 * n8 < n5,
        "{n8} steps of DOP853, {n5} of Dormand-Prince 5(4)"
    );
    Ok(())
}
