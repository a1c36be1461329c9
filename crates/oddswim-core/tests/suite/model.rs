//! The model against the paper, docs/conventions.md, exact arithmetic and independent methods.

use crate::common;
use common::*;
use num_rational::BigRational;
use oddswim_core::brackets::family;
use oddswim_core::detl::{
    det_l, det_l_dd, det_l_generic, det_l_grid, det_l_grid_reference, det_l_straight_exact,
};
use oddswim_core::fields::local_fields;
use oddswim_core::resistance::{
    resistance_full, resistance_local, resistance_quadrature, rotation_t,
};
use oddswim_core::{Method, Params, ParamsS, Scalar, Swimmer, DD};

fn random_q(rng: &mut Rng) -> [f64; 5] {
    [
        rng.uniform(-2.0, 2.0),
        rng.uniform(-2.0, 2.0),
        rng.uniform(-3.2, 3.2),
        rng.uniform(-3.2, 3.2),
        rng.uniform(-3.2, 3.2),
    ]
}

#[test]
fn appendix_a_matches_gauss_legendre_assembly() {
    // Independent method: eq. (Rassembly) by quadrature with docs/conventions.md's kinematics.
    let mut rng = Rng::new(1);
    for &nu in &[0.5, 1.0, 2.0, 3.7] {
        for _ in 0..50 {
            let q = random_q(&mut rng);
            let a = resistance_full(nu, q);
            let b = resistance_quadrature(nu, q, 4);
            let err = (a - b).abs().max();
            assert!(err <= 1e-13, "nu={nu} q={q:?}: |A - quad| = {err:e}");
        }
    }
}

#[test]
fn printed_frames_convention_does_not_match_appendix_a() {
    // docs/conventions.md: with e_-1 along theta - alpha_-1 (eq. frames as printed) the assembly differs.
    let q = [0.0, 0.0, 0.3, 0.7, -0.4];
    let mut flipped = q;
    flipped[3] = -q[3];
    let a = resistance_full(2.0, q);
    let printed = resistance_quadrature(2.0, flipped, 4);
    assert!((a - printed).abs().max() > 1e-2);
}

#[test]
fn equivariance_of_r() {
    let mut rng = Rng::new(2);
    for _ in 0..50 {
        let q = random_q(&mut rng);
        let t = rotation_t(q[2]);
        let loc = resistance_local(2.0, [q[3], q[4]]);
        let full = resistance_full(2.0, q);
        assert!((t * loc * t.transpose() - full).abs().max() <= 1e-13);
    }
}

#[test]
fn r_is_symmetric_and_negative_definite() {
    let mut rng = Rng::new(3);
    for &nu in &[0.3, 1.0, 2.0, 10.0] {
        for _ in 0..50 {
            let r = resistance_full(nu, random_q(&mut rng));
            assert!((r - r.transpose()).abs().max() == 0.0);
            let eig = r.symmetric_eigenvalues();
            assert!(eig.max() < 0.0, "nu={nu}: eigenvalues {eig}");
        }
    }
    // Appendix A: R_44 = -nu/3.
    assert_eq!(resistance_full(2.0, [0.0; 5])[(3, 3)], -2.0 / 3.0);
}

fn paper_exact(nu: (i64, i64), k: (i64, i64), ko: (i64, i64)) -> ParamsS<BigRational> {
    ParamsS::rational(q(nu.0, nu.1), q(k.0, k.1), q(ko.0, ko.1)).unwrap()
}

#[test]
fn straight_shape_fields_are_the_documented_rationals() {
    // docs/conventions.md, in the physical sign used here: f1 = (0, 1/2, -21/5, 48/5, 33/5),
    // f2 = (0, -1/2, -21/5, 33/5, 48/5) for nu = 2, k = 1, ko = 0 (Appendix A's sign flips both).
    let p = paper_exact((2, 1), (1, 1), (0, 1));
    let z = <BigRational as Scalar>::zero();
    let g = local_fields(&p, &[z.clone(), z]).unwrap();
    assert_eq!(g[0], [q(0, 1), q(1, 2), q(-21, 5), q(48, 5), q(33, 5)]);
    assert_eq!(g[1], [q(0, 1), q(-1, 2), q(-21, 5), q(33, 5), q(48, 5)]);
}

#[test]
fn straight_shape_first_bracket_is_three_e_x() {
    // docs/conventions.md: [f1,f2] = 3 e_x exactly at nu = 2, k = 1, ko = 0 (either sign convention).
    let p = paper_exact((2, 1), (1, 1), (0, 1));
    let z = <BigRational as Scalar>::zero();
    let cols = family(&p, &[z.clone(), z], 2).unwrap();
    assert_eq!(cols[2], [q(3, 1), q(0, 1), q(0, 1), q(0, 1), q(0, 1)]);
}

#[test]
fn shape_block_of_inverse_resistance_at_straight_shape() {
    // docs/conventions.md: C0 = (1/(5 nu)) [[96, 66], [66, 96]], tr C0^{-1} = 16 nu / 81.
    for &(n, d) in &[(2i64, 1i64), (1, 1), (3, 2), (7, 3)] {
        let nu = q(n, d);
        let p = ParamsS::rational(nu.clone(), q(1, 1), q(0, 1)).unwrap();
        let z = <BigRational as Scalar>::zero();
        let g = local_fields(&p, &[z.clone(), z]).unwrap(); // K = I: g = (-R)^{-1} B
        let c0 = [
            [g[0][3].clone(), g[1][3].clone()],
            [g[0][4].clone(), g[1][4].clone()],
        ];
        let s = q(1, 5) / nu.clone();
        assert_eq!(
            c0,
            [
                [q(96, 1) * &s, q(66, 1) * &s],
                [q(66, 1) * &s, q(96, 1) * &s]
            ]
        );
        let det = &c0[0][0] * &c0[1][1] - &c0[0][1] * &c0[1][0];
        let trace_inv = (&c0[0][0] + &c0[1][1]) / det;
        assert_eq!(trace_inv, q(16, 81) * nu);
    }
}

#[test]
fn abnormal_covectors_annihilate_the_flag_at_the_straight_shape() {
    // docs/conventions.md / Theorem 3.4: v1 = (3, 27/14, 0, 1), v2 = (-3, 27/14, 1, 0) in (p2..p5), p1 = 0.
    for ko in [(0, 1), (3, 5), (-7, 2)] {
        let p = paper_exact((2, 1), (1, 1), ko);
        let z = <BigRational as Scalar>::zero();
        let cols = family(&p, &[z.clone(), z], 2).unwrap();
        for v in [
            [q(0, 1), q(3, 1), q(27, 14), q(0, 1), q(1, 1)],
            [q(0, 1), q(-3, 1), q(27, 14), q(1, 1), q(0, 1)],
        ] {
            for col in &cols {
                let dot = (0..5).fold(q(0, 1), |acc, i| acc + &v[i] * &col[i]);
                assert_eq!(dot, q(0, 1));
            }
        }
    }
}

#[test]
fn det_l_straight_exact_matches_the_documented_value() {
    // docs/conventions.md: nu = 2, k = 1, ko = 3/5 gives exactly 668046171592224/6103515625.
    let p = paper_exact((2, 1), (1, 1), (3, 5));
    let d = det_l_straight_exact(&p).unwrap();
    assert_eq!(
        d,
        BigRational::new(668_046_171_592_224i64.into(), 6_103_515_625i64.into())
    );
}

#[test]
fn det_l_straight_exact_matches_paper_formula() {
    // Eq. (detL) with xi = 1, exact, including the isotropic zero at nu = 1.
    let cases = [
        ((1, 1), (1, 1), (0, 1)),
        ((1, 1), (2, 1), (3, 7)),
        ((2, 1), (1, 1), (0, 1)),
        ((3, 2), (2, 3), (1, 5)),
        ((5, 1), (1, 1), (-1, 1)),
        ((7, 4), (3, 1), (11, 10)),
        ((1, 3), (1, 2), (2, 1)),
    ];
    for (nu, k, ko) in cases {
        let p = paper_exact(nu, k, ko);
        let d = det_l_straight_exact(&p).unwrap();
        assert_eq!(
            d,
            det_l_paper_formula(&p.nu, &p.k, &p.ko),
            "nu={nu:?} k={k:?} ko={ko:?}"
        );
        if nu == (1, 1) {
            assert_eq!(d, q(0, 1));
        }
    }
}

#[test]
fn rational_path_refuses_shapes_it_cannot_represent() {
    let p = paper_exact((2, 1), (1, 1), (0, 1));
    assert!(det_l_generic(&p, &[q(1, 2), q(0, 1)]).is_err());
}

#[test]
fn drift_is_minus_alpha_weighted_controls() {
    let mut rng = Rng::new(4);
    let s = Swimmer::new(2.0, 1.0, 0.6).unwrap();
    for _ in 0..50 {
        let qv = random_q(&mut rng);
        let [f1, f2] = s.control_fields(qv).unwrap();
        let f0 = s.drift(qv).unwrap();
        let direct = -(qv[3] * f1 + qv[4] * f2);
        assert!((f0 - direct).abs().max() <= 1e-15 * (1.0 + direct.abs().max()));
    }
}

#[test]
fn fields_solve_the_force_balance_at_any_theta() {
    // (-R(q)) f_i = B K e_i, checked with the full-theta Appendix A form.
    let mut rng = Rng::new(5);
    let s = Swimmer::new(2.0, 1.3, -0.4).unwrap();
    for _ in 0..30 {
        let qv = random_q(&mut rng);
        let r = s.resistance(qv).unwrap();
        let f = s.control_fields(qv).unwrap();
        let kmat = [[1.3, -0.4], [0.4, 1.3]];
        for i in 0..2 {
            let lhs = -r * f[i];
            let expect = nalgebra::Vector5::new(0.0, 0.0, 0.0, kmat[0][i], kmat[1][i]);
            assert!((lhs - expect).abs().max() <= 1e-13);
        }
    }
}

#[test]
fn k_scaling_lemma() {
    // Lemma 3.3: [f1,f2](chi) = (1 + chi^2) [f1,f2](0); det L(chi) = (1 + chi^2)^5 det L(0).
    let mut rng = Rng::new(6);
    for &chi in &[0.3, 0.6, 1.0, -2.5] {
        let s0 = Params::new(2.0, 1.0, 0.0).unwrap();
        let sc = Params::new(2.0, 1.0, chi).unwrap();
        for _ in 0..20 {
            let a = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
            let d0 = det_l(&s0, a).unwrap();
            let dc = det_l(&sc, a).unwrap();
            let factor = (1.0 + chi * chi).powi(5);
            if d0.abs() > 1e-3 {
                assert!(
                    rel_err(dc, factor * d0) <= 1e-12,
                    "chi={chi} a={a:?}: {dc} vs {}",
                    factor * d0
                );
            }
            let b0 = family(&s0.to_scalar::<f64>(), &a, 2).unwrap()[2];
            let bc = family(&sc.to_scalar::<f64>(), &a, 2).unwrap()[2];
            let scale = b0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..5 {
                assert!(
                    (bc[i] - (1.0 + chi * chi) * b0[i]).abs() <= 1e-13 * scale * (1.0 + chi * chi)
                );
            }
        }
    }
}

#[test]
fn reflection_symmetry_of_the_fields() {
    // docs/conventions.md: (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) is a symmetry of
    // qdot = f(q)(u - alpha): with M = diag(1, -1, -1, -1, -1), f(Mq) (-v) = M f(q) v, i.e.
    // f_i(Mq) = -M f_i(q) for i = 1, 2.
    let mut rng = Rng::new(7);
    let s = Swimmer::new(2.0, 1.0, 0.6).unwrap();
    let m = nalgebra::Matrix5::from_diagonal(&nalgebra::Vector5::new(1.0, -1.0, -1.0, -1.0, -1.0));
    for _ in 0..30 {
        let qv = random_q(&mut rng);
        let mq = m * nalgebra::Vector5::from(qv);
        let f = s.control_fields(qv).unwrap();
        let fm = s
            .control_fields([mq[0], mq[1], mq[2], mq[3], mq[4]])
            .unwrap();
        for i in 0..2 {
            // With K = k(I + chi J) the mirror maps joint i to itself only at chi = 0; with chi
            // the full law is still mirror symmetric because u -> -u and alpha -> -alpha both flip.
            assert!(
                (fm[i] + m * f[i]).abs().max() <= 1e-13,
                "{}",
                (fm[i] + m * f[i]).abs().max()
            );
        }
    }
}

#[test]
fn f64_agrees_with_double_double_away_from_sigma() {
    let mut rng = Rng::new(8);
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let mut tested = 0;
    while tested < 40 {
        let a = [rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1)];
        let hi = det_l_dd(&p, a).unwrap().to_f64();
        // Away from Sigma: |det L| well above the cancellation level of its terms.
        if hi.abs() < 1e-2 {
            continue;
        }
        let lo = det_l(&p, a).unwrap();
        assert!(rel_err(lo, hi) <= 1e-11, "a={a:?}: f64 {lo} dd {hi}");
        tested += 1;
    }
}

#[test]
fn double_double_matches_exact_rational_at_straight_shape() {
    let exact = det_l_straight_exact(&paper_exact((2, 1), (1, 1), (3, 5))).unwrap();
    let p = Params::new(2.0, 1.0, 0.6).unwrap(); // 0.6 is not dyadic: compare at ko = 0 too
    let dd = det_l_dd(&p, [0.0, 0.0]).unwrap();
    assert!(rel_err(dd.to_f64(), exact.to_f64()) <= 1e-15);
    let exact0 = det_l_straight_exact(&paper_exact((2, 1), (1, 1), (0, 1))).unwrap();
    let dd0 = det_l_generic(
        &Params::new(2.0, 1.0, 0.0).unwrap().to_scalar::<DD>(),
        &[DD::ZERO, DD::ZERO],
    )
    .unwrap();
    let diff = dd0 - DD::from_f64(exact0.to_f64());
    // exact0 is not an f64; compare the double-double against its two-word rounding.
    let lo = (exact0.clone() - BigRational::from_float(exact0.to_f64()).unwrap()).to_f64();
    assert!((diff.to_f64() - lo).abs() <= 1e-28 * exact0.to_f64().abs());
}

#[test]
fn det_l_does_not_depend_on_theta() {
    // Finite differences at full q use Appendix A with theta, not the equivariance.
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let a = [0.4, -0.9];
    let at = |theta: f64| {
        let cols =
            oddswim_core::fd::family_fd(&p, [0.3, -0.2, theta, a[0], a[1]], 3, 8, 1e-2).unwrap();
        let rows: [[f64; 5]; 5] = std::array::from_fn(|i| cols[i]);
        oddswim_core::linalg::det(rows)
    };
    let jet = det_l(&p, a).unwrap();
    for theta in [0.0, 0.7, -2.0, 3.0] {
        assert!(
            rel_err(at(theta), jet) <= 1e-7,
            "theta={theta}: {} vs {jet}",
            at(theta)
        );
    }
}

#[test]
fn finite_differences_converge_to_the_jets_with_order() {
    // For each degree, the error of the order-p stencil at a fixed moderate step falls as p grows.
    let s = Swimmer::new(2.0, 1.0, 0.6).unwrap();
    let a = [0.5, 0.2];
    for degree in [2usize, 3, 4] {
        let jet = s.bracket_matrix(a, degree, Method::Jet).unwrap();
        let h = 0.1;
        let mut errs = vec![];
        for order in [2usize, 4, 6, 8] {
            let fd = s
                .bracket_matrix(a, degree, Method::FiniteDifference { order, step: h })
                .unwrap();
            let scale = jet
                .last()
                .unwrap()
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()));
            let err = jet
                .iter()
                .zip(&fd)
                .flat_map(|(x, y)| x.iter().zip(y).map(|(u, v)| (u - v).abs()))
                .fold(0.0, f64::max);
            errs.push(err / scale);
        }
        for w in errs.windows(2) {
            assert!(w[1] < w[0] * 0.5, "degree {degree}: errors {errs:?}");
        }
        assert!(errs[3] < 1e-4, "degree {degree}: errors {errs:?}");
    }
}

#[test]
fn jets_of_order_three_reproduce_degree_three_family() {
    // The degree-4 path (order-3 jets) and the degree-3 path (order-2 jets) share columns.
    let p = Params::new(1.7, 0.8, 0.25).unwrap().to_scalar::<f64>();
    let a = [1.1, -0.3];
    let c3 = family(&p, &a, 3).unwrap();
    let c4 = family(&p, &a, 4).unwrap();
    for i in 0..5 {
        for c in 0..5 {
            assert!((c3[i][c] - c4[i][c]).abs() <= 1e-12 * (1.0 + c3[i][c].abs()));
        }
    }
}

type GridFn = fn(&Params, &[f64], &[f64]) -> oddswim_core::Result<Vec<f64>>;

#[test]
fn grid_equals_pointwise_and_is_thread_count_independent() {
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let am: Vec<f64> = (0..17).map(|i| -3.0 + 0.37 * i as f64).collect();
    let ap: Vec<f64> = (0..11).map(|i| -2.5 + 0.41 * i as f64).collect();
    for (reference, grid) in [(false, det_l_grid as GridFn), (true, det_l_grid_reference)] {
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| grid(&p, &am, &ap).unwrap())
        };
        let one = run(1);
        let two = run(2);
        assert_eq!(one, two);
        let top = one.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, &b) in ap.iter().enumerate() {
            for (j, &a) in am.iter().enumerate() {
                let (got, point) = (one[i * am.len() + j], det_l(&p, [a, b]).unwrap());
                // The reference grid is the pointwise code itself; the fast kernel rounds
                // differently, by about 1e-13 of det L's scale near Sigma, where det L cancels
                // (tests/suite/detl_kernel.rs bounds both against double-double).
                if reference {
                    assert_eq!(got, point);
                } else {
                    let tol = 1e-10 * point.abs() + 1e-15 * top;
                    assert!((got - point).abs() <= tol, "{got} {point}");
                }
            }
        }
    }
}

#[test]
fn bad_input_is_rejected_with_the_value_named() {
    let msg = |e: oddswim_core::Error| e.to_string();
    assert!(msg(Swimmer::new(0.0, 1.0, 0.0).unwrap_err()).contains("nu"));
    assert!(msg(Swimmer::new(2.0, -1.0, 0.0).unwrap_err()).contains("-1"));
    assert!(msg(Swimmer::new(2.0, 1.0, f64::NAN).unwrap_err()).contains("ko"));
    let s = Swimmer::new(2.0, 1.0, 0.0).unwrap();
    assert!(msg(s.det_l([f64::INFINITY, 0.0]).unwrap_err()).contains("alpha_m1"));
    assert!(s.det_l_grid(&[], &[0.0]).is_err());
    assert!(msg(s.bracket_matrix([0.0, 0.0], 5, Method::Jet).unwrap_err()).contains("degree"));
    assert!(s
        .bracket_matrix(
            [0.0, 0.0],
            3,
            Method::FiniteDifference {
                order: 3,
                step: 0.01
            }
        )
        .is_err());
    assert!(s
        .bracket_matrix(
            [0.0, 0.0],
            3,
            Method::FiniteDifference {
                order: 4,
                step: -0.01
            }
        )
        .is_err());
}

#[test]
fn an_exact_zero_column_is_a_value_not_an_underflow() {
    // At nu = 1 (isotropic drag) the exact rational jets give [f1,f2] = 0 at the straight shape
    // (the expected value, computed in exact arithmetic); the f64 path must return that zero,
    // not call it underflow.
    let r = |n: i64| BigRational::from_integer(n.into());
    let exact = ParamsS::rational(r(1), r(1), r(1)).unwrap();
    let zero = <BigRational as Scalar>::zero();
    let cols = family(&exact, &[zero.clone(), zero], 3).unwrap();
    assert!(cols[2]
        .iter()
        .all(|v| v == &<BigRational as Scalar>::zero()));
    let s = Swimmer::new(1.0, 1.0, 1.0).unwrap();
    let got = s.bracket_matrix([0.0, 0.0], 3, Method::Jet).unwrap();
    assert_eq!(got[2], [0.0; 5]);
    assert!(got[0].iter().any(|v| v.abs() > 0.1));
    assert!(s.singular_values([0.0, 0.0], 4).is_ok());
    // Far outside f64's range the guard still refuses (f1, f2 themselves underflow, or a
    // column overflows).
    for (nu, k, ko) in [
        (1e300, 1.0, 0.0),
        (1.0, 1.0, 1e300),
        (1e-300, 1.0, 0.0),
        (2.0, 1e-200, 0.0),
    ] {
        let s = Swimmer::new(nu, k, ko).unwrap();
        assert!(
            s.bracket_matrix([0.1, 0.2], 3, Method::Jet).is_err(),
            "{nu} {k} {ko}"
        );
    }
}

#[test]
fn det_l_gradient_out_of_range_is_an_error_not_a_nan() {
    // ko = 1e40: det L ~ (k^2 + ko^2)^5 = 1e400 overflows; found by hypothesis (a NaN pair was
    // returned by the binding). In range, the value is det L's to rounding.
    let p = Params::new(2.0, 1.0, 1e40).unwrap();
    for a in [[0.84765625, 0.84765625], [0.0, 0.0]] {
        let e = oddswim_core::detl::det_l_gradient(&p, a).expect_err("out of range");
        assert!(e.to_string().contains("outside the range of f64"), "{e}");
    }
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let (d, g) = oddswim_core::detl::det_l_gradient(&p, [0.3, -0.4]).unwrap();
    let want = det_l(&p, [0.3, -0.4]).unwrap();
    assert!((d - want).abs() <= 1e-13 * want.abs(), "{d} against {want}");
    assert!(g.iter().all(|v| v.is_finite()));
}
