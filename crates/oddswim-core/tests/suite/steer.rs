//! Steering: second derivatives of the shooting segments and transition matrices of the normal
//! extremal. Expected values: central differences of the first derivatives (an independent
//! method, on the integrator's own f64 path).

use oddswim_core::ode::Integrator;
use oddswim_core::steer::{extremal, extremal_flow, segment, segment_end, segment_with_hessians};
use oddswim_core::{Params, Result};

const TIGHT: Integrator = Integrator::Dopri {
    rtol: 1e-12,
    atol: 1e-14,
};

#[test]
fn segment_end_alone_matches_the_jets_end() -> Result<()> {
    // The f64 field kernel against the generic jets' values: two code paths, two step sequences.
    let p = Params::new(2.0, 1.0, 0.6)?;
    let (q0, ua, ub) = ([0.01, -0.02, 0.3, 0.4, -0.2], [0.5, -0.1], [0.2, 0.6]);
    for (method, tol) in [
        (TIGHT, 1e-11),
        (
            Integrator::Dopri {
                rtol: 1e-10,
                atol: 1e-12,
            },
            1e-8,
        ),
        (Integrator::Rk4 { steps: 200 }, 1e-10),
    ] {
        let (alone, (jets, _)) = (
            segment_end(&p, q0, ua, ub, 0.3, method)?,
            segment(&p, q0, ua, ub, 0.3, method)?,
        );
        for k in 0..5 {
            assert!(
                (alone[k] - jets[k]).abs() < tol * (1.0 + jets[k].abs()),
                "{method:?}, component {k}: {} vs {}",
                alone[k],
                jets[k]
            );
        }
    }
    assert!(segment_end(&p, [f64::NAN, 0.0, 0.0, 0.0, 0.0], ua, ub, 0.3, TIGHT).is_err());
    assert!(segment_end(&p, q0, ua, ub, -0.3, TIGHT).is_err());
    Ok(())
}

#[test]
fn segment_hessian_matches_differences_of_its_jacobian() -> Result<()> {
    let p = Params::new(2.0, 1.0, 0.6)?;
    let (q0, ua, ub) = ([0.01, -0.02, 0.3, 0.4, -0.2], [0.5, -0.1], [0.2, 0.6]);
    let ((end, jac), hess) = segment_with_hessians(&p, q0, ua, ub, 0.3, TIGHT)?;
    let (end1, jac1) = segment(&p, q0, ua, ub, 0.3, TIGHT)?;
    for k in 0..5 {
        assert!((end[k] - end1[k]).abs() < 1e-12);
        for v in 0..9 {
            assert!((jac[k][v] - jac1[k][v]).abs() < 1e-10);
        }
    }
    let d = 1e-5;
    for v in 0..9 {
        let shifted = |s: f64| -> Result<[[f64; 9]; 5]> {
            let mut x: Vec<f64> = q0.iter().chain(&ua).chain(&ub).copied().collect();
            x[v] += s;
            let q: [f64; 5] = std::array::from_fn(|i| x[i]);
            Ok(segment(&p, q, [x[5], x[6]], [x[7], x[8]], 0.3, TIGHT)?.1)
        };
        let (plus, minus) = (shifted(d)?, shifted(-d)?);
        for k in 0..5 {
            for w in 0..9 {
                let fd = (plus[k][w] - minus[k][w]) / (2.0 * d);
                assert!(
                    (hess[k][v][w] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                    "component {k}, d^2/d{v}d{w}: {} vs {fd}",
                    hess[k][v][w]
                );
            }
        }
    }
    Ok(())
}

#[test]
fn extremal_flow_matches_the_extremal_and_differences() -> Result<()> {
    let p = Params::new(2.0, 1.0, 0.6)?;
    let winv = [[1.0, 0.0], [0.0, 1.0]];
    let y0 = [0.01, 0.02, 0.3, 0.2, -0.1, 0.5, -0.2, 0.1, 0.3, -0.4];
    let (end, phi) = extremal_flow(&p, y0, 0.1, winv, TIGHT)?;
    let split = |y: [f64; 10]| -> ([f64; 5], [f64; 5]) {
        (
            std::array::from_fn(|k| y[k]),
            std::array::from_fn(|k| y[5 + k]),
        )
    };
    let (q0, p0) = split(y0);
    let (q1, p1) = extremal(&p, q0, p0, 0.1, winv, TIGHT)?;
    for k in 0..5 {
        assert!((end[k] - q1[k]).abs() < 1e-11 && (end[5 + k] - p1[k]).abs() < 1e-11);
    }
    let d = 1e-6;
    for j in 0..10 {
        let shot = |s: f64| -> Result<[f64; 10]> {
            let mut y = y0;
            y[j] += s;
            let (q, c) = split(y);
            let (a, b) = extremal(&p, q, c, 0.1, winv, TIGHT)?;
            Ok(std::array::from_fn(|k| if k < 5 { a[k] } else { b[k - 5] }))
        };
        let (plus, minus) = (shot(d)?, shot(-d)?);
        for i in 0..10 {
            let fd = (plus[i] - minus[i]) / (2.0 * d);
            assert!(
                (phi[i][j] - fd).abs() < 1e-7 * (1.0 + fd.abs()),
                "Phi[{i}][{j}] {} vs {fd}",
                phi[i][j]
            );
        }
    }
    Ok(())
}
