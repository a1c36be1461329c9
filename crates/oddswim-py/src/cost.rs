//! Cost and displacement (Section 6): Phi, the reconstruction curvature, and the one-period
//! map's expansion in the gait coefficients.

use crate::args::{fixed, frac, rational_params, Frac, MethodSpec};
use crate::errors::{interruptible, py_failure, CoreError, CoreResult};
use crate::swimmer::PySwimmer;
use num_rational::BigRational;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyReadonlyArray1};
use oddswim_core::{cost, Scalar};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Phi(alpha) in f64.
#[pyfunction]
fn phi(sw: &PySwimmer, alpha: PyReadonlyArray1<'_, f64>) -> CoreResult<f64> {
    Ok(cost::phi_f64(
        &sw.inner.params,
        fixed::<2>("alpha", &alpha)?,
    )?)
}

/// Phi at the straight shape, exactly.
#[pyfunction]
fn phi_exact(nu: &str, k: &str, ko: &str) -> CoreResult<Frac> {
    let zero = <BigRational as Scalar>::zero();
    Ok(frac(&cost::phi(
        &rational_params(nu, k, ko)?,
        &[zero.clone(), zero],
    )?))
}

/// The reconstruction curvature at a shape: dict of d_a, bracket, total, each (x, y, theta).
#[pyfunction]
fn reconstruction_curvature<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    alpha: PyReadonlyArray1<'py, f64>,
) -> CoreResult<Bound<'py, PyDict>> {
    let a = fixed::<2>("alpha", &alpha)?;
    sw.inner.det_l(a)?; // validates alpha
    let c = cost::reconstruction_curvature(&sw.inner.params.to_scalar::<f64>(), &a)?;
    let d = PyDict::new(py);
    for (k, v) in [("d_a", c.d_a), ("bracket", c.bracket), ("total", c.total)] {
        d.set_item(k, v.to_vec()).map_err(py_failure)?;
    }
    Ok(d)
}

/// The reconstruction curvature at the straight shape, exactly.
#[pyfunction]
fn curvature_exact(nu: &str, k: &str, ko: &str) -> CoreResult<Vec<Vec<Frac>>> {
    let zero = <BigRational as Scalar>::zero();
    let c = cost::reconstruction_curvature(&rational_params(nu, k, ko)?, &[zero.clone(), zero])?;
    Ok([c.d_a, c.bracket, c.total]
        .iter()
        .map(|v| v.iter().map(frac).collect())
        .collect())
}

/// The one-period map's expansion in the gait coefficients about `base` (zeros: c = 0): a dict
/// with n, order, period, steady and components
/// {name: (value, linear (n,), quadratic (n, n) or None, cubic (n, n, n) or None)}.
#[pyfunction]
#[pyo3(signature = (sw, omega, base, order, steady, method, guess=None))]
#[allow(clippy::too_many_arguments)]
fn period_forms<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    omega: f64,
    base: PyReadonlyArray1<'py, f64>,
    order: usize,
    steady: bool,
    method: MethodSpec,
    guess: Option<[f64; 2]>,
) -> CoreResult<Bound<'py, PyDict>> {
    let (m, params) = (method.build()?, sw.inner.params);
    let base = base.as_array().to_vec();
    let f = interruptible(py, move || {
        cost::period_forms_at(&params, omega, &base, order, steady, m, guess)
    })?;
    let n = f.n;
    let d = PyDict::new(py);
    let comps = PyDict::new(py);
    let shape_err = |e: numpy::ndarray::ShapeError| {
        CoreError::Core(oddswim_core::Error::Numerical(e.to_string()))
    };
    for (name, form) in cost::COMPONENTS.iter().zip(&f.components) {
        let quadratic = if f.order >= 2 {
            let q = Array2::from_shape_vec((n, n), form.quadratic.clone()).map_err(shape_err)?;
            Some(q.into_pyarray(py))
        } else {
            None
        };
        let cubic = if form.cubic.is_empty() {
            None
        } else {
            let t = Array3::from_shape_vec((n, n, n), form.cubic.clone()).map_err(shape_err)?;
            Some(t.into_pyarray(py))
        };
        let entry = (
            form.value,
            form.linear.clone().into_pyarray(py),
            quadratic,
            cubic,
        );
        comps.set_item(*name, entry).map_err(py_failure)?;
    }
    d.set_item("components", comps).map_err(py_failure)?;
    d.set_item("n", n).map_err(py_failure)?;
    d.set_item("order", f.order).map_err(py_failure)?;
    d.set_item("period", f.period).map_err(py_failure)?;
    d.set_item("steady", f.steady).map_err(py_failure)?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(phi, m)?)?;
    m.add_function(wrap_pyfunction!(phi_exact, m)?)?;
    m.add_function(wrap_pyfunction!(reconstruction_curvature, m)?)?;
    m.add_function(wrap_pyfunction!(curvature_exact, m)?)?;
    m.add_function(wrap_pyfunction!(period_forms, m)?)?;
    Ok(())
}
