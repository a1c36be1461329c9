//! Fourier collocation of the shape equation: N equispaced nodes over the period, Newton's
//! method on the collocation system, and N doubled until the top third of the band is below
//! 1e-13 of the orbit's size.

use crate::error::{Error, Result};
use crate::gait::Gait;
use crate::params::ParamsS;
use crate::simulate::shape_velocity;
use faer::linalg::solvers::Solve;
use faer::Mat;
use nalgebra::Complex;
use std::f64::consts::PI;

pub type C64 = Complex<f64>;

/// The first node count, and the largest (odd, so that the interpolant of degree (N - 1) / 2 is
/// unique). The factorisation costs O(N^3): beyond 129 nodes (a Newton matrix of order 258)
/// time stepping is the faster method, and `steady_cycle` gives way to it.
const FIRST_NODES: usize = 33;
const MAX_NODES: usize = 129;
/// The top third of the band must lie below this fraction of the orbit's size.
const RESOLVED: f64 = 1e-13;
const MAX_ITERATIONS: usize = 40;

/// N equispaced times over one period of a gait.
pub struct Grid {
    pub n: usize,
    omega: f64,
    /// twiddle[k] = exp(-2 pi i k / n).
    twiddle: Vec<C64>,
}

impl Grid {
    pub fn new(n: usize, omega: f64) -> Grid {
        let twiddle = (0..n)
            .map(|k| C64::from_polar(1.0, -2.0 * PI * k as f64 / n as f64))
            .collect();
        Grid { n, omega, twiddle }
    }

    pub fn half(&self) -> usize {
        (self.n - 1) / 2
    }

    pub fn time(&self, j: usize) -> f64 {
        2.0 * PI / self.omega * j as f64 / self.n as f64
    }

    /// Fourier coefficients c_m, m = -M..=M (index m + M), of samples at the nodes. A direct
    /// sum: at most 129 nodes, and the Newton factorisation costs O(N^3) anyway.
    pub fn dft(&self, x: &[C64]) -> Vec<C64> {
        let (n, half) = (self.n, self.half() as i64);
        (-half..=half)
            .map(|m| {
                let s: C64 = (0..n)
                    .map(|j| x[j] * self.twiddle[(m * j as i64).rem_euclid(n as i64) as usize])
                    .sum();
                s / n as f64
            })
            .collect()
    }

    /// Entry (j, k) of the differentiation matrix of trigonometric interpolants at the nodes:
    /// (w / 2) (-1)^(j - k) / sin(pi (j - k) / N) off the diagonal, 0 on it (N odd).
    pub fn derivative(&self, j: usize, k: usize) -> f64 {
        if j == k {
            return 0.0;
        }
        let d = j as i64 - k as i64;
        let sign = if d.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
        0.5 * self.omega * sign / (PI * d as f64 / self.n as f64).sin()
    }
}

/// The value at t of the series with coefficients c (index m + M).
pub fn series_at(c: &[C64], omega: f64, t: f64) -> C64 {
    let half = (c.len() - 1) / 2;
    c.iter()
        .enumerate()
        .map(|(i, cm)| cm * C64::from_polar(1.0, (i as f64 - half as f64) * omega * t))
        .sum()
}

/// The linear response alpha' = S0 (u - alpha), S0 = S(0), sampled at the nodes: the exact
/// steady orbit to first order in the gait's amplitude, and Newton's starting point.
fn linear_response(p: &ParamsS<f64>, gait: &Gait, grid: &Grid) -> Result<Vec<[f64; 2]>> {
    let (_, jac) = shape_velocity(p, [0.0, 0.0], [0.0, 0.0])?;
    let s0 = [[-jac[0][0], -jac[0][1]], [-jac[1][0], -jac[1][1]]];
    // Harmonic n of u is Re(U e^{i n w t}), U = cos coefficient - i sin coefficient.
    let amplitudes: Vec<[C64; 2]> = gait
        .harmonics()
        .iter()
        .enumerate()
        .map(|(n, h)| {
            let u = [C64::new(h[0][0], -h[0][1]), C64::new(h[1][0], -h[1][1])];
            let iw = C64::new(0.0, (n + 1) as f64 * gait.omega());
            // (i n w + S0) a = S0 U, by Cramer's rule on the 2 x 2 complex system.
            let m = [
                [iw + s0[0][0], C64::from(s0[0][1])],
                [C64::from(s0[1][0]), iw + s0[1][1]],
            ];
            let r = [
                s0[0][0] * u[0] + s0[0][1] * u[1],
                s0[1][0] * u[0] + s0[1][1] * u[1],
            ];
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            [
                (r[0] * m[1][1] - m[0][1] * r[1]) / det,
                (m[0][0] * r[1] - m[1][0] * r[0]) / det,
            ]
        })
        .collect();
    Ok((0..grid.n)
        .map(|j| {
            let t = grid.time(j);
            let mut a = gait.mean();
            for (n, amp) in amplitudes.iter().enumerate() {
                let e = C64::from_polar(1.0, (n + 1) as f64 * gait.omega() * t);
                a[0] += (amp[0] * e).re;
                a[1] += (amp[1] * e).re;
            }
            a
        })
        .collect())
}

fn sup_norm(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Newton's method on the collocation equations D alpha - f(alpha, t) = 0, from `start`.
/// The factorisation is reused while it still contracts the steps fast (a chord iteration),
/// and refreshed when it does not. Returns the nodal shapes and the iteration count.
fn collocate(
    p: &ParamsS<f64>,
    gait: &Gait,
    grid: &Grid,
    start: Vec<[f64; 2]>,
) -> Result<(Vec<[f64; 2]>, usize)> {
    let n = grid.n;
    let u: Vec<[f64; 2]> = (0..n).map(|j| gait.u(grid.time(j))).collect();
    let d = Mat::<f64>::from_fn(n, n, |j, k| grid.derivative(j, k));
    let cancel = crate::cancel::current();
    let mut z = start;
    let mut lu = None;
    let mut previous = f64::INFINITY;
    let mut refresh = false;
    for it in 1..=MAX_ITERATIONS {
        cancel.check()?;
        let local: Vec<([f64; 2], [[f64; 2]; 2])> = (0..n)
            .map(|j| shape_velocity(p, z[j], u[j]))
            .collect::<Result<_>>()?;
        let residual = Mat::<f64>::from_fn(2 * n, 1, |r, _| {
            let (j, c) = (r / 2, r % 2);
            let dz: f64 = (0..n).map(|k| d[(j, k)] * z[k][c]).sum();
            dz - local[j].0[c]
        });
        if refresh {
            lu = None;
        }
        let factors = lu.get_or_insert_with(|| {
            Mat::<f64>::from_fn(2 * n, 2 * n, |r, s| {
                let (j, c, k, e) = (r / 2, r % 2, s / 2, s % 2);
                let diagonal = if c == e { d[(j, k)] } else { 0.0 };
                if j == k {
                    diagonal - local[j].1[c][e]
                } else {
                    diagonal
                }
            })
            .partial_piv_lu()
        });
        let step = factors.solve(&residual);
        for j in 0..n {
            for c in 0..2 {
                z[j][c] -= step[(2 * j + c, 0)];
            }
        }
        let size = sup_norm((0..2 * n).map(|r| step[(r, 0)]));
        let scale = sup_norm(z.iter().flatten().copied());
        if !size.is_finite() || !scale.is_finite() {
            return Err(Error::Numerical(
                "the Fourier collocation of the steady orbit met a singular or non-finite Newton \
                 system"
                    .into(),
            ));
        }
        // Converged: a step at rounding level, or one that no longer shrinks once tiny.
        if size <= 1e-13 * scale || (size <= 1e-11 * scale && size > 0.5 * previous) {
            return Ok((z, it));
        }
        if size > 10.0 * previous && size > 1e-3 * scale.max(1.0) {
            break; // diverging
        }
        refresh = size > 0.2 * previous;
        previous = size;
    }
    Err(Error::Numerical(format!(
        "the Fourier collocation of the steady orbit did not converge ({n} nodes)"
    )))
}

/// The orbit's Fourier coefficients, per shape component.
fn coefficients(grid: &Grid, z: &[[f64; 2]]) -> [Vec<C64>; 2] {
    std::array::from_fn(|c| grid.dft(&z.iter().map(|a| C64::from(a[c])).collect::<Vec<_>>()))
}

/// The largest coefficient of the top third of the band, over both components.
fn tail(c: &[Vec<C64>; 2]) -> f64 {
    let half = (c[0].len() - 1) / 2;
    let from = 2 * half / 3 + 1;
    sup_norm(
        c.iter()
            .flat_map(|cc| (from..=half).map(move |m| cc[half + m].norm())),
    )
}

/// A resolved orbit at its nodes.
pub struct Resolved {
    pub grid: Grid,
    pub shapes: Vec<[f64; 2]>,
    /// The shapes' Fourier coefficients, per component.
    pub coefficients: [Vec<C64>; 2],
    /// Newton iterations at the finest grid.
    pub iterations: usize,
    pub tail: f64,
}

/// The steady orbit at nodes fine enough to resolve it.
pub fn resolve(p: &ParamsS<f64>, gait: &Gait) -> Result<Resolved> {
    let harmonics = gait.harmonics().len();
    let mut n = FIRST_NODES.max(8 * harmonics + 1) | 1;
    let mut grid = Grid::new(n, gait.omega());
    let mut start = linear_response(p, gait, &grid)?;
    loop {
        let (z, iterations) = collocate(p, gait, &grid, start)?;
        let c = coefficients(&grid, &z);
        let t = tail(&c);
        let scale = sup_norm(z.iter().flatten().copied());
        if t <= RESOLVED * scale {
            return Ok(Resolved {
                grid,
                shapes: z,
                coefficients: c,
                iterations,
                tail: t,
            });
        }
        if 2 * n - 1 > MAX_NODES {
            return Err(Error::Numerical(format!(
                "the steady orbit is not resolved by {n} Fourier nodes (tail {t:.2e} of size \
                 {scale:.2e})"
            )));
        }
        n = 2 * n - 1;
        let finer = Grid::new(n, gait.omega());
        start = (0..n)
            .map(|j| {
                let t = finer.time(j);
                [
                    series_at(&c[0], gait.omega(), t).re,
                    series_at(&c[1], gait.omega(), t).re,
                ]
            })
            .collect();
        grid = finer;
    }
}
