//! The local connection, its curvature over the torus, and the nu = 1 rotator.

use crate::args::{fixed, frac, parse_rational, rows, Frac, GaitSpec, MethodSpec};
use crate::errors::{interruptible, CoreResult};
use crate::swimmer::PySwimmer;
use num_rational::BigRational;
use numpy::ndarray::{Array1, Array2, Array3, Array4};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArray3, PyArray4, PyReadonlyArray1, PyReadonlyArray2,
};
use oddswim_core::connection::{self, ConnectionGrid};
use oddswim_core::Scalar;
use pyo3::prelude::*;

type Maps<'py> = (
    Bound<'py, PyArray4<f64>>,
    Bound<'py, PyArray3<f64>>,
    Bound<'py, PyArray3<f64>>,
);

fn maps<'py>(
    py: Python<'py>,
    g: ConnectionGrid,
    (n1, n2): (usize, usize),
) -> CoreResult<Maps<'py>> {
    let bad = |e: numpy::ndarray::ShapeError| oddswim_core::Error::Numerical(e.to_string());
    let a = Array4::from_shape_vec((n1, n2, 3, 2), g.a).map_err(bad)?;
    let d_a = Array3::from_shape_vec((n1, n2, 3), g.d_a).map_err(bad)?;
    let d = Array3::from_shape_vec((n1, n2, 3), g.curvature).map_err(bad)?;
    Ok((a.into_pyarray(py), d_a.into_pyarray(py), d.into_pyarray(py)))
}

/// A, dA and D on the grid alpha_p1 x alpha_m1: shapes (n_p1, n_m1, 3, 2), (n_p1, n_m1, 3) twice.
#[pyfunction]
fn connection_grid<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    alpha_m1: PyReadonlyArray1<'py, f64>,
    alpha_p1: PyReadonlyArray1<'py, f64>,
) -> CoreResult<Maps<'py>> {
    let (am, ap) = (alpha_m1.as_array().to_vec(), alpha_p1.as_array().to_vec());
    let params = sw.inner.params;
    let shape = (ap.len(), am.len());
    let g = interruptible(py, move || connection::connection_grid(&params, &am, &ap))?;
    maps(py, g, shape)
}

/// The same at scattered shapes (n, 2): shapes (1, n, 3, 2), (1, n, 3) twice.
#[pyfunction]
fn connection_points<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    alphas: PyReadonlyArray2<'py, f64>,
) -> CoreResult<Maps<'py>> {
    let pts = rows::<2>(&alphas, "alpha")?;
    let params = sw.inner.params;
    let n = pts.len();
    let g = interruptible(py, move || connection::connection_points(&params, &pts))?;
    maps(py, g, (1, n))
}

/// A sine and cosine pair (s, c) with s^2 + c^2 = 1 exactly.
fn unit(name: &'static str, s: &str, c: &str) -> CoreResult<[BigRational; 2]> {
    let (s, c) = (parse_rational(name, s)?, parse_rational(name, c)?);
    if s.clone() * s.clone() + c.clone() * c.clone() != <BigRational as Scalar>::one() {
        return Err(oddswim_core::Error::InvalidParameter {
            name,
            requirement: "a sine and cosine with sin^2 + cos^2 = 1 exactly",
            value: format!("({s}, {c})"),
        }
        .into());
    }
    Ok([s, c])
}

/// Exact A (3 x 2), dA and D at a shape with rational sines and cosines, and the centroid
/// frame's translation rows (2 x 2).
#[pyfunction]
fn connection_exact(
    nu: &str,
    trig_m1: (String, String),
    trig_p1: (String, String),
) -> CoreResult<(Vec<Vec<Frac>>, Vec<Vec<Frac>>, Vec<Vec<Frac>>)> {
    let nu = parse_rational("nu", nu)?;
    if nu <= <BigRational as Scalar>::zero() {
        return Err(oddswim_core::Error::InvalidParameter {
            name: "nu",
            requirement: "positive",
            value: nu.to_string(),
        }
        .into());
    }
    let trig = [
        unit("trig_m1", &trig_m1.0, &trig_m1.1)?,
        unit("trig_p1", &trig_p1.0, &trig_p1.1)?,
    ];
    let c = connection::connection_trig(&nu, trig.clone())?;
    let d = c.curvature();
    let cen = connection::centroid_connection(&c, &trig);
    let table = |m: &[[BigRational; 2]]| m.iter().map(|r| r.iter().map(frac).collect()).collect();
    let curv = [d.d_a, d.bracket, d.total]
        .iter()
        .map(|r| r.iter().map(frac).collect())
        .collect();
    Ok((table(&c.a), curv, table(&cen)))
}

/// The reduced model theta' = A_theta alpha', with the shape equation: (t, y) with rows
/// (theta, alpha_m1, alpha_p1).
#[pyfunction]
#[pyo3(signature = (sw, gait, t_end, y0, method, t_eval=None))]
fn rotator<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    gait: GaitSpec<'py>,
    t_end: f64,
    y0: PyReadonlyArray1<'py, f64>,
    method: MethodSpec,
    t_eval: Option<PyReadonlyArray1<'py, f64>>,
) -> CoreResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>)> {
    let (gait, m, y0) = (gait.build()?, method.build()?, fixed::<3>("y0", &y0)?);
    let times = t_eval.map(|t| t.as_array().to_vec());
    let params = sw.inner.params;
    let traj = interruptible(py, move || {
        connection::rotator(&params, &gait, y0, t_end, m, times.as_deref())
    })?;
    let y = Array2::from_shape_fn((traj.y.len(), 3), |(i, j)| traj.y[i][j]);
    Ok((Array1::from(traj.t).into_pyarray(py), y.into_pyarray(py)))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(connection_grid, m)?)?;
    m.add_function(wrap_pyfunction!(connection_points, m)?)?;
    m.add_function(wrap_pyfunction!(connection_exact, m)?)?;
    m.add_function(wrap_pyfunction!(rotator, m)?)?;
    Ok(())
}
