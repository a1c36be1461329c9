//! Property tests (proptest) on the core's public entry points: any input gives Ok with finite
//! numbers or an Err; nothing panics, nothing comes back NaN.

use oddswim_core::cost::period_forms;
use oddswim_core::gait::Gait;
use oddswim_core::ode::Integrator;
use oddswim_core::simulate::{simulate, steady_cycle};
use oddswim_core::{Method, Params, Swimmer};
use proptest::prelude::*;

/// Any f64, weighted towards the awkward ones.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        1 => prop::num::f64::ANY,
        1 => prop::sample::select(vec![0.0, -0.0, 1.0, 1e-300, 1e300, f64::NAN, f64::INFINITY, -f64::INFINITY]),
    ]
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn params_validate(nu in any_f64(), k in any_f64(), ko in any_f64()) {
        if let Ok(p) = Params::new(nu, k, ko) {
            prop_assert!(p.nu() > 0.0 && p.k() > 0.0 && p.ko().is_finite());
        }
    }

    #[test]
    fn shape_functions_are_finite_or_errors(nu in any_f64(), ko in any_f64(), a in any_f64(), b in any_f64(),
                                            degree in 0usize..6) {
        let Ok(s) = Swimmer::new(nu, 1.0, ko) else { return Ok(()) };
        if let Ok(d) = s.det_l([a, b]) {
            prop_assert!(d.is_finite());
        }
        if let Ok(cols) = s.bracket_matrix([a, b], degree, Method::Jet) {
            prop_assert!(cols.iter().all(|c| finite(c)));
        }
        if let Ok(sv) = s.singular_values([a, b], degree) {
            prop_assert!(finite(&sv));
        }
        if let Ok(f) = s.drift([0.0, 0.0, a, a, b]) {
            prop_assert!(finite(f.as_slice()));
        }
    }

    #[test]
    fn gaits_and_simulation(omega in any_f64(), eps in any_f64(), t_end in any_f64(), steps in 0usize..200) {
        let p = Params::new(2.0, 1.0, 0.6).unwrap_or_else(|_| unreachable!());
        let Ok(g) = Gait::reciprocal(eps, omega, [1.0, -1.0]) else { return Ok(()) };
        prop_assert!(g.period().is_finite() || omega <= 0.0);
        if let Ok(tr) = simulate(&p, &g, [0.0; 5], t_end.min(50.0), Integrator::Rk4 { steps }, None) {
            prop_assert!(tr.q.iter().all(|q| finite(q)));
        }
    }

    #[test]
    fn steady_cycles(omega in 0.5..20.0f64, eps in -1.0..1.0f64) {
        let p = Params::new(2.0, 1.0, 0.6).unwrap_or_else(|_| unreachable!());
        let Ok(g) = Gait::reciprocal(eps, omega, [1.0, -1.0]) else { return Ok(()) };
        if let Ok(c) = steady_cycle(&p, &g, Integrator::Rk4 { steps: 200 }) {
            prop_assert!(finite(&[c.dx, c.dy, c.dtheta, c.area, c.work, c.energy]));
        }
    }

    #[test]
    fn period_forms_validate(omega in any_f64(), harmonics in 0usize..5, order in 0usize..5, steady: bool) {
        let p = Params::new(2.0, 1.0, 0.6).unwrap_or_else(|_| unreachable!());
        if let Ok(f) = period_forms(&p, omega, harmonics, order.min(2), steady, Integrator::Rk4 { steps: 40 }) {
            prop_assert!(f.components.iter().all(|c| finite(&c.linear) && finite(&c.quadratic)));
        }
    }
}
