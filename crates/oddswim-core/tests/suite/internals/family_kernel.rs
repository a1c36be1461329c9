//! Tests of `family_kernel`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::family_kernel::*;
use oddswim_core::field_kernel::KernelParams;
use oddswim_core::params::Params;

/// Against the generic jets, column by column, relative to each column's size: both are
/// f64, so they differ by rounding only.
#[test]
fn family_matches_the_generic_jets() {
    let mut worst = 0.0f64;
    for (n, &(nu, k, ko)) in [
        (2.0, 1.0, 0.6),
        (1.1, 0.7, -1.3),
        (7.5, 1.4, 0.0),
        (1.2, 1.0, 2.5),
    ]
    .iter()
    .enumerate()
    {
        let params = Params::new(nu, k, ko).expect("valid parameters");
        let ps = params.to_scalar::<f64>();
        let kp = KernelParams::of(&ps);
        for i in 0..40 {
            let t = (i * 7 + n * 13) as f64;
            let alpha = [3.1 * (0.37 * t).sin(), 3.1 * (0.61 * t + 1.0).cos()];
            let fast = family(&kp, alpha);
            let reference = oddswim_core::brackets::family(&ps, &alpha, 4).expect("family");
            for (c, (f, r)) in fast.iter().zip(&reference).enumerate() {
                let size = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (a, b) in f.iter().zip(r) {
                    let e = (a - b).abs() / size;
                    worst = worst.max(e);
                    assert!(e < 1e-12, "column {c} at {alpha:?}, nu {nu}: {a} vs {b}");
                }
            }
        }
    }
    eprintln!("largest relative difference {worst:e}");
}
