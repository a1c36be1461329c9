//! Nonlinear RFT dynamics in the physical sign, (-R(q)) qdot = B K (u(t) - alpha):
//! qdot = T(theta) G(alpha) (u - alpha), with G = (g1 g2) the fields at theta = 0.
//!
//! The shape equation alphadot = S(alpha)(u - alpha) (S: the shape block of G) does not involve
//! the placement, so the steady periodic orbit is a fixed point of a 2-D map, found by Newton
//! with the Jacobian from the variational equations (D S from order-1 jets).

use crate::error::{check_finite, check_positive, Error, Result};
use crate::field_kernel::{fields_f64, KernelParams};
use crate::fields::local_fields;
use crate::gait::{Control, Gait};
use crate::ode::{dopri, rk4, DenseStep, Integrator};
use crate::params::{Params, ParamsS};

/// g1, g2 at a shape (and their alpha-derivatives if asked) by the f64 kernel of
/// `field_kernel`. A non-finite result (a shape or nu outside the model's range) is an error,
/// with the generic code's message.
fn fields(p: &ParamsS<f64>, alpha: [f64; 2], derivatives: bool) -> Result<[[[f64; 5]; 3]; 2]> {
    let g = fields_f64(&KernelParams::of(p), alpha, derivatives);
    if g.iter().flatten().flatten().all(|v| v.is_finite()) {
        return Ok(g);
    }
    local_fields(p, &alpha)?;
    Err(Error::Numerical(format!(
        "the fields at the shape alpha = ({:?}, {:?}) are not finite",
        alpha[0], alpha[1]
    )))
}

/// The velocity G(alpha) (u - alpha) in the body frame: (x, y, theta) rates, then alphadot.
#[inline]
pub fn body_velocity(p: &ParamsS<f64>, alpha: [f64; 2], u: [f64; 2]) -> Result<[f64; 5]> {
    let g = fields(p, alpha, false)?.map(|gi| gi[0]);
    let v = [u[0] - alpha[0], u[1] - alpha[1]];
    Ok(std::array::from_fn(|c| g[0][c] * v[0] + g[1][c] * v[1]))
}

/// The shape equation's right-hand side S(alpha)(u - alpha) and its Jacobian in alpha
/// (d f_c / d alpha_j), with D S from order-1 jets of the fields.
pub fn shape_velocity(
    p: &ParamsS<f64>,
    alpha: [f64; 2],
    u: [f64; 2],
) -> Result<([f64; 2], [[f64; 2]; 2])> {
    let g = fields(p, alpha, true)?;
    let v = [u[0] - alpha[0], u[1] - alpha[1]];
    let mut f = [0.0; 2];
    let mut jac = [[0.0; 2]; 2];
    for c in 0..2 {
        for i in 0..2 {
            // g[i][m][3 + c]: shape component c of g_i, its value (m = 0) and derivatives.
            let s = |m: usize| g[i][m][3 + c];
            f[c] += s(0) * v[i];
            for j in 0..2 {
                jac[c][j] += s(1 + j) * v[i];
            }
            jac[c][i] -= s(0);
        }
    }
    Ok((f, jac))
}

/// qdot at (t, q) for the gait.
#[inline]
fn qdot<C: Control + ?Sized>(p: &ParamsS<f64>, gait: &C, t: f64, q: &[f64; 5]) -> Result<[f64; 5]> {
    world_velocity(q[2], body_velocity(p, [q[3], q[4]], gait.u(t))?)
}

/// A body-frame velocity turned into the lab frame at orientation theta.
#[inline]
pub(crate) fn world_velocity(theta: f64, loc: [f64; 5]) -> Result<[f64; 5]> {
    let (s, c) = theta.sin_cos();
    Ok([
        c * loc[0] - s * loc[1],
        s * loc[0] + c * loc[1],
        loc[2],
        loc[3],
        loc[4],
    ])
}

/// A fallible right-hand side y' = f(t, y).
type Field<'a, const N: usize> = dyn FnMut(f64, &[f64; N]) -> Result<[f64; N]> + 'a;
/// Sees every accepted step: its end time and state, and its dense output if the method has one.
type Observer<'a, const N: usize> = dyn FnMut(f64, &[f64; N], Option<&DenseStep<N>>) + 'a;

/// Wraps a fallible right-hand side for the integrators: the first error is kept and the
/// state derivative is NaN from then on, which stops the adaptive integrator at once.
pub(crate) struct Rhs<'a, const N: usize> {
    f: Box<Field<'a, N>>,
    error: Option<Error>,
    cancel: crate::cancel::Flag,
}

impl<'a, const N: usize> Rhs<'a, N> {
    pub(crate) fn new(f: impl FnMut(f64, &[f64; N]) -> Result<[f64; N]> + 'a) -> Self {
        Rhs {
            f: Box::new(f),
            error: None,
            cancel: crate::cancel::current(),
        }
    }
    fn call(&mut self, t: f64, y: &[f64; N]) -> [f64; N] {
        if self.error.is_some() {
            return [f64::NAN; N];
        }
        if let Err(e) = self.cancel.check() {
            self.error = Some(e);
            return [f64::NAN; N];
        }
        match (self.f)(t, y) {
            Ok(v) => v,
            Err(e) => {
                self.error = Some(e);
                [f64::NAN; N]
            }
        }
    }
    fn check<T>(mut self, r: Result<T>) -> Result<T> {
        self.check_ref(r)
    }
    /// The first error of the right-hand side if there was one, else r.
    fn check_ref<T>(&mut self, r: Result<T>) -> Result<T> {
        match self.error.take() {
            Some(e) => Err(e),
            None => r,
        }
    }
}

/// Integrate any state from t0 to t1, observing (t, y) at every step end, with the step's dense
/// output when the method has one.
fn integrate<const N: usize>(
    rhs: &mut Rhs<'_, N>,
    method: Integrator,
    t0: f64,
    y0: [f64; N],
    t1: f64,
    observe: &mut Observer<'_, N>,
) -> Result<[f64; N]> {
    method.validate()?;
    let mut f = |t: f64, y: &[f64; N]| rhs.call(t, y);
    let out = match method {
        Integrator::Rk4 { steps } => Ok(rk4(&mut f, t0, y0, t1, steps, &mut |t, y| {
            observe(t, y, None)
        })),
        Integrator::Dopri { rtol, atol } => dopri(&mut f, t0, y0, t1, rtol, atol, &mut |s| {
            observe(s.t1, &s.y1, Some(s));
            false
        }),
    };
    let y = out?;
    if y.iter().any(|v| !v.is_finite()) {
        return Err(Error::Numerical(format!(
            "the integration produced a non-finite state at t = {t1}"
        )));
    }
    Ok(y)
}

/// Steps for a span: `Rk4 { steps }` means steps per period.
pub(crate) fn scaled(method: Integrator, span: f64, period: f64) -> Integrator {
    match method {
        Integrator::Rk4 { steps } => Integrator::Rk4 {
            steps: ((steps as f64) * span / period).ceil().max(1.0) as usize,
        },
        m => m,
    }
}

/// A sampled trajectory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trajectory {
    pub t: Vec<f64>,
    pub q: Vec<[f64; 5]>,
}

fn check_q0(q0: &[f64; 5]) -> Result<()> {
    for (name, v) in ["x", "y", "theta", "alpha_m1", "alpha_p1"].iter().zip(q0) {
        check_finite(name, *v)?;
    }
    Ok(())
}

/// Simulate from q0 over [0, t_end]. With `t_eval`, Dormand-Prince samples its order-4 dense
/// output there and RK4 stops exactly at each requested time (steps of about t_end/steps
/// between them); otherwise the trajectory is every step end.
pub fn simulate<C: Control + ?Sized>(
    p: &Params,
    gait: &C,
    q0: [f64; 5],
    t_end: f64,
    method: Integrator,
    t_eval: Option<&[f64]>,
) -> Result<Trajectory> {
    check_q0(&q0)?;
    check_positive("t_end", t_end)?;
    method.validate()?;
    let ps = p.to_scalar::<f64>();
    let mut rhs = Rhs::new(|t, q: &[f64; 5]| qdot(&ps, gait, t, q));
    let method = scaled(method, t_end, gait.period());
    let (t, q) = sample(&mut rhs, q0, t_end, method, t_eval)?;
    Ok(Trajectory { t, q })
}

/// Integrate any state from 0 to t_end, sampled as [`simulate`] samples q.
pub(crate) fn sample<const N: usize>(
    rhs: &mut Rhs<'_, N>,
    q0: [f64; N],
    t_end: f64,
    method: Integrator,
    t_eval: Option<&[f64]>,
) -> Result<(Vec<f64>, Vec<[f64; N]>)> {
    let Some(times) = t_eval else {
        let (mut ts, mut qs) = (vec![0.0], vec![q0]);
        let r = integrate(rhs, method, 0.0, q0, t_end, &mut |t, y, _| {
            ts.push(t);
            qs.push(*y);
        });
        rhs.check_ref(r)?;
        return Ok((ts, qs));
    };
    let mut prev = 0.0;
    for &t in times {
        check_finite("t_eval", t)?;
        if t < prev || t > t_end {
            return Err(Error::InvalidParameter {
                name: "t_eval",
                requirement: "non-decreasing, within [0, t_end]",
                value: t.to_string(),
            });
        }
        prev = t;
    }
    let (mut ts, mut qs): (Vec<f64>, Vec<[f64; N]>) = (Vec::new(), Vec::new());
    let mut k = 0;
    while k < times.len() && times[k] == 0.0 {
        ts.push(0.0);
        qs.push(q0);
        k += 1;
    }
    if let Integrator::Dopri { .. } = method {
        let r = integrate(rhs, method, 0.0, q0, t_end, &mut |t, y, dense| {
            while k < times.len() && times[k] <= t {
                ts.push(times[k]);
                qs.push(match dense {
                    Some(d) if times[k] < t => d.eval(times[k]),
                    _ => *y,
                });
                k += 1;
            }
        });
        rhs.check_ref(r)?;
        return Ok((ts, qs));
    }
    let (mut t0, mut y) = (0.0, q0);
    for &t in &times[k..] {
        if t > t0 {
            let segment = match method {
                Integrator::Rk4 { steps } => Integrator::Rk4 {
                    steps: ((t - t0) / t_end * steps as f64).ceil().max(1.0) as usize,
                },
                m => m,
            };
            let r = integrate(rhs, segment, t0, y, t, &mut |_, _, _| {});
            y = r.map_err(|e| rhs.error.take().unwrap_or(e))?;
            t0 = t;
        }
        ts.push(t);
        qs.push(y);
    }
    rhs.check_ref(Ok(()))?;
    Ok((ts, qs))
}

/// Cycle state: q (5), then the signed shape area, the joint work W = int tau . dalpha, the work
/// of the odd part alone with u omitted, W0 = -int (K alpha) . dalpha, and the energy (1/2) int |u|^2.
const CYCLE_N: usize = 9;

fn cycle_rhs(p: &ParamsS<f64>, gait: &Gait, t: f64, y: &[f64; CYCLE_N]) -> Result<[f64; CYCLE_N]> {
    let q = [y[0], y[1], y[2], y[3], y[4]];
    let d = qdot(p, gait, t, &q)?;
    let u = gait.u(t);
    let (a, b) = (y[3], y[4]);
    let (k, ko) = (p.k, p.ko);
    // tau = -K (alpha - u), K = [[k, ko], [-ko, k]]
    let (va, vb) = (a - u[0], b - u[1]);
    let tau = [-(k * va + ko * vb), -(-ko * va + k * vb)];
    let tau0 = [-(k * a + ko * b), -(-ko * a + k * b)];
    Ok([
        d[0],
        d[1],
        d[2],
        d[3],
        d[4],
        0.5 * (a * d[4] - b * d[3]),
        tau[0] * d[3] + tau[1] * d[4],
        tau0[0] * d[3] + tau0[1] * d[4],
        0.5 * (u[0] * u[0] + u[1] * u[1]),
    ])
}

/// The one-period shape map and its Jacobian, from the variational equations
/// Phi' = D[S(alpha)(u - alpha)] Phi, with D S from order-1 jets of the fields.
fn shape_map(
    p: &ParamsS<f64>,
    gait: &Gait,
    alpha0: [f64; 2],
    method: Integrator,
) -> Result<([f64; 2], [[f64; 2]; 2])> {
    let mut rhs = Rhs::new(|t, y: &[f64; 6]| {
        let (f, jac) = shape_velocity(p, [y[0], y[1]], gait.u(t))?;
        let phi = [[y[2], y[3]], [y[4], y[5]]];
        let dphi: [[f64; 2]; 2] = std::array::from_fn(|r| {
            std::array::from_fn(|c| jac[r][0] * phi[0][c] + jac[r][1] * phi[1][c])
        });
        Ok([f[0], f[1], dphi[0][0], dphi[0][1], dphi[1][0], dphi[1][1]])
    });
    let period = gait.period();
    let r = integrate(
        &mut rhs,
        method,
        0.0,
        [alpha0[0], alpha0[1], 1.0, 0.0, 0.0, 1.0],
        period,
        &mut |_, _, _| {},
    );
    let y = rhs.check(r)?;
    Ok(([y[0], y[1]], [[y[2], y[3]], [y[4], y[5]]]))
}

/// Per-cycle statistics on the steady periodic orbit.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyCycle {
    /// The shape at t = 0 (mod T) on the steady orbit.
    pub alpha0: [f64; 2],
    pub period: f64,
    /// Net rigid motion over one cycle in the body frame of the cycle's start: (dx, dy, dtheta).
    /// In the lab frame, a cycle that starts at orientation theta moves by R(theta) (dx, dy).
    pub dx: f64,
    pub dy: f64,
    pub dtheta: f64,
    /// |(dx, dy)|: the same in every frame.
    pub displacement: f64,
    /// Signed shape area (1/2) closed integral (alpha_-1 dalpha_+1 - alpha_+1 dalpha_-1).
    pub area: f64,
    /// W = closed integral of tau . dalpha, tau = -K (alpha - u).
    pub work: f64,
    /// The same with u omitted, -closed integral (K alpha) . dalpha, which equals 2 ko area.
    pub work_u0: f64,
    /// (1/2) closed integral of |u|^2 dt.
    pub energy: f64,
    pub newton_iterations: usize,
    /// |P(alpha0) - alpha0| at the fixed point (for Fourier collocation: the Fourier tail).
    pub fixed_point_residual: f64,
    /// How the orbit was found: "dopri", "rk4", or "spectral (N nodes)"; a collocation that gave
    /// way to time stepping says so.
    pub method: String,
}

/// Newton on P(alpha) - alpha from `start`; returns the fixed point and the iteration count.
fn fixed_point(
    p: &ParamsS<f64>,
    gait: &Gait,
    start: [f64; 2],
    method: Integrator,
) -> Result<([f64; 2], usize)> {
    let mut a = start;
    for it in 1..=30 {
        let (pa, j) = shape_map(p, gait, a, method)?;
        let f = [pa[0] - a[0], pa[1] - a[1]];
        let m = [[j[0][0] - 1.0, j[0][1]], [j[1][0], j[1][1] - 1.0]];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        if det == 0.0 || !det.is_finite() {
            return Err(Error::Numerical(
                "the one-period shape map has a singular Newton matrix".into(),
            ));
        }
        let step = [
            (m[1][1] * f[0] - m[0][1] * f[1]) / det,
            (-m[1][0] * f[0] + m[0][0] * f[1]) / det,
        ];
        a = [a[0] - step[0], a[1] - step[1]];
        let res = f[0].hypot(f[1]);
        // Newton converges quadratically here (the map is a strong contraction), so after a
        // step of size d the error is of order d^2: a step below 1e-7 leaves it at rounding
        // level, and a further iteration would only confirm that. The statistics pass that
        // follows measures the fixed-point residual independently.
        if step[0].hypot(step[1]) <= 1e-7 * (1.0 + a[0].abs().max(a[1].abs())) || res == 0.0 {
            return Ok((a, it));
        }
    }
    Err(Error::Numerical(
        "Newton's method for the steady orbit did not converge in 30 iterations".into(),
    ))
}

/// One period of the cycle state from shape alpha0 at placement zero.
fn one_cycle(
    p: &ParamsS<f64>,
    gait: &Gait,
    alpha0: [f64; 2],
    method: Integrator,
) -> Result<[f64; CYCLE_N]> {
    let mut rhs = Rhs::new(|t, y: &[f64; CYCLE_N]| cycle_rhs(p, gait, t, y));
    let mut y0 = [0.0; CYCLE_N];
    y0[3] = alpha0[0];
    y0[4] = alpha0[1];
    let r = integrate(&mut rhs, method, 0.0, y0, gait.period(), &mut |_, _, _| {});
    rhs.check(r)
}

/// One period of the gait from the shape alpha0 at placement zero, with no steady-state search:
/// (x, y, theta, alpha_m1, alpha_p1, signed shape area) at t = T.
pub fn one_period(
    p: &Params,
    gait: &Gait,
    alpha0: [f64; 2],
    method: Integrator,
) -> Result<[f64; 6]> {
    check_finite("alpha_m1", alpha0[0])?;
    check_finite("alpha_p1", alpha0[1])?;
    method.validate()?;
    let y = one_cycle(&p.to_scalar::<f64>(), gait, alpha0, method)?;
    Ok([y[0], y[1], y[2], y[3], y[4], y[5]])
}

/// The shape at t = 0 on the steady orbit, and Newton's iteration count: Newton starts from one
/// period of relaxation from the straight shape.
fn steady_shape(p: &ParamsS<f64>, gait: &Gait, method: Integrator) -> Result<([f64; 2], usize)> {
    let (start, _) = shape_map(p, gait, [0.0, 0.0], method)?;
    fixed_point(p, gait, start, method)
}

/// The shape at t = 0 on the steady orbit of the gait (Newton on the one-period shape map).
/// With `guess` (a nearby start, e.g. of a neighbouring gait), Newton starts there instead of
/// after one period of relaxation from the straight shape.
pub fn steady_start(
    p: &Params,
    gait: &Gait,
    method: Integrator,
    guess: Option<[f64; 2]>,
) -> Result<[f64; 2]> {
    method.validate()?;
    let ps = p.to_scalar::<f64>();
    match guess {
        Some(g) if g.iter().all(|v| v.is_finite()) => match fixed_point(&ps, gait, g, method) {
            Ok((a, _)) => Ok(a),
            Err(Error::Interrupted) => Err(Error::Interrupted),
            Err(_) => Ok(steady_shape(&ps, gait, method)?.0), // a poor guess: start afresh
        },
        _ => Ok(steady_shape(&ps, gait, method)?.0),
    }
}

impl SteadyCycle {
    /// The cycle itself if every statistic is a finite number; an error that says so otherwise
    /// (a gait of enormous amplitude drives the integrals out of f64's range).
    pub fn finite(self) -> Result<SteadyCycle> {
        let stats = [
            ("dx", self.dx),
            ("dy", self.dy),
            ("dtheta", self.dtheta),
            ("displacement", self.displacement),
            ("area", self.area),
            ("work", self.work),
            ("work_u0", self.work_u0),
            ("energy", self.energy),
        ];
        match stats.iter().find(|(_, v)| !v.is_finite()) {
            None => Ok(self),
            Some((name, v)) => Err(Error::OutOfRange(format!(
                "the steady cycle of this gait has {name} = {v}, outside f64's range: the gait's \
                 amplitude is far beyond the shapes the model is meant for"
            ))),
        }
    }
}

/// The steady periodic orbit of the gait and its per-cycle statistics.
pub fn steady_cycle(p: &Params, gait: &Gait, method: Integrator) -> Result<SteadyCycle> {
    let ps = p.to_scalar::<f64>();
    let (alpha0, iterations) = steady_shape(&ps, gait, method)?;
    // The statistics pass integrates the full period, so it also gives the fixed-point residual.
    let y = one_cycle(&ps, gait, alpha0, method)?;
    let residual = (y[3] - alpha0[0]).hypot(y[4] - alpha0[1]);
    SteadyCycle {
        alpha0,
        period: gait.period(),
        dx: y[0],
        dy: y[1],
        dtheta: y[2],
        displacement: y[0].hypot(y[1]),
        area: y[5],
        work: y[6],
        work_u0: y[7],
        energy: y[8],
        newton_iterations: iterations,
        fixed_point_residual: residual,
        method: match method {
            Integrator::Rk4 { .. } => "rk4".into(),
            Integrator::Dopri { .. } => "dopri".into(),
        },
    }
    .finite()
}

/// The steady orbit sampled over one period: rows (t, x, y, theta, alpha_m1, alpha_p1).
pub fn steady_orbit(
    p: &Params,
    gait: &Gait,
    method: Integrator,
    n: usize,
) -> Result<Vec<[f64; 6]>> {
    let (alpha0, _) = steady_shape(&p.to_scalar::<f64>(), gait, method)?;
    let t: Vec<f64> = (0..=n)
        .map(|i| gait.period() * i as f64 / n as f64)
        .collect();
    let traj = simulate(
        p,
        gait,
        [0.0, 0.0, 0.0, alpha0[0], alpha0[1]],
        gait.period(),
        method,
        Some(&t),
    )?;
    Ok(traj
        .t
        .iter()
        .zip(&traj.q)
        .map(|(t, q)| [*t, q[0], q[1], q[2], q[3], q[4]])
        .collect())
}

/// SE(2) element (x, y, theta) composition: a then b (b expressed in a's body frame).
pub fn se2_compose(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    let (s, c) = a[2].sin_cos();
    [
        a[0] + c * b[0] - s * b[1],
        a[1] + s * b[0] + c * b[1],
        a[2] + b[2],
    ]
}

pub fn se2_inverse(a: [f64; 3]) -> [f64; 3] {
    let (s, c) = a[2].sin_cos();
    [-(c * a[0] + s * a[1]), s * a[0] - c * a[1], -a[2]]
}

/// The start-up transient from the straight shape at rest.
#[derive(Clone, Debug, PartialEq)]
pub struct Transient {
    /// Placement (x, y, theta) at the end of every cycle 1..=cycles.
    pub placements: Vec<[f64; 3]>,
    /// |alpha(nT) - alpha0*| at the end of every cycle.
    pub shape_error: Vec<f64>,
    /// The one-time rigid motion: total motion composed with the inverse of `cycles` steady cycles.
    pub one_time: [f64; 3],
    /// First cycle n with shape_error below 1e-12 (None if not reached).
    pub cycles_to_converge: Option<usize>,
    pub steady: SteadyCycle,
}

pub fn transient(p: &Params, gait: &Gait, cycles: usize, method: Integrator) -> Result<Transient> {
    if cycles == 0 || cycles > 1_000_000 {
        return Err(Error::InvalidParameter {
            name: "cycles",
            requirement: "between 1 and 1e6",
            value: cycles.to_string(),
        });
    }
    let steady = steady_cycle(p, gait, method)?;
    let ps = p.to_scalar::<f64>();
    let period = gait.period();
    let mut rhs = Rhs::new(|t, q: &[f64; 5]| qdot(&ps, gait, t, q));
    let mut q = [0.0; 5];
    let (mut placements, mut shape_error) = (vec![], vec![]);
    for n in 0..cycles {
        let r = integrate(
            &mut rhs,
            method,
            n as f64 * period,
            q,
            (n + 1) as f64 * period,
            &mut |_, _, _| {},
        );
        q = r.map_err(|e| rhs.error.take().unwrap_or(e))?;
        placements.push([q[0], q[1], q[2]]);
        shape_error.push((q[3] - steady.alpha0[0]).hypot(q[4] - steady.alpha0[1]));
    }
    rhs.check(Ok(()))?;
    let g_ss = [steady.dx, steady.dy, steady.dtheta];
    let mut g_n = [0.0; 3];
    for _ in 0..cycles {
        g_n = se2_compose(g_n, g_ss);
    }
    let one_time = se2_compose([q[0], q[1], q[2]], se2_inverse(g_n));
    let cycles_to_converge = shape_error.iter().position(|e| *e < 1e-12).map(|i| i + 1);
    Ok(Transient {
        placements,
        shape_error,
        one_time,
        cycles_to_converge,
        steady,
    })
}
