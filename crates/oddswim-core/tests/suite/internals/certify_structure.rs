//! Tests of `certify::structure`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::certify::structure::*;
use oddswim_core::interval::Iv;
use oddswim_core::params::ParamsS;

pub(crate) fn at(nu: f64) -> ParamsS<Iv> {
    ParamsS {
        nu: Iv::point(nu),
        k: Iv::point(1.0),
        ko: Iv::point(0.0),
    }
}

#[test]
fn the_gradient_enclosure_holds_the_finite_difference_of_det_l() {
    // Central differences of the f64 det L (an independent method), step 1e-4: their error
    // is about 1e-8 of the value's scale, far inside the tolerance below.
    let p = oddswim_core::params::Params::new(2.0, 1.0, 0.0).expect("valid");
    for (a, b) in [(0.3, -0.5), (2.0, 1.0), (-1.2, 2.5)] {
        let x = [
            Iv::point(a).hull(Iv::point(a + 1e-9)),
            Iv::point(b).hull(Iv::point(b + 1e-9)),
        ];
        let e = evaluate_with::<f64, 3, 10>(&at(2.0), &x, Need::Gradient).expect("evaluates");
        let h = 1e-4;
        let d = |da: f64, db: f64| oddswim_core::detl::det_l(&p, [a + da, b + db]).expect("det L");
        let fd = [
            (d(h, 0.0) - d(-h, 0.0)) / (2.0 * h),
            (d(0.0, h) - d(0.0, -h)) / (2.0 * h),
        ];
        for (g, f) in e.gradient.iter().zip(fd) {
            let tol = 1e-6 * f.abs().max(d(0.0, 0.0).abs());
            assert!(
                g.inf() - tol <= f && f <= g.sup() + tol,
                "({a}, {b}): {f} not in {g:?}"
            );
        }
    }
}

#[test]
fn at_nu_star_the_growth_on_sigma_is_not_2_3_4_5_near_pi_0() {
    // nu* = 1.198446973422 (docs/certificate.md, "Degree 5"): Sigma passes through the
    // shape (pi, 0), fixed by alpha -> -alpha, where the degree-4 family has rank 4.
    let options = StructureOptions {
        max_level: 10,
        ..StructureOptions::default()
    };
    let s = sigma_structure(&at(1.198446973422), &options).expect("runs");
    assert!(s.covered && !s.certified());
    let failing: Vec<&StructureBox> = s
        .boxes
        .iter()
        .filter(|b| !matches!(b.verdict, Verdict::Regular(_) | Verdict::Smooth { .. }))
        .collect();
    assert!(!failing.is_empty());
    for b in failing {
        let [a, c] = b.cell.sides();
        // Within a box or so of (pi, 0) on the torus (pi and -pi are one point).
        let near_pi =
            a.sup() > std::f64::consts::PI - 0.02 || a.inf() < -std::f64::consts::PI + 0.02;
        assert!(near_pi && c.inf() < 0.02 && c.sup() > -0.02, "{:?}", b.cell);
    }
}

#[test]
fn subsets_are_all_k_subsets_in_order() {
    assert_eq!(subsets::<2>(3), vec![[0, 1], [0, 2], [1, 2]]);
    assert_eq!(subsets::<4>(5).len(), 5);
    assert_eq!(subsets::<5>(9).len(), 126);
    assert!(subsets::<3>(2).is_empty());
}
