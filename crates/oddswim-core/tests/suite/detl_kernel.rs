//! The det L grid kernel against the generic code and against double-double.

use oddswim_core::detl::{det_l_dd, det_l_grid, det_l_grid_reference};
use oddswim_core::Params;
use std::f64::consts::PI;

/// A non-uniform grid over the torus with 0 and +-pi on it, of a length that is not a
/// multiple of the kernel's lane count.
fn axis(n: usize, shift: f64) -> Vec<f64> {
    let mut v: Vec<f64> = (0..n)
        .map(|i| -PI + 2.0 * PI * (i as f64 / n as f64).powf(1.3) + shift)
        .collect();
    v.extend([0.0, PI, -PI]);
    v
}

/// Max relative error of `got` against `want` over the points where |want| >= 1e-6 max|want|.
fn rel_err(got: &[f64], want: &[f64]) -> f64 {
    let top = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    got.iter()
        .zip(want)
        .filter(|(_, w)| w.abs() >= 1e-6 * top)
        .map(|(g, w)| ((g - w) / w).abs())
        .fold(0.0, f64::max)
}

const CASES: [(f64, f64, f64); 7] = [
    (2.0, 1.0, 0.0),
    (0.5, 1.0, 0.0),
    (1.2, 1.0, 0.0),
    (1.7, 0.8, 0.25),
    (5.0, 2.0, -1.0),
    (10.0, 1.0, 0.0),
    (30.0, 0.3, 0.7),
];

#[test]
fn kernel_matches_double_double_to_1e10() {
    for (nu, k, ko) in CASES {
        let p = Params::new(nu, k, ko).unwrap();
        let (am, ap) = (axis(37, 0.01), axis(29, -0.02));
        let fast = det_l_grid(&p, &am, &ap).unwrap();
        let dd: Vec<f64> = ap
            .iter()
            .flat_map(|&b| am.iter().map(move |&a| (a, b)))
            .map(|(a, b)| det_l_dd(&p, [a, b]).unwrap().hi)
            .collect();
        let reference = det_l_grid_reference(&p, &am, &ap).unwrap();
        let (e_fast, e_ref) = (rel_err(&fast, &dd), rel_err(&reference, &dd));
        println!("nu {nu} k {k} ko {ko}: kernel {e_fast:.2e}, generic {e_ref:.2e}");
        assert!(e_fast <= 1e-10, "nu {nu}: kernel error {e_fast:e}");
    }
}

#[test]
fn kernel_agrees_with_the_generic_code_and_has_the_symmetries() {
    // The swap alpha_-1 <-> alpha_+1 and the mirror alpha -> -alpha leave det L unchanged
    // (docs/conventions.md); the kernel does not use either, so both are independent checks.
    let n = 41; // symmetric about 0, and not a multiple of the lane count
    let ax: Vec<f64> = (0..n)
        .map(|i| -3.0 + 6.0 * i as f64 / (n - 1) as f64)
        .collect();
    for (nu, k, ko) in CASES {
        let p = Params::new(nu, k, ko).unwrap();
        let fast = det_l_grid(&p, &ax, &ax).unwrap();
        let reference = det_l_grid_reference(&p, &ax, &ax).unwrap();
        assert!(rel_err(&fast, &reference) <= 1e-10, "nu {nu}");
        let at = |i: usize, j: usize| fast[i * n + j];
        let swapped: Vec<f64> = (0..n * n).map(|m| at(m % n, m / n)).collect();
        let mirrored: Vec<f64> = (0..n * n)
            .map(|m| at(n - 1 - m / n, n - 1 - m % n))
            .collect();
        assert!(rel_err(&swapped, &fast) <= 1e-10, "swap, nu {nu}");
        assert!(rel_err(&mirrored, &fast) <= 1e-10, "mirror, nu {nu}");
    }
}

#[test]
fn the_last_partial_block_and_a_single_point_are_right() {
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    for n in [1, 7, 8, 9, 15, 17] {
        let ax: Vec<f64> = (0..n).map(|i| -2.9 + 0.33 * i as f64).collect();
        let fast = det_l_grid(&p, &ax, &ax[..1]).unwrap();
        let reference = det_l_grid_reference(&p, &ax, &ax[..1]).unwrap();
        assert_eq!(fast.len(), n);
        assert!(rel_err(&fast, &reference) <= 1e-10, "n {n}");
    }
}

#[test]
fn f64_fields_match_the_generic_jets() {
    use oddswim_core::field_kernel::{fields_f64, KernelParams};
    use oddswim_core::fields::field_jets;
    for (nu, k, ko) in CASES {
        let p = Params::new(nu, k, ko).unwrap().to_scalar::<f64>();
        let kp = KernelParams::of(&p);
        for i in 0..200 {
            let alpha = [
                -PI + 2.0 * PI * ((i as f64 * 0.618_034) % 1.0),
                -PI + 2.0 * PI * ((i as f64 * 0.414_214 + 0.3) % 1.0),
            ];
            let want = field_jets::<f64, 1, 3>(&p, &alpha).unwrap();
            let got = fields_f64(&kp, alpha, true);
            let values = fields_f64(&kp, alpha, false);
            for g in 0..2 {
                let scale = (0..3)
                    .flat_map(|m| want[g].iter().map(move |j| j.c[m].abs()))
                    .fold(0.0f64, f64::max);
                for c in 0..5 {
                    for (m, coefficient) in got[g].iter().enumerate() {
                        let e = (coefficient[c] - want[g][c].c[m]).abs();
                        assert!(
                            e <= 1e-13 * scale,
                            "nu {nu} {alpha:?} g{g} comp {c} coef {m}"
                        );
                    }
                    assert_eq!(values[g][0][c], got[g][0][c]);
                }
            }
        }
    }
}
