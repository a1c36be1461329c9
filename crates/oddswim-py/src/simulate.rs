//! Gaits and integration beyond the Swimmer's methods: u(t), piecewise-linear controls, and one
//! period of a gait from a given shape.

use crate::args::{fixed, rows, GaitSpec, MethodSpec};
use crate::errors::{interruptible, CoreResult};
use crate::swimmer::PySwimmer;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use oddswim_core::simulate::SteadyCycle;
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub(crate) fn cycle_dict<'py>(py: Python<'py>, c: &SteadyCycle) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("alpha0", c.alpha0.to_vec())?;
    for (k, v) in [
        ("period", c.period),
        ("dx", c.dx),
        ("dy", c.dy),
        ("dtheta", c.dtheta),
        ("displacement", c.displacement),
        ("area", c.area),
        ("work", c.work),
        ("work_u0", c.work_u0),
        ("energy", c.energy),
        ("fixed_point_residual", c.fixed_point_residual),
    ] {
        d.set_item(k, v)?;
    }
    d.set_item("newton_iterations", c.newton_iterations)?;
    d.set_item("method", &c.method)?;
    Ok(d)
}

/// u(t) of a Fourier gait at the times t: shape (len(t), 2).
#[pyfunction]
fn gait_u<'py>(
    py: Python<'py>,
    gait: GaitSpec<'py>,
    t: PyReadonlyArray1<'py, f64>,
) -> CoreResult<Bound<'py, PyArray2<f64>>> {
    let g = gait.build()?;
    let t = t.as_array();
    Ok(Array2::from_shape_fn((t.len(), 2), |(i, j)| g.u(t[i])[j]).into_pyarray(py))
}

/// A piecewise-linear control through (times[i], values[i]).
fn piecewise(
    times: &PyReadonlyArray1<'_, f64>,
    values: &PyReadonlyArray2<'_, f64>,
) -> CoreResult<oddswim_core::gait::PiecewiseLinear> {
    let vals = rows::<2>(values, "control values per time (columns)")?;
    Ok(oddswim_core::gait::PiecewiseLinear::new(
        times.as_array().to_vec(),
        vals,
    )?)
}

/// Integrate under a piecewise-linear control; returns (t, q) like Swimmer.simulate.
#[pyfunction]
#[pyo3(signature = (sw, times, values, t_end, q0, method, t_eval=None))]
#[allow(clippy::too_many_arguments)]
fn simulate_piecewise<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    times: PyReadonlyArray1<'py, f64>,
    values: PyReadonlyArray2<'py, f64>,
    t_end: f64,
    q0: PyReadonlyArray1<'py, f64>,
    method: MethodSpec,
    t_eval: Option<PyReadonlyArray1<'py, f64>>,
) -> CoreResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>)> {
    let (control, m, q0) = (
        piecewise(&times, &values)?,
        method.build()?,
        fixed::<5>("q0", &q0)?,
    );
    let tev = t_eval.map(|t| t.as_array().to_vec());
    let params = sw.inner.params;
    let traj = interruptible(py, move || {
        oddswim_core::simulate::simulate(&params, &control, q0, t_end, m, tev.as_deref())
    })?;
    let q = Array2::from_shape_fn((traj.q.len(), 5), |(i, j)| traj.q[i][j]);
    Ok((traj.t.into_pyarray(py), q.into_pyarray(py)))
}

/// One period of a gait from alpha0 at placement zero: (x, y, theta, alpha_m1, alpha_p1, area).
#[pyfunction]
fn one_period<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    gait: GaitSpec<'py>,
    alpha0: PyReadonlyArray1<'py, f64>,
    method: MethodSpec,
) -> CoreResult<Bound<'py, PyArray1<f64>>> {
    let (g, m, a0) = (
        gait.build()?,
        method.build()?,
        fixed::<2>("alpha0", &alpha0)?,
    );
    let params = sw.inner.params;
    let y = py.detach(move || oddswim_core::simulate::one_period(&params, &g, a0, m))?;
    Ok(y.to_vec().into_pyarray(py))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(gait_u, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_piecewise, m)?)?;
    m.add_function(wrap_pyfunction!(one_period, m)?)?;
    Ok(())
}
