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

pub mod collocation;

use crate::error::{Error, Result};
use crate::gait::Gait;
use crate::params::Params;
use crate::simulate::{body_velocity, SteadyCycle};
use nalgebra::Complex;

pub type C64 = Complex<f64>;
use collocation::{resolve, series_at, Resolved};

/// int_0^T e^{i x t} dt = T e^{i x T / 2} sinc(x T / 2), without cancellation near x = 0.
pub fn exp_integral(x: f64, period: f64) -> C64 {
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
