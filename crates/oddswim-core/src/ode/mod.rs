//! Integrators on fixed-size states: classical RK4 with a fixed step, the Dormand-Prince 5(4)
//! pair with error control, and (in [`dop853`]) the pair of order 8 for tolerances near f64's
//! limit.

use crate::error::{Error, Result};

mod dop853;
pub use dop853::{dop853, dop853_dense_step, dop853_step, DenseStep8};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical fourth-order Runge-Kutta with `steps` equal steps per unit of requested time span
    /// (per period in the cycle analysis).
    Rk4 { steps: usize },
    /// Dormand-Prince 5(4) with relative and absolute tolerances.
    Dopri { rtol: f64, atol: f64 },
}

impl Integrator {
    pub fn validate(&self) -> Result<()> {
        match *self {
            Integrator::Rk4 { steps } if steps == 0 || steps > 100_000_000 => {
                Err(Error::InvalidParameter {
                    name: "steps",
                    requirement: "between 1 and 1e8",
                    value: steps.to_string(),
                })
            }
            Integrator::Dopri { rtol, atol }
                if !(rtol > 0.0 && rtol.is_finite() && atol >= 0.0 && atol.is_finite()) =>
            {
                Err(Error::InvalidParameter {
                    name: "rtol/atol",
                    requirement: "rtol > 0 and atol >= 0, finite",
                    value: format!("rtol={rtol}, atol={atol}"),
                })
            }
            _ => Ok(()),
        }
    }
}

#[inline]
fn axpy<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (c, k) in terms {
        if *c != 0.0 {
            for i in 0..N {
                out[i] += h * c * k[i];
            }
        }
    }
    out
}

/// One classical RK4 step.
#[inline]
pub fn rk4_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, &axpy(y, h, &[(0.5, &k1)]));
    let k3 = f(t + 0.5 * h, &axpy(y, h, &[(0.5, &k2)]));
    let k4 = f(t + h, &axpy(y, h, &[(1.0, &k3)]));
    axpy(
        y,
        h,
        &[
            (1.0 / 6.0, &k1),
            (1.0 / 3.0, &k2),
            (1.0 / 3.0, &k3),
            (1.0 / 6.0, &k4),
        ],
    )
}

/// Integrate from t0 to t1 with `steps` RK4 steps, calling `observe(t, y)` at every step end.
pub fn rk4<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t1: f64,
    steps: usize,
    observe: &mut impl FnMut(f64, &[f64; N]),
) -> [f64; N] {
    let h = (t1 - t0) / steps as f64;
    let mut y = y0;
    for i in 0..steps {
        let t = t0 + i as f64 * h;
        y = rk4_step(f, t, &y, h);
        observe(t0 + (i + 1) as f64 * h, &y);
        // A right-hand side that failed (or was cancelled) returns NaN: stop at once, since
        // no later step can give a finite state.
        if N > 0 && y[0].is_nan() {
            break;
        }
    }
    y
}

// Dormand-Prince 5(4) tableau.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A2: [f64; 1] = [1.0 / 5.0];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
const B5: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
const B4: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

// Dense-output weights of the order-4 continuous extension of Dormand-Prince 5(4) (Hairer,
// Norsett and Wanner, Solving ODEs I, sec. II.6): the mid-step correction sum_i D_i k_i.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// One accepted Dormand-Prince step with its order-4 dense output.
#[derive(Clone, Debug)]
pub struct DenseStep<const N: usize> {
    pub t0: f64,
    pub t1: f64,
    pub y1: [f64; N],
    r: [[f64; N]; 5],
}

impl<const N: usize> DenseStep<N> {
    /// The continuous extension at t in [t0, t1].
    pub fn eval(&self, t: f64) -> [f64; N] {
        let th = (t - self.t0) / (self.t1 - self.t0);
        let th1 = 1.0 - th;
        let r = &self.r;
        std::array::from_fn(|i| {
            r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
        })
    }
}

/// One Dormand-Prince 5(4) step of size h from (t, y) with k1 = f(t, y): the step with its dense
/// output, f at its end (FSAL), and the embedded error estimate per component.
pub fn dopri_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> (DenseStep<N>, [f64; N], [f64; N]) {
    let k2 = f(t + C[1] * h, &axpy(y, h, &[(A2[0], k1)]));
    let k3 = f(t + C[2] * h, &axpy(y, h, &[(A3[0], k1), (A3[1], &k2)]));
    let k4 = f(
        t + C[3] * h,
        &axpy(y, h, &[(A4[0], k1), (A4[1], &k2), (A4[2], &k3)]),
    );
    let k5 = f(
        t + C[4] * h,
        &axpy(
            y,
            h,
            &[(A5[0], k1), (A5[1], &k2), (A5[2], &k3), (A5[3], &k4)],
        ),
    );
    let a6 = [
        (A6[0], k1),
        (A6[1], &k2),
        (A6[2], &k3),
        (A6[3], &k4),
        (A6[4], &k5),
    ];
    let k6 = f(t + C[5] * h, &axpy(y, h, &a6));
    let y5 = axpy(
        y,
        h,
        &[
            (B5[0], k1),
            (B5[2], &k3),
            (B5[3], &k4),
            (B5[4], &k5),
            (B5[5], &k6),
        ],
    );
    let k7 = f(t + h, &y5);
    let ks = [k1, &k2, &k3, &k4, &k5, &k6, &k7];
    let mut r = [[0.0; N]; 5];
    let mut err = [0.0; N];
    for i in 0..N {
        let diff = y5[i] - y[i];
        let bspl = h * k1[i] - diff;
        r[0][i] = y[i];
        r[1][i] = diff;
        r[2][i] = bspl;
        r[3][i] = diff - h * k7[i] - bspl;
        r[4][i] = h * (0..7).map(|j| D[j] * ks[j][i]).sum::<f64>();
        err[i] = h * (0..7).map(|j| (B5[j] - B4[j]) * ks[j][i]).sum::<f64>();
    }
    (
        DenseStep {
            t0: t,
            t1: t + h,
            y1: y5,
            r,
        },
        k7,
        err,
    )
}

fn too_many_steps(t: f64) -> Error {
    Error::Numerical(format!(
        "Dormand-Prince took more than 1e7 steps at t = {t}: the right-hand side varies too fast \
         (check the gait's amplitude and omega, and the tolerances)"
    ))
}

fn non_finite_state(t: f64) -> Error {
    Error::Numerical(format!(
        "non-finite state at t = {t} (check the inputs' magnitudes and the parameters; for a \
         gait, its amplitude and omega)"
    ))
}

fn step_size_underflow(t: f64) -> Error {
    Error::Numerical(format!(
        "Dormand-Prince step size underflow at t = {t:e}: the right-hand side varies too fast \
         (check the gait's amplitude and omega, and the tolerances)"
    ))
}

/// Adaptive Dormand-Prince 5(4) from t0 to t1 (t1 > t0), with FSAL; `observe` sees every
/// accepted step, with its dense output, and stops the integration there by returning true
/// (the state returned is then that step's end). The steps before a stop are those of the
/// whole integration, since the step sizes depend only on the past.
pub fn dopri<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t1: f64,
    rtol: f64,
    atol: f64,
    observe: &mut impl FnMut(&DenseStep<N>) -> bool,
) -> Result<[f64; N]> {
    let span = t1 - t0;
    let (mut t, mut y) = (t0, y0);
    let mut k1 = f(t, &y);
    let mut h = (span * 1e-3).min(span);
    let mut n_steps = 0usize;
    while t < t1 {
        if n_steps > 10_000_000 {
            return Err(too_many_steps(t));
        }
        if t + h > t1 {
            h = t1 - t;
        }
        let (mut step, k7, e) = dopri_step(f, t, &y, &k1, h);
        let mut err = 0.0f64;
        for i in 0..N {
            err = err.max((e[i] / (atol + rtol * y[i].abs().max(step.y1[i].abs()))).abs());
        }
        if !err.is_finite() {
            return Err(non_finite_state(t));
        }
        if err <= 1.0 {
            if t + h >= t1 {
                step.t1 = t1; // land exactly on the end despite rounding in t + h
            }
            let stop = observe(&step);
            t = step.t1;
            y = step.y1;
            k1 = k7;
            n_steps += 1;
            if stop {
                return Ok(y);
            }
        }
        h *= if err == 0.0 {
            5.0
        } else {
            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
        };
        if h < 1e-14 * span.abs().max(1.0) {
            return Err(step_size_underflow(t));
        }
    }
    Ok(y)
}

/// The embedded pair of an integration that keeps its steps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pair {
    /// Dormand-Prince 5(4), [`dopri`]: the most robust to a right-hand side whose rounding is
    /// near the tolerance, since its weights are small.
    Dopri5,
    /// DOP853, [`dop853`]: far fewer evaluations at tight tolerances on a smooth right-hand
    /// side, but its larger weights amplify the right-hand side's rounding more.
    Dop853,
}

/// An accepted step of either pair, with its dense output. The larger DOP853 step is boxed, so
/// that a 5(4) step is kept at its own size.
#[derive(Clone, Debug)]
pub enum Step<const N: usize> {
    Dopri5(DenseStep<N>),
    Dop853(Box<DenseStep8<N>>),
}

impl<const N: usize> Step<N> {
    /// The memory one step of the pair takes when kept.
    pub fn bytes(pair: Pair) -> usize {
        std::mem::size_of::<Self>()
            + match pair {
                Pair::Dopri5 => 0,
                Pair::Dop853 => std::mem::size_of::<DenseStep8<N>>(),
            }
    }

    pub fn t0(&self) -> f64 {
        match self {
            Step::Dopri5(s) => s.t0,
            Step::Dop853(s) => s.t0,
        }
    }

    pub fn t1(&self) -> f64 {
        match self {
            Step::Dopri5(s) => s.t1,
            Step::Dop853(s) => s.t1,
        }
    }

    /// The state at the step's end, as the integration computed it.
    pub fn y1(&self) -> &[f64; N] {
        match self {
            Step::Dopri5(s) => &s.y1,
            Step::Dop853(s) => &s.y1,
        }
    }

    /// The dense output at t in [t0, t1].
    pub fn eval(&self, t: f64) -> [f64; N] {
        match self {
            Step::Dopri5(s) => s.eval(t),
            Step::Dop853(s) => s.eval(t),
        }
    }
}

/// Adaptive integration from t0 to t1 with the given pair; `observe` sees every accepted step
/// and stops the integration by returning true, as in [`dopri`].
#[allow(clippy::too_many_arguments)]
pub fn integrate<const N: usize>(
    pair: Pair,
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t1: f64,
    rtol: f64,
    atol: f64,
    observe: &mut impl FnMut(Step<N>) -> bool,
) -> Result<[f64; N]> {
    match pair {
        Pair::Dopri5 => dopri(f, t0, y0, t1, rtol, atol, &mut |s| {
            observe(Step::Dopri5(s.clone()))
        }),
        Pair::Dop853 => dop853(f, t0, y0, t1, rtol, atol, &mut |s| {
            observe(Step::Dop853(Box::new(s.clone())))
        }),
    }
}

/// One step of the pair of size h from (t, y) with k1 = f(t, y), without error control: the
/// state at t + h.
pub fn single_step<const N: usize>(
    pair: Pair,
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> [f64; N] {
    match pair {
        Pair::Dopri5 => dopri_step(f, t, y, k1, h).0.y1,
        Pair::Dop853 => dop853_step(f, t, y, k1, h),
    }
}

/// Integrate a fallible right-hand side from 0 to t1 with either method, checking for Ctrl-C at
/// every evaluation (the `cancel` flag of this thread). The first error of the right-hand side
/// wins; after it, and after a cancellation, the derivative is NaN, which stops both integrators
/// at once. A non-finite end state is an error too.
pub fn solve<const N: usize>(
    mut rhs: impl FnMut(f64, &[f64; N]) -> Result<[f64; N]>,
    y0: [f64; N],
    t1: f64,
    method: Integrator,
) -> Result<[f64; N]> {
    method.validate()?;
    let cancel = crate::cancel::current();
    let mut error = None;
    let mut f = |t: f64, y: &[f64; N]| {
        if error.is_some() {
            return [f64::NAN; N];
        }
        match cancel.check().and_then(|()| rhs(t, y)) {
            Ok(v) => v,
            Err(e) => {
                error = Some(e);
                [f64::NAN; N]
            }
        }
    };
    let y = match method {
        Integrator::Rk4 { steps } => Ok(rk4(&mut f, 0.0, y0, t1, steps, &mut |_, _| {})),
        Integrator::Dopri { rtol, atol } => dopri(&mut f, 0.0, y0, t1, rtol, atol, &mut |_| false),
    };
    if let Some(e) = error {
        return Err(e);
    }
    let y = y?;
    if y.iter().any(|v| !v.is_finite()) {
        return Err(Error::Numerical(
            "the integration produced a non-finite state (check the inputs' magnitudes)".into(),
        ));
    }
    Ok(y)
}
