//! The sub-Riemannian problem on the Cartan group, in the canonical model
//!
//! ```text
//! xdot = u1, ydot = u2, zdot = (x u2 - y u1) / 2, vdot = u2 (x^2 + y^2) / 2, wdot = -u1 (x^2 + y^2) / 2,
//! ```
//!
//! with X1, X2 the two fields, X3 = [X1, X2] = d_z + x d_v + y d_w, X4 = [X1, X3] = d_v and
//! X5 = [X2, X3] = d_w. On H = (h1^2 + h2^2) / 2 = 1/2 write h1 = cos theta, h2 = sin theta,
//! h3 = c; h4 = p_v and h5 = p_w are constant, and the vertical system is the pendulum
//! theta' = c, c' = h1 h4 + h2 h5 = -alpha sin(theta - beta) with (h4, h5) = alpha (sin beta,
//! -cos beta). A normal extremal from the identity is fixed by (theta0, c0, alpha, beta).
//!
//! The flow is integrated on the 7 states (theta, c, x, y, z, v, w), generic in the scalar so
//! that order-1 jets in the covector give the Jacobi fields. The full Hamiltonian system in
//! (q, p), written without the pendulum, is [`hamiltonian_rhs`]: a test checks one against the
//! other.

use crate::error::{check_finite, Error, Result};
use crate::ode::{integrate, single_step, Pair, Step};
use crate::scalar::Scalar;

/// The integrator's tolerances for every Cartan geodesic: near f64's limit, so that times found
/// on the trajectory are good to about 1e-10.
pub const RTOL: f64 = 1e-12;
pub const ATOL: f64 = 1e-13;

/// The initial covector of a normal extremal on H = 1/2, as the pendulum's data at t = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Covector {
    pub theta0: f64,
    pub c0: f64,
    pub alpha: f64,
    pub beta: f64,
}

/// Sachkov's decomposition of the covectors by the pendulum's motion (E = c^2/2 - alpha cos(theta - beta)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stratum {
    /// alpha > 0, -alpha < E < alpha: the pendulum oscillates; modulus k^2 = (E + alpha) / (2 alpha).
    C1 { k: f64 },
    /// alpha > 0, E > alpha: the pendulum rotates; modulus k^2 = 2 alpha / (E + alpha).
    C2 { k: f64 },
    /// alpha > 0, E = alpha, c != 0: a separatrix.
    C3,
    /// alpha > 0, E = -alpha: the stable equilibrium (a straight line).
    C4,
    /// alpha > 0, E = alpha, c = 0: the unstable equilibrium (a straight line).
    C5,
    /// alpha = 0, c != 0: theta turns at the constant rate c (a planar circle).
    C6,
    /// alpha = 0, c = 0: a straight line.
    C7,
}

impl Covector {
    pub fn new(theta0: f64, c0: f64, alpha: f64, beta: f64) -> Result<Self> {
        check_finite("theta0", theta0)?;
        check_finite("c0", c0)?;
        check_finite("alpha", alpha)?;
        check_finite("beta", beta)?;
        if alpha < 0.0 {
            return Err(Error::InvalidParameter {
                name: "alpha",
                requirement: "non-negative (the pendulum's strength |(h4, h5)|)",
                value: alpha.to_string(),
            });
        }
        Ok(Covector {
            theta0,
            c0,
            alpha,
            beta,
        })
    }

    /// (h4, h5) = (p_v, p_w), constant along the extremal.
    pub fn h45(&self) -> [f64; 2] {
        [self.alpha * self.beta.sin(), -self.alpha * self.beta.cos()]
    }

    /// The pendulum's energy E = c0^2 / 2 - alpha cos(theta0 - beta).
    pub fn energy(&self) -> f64 {
        0.5 * self.c0 * self.c0 - self.alpha * (self.theta0 - self.beta).cos()
    }

    /// The stratum, with a relative tolerance `tol` on E = +-alpha and on alpha = 0.
    pub fn stratum(&self, tol: f64) -> Stratum {
        let (a, e) = (self.alpha, self.energy());
        let scale = a.max(0.5 * self.c0 * self.c0).max(f64::MIN_POSITIVE);
        if a <= tol * scale {
            return if self.c0 == 0.0 {
                Stratum::C7
            } else {
                Stratum::C6
            };
        }
        if (e - a).abs() <= tol * scale {
            return if self.c0.abs() <= (tol * scale).sqrt() {
                Stratum::C5
            } else {
                Stratum::C3
            };
        }
        if (e + a).abs() <= tol * scale {
            return Stratum::C4;
        }
        if e < a {
            Stratum::C1 {
                k: ((e + a) / (2.0 * a)).sqrt(),
            }
        } else {
            Stratum::C2 {
                k: (2.0 * a / (e + a)).sqrt(),
            }
        }
    }

    /// The covector in the coordinates of the jets: (theta0, c0, h4, h5).
    pub fn coordinates(&self) -> [f64; 4] {
        let h = self.h45();
        [self.theta0, self.c0, h[0], h[1]]
    }

    /// The covector p at the identity: p = (cos theta0, sin theta0, c0, h4, h5).
    pub fn at_identity(&self) -> [f64; 5] {
        let h = self.h45();
        [self.theta0.cos(), self.theta0.sin(), self.c0, h[0], h[1]]
    }
}

/// The complete elliptic integral K(k) = pi / (2 AGM(1, sqrt(1 - k^2))), for the pendulum's
/// period only (the horizon of a search); no elliptic crate is a dependency of the core.
pub fn complete_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).max(0.0).sqrt());
    for _ in 0..60 {
        if (a - b).abs() <= 1e-16 * a {
            break;
        }
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    std::f64::consts::FRAC_PI_2 / a
}

impl Covector {
    /// The pendulum's time scale 1 / max(|c0|, sqrt(alpha)); infinite on a straight line.
    pub fn time_scale(&self) -> f64 {
        1.0 / self.c0.abs().max(self.alpha.sqrt())
    }

    /// Whether the geodesic is a straight line (C4, C5, C7), which is optimal for all time.
    pub fn is_line(&self, tol: f64) -> bool {
        matches!(self.stratum(tol), Stratum::C4 | Stratum::C5 | Stratum::C7)
    }

    /// A horizon that holds the first Maxwell and conjugate times: three periods of an
    /// oscillation (whose Maxwell time of z is below 6 K / sigma), six rotations, or 40 time
    /// scales on a separatrix or a circle.
    pub fn default_horizon(&self) -> f64 {
        let sigma = self.alpha.sqrt();
        let floor = 40.0 * self.time_scale();
        match self.stratum(1e-12) {
            Stratum::C1 { k } => (12.0 * complete_k(k) / sigma).max(floor),
            Stratum::C2 { k } => (12.0 * k * complete_k(k) / sigma).max(floor),
            _ => floor,
        }
    }
}

/// The right-hand side on (theta, c, x, y, z, v, w), generic in the scalar.
pub fn rhs<S: Scalar>(h45: &[S; 2], y: &[S; 7]) -> Result<[S; 7]> {
    let (s, c) = y[0].sin_cos()?;
    let half = S::lift(0.5);
    let r2 = y[2].clone() * y[2].clone() + y[3].clone() * y[3].clone();
    Ok([
        y[1].clone(),
        c.clone() * h45[0].clone() + s.clone() * h45[1].clone(),
        c.clone(),
        s.clone(),
        half.clone() * (y[2].clone() * s.clone() - y[3].clone() * c.clone()),
        half.clone() * s * r2.clone(),
        S::zero() - half * c * r2,
    ])
}

/// The Hamiltonian system of H = (h1^2 + h2^2) / 2 on (q, p) in R^10, with no pendulum in it:
/// qdot = h1 X1 + h2 X2 and pdot = -dH/dq. The independent form of the flow.
pub fn hamiltonian_rhs(y: &[f64; 10]) -> [f64; 10] {
    let [x, yy, _z, _v, _w, px, py, pz, pv, pw] = *y;
    let r2 = x * x + yy * yy;
    let h1 = px - 0.5 * yy * pz - 0.5 * r2 * pw;
    let h2 = py + 0.5 * x * pz + 0.5 * r2 * pv;
    // dh1/dx = -x pw, dh1/dy = -pz/2 - y pw, dh2/dx = pz/2 + x pv, dh2/dy = y pv
    let dhdx = h1 * (-x * pw) + h2 * (0.5 * pz + x * pv);
    let dhdy = h1 * (-0.5 * pz - yy * pw) + h2 * (yy * pv);
    [
        h1,
        h2,
        0.5 * (x * h2 - yy * h1),
        0.5 * r2 * h2,
        -0.5 * r2 * h1,
        -dhdx,
        -dhdy,
        0.0,
        0.0,
        0.0,
    ]
}

/// The initial state (theta0, c0, 0, 0, 0, 0, 0).
pub fn initial_state(cov: &Covector) -> [f64; 7] {
    [cov.theta0, cov.c0, 0.0, 0.0, 0.0, 0.0, 0.0]
}

/// The memory a [`Trajectory`] may keep for its steps: 1 GiB.
pub const MAX_STORED_BYTES: usize = 1 << 30;

/// A trajectory over [0, t_end] as its accepted steps with dense output, so that a function of
/// the state can be followed and its zeros refined by exact integration inside a step.
pub struct Trajectory<const N: usize, F: Fn(&[f64; N]) -> Result<[f64; N]>> {
    pub steps: Vec<Step<N>>,
    pair: Pair,
    rhs: F,
}

impl<const N: usize, F: Fn(&[f64; N]) -> Result<[f64; N]>> Trajectory<N, F> {
    /// Integrate y' = rhs(y) from y0 over [0, t_end], checking for Ctrl-C. The steps are kept,
    /// so their number is bounded by [`MAX_STORED_BYTES`]: an integration that needs more is an
    /// error, not an allocation failure that would abort the process. The pair is
    /// Dormand-Prince 5(4). DOP853 does not pay on the Cartan geodesics: their right-hand side
    /// is cheap, so the 64 samples a step it needs (see [`Trajectory::per_step`]) cost about
    /// what its fewer steps save (1000 geodesics' times: 5.7 s against 6.9 s); and with 8
    /// samples a step and ATOL = 1e-13 a Maxwell zero of the nilpotent sphere of radius 0.05
    /// came out at 0.008 instead of 0.05 (not at ATOL = 1e-16).
    pub fn new(rhs: F, y0: [f64; N], t_end: f64) -> Result<Self> {
        Self::until(Pair::Dopri5, rhs, y0, t_end, |_| false)
    }

    /// [`Trajectory::new`] with the given pair, that ends early, after the first step for
    /// which `stop` is true.
    pub fn until(
        pair: Pair,
        rhs: F,
        y0: [f64; N],
        t_end: f64,
        stop: impl FnMut(&Step<N>) -> bool,
    ) -> Result<Self> {
        let cap = (MAX_STORED_BYTES / Step::<N>::bytes(pair)).max(1);
        Self::build(pair, rhs, y0, t_end, cap, stop)
    }

    /// [`Trajectory::new`] with at most `cap` steps.
    pub fn with_max_steps(rhs: F, y0: [f64; N], t_end: f64, cap: usize) -> Result<Self> {
        Self::build(Pair::Dopri5, rhs, y0, t_end, cap, |_| false)
    }

    fn build(
        pair: Pair,
        rhs: F,
        y0: [f64; N],
        t_end: f64,
        cap: usize,
        mut stop: impl FnMut(&Step<N>) -> bool,
    ) -> Result<Self> {
        let cancel = crate::cancel::current();
        let mut error = None;
        let mut steps = Vec::new();
        let mut full = false;
        {
            let mut f = |_t: f64, y: &[f64; N]| {
                if error.is_some() {
                    return [f64::NAN; N];
                }
                match cancel.check().and_then(|()| rhs(y)) {
                    Ok(v) => v,
                    Err(e) => {
                        error = Some(e);
                        [f64::NAN; N]
                    }
                }
            };
            let out = integrate(pair, &mut f, 0.0, y0, t_end, RTOL, ATOL, &mut |s| {
                // the budget ends the integration as a stop does; the error follows below
                full = steps.len() + 1 >= cap && s.t1() < t_end;
                let end = full || stop(&s);
                steps.push(s);
                end
            });
            if let Some(e) = error {
                return Err(e);
            }
            if full {
                let t = steps.last().map_or(0.0, |s| s.t1());
                return Err(Error::Numerical(format!(
                    "the integration kept {cap} steps and reached only t = {t:e} of {t_end:e}: \
                     the right-hand side varies too fast, or its rounding is above the tolerance"
                )));
            }
            out?;
        }
        Ok(Trajectory { steps, pair, rhs })
    }

    /// The samples per step of [`Trajectory::zeros`]: 8 for Dormand-Prince 5(4), 64 for
    /// DOP853, whose steps are about ten times longer, for about the same density in time. At
    /// 8 a step, DOP853 missed pairs of zeros 0.001 to 0.009 apart on Cartan geodesics (a
    /// trivial zero of the Maxwell function beside the Maxwell time) that the 5(4) pair found.
    pub fn per_step(&self) -> usize {
        match self.pair {
            Pair::Dopri5 => 8,
            Pair::Dop853 => 64,
        }
    }

    /// The state at t in the step `i`, by one step of the trajectory's pair from its start: as
    /// accurate as the integration, unlike the dense output (of order 4 for Dormand-Prince
    /// 5(4), 7 for DOP853).
    pub fn exact_in(&self, i: usize, t: f64) -> Result<[f64; N]> {
        let s = &self.steps[i];
        let t0 = s.t0();
        let y0 = s.eval(t0);
        if t <= t0 {
            return Ok(y0);
        }
        let mut err = None;
        let mut f = |_t: f64, y: &[f64; N]| match (self.rhs)(y) {
            Ok(v) => v,
            Err(e) => {
                err.get_or_insert(e);
                [f64::NAN; N]
            }
        };
        let k1 = f(t0, &y0);
        let y = single_step(self.pair, &mut f, t0, &y0, &k1, t - t0);
        match err {
            Some(e) => Err(e),
            None => Ok(y),
        }
    }

    /// Every t in (t_min, t_end] where g changes sign, in order, each refined to the
    /// integration's accuracy. g is sampled on the dense output at [`Trajectory::per_step`]
    /// points of every step to find brackets (two zeros between neighbouring samples show no
    /// sign change). g returns its value and whether its sign is above rounding; points below
    /// rounding neither open nor close a bracket (so that noise about an identically small g
    /// makes no zeros), but the refinement uses every value.
    pub fn zeros(
        &self,
        g: &impl Fn(f64, &[f64; N]) -> (f64, bool),
        t_min: f64,
    ) -> Result<Vec<f64>> {
        let per_step = self.per_step();
        let mut out = Vec::new();
        // the last time with a trusted sign, its step and its value
        let mut prev: Option<(f64, usize, f64)> = None;
        for (i, s) in self.steps.iter().enumerate() {
            for j in 1..=per_step {
                let t = s.t0() + (s.t1() - s.t0()) * j as f64 / per_step as f64;
                if t <= t_min {
                    continue;
                }
                let (val, trusted) = g(t, &s.eval(t));
                if !trusted {
                    continue;
                }
                if let Some((ta, ia, va)) = prev {
                    if (va < 0.0) != (val < 0.0) {
                        out.extend(self.bracketed(g, (ta, ia, va), (t, i))?);
                    }
                }
                prev = Some((t, i, val));
            }
        }
        Ok(out)
    }

    /// The zero between a trusted point (ta in step ia, value va) and t in step i: the step
    /// where the sign changes is found from the exact states at the step ends in between. None
    /// where the exact states do not confirm the sign change of the dense output.
    fn bracketed(
        &self,
        g: &impl Fn(f64, &[f64; N]) -> (f64, bool),
        (ta, ia, va): (f64, usize, f64),
        (t, i): (f64, usize),
    ) -> Result<Option<f64>> {
        let (mut a, mut fa) = (ta, va);
        for k in ia..i {
            let end = self.steps[k].t1();
            let fe = g(end, self.steps[k].y1()).0;
            if (fe < 0.0) != (fa < 0.0) {
                return self.refine(k, g, a, end);
            }
            (a, fa) = (end, fe);
        }
        self.refine(i, g, a, t)
    }

    /// Illinois regula falsi on g along exact states inside step i, from a bracket [a, b].
    /// None where g has one sign at the exact states at a and b: the dense output's sign
    /// change there is its own error (it is less accurate than the steps), not a zero, and a
    /// guess inside the bracket would be a time with nothing behind it.
    fn refine(
        &self,
        i: usize,
        g: &impl Fn(f64, &[f64; N]) -> (f64, bool),
        mut a: f64,
        mut b: f64,
    ) -> Result<Option<f64>> {
        let mut fa = g(a, &self.exact_in(i, a)?).0;
        let mut fb = g(b, &self.exact_in(i, b)?).0;
        if (fa < 0.0) == (fb < 0.0) {
            return Ok(None);
        }
        let mut side = 0i8;
        for _ in 0..200 {
            let m = (a * fb - b * fa) / (fb - fa);
            let m = if m > a && m < b { m } else { 0.5 * (a + b) };
            let fm = g(m, &self.exact_in(i, m)?).0;
            if fm == 0.0 || (b - a) <= 4.0 * f64::EPSILON * b.abs().max(1.0) {
                return Ok(Some(m));
            }
            if (fm < 0.0) == (fa < 0.0) {
                a = m;
                fa = fm;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                b = m;
                fb = fm;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
        }
        // Illinois converges long before 200 iterations; this is the bracket's middle then
        Ok(Some(0.5 * (a + b)))
    }
}

/// The geodesic's state (theta, c, x, y, z, v, w) at each of the sorted times `times` (>= 0).
pub fn geodesic(cov: &Covector, times: &[f64]) -> Result<Vec<[f64; 7]>> {
    for (i, t) in times.iter().enumerate() {
        check_finite("t", *t)?;
        if *t < 0.0 || (i > 0 && *t < times[i - 1]) {
            return Err(Error::InvalidParameter {
                name: "t",
                requirement: "non-negative and sorted",
                value: t.to_string(),
            });
        }
    }
    let t_end = times.last().copied().unwrap_or(0.0);
    let y0 = initial_state(cov);
    if t_end == 0.0 {
        return Ok(vec![y0; times.len()]);
    }
    let h = cov.h45();
    let traj = Trajectory::new(|y: &[f64; 7]| rhs(&h, y), y0, t_end)?;
    let mut out = Vec::with_capacity(times.len());
    let mut i = 0;
    for &t in times {
        while i + 1 < traj.steps.len() && traj.steps[i].t1() < t {
            i += 1;
        }
        out.push(if t == 0.0 { y0 } else { traj.exact_in(i, t)? });
    }
    Ok(out)
}
