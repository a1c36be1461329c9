//! Arguments as the Python layer passes them, checked and converted: arrays of fixed length,
//! gaits, integrators and exact rationals (as decimal strings; exact results go back as
//! (numerator, denominator) strings, which Python turns into Fractions).

use crate::errors::{CoreError, CoreResult};
use num_rational::BigRational;
use numpy::ndarray::Array2;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use oddswim_core::error::check_length;
use oddswim_core::gait::Gait;
use oddswim_core::ode::Integrator;
use oddswim_core::ParamsS;
use pyo3::prelude::*;

pub(crate) fn fixed<const N: usize>(
    what: &'static str,
    a: &PyReadonlyArray1<'_, f64>,
) -> CoreResult<[f64; N]> {
    let v = a.as_array();
    check_length(what, v.len(), N)?;
    Ok(std::array::from_fn(|i| v[i]))
}

/// The rows of an (N, C) array as fixed-size arrays, refusing any other column count.
pub(crate) fn rows<const C: usize>(
    a: &PyReadonlyArray2<'_, f64>,
    what: &'static str,
) -> CoreResult<Vec<[f64; C]>> {
    let a = a.as_array();
    check_length(what, a.ncols(), C)?;
    Ok((0..a.nrows())
        .map(|i| std::array::from_fn(|j| a[(i, j)]))
        .collect())
}

pub(crate) fn columns_to_array(cols: &[[f64; 5]]) -> Array2<f64> {
    Array2::from_shape_fn((5, cols.len()), |(i, j)| cols[j][i])
}

pub(crate) fn unknown_method(allowed: &'static str, got: &str) -> CoreError {
    CoreError::Core(oddswim_core::Error::InvalidParameter {
        name: "method",
        requirement: allowed,
        value: format!("{got:?}"),
    })
}

/// A gait as the Python layer passes it: (omega, mean (2,), harmonics (H, 2, 2) flattened).
#[derive(FromPyObject)]
pub(crate) struct GaitSpec<'py>(f64, PyReadonlyArray1<'py, f64>, PyReadonlyArray1<'py, f64>);

impl GaitSpec<'_> {
    pub(crate) fn build(&self) -> CoreResult<Gait> {
        let coeffs = self.2.as_array().to_vec();
        Ok(Gait::from_coefficients(
            self.0,
            fixed::<2>("mean", &self.1)?,
            &coeffs,
        )?)
    }
}

/// An integrator as the Python layer passes it: (method, steps, rtol, atol).
#[derive(FromPyObject)]
pub(crate) struct MethodSpec(String, usize, f64, f64);

impl MethodSpec {
    pub(crate) fn build(&self) -> CoreResult<Integrator> {
        let MethodSpec(method, steps, rtol, atol) = self;
        let m = match method.as_str() {
            "rk4" => Integrator::Rk4 { steps: *steps },
            "dopri" => Integrator::Dopri {
                rtol: *rtol,
                atol: *atol,
            },
            other => return Err(unknown_method("\"dopri\" or \"rk4\"", other)),
        };
        m.validate()?;
        Ok(m)
    }

    /// For the steady-orbit methods: None for Fourier collocation, the one method there that
    /// is not an integrator. The time-stepping arguments are checked either way.
    pub(crate) fn integrator(&self) -> CoreResult<Option<Integrator>> {
        if self.0 == "spectral" {
            MethodSpec("dopri".into(), self.1, self.2, self.3).build()?;
            return Ok(None);
        }
        Ok(Some(self.build()?))
    }
}

pub(crate) fn parse_rational(name: &'static str, s: &str) -> CoreResult<BigRational> {
    s.trim().parse::<BigRational>().map_err(|_| {
        oddswim_core::Error::InvalidParameter {
            name,
            requirement: "a rational number like \"3/5\"",
            value: format!("{s:?}"),
        }
        .into()
    })
}

pub(crate) type Frac = (String, String);

pub(crate) fn frac(q: &BigRational) -> Frac {
    (q.numer().to_string(), q.denom().to_string())
}

pub(crate) fn rational_params(nu: &str, k: &str, ko: &str) -> CoreResult<ParamsS<BigRational>> {
    Ok(ParamsS::rational(
        parse_rational("nu", nu)?,
        parse_rational("k", k)?,
        parse_rational("ko", ko)?,
    )?)
}

/// The inverse W^-1 of the 2 x 2 weight of the control cost, from a (2, 2) array.
pub(crate) fn inverse_weight(w: &PyReadonlyArray2<'_, f64>) -> CoreResult<[[f64; 2]; 2]> {
    let w = w.as_array();
    if w.shape() != [2, 2] {
        // the count first; a (1, 4) or (4, 1) array has it right and its rows wrong
        check_length("W^-1 entries", w.len(), 4)?;
        check_length("W^-1 rows", w.nrows(), 2)?;
    }
    Ok([[w[(0, 0)], w[(0, 1)]], [w[(1, 0)], w[(1, 1)]]])
}
