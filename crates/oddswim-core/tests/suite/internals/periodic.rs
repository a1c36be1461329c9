//! Tests of `periodic`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::error::{Error, Result};
use oddswim_core::gait::Gait;
use oddswim_core::params::Params;
use oddswim_core::periodic::*;

/// Against time stepping, an independent method: Dormand-Prince at rtol 1e-13 with
/// Newton on the one-period map. Rows of Table 1 (nu = 2, eps = 0.3, omega = 4), a
/// two-harmonic gait with a mean that turns the swimmer, and a large amplitude.
#[test]
fn agrees_with_time_stepping() -> Result<()> {
    use oddswim_core::ode::Integrator;
    let gaits = [
        (0.6, Gait::reciprocal(0.3, 4.0, [1.0, -1.0])?),
        (1.0, Gait::reciprocal(0.3, 4.0, [1.0, -1.0])?),
        (0.0, Gait::phase_shifted(0.3, 4.0)?),
        (
            0.6,
            Gait::from_coefficients(
                1.3,
                [0.2, -0.1],
                &[0.3, 0.2, 0.0, 0.4, 0.05, 0.0, 0.1, -0.1],
            )?,
        ),
        (0.6, Gait::reciprocal(1.2, 2.0, [1.0, 0.5])?),
    ];
    let dopri = Integrator::Dopri {
        rtol: 1e-13,
        atol: 1e-15,
    };
    for (chi, gait) in gaits {
        let p = Params::new(2.0, 1.0, chi)?;
        let a = steady_cycle(&p, &gait)?;
        let b = oddswim_core::simulate::steady_cycle(&p, &gait, dopri)?;
        let pairs = [
            ("alpha0[0]", a.alpha0[0], b.alpha0[0]),
            ("alpha0[1]", a.alpha0[1], b.alpha0[1]),
            ("dx", a.dx, b.dx),
            ("dy", a.dy, b.dy),
            ("dtheta", a.dtheta, b.dtheta),
            ("area", a.area, b.area),
            ("work", a.work, b.work),
            ("work_u0", a.work_u0, b.work_u0),
            ("energy", a.energy, b.energy),
        ];
        let size = pairs.iter().fold(0.0f64, |m, x| m.max(x.2.abs()));
        for (name, x, y) in pairs {
            assert!(
                (x - y).abs() <= 1e-10 * y.abs() + 1e-12 * size,
                "chi {chi} {name}: collocation {x:e}, time stepping {y:e}"
            );
        }
        // The identity W0 = 2 ko area (exact for any closed orbit).
        assert!((a.work_u0 - 2.0 * p.ko() * a.area).abs() <= 1e-13 * a.area.abs().max(1e-300));
    }
    Ok(())
}

/// A strongly nonlinear orbit (eps = 2.5) is not resolved by 129 nodes: the cycle is then
/// time-stepped, exactly as `simulate::steady_cycle` does it, and says so.
#[test]
fn hands_over_to_time_stepping_past_129_nodes() -> Result<()> {
    use oddswim_core::ode::Integrator;
    let p = Params::new(2.0, 1.0, 0.6)?;
    let gait = Gait::reciprocal(2.5, 4.0, [1.0, -1.0])?;
    assert!(matches!(
        collocated_cycle(&p, &gait),
        Err(Error::Numerical(_))
    ));
    let c = steady_cycle(&p, &gait)?;
    assert!(
        c.method.starts_with("dopri (collocation gave way: "),
        "{}",
        c.method
    );
    let d = oddswim_core::simulate::steady_cycle(
        &p,
        &gait,
        Integrator::Dopri {
            rtol: 1e-12,
            atol: 1e-14,
        },
    )?;
    assert_eq!(
        (c.dx, c.dy, c.area, c.alpha0),
        (d.dx, d.dy, d.area, d.alpha0)
    );
    let table = steady_cycle(&p, &Gait::reciprocal(0.3, 4.0, [1.0, -1.0])?)?;
    assert_eq!(table.method, "spectral (65 nodes)");
    Ok(())
}

/// The sampled orbit against time stepping at every sample (not only the nodes), for a gait
/// that turns the swimmer; its ends are placement zero and the cycle's net motion.
#[test]
fn sampled_orbit_agrees_with_time_stepping() -> Result<()> {
    use oddswim_core::ode::Integrator;
    let p = Params::new(2.0, 1.0, 0.6)?;
    let gait = Gait::from_coefficients(
        1.3,
        [0.2, -0.1],
        &[0.3, 0.2, 0.0, 0.4, 0.05, 0.0, 0.1, -0.1],
    )?;
    let a = steady_orbit(&p, &gait, 37)?;
    let dopri = Integrator::Dopri {
        rtol: 1e-13,
        atol: 1e-15,
    };
    let b = oddswim_core::simulate::steady_orbit(&p, &gait, dopri, 37)?;
    assert_eq!(a.len(), 38);
    for (ra, rb) in a.iter().zip(&b) {
        for c in 0..6 {
            assert!(
                (ra[c] - rb[c]).abs() <= 1e-10,
                "t {}: column {c}, {} vs {}",
                ra[0],
                ra[c],
                rb[c]
            );
        }
    }
    let cycle = steady_cycle(&p, &gait)?;
    assert_eq!(a[0][1..4], [0.0, 0.0, 0.0]);
    // The series at t = 0 against the node value: the same point, up to rounding.
    assert!((a[0][4] - cycle.alpha0[0]).abs() < 1e-14 && (a[0][5] - cycle.alpha0[1]).abs() < 1e-14);
    let end = a[37];
    assert!((end[1] - cycle.dx).abs() < 1e-15 && (end[2] - cycle.dy).abs() < 1e-15);
    assert!((end[3] - cycle.dtheta).abs() < 1e-15 && cycle.dtheta.abs() > 1e-3);
    Ok(())
}

#[test]
fn exp_integral_by_hand() {
    // int_0^2 e^{0.7 i t} dt = (e^{1.4 i} - 1) / (0.7 i), and T at x = 0.
    let v = exp_integral(0.7, 2.0);
    let hand = (C64::from_polar(1.0, 1.4) - 1.0) / C64::new(0.0, 0.7);
    assert!((v - hand).norm() < 1e-15);
    assert!((exp_integral(0.0, 2.0) - C64::from(2.0)).norm() == 0.0);
    assert!((exp_integral(1e-10, 2.0) - C64::new(2.0, 2e-10)).norm() < 1e-15);
}
