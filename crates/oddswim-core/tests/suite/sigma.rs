//! Sigma: the paper's point, its singular values, and the traced curves.

use oddswim_core::sigma::{bisect, trace, wrap};
use oddswim_core::{Method, Params, Swimmer};

/// docs/conventions.md: Sigma meets the anti-diagonal (a, -a) at a = 1.05346493555732... for nu = 2.
const A_CONVENTIONS: f64 = 1.053_464_935_557_32;

fn within_last_digit(value: f64, printed: f64, unit: f64) -> bool {
    (value - printed).abs() <= unit
}

#[test]
fn sigma_meets_the_antidiagonal_at_the_documented_point_for_every_ko() {
    for ko in [0.0, 0.6, -1.3] {
        let p = Params::new(2.0, 1.0, ko).unwrap();
        let pt = bisect(&p, [0.9, -0.9], [1.2, -1.2], 0.0).unwrap();
        assert!(
            (pt.alpha[0] - A_CONVENTIONS).abs() < 1e-13,
            "ko={ko}: {:?}",
            pt.alpha
        );
        assert_eq!(pt.alpha[0], -pt.alpha[1]);
        assert!(
            pt.det_l.abs() <= 1e-13 * pt.grad_norm,
            "residual {} grad {}",
            pt.det_l,
            pt.grad_norm
        );
    }
}

#[test]
fn bisection_tolerance_is_honoured_and_bad_brackets_are_refused() {
    let p = Params::new(2.0, 1.0, 0.0).unwrap();
    let pt = bisect(&p, [0.9, -0.9], [1.2, -1.2], 1e-6).unwrap();
    assert!((pt.alpha[0] - A_CONVENTIONS).abs() < 1e-6);
    assert!(bisect(&p, [0.0, 0.0], [0.1, 0.1], 0.0).is_err()); // det L > 0 at both ends
    assert!(bisect(&p, [f64::NAN, 0.0], [0.1, 0.1], 0.0).is_err());
}

#[test]
fn paper_singular_values_are_those_of_chi_0_6() {
    // Remark 4.3 prints (1.7e2, 29, 8.6, 1.8, 2e-10) and, with degree 4, (1.0e3, 4.2e2, 73, 30,
    // 7.4) without naming k_o; the model reproduces them at k_o = 0.6, the chi of the paper's
    // figure, and not at k_o = 0 (next test).
    let s = Swimmer::new(2.0, 1.0, 0.6).unwrap();
    let a = [A_CONVENTIONS, -A_CONVENTIONS];
    let s3 = s.singular_values(a, 3).unwrap();
    let s4 = s.singular_values(a, 4).unwrap();
    let units3 = [(1.7e2, 1e1), (29.0, 1.0), (8.6, 0.1), (1.8, 0.1)];
    for (i, (v, u)) in units3.iter().enumerate() {
        assert!(
            within_last_digit(s3[i], *v, *u),
            "degree 3 s{}: {} vs {v}",
            i + 1,
            s3[i]
        );
    }
    assert!(s3[4] / s3[0] <= 1e-10);
    let units4 = [
        (1.0e3, 1e2),
        (4.2e2, 1e1),
        (73.0, 1.0),
        (30.0, 1.0),
        (7.4, 0.1),
    ];
    for (i, (v, u)) in units4.iter().enumerate() {
        assert!(
            within_last_digit(s4[i], *v, *u),
            "degree 4 s{}: {} vs {v}",
            i + 1,
            s4[i]
        );
    }
}

#[test]
fn singular_values_at_ko_zero_agree_between_jets_and_finite_differences() {
    // At k_o = 0 the model gives about (110, 21, 5.8, 1.46) and (547, 235, 40, 18.2, 4.64): the
    // expected values come from the independent finite-difference brackets, not the jets.
    let s = Swimmer::new(2.0, 1.0, 0.0).unwrap();
    let a = [A_CONVENTIONS, -A_CONVENTIONS];
    for degree in [3usize, 4] {
        let jet = s.singular_values(a, degree).unwrap();
        let cols = s
            .bracket_matrix(
                a,
                degree,
                Method::FiniteDifference {
                    order: 8,
                    step: 3e-2,
                },
            )
            .unwrap();
        let fd = oddswim_core::svd::singular_values(&cols).unwrap();
        for i in 0..4 {
            assert!(
                (jet[i] - fd[i]).abs() <= 1e-7 * fd[0],
                "degree {degree} s{}: {} vs {}",
                i + 1,
                jet[i],
                fd[i]
            );
        }
    }
    let s3 = s.singular_values(a, 3).unwrap();
    assert!(
        (s3[0] - 170.0).abs() > 50.0,
        "k_o = 0 does not give the paper's 1.7e2: {}",
        s3[0]
    );
}

#[test]
fn traced_sigma_is_closed_on_sigma_and_certified() {
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let t = trace(&p, 128, &|_, _| {}).unwrap();
    assert!(t.n_points() > 500);
    // Three components on the torus (the negative region has three components; see the Python
    // lobe test for how they appear in the [-pi, pi]^2 picture).
    assert_eq!(t.curves.len(), 3);
    let h = 2.0 * std::f64::consts::PI / 128.0;
    for c in &t.curves {
        assert!(c.closed);
        for k in 0..c.points.len() {
            // on Sigma to rounding: the distance |det L| / |grad det L| is at the 1e-14 level
            assert!(
                c.det_l[k].abs() <= 1e-13 * c.grad_norm[k],
                "{:?}",
                c.points[k]
            );
            // consecutive points (and the last with the first) are neighbours on the torus
            let nx = c.points[(k + 1) % c.points.len()];
            let d = (wrap(nx[0] - c.points[k][0])).hypot(wrap(nx[1] - c.points[k][1]));
            assert!(d < 2.0 * h, "gap {d} at {:?}", c.points[k]);
            // degree 3 drops to rank four on Sigma
            assert!(c.sv3[k][4] / c.sv3[k][0] < 1e-12);
        }
    }
    // The degree-4 family has full rank everywhere on Sigma.
    assert!(t.min_rel_sv4 > 1e-3, "{}", t.min_rel_sv4);
    assert!(t.rank_drops.is_empty());
    // Sigma does not depend on k_o: the same curves at k_o = 0.
    let t0 = trace(&Params::new(2.0, 1.0, 0.0).unwrap(), 128, &|_, _| {}).unwrap();
    assert_eq!(t0.n_points(), t.n_points());
    for (c0, c) in t0.curves.iter().zip(&t.curves) {
        for (x, y) in c0.points.iter().zip(&c.points) {
            assert!((x[0] - y[0]).abs() < 1e-12 && (x[1] - y[1]).abs() < 1e-12);
        }
    }
}

#[test]
fn trace_does_not_depend_on_thread_count() {
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let run = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| trace(&p, 64, &|_, _| {}).unwrap())
    };
    assert_eq!(run(1), run(2));
}

#[test]
fn trace_rejects_bad_grids() {
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    assert!(trace(&p, 2, &|_, _| {}).is_err());
}

#[test]
fn isotropic_drag_has_no_sigma_curve() {
    // At nu = 1 det L vanishes identically (eq. (detL) has the factor (eta - xi)^2 at q_e, and
    // the brackets have rank 3 at every shape): tracing says so instead of returning noise.
    let p = Params::new(1.0, 1.0, 0.6).unwrap();
    let err = trace(&p, 32, &|_, _| {}).unwrap_err().to_string();
    assert!(err.contains("whole torus"), "{err}");
    let s = Swimmer { params: p };
    for a in [[0.8, -1.4], [2.0, 2.5], [-0.3, 0.1]] {
        let sv = s.singular_values(a, 4).unwrap();
        assert!(sv[3] / sv[0] < 1e-12, "{sv:?}");
        assert!(sv[2] / sv[0] > 1e-4, "{sv:?}");
    }
}
