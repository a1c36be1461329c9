//! The f64 façade used by the bindings and the CLI: one validated parameter set, and the
//! quantities of the paper at configurations q = (x, y, theta, alpha_-1, alpha_+1).

use crate::brackets;
use crate::error::{check_finite, Error, Result};
use crate::fields::local_fields;
use crate::params::Params;
use crate::resistance::{resistance_full, rotation_t};
use nalgebra::{Matrix5, Vector5};

/// How the brackets are differentiated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Exact Taylor jets in the shape (default).
    Jet,
    /// Central finite differences of the given order (2, 4, 6, 8) and step.
    FiniteDifference { order: usize, step: f64 },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Swimmer {
    pub params: Params,
}

fn check_q(q: &[f64; 5]) -> Result<()> {
    for (name, v) in ["x", "y", "theta", "alpha_m1", "alpha_p1"].iter().zip(q) {
        check_finite(name, *v)?;
    }
    Ok(())
}

fn check_alpha(alpha: &[f64; 2]) -> Result<()> {
    check_finite("alpha_m1", alpha[0])?;
    check_finite("alpha_p1", alpha[1])?;
    Ok(())
}

/// Bracket columns out of f64's range: a non-finite entry, or a column lost to underflow.
/// The families scale like powers of (k^2 + ko^2) and 1/nu, so extreme parameters reach either
/// end. A small column is not by itself a loss: at nu = 1, [f1,f2] is exactly zero. A degree-d
/// bracket is a sum of products of d fields' jets, so its natural size is |f|^d, |f| the larger
/// of f1 and f2; a column below 2^52 times the smallest normal number is underflow only where
/// that natural size is too (or for f1, f2 themselves).
pub fn check_columns(cols: &[[f64; 5]], params: &Params) -> Result<()> {
    let tiny = f64::MIN_POSITIVE / f64::EPSILON;
    let largest = |c: &[f64; 5]| {
        c.iter().fold(
            0.0f64,
            |m, v| if v.is_nan() { f64::NAN } else { m.max(v.abs()) },
        )
    };
    let field_size = cols.iter().take(2).map(largest).fold(0.0f64, f64::max);
    for (i, c) in cols.iter().enumerate() {
        let m = largest(c);
        let natural_underflows =
            i < 2 || f64::from(brackets::column_degree(i)) * field_size.log2() < tiny.log2();
        if !m.is_finite() || (m < tiny && natural_underflows) {
            return Err(Error::OutOfRange(format!(
                "the bracket column {} ({}) is outside the range of f64 for nu = {:?}, k = {:?}, ko = {:?}: \
                 its largest entry is {m:e}; bracket columns scale like powers of (k^2 + ko^2) and 1/nu, \
                 so keep these parameters within a few decades of 1",
                i + 1,
                crate::brackets::COLUMN_NAMES.get(i).copied().unwrap_or("?"),
                params.nu(),
                params.k(),
                params.ko()
            )));
        }
    }
    Ok(())
}

impl Swimmer {
    pub fn new(nu: f64, k: f64, ko: f64) -> Result<Swimmer> {
        Ok(Swimmer {
            params: Params::new(nu, k, ko)?,
        })
    }

    /// Appendix A's R(q): symmetric, negative definite.
    pub fn resistance(&self, q: [f64; 5]) -> Result<Matrix5<f64>> {
        check_q(&q)?;
        Ok(resistance_full(self.params.nu(), q))
    }

    /// (f1, f2) at q, physical sign: f = (-R)^{-1} B K = T(theta) g(alpha).
    pub fn control_fields(&self, q: [f64; 5]) -> Result<[Vector5<f64>; 2]> {
        check_q(&q)?;
        let g = local_fields(&self.params.to_scalar::<f64>(), &[q[3], q[4]])?;
        check_columns(&g, &self.params)?;
        let t = rotation_t(q[2]);
        Ok(g.map(|gi| t * Vector5::from(gi)))
    }

    /// The drift f0 = -(alpha_-1 f1 + alpha_+1 f2): the odd law puts it in the span of the controls.
    pub fn drift(&self, q: [f64; 5]) -> Result<Vector5<f64>> {
        let [f1, f2] = self.control_fields(q)?;
        let f0 = -(q[3] * f1 + q[4] * f2);
        if f0.iter().any(|v| !v.is_finite()) {
            return Err(Error::OutOfRange(format!(
                "the drift -(alpha_m1 f1 + alpha_p1 f2) overflows f64 at alpha = ({:?}, {:?}) for ko = {:?}",
                q[3],
                q[4],
                self.params.ko()
            )));
        }
        Ok(f0)
    }

    /// The bracket family at the shape alpha (theta = 0), as columns.
    pub fn bracket_matrix(
        &self,
        alpha: [f64; 2],
        degree: usize,
        method: Method,
    ) -> Result<Vec<[f64; 5]>> {
        check_alpha(&alpha)?;
        let cols = match method {
            // The f64 kernel; `brackets::family` is its reference (the kernel's tests).
            Method::Jet => {
                let n = brackets::family_size(degree)?;
                let p = crate::field_kernel::KernelParams::of(&self.params.to_scalar::<f64>());
                Ok(crate::family_kernel::family(&p, alpha)[..n].to_vec())
            }
            Method::FiniteDifference { order, step } => crate::fd::family_fd(
                &self.params,
                [0.0, 0.0, 0.0, alpha[0], alpha[1]],
                degree,
                order,
                step,
            ),
        }?;
        check_columns(&cols, &self.params)?;
        Ok(cols)
    }

    pub fn det_l(&self, alpha: [f64; 2]) -> Result<f64> {
        crate::detl::det_l(&self.params, alpha)
    }

    pub fn det_l_grid(&self, alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<Vec<f64>> {
        crate::detl::det_l_grid(&self.params, alpha_m1, alpha_p1)
    }

    /// [`Swimmer::det_l_grid`] by the generic code, point by point (the kernel's reference).
    pub fn det_l_grid_reference(&self, alpha_m1: &[f64], alpha_p1: &[f64]) -> Result<Vec<f64>> {
        crate::detl::det_l_grid_reference(&self.params, alpha_m1, alpha_p1)
    }

    /// Singular values, largest first, of the degree-3 (5 columns) or degree-4 (9 columns) family.
    pub fn singular_values(&self, alpha: [f64; 2], degree: usize) -> Result<Vec<f64>> {
        if degree != 3 && degree != 4 {
            return Err(Error::InvalidParameter {
                name: "degree",
                requirement: "3 or 4",
                value: degree.to_string(),
            });
        }
        let cols = self.bracket_matrix(alpha, degree, Method::Jet)?;
        crate::svd::singular_values(&cols)
    }

    /// [`Swimmer::singular_values`] at many shapes, in parallel; row n is shape n's, whatever the
    /// thread count (each shape is computed on its own).
    pub fn singular_values_many(
        &self,
        alphas: &[[f64; 2]],
        degree: usize,
    ) -> Result<Vec<Vec<f64>>> {
        crate::cancel::par_map(alphas.len(), |n| self.singular_values(alphas[n], degree))
    }
}
