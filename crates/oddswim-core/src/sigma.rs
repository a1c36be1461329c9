//! Sigma = {det L = 0} on the shape torus: bisection, tracing, and the bracket-generation
//! certificate (singular values of the degree-3 and degree-4 families) along it.
//!
//! Near Sigma det L is a small difference of large terms, so every sign test whose f64 value is
//! within a guard band of zero is redone in double-double.

use crate::detl::{det_l_generic, det_l_with_gradient};
use crate::error::{check_finite, check_non_negative, Error, Result};
use crate::params::Params;
use crate::svd::singular_values;
use crate::{Method, Swimmer, DD};
use rayon::prelude::*;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A point refined onto Sigma.
#[derive(Clone, Debug, PartialEq)]
pub struct SigmaPoint {
    pub alpha: [f64; 2],
    /// det L at `alpha`, evaluated in double-double: the residual.
    pub det_l: f64,
    /// |grad det L| at `alpha`, from exact jets.
    pub grad_norm: f64,
}

struct Evaluator {
    p: Params,
    /// Below this |det L| in f64 the sign is taken from double-double.
    guard: f64,
}

impl Evaluator {
    fn new(p: &Params) -> Evaluator {
        // det L carries (k^2 + ko^2)^5 (K-scaling lemma); f64 rounding on the terms of the
        // determinant stays far below 1e-7 of that scale on the whole torus for nu in [0.1, 10].
        let scale = (p.k() * p.k() + p.ko() * p.ko()).powi(5) * p.nu().max(1.0 / p.nu()).powi(6);
        Evaluator {
            p: *p,
            guard: 1e-7 * scale,
        }
    }

    fn value_dd(&self, a: [f64; 2]) -> Result<f64> {
        let d = det_l_generic(
            &self.p.to_scalar::<DD>(),
            &[DD::from_f64(a[0]), DD::from_f64(a[1])],
        )?;
        Ok(d.to_f64())
    }

    /// det L, in f64 unless it is too close to zero for its sign to be trusted.
    fn value(&self, a: [f64; 2]) -> Result<f64> {
        let v = crate::detl::det_l(&self.p, a)?;
        if v.abs() < self.guard {
            self.value_dd(a)
        } else {
            Ok(v)
        }
    }
}

fn lerp(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// Bisection on the segment from `a` to `b`, whose end values must differ in sign. Stops when the
/// bracket is shorter than `tol` (or cannot shrink further in f64).
pub fn bisect(p: &Params, a: [f64; 2], b: [f64; 2], tol: f64) -> Result<SigmaPoint> {
    for (name, v) in [
        ("a[0]", a[0]),
        ("a[1]", a[1]),
        ("b[0]", b[0]),
        ("b[1]", b[1]),
        ("tol", tol),
    ] {
        check_finite(name, v)?;
    }
    check_non_negative("tol", tol)?;
    let ev = Evaluator::new(p);
    let (fa, fb) = (ev.value(a)?, ev.value(b)?);
    if fa == 0.0 {
        return finish(&ev, a);
    }
    if fb == 0.0 {
        return finish(&ev, b);
    }
    if fa.signum() == fb.signum() {
        return Err(Error::Numerical(format!(
            "det L has the same sign at both ends of the segment ({fa:e} at {a:?}, {fb:e} at {b:?}); no Sigma point is bracketed"
        )));
    }
    let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (hi - lo) * len <= tol || mid <= lo || mid >= hi || lerp(a, b, lo) == lerp(a, b, hi) {
            break;
        }
        let fm = ev.value(lerp(a, b, mid))?;
        if fm == 0.0 {
            return finish(&ev, lerp(a, b, mid));
        }
        if fm.signum() == fa.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Of the two final ends, keep the one nearer Sigma.
    let (pl, ph) = (lerp(a, b, lo), lerp(a, b, hi));
    let best = if ev.value_dd(pl)?.abs() <= ev.value_dd(ph)?.abs() {
        pl
    } else {
        ph
    };
    finish(&ev, best)
}

fn finish(ev: &Evaluator, a: [f64; 2]) -> Result<SigmaPoint> {
    let (_, g) = det_l_with_gradient(&ev.p.to_scalar::<f64>(), &a)?;
    Ok(SigmaPoint {
        alpha: a,
        det_l: ev.value_dd(a)?,
        grad_norm: g[0].hypot(g[1]),
    })
}

/// Newton along the exact gradient from `start`, kept within `radius`; `None` if it wanders or stalls.
fn newton(ev: &Evaluator, start: [f64; 2], radius: f64) -> Result<Option<[f64; 2]>> {
    let ps = ev.p.to_scalar::<f64>();
    let mut a = start;
    for _ in 0..12 {
        let (d, g) = det_l_with_gradient(&ps, &a)?;
        let g2 = g[0] * g[0] + g[1] * g[1];
        if g2 == 0.0 || !g2.is_finite() {
            return Ok(None);
        }
        let step = [d * g[0] / g2, d * g[1] / g2];
        a = [a[0] - step[0], a[1] - step[1]];
        if (a[0] - start[0]).hypot(a[1] - start[1]) > radius {
            return Ok(None);
        }
        // Convergence is quadratic: after a step of size s the error is of order s^2 times
        // det L's curvature over its gradient, so a step below 1e-9 leaves it at rounding
        // level, and the evaluation that would only confirm that is saved.
        if step[0].hypot(step[1]) <= 1e-9 * (1.0 + a[0].abs().max(a[1].abs())) {
            return Ok(Some(a));
        }
    }
    Ok(Some(a))
}

/// One traced component of Sigma.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SigmaCurve {
    pub points: Vec<[f64; 2]>,
    pub det_l: Vec<f64>,
    pub grad_norm: Vec<f64>,
    pub sv3: Vec<[f64; 5]>,
    pub sv4: Vec<[f64; 5]>,
    /// Whether the curve closes on the torus (it always does when traced from a periodic grid).
    pub closed: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SigmaTrace {
    pub curves: Vec<SigmaCurve>,
    /// min over Sigma of s5/s1 of the degree-4 family, and where it is attained.
    pub min_rel_sv4: f64,
    pub argmin_sv4: [f64; 2],
    /// max over Sigma of s5/s1 of the degree-3 family (its rank drops on Sigma).
    pub max_rel_sv3: f64,
    /// Points where the degree-4 family loses rank: s5/s1 below `RANK_TOL`.
    pub rank_drops: Vec<[f64; 2]>,
    pub grid: usize,
}

/// Relative singular value below which a family is reported as rank deficient.
pub const RANK_TOL: f64 = 1e-8;

impl SigmaTrace {
    pub fn n_points(&self) -> usize {
        self.curves.iter().map(|c| c.points.len()).sum()
    }
}

fn torus_axis(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| -PI + 2.0 * PI * i as f64 / n as f64)
        .collect()
}

/// Wrap an angle into [-pi, pi).
pub fn wrap(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y >= PI {
        -PI
    } else {
        y
    }
}

/// Crossing nodes of the periodic grid and their links through cells (marching squares).
/// Node ids: horizontal edge (i, j)->(i, j+1) is i*n + j; vertical edge (i, j)->(i+1, j) is n^2 + i*n + j.
fn link_crossings(
    values: &[f64],
    n: usize,
    center_sign: &dyn Fn(usize, usize) -> Result<bool>,
) -> Result<Vec<Vec<usize>>> {
    let pos = |i: usize, j: usize| values[(i % n) * n + (j % n)] > 0.0;
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); 2 * n * n];
    for i in 0..n {
        for j in 0..n {
            let c = [pos(i, j), pos(i, j + 1), pos(i + 1, j + 1), pos(i + 1, j)];
            let bottom = i * n + j;
            let right = n * n + i * n + (j + 1) % n;
            let top = ((i + 1) % n) * n + j;
            let left = n * n + i * n + j;
            let edges = [
                (bottom, c[0] != c[1]),
                (right, c[1] != c[2]),
                (top, c[2] != c[3]),
                (left, c[3] != c[0]),
            ];
            let crossing: Vec<usize> = edges.iter().filter(|e| e.1).map(|e| e.0).collect();
            let mut link = |u: usize, v: usize| {
                adj[u].push(v);
                adj[v].push(u);
            };
            match crossing.len() {
                2 => link(crossing[0], crossing[1]),
                4 => {
                    // Saddle: the centre's sign decides which diagonal corners connect.
                    if center_sign(i, j)? == c[0] {
                        link(bottom, right);
                        link(top, left);
                    } else {
                        link(bottom, left);
                        link(top, right);
                    }
                }
                _ => {}
            }
        }
    }
    Ok(adj)
}

/// Trace Sigma from the sign changes of a `grid` x `grid` det L map of the torus, refine every
/// crossing onto Sigma, join them into closed curves, and certify bracket generation at each point.
/// `progress(done, total)` is called as points are refined.
pub fn trace(
    p: &Params,
    grid: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<SigmaTrace> {
    if !(8..=8192).contains(&grid) {
        return Err(Error::InvalidParameter {
            name: "grid",
            requirement: "between 8 and 8192",
            value: grid.to_string(),
        });
    }
    let ev = Evaluator::new(p);
    let n = grid;
    let axis = torus_axis(n);
    let h = 2.0 * PI / n as f64;
    // Coarse signs, redone in double-double inside the guard band.
    let raw = crate::detl::det_l_grid(p, &axis, &axis)?;
    let flag = crate::cancel::current();
    let values: Vec<f64> = raw
        .par_iter()
        .enumerate()
        .map(|(idx, &v)| {
            flag.check()?;
            if v.abs() < ev.guard {
                ev.value_dd([axis[idx % n], axis[idx / n]])
            } else {
                Ok(v)
            }
        })
        .collect::<Result<_>>()?;
    let largest = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if largest < ev.guard {
        return Err(Error::Numerical(format!(
            "det L vanishes on the whole torus to working precision (max |det L| = {largest:.1e}), so Sigma is not a curve; \
             at nu = 1 (isotropic drag) this is exact: the brackets have rank 3 everywhere and the centroid cannot move"
        )));
    }
    let center = |i: usize, j: usize| -> Result<bool> {
        Ok(ev.value([axis[j] + 0.5 * h, axis[i] + 0.5 * h])? > 0.0)
    };
    let adj = link_crossings(&values, n, &center)?;

    // Walk the cycles of the crossing graph. On the periodic grid every crossing edge lies in two
    // cells and each cell links it once, so every node has degree 2 and every walk closes.
    if let Some(bad) = adj.iter().position(|a| !a.is_empty() && a.len() != 2) {
        return Err(Error::Numerical(format!(
            "crossing {bad} has {} links, expected 2",
            adj[bad].len()
        )));
    }
    let mut seen = vec![false; adj.len()];
    let mut cycles: Vec<Vec<usize>> = Vec::new();
    for start in 0..adj.len() {
        if seen[start] || adj[start].is_empty() {
            continue;
        }
        let mut cyc = vec![start];
        seen[start] = true;
        let (mut prev, mut cur) = (start, adj[start][0]);
        while cur != start {
            seen[cur] = true;
            cyc.push(cur);
            // A pair linked twice (a loop through two cells) has adj = [prev, prev]: take either.
            let next = if adj[cur][0] != prev {
                adj[cur][0]
            } else {
                adj[cur][1]
            };
            (prev, cur) = (cur, next);
        }
        cycles.push(cyc);
    }

    // Refine every crossing (in parallel; each point is independent, so the result does not
    // depend on the thread count) and certify it.
    let total: usize = cycles.iter().map(Vec::len).sum();
    let done = AtomicUsize::new(0);
    let swimmer = Swimmer { params: *p };
    let edge_of = |id: usize| -> ([f64; 2], [f64; 2]) {
        let (vertical, k) = if id >= n * n {
            (true, id - n * n)
        } else {
            (false, id)
        };
        let (i, j) = (k / n, k % n);
        let a = [axis[j], axis[i]];
        let b = if vertical {
            [axis[j], axis[i] + h]
        } else {
            [axis[j] + h, axis[i]]
        };
        (a, b)
    };
    let value_at = |i: usize, j: usize| values[(i % n) * n + (j % n)];
    let refine = |id: usize| -> Result<(SigmaPoint, [f64; 5], [f64; 5])> {
        let (a, b) = edge_of(id);
        let (vertical, k) = if id >= n * n {
            (true, id - n * n)
        } else {
            (false, id)
        };
        let (i, j) = (k / n, k % n);
        let (fa, fb) = (
            value_at(i, j),
            if vertical {
                value_at(i + 1, j)
            } else {
                value_at(i, j + 1)
            },
        );
        let t = (fa / (fa - fb)).clamp(0.0, 1.0);
        let guess = lerp(a, b, t);
        let pt = match newton(&ev, guess, 2.0 * h)? {
            Some(x) => finish(&ev, x)?,
            None => bisect(p, a, b, 0.0)?,
        };
        let wrapped = [wrap(pt.alpha[0]), wrap(pt.alpha[1])];
        let to5 = |v: Vec<f64>| -> [f64; 5] {
            std::array::from_fn(|i| v.get(i).copied().unwrap_or(f64::NAN))
        };
        // The degree-3 family is the first five columns of the degree-4 one: one jet pass.
        let cols = swimmer.bracket_matrix(pt.alpha, 4, Method::Jet)?;
        let sv3 = to5(singular_values(&cols[..5])?);
        let sv4 = to5(singular_values(&cols)?);
        let d = done.fetch_add(1, Ordering::Relaxed) + 1;
        if d.is_multiple_of(64) || d == total {
            progress(d, total);
        }
        Ok((
            SigmaPoint {
                alpha: wrapped,
                ..pt
            },
            sv3,
            sv4,
        ))
    };
    let mut curves = Vec::with_capacity(cycles.len());
    for cyc in &cycles {
        let pts: Vec<_> = cyc
            .par_iter()
            .map(|&id| {
                flag.check()?;
                refine(id)
            })
            .collect::<Result<_>>()?;
        let mut c = SigmaCurve {
            closed: true, // every walk of the degree-2 crossing graph closes
            ..Default::default()
        };
        for (pt, s3, s4) in pts {
            c.points.push(pt.alpha);
            c.det_l.push(pt.det_l);
            c.grad_norm.push(pt.grad_norm);
            c.sv3.push(s3);
            c.sv4.push(s4);
        }
        curves.push(c);
    }
    let (mut min_rel, mut argmin, mut max_rel3) = (f64::INFINITY, [f64::NAN; 2], 0.0f64);
    let mut drops = Vec::new();
    for c in &curves {
        for (k, s4) in c.sv4.iter().enumerate() {
            let r = s4[4] / s4[0];
            if r < min_rel {
                min_rel = r;
                argmin = c.points[k];
            }
            if r < RANK_TOL {
                drops.push(c.points[k]);
            }
            max_rel3 = max_rel3.max(c.sv3[k][4] / c.sv3[k][0]);
        }
    }
    Ok(SigmaTrace {
        curves,
        min_rel_sv4: min_rel,
        argmin_sv4: argmin,
        max_rel_sv3: max_rel3,
        rank_drops: drops,
        grid,
    })
}
