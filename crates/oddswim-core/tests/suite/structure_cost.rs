//! Structure (abnormal covectors, nilpotent model) and cost (Phi, curvature, jets through the
//! integrator). Expected values: the paper's v1, v2; exact rational arithmetic; central
//! differences of the plain f64 one-period map.

use crate::common;

use common::q;
use num_rational::BigRational;
use oddswim_core::cost::{period_forms, phi, reconstruction_curvature};
use oddswim_core::gait::Gait;
use oddswim_core::jet::Jet;
use oddswim_core::ode::Integrator;
use oddswim_core::simulate::one_period;
use oddswim_core::structure::{abnormal_basis_exact, nilpotent, word_bracket};
use oddswim_core::{Params, ParamsS, Result, Scalar};

fn rational(nu: BigRational, k: BigRational, ko: BigRational) -> Result<ParamsS<BigRational>> {
    ParamsS::rational(nu, k, ko)
}

#[test]
fn abnormal_basis_is_the_papers_for_three_ko() -> Result<()> {
    for ko in [q(0, 1), q(3, 5), q(-13, 10)] {
        let b = abnormal_basis_exact(&rational(q(2, 1), q(1, 1), ko)?)?;
        // Theorem thm:rigidity: v1 = (3, 27/14, 0, 1), v2 = (-3, 27/14, 1, 0) in (p2..p5), p1 = 0.
        assert_eq!(b[0], [q(0, 1), q(3, 1), q(27, 14), q(0, 1), q(1, 1)]);
        assert_eq!(b[1], [q(0, 1), q(-3, 1), q(27, 14), q(1, 1), q(0, 1)]);
    }
    Ok(())
}

#[test]
fn nilpotent_fields_generate_the_free_step_three_algebra() -> Result<()> {
    let n = nilpotent(&rational(q(2, 1), q(1, 1), q(3, 5))?)?;
    for w in [[1, 1, 1, 2], [1, 2, 1, 2], [2, 1, 1, 2], [2, 2, 1, 2]] {
        let b = word_bracket(&n.hat, &w)?;
        assert!(b.iter().all(|p| p.c.iter().all(Scalar::is_zero)), "{w:?}");
    }
    let b112 = word_bracket(&n.hat, &[1, 1, 2])?;
    // [f1hat, [f1hat, f2hat]] = e4 in the adapted coordinates.
    for (r, comp) in b112.iter().enumerate() {
        let want = if r == 3 { q(1, 1) } else { q(0, 1) };
        assert_eq!(comp.c[0], want);
    }
    Ok(())
}

#[test]
fn phi_at_the_straight_shape_is_exact() -> Result<()> {
    let z = q(0, 1);
    for (nu, k, ko) in [(q(2, 1), q(1, 1), q(0, 1)), (q(7, 3), q(3, 2), q(3, 5))] {
        let want =
            q(16, 81) * nu.clone() * k.clone() / (k.clone() * k.clone() + ko.clone() * ko.clone());
        let p = rational(nu, k, ko)?;
        assert_eq!(phi(&p, &[z.clone(), z.clone()])?, want);
        // The reorientation part of the reconstruction curvature vanishes there.
        let c = reconstruction_curvature(&p, &[z.clone(), z.clone()])?;
        assert!(Scalar::is_zero(&c.total[2]) && Scalar::is_zero(&c.d_a[2]));
    }
    Ok(())
}

#[test]
fn jets_through_the_integrator_match_central_differences() -> Result<()> {
    let p = Params::new(2.0, 1.0, 0.6)?;
    let method = Integrator::Dopri {
        rtol: 1e-12,
        atol: 1e-14,
    };
    let f = period_forms(&p, 4.0, 1, 2, false, method)?;
    let map = |c: [f64; 4]| -> Result<[f64; 6]> {
        let g = Gait::fourier(4.0, [0.0; 2], vec![[[c[0], c[1]], [c[2], c[3]]]])?;
        one_period(&p, &g, [0.0; 2], method)
    };
    let h = 1e-3;
    for i in 0..4 {
        let mut e = [0.0; 4];
        e[i] = h;
        let plus = map(e)?;
        let minus = map(e.map(|v| -v))?;
        for comp in 0..6 {
            let fd_lin = (plus[comp] - minus[comp]) / (2.0 * h);
            let fd_quad = (plus[comp] + minus[comp]) / (2.0 * h * h); // value at 0 is 0
            let form = &f.components[comp];
            assert!(
                (form.linear[i] - fd_lin).abs() < 1e-7,
                "comp {comp} linear {i}"
            );
            assert!(
                (form.quadratic[i * 4 + i] - fd_quad).abs() < 1e-5,
                "comp {comp} quadratic {i}: {} vs {fd_quad}",
                form.quadratic[i * 4 + i]
            );
        }
    }
    Ok(())
}

#[test]
fn compose_substitutes_polynomials() {
    // p(x, y) = 1 + x y, with x -> 2u and y -> u + u^2 (as jets in (u, v)): 1 + 2u^2 + O(u^3).
    type J = Jet<f64, 2, 2, 6>;
    let (x, y) = (J::variable(0, 0.0), J::variable(1, 0.0));
    let p = J::constant(1.0) + x.mul_jet(&y);
    let u = J::variable(0, 0.0);
    let got = p.compose(&[u.scale(&2.0), u.clone() + u.mul_jet(&u)]);
    let want = J::constant(1.0) + u.mul_jet(&u).scale(&2.0);
    assert_eq!(got, want);
}
