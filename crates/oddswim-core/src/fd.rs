//! Lie brackets by central finite differences: an independent cross-check of the jets.
//!
//! The base fields are evaluated at full configurations q = (x, y, theta, alpha) through
//! Appendix A with theta and an LU solve, so neither the jets nor the equivariance enter.
//! [X, Y](q) = D_{X(q)} Y(q) - D_{Y(q)} X(q), each directional derivative a central stencil of
//! order 2, 4, 6 or 8 along the unit direction, with step `h`. Nested brackets nest stencils, so
//! the rounding error of a degree-d bracket grows like eps / h^(d-1).

use crate::error::{check_finite, Error, Result};
use crate::params::Params;
use crate::resistance::resistance_full;
use nalgebra::{Matrix5, Vector5};

/// Central first-derivative weights at offsets 1..=p/2 (antisymmetric: offset -j has -w_j).
fn stencil(order: usize) -> Result<&'static [f64]> {
    match order {
        2 => Ok(&[1.0 / 2.0]),
        4 => Ok(&[2.0 / 3.0, -1.0 / 12.0]),
        6 => Ok(&[3.0 / 4.0, -3.0 / 20.0, 1.0 / 60.0]),
        8 => Ok(&[4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0]),
        _ => Err(Error::InvalidParameter {
            name: "order",
            requirement: "2, 4, 6 or 8",
            value: order.to_string(),
        }),
    }
}

#[derive(Clone, Debug)]
enum Expr {
    Field(usize),
    Bracket(Box<Expr>, Box<Expr>),
}

struct FdEval {
    nu: f64,
    k: [[f64; 2]; 2],
    weights: &'static [f64],
    h: f64,
}

impl FdEval {
    fn base(&self, q: &Vector5<f64>, i: usize) -> Vector5<f64> {
        let r: Matrix5<f64> = -resistance_full(self.nu, [q[0], q[1], q[2], q[3], q[4]]);
        let b = Vector5::new(0.0, 0.0, 0.0, self.k[0][i], self.k[1][i]);
        // -R is symmetric positive definite at every shape.
        r.cholesky()
            .map(|c| c.solve(&b))
            .unwrap_or(Vector5::from_element(f64::NAN))
    }

    fn eval(&self, e: &Expr, q: &Vector5<f64>) -> Vector5<f64> {
        match e {
            Expr::Field(i) => self.base(q, *i),
            Expr::Bracket(x, y) => {
                let xv = self.eval(x, q);
                let yv = self.eval(y, q);
                self.directional(y, q, &xv) - self.directional(x, q, &yv)
            }
        }
    }

    fn directional(&self, e: &Expr, q: &Vector5<f64>, v: &Vector5<f64>) -> Vector5<f64> {
        let norm = v.norm();
        if norm == 0.0 {
            return Vector5::zeros();
        }
        let dir = v / norm;
        let mut acc = Vector5::zeros();
        for (j, w) in self.weights.iter().enumerate() {
            let s = (j + 1) as f64 * self.h;
            acc += *w * (self.eval(e, &(q + s * dir)) - self.eval(e, &(q - s * dir)));
        }
        acc * (norm / self.h)
    }
}

fn family_exprs(degree: usize) -> Result<Vec<Expr>> {
    let n = crate::brackets::family_size(degree)?;
    let f = |i| Box::new(Expr::Field(i));
    let br = |a: Box<Expr>, b: Box<Expr>| Box::new(Expr::Bracket(a, b));
    let b12 = br(f(0), f(1));
    let b112 = br(f(0), b12.clone());
    let b212 = br(f(1), b12.clone());
    let all = vec![
        *f(0),
        *f(1),
        *b12.clone(),
        *b112.clone(),
        *b212.clone(),
        *br(f(0), b112.clone()),
        *br(f(0), b212.clone()),
        *br(f(1), b112),
        *br(f(1), b212),
    ];
    Ok(all.into_iter().take(n).collect())
}

/// The eight degree-5 brackets of `brackets::DEGREE_FIVE_NAMES`, [f_i, c] for c the degree-4
/// columns in turn and i = 1, 2, at the configuration q, by finite differences (nested five
/// deep: the rounding error grows like eps / step^4, so the step must be large).
pub fn degree_five_fd(p: &Params, q: [f64; 5], order: usize, step: f64) -> Result<Vec<[f64; 5]>> {
    let four = family_exprs(4)?;
    let ev = evaluator(p, &q, order, step)?;
    let qv = Vector5::from(q);
    let mut out = Vec::with_capacity(8);
    for c in &four[5..9] {
        for i in 0..2 {
            let e = Expr::Bracket(Box::new(Expr::Field(i)), Box::new(c.clone()));
            let v = ev.eval(&e, &qv);
            out.push([v[0], v[1], v[2], v[3], v[4]]);
        }
    }
    Ok(out)
}

/// The stencil evaluator at the configuration q, after checking q and the step.
fn evaluator(p: &Params, q: &[f64; 5], order: usize, step: f64) -> Result<FdEval> {
    for (name, v) in ["x", "y", "theta", "alpha_m1", "alpha_p1"].iter().zip(q) {
        check_finite(name, *v)?;
    }
    check_finite("step", step)?;
    if step <= 0.0 || step >= 0.5 {
        return Err(Error::InvalidParameter {
            name: "step",
            requirement: "in (0, 0.5)",
            value: step.to_string(),
        });
    }
    Ok(FdEval {
        nu: p.nu(),
        k: [[p.k(), p.ko()], [-p.ko(), p.k()]],
        weights: stencil(order)?,
        h: step,
    })
}

/// The bracket family at the configuration q (any theta), by finite differences.
pub fn family_fd(
    p: &Params,
    q: [f64; 5],
    degree: usize,
    order: usize,
    step: f64,
) -> Result<Vec<[f64; 5]>> {
    let ev = evaluator(p, &q, order, step)?;
    let qv = Vector5::from(q);
    Ok(family_exprs(degree)?
        .iter()
        .map(|e| {
            let v = ev.eval(e, &qv);
            [v[0], v[1], v[2], v[3], v[4]]
        })
        .collect())
}

/// The step that minimised the error against the jets over a set of shapes (README's table):
/// larger for higher stencil orders, whose truncation error falls faster, and for deeper nesting,
/// whose rounding error grows like eps / h^(degree - 1).
pub fn default_step(order: usize, degree: usize) -> f64 {
    match (order, degree) {
        (2, 2) => 1e-5,
        (2, 3) => 3e-4,
        (2, _) => 1e-3,
        (4, 2) => 1e-3,
        (4, 3) => 3e-3,
        (4, _) => 1e-2,
        (6, _) => 1e-2,
        (_, 2) => 1e-2,
        _ => 3e-2,
    }
}
