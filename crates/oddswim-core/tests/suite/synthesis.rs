//! The Cartan group's geodesics, conjugate and Maxwell times: each against an independent
//! method or an exact symmetry of the problem.

use oddswim_core::ode::dopri;
use oddswim_core::synthesis::cartan::{geodesic, hamiltonian_rhs, Covector, Stratum, Trajectory};
use oddswim_core::synthesis::conjugate::{endpoint_differential, jacobi_trajectory};
use oddswim_core::synthesis::maxwell::{
    candidates, end_gap, reflect, times, MaxwellFunction, Outcome,
};

fn cov(theta0: f64, c0: f64, alpha: f64, beta: f64) -> Covector {
    Covector::new(theta0, c0, alpha, beta).unwrap()
}

/// The reduced flow (pendulum plus horizontal part) against the full Hamiltonian system on
/// T*R^5, which knows nothing of the pendulum: the same end point, and h3 = p_z + x p_v + y p_w
/// equals c.
#[test]
fn reduced_flow_is_the_hamiltonian_flow() {
    for c in [
        cov(0.3, 0.7, 1.0, 0.4),
        cov(1.0, 3.0, 2.0, -1.0),
        cov(-2.0, 0.5, 0.0, 0.0),
    ] {
        let t = 4.0;
        let g = geodesic(&c, &[t]).unwrap()[0];
        let mut y0 = [0.0; 10];
        y0[5..].copy_from_slice(&c.at_identity());
        let y = dopri(
            &mut |_t, y: &[f64; 10]| hamiltonian_rhs(y),
            0.0,
            y0,
            t,
            1e-12,
            1e-13,
            &mut |_| false,
        )
        .unwrap();
        for i in 0..5 {
            assert!(
                (g[2 + i] - y[i]).abs() < 1e-9 * (1.0 + y[i].abs()),
                "{c:?} q{i}: {} vs {}",
                g[2 + i],
                y[i]
            );
        }
        let h3 = y[7] + y[0] * y[8] + y[1] * y[9];
        assert!((h3 - g[1]).abs() < 1e-9, "{c:?}: h3 {h3} vs c {}", g[1]);
    }
}

/// The Jacobi fields against central differences of the end point in the covector.
#[test]
fn jacobi_fields_match_finite_differences() {
    let c = cov(0.3, 0.7, 1.0, 0.4);
    let t = 6.0;
    let traj = jacobi_trajectory(&c, t).unwrap();
    let last = traj.steps.last().unwrap();
    let m = endpoint_differential(last.y1());
    let base = c.coordinates();
    let end = |x: [f64; 4]| {
        let (alpha, beta) = (x[2].hypot(x[3]), x[2].atan2(-x[3]));
        geodesic(&cov(x[0], x[1], alpha, beta), &[t]).unwrap()[0]
    };
    let h = 1e-5;
    for j in 0..4 {
        let (mut up, mut dn) = (base, base);
        up[j] += h;
        dn[j] -= h;
        let (a, b) = (end(up), end(dn));
        for i in 0..5 {
            let fd = (a[2 + i] - b[2 + i]) / (2.0 * h);
            assert!(
                (fd - m[i][j]).abs() < 1e-5 * (1.0 + fd.abs()),
                "d q{i} / d p{j}: {} vs {fd}",
                m[i][j]
            );
        }
    }
}

/// Dilations: the geodesic of (theta0, c0 / s, alpha / s^2, beta) at time s t is the dilation
/// of the one of (theta0, c0, alpha, beta) at t, so every time scales by s. Rotations by phi
/// (theta0 + phi, beta + phi) leave the times unchanged.
#[test]
fn times_follow_dilations_and_rotations() {
    let base = cov(0.3, 0.7, 1.0, 0.4);
    let t0 = times(&base, None).unwrap();
    let s = 2.5;
    let t1 = times(&cov(0.3, 0.7 / s, 1.0 / (s * s), 0.4), None).unwrap();
    let t2 = times(&cov(0.3 + 1.1, 0.7, 1.0, 0.4 + 1.1), None).unwrap();
    for (a, b, c) in [
        (t0.maxwell_z, t1.maxwell_z, t2.maxwell_z),
        (t0.maxwell_v, t1.maxwell_v, t2.maxwell_v),
        (t0.conjugate, t1.conjugate, t2.conjugate),
    ] {
        let (a, b, c) = (a.unwrap(), b.unwrap(), c.unwrap());
        assert!((b - s * a).abs() < 1e-8 * b, "dilation: {b} vs {}", s * a);
        assert!((c - a).abs() < 1e-8 * a, "rotation: {c} vs {a}");
    }
}

/// Every zero called a Maxwell point has a second geodesic, distinct, of the same length and
/// the same end (integrated here again, with the reflected covector); the first one comes
/// before the first conjugate time.
#[test]
fn maxwell_points_are_two_geodesics_meeting() {
    for c in [
        cov(0.3, 0.7, 1.0, 0.4),
        cov(2.0, 0.1, 1.0, 0.0),
        cov(1.0, 3.0, 1.0, 0.0),
    ] {
        let found = candidates(&c, 20.0, false).unwrap();
        let mut maxwell = 0;
        for cand in &found {
            if let Outcome::Maxwell { .. } = cand.outcome {
                maxwell += 1;
                let end = geodesic(&c, &[cand.t]).unwrap()[0];
                let other = reflect(&c, cand.function.reflection(), &end);
                assert!(
                    (other.theta0 - c.theta0).abs()
                        + (other.c0 - c.c0).abs()
                        + (other.beta - c.beta).abs()
                        > 1e-6
                );
                let e2 = geodesic(&other, &[cand.t]).unwrap()[0];
                let gap = end_gap(&end, &e2, cand.t);
                assert!(gap < 1e-8, "{c:?} at {}: gap {gap}", cand.t);
            }
        }
        assert!(maxwell >= 2, "{c:?}: {found:?}");
        let t = times(&c, None).unwrap();
        assert!(t.conjugate.unwrap() >= t.maxwell().unwrap(), "{t:?}");
    }
}

/// Rotating pendulums (C2) have no Maxwell point of z: the reversal changes z's sign, and z
/// keeps its sign along a rotation. Their first Maxwell point is one of V.
#[test]
fn rotations_meet_by_the_mirror_reversal() {
    let c = cov(1.0, 3.0, 1.0, 0.0);
    assert!(matches!(c.stratum(1e-12), Stratum::C2 { .. }));
    let t = times(&c, None).unwrap();
    assert_eq!(t.maxwell_z, None);
    assert!(t.maxwell_v.is_some());
    let found = candidates(&c, t.horizon, false).unwrap();
    assert!(found.iter().all(|x| x.function == MaxwellFunction::V));
}

/// Straight lines are optimal for all time: no Maxwell or conjugate time.
#[test]
fn straight_lines_have_no_cut() {
    for c in [
        cov(0.4, 0.0, 0.0, 0.0),
        cov(0.4, 0.0, 2.0, 0.4),
        cov(0.4, 0.0, 2.0, 0.4 + std::f64::consts::PI),
    ] {
        let t = times(&c, Some(50.0)).unwrap();
        assert_eq!(
            (t.maxwell_z, t.maxwell_v, t.conjugate),
            (None, None, None),
            "{c:?}"
        );
    }
}

/// A trajectory that needs more steps than it may keep is an error naming the count, not an
/// allocation that aborts the process; with room it integrates y'' = -w^2 y to cos(w t).
#[test]
fn a_trajectory_past_its_step_budget_is_an_error() {
    let w = 40.0;
    let rhs = |y: &[f64; 2]| -> oddswim_core::Result<[f64; 2]> { Ok([y[1], -w * w * y[0]]) };
    let err = Trajectory::with_max_steps(rhs, [1.0, 0.0], 10.0, 100)
        .err()
        .expect("100 steps cannot cover 64 periods at rtol 1e-12");
    assert!(err.to_string().contains("kept 100 steps"), "{err}");
    let traj = Trajectory::with_max_steps(rhs, [1.0, 0.0], 10.0, 1_000_000).unwrap();
    let end = traj.steps.last().unwrap().y1()[0];
    assert!((end - (w * 10.0f64).cos()).abs() < 1e-8, "{end}");
}

/// A sign change that only the dense output shows is no zero. Along y'' = -y, g = y0 - x(t) + b
/// with x(t) the exact state at t (one step from the step's start) and b half the largest gap
/// between the dense output (of order 4 for Dormand-Prince 5(4)) and the exact states: g is b > 0
/// at every exact state, and the dense output dips below zero. The search must find nothing,
/// where it once returned the bracket's middle as a zero.
#[test]
fn a_sign_change_of_the_dense_output_alone_is_no_zero() {
    use oddswim_core::ode::Pair;
    let rhs = |y: &[f64; 2]| -> oddswim_core::Result<[f64; 2]> { Ok([y[1], -y[0]]) };
    let traj = Trajectory::until(Pair::Dopri5, rhs, [0.0, 1.0], 20.0, |_| false).unwrap();
    let per_step = traj.per_step();
    let samples: Vec<(usize, f64)> = (0..traj.steps.len())
        .flat_map(|i| {
            let s = &traj.steps[i];
            (1..=per_step)
                .map(move |j| (i, s.t0() + (s.t1() - s.t0()) * j as f64 / per_step as f64))
        })
        .collect();
    let exact = |t: f64| {
        let i = traj
            .steps
            .partition_point(|s| s.t1() < t)
            .min(traj.steps.len() - 1);
        traj.exact_in(i, t).unwrap()[0]
    };
    let gap = samples
        .iter()
        .map(|&(i, t)| (traj.steps[i].eval(t)[0] - exact(t)).abs())
        .fold(0.0, f64::max);
    assert!(
        gap > 1e-13,
        "the dense output is as accurate as the steps: {gap:e}"
    );
    let b = 0.5 * gap;
    let g = |t: f64, y: &[f64; 2]| (y[0] - exact(t) + b, true);
    let dips = samples
        .iter()
        .filter(|&&(i, t)| g(t, &traj.steps[i].eval(t)).0 < 0.0)
        .count();
    assert!(dips > 0);
    let zeros = traj.zeros(&g, 0.0).unwrap();
    assert!(
        zeros.is_empty(),
        "zeros {zeros:?} where the exact states keep one sign ({dips} dips)"
    );
}
