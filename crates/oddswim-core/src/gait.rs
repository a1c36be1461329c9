//! Gaits: prescribed rest angles u(t) = mean + sum_n (c_n cos(n w t) + s_n sin(n w t)) per joint.

use crate::error::{check_finite, Error, Result};
use std::f64::consts::PI;

#[derive(Clone, Debug, PartialEq)]
pub struct Gait {
    omega: f64,
    mean: [f64; 2],
    /// harmonics[n - 1][joint] = [cos coefficient, sin coefficient] of harmonic n.
    harmonics: Vec<[[f64; 2]; 2]>,
}

impl Gait {
    /// u(t) = mean + sum_n harmonics[n-1][j] . (cos n w t, sin n w t) for joint j.
    pub fn fourier(omega: f64, mean: [f64; 2], harmonics: Vec<[[f64; 2]; 2]>) -> Result<Gait> {
        check_finite("omega", omega)?;
        if omega <= 0.0 || !(2.0 * PI / omega).is_finite() {
            return Err(Error::InvalidParameter {
                name: "omega",
                requirement: "positive, with a finite period 2 pi / omega",
                value: format!("{omega:?}"),
            });
        }
        check_finite("mean", mean[0])?;
        check_finite("mean", mean[1])?;
        for h in &harmonics {
            for v in h.iter().flatten() {
                check_finite("coeffs", *v)?;
            }
        }
        Ok(Gait {
            omega,
            mean,
            harmonics,
        })
    }

    /// The same from coefficients laid out flat, 4 per harmonic: (cos, sin) for alpha_-1, then for
    /// alpha_+1 (index 4 n + 2 j + s), as the Python layer, the CLI and the cost expansions use them.
    pub fn from_coefficients(omega: f64, mean: [f64; 2], coeffs: &[f64]) -> Result<Gait> {
        if !coeffs.len().is_multiple_of(4) {
            return Err(Error::BadLength {
                what: "gait coefficients (4 per harmonic)",
                got: coeffs.len(),
                expected: 4 * (coeffs.len() / 4 + 1),
            });
        }
        let harmonics = coeffs
            .chunks(4)
            .map(|c| [[c[0], c[1]], [c[2], c[3]]])
            .collect();
        Gait::fourier(omega, mean, harmonics)
    }

    /// The single reciprocal input eps sin(w t) d (Table 1: d = (1, -1)).
    pub fn reciprocal(eps: f64, omega: f64, direction: [f64; 2]) -> Result<Gait> {
        check_finite("eps", eps)?;
        check_finite("direction", direction[0])?;
        check_finite("direction", direction[1])?;
        Gait::fourier(
            omega,
            [0.0; 2],
            vec![[[0.0, eps * direction[0]], [0.0, eps * direction[1]]]],
        )
    }

    /// Two phase-shifted inputs eps (sin w t, cos w t).
    pub fn phase_shifted(eps: f64, omega: f64) -> Result<Gait> {
        check_finite("eps", eps)?;
        Gait::fourier(omega, [0.0; 2], vec![[[0.0, eps], [eps, 0.0]]])
    }

    pub fn omega(&self) -> f64 {
        self.omega
    }
    pub fn period(&self) -> f64 {
        2.0 * PI / self.omega
    }
    pub fn mean(&self) -> [f64; 2] {
        self.mean
    }
    pub fn harmonics(&self) -> &[[[f64; 2]; 2]] {
        &self.harmonics
    }

    #[inline]
    pub fn u(&self, t: f64) -> [f64; 2] {
        let mut u = self.mean;
        for (n, h) in self.harmonics.iter().enumerate() {
            let (s, c) = ((n + 1) as f64 * self.omega * t).sin_cos();
            u[0] += h[0][0] * c + h[0][1] * s;
            u[1] += h[1][0] * c + h[1][1] * s;
        }
        u
    }

    /// u(t + T/2) = -u(t): no mean and no even harmonics.
    pub fn is_half_wave_symmetric(&self) -> bool {
        self.mean == [0.0; 2]
            && self
                .harmonics
                .iter()
                .enumerate()
                .all(|(n, h)| n % 2 == 0 || h.iter().flatten().all(|v| *v == 0.0))
    }

    /// The mirror gait -u(t).
    pub fn mirrored(&self) -> Gait {
        Gait {
            omega: self.omega,
            mean: [-self.mean[0], -self.mean[1]],
            harmonics: self
                .harmonics
                .iter()
                .map(|h| [[-h[0][0], -h[0][1]], [-h[1][0], -h[1][1]]])
                .collect(),
        }
    }
}

/// Prescribed rest angles u(t): a periodic gait or any other control.
pub trait Control: Sync {
    fn u(&self, t: f64) -> [f64; 2];
    /// The time scale that sets RK4's steps ("steps per period"): the period of a gait, the
    /// horizon of a finite control.
    fn period(&self) -> f64;
}

impl Control for Gait {
    fn u(&self, t: f64) -> [f64; 2] {
        Gait::u(self, t)
    }
    fn period(&self) -> f64 {
        Gait::period(self)
    }
}

/// A continuous piecewise-linear control through (times[i], values[i]), constant outside.
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseLinear {
    times: Vec<f64>,
    values: Vec<[f64; 2]>,
}

impl PiecewiseLinear {
    pub fn new(times: Vec<f64>, values: Vec<[f64; 2]>) -> Result<PiecewiseLinear> {
        if times.len() < 2 || times.len() != values.len() {
            return Err(Error::BadLength {
                what: "control values (one per time, at least two)",
                got: values.len(),
                expected: times.len().max(2),
            });
        }
        for w in times.windows(2) {
            check_finite("times", w[0])?;
            check_finite("times", w[1])?;
            if w[1] <= w[0] {
                return Err(Error::InvalidParameter {
                    name: "times",
                    requirement: "strictly increasing",
                    value: format!("{} then {}", w[0], w[1]),
                });
            }
        }
        for v in values.iter().flatten() {
            check_finite("values", *v)?;
        }
        Ok(PiecewiseLinear { times, values })
    }
    pub fn times(&self) -> &[f64] {
        &self.times
    }
    pub fn values(&self) -> &[[f64; 2]] {
        &self.values
    }
}

impl Control for PiecewiseLinear {
    fn u(&self, t: f64) -> [f64; 2] {
        let n = self.times.len();
        if t <= self.times[0] {
            return self.values[0];
        }
        if t >= self.times[n - 1] {
            return self.values[n - 1];
        }
        let i = self.times.partition_point(|&x| x <= t) - 1;
        let s = (t - self.times[i]) / (self.times[i + 1] - self.times[i]);
        let (a, b) = (self.values[i], self.values[i + 1]);
        [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]
    }
    fn period(&self) -> f64 {
        self.times[self.times.len() - 1] - self.times[0]
    }
}
