//! The Cartan group's exponential map in closed form: against the integrated flow (itself
//! checked against the full Hamiltonian system in `synthesis`), against the ellip crate's
//! elliptic integrals, and under the problem's exact rotations and dilations.

use crate::common::Rng;
use oddswim_core::synthesis::cartan::{geodesic, Covector, Stratum};
use oddswim_core::synthesis::exponential::{
    closed_form, closed_form_is_accurate, exponential, exponential_into, exponential_many,
    integrated, jacobi, legendre_f_d, Modulus, MIN_PHASE,
};

fn cov(theta0: f64, c0: f64, alpha: f64, beta: f64) -> Covector {
    Covector::new(theta0, c0, alpha, beta).unwrap()
}

/// The gap in the dilation-invariant norm: theta and c as they are, q_i divided by t^(w_i).
fn gap(a: &[f64; 7], b: &[f64; 7], t: f64) -> f64 {
    let w = [0, 0, 1, 1, 2, 3, 3];
    (0..7)
        .map(|i| (a[i] - b[i]).abs() / t.powi(w[i]))
        .fold(0.0, f64::max)
}

/// One covector of each stratum, the boundaries given exactly: the separatrix E = alpha at
/// theta0 = beta with c0 = 2 sqrt(alpha), the two equilibria, circles and a line.
#[test]
fn every_stratum_matches_the_integrated_flow() {
    let cases = [
        (cov(0.3, 0.5, 1.0, -0.4), "C1"),
        (cov(2.0, -0.01, 0.7, 0.1), "C1"),
        (cov(0.3, 1.9, 1.0, -0.4), "C2"),
        (cov(-1.0, -3.0, 0.3, 2.0), "C2"),
        (cov(0.3, 30.0, 1.0, -0.4), "C2"),
        (cov(0.5, 2.0, 1.0, 0.5), "C3"),
        (cov(0.5, -4.0, 4.0, 0.5), "C3"),
        (cov(0.5, 0.0, 1.0, 0.5), "C4"),
        (cov(std::f64::consts::PI, 0.0, 1.0, 0.0), "C5"),
        (cov(0.3, 0.3, 0.0, 1.0), "C6"),
        (cov(0.3, -2.0, 0.0, 0.0), "C6"),
        (cov(1.3, 0.0, 0.0, 0.0), "C7"),
    ];
    for (c, name) in cases {
        let stratum = format!("{:?}", c.stratum(0.0));
        assert!(stratum.starts_with(name), "{c:?} is {stratum}, not {name}");
        // Seven time scales: the separatrix's sensitivity grows like e^(sigma t), the integrator's error with it.
        for t in [0.5, 2.0, 7.0].map(|t| t / c.alpha.sqrt().max(1.0)) {
            let a = closed_form(&c, t).unwrap();
            let b = geodesic(&c, &[t]).unwrap()[0];
            let g = gap(&a, &b, t);
            // The integrator's own tolerance is 1e-12 relative; over t = 7 it accumulates.
            assert!(g < 2e-11, "{name} {c:?} t = {t}: gap {g:.2e}\n{a:?}\n{b:?}");
        }
    }
}

/// The dilated integration against the direct one, where both are accurate.
#[test]
fn the_dilated_flow_is_the_flow() {
    let c = cov(0.3, 0.5, 1.0, -0.4);
    for t in [0.7, 3.0] {
        let g = gap(
            &integrated(&c, t).unwrap(),
            &geodesic(&c, &[t]).unwrap()[0],
            t,
        );
        assert!(g < 1e-11, "t = {t}: gap {g:.2e}");
    }
}

/// Near the separatrix, from both sides, the oscillation and the rotation tend to it.
#[test]
fn both_sides_of_the_separatrix_tend_to_it() {
    let sep = closed_form(&cov(0.5, 2.0, 1.0, 0.5), 3.0).unwrap();
    for d in [1e-6, 1e-9] {
        for c0 in [2.0 - d, 2.0 + d] {
            let near = closed_form(&cov(0.5, c0, 1.0, 0.5), 3.0).unwrap();
            let g = gap(&near, &sep, 3.0);
            assert!(g < 100.0 * d, "c0 = {c0}: gap {g:.2e} to the separatrix");
        }
    }
}

/// am, sn, cn, dn by the AGM against ellip's F (Carlson's R_F): F(am(u | m) | m) = u, and the
/// identities sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1.
#[test]
fn jacobi_functions_invert_the_elliptic_integral() {
    for m in [0.0, 1e-8, 0.1, 0.5, 0.9, 0.999, 1.0 - 1e-12] {
        // 1 - m is exact for these m (Sterbenz).
        for u in [-7.0, -0.3, 0.0, 0.2, 1.0, 3.7, 25.0] {
            let [am, sn, cn, dn] = jacobi(u, m, 1.0 - m);
            let f = ellip::ellipf(am, m).unwrap();
            // dF/d(am) = 1/dn: the amplitude's own error is (F - u) dn.
            assert!(
                (f - u).abs() * dn < 1e-13 * (1.0 + u.abs()),
                "m {m} u {u}: F(am) = {f}"
            );
            assert!((sn * sn + cn * cn - 1.0).abs() < 1e-15);
            assert!(
                (dn * dn + m * sn * sn - 1.0).abs() < 1e-14,
                "m {m} u {u}: dn {dn}"
            );
        }
    }
}

/// Rotations turn (x, y) and (v, w) and fix z; the dilation delta_s maps the geodesic of
/// (theta0, c0, alpha) at t to the one of (theta0, c0 / s, alpha / s^2) at s t. Exact symmetries
/// of the problem, on 300 covectors.
#[test]
fn the_closed_form_is_equivariant() {
    let mut rng = Rng::new(17);
    for _ in 0..300 {
        let c = cov(
            rng.uniform(-3.0, 3.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(0.0, 1.5),
            rng.uniform(-3.0, 3.0),
        );
        let t = rng.uniform(0.5, 6.0);
        let q = closed_form(&c, t).unwrap();
        let g = rng.uniform(-3.0, 3.0);
        let turned = closed_form(&cov(c.theta0 + g, c.c0, c.alpha, c.beta + g), t).unwrap();
        let (s, co) = g.sin_cos();
        let expect = [
            q[0] + g,
            q[1],
            co * q[2] - s * q[3],
            s * q[2] + co * q[3],
            q[4],
            co * q[5] - s * q[6],
            s * q[5] + co * q[6],
        ];
        assert!(gap(&turned, &expect, t) < 1e-11, "{c:?} turned by {g}");
        let sc = rng.uniform(0.3, 3.0);
        let dilated = closed_form(
            &cov(c.theta0, c.c0 / sc, c.alpha / (sc * sc), c.beta),
            sc * t,
        )
        .unwrap();
        let w = [0, -1, 1, 1, 2, 3, 3];
        let expect: Vec<f64> = (0..7).map(|i| q[i] * sc.powi(w[i])).collect();
        let g = gap(&dilated, &expect.try_into().unwrap(), sc * t);
        assert!(g < 1e-11, "{c:?} dilated by {sc}: gap {g:.2e}");
    }
}

/// The exponential map (closed form where it keeps its digits, the flow elsewhere) on 1000
/// covectors over every regime, short times and nearly circular rotations included.
#[test]
fn the_exponential_map_is_accurate_everywhere() {
    let mut rng = Rng::new(3);
    let (mut covs, mut times) = (Vec::new(), Vec::new());
    for _ in 0..1000 {
        let alpha = if rng.next_f64() < 0.1 {
            0.0
        } else {
            rng.uniform(0.0, 2.0).powi(3)
        };
        let (theta0, beta) = (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
        let mut c0 = rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-2.0, 1.5));
        if rng.next_f64() < 0.1 {
            // Within 1e-12 to 1e-2 of the separatrix c0 = 2 sqrt(alpha) cos((theta0 - beta)/2).
            let sep = 2.0 * alpha.sqrt() * (0.5 * (theta0 - beta)).cos().abs();
            c0 = c0.signum()
                * sep
                * (1.0 + rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-12.0, -2.0)));
        }
        covs.push(cov(theta0, c0, alpha, beta));
        let mut t = 10f64.powf(rng.uniform(-2.0, 0.8));
        if (c0 * c0 - 4.0 * alpha * (0.5 * (theta0 - beta)).cos().powi(2)).abs() < 1e-2 * c0 * c0 {
            // Near the separatrix the flow itself magnifies a rounding of the covector like
            // e^(sigma t) (the saddle): both methods are then judged within five time scales.
            t = t.min(5.0 / alpha.sqrt());
        }
        times.push(t);
    }
    let many = exponential_many(&covs, &times).unwrap();
    let (mut closed, mut worst) = (0, 0.0f64);
    for ((c, &t), (q, by_closed_form)) in covs.iter().zip(&times).zip(&many) {
        assert_eq!(*by_closed_form, closed_form_is_accurate(c, t));
        closed += usize::from(*by_closed_form);
        // The flow run to t = 1 on the dilated covector: relative accuracy at any t.
        let b = integrated(c, t).unwrap();
        let g = gap(q, &b, t);
        // The reference's error grows with the geodesic's length in turns (|c0| t up to 250 here).
        assert!(g < 1e-10, "{c:?} t = {t}: gap {g:.2e}");
        worst = worst.max(g);
        assert_eq!(
            *q,
            exponential(c, t).unwrap(),
            "the batch differs from one call"
        );
    }
    // The flat form, as the binding calls it, gives the same bits.
    let rows: Vec<f64> = covs
        .iter()
        .flat_map(|c| [c.theta0, c.c0, c.alpha, c.beta])
        .collect();
    let (mut states, mut flags) = (vec![0.0; 7 * covs.len()], vec![false; covs.len()]);
    exponential_into(&rows, &times, &mut states, &mut flags).unwrap();
    for (k, (q, by_closed_form)) in many.iter().enumerate() {
        assert_eq!(states[7 * k..7 * k + 7], q[..]);
        assert_eq!(flags[k], *by_closed_form);
    }
    println!("{closed} of 1000 in closed form, worst gap {worst:.2e}");
    assert!(
        closed > 500 && closed < 1000,
        "{closed} of 1000 in closed form"
    );
}

/// Below the phase bound the closed form does lose digits: the fallback is needed.
#[test]
fn short_phases_cancel_in_the_closed_form() {
    let c = cov(0.3, 0.5, 1.0, -0.4);
    assert!(matches!(c.stratum(0.0), Stratum::C1 { .. }));
    let t = MIN_PHASE / 50.0;
    assert!(!closed_form_is_accurate(&c, t));
    let g = gap(&closed_form(&c, t).unwrap(), &integrated(&c, t).unwrap(), t);
    assert!(
        g > 1e-10,
        "at phase {t} the closed form kept its digits ({g:.2e})"
    );
}

#[test]
fn bad_input_is_an_error() {
    let c = cov(0.3, 0.5, 1.0, -0.4);
    assert!(closed_form(&c, -1.0).is_err());
    assert!(closed_form(&c, f64::NAN).is_err());
    assert!(exponential(&c, -1e-3).is_err() && integrated(&c, -1.0).is_err());
    assert!(exponential_many(&[c], &[1.0, 2.0]).is_err());
    let (mut q, mut f) = ([0.0; 7], [false]);
    let row = [c.theta0, c.c0, c.alpha, c.beta];
    assert!(exponential_into(&row, &[1.0, 2.0], &mut q, &mut f).is_err());
    assert!(exponential_into(&row[..3], &[1.0], &mut q, &mut f).is_err());
    assert!(exponential_into(&[0.3, 0.5, -1.0, 0.0], &[1.0], &mut q, &mut f).is_err());
    assert!(exponential_into(&[0.3, f64::NAN, 1.0, 0.0], &[1.0], &mut q, &mut f).is_err());
    assert!(exponential_into(&row, &[-1.0], &mut q, &mut f).is_err());
    assert_eq!(closed_form(&c, 0.0).unwrap()[2..], [0.0; 5]);
}
/// F and D through Carlson's integrals against mpmath at 30 digits (mpmath.ellipf and
/// mpmath.ellipe, D = (F - E) / m), near the singular corner m -> 1, phi -> pi/2 and past it.
#[test]
#[allow(clippy::excessive_precision)] // mpmath's values, as it printed them
fn legendre_integrals_keep_their_digits_near_the_corner() {
    let m = 0.9998714678297558f64;
    let cases = [
        (1.564, 5.2977412605542666282, 4.2980302758676542093),
        (1.57, 5.7959338718405843104, 4.7962145111766293295),
    ];
    for (phi, f_mp, d_mp) in cases {
        let (f, d) = legendre_f_d(phi, m, 1.0 - m).unwrap();
        assert!(
            (f - f_mp).abs() < 4e-15 * f_mp,
            "F({phi}) = {f}, mpmath {f_mp}"
        );
        assert!(
            (d - d_mp).abs() < 4e-15 * d_mp,
            "D({phi}) = {d}, mpmath {d_mp}"
        );
    }
    // Past pi/2, by the half-period: F(phi + pi) = F(phi) + 2 K.
    let (f1, d1) = legendre_f_d(0.4, 0.3, 0.7).unwrap();
    let (f2, d2) = legendre_f_d(0.4 + std::f64::consts::PI, 0.3, 0.7).unwrap();
    let (k, dk) = legendre_f_d(std::f64::consts::FRAC_PI_2, 0.3, 0.7).unwrap();
    assert!((f2 - f1 - 2.0 * k).abs() < 1e-14 && (d2 - d1 - 2.0 * dk).abs() < 1e-14);
}

/// The complete integrals from the AGM against Carlson's: K = R_F(0, mc, 1) and
/// D(pi/2) = R_D(0, mc, 1) / 3, from m = 0 to m near 1 (the AGM's sum avoids (K - E) / m).
#[test]
fn complete_integrals_from_the_agm_are_carlsons() {
    for m in [0.0, 1e-12, 1e-6, 0.01, 0.3, 0.7, 0.99, 1.0 - 1e-9] {
        let mc = 1.0 - m;
        let (k, dk) = Modulus::new(m, mc).complete();
        let rf = ellip::elliprf(0.0, mc, 1.0).unwrap();
        let rd = ellip::elliprd(0.0, mc, 1.0).unwrap() / 3.0;
        assert!((k - rf).abs() < 4e-16 * rf, "m {m}: K {k} vs {rf}");
        assert!((dk - rd).abs() < 4e-15 * rd, "m {m}: D(pi/2) {dk} vs {rd}");
    }
}
