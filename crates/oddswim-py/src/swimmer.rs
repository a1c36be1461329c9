//! The Swimmer class: the model, its fields and brackets, det L, Sigma and time integration.

use crate::args::{
    columns_to_array, fixed, parse_rational, rows, unknown_method, GaitSpec, MethodSpec,
};
use crate::errors::{interruptible, py_failure, short, CoreResult};
use crate::simulate::cycle_dict;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use oddswim_core::{Method, Swimmer as CoreSwimmer};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The odd-elastic three-link swimmer with drag ratio nu, stiffness k and odd modulus ko.
#[pyclass(name = "Swimmer", module = "oddswim._core", frozen)]
pub(crate) struct PySwimmer {
    pub(crate) inner: CoreSwimmer,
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
            other => return Err(unknown_method("\"jet\" or \"fd\"", other)),
        };
        let cols = self.inner.bracket_matrix(alpha, degree, method)?;
        Ok(columns_to_array(&cols).into_pyarray(py))
    }

    fn det_l(&self, alpha: PyReadonlyArray1<'_, f64>) -> CoreResult<f64> {
        Ok(self.inner.det_l(fixed::<2>("alpha", &alpha)?)?)
    }

    /// det L and its exact gradient from order-3 jets.
    fn det_l_gradient<'py>(
        &self,
        py: Python<'py>,
        alpha: PyReadonlyArray1<'py, f64>,
    ) -> CoreResult<(f64, Bound<'py, PyArray1<f64>>)> {
        let a = fixed::<2>("alpha", &alpha)?;
        let (d, g) = oddswim_core::detl::det_l_gradient(&self.inner.params, a)?;
        Ok((d, g.to_vec().into_pyarray(py)))
    }

    /// det L in double-double, returned as its two f64 words (hi, lo).
    fn det_l_dd(&self, alpha: PyReadonlyArray1<'_, f64>) -> CoreResult<(f64, f64)> {
        let d = oddswim_core::detl::det_l_dd(&self.inner.params, fixed::<2>("alpha", &alpha)?)?;
        Ok((d.hi, d.lo))
    }

    #[pyo3(signature = (alpha_m1, alpha_p1, reference=false))]
    fn det_l_grid<'py>(
        &self,
        py: Python<'py>,
        alpha_m1: PyReadonlyArray1<'py, f64>,
        alpha_p1: PyReadonlyArray1<'py, f64>,
        reference: bool,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let am = alpha_m1.as_array().to_vec();
        let ap = alpha_p1.as_array().to_vec();
        let swimmer = self.inner;
        let values = interruptible(py, move || {
            if reference {
                swimmer.det_l_grid_reference(&am, &ap)
            } else {
                swimmer.det_l_grid(&am, &ap)
            }
        })?;
        let shape = (alpha_p1.as_array().len(), alpha_m1.as_array().len());
        let arr = Array2::from_shape_vec(shape, values)
            .map_err(|e| oddswim_core::Error::Numerical(e.to_string()))?;
        Ok(arr.into_pyarray(py))
    }

    /// A point of Sigma by bisection on the segment a -> b; returns (alpha, det_l residual, |grad det L|).
    #[pyo3(signature = (a, b, tol=0.0))]
    fn sigma_point<'py>(
        &self,
        py: Python<'py>,
        a: PyReadonlyArray1<'py, f64>,
        b: PyReadonlyArray1<'py, f64>,
        tol: f64,
    ) -> CoreResult<(Bound<'py, PyArray1<f64>>, f64, f64)> {
        let pt = oddswim_core::sigma::bisect(
            &self.inner.params,
            fixed::<2>("a", &a)?,
            fixed::<2>("b", &b)?,
            tol,
        )?;
        Ok((pt.alpha.to_vec().into_pyarray(py), pt.det_l, pt.grad_norm))
    }

    /// Sigma traced from a grid x grid seeding map; a dict with the curves and the certificate.
    #[pyo3(signature = (grid=256))]
    fn trace_sigma<'py>(&self, py: Python<'py>, grid: usize) -> CoreResult<Bound<'py, PyDict>> {
        let params = self.inner.params;
        let t = interruptible(py, move || {
            oddswim_core::sigma::trace(&params, grid, &|_, _| {})
        })?;
        let out = PyDict::new(py);
        let curves = PyList::empty(py);
        let rows = |v: &[[f64; 5]]| Array2::from_shape_fn((v.len(), 5), |(i, j)| v[i][j]);
        let err = py_failure;
        for c in &t.curves {
            let d = PyDict::new(py);
            let pts = Array2::from_shape_fn((c.points.len(), 2), |(i, j)| c.points[i][j]);
            d.set_item("points", pts.into_pyarray(py)).map_err(err)?;
            d.set_item("det_l", c.det_l.clone().into_pyarray(py))
                .map_err(err)?;
            d.set_item("grad_norm", c.grad_norm.clone().into_pyarray(py))
                .map_err(err)?;
            d.set_item("sv3", rows(&c.sv3).into_pyarray(py))
                .map_err(err)?;
            d.set_item("sv4", rows(&c.sv4).into_pyarray(py))
                .map_err(err)?;
            d.set_item("closed", c.closed).map_err(err)?;
            curves.append(d).map_err(err)?;
        }
        out.set_item("curves", curves).map_err(err)?;
        out.set_item("min_rel_sv4", t.min_rel_sv4).map_err(err)?;
        out.set_item("argmin_sv4", t.argmin_sv4.to_vec())
            .map_err(err)?;
        out.set_item("max_rel_sv3", t.max_rel_sv3).map_err(err)?;
        let drops = Array2::from_shape_fn((t.rank_drops.len(), 2), |(i, j)| t.rank_drops[i][j]);
        out.set_item("rank_drops", drops.into_pyarray(py))
            .map_err(err)?;
        out.set_item("grid", t.grid).map_err(err)?;
        Ok(out)
    }

    /// Integrate the dynamics; returns (t, q) with q of shape (len(t), 5).
    #[pyo3(signature = (gait, t_end, q0, method, t_eval=None))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        gait: GaitSpec<'py>,
        t_end: f64,
        q0: PyReadonlyArray1<'py, f64>,
        method: MethodSpec,
        t_eval: Option<PyReadonlyArray1<'py, f64>>,
    ) -> CoreResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>)> {
        let (gait, m, q0) = (gait.build()?, method.build()?, fixed::<5>("q0", &q0)?);
        let times = t_eval.map(|t| t.as_array().to_vec());
        let params = self.inner.params;
        let traj = interruptible(py, move || {
            oddswim_core::simulate::simulate(&params, &gait, q0, t_end, m, times.as_deref())
        })?;
        let q = Array2::from_shape_fn((traj.q.len(), 5), |(i, j)| traj.q[i][j]);
        Ok((traj.t.into_pyarray(py), q.into_pyarray(py)))
    }

    fn steady_cycle<'py>(
        &self,
        py: Python<'py>,
        gait: GaitSpec<'py>,
        method: MethodSpec,
    ) -> CoreResult<Bound<'py, PyDict>> {
        let (gait, params) = (gait.build()?, self.inner.params);
        let m = method.integrator()?;
        let c = interruptible(py, move || match m {
            None => oddswim_core::periodic::steady_cycle(&params, &gait),
            Some(m) => oddswim_core::simulate::steady_cycle(&params, &gait, m),
        })?;
        cycle_dict(py, &c).map_err(py_failure)
    }

    /// The steady orbit sampled at n + 1 times over one period: rows (t, x, y, theta, alpha_m1, alpha_p1).
    fn steady_orbit<'py>(
        &self,
        py: Python<'py>,
        gait: GaitSpec<'py>,
        method: MethodSpec,
        n: usize,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let (gait, m, params) = (gait.build()?, method.integrator()?, self.inner.params);
        if n == 0 {
            return Err(oddswim_core::Error::InvalidParameter {
                name: "n",
                requirement: "positive",
                value: n.to_string(),
            }
            .into());
        }
        let rows = interruptible(py, move || match m {
            None => oddswim_core::periodic::steady_orbit(&params, &gait, n),
            Some(m) => oddswim_core::simulate::steady_orbit(&params, &gait, m, n),
        })?;
        Ok(Array2::from_shape_fn((rows.len(), 6), |(i, j)| rows[i][j]).into_pyarray(py))
    }

    fn transient<'py>(
        &self,
        py: Python<'py>,
        gait: GaitSpec<'py>,
        cycles: usize,
        method: MethodSpec,
    ) -> CoreResult<Bound<'py, PyDict>> {
        let (gait, m, params) = (gait.build()?, method.build()?, self.inner.params);
        let t = interruptible(py, move || {
            oddswim_core::simulate::transient(&params, &gait, cycles, m)
        })?;
        let d = PyDict::new(py);
        let pl = Array2::from_shape_fn((t.placements.len(), 3), |(i, j)| t.placements[i][j]);
        d.set_item("placements", pl.into_pyarray(py))
            .map_err(py_failure)?;
        d.set_item("shape_error", t.shape_error.clone().into_pyarray(py))
            .map_err(py_failure)?;
        d.set_item("one_time", t.one_time.to_vec())
            .map_err(py_failure)?;
        d.set_item("cycles_to_converge", t.cycles_to_converge)
            .map_err(py_failure)?;
        d.set_item("steady", cycle_dict(py, &t.steady).map_err(py_failure)?)
            .map_err(py_failure)?;
        Ok(d)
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

    /// Singular values at each row (alpha_m1, alpha_p1) of an (m, 2) array: an (m, 5) array.
    #[pyo3(signature = (alphas, degree=3))]
    fn singular_values_many<'py>(
        &self,
        py: Python<'py>,
        alphas: numpy::PyReadonlyArray2<'py, f64>,
        degree: usize,
    ) -> CoreResult<Bound<'py, PyArray2<f64>>> {
        let a = rows::<2>(&alphas, "shape coordinates (columns)")?;
        let sw = &self.inner;
        // About 3 us a shape: a thousand take a few ms, too short for a worker thread.
        let s = if a.len() <= 1024 {
            short(py, move || sw.singular_values_many(&a, degree))?
        } else {
            interruptible(py, move || sw.singular_values_many(&a, degree))?
        };
        let width = s.first().map_or(5, Vec::len);
        Ok(Array2::from_shape_fn((s.len(), width), |(i, j)| s[i][j]).into_pyarray(py))
    }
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

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(det_l_straight_exact, m)?)?;
    m.add_function(wrap_pyfunction!(bracket_column_names, m)?)?;
    m.add_class::<PySwimmer>()?;
    Ok(())
}
