//! oddswim._core: a thin PyO3 layer over oddswim-core. It converts arrays and errors, and holds
//! no mathematics.

use num_rational::BigRational;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use oddswim_core::{Method, Swimmer as CoreSwimmer};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Core errors become ValueError, with the core's message (which names the value).
struct CoreError(oddswim_core::Error);

impl From<CoreError> for PyErr {
    fn from(e: CoreError) -> PyErr {
        PyValueError::new_err(e.0.to_string())
    }
}

impl From<oddswim_core::Error> for CoreError {
    fn from(e: oddswim_core::Error) -> Self {
        CoreError(e)
    }
}

type CoreResult<T> = Result<T, CoreError>;

fn fixed<const N: usize>(
    what: &'static str,
    a: &PyReadonlyArray1<'_, f64>,
) -> CoreResult<[f64; N]> {
    let v = a.as_array();
    if v.len() != N {
        return Err(oddswim_core::Error::BadLength {
            what,
            got: v.len(),
            expected: N,
        }
        .into());
    }
    Ok(std::array::from_fn(|i| v[i]))
}

fn columns_to_array(cols: &[[f64; 5]]) -> Array2<f64> {
    Array2::from_shape_fn((5, cols.len()), |(i, j)| cols[j][i])
}

/// The odd-elastic three-link swimmer with drag ratio nu, stiffness k and odd modulus ko.
#[pyclass(name = "Swimmer", module = "oddswim._core", frozen)]
struct PySwimmer {
    inner: CoreSwimmer,
}

#[pymethods]
impl PySwimmer {
    #[new]
    #[pyo3(signature = (nu=2.0, k=1.0, ko=0.0))]
    fn new(nu: f64, k: f64, ko: f64) -> CoreResult<Self> {
        Ok(PySwimmer {
            inner: CoreSwimmer::new(nu, k, ko)?,
        })
    }

    #[getter]
    fn nu(&self) -> f64 {
        self.inner.params.nu()
    }
    #[getter]
    fn k(&self) -> f64 {
        self.inner.params.k()
    }
    #[getter]
    fn ko(&self) -> f64 {
        self.inner.params.ko()
    }

    fn __repr__(&self) -> String {
        let p = self.inner.params;
        format!("Swimmer(nu={}, k={}, ko={})", p.nu(), p.k(), p.ko())
    }

    fn resistance<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let r = self.inner.resistance(fixed::<5>("q", &q)?)?;
        Ok(Array2::from_shape_fn((5, 5), |(i, j)| r[(i, j)]).into_pyarray(py))
    }

    #[pyo3(signature = (q, n=4))]
    fn resistance_quadrature<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
        n: usize,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let q = fixed::<5>("q", &q)?;
        if !(1..=64).contains(&n) {
            return Err(oddswim_core::Error::InvalidParameter {
                name: "n",
                requirement: "between 1 and 64",
                value: n.to_string(),
            }
            .into());
        }
        self.inner.resistance(q)?; // validates q
        let r = oddswim_core::resistance::resistance_quadrature(self.inner.params.nu(), q, n);
        Ok(Array2::from_shape_fn((5, 5), |(i, j)| r[(i, j)]).into_pyarray(py))
    }

    fn control_fields<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let f = self.inner.control_fields(fixed::<5>("q", &q)?)?;
        Ok(Array2::from_shape_fn((5, 2), |(i, j)| f[j][i]).into_pyarray(py))
    }

    fn drift<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> CoreResult<Bound<'py, PyArray1<f64>>> {
        let f0 = self.inner.drift(fixed::<5>("q", &q)?)?;
        Ok(f0.as_slice().to_vec().into_pyarray(py))
    }

    #[pyo3(signature = (alpha, degree=3, method="jet", order=8, step=None))]
    fn bracket_matrix<'py>(
        &self,
        py: Python<'py>,
        alpha: PyReadonlyArray1<'py, f64>,
        degree: usize,
        method: &str,
        order: usize,
        step: Option<f64>,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let alpha = fixed::<2>("alpha", &alpha)?;
        let method = match method {
            "jet" => Method::Jet,
            "fd" => Method::FiniteDifference {
                order,
                step: step.unwrap_or_else(|| oddswim_core::fd::default_step(order, degree)),
            },
            other => {
                return Err(oddswim_core::Error::InvalidParameter {
                    name: "method",
                    requirement: "\"jet\" or \"fd\"",
                    value: format!("{other:?}"),
                }
                .into())
            }
        };
        let cols = self.inner.bracket_matrix(alpha, degree, method)?;
        Ok(columns_to_array(&cols).into_pyarray(py))
    }

    fn det_l(&self, alpha: PyReadonlyArray1<'_, f64>) -> CoreResult<f64> {
        Ok(self.inner.det_l(fixed::<2>("alpha", &alpha)?)?)
    }

    /// det L in double-double, returned as its two f64 words (hi, lo).
    fn det_l_dd(&self, alpha: PyReadonlyArray1<'_, f64>) -> CoreResult<(f64, f64)> {
        let d = oddswim_core::detl::det_l_dd(&self.inner.params, fixed::<2>("alpha", &alpha)?)?;
        Ok((d.hi, d.lo))
    }

    fn det_l_grid<'py>(
        &self,
        py: Python<'py>,
        alpha_m1: PyReadonlyArray1<'py, f64>,
        alpha_p1: PyReadonlyArray1<'py, f64>,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let am = alpha_m1.as_array().to_vec();
        let ap = alpha_p1.as_array().to_vec();
        let swimmer = self.inner;
        let values = py.detach(move || swimmer.det_l_grid(&am, &ap))?;
        let shape = (alpha_p1.as_array().len(), alpha_m1.as_array().len());
        let arr = Array2::from_shape_vec(shape, values)
            .map_err(|e| oddswim_core::Error::Numerical(e.to_string()))?;
        Ok(arr.into_pyarray(py))
    }

    #[pyo3(signature = (alpha, degree=3))]
    fn singular_values<'py>(
        &self,
        py: Python<'py>,
        alpha: PyReadonlyArray1<'py, f64>,
        degree: usize,
    ) -> CoreResult<Bound<'py, PyArray1<f64>>> {
        let s = self
            .inner
            .singular_values(fixed::<2>("alpha", &alpha)?, degree)?;
        Ok(s.into_pyarray(py))
    }
}

fn parse_rational(name: &'static str, s: &str) -> CoreResult<BigRational> {
    s.trim().parse::<BigRational>().map_err(|_| {
        oddswim_core::Error::InvalidParameter {
            name,
            requirement: "a rational number like \"3/5\"",
            value: format!("{s:?}"),
        }
        .into()
    })
}

/// Exact det L at the straight shape, as (numerator, denominator) decimal strings.
#[pyfunction]
fn det_l_straight_exact(nu: &str, k: &str, ko: &str) -> CoreResult<(String, String)> {
    let p = oddswim_core::ParamsS::rational(
        parse_rational("nu", nu)?,
        parse_rational("k", k)?,
        parse_rational("ko", ko)?,
    )?;
    let d = oddswim_core::detl::det_l_straight_exact(&p)?;
    Ok((d.numer().to_string(), d.denom().to_string()))
}

#[pyfunction]
fn bracket_column_names() -> Vec<&'static str> {
    oddswim_core::brackets::COLUMN_NAMES.to_vec()
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySwimmer>()?;
    m.add_function(wrap_pyfunction!(det_l_straight_exact, m)?)?;
    m.add_function(wrap_pyfunction!(bracket_column_names, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
