//! The steady periodic orbit by Fourier collocation, and its per-cycle statistics.
//!
//! The shape equation alphadot = S(alpha)(u(t) - alpha) does not involve the placement, and a
//! gait's u(t) is a trigonometric polynomial, so the steady orbit is an analytic periodic
//! function: its Fourier coefficients fall geometrically. Collocation at N equispaced times
//! (N odd) asks D alpha = f(alpha, t) at every node at once, with D the exact derivative of
//! the trigonometric interpolant, and solves it by Newton's method. Its error is that of the
//! first neglected Fourier coefficients, so N is doubled until the top third of the band is
//! below 1e-13 of the orbit's size. Past 129 nodes the dense factorisations cost more than time
//! stepping, and `steady_cycle` hands over to it.
//!
//! The statistics come from the same nodes. Shape area, work and energy have periodic
//! integrands, for which the trapezoidal rule is spectrally accurate. The net displacement does
//! not when the cycle turns the swimmer: with theta(t) = wbar t + p(t), p periodic, it is
//! z(T) = int_0^T e^{i wbar t} W(t) dt with W = e^{i p} (vx + i vy) periodic, and that integral is
//! done exactly on W's Fourier series.
//!
//! Time stepping (Dormand-Prince 5(4) at rtol 1e-12) needs about 25 000 field evaluations for
//! the same result; this needs a few hundred, and dense LU factorisations of order 2N.

mod collocation;

use crate::error::{Error, Result};
use crate::gait::Gait;
use crate::params::Params;
use crate::simulate::{body_velocity, SteadyCycle};
use nalgebra::Complex;

type C64 = Complex<f64>;
use collocation::{resolve, series_at, Resolved};

/// int_0^T e^{i x t} dt = T e^{i x T / 2} sinc(x T / 2), without cancellation near x = 0.
fn exp_integral(x: f64, period: f64) -> C64 {
    let y = 0.5 * x * period;
    let sinc = if y.abs() < 1e-8 {
        1.0 - y * y / 6.0
    } else {
        y.sin() / y
    };
    C64::from_polar(period * sinc, y)
}

/// The steady periodic orbit of the gait and its per-cycle statistics, by Fourier collocation
/// where it resolves the orbit within 129 nodes, and by time stepping (Dormand-Prince, rtol
/// 1e-12, atol 1e-14) where it does not; `method` says which, and why. For collocation,
/// `fixed_point_residual` is the largest Fourier coefficient of the top third of the band,
/// which bounds the truncation error, and `newton_iterations` counts the Newton and chord steps
/// at the finest grid.
pub fn steady_cycle(p: &Params, gait: &Gait) -> Result<SteadyCycle> {
    match Orbit::solve(p, gait) {
        Ok(orbit) => orbit.cycle.finite(),
        Err(Error::Numerical(why)) => {
            let mut c = crate::simulate::steady_cycle(p, gait, HAND_OVER)?;
            c.method = format!("dopri (collocation gave way: {why})");
            Ok(c)
        }
        Err(e) => Err(e),
    }
}

/// What collocation hands over to where it does not resolve the orbit.
const HAND_OVER: crate::ode::Integrator = crate::ode::Integrator::Dopri {
    rtol: 1e-12,
    atol: 1e-14,
};

/// [`steady_cycle`] by collocation alone: an error where it does not resolve the orbit.
pub fn collocated_cycle(p: &Params, gait: &Gait) -> Result<SteadyCycle> {
    Orbit::solve(p, gait)?.cycle.finite()
}

/// A resolved steady orbit: the per-cycle statistics, and the Fourier series that give the whole
/// motion over the period.
struct Orbit {
    cycle: SteadyCycle,
    omega: f64,
    /// The shape's coefficients, per component (index m + M).
    alpha: [Vec<C64>; 2],
    /// thetadot's coefficients, and its mean wbar.
    rate: Vec<C64>,
    wbar: f64,
    /// W = e^{i p} (vx + i vy), with theta = wbar t + p(t).
    w: Vec<C64>,
}

impl Orbit {
    fn solve(p: &Params, gait: &Gait) -> Result<Orbit> {
        let ps = p.to_scalar::<f64>();
        let Resolved {
            grid,
            shapes: z,
            coefficients: alpha,
            iterations,
            tail,
        } = resolve(&ps, gait)?;
        let (n, period, omega) = (grid.n, gait.period(), gait.omega());
        let h = period / n as f64;
        let (k, ko) = (ps.k, ps.ko);
        let mut velocity = Vec::with_capacity(n);
        let (mut area, mut work, mut work_u0, mut energy, mut dtheta) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for j in 0..n {
            let u = gait.u(grid.time(j));
            let v = body_velocity(&ps, z[j], u)?;
            let ([a, b], [da, db]) = (z[j], [v[3], v[4]]);
            let (va, vb) = (a - u[0], b - u[1]);
            area += 0.5 * (a * db - b * da);
            work += -(k * va + ko * vb) * da - (-ko * va + k * vb) * db;
            work_u0 += -(k * a + ko * b) * da - (-ko * a + k * b) * db;
            energy += 0.5 * (u[0] * u[0] + u[1] * u[1]);
            dtheta += v[2];
            velocity.push(v);
        }
        let (area, work, work_u0, energy, dtheta) =
            (h * area, h * work, h * work_u0, h * energy, h * dtheta);
        let rate = grid.dft(&velocity.iter().map(|v| C64::from(v[2])).collect::<Vec<_>>());
        let wbar = dtheta / period;
        let mut orbit = Orbit {
            cycle: SteadyCycle {
                alpha0: z[0],
                period,
                dx: 0.0,
                dy: 0.0,
                dtheta,
                displacement: 0.0,
                area,
                work,
                work_u0,
                energy,
                newton_iterations: iterations,
                fixed_point_residual: tail,
                method: format!("spectral ({n} nodes)"),
            },
            omega,
            alpha,
            rate,
            wbar,
            w: Vec::new(),
        };
        let w: Vec<C64> = (0..n)
            .map(|j| {
                let phase = orbit.theta_periodic(grid.time(j));
                C64::from_polar(1.0, phase) * C64::new(velocity[j][0], velocity[j][1])
            })
            .collect();
        orbit.w = grid.dft(&w);
        let z_end = orbit.displacement(period);
        orbit.cycle.dx = z_end.re;
        orbit.cycle.dy = z_end.im;
        orbit.cycle.displacement = z_end.norm();
        Ok(orbit)
    }

    /// p(t) = theta(t) - wbar t, from thetadot's series without its mean (p(0) = 0).
    fn theta_periodic(&self, t: f64) -> f64 {
        let half = (self.rate.len() - 1) / 2;
        (1..=half)
            .map(|m| {
                let c = self.rate[half + m] / C64::new(0.0, m as f64 * self.omega);
                // the m and -m terms together: 2 Re(c (e^{i m w t} - 1)).
                2.0 * (c * (C64::from_polar(1.0, m as f64 * self.omega * t) - 1.0)).re
            })
            .sum()
    }

    /// x + i y at time t from placement zero: the integral over [0, t] of e^{i wbar s} W(s),
    /// term by term on W's series.
    fn displacement(&self, t: f64) -> C64 {
        let half = (self.w.len() - 1) / 2;
        self.w
            .iter()
            .enumerate()
            .map(|(i, c)| c * exp_integral(self.wbar + (i as f64 - half as f64) * self.omega, t))
            .sum()
    }

    /// (t, x, y, theta, alpha_m1, alpha_p1) at time t.
    fn at(&self, t: f64) -> [f64; 6] {
        let z = self.displacement(t);
        let a = self
            .alpha
            .each_ref()
            .map(|c| series_at(c, self.omega, t).re);
        [
            t,
            z.re,
            z.im,
            self.wbar * t + self.theta_periodic(t),
            a[0],
            a[1],
        ]
    }
}

/// The steady orbit sampled at n + 1 equally spaced times over one period, from placement zero:
/// rows (t, x, y, theta, alpha_m1, alpha_p1), evaluated on the collocation's Fourier series
/// (spectrally accurate at every time, not only at the nodes). Where collocation gives way,
/// as in [`steady_cycle`], the orbit is time-stepped by Dormand-Prince at rtol 1e-12.
pub fn steady_orbit(p: &Params, gait: &Gait, n: usize) -> Result<Vec<[f64; 6]>> {
    match Orbit::solve(p, gait) {
        Ok(orbit) => {
            let period = gait.period();
            Ok((0..=n)
                .map(|i| orbit.at(period * i as f64 / n as f64))
                .collect())
        }
        Err(Error::Numerical(_)) => crate::simulate::steady_orbit(p, gait, HAND_OVER, n),
        Err(e) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against time stepping, an independent method: Dormand-Prince at rtol 1e-13 with
    /// Newton on the one-period map. Rows of Table 1 (nu = 2, eps = 0.3, omega = 4), a
    /// two-harmonic gait with a mean that turns the swimmer, and a large amplitude.
    #[test]
    fn agrees_with_time_stepping() -> Result<()> {
        use crate::ode::Integrator;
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
            let b = crate::simulate::steady_cycle(&p, &gait, dopri)?;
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
        use crate::ode::Integrator;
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
        let d = crate::simulate::steady_cycle(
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
        use crate::ode::Integrator;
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
        let b = crate::simulate::steady_orbit(&p, &gait, dopri, 37)?;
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
        assert!(
            (a[0][4] - cycle.alpha0[0]).abs() < 1e-14 && (a[0][5] - cycle.alpha0[1]).abs() < 1e-14
        );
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
}
