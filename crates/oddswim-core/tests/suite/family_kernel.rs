//! The f64 kernel of the degree-4 family (`Swimmer::bracket_matrix` with jets) against the
//! generic jets in double-double, and its exact symmetries.

use oddswim_core::brackets::family;
use oddswim_core::dd::DD;
use oddswim_core::family_kernel;
use oddswim_core::field_kernel::KernelParams;
use oddswim_core::scalar::Scalar;
use oddswim_core::{Method, Params, Swimmer};
use proptest::prelude::*;

/// Bracket degree of each of the nine columns.
const DEGREE: [i32; 9] = [1, 1, 2, 3, 3, 4, 4, 4, 4];

fn column_size(c: &[f64; 5]) -> f64 {
    c.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Each column to 1e-12 of its size against the generic jets evaluated in double-double
    /// (about 32 digits, so the reference's own error is negligible).
    #[test]
    fn kernel_matches_double_double(
        nu in 1.02..30.0f64, k in 0.3..3.0f64, ko in -2.0..2.0f64,
        a in -3.2..3.2f64, b in -3.2..3.2f64,
    ) {
        let p = Params::new(nu, k, ko).expect("valid parameters");
        let fast = family_kernel::family(&KernelParams::of(&p.to_scalar::<f64>()), [a, b]);
        let reference = family(&p.to_scalar::<DD>(), &[DD::lift(a), DD::lift(b)], 4)
            .expect("finite family");
        for (c, (f, r)) in fast.iter().zip(&reference).enumerate() {
            let r: [f64; 5] = std::array::from_fn(|i| r[i].to_f64());
            let size = column_size(&r);
            for (x, y) in f.iter().zip(&r) {
                prop_assert!((x - y).abs() <= 1e-12 * size,
                    "column {}: {:?} against {:?}", c, f, r);
            }
        }
    }

    /// The reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha), u -> -u: at theta = 0 a
    /// degree-d bracket at -alpha is (-1)^d M times its value at alpha, M = diag(1, -1, -1, -1, -1).
    /// The kernel uses no symmetry, so this checks all of it, signs and all.
    #[test]
    fn kernel_is_equivariant_under_the_reflection(
        nu in 1.02..30.0f64, ko in -2.0..2.0f64, a in -3.2..3.2f64, b in -3.2..3.2f64,
    ) {
        let p = KernelParams::of(&Params::new(nu, 1.0, ko).expect("valid").to_scalar::<f64>());
        let (at, mirrored) = (family_kernel::family(&p, [a, b]), family_kernel::family(&p, [-a, -b]));
        for c in 0..9 {
            let sign = (-1f64).powi(DEGREE[c]);
            let size = column_size(&at[c]);
            for i in 0..5 {
                let m = if i == 0 { 1.0 } else { -1.0 };
                prop_assert!((mirrored[c][i] - sign * m * at[c][i]).abs() <= 1e-12 * size,
                    "column {} entry {}: {} against {}", c, i, mirrored[c][i], sign * m * at[c][i]);
            }
        }
    }
}

/// What users call: the family through `bracket_matrix` (kernel) and its singular values
/// (nalgebra) keep their singular values at the images of a shape under the mirror and the
/// swap (a map the kernel does not see either), against the generic jets and faer.
#[test]
fn singular_values_are_the_same_at_the_images_and_by_the_generic_path() {
    for (nu, ko) in [(2.0, 0.0), (2.0, 0.6), (7.5, -1.3), (1.2, 0.2)] {
        let s = Swimmer::new(nu, 1.0, ko).expect("valid");
        let ps = s.params.to_scalar::<f64>();
        for n in 0..20 {
            let t = n as f64;
            let a = [3.0 * (1.3 * t).sin(), 3.0 * (0.7 * t + 0.4).cos()];
            let sv = s.singular_values(a, 4).expect("finite");
            let generic = family(&ps, &a, 4).expect("finite");
            let by_faer = faer::Mat::<f64>::from_fn(5, 9, |i, j| generic[j][i])
                .singular_values()
                .expect("faer converges");
            for (x, y) in sv.iter().zip(&by_faer) {
                assert!(
                    (x - y).abs() <= 1e-13 * sv[0],
                    "{a:?}: {sv:?} against faer {by_faer:?}"
                );
            }
            for image in [[-a[0], -a[1]], [a[1], a[0]], [-a[1], -a[0]]] {
                let t = s.singular_values(image, 4).expect("finite");
                for (x, y) in sv.iter().zip(&t) {
                    assert!(
                        (x - y).abs() <= 1e-11 * sv[0],
                        "{a:?} -> {image:?}: {sv:?} against {t:?}"
                    );
                }
            }
            let cols = s.bracket_matrix(a, 3, Method::Jet).expect("finite");
            assert_eq!(cols.len(), 5);
        }
    }
}
