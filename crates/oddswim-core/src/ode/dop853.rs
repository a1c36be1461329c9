//! Dormand and Prince's explicit Runge-Kutta pair of order 8, with its error estimators of orders
//! 5 and 3 and its continuous extension of order 7: the method of Hairer and Wanner's DOP853
//! (Hairer, Norsett and Wanner, Solving ODEs I, sec. II.10; the coefficients are those published
//! with it). Home-made beside the 5(4) pair for the same reason: the states are fixed-size arrays
//! whose right-hand sides are the engine's generic jets in either arithmetic, and a trajectory's
//! zero search needs every accepted step's dense output and an exact re-integration inside it,
//! which no maintained crate offers on such states.
//!
//! At the tolerances near f64's limit that the synthesis uses (1e-12), a step of order 8 is
//! about ten times longer than one of order 5, for 12 evaluations instead of 6 (3 more for the
//! dense output of an accepted step).

use super::{non_finite_state, step_size_underflow, too_many_steps};
use crate::error::Result;

const C8: [f64; 16] = [
    0.0,
    0.05260015195876773,
    0.0789002279381516,
    0.1183503419072274,
    0.2816496580927726,
    0.3333333333333333,
    0.25,
    0.3076923076923077,
    0.6512820512820513,
    0.6,
    0.8571428571428571,
    1.0,
    1.0,
    0.1,
    0.2,
    0.7777777777777778,
];
const A8: [&[f64]; 16] = [
    &[],
    &[0.05260015195876773],
    &[0.0197250569845379, 0.0591751709536137],
    &[0.02958758547680685, 0.0, 0.08876275643042054],
    &[
        0.2413651341592667,
        0.0,
        -0.8845494793282861,
        0.924834003261792,
    ],
    &[
        0.037037037037037035,
        0.0,
        0.0,
        0.17082860872947386,
        0.12546768756682242,
    ],
    &[
        0.037109375,
        0.0,
        0.0,
        0.17025221101954405,
        0.06021653898045596,
        -0.017578125,
    ],
    &[
        0.03709200011850479,
        0.0,
        0.0,
        0.17038392571223998,
        0.10726203044637328,
        -0.015319437748624402,
        0.008273789163814023,
    ],
    &[
        0.6241109587160757,
        0.0,
        0.0,
        -3.3608926294469414,
        -0.868219346841726,
        27.59209969944671,
        20.154067550477894,
        -43.48988418106996,
    ],
    &[
        0.47766253643826434,
        0.0,
        0.0,
        -2.4881146199716677,
        -0.590290826836843,
        21.230051448181193,
        15.279233632882423,
        -33.28821096898486,
        -0.020331201708508627,
    ],
    &[
        -0.9371424300859873,
        0.0,
        0.0,
        5.186372428844064,
        1.0914373489967295,
        -8.149787010746927,
        -18.52006565999696,
        22.739487099350505,
        2.4936055526796523,
        -3.0467644718982196,
    ],
    &[
        2.273310147516538,
        0.0,
        0.0,
        -10.53449546673725,
        -2.0008720582248625,
        -17.9589318631188,
        27.94888452941996,
        -2.8589982771350235,
        -8.87285693353063,
        12.360567175794303,
        0.6433927460157636,
    ],
    &B8, // the solution's weights: stage 12 is f at the step's end (FSAL)
    &[
        0.056167502283047954,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.25350021021662483,
        -0.2462390374708025,
        -0.12419142326381637,
        0.15329179827876568,
        0.00820105229563469,
        0.007567897660545699,
        -0.008298,
    ],
    &[
        0.03183464816350214,
        0.0,
        0.0,
        0.0,
        0.0,
        0.028300909672366776,
        0.053541988307438566,
        -0.05492374857139099,
        0.0,
        0.0,
        -0.00010834732869724932,
        0.0003825710908356584,
        -0.00034046500868740456,
        0.1413124436746325,
    ],
    &[
        -0.42889630158379194,
        0.0,
        0.0,
        0.0,
        0.0,
        -4.697621415361164,
        7.683421196062599,
        4.06898981839711,
        0.3567271874552811,
        0.0,
        0.0,
        0.0,
        -0.0013990241651590145,
        2.9475147891527724,
        -9.15095847217987,
    ],
];
const B8: [f64; 12] = [
    0.054293734116568765,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    0.3111643669578199,
    -0.1521609496625161,
    0.20136540080403034,
    0.04471061572777259,
];
const E5: [f64; 13] = [
    0.01312004499419488,
    0.0,
    0.0,
    0.0,
    0.0,
    -1.2251564463762044,
    -0.4957589496572502,
    1.6643771824549864,
    -0.35032884874997366,
    0.3341791187130175,
    0.08192320648511571,
    -0.022355307863886294,
    0.0,
];
// The order-3 estimator: the solution's weights less those of an embedded order-3 formula.
const E3: [f64; 13] = {
    let mut e = [0.0; 13];
    let mut j = 0;
    while j < 12 {
        e[j] = B8[j];
        j += 1;
    }
    e[0] -= 0.2440944881889764;
    e[8] -= 0.7338466882816118;
    e[11] -= 0.022058823529411766;
    e
};
const D8: [[f64; 16]; 4] = [
    [
        -8.428938276109013,
        0.0,
        0.0,
        0.0,
        0.0,
        0.5667149535193777,
        -3.0689499459498917,
        2.38466765651207,
        2.117034582445028,
        -0.871391583777973,
        2.2404374302607883,
        0.6315787787694688,
        -0.08899033645133331,
        18.148505520854727,
        -9.194632392478356,
        -4.436036387594894,
    ],
    [
        10.427508642579134,
        0.0,
        0.0,
        0.0,
        0.0,
        242.28349177525817,
        165.20045171727028,
        -374.5467547226902,
        -22.113666853125306,
        7.733432668472264,
        -30.674084731089398,
        -9.332130526430229,
        15.697238121770845,
        -31.139403219565178,
        -9.35292435884448,
        35.81684148639408,
    ],
    [
        19.985053242002433,
        0.0,
        0.0,
        0.0,
        0.0,
        -387.0373087493518,
        -189.17813819516758,
        527.8081592054236,
        -11.57390253995963,
        6.8812326946963,
        -1.0006050966910838,
        0.7777137798053443,
        -2.778205752353508,
        -60.19669523126412,
        84.32040550667716,
        11.99229113618279,
    ],
    [
        -25.69393346270375,
        0.0,
        0.0,
        0.0,
        0.0,
        -154.18974869023643,
        -231.5293791760455,
        357.6391179106141,
        93.40532418362432,
        -37.45832313645163,
        104.0996495089623,
        29.8402934266605,
        -43.53345659001114,
        96.32455395918828,
        -39.17726167561544,
        -149.72683625798564,
    ],
];

/// An accepted step with its continuous extension of order 7.
#[derive(Clone, Debug)]
pub struct DenseStep8<const N: usize> {
    pub t0: f64,
    pub t1: f64,
    pub y1: [f64; N],
    // y0, then the seven rows of the extension
    r: [[f64; N]; 8],
}

impl<const N: usize> DenseStep8<N> {
    /// The continuous extension at t in [t0, t1]: of order 7, against 8 for the step itself.
    pub fn eval(&self, t: f64) -> [f64; N] {
        let x = (t - self.t0) / (self.t1 - self.t0);
        let x1 = 1.0 - x;
        let r = &self.r;
        std::array::from_fn(|i| {
            let mut acc = r[7][i] * x;
            for (j, row) in r[1..7].iter().rev().enumerate() {
                acc = (acc + row[i]) * if j % 2 == 0 { x1 } else { x };
            }
            r[0][i] + acc
        })
    }
}

/// y + h sum_j a_j k_j over the stages given.
#[inline]
fn combine<const N: usize>(y: &[f64; N], h: f64, a: &[f64], k: &[[f64; N]]) -> [f64; N] {
    let mut out = *y;
    for (c, kj) in a.iter().zip(k) {
        if *c != 0.0 {
            let hc = h * c;
            for i in 0..N {
                out[i] += hc * kj[i];
            }
        }
    }
    out
}

/// The stages of one step; k[0] = f(t, y) on entry. Fills k[1..13] (k[12] = f at the end, FSAL)
/// and returns the state at t + h.
fn attempt<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
    k: &mut [[f64; N]; 16],
) -> [f64; N] {
    for s in 1..12 {
        let ys = combine(y, h, A8[s], &k[..s]);
        k[s] = f(t + C8[s] * h, &ys);
    }
    let y1 = combine(y, h, &B8, &k[..12]);
    k[12] = f(t + h, &y1);
    y1
}

/// The error of a step, in units of the tolerance (accept at <= 1): Hairer and Wanner's
/// combination of the order-5 and order-3 estimates, in the max norm.
fn error<const N: usize>(
    y: &[f64; N],
    y1: &[f64; N],
    k: &[[f64; N]; 16],
    h: f64,
    rtol: f64,
    atol: f64,
) -> f64 {
    let (mut e5, mut e3) = (0.0f64, 0.0f64);
    for i in 0..N {
        let sc = atol + rtol * y[i].abs().max(y1[i].abs());
        let (mut a5, mut a3) = (0.0, 0.0);
        for j in 0..13 {
            a5 += E5[j] * k[j][i];
            a3 += E3[j] * k[j][i];
        }
        e5 = e5.max((a5 / sc).abs());
        e3 = e3.max((a3 / sc).abs());
    }
    if e5 == 0.0 && e3 == 0.0 {
        return 0.0;
    }
    h.abs() * e5 * e5 / (e5 * e5 + 0.01 * e3 * e3).sqrt()
}

/// The continuous extension of an accepted step: three more evaluations.
fn dense<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    y1: [f64; N],
    h: f64,
    k: &mut [[f64; N]; 16],
) -> DenseStep8<N> {
    for s in 13..16 {
        let ys = combine(y, h, A8[s], &k[..s]);
        k[s] = f(t + C8[s] * h, &ys);
    }
    let mut r = [[0.0; N]; 8];
    for i in 0..N {
        let dy = y1[i] - y[i];
        r[0][i] = y[i];
        r[1][i] = dy;
        r[2][i] = h * k[0][i] - dy;
        r[3][i] = 2.0 * dy - h * (k[12][i] + k[0][i]);
        for (m, d) in D8.iter().enumerate() {
            r[4 + m][i] = h * (0..16).map(|j| d[j] * k[j][i]).sum::<f64>();
        }
    }
    DenseStep8 {
        t0: t,
        t1: t + h,
        y1,
        r,
    }
}

/// One step of size h from (t, y) with k1 = f(t, y), without error control or dense output:
/// the state at t + h.
pub fn dop853_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> [f64; N] {
    let mut k = [[0.0; N]; 16];
    k[0] = *k1;
    attempt(f, t, y, h, &mut k)
}

/// One step of size h from (t, y) with k1 = f(t, y) and its continuous extension, without
/// error control.
pub fn dop853_dense_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> DenseStep8<N> {
    let mut k = [[0.0; N]; 16];
    k[0] = *k1;
    let y1 = attempt(f, t, y, h, &mut k);
    dense(f, t, y, y1, h, &mut k)
}

/// Adaptive DOP853 from t0 to t1 (t1 > t0), with FSAL; `observe` sees every accepted step with
/// its dense output and stops the integration there by returning true, as in
/// [`super::dopri`].
pub fn dop853<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t1: f64,
    rtol: f64,
    atol: f64,
    observe: &mut impl FnMut(&DenseStep8<N>) -> bool,
) -> Result<[f64; N]> {
    let span = t1 - t0;
    let (mut t, mut y) = (t0, y0);
    let mut k = [[0.0; N]; 16];
    k[0] = f(t, &y);
    let mut h = (span * 1e-3).min(span);
    let mut n_steps = 0usize;
    let mut rejected = false;
    while t < t1 {
        if n_steps > 10_000_000 {
            return Err(too_many_steps(t));
        }
        if t + h > t1 {
            h = t1 - t;
        }
        let y1 = attempt(f, t, &y, h, &mut k);
        let err = error(&y, &y1, &k, h, rtol, atol);
        if !err.is_finite() {
            return Err(non_finite_state(t));
        }
        let fac = if err == 0.0 {
            6.0
        } else {
            (0.9 * err.powf(-0.125)).clamp(0.333, 6.0)
        };
        if err <= 1.0 {
            let mut step = dense(f, t, &y, y1, h, &mut k);
            if t + h >= t1 {
                step.t1 = t1; // land exactly on the end despite rounding in t + h
            }
            let stop = observe(&step);
            t = step.t1;
            y = step.y1;
            k[0] = k[12];
            n_steps += 1;
            if stop {
                return Ok(y);
            }
            // no growth right after a rejection (Hairer and Wanner's rule)
            h *= if rejected { fac.min(1.0) } else { fac };
            rejected = false;
        } else {
            h *= fac.min(1.0);
            rejected = true;
        }
        if h < 1e-14 * span.abs().max(1.0) {
            return Err(step_size_underflow(t));
        }
    }
    Ok(y)
}
