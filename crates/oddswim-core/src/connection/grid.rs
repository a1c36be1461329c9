//! A and D over the torus, in parallel: the sines and cosines once per grid line, then one 3 x 3
//! factorisation and nine solves per point.

use super::local::{connection_trig, finite, ConnectionJet};
use crate::error::{check_finite, Result};
use crate::params::Params;

/// Per point, row-major: `a` holds A (3 x 2, 6 values), `d_a` dA and `curvature` D = dA +
/// [A_1, A_2] (3 values each: x, y, theta).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ConnectionGrid {
    pub a: Vec<f64>,
    pub d_a: Vec<f64>,
    pub curvature: Vec<f64>,
}

impl ConnectionGrid {
    fn push(&mut self, c: &ConnectionJet<f64>) {
        self.a.extend(c.a.iter().flatten());
        let d = c.curvature();
        self.d_a.extend(d.d_a);
        self.curvature.extend(d.total);
    }
    fn concat(rows: Vec<ConnectionGrid>) -> ConnectionGrid {
        let mut out = ConnectionGrid::default();
        for r in rows {
            out.a.extend(r.a);
            out.d_a.extend(r.d_a);
            out.curvature.extend(r.curvature);
        }
        out
    }
}

fn trig_of(name: &'static str, v: f64) -> Result<[f64; 2]> {
    check_finite(name, v)?;
    let (s, c) = v.sin_cos();
    Ok([s, c])
}

/// The grid alpha_p1[j] x alpha_m1[i], j slow (rows are alpha_p1, as in `detl::det_l_grid`).
/// Each row is computed on its own, so the result does not depend on the thread count.
pub fn connection_grid(p: &Params, alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<ConnectionGrid> {
    let ta: Vec<[f64; 2]> = alpha_m1
        .iter()
        .map(|&a| trig_of("alpha_m1", a))
        .collect::<Result<_>>()?;
    let nu = p.nu();
    let rows = crate::cancel::par_map(alpha_p1.len(), |j| {
        crate::cancel::check()?;
        let tb = trig_of("alpha_p1", alpha_p1[j])?;
        let mut row = ConnectionGrid::default();
        for (i, t) in ta.iter().enumerate() {
            let c = finite(connection_trig(&nu, [*t, tb])?, [alpha_m1[i], alpha_p1[j]])?;
            row.push(&c);
        }
        Ok(row)
    })?;
    Ok(ConnectionGrid::concat(rows))
}

/// The same at scattered shapes, in chunks of 256 in parallel.
pub fn connection_points(p: &Params, alphas: &[[f64; 2]]) -> Result<ConnectionGrid> {
    const CHUNK: usize = 256;
    let nu = p.nu();
    let rows = crate::cancel::par_map(alphas.len().div_ceil(CHUNK), |n| {
        crate::cancel::check()?;
        let mut row = ConnectionGrid::default();
        for &alpha in &alphas[n * CHUNK..((n + 1) * CHUNK).min(alphas.len())] {
            row.push(&super::local::connection_f64(nu, alpha)?);
        }
        Ok(row)
    })?;
    Ok(ConnectionGrid::concat(rows))
}
