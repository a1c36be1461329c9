//! Steering and optimal strokes: multiple-shooting segments with their derivatives, and the
//! normal extremals of the sub-Riemannian problem.

use crate::args::{fixed, inverse_weight, rows, MethodSpec};
use crate::errors::{interruptible, CoreResult};
use crate::swimmer::PySwimmer;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use oddswim_core::ode::Integrator;
use oddswim_core::steer;
use oddswim_core::Params;
use pyo3::prelude::*;

/// State rows (N, 5) and control rows (M, 2).
#[allow(clippy::type_complexity)]
fn node_rows(
    q: &PyReadonlyArray2<'_, f64>,
    u: &PyReadonlyArray2<'_, f64>,
) -> CoreResult<(Vec<[f64; 5]>, Vec<[f64; 2]>)> {
    Ok((rows(q, "columns of q")?, rows(u, "columns of u")?))
}

/// Every shooting segment of the grid (q, u) by `seg` (an order of [`steer::segment`]), on a
/// worker thread.
/// One shooting segment: its end alone ([`steer::segment_end`]), or with derivatives of either
/// order ([`steer::segment`], [`steer::segment_with_hessians`]).
type SegmentFn<R> =
    fn(&Params, [f64; 5], [f64; 2], [f64; 2], f64, Integrator) -> oddswim_core::Result<R>;

fn shooting_grid<R: Send + 'static>(
    py: Python<'_>,
    sw: &PySwimmer,
    q: &PyReadonlyArray2<'_, f64>,
    u: &PyReadonlyArray2<'_, f64>,
    h: f64,
    method: MethodSpec,
    seg: SegmentFn<R>,
) -> CoreResult<Vec<R>> {
    let (qs, us) = node_rows(q, u)?;
    let (m, params) = (method.build()?, sw.inner.params);
    interruptible(py, move || {
        steer::on_grid(&qs, &us, |q0, ua, ub| seg(&params, q0, ua, ub, h, m))
    })
}

/// End states (N, 5) and Jacobians (N, 5, 9) as arrays.
fn segment_arrays<'py>(
    py: Python<'py>,
    segs: &[&steer::Segment],
) -> (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray3<f64>>) {
    let ends = Array2::from_shape_fn((segs.len(), 5), |(k, i)| segs[k].0[i]);
    let jac = Array3::from_shape_fn((segs.len(), 5, 9), |(k, i, v)| segs[k].1[i][v]);
    (ends.into_pyarray(py), jac.into_pyarray(py))
}

/// Every shooting segment of a grid: (end states (N, 5), Jacobians (N, 5, 9) in (q_k, u_k, u_k+1)),
/// or (ends, None) without ``jacobian``, from [`steer::segment_end`] at a fraction of the cost.
#[pyfunction]
#[pyo3(signature = (sw, q, u, h, method, jacobian=true))]
#[allow(clippy::type_complexity)]
fn steer_segments<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    q: PyReadonlyArray2<'py, f64>,
    u: PyReadonlyArray2<'py, f64>,
    h: f64,
    method: MethodSpec,
    jacobian: bool,
) -> CoreResult<(Bound<'py, PyArray2<f64>>, Option<Bound<'py, PyArray3<f64>>>)> {
    if !jacobian {
        let out = shooting_grid(py, sw, &q, &u, h, method, steer::segment_end)?;
        let ends = Array2::from_shape_fn((out.len(), 5), |(k, i)| out[k][i]);
        return Ok((ends.into_pyarray(py), None));
    }
    let out = shooting_grid(py, sw, &q, &u, h, method, steer::segment)?;
    let (ends, jac) = segment_arrays(py, &out.iter().collect::<Vec<_>>());
    Ok((ends, Some(jac)))
}

/// [`steer_segments`] with the Hessians (N, 5, 9, 9) of each end state in (q_k, u_k, u_k+1).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn steer_segments_hessians<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    q: PyReadonlyArray2<'py, f64>,
    u: PyReadonlyArray2<'py, f64>,
    h: f64,
    method: MethodSpec,
) -> CoreResult<(
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray3<f64>>,
    Bound<'py, numpy::PyArray4<f64>>,
)> {
    let out = shooting_grid(py, sw, &q, &u, h, method, steer::segment_with_hessians)?;
    let (ends, jac) = segment_arrays(py, &out.iter().map(|s| &s.0).collect::<Vec<_>>());
    let hess = numpy::ndarray::Array4::from_shape_fn((out.len(), 5, 9, 9), |(k, i, v, w)| {
        out[k].1[i][v][w]
    });
    Ok((ends, jac, hess.into_pyarray(py)))
}

/// The normal extremal from every row (q, p) of y (N, 10) over h: (ends (N, 10), transition
/// matrices (N, 10, 10)), or (ends, None) without ``jacobian``.
#[pyfunction]
#[pyo3(signature = (sw, y, h, winv, method, jacobian=true))]
#[allow(clippy::type_complexity)]
fn extremal_flows<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    y: PyReadonlyArray2<'py, f64>,
    h: f64,
    winv: PyReadonlyArray2<'py, f64>,
    method: MethodSpec,
    jacobian: bool,
) -> CoreResult<(Bound<'py, PyArray2<f64>>, Option<Bound<'py, PyArray3<f64>>>)> {
    let ys = rows::<10>(&y, "columns of y (q and p)")?;
    let (winv, m, params) = (inverse_weight(&winv)?, method.build()?, sw.inner.params);
    if !jacobian {
        let out = interruptible(py, move || {
            oddswim_core::steer::extremal_ends(&params, &ys, h, winv, m)
        })?;
        let ends = Array2::from_shape_fn((out.len(), 10), |(k, i)| out[k][i]);
        return Ok((ends.into_pyarray(py), None));
    }
    let out = interruptible(py, move || {
        oddswim_core::steer::extremal_flows(&params, &ys, h, winv, m)
    })?;
    let ends = Array2::from_shape_fn((out.len(), 10), |(k, i)| out[k].0[i]);
    let phi = Array3::from_shape_fn((out.len(), 10, 10), |(k, i, j)| out[k].1[i][j]);
    Ok((ends.into_pyarray(py), Some(phi.into_pyarray(py))))
}

/// The normal extremal from (q0, p0): (q(t_end), p(t_end)).
#[pyfunction]
fn extremal<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    q0: PyReadonlyArray1<'py, f64>,
    p0: PyReadonlyArray1<'py, f64>,
    t_end: f64,
    winv: PyReadonlyArray2<'py, f64>,
    method: MethodSpec,
) -> CoreResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let (q0, p0) = (fixed::<5>("q0", &q0)?, fixed::<5>("p0", &p0)?);
    let winv = inverse_weight(&winv)?;
    let (m, params) = (method.build()?, sw.inner.params);
    let (q, p) = interruptible(py, move || {
        oddswim_core::steer::extremal(&params, q0, p0, t_end, winv, m)
    })?;
    Ok((q.to_vec().into_pyarray(py), p.to_vec().into_pyarray(py)))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(steer_segments, m)?)?;
    m.add_function(wrap_pyfunction!(steer_segments_hessians, m)?)?;
    m.add_function(wrap_pyfunction!(extremal_flows, m)?)?;
    m.add_function(wrap_pyfunction!(extremal, m)?)?;
    Ok(())
}
