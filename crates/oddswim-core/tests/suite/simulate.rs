//! The nonlinear simulation against Table 1, the scallop theorem, the reflection symmetry and
//! independent quadratures.

use oddswim_core::gait::Gait;
use oddswim_core::ode::Integrator;
use oddswim_core::simulate::{simulate, steady_cycle, steady_orbit, transient, SteadyCycle};
use oddswim_core::Params;

const RK4: Integrator = Integrator::Rk4 { steps: 2000 };
const DOPRI: Integrator = Integrator::Dopri {
    rtol: 1e-12,
    atol: 1e-14,
};
const EPS: f64 = 0.3;
const OMEGA: f64 = 4.0;

fn cycle(chi: f64, gait: &Gait, m: Integrator) -> SteadyCycle {
    steady_cycle(&Params::new(2.0, 1.0, chi).unwrap(), gait, m).unwrap()
}

fn within_last_digit(value: f64, printed: f64, unit: f64) -> bool {
    (value - printed).abs() <= unit
}

#[test]
fn table_1_displacement_and_area_columns() {
    // Table 1 (nu = 2, eps = 0.3, omega = 4): (chi, gait, |dx|/cyc, area, unit of last digit).
    let recip = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    let phase = Gait::phase_shifted(EPS, OMEGA).unwrap();
    let rows = [
        (0.0, &phase, 7.7e-3, 1e-4, -1.3e-1, 1e-2),
        (0.3, &recip, 5.0e-3, 1e-4, 8.0e-2, 1e-3),
        (0.6, &recip, 1.1e-2, 1e-3, 1.7e-1, 1e-2),
        (1.0, &recip, 1.7e-2, 1e-3, 2.8e-1, 1e-2),
    ];
    for (chi, gait, dx, dx_unit, area, area_unit) in rows {
        let c = cycle(chi, gait, RK4);
        assert!(
            within_last_digit(c.displacement, dx, dx_unit),
            "chi={chi}: |dx| = {:e}, paper {dx:e}",
            c.displacement
        );
        assert!(
            within_last_digit(c.area, area, area_unit),
            "chi={chi}: area = {:e}, paper {area:e}",
            c.area
        );
    }
}

#[test]
fn rk4_and_dormand_prince_agree_on_table_1() {
    let recip = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    let phase = Gait::phase_shifted(EPS, OMEGA).unwrap();
    for (chi, gait) in [(0.0, &phase), (0.3, &recip), (0.6, &recip), (1.0, &recip)] {
        let a = cycle(chi, gait, RK4);
        let b = cycle(chi, gait, DOPRI);
        for (x, y, name) in [
            (a.displacement, b.displacement, "dx"),
            (a.area, b.area, "area"),
            (a.work, b.work, "work"),
        ] {
            assert!(
                (x - y).abs() <= 1e-8 * y.abs(),
                "chi={chi} {name}: rk4 {x:e} dopri {y:e}"
            );
        }
    }
}

#[test]
fn scallop_theorem_at_zero_odd_modulus() {
    let recip = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    let c = cycle(0.0, &recip, DOPRI);
    assert!(c.displacement <= 1e-12, "{:e}", c.displacement);
    assert!(c.dtheta.abs() <= 1e-12, "{:e}", c.dtheta);
    assert!(c.area.abs() <= 1e-12, "{:e}", c.area);
}

#[test]
fn half_wave_symmetric_gaits_do_not_rotate_per_cycle() {
    // docs/conventions.md: (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) with u(t + T/2) = -u(t)
    // maps the steady orbit to itself shifted by half a period, so each half cycle undoes the
    // other's rotation.
    let recip = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    assert!(recip.is_half_wave_symmetric());
    for chi in [0.3, 0.6, 1.0] {
        let c = cycle(chi, &recip, DOPRI);
        assert!(
            c.dtheta.abs() <= 1e-12,
            "chi={chi}: dtheta = {:e}",
            c.dtheta
        );
        // and the half-period shape is the mirror of the start
        let orbit = steady_orbit(&Params::new(2.0, 1.0, chi).unwrap(), &recip, DOPRI, 2).unwrap();
        // alpha*(T/2) = -alpha*(0): the half-period shift is the mirror
        assert!(
            (orbit[1][4] + orbit[0][4]).abs() < 1e-10 && (orbit[1][5] + orbit[0][5]).abs() < 1e-10,
            "{orbit:?}"
        );
    }
}

#[test]
fn second_harmonic_gait_rotates_and_its_mirror_counter_rotates() {
    let gait = Gait::fourier(
        OMEGA,
        [0.0, 0.0],
        vec![[[0.0, 0.3], [0.0, -0.3]], [[0.1, 0.0], [0.0, 0.1]]],
    )
    .unwrap();
    assert!(!gait.is_half_wave_symmetric());
    let c = cycle(0.6, &gait, DOPRI);
    let m = cycle(0.6, &gait.mirrored(), DOPRI);
    assert!(c.dtheta.abs() > 1e-5, "{:e}", c.dtheta);
    assert!(
        (c.dtheta + m.dtheta).abs() <= 1e-12,
        "{:e} vs {:e}",
        c.dtheta,
        m.dtheta
    );
    assert!((c.dx - m.dx).abs() <= 1e-12 && (c.dy + m.dy).abs() <= 1e-12);
    // the area is quadratic in alpha, so the mirror keeps it
    assert!((c.area - m.area).abs() <= 1e-12);
}

#[test]
fn odd_work_equals_twice_ko_times_area() {
    // Eq. (work): with u omitted, -closed integral (K alpha) . dalpha = 2 ko A(gamma).
    let recip = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    for (chi, k) in [(0.3, 1.0), (0.6, 1.0), (1.0, 1.0), (0.5, 2.0)] {
        let c = steady_cycle(&Params::new(2.0, k, chi * k).unwrap(), &recip, DOPRI).unwrap();
        assert!(
            (c.work_u0 - 2.0 * chi * k * c.area).abs() <= 1e-10 * c.area.abs(),
            "{} vs {}",
            c.work_u0,
            2.0 * chi * k * c.area
        );
    }
}

#[test]
fn cycle_integrals_agree_with_periodic_trapezoid_quadrature() {
    // Independent: sample the steady orbit and integrate with the trapezoid rule, which converges
    // geometrically for smooth periodic integrands.
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let gait = Gait::fourier(
        OMEGA,
        [0.05, 0.0],
        vec![[[0.0, 0.3], [0.2, -0.1]], [[0.05, 0.0], [0.0, 0.04]]],
    )
    .unwrap();
    let c = steady_cycle(&p, &gait, DOPRI).unwrap();
    let n = 512;
    let orbit = steady_orbit(&p, &gait, Integrator::Rk4 { steps: 8192 }, n).unwrap();
    let h = c.period / n as f64;
    let s = oddswim_core::Swimmer { params: p };
    let (mut w, mut area, mut energy) = (0.0, 0.0, 0.0);
    for row in &orbit[..n] {
        let (t, a) = (row[0], [row[4], row[5]]);
        let u = gait.u(t);
        let f = s.control_fields([0.0, 0.0, 0.0, a[0], a[1]]).unwrap();
        let v = [u[0] - a[0], u[1] - a[1]];
        let ad = [
            f[0][3] * v[0] + f[1][3] * v[1],
            f[0][4] * v[0] + f[1][4] * v[1],
        ];
        let tau = [(v[0] + 0.6 * v[1]), (-0.6 * v[0] + v[1])]; // K (u - alpha)
        w += h * (tau[0] * ad[0] + tau[1] * ad[1]);
        area += h * 0.5 * (a[0] * ad[1] - a[1] * ad[0]);
        energy += h * 0.5 * (u[0] * u[0] + u[1] * u[1]);
    }
    assert!(
        (w - c.work).abs() <= 1e-8 * c.work.abs(),
        "{w} vs {}",
        c.work
    );
    assert!(
        (area - c.area).abs() <= 1e-8 * c.area.abs(),
        "{area} vs {}",
        c.area
    );
    assert!(
        (energy - c.energy).abs() <= 1e-10 * c.energy,
        "{energy} vs {}",
        c.energy
    );
}

#[test]
fn transient_rotation_is_one_time() {
    let recip = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    let t = transient(&Params::new(2.0, 1.0, 0.6).unwrap(), &recip, 12, DOPRI).unwrap();
    assert!(t.cycles_to_converge.is_some());
    // after convergence the orientation no longer changes from cycle to cycle
    let th: Vec<f64> = t.placements.iter().map(|p| p[2]).collect();
    assert!((th[11] - th[10]).abs() < 1e-12);
    assert!(
        t.one_time[2].abs() > 1e-4,
        "one-time rotation {:e}",
        t.one_time[2]
    );
}

#[test]
fn simulate_samples_and_validates() {
    let p = Params::new(2.0, 1.0, 0.6).unwrap();
    let g = Gait::reciprocal(EPS, OMEGA, [1.0, -1.0]).unwrap();
    let times: Vec<f64> = (0..=20).map(|i| i as f64 * 0.1).collect();
    let a = simulate(&p, &g, [0.0; 5], 2.0, DOPRI, Some(&times)).unwrap();
    let b = simulate(
        &p,
        &g,
        [0.0; 5],
        2.0,
        Integrator::Rk4 { steps: 4000 },
        Some(&times),
    )
    .unwrap();
    assert_eq!(a.t, times);
    for (x, y) in a.q.iter().zip(&b.q) {
        for i in 0..5 {
            // RK4 stops on the requested times; Dormand-Prince samples its order-4 dense output
            assert!((x[i] - y[i]).abs() < 1e-9, "{x:?} vs {y:?}");
        }
    }
    assert!(simulate(&p, &g, [0.0; 5], -1.0, DOPRI, None).is_err());
    assert!(simulate(&p, &g, [f64::NAN, 0.0, 0.0, 0.0, 0.0], 1.0, DOPRI, None).is_err());
    assert!(simulate(&p, &g, [0.0; 5], 1.0, Integrator::Rk4 { steps: 0 }, None).is_err());
    assert!(simulate(&p, &g, [0.0; 5], 1.0, DOPRI, Some(&[0.5, 0.2])).is_err());
    assert!(Gait::reciprocal(0.3, -4.0, [1.0, -1.0]).is_err());
}

#[test]
fn isotropic_drag_fixes_the_centroid() {
    // With xi = eta every material point's drag is -xi v, so the zero net force fixes the centroid
    // X + (e_+1 - e_-1)/6 of the three unit links, whatever the gait; only rotation is possible.
    let p = Params::new(1.0, 1.0, 0.6).unwrap();
    let gait = Gait::fourier(
        OMEGA,
        [0.1, 0.0],
        vec![[[0.0, 0.3], [0.1, -0.3]], [[0.1, 0.0], [0.0, 0.1]]],
    )
    .unwrap();
    let t: Vec<f64> = (0..=50).map(|i| i as f64 * 0.2).collect();
    let traj = simulate(&p, &gait, [0.2, -0.1, 0.4, 0.0, 0.0], 10.0, DOPRI, Some(&t)).unwrap();
    let centroid = |q: &[f64; 5]| {
        let (em, ep) = (q[2] + q[3], q[2] + q[4]);
        [
            q[0] + (ep.cos() - em.cos()) / 6.0,
            q[1] + (ep.sin() - em.sin()) / 6.0,
        ]
    };
    let c0 = centroid(&traj.q[0]);
    let mut turned = 0.0f64;
    for q in &traj.q {
        let c = centroid(q);
        assert!(
            (c[0] - c0[0]).abs() < 1e-10 && (c[1] - c0[1]).abs() < 1e-10,
            "{c:?} vs {c0:?}"
        );
        turned = turned.max((q[2] - 0.4).abs());
    }
    assert!(turned > 1e-2, "the swimmer still turns: {turned}");
    // At nu = 2 the centroid does move.
    let moving = simulate(
        &Params::new(2.0, 1.0, 0.6).unwrap(),
        &gait,
        [0.0; 5],
        10.0,
        DOPRI,
        Some(&t),
    )
    .unwrap();
    let c = centroid(moving.q.last().unwrap());
    assert!(c[0].hypot(c[1]) > 1e-3);
}
