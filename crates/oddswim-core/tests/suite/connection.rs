//! The local connection: against the control fields (A S = G_r), against the cost module's
//! curvature (computed from the fields, not from R_rr), the model's exact symmetries, and the
//! centroid law at nu = 1 in exact rational arithmetic at shapes with rational sine and cosine.

use crate::common::q;
use num_rational::BigRational;
use oddswim_core::connection::{centroid_connection, connection_f64, connection_trig};
use oddswim_core::cost::reconstruction_curvature;
use oddswim_core::fields::local_fields;
use oddswim_core::{Params, ParamsS, Result, Scalar};
use proptest::prelude::*;

/// Shapes (sin, cos) on the unit circle from Pythagorean triples.
fn pythagorean() -> Vec<[BigRational; 2]> {
    [
        (3, 4, 5),
        (4, 3, 5),
        (5, 12, 13),
        (-12, 5, 13),
        (8, -15, 17),
        (-7, -24, 25),
    ]
    .iter()
    .map(|&(s, c, h)| [q(s, h), q(c, h)])
    .collect()
}

#[test]
fn the_centroid_does_not_move_at_isotropic_drag_exactly() -> Result<()> {
    let shapes = pythagorean();
    let mut largest_at_two = 0.0f64;
    for ta in &shapes {
        for tb in &shapes {
            let trig = [ta.clone(), tb.clone()];
            let at_one = connection_trig(&q(1, 1), trig.clone())?;
            let c = centroid_connection(&at_one, &trig);
            assert!(c.iter().flatten().all(Scalar::is_zero), "{c:?}");
            // theta's part survives: it is what turns the swimmer at nu = 1.
            assert!(!at_one.a[2].iter().all(Scalar::is_zero));
            let at_two = connection_trig(&q(2, 1), trig.clone())?;
            let c2 = centroid_connection(&at_two, &trig);
            for v in c2.iter().flatten() {
                largest_at_two = largest_at_two.max(v.to_f64().abs());
            }
        }
    }
    assert!(largest_at_two > 1e-2, "{largest_at_two}");
    Ok(())
}

#[test]
fn the_curvature_at_the_straight_shape_is_the_cost_modules_exactly() -> Result<()> {
    let (z, one) = (q(0, 1), q(1, 1));
    for (nu, k, ko) in [(q(2, 1), q(1, 1), q(0, 1)), (q(7, 3), q(3, 2), q(3, 5))] {
        let c = connection_trig(&nu, [[z.clone(), one.clone()], [z.clone(), one.clone()]])?;
        let d = c.curvature();
        let p = ParamsS::rational(nu.clone(), k, ko)?;
        assert_eq!(d, reconstruction_curvature(&p, &[z.clone(), z.clone()])?);
        if nu == q(2, 1) {
            // The split of x's value quoted in issue 23: 5/81 = 4/27 - 7/81.
            assert_eq!(
                (d.total[0].clone(), d.d_a[0].clone(), d.bracket[0].clone()),
                (q(5, 81), q(4, 27), q(-7, 81))
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// A S = G_r: the connection turns the fields' shape rows into their rigid rows, for every
    /// stiffness (A does not involve K).
    #[test]
    fn the_connection_maps_the_fields_shape_rows_to_their_rigid_rows(
        a in -3.0f64..3.0, b in -3.0f64..3.0, nu in 0.3f64..8.0, k in 0.2f64..3.0, ko in -2.0f64..2.0,
    ) {
        let c = connection_f64(nu, [a, b]).unwrap();
        let g = local_fields(&Params::new(nu, k, ko).unwrap().to_scalar::<f64>(), &[a, b]).unwrap();
        for gi in &g {
            for r in 0..3 {
                let mapped = c.a[r][0] * gi[3] + c.a[r][1] * gi[4];
                prop_assert!((mapped - gi[r]).abs() <= 1e-12 * (1.0 + gi[r].abs()), "{mapped} {}", gi[r]);
            }
        }
        // The same curvature as the cost module's route through the fields.
        let d = reconstruction_curvature(&Params::new(nu, k, ko).unwrap().to_scalar::<f64>(), &[a, b]).unwrap();
        let e = c.curvature();
        for r in 0..3 {
            prop_assert!((d.total[r] - e.total[r]).abs() <= 1e-11 * (1.0 + d.total[r].abs()));
        }
    }

    /// The reflection (y, theta, alpha) -> -(y, theta, alpha) and the front-back swap (the body
    /// turned by pi, alpha_-1 <-> alpha_+1): A_x is odd and A_y, A_theta even under the first;
    /// under the second the columns swap, with the translation rows negated.
    #[test]
    fn the_connection_has_the_models_symmetries(a in -3.0f64..3.0, b in -3.0f64..3.0, nu in 0.3f64..8.0) {
        let c = connection_f64(nu, [a, b]).unwrap();
        let m = connection_f64(nu, [-a, -b]).unwrap();
        let s = connection_f64(nu, [b, a]).unwrap();
        for j in 0..2 {
            for (r, sign) in [(0, -1.0), (1, 1.0), (2, 1.0)] {
                prop_assert!((m.a[r][j] - sign * c.a[r][j]).abs() <= 1e-13);
            }
            for (r, sign) in [(0, -1.0), (1, -1.0), (2, 1.0)] {
                prop_assert!((s.a[r][1 - j] - sign * c.a[r][j]).abs() <= 1e-13);
            }
        }
    }
}

#[test]
fn the_grid_is_the_pointwise_connection() -> Result<()> {
    use oddswim_core::connection::{connection_grid, connection_points};
    let p = Params::new(2.0, 1.0, 0.6)?;
    let (am, ap) = ([-2.0, -0.3, 0.0, 1.7], [-1.0, 0.4, 2.9]);
    let g = connection_grid(&p, &am, &ap)?;
    let pts: Vec<[f64; 2]> = ap
        .iter()
        .flat_map(|&b| am.iter().map(move |&a| [a, b]))
        .collect();
    assert_eq!(g, connection_points(&p, &pts)?);
    for (n, alpha) in pts.iter().enumerate() {
        let c = connection_f64(2.0, *alpha)?;
        assert_eq!(
            &g.a[6 * n..6 * n + 6],
            c.a.iter().flatten().copied().collect::<Vec<_>>()
        );
        assert_eq!(&g.curvature[3 * n..3 * n + 3], c.curvature().total);
    }
    assert!(connection_points(&p, &[[f64::NAN, 0.0]]).is_err());
    Ok(())
}

#[test]
fn the_rotator_is_the_full_models_orientation() -> Result<()> {
    use oddswim_core::connection::rotator;
    use oddswim_core::gait::Gait;
    use oddswim_core::ode::Integrator;
    use oddswim_core::simulate::simulate;
    let gait = Gait::fourier(
        4.0,
        [0.0, 0.0],
        vec![[[0.3, 0.0], [0.0, -0.3]], [[0.0, 0.1], [0.05, 0.0]]],
    )?;
    let m = Integrator::Rk4 { steps: 2000 };
    for nu in [1.0, 2.0] {
        let p = Params::new(nu, 1.0, 0.6)?;
        let t_end = 10.0 * gait.period();
        let full = simulate(&p, &gait, [0.0; 5], t_end, m, Some(&[t_end]))?;
        let reduced = rotator(&p, &gait, [0.0; 3], t_end, m, Some(&[t_end]))?;
        let (q, y) = (full.q[0], reduced.y[0]);
        assert!((q[2] - y[0]).abs() < 1e-13, "{} {}", q[2], y[0]);
        assert!((q[3] - y[1]).abs() + (q[4] - y[2]).abs() < 1e-13);
    }
    Ok(())
}
