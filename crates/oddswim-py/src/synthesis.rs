//! The optimal synthesis: geodesics, Maxwell and conjugate times on the Cartan group, and the
//! first conjugate times of the full model's extremals.

use crate::args::{inverse_weight, rows};
use crate::errors::{interruptible, CoreResult};
use crate::swimmer::PySwimmer;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use oddswim_core::error::check_length;
use oddswim_core::synthesis::cartan::{self, Covector, Stratum};
use oddswim_core::synthesis::exponential;
use oddswim_core::synthesis::maxwell::{self, MaxwellFunction, Outcome};
use pyo3::prelude::*;

/// The geodesic's states (theta, c, x, y, z, v, w) at sorted times: shape (n, 7).
#[pyfunction]
fn cartan_geodesic<'py>(
    py: Python<'py>,
    theta0: f64,
    c0: f64,
    alpha: f64,
    beta: f64,
    times: PyReadonlyArray1<'py, f64>,
) -> CoreResult<Bound<'py, PyArray2<f64>>> {
    let cov = Covector::new(theta0, c0, alpha, beta)?;
    let ts = times.as_array().to_vec();
    let states = interruptible(py, move || cartan::geodesic(&cov, &ts))?;
    Ok(Array2::from_shape_fn((states.len(), 7), |(i, j)| states[i][j]).into_pyarray(py))
}

/// The exponential map at covector rows (theta0, c0, alpha, beta) and one time each: the closed
/// form where it keeps its digits, the flow elsewhere; states (theta, c, x, y, z, v, w), shape
/// (n, 7), and whether each came from the closed form.
#[pyfunction]
fn cartan_exponential<'py>(
    py: Python<'py>,
    covectors: PyReadonlyArray2<'py, f64>,
    times: PyReadonlyArray1<'py, f64>,
) -> CoreResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>)> {
    let (covs, ts) = (covectors.as_array(), times.as_array());
    check_length(
        "columns of covectors (theta0, c0, alpha, beta)",
        covs.ncols(),
        4,
    )?;
    // Contiguous inputs (what the Python layer passes) are read in place.
    let (covs, ts) = (covs.as_standard_layout(), ts.as_standard_layout());
    let (Some(covs), Some(ts)) = (covs.as_slice(), ts.as_slice()) else {
        return Err(not_contiguous());
    };
    let n = ts.len();
    let states = PyArray2::<f64>::zeros(py, [n, 7], false);
    let closed = PyArray1::<bool>::zeros(py, n, false);
    {
        let (mut s, mut c) = (states.readwrite(), closed.readwrite());
        let (Ok(s), Ok(c)) = (s.as_slice_mut(), c.as_slice_mut()) else {
            return Err(not_contiguous());
        };
        interruptible(py, move || exponential::exponential_into(covs, ts, s, c))?;
    }
    Ok((states, closed))
}

/// An array in standard layout, or one just made, is contiguous: this is not reached.
fn not_contiguous() -> crate::errors::CoreError {
    oddswim_core::Error::Numerical("an array in standard layout is not contiguous".into()).into()
}

/// The first Maxwell times of z and V, the first conjugate time (inf where none lies within
/// the horizon) and the horizon, for covector rows (theta0, c0, alpha, beta), in parallel.
#[pyfunction]
#[pyo3(signature = (covectors, t_max=None))]
fn cartan_times<'py>(
    py: Python<'py>,
    covectors: PyReadonlyArray2<'py, f64>,
    t_max: Option<f64>,
) -> CoreResult<[Bound<'py, PyArray1<f64>>; 4]> {
    let covs = rows::<4>(&covectors, "columns of covectors (theta0, c0, alpha, beta)")?
        .into_iter()
        .map(|r| Covector::new(r[0], r[1], r[2], r[3]))
        .collect::<oddswim_core::Result<Vec<_>>>()?;
    let out = interruptible(py, move || maxwell::times_many(&covs, t_max))?;
    let col = |f: &dyn Fn(&maxwell::Times) -> Option<f64>| none_as_inf(py, out.iter().map(f));
    Ok([
        col(&|t| t.maxwell_z),
        col(&|t| t.maxwell_v),
        col(&|t| t.conjugate),
        col(&|t| Some(t.horizon)),
    ])
}

/// Every zero of z and V within the horizon, classified: (t, "z" or "V", "maxwell", "same
/// geodesic" or "apart", the end-point gap or None).
#[pyfunction]
#[pyo3(signature = (theta0, c0, alpha, beta, t_max=None))]
fn cartan_candidates(
    py: Python<'_>,
    theta0: f64,
    c0: f64,
    alpha: f64,
    beta: f64,
    t_max: Option<f64>,
) -> CoreResult<(f64, Vec<(f64, &'static str, &'static str, Option<f64>)>)> {
    let cov = Covector::new(theta0, c0, alpha, beta)?;
    let horizon = t_max.unwrap_or_else(|| cov.default_horizon());
    let found = interruptible(py, move || maxwell::candidates(&cov, horizon, false))?;
    let rows = found
        .into_iter()
        .map(|c| {
            let f = match c.function {
                MaxwellFunction::Z => "z",
                MaxwellFunction::V => "V",
            };
            let (o, gap) = match c.outcome {
                Outcome::Maxwell { gap } => ("maxwell", Some(gap)),
                Outcome::SameGeodesic => ("same geodesic", None),
                Outcome::Apart { gap } => ("apart", Some(gap)),
            };
            (c.t, f, o, gap)
        })
        .collect();
    Ok((horizon, rows))
}

/// Sachkov's stratum ("C1" to "C7") and the elliptic modulus k (C1 and C2 only).
#[pyfunction]
fn cartan_stratum(
    theta0: f64,
    c0: f64,
    alpha: f64,
    beta: f64,
) -> CoreResult<(&'static str, Option<f64>)> {
    let cov = Covector::new(theta0, c0, alpha, beta)?;
    Ok(match cov.stratum(1e-12) {
        Stratum::C1 { k } => ("C1", Some(k)),
        Stratum::C2 { k } => ("C2", Some(k)),
        Stratum::C3 => ("C3", None),
        Stratum::C4 => ("C4", None),
        Stratum::C5 => ("C5", None),
        Stratum::C6 => ("C6", None),
        Stratum::C7 => ("C7", None),
    })
}

/// The first conjugate time, in tau = t / eps, in (tau_min, tau_max] of the normal extremal from
/// the straight shape at rest with the covector p0 = L^-T diag(eps^(1 - w)) P, for each row P of
/// covectors (N, 5) and amplitude eps of eps (N,), in parallel: inf where none lies there.
/// `precision` is "auto" (by each extremal's amplitude), "double" or "double-double".
#[pyfunction]
#[pyo3(signature = (sw, covectors, eps, winv, l, tau_min, tau_max, precision = "auto"))]
#[allow(clippy::too_many_arguments)]
fn full_conjugate_times<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    covectors: PyReadonlyArray2<'py, f64>,
    eps: PyReadonlyArray1<'py, f64>,
    winv: PyReadonlyArray2<'py, f64>,
    l: PyReadonlyArray2<'py, f64>,
    tau_min: f64,
    tau_max: f64,
    precision: &str,
) -> CoreResult<Bound<'py, PyArray1<f64>>> {
    use oddswim_core::jacobi::Precision;
    let precision = match precision {
        "auto" => None,
        "double" => Some(Precision::Double),
        "double-double" => Some(Precision::DoubleDouble),
        other => {
            return Err(oddswim_core::Error::InvalidParameter {
                name: "precision",
                requirement: "one of 'auto', 'double', 'double-double'",
                value: format!("{other:?}"),
            }
            .into())
        }
    };
    let covs = rows::<5>(&covectors, "columns of covectors")?;
    let eps = eps.as_array().to_vec();
    check_length("amplitudes eps (one per covector)", eps.len(), covs.len())?;
    let frame = rows::<5>(&l, "columns of L")?;
    let l: [[f64; 5]; 5] =
        frame
            .try_into()
            .map_err(|f: Vec<[f64; 5]>| oddswim_core::Error::BadLength {
                what: "rows of L",
                got: f.len(),
                expected: 5,
            })?;
    let pairs: Vec<([f64; 5], f64)> = covs.into_iter().zip(eps).collect();
    let (winv, params) = (inverse_weight(&winv)?, sw.inner.params);
    let out = interruptible(py, move || {
        oddswim_core::jacobi::conjugate_times(
            &params,
            &pairs,
            winv,
            &l,
            (tau_min, tau_max),
            precision,
        )
    })?;
    Ok(none_as_inf(py, out.into_iter()))
}

/// Times to a NumPy array, with inf where there is none (within the horizon).
fn none_as_inf<'py>(
    py: Python<'py>,
    times: impl Iterator<Item = Option<f64>>,
) -> Bound<'py, PyArray1<f64>> {
    times
        .map(|t| t.unwrap_or(f64::INFINITY))
        .collect::<Vec<_>>()
        .into_pyarray(py)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(cartan_geodesic, m)?)?;
    m.add_function(wrap_pyfunction!(cartan_times, m)?)?;
    m.add_function(wrap_pyfunction!(cartan_exponential, m)?)?;
    m.add_function(wrap_pyfunction!(cartan_candidates, m)?)?;
    m.add_function(wrap_pyfunction!(cartan_stratum, m)?)?;
    m.add_function(wrap_pyfunction!(full_conjugate_times, m)?)?;
    Ok(())
}
