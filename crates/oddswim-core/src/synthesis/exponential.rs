//! The exponential map of the Cartan group in closed form, through Jacobi's elliptic functions.
//!
//! In the frame turned by beta (phi = theta - beta) the planar velocity is (cos phi, sin phi),
//! and the pendulum is written in an elliptic argument u with dt = lambda du. With
//! X(u) = x / lambda and Y(u) = y / lambda, every coordinate is a primitive:
//!
//! ```text
//! z = lambda^2 (X Y / 2 - int Y X'),
//! v = lambda^3 (Y^3 / 3 + X^2 Y - 2 int X X' Y) / 2,   w = -lambda^3 (X^3 / 3 + int X' Y^2) / 2,
//! ```
//!
//! and each stratum gives five primitives in closed form: Xh (of cos phi), Yh (of sin phi),
//! P1 = int Yh Xh', P2 = int Xh' Yh^2 and P3 = int Xh Xh' Yh (docs/synthesis.md derives them).
//! (x, y) and (v, w) turn with beta; z does not.
//!
//! Differences of primitives cancel where the elapsed phase is small, the more so on a rotation
//! that is nearly a circle (modulus m small, with 1/m^3 in P2), and the amplitude loses u near
//! the separatrix: there [`exponential`] falls back to the integrated flow, so that every answer
//! is good to about 1e-11 (see [`MIN_PHASE`] and [`MIN_MC`]).
//! Circles and lines are elementary, and are written so that they do not cancel.
//! ellip gives the elliptic integrals; no maintained pure-Rust crate gives Jacobi's sn, cn, dn,
//! so [`jacobi`] computes them by the arithmetic-geometric mean, as Cephes and scipy do.

use super::cartan::{self, Covector};
use crate::error::{check_length, check_non_negative, Error, Result};
use crate::ode::dopri;
use rayon::prelude::*;

/// The smallest elapsed phase given in closed form: sigma t on an oscillation or the separatrix,
/// sigma t k on a rotation (whose primitives carry 1 / m^3). Measured against the integrated
/// flow, the closed form's error in the dilation-weighted norm falls like phase^-3, to about
/// 1e-11 at this bound.
pub const MIN_PHASE: f64 = 0.1;

/// The smallest complementary modulus 1 - m given in closed form. Near the separatrix the
/// pendulum lingers by the top, where dn ~ sqrt(1 - m) and the amplitude fixes u only to
/// 1e-16 / dn: the primitives, read off the amplitude, lose as much.
pub const MIN_MC: f64 = 1e-6;

/// One modulus: m and mc = 1 - m (each computed where it keeps its digits), its descending AGM
/// (Abramowitz and Stegun 16.4 and 17.6), and the complete integrals K and D(pi/2) read off it.
pub struct Modulus {
    m: f64,
    mc: f64,
    a: [f64; 16],
    c: [f64; 16],
    n: usize,
    k: f64,
    dk: f64,
}

impl Modulus {
    /// The AGM of (1, sqrt(mc)), with c_n = c_(n-1)^2 / (4 a_n): the difference a - b would lose
    /// c's relative digits for small m. K = pi / (2 a_N), and
    /// D(pi/2) = (K - E) / m = (K / 2) sum 2^n c_n^2 / m, summed without the cancellation.
    pub fn new(m: f64, mc: f64) -> Self {
        let mut a = [0.0f64; 16];
        let mut c = [0.0f64; 16];
        let (mut an, mut bn) = (1.0f64, mc.sqrt());
        a[0] = 1.0;
        c[0] = m.sqrt();
        let (mut n, mut ratio, mut sum) = (0, 1.0f64, 1.0f64);
        while n < 15 && c[n] > f64::EPSILON * a[n] {
            let a1 = 0.5 * (an + bn);
            bn = (an * bn).sqrt();
            an = a1;
            n += 1;
            a[n] = a1;
            c[n] = c[n - 1] * c[n - 1] / (4.0 * a1);
            // ratio = c_n^2 / m, from c_n^2 = c_(n-1)^4 / (16 a_n^2).
            ratio *= c[n - 1] * c[n - 1] / (16.0 * a1 * a1);
            sum += f64::from(1u32 << n) * ratio;
        }
        let k = std::f64::consts::FRAC_PI_2 / a[n];
        Modulus {
            m,
            mc,
            a,
            c,
            n,
            k,
            dk: 0.5 * k * sum,
        }
    }

    /// am(u | m), sn, cn and dn.
    pub fn jacobi(&self, u: f64) -> [f64; 4] {
        let (a, c) = (&self.a, &self.c);
        let mut phi = f64::from(1u32 << self.n) * a[self.n] * u;
        for j in (1..=self.n).rev() {
            phi = 0.5 * (phi + (c[j] / a[j] * phi.sin()).asin());
        }
        let (sn, cn) = phi.sin_cos();
        // dn^2 = mc + m cn^2 has no cancellation where dn is small (m near 1, sn near 1).
        [phi, sn, cn, (self.mc + self.m * cn * cn).sqrt()]
    }

    /// phi reduced to [-pi/2, pi/2]: its half-periods n, sin, cos^2 and Delta^2 = mc + m cos^2.
    fn reduce(&self, phi: f64) -> (f64, f64, f64, f64) {
        let n = (phi / std::f64::consts::PI).round();
        let (s, c) = (phi - n * std::f64::consts::PI).sin_cos();
        (n, s, c * c, self.mc + self.m * c * c)
    }

    /// F(phi | m) and D(phi | m) = int_0^phi sin^2 / Delta (so that E = F - m D), through ellip's
    /// Carlson R_F and R_D with Delta^2 = mc + m cos^2 phi: ellip's own F, E and D form
    /// 1 - m sin^2 and lose about 1e-13 near phi = pi/2 as m tends to 1.
    pub fn f_d(&self, phi: f64) -> Result<(f64, f64)> {
        let (n, s, c2, d2) = self.reduce(phi);
        let rf = elliptic("elliprf", ellip::elliprf(c2, d2, 1.0))?;
        Ok((s * rf + 2.0 * n * self.k, self.d_reduced(n, s, c2, d2)?))
    }

    /// D(phi | m) alone (one R_D).
    pub fn d(&self, phi: f64) -> Result<f64> {
        let (n, s, c2, d2) = self.reduce(phi);
        self.d_reduced(n, s, c2, d2)
    }

    fn d_reduced(&self, n: f64, s: f64, c2: f64, d2: f64) -> Result<f64> {
        let rd = elliptic("elliprd", ellip::elliprd(c2, d2, 1.0))?;
        Ok(s * s * s * rd / 3.0 + 2.0 * n * self.dk)
    }

    /// The complete integrals K and D(pi/2).
    pub fn complete(&self) -> (f64, f64) {
        (self.k, self.dk)
    }
}

/// am(u | m), sn, cn and dn for 0 <= m < 1 (see [`Modulus`]).
pub fn jacobi(u: f64, m: f64, mc: f64) -> [f64; 4] {
    Modulus::new(m, mc).jacobi(u)
}

/// F(phi | m) and D(phi | m) (see [`Modulus::f_d`]).
pub fn legendre_f_d(phi: f64, m: f64, mc: f64) -> Result<(f64, f64)> {
    Modulus::new(m, mc).f_d(phi)
}

fn elliptic(what: &'static str, r: std::result::Result<f64, &'static str>) -> Result<f64> {
    r.map_err(|e| Error::Numerical(format!("{what}: {e}")))
}

/// The five primitives of one stratum at an argument u: Xh, Yh, P1, P2, P3.
type Primitives = [f64; 5];

/// Assemble (x, y, z, v, w) in the turned frame from the primitives at u0 and u, with the
/// stable differences X = Xh - Xh0 and Y = Yh - Yh0 given.
fn assemble(lambda: f64, p0: &Primitives, p: &Primitives, x: f64, y: f64) -> [f64; 5] {
    let (xh0, yh0) = (p0[0], p0[1]);
    let d1 = p[2] - p0[2];
    let d2 = p[3] - p0[3];
    let d3 = p[4] - p0[4];
    let iyx = d1 - yh0 * x;
    let i1 = d2 - 2.0 * yh0 * d1 + yh0 * yh0 * x;
    let i2 = d3 - xh0 * d1 - yh0 * 0.5 * (p[0] * p[0] - xh0 * xh0) + xh0 * yh0 * x;
    let l2 = lambda * lambda;
    let l3 = l2 * lambda;
    [
        lambda * x,
        lambda * y,
        l2 * (0.5 * x * y - iyx),
        0.5 * l3 * (y * y * y / 3.0 + x * x * y - 2.0 * i2),
        -0.5 * l3 * (x * x * x / 3.0 + i1),
    ]
}

/// An oscillation (C1): sin(phi/2) = k sn u, cos(phi/2) = dn u, c = 2 k sigma cn u, u = u0 + sigma t.
fn oscillation(m: f64, mc: f64, sigma: f64, phi0: f64, c0: f64, t: f64) -> Result<[f64; 7]> {
    let k = m.sqrt();
    let am0 = (0.5 * phi0).sin().atan2(c0 / (2.0 * sigma));
    let (sn0, cn0, dn0) = (am0.sin(), am0.cos(), (0.5 * phi0).cos());
    let prim = |u: f64, e: f64, sn: f64, cn: f64, dn: f64| -> Primitives {
        let xh = 2.0 * e - u;
        [
            xh,
            -2.0 * k * cn,
            -2.0 * k * sn * dn,
            4.0 / 3.0 * (2.0 * m * sn * cn * dn + (2.0 * m - 1.0) * e + mc * u),
            -2.0 * k * (xh * sn * dn - (2.0 * m - 1.0) * cn + 2.0 * m / 3.0 * cn * cn * cn),
        ]
    };
    let modulus = Modulus::new(m, mc);
    let (u0, d0) = modulus.f_d(am0)?;
    let p0 = prim(u0, u0 - m * d0, sn0, cn0, dn0);
    let u = u0 + sigma * t;
    let [am, sn, cn, dn] = modulus.jacobi(u);
    let d = modulus.d(am)?;
    let p = prim(u, u - m * d, sn, cn, dn);
    let q = assemble(1.0 / sigma, &p0, &p, p[0] - p0[0], -2.0 * k * (cn - cn0));
    let phi = 2.0 * (k * sn).atan2(dn);
    Ok([phi, 2.0 * k * sigma * cn, q[0], q[1], q[2], q[3], q[4]])
}

/// A rotation (C2): phi/2 = am u, c = 2 s sigma dn u / k, u = u0 + s sigma t / k, s = sign c0.
fn rotation(m: f64, mc: f64, sigma: f64, phi0: f64, c0: f64, t: f64) -> Result<[f64; 7]> {
    let k = m.sqrt();
    let s = c0.signum();
    let am0 = 0.5 * phi0;
    let modulus = Modulus::new(m, mc);
    let (u0, d0) = modulus.f_d(am0)?;
    let (sn0, cn0) = am0.sin_cos();
    let dn0 = (mc + m * cn0 * cn0).sqrt();
    // int_0^u sn^2 = D(am u | m): u - 2 D keeps its digits for small m, as (1 - 2/m) u + 2 E / m does not.
    let prim = |u: f64, d: f64, sn: f64, cn: f64, dn: f64| -> Primitives {
        let e = u - m * d;
        let xh = u - 2.0 * d;
        [
            xh,
            -2.0 * dn / m,
            -2.0 / m * sn * cn,
            4.0 / (3.0 * m * m * m) * ((2.0 - m) * e + 2.0 * m * sn * cn * dn - 2.0 * mc * u),
            -2.0 / m
                * (xh * sn * cn - (2.0 - m) * dn / (m * m) + 2.0 * dn * dn * dn / (3.0 * m * m)),
        ]
    };
    let p0 = prim(u0, d0, sn0, cn0, dn0);
    let u = u0 + s * sigma * t / k;
    let [am, sn, cn, dn] = modulus.jacobi(u);
    let d = modulus.d(am)?;
    let p = prim(u, d, sn, cn, dn);
    let y = 2.0 * (sn * sn - sn0 * sn0) / (dn + dn0);
    let q = assemble(s * k / sigma, &p0, &p, p[0] - p0[0], y);
    Ok([
        2.0 * am,
        2.0 * s * sigma * dn / k,
        q[0],
        q[1],
        q[2],
        q[3],
        q[4],
    ])
}

/// The separatrix (C3), the limit k = 1 of both: sin(phi/2) = tanh u, u = u0 + s sigma t.
fn separatrix(sigma: f64, phi0: f64, c0: f64, t: f64) -> [f64; 7] {
    let s = c0.signum();
    let prim = |u: f64| -> Primitives {
        let (th, sh) = (u.tanh(), 1.0 / u.cosh());
        let xh = 2.0 * th - u;
        [
            xh,
            -2.0 * sh,
            -2.0 * th * sh,
            4.0 / 3.0 * (2.0 * th * sh * sh + th),
            -2.0 * (xh * th * sh - sh + 2.0 / 3.0 * sh * sh * sh),
        ]
    };
    let u0 = (0.5 * phi0).sin().atanh();
    let u = u0 + s * sigma * t;
    let (p0, p) = (prim(u0), prim(u));
    let q = assemble(s / sigma, &p0, &p, p[0] - p0[0], p[1] - p0[1]);
    [
        2.0 * u.sinh().atan(),
        2.0 * s * sigma / u.cosh(),
        q[0],
        q[1],
        q[2],
        q[3],
        q[4],
    ]
}

/// tau - sin tau, by its series where the difference would cancel.
fn tau_minus_sin(tau: f64) -> f64 {
    if tau.abs() > 0.5 {
        return tau - tau.sin();
    }
    // tau^3/3! - tau^5/5! + ...: 9 terms reach 1e-17 relative at |tau| = 0.5.
    let (t2, mut term, mut sum) = (tau * tau, tau * tau * tau / 6.0, 0.0);
    for n in 1..10 {
        sum += term;
        let j = 2.0 * n as f64 + 2.0;
        term *= -t2 / (j * (j + 1.0));
    }
    sum
}

/// A circle (C6, alpha = 0) in the frame of theta0, tau = c0 t: x = sin tau / c0,
/// y = (1 - cos tau) / c0, z = (tau - sin tau) / (2 c0^2), v = 2 sin^4(tau/2) / c0^3,
/// w = ((tau - sin tau) / 2 - sin tau sin^2(tau/2)) / c0^3.
fn circle(c0: f64, t: f64) -> [f64; 5] {
    let tau = c0 * t;
    let h = (0.5 * tau).sin();
    let (s, c2) = (tau.sin(), c0 * c0);
    [
        s / c0,
        2.0 * h * h / c0,
        tau_minus_sin(tau) / (2.0 * c2),
        2.0 * h * h * h * h / (c2 * c0),
        (0.5 * tau_minus_sin(tau) - s * h * h) / (c2 * c0),
    ]
}

fn turn(angle: f64, q: &[f64; 5]) -> [f64; 5] {
    let (s, c) = angle.sin_cos();
    [
        c * q[0] - s * q[1],
        s * q[0] + c * q[1],
        q[2],
        c * q[3] - s * q[4],
        s * q[3] + c * q[4],
    ]
}

/// Whether the closed form keeps about 11 digits for this covector at time t (see the module's
/// note); [`exponential`] integrates the flow where it does not.
pub fn closed_form_is_accurate(cov: &Covector, t: f64) -> bool {
    let sigma_t = cov.alpha.sqrt() * t;
    match motion(cov) {
        Motion::Oscillation { mc, .. } => sigma_t >= MIN_PHASE && mc >= MIN_MC,
        Motion::Rotation { m, mc } => sigma_t * m.sqrt() >= MIN_PHASE && mc >= MIN_MC,
        Motion::Separatrix => sigma_t >= MIN_PHASE,
        Motion::Circle | Motion::Line => true,
    }
}

/// The stratum, classified exactly (a tolerance on E would turn small oscillations into lines),
/// with the modulus m and mc = 1 - m each from a sum of like-signed terms:
/// E + alpha = c0^2/2 + 2 alpha sin^2(phi0/2) and E - alpha = c0^2/2 - 2 alpha cos^2(phi0/2).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Motion {
    Oscillation { m: f64, mc: f64 },
    Rotation { m: f64, mc: f64 },
    Separatrix,
    Circle,
    Line,
}

fn motion(cov: &Covector) -> Motion {
    let (a, c0) = (cov.alpha, cov.c0);
    if a == 0.0 {
        return if c0 == 0.0 {
            Motion::Line
        } else {
            Motion::Circle
        };
    }
    let phi0 = reduced(cov.theta0 - cov.beta);
    let (h_s, h_c) = ((0.5 * phi0).sin(), (0.5 * phi0).cos());
    let (plus, minus) = (
        0.5 * c0 * c0 + 2.0 * a * h_s * h_s,
        0.5 * c0 * c0 - 2.0 * a * h_c * h_c,
    );
    if plus == 0.0 || (c0 == 0.0 && h_c.abs() <= f64::EPSILON) {
        // The two equilibria at rest, theta = beta and theta = beta + pi (within rounding).
        Motion::Line
    } else if minus < 0.0 {
        Motion::Oscillation {
            m: plus / (2.0 * a),
            mc: -minus / (2.0 * a),
        }
    } else if minus > 0.0 {
        Motion::Rotation {
            m: 2.0 * a / plus,
            mc: minus / plus,
        }
    } else {
        Motion::Separatrix
    }
}

/// An angle in (-pi, pi].
fn reduced(angle: f64) -> f64 {
    let r = angle.rem_euclid(std::f64::consts::TAU);
    if r > std::f64::consts::PI {
        r - std::f64::consts::TAU
    } else {
        r
    }
}

fn check_time(t: f64) -> Result<f64> {
    check_non_negative("t", t)
}

/// The closed form alone, (theta, c, x, y, z, v, w) at time t >= 0, whatever its accuracy.
pub fn closed_form(cov: &Covector, t: f64) -> Result<[f64; 7]> {
    check_time(t)?;
    if t == 0.0 {
        return Ok(cartan::initial_state(cov));
    }
    let sigma = cov.alpha.sqrt();
    // theta(t) = theta0 + (phi(t) - phi0), continuous from theta0.
    let phi0 = reduced(cov.theta0 - cov.beta);
    let local = match motion(cov) {
        Motion::Oscillation { m, mc } => oscillation(m, mc, sigma, phi0, cov.c0, t)?,
        Motion::Rotation { m, mc } => rotation(m, mc, sigma, phi0, cov.c0, t)?,
        Motion::Separatrix => separatrix(sigma, phi0, cov.c0, t),
        Motion::Circle => {
            let q = circle(cov.c0, t);
            let shifted = [phi0 + cov.c0 * t, cov.c0, q[0], q[1], q[2], q[3], q[4]];
            return Ok(finish(cov, phi0, cov.theta0, &shifted));
        }
        Motion::Line => {
            let line = [phi0, 0.0, t, 0.0, 0.0, 0.0, -t * t * t / 6.0];
            return Ok(finish(cov, phi0, cov.theta0, &line));
        }
    };
    Ok(finish(cov, phi0, cov.beta, &local))
}

/// The state in the fixed frame from the turned frame's (phi, c, x, y, z, v, w).
fn finish(cov: &Covector, phi0: f64, frame: f64, local: &[f64; 7]) -> [f64; 7] {
    let q = turn(frame, &[local[2], local[3], local[4], local[5], local[6]]);
    [
        cov.theta0 + (local[0] - phi0),
        local[1],
        q[0],
        q[1],
        q[2],
        q[3],
        q[4],
    ]
}

/// The integrated flow at time t, run to time 1 on the dilated covector (c0 t, alpha t^2) and
/// dilated back: q(t) = delta_t q_t(1). Its error is then relative in every weight, at any t,
/// where integrating to a small t directly leaves z, v, w to the absolute tolerance.
pub fn integrated(cov: &Covector, t: f64) -> Result<[f64; 7]> {
    if check_time(t)? == 0.0 {
        return closed_form(cov, t);
    }
    let unit = Covector::new(cov.theta0, cov.c0 * t, cov.alpha * t * t, cov.beta)?;
    let h = unit.h45();
    // cartan::rhs on f64, without the trajectory's stored steps: a third of the time.
    let mut f = |_t: f64, y: &[f64; 7]| {
        let (s, c) = y[0].sin_cos();
        let r2 = y[2] * y[2] + y[3] * y[3];
        [
            y[1],
            c * h[0] + s * h[1],
            c,
            s,
            0.5 * (y[2] * s - y[3] * c),
            0.5 * s * r2,
            -0.5 * c * r2,
        ]
    };
    let q = dopri(
        &mut f,
        0.0,
        cartan::initial_state(&unit),
        1.0,
        cartan::RTOL,
        cartan::ATOL,
        &mut |_| false,
    )?;
    Ok([
        q[0],
        q[1] / t,
        q[2] * t,
        q[3] * t,
        q[4] * t * t,
        q[5] * t * t * t,
        q[6] * t * t * t,
    ])
}

/// The exponential map at one (covector, time): the closed form where it is accurate, else the
/// integrated flow.
pub fn exponential(cov: &Covector, t: f64) -> Result<[f64; 7]> {
    exponential_with_method(cov, t).map(|(q, _)| q)
}

/// [`exponential`], and whether the closed form gave it.
pub fn exponential_with_method(cov: &Covector, t: f64) -> Result<([f64; 7], bool)> {
    if closed_form_is_accurate(cov, check_time(t)?) {
        Ok((closed_form(cov, t)?, true))
    } else {
        Ok((integrated(cov, t)?, false))
    }
}

/// The exponential map of many (covector, time) pairs, in parallel, each with whether the closed
/// form gave it; the same answers on any number of threads (each pair is computed alone).
pub fn exponential_many(covs: &[Covector], times: &[f64]) -> Result<Vec<([f64; 7], bool)>> {
    check_length("times", times.len(), covs.len())?;
    covs.par_iter()
        .zip(times.par_iter())
        .with_min_len(256)
        .map(|(cov, &t)| exponential_with_method(cov, t))
        .collect()
}

/// [`exponential_many`] on flat buffers, as NumPy holds them: covector rows (theta0, c0, alpha,
/// beta) of 4 numbers and one time a pair, into `states` (7 numbers a pair) and `closed`.
/// Nothing is copied on the way in or out; at 10^6 pairs the copies cost about as much as the
/// closed form itself.
pub fn exponential_into(
    covectors: &[f64],
    times: &[f64],
    states: &mut [f64],
    closed: &mut [bool],
) -> Result<()> {
    let n = times.len();
    check_length("covector entries (4 a time)", covectors.len(), 4 * n)?;
    check_length("state entries (7 a time)", states.len(), 7 * n)?;
    check_length("method flags (1 a time)", closed.len(), n)?;
    states
        .par_chunks_mut(7)
        .zip(closed.par_iter_mut())
        .zip(covectors.par_chunks(4).zip(times.par_iter()))
        .with_min_len(256)
        .try_for_each(|((state, flag), (row, &t))| {
            let cov = Covector::new(row[0], row[1], row[2], row[3])?;
            let (q, by_closed_form) = exponential_with_method(&cov, t)?;
            state.copy_from_slice(&q);
            *flag = by_closed_form;
            Ok(())
        })
}
