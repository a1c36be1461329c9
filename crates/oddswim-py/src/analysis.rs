//! Structure and cost (Sections 3, 5, 6 and Appendix B): conversions only. Exact results come
//! back as (numerator, denominator) decimal strings, which Python turns into Fractions.

use crate::{
    fixed, parse_rational, py_failure, CoreError, CoreResult, GaitSpec, MethodSpec, PySwimmer,
};
use num_rational::BigRational;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use oddswim_core::ode::Integrator;
use oddswim_core::steer;
use oddswim_core::structure::{self, PolyField};
use oddswim_core::{cost, Params, ParamsS, Scalar};
use pyo3::prelude::*;
use pyo3::types::PyDict;

type Frac = (String, String);

fn frac(q: &BigRational) -> Frac {
    (q.numer().to_string(), q.denom().to_string())
}

fn rational_params(nu: &str, k: &str, ko: &str) -> CoreResult<ParamsS<BigRational>> {
    Ok(ParamsS::rational(
        parse_rational("nu", nu)?,
        parse_rational("k", k)?,
        parse_rational("ko", ko)?,
    )?)
}

/// Non-zero terms of a polynomial field: (component 1..5, exponents of y1..y5, coefficient).
fn terms(f: &PolyField) -> Vec<(usize, [u8; 5], Frac)> {
    let mut out = vec![];
    for (j, comp) in f.iter().enumerate() {
        for (m, e) in structure::Poly::EXPONENTS.iter().enumerate() {
            if !Scalar::is_zero(&comp.c[m]) {
                out.push((j + 1, *e, frac(&comp.c[m])));
            }
        }
    }
    out
}

/// Growth vector at a shape: (ranks of the 2-, 3-, 5- and 9-column families, their singular values).
#[pyfunction]
fn growth_vector(
    sw: &PySwimmer,
    alpha: PyReadonlyArray1<'_, f64>,
    rel_tol: f64,
) -> CoreResult<([usize; 4], Vec<Vec<f64>>)> {
    let g = structure::growth_vector(&sw.inner.params, fixed::<2>("alpha", &alpha)?, rel_tol)?;
    Ok((g.ranks, g.singular_values.to_vec()))
}

/// The exact annihilator of span{f1, f2, [f1,f2]} at q_e: two rows of five fractions.
#[pyfunction]
fn abnormal_basis_exact(nu: &str, k: &str, ko: &str) -> CoreResult<Vec<Vec<Frac>>> {
    let b = structure::abnormal_basis_exact(&rational_params(nu, k, ko)?)?;
    Ok(b.iter().map(|row| row.iter().map(frac).collect()).collect())
}

/// [f0, f1] and [f0, f2] at a shape, as the columns of a (5, 2) array.
#[pyfunction]
fn drift_brackets<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    alpha: PyReadonlyArray1<'py, f64>,
) -> CoreResult<Bound<'py, PyArray2<f64>>> {
    let a = fixed::<2>("alpha", &alpha)?;
    sw.inner.det_l(a)?; // validates alpha
    let b = structure::drift_brackets(&sw.inner.params.to_scalar::<f64>(), &a)?;
    Ok(Array2::from_shape_fn((5, 2), |(i, j)| b[j][i]).into_pyarray(py))
}

/// The nilpotent approximation at q_e, exactly, with the brackets of the given words.
#[pyfunction]
fn nilpotent_exact<'py>(
    py: Python<'py>,
    nu: &str,
    k: &str,
    ko: &str,
    words: Vec<Vec<usize>>,
) -> CoreResult<Bound<'py, PyDict>> {
    let p = rational_params(nu, k, ko)?;
    let n = py.detach(|| structure::nilpotent(&p))?;
    let brackets = words
        .iter()
        .map(|w| structure::word_bracket(&n.hat, w).map(|f| terms(&f)))
        .collect::<oddswim_core::Result<Vec<_>>>()?;
    let free = [vec![1], vec![2], vec![1, 2], vec![1, 1, 2], vec![2, 1, 2]]
        .map(|w| structure::word_bracket(&n.hat, &w));
    let [a, b, c, d, e] = free;
    let det0 = structure::det_at_origin(&[a?, b?, c?, d?, e?]);
    let out = PyDict::new(py);
    let l: Vec<Vec<Frac>> = n.l.iter().map(|r| r.iter().map(frac).collect()).collect();
    let set = |key: &str, v: Bound<'py, PyAny>| out.set_item(key, v).map_err(py_failure);
    set("L", l.into_pyobject(py).map_err(py_failure)?.into_any())?;
    for (key, fields) in [("adapted", &n.adapted), ("hat", &n.hat)] {
        let t: Vec<_> = fields.iter().map(terms).collect();
        set(key, t.into_pyobject(py).map_err(py_failure)?.into_any())?;
    }
    set(
        "brackets",
        brackets.into_pyobject(py).map_err(py_failure)?.into_any(),
    )?;
    set(
        "det_at_origin",
        frac(&det0)
            .into_pyobject(py)
            .map_err(py_failure)?
            .into_any(),
    )?;
    Ok(out)
}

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

/// A proved sign change of det L at a reflection-fixed shape (multiples of pi) between nu_lo and
/// nu_hi: None, or the enclosures ((lo, hi) at nu_lo, (lo, hi) at nu_hi).
#[pyfunction]
fn fixed_shape_sign_change(
    nu_lo: &str,
    nu_hi: &str,
    k: &str,
    ko: &str,
    shape: [u8; 2],
) -> CoreResult<Option<((f64, f64), (f64, f64))>> {
    let r = |name, s| crate::parse_rational(name, s);
    let found = oddswim_core::reflection::sign_change(
        &r("nu_lo", nu_lo)?,
        &r("nu_hi", nu_hi)?,
        &r("k", k)?,
        &r("ko", ko)?,
        shape,
    )?;
    Ok(found.map(|c| {
        (
            (c.at_lo.inf(), c.at_lo.sup()),
            (c.at_hi.inf(), c.at_hi.sup()),
        )
    }))
}

/// nu in [lo, hi] where det L at a fixed shape changes sign, by bisection in double-double.
#[pyfunction]
fn fixed_shape_locate(k: f64, ko: f64, shape: [u8; 2], lo: f64, hi: f64) -> CoreResult<f64> {
    Ok(oddswim_core::reflection::locate(k, ko, shape, lo, hi)?)
}

/// Singular values of the degree-4 family and of the family with the degree-5 brackets.
#[pyfunction]
fn degree_five_singular_values<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    alpha: PyReadonlyArray1<'_, f64>,
) -> CoreResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let [s4, s5] = oddswim_core::reflection::degree_five_singular_values(
        &sw.inner.params,
        fixed::<2>("alpha", &alpha)?,
    )?;
    Ok((s4.into_pyarray(py), s5.into_pyarray(py)))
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
    let f = crate::interruptible(py, move || {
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
    let traj = crate::interruptible(py, move || {
        oddswim_core::simulate::simulate(&params, &control, q0, t_end, m, tev.as_deref())
    })?;
    let q = Array2::from_shape_fn((traj.q.len(), 5), |(i, j)| traj.q[i][j]);
    Ok((traj.t.into_pyarray(py), q.into_pyarray(py)))
}

/// The rows of an (N, C) array as fixed-size arrays, refusing any other column count.
pub(crate) fn rows<const C: usize>(
    a: &PyReadonlyArray2<'_, f64>,
    what: &'static str,
) -> CoreResult<Vec<[f64; C]>> {
    let a = a.as_array();
    if a.ncols() != C {
        return Err(oddswim_core::Error::BadLength {
            what,
            got: a.ncols(),
            expected: C,
        }
        .into());
    }
    Ok((0..a.nrows())
        .map(|i| std::array::from_fn(|j| a[(i, j)]))
        .collect())
}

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
/// One shooting segment of either derivative order: [`steer::segment`] or [`steer::segment2`].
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
    crate::interruptible(py, move || {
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

/// Every shooting segment of a grid: (end states (N, 5), Jacobians (N, 5, 9) in (q_k, u_k, u_k+1)).
#[pyfunction]
fn steer_segments<'py>(
    py: Python<'py>,
    sw: &PySwimmer,
    q: PyReadonlyArray2<'py, f64>,
    u: PyReadonlyArray2<'py, f64>,
    h: f64,
    method: MethodSpec,
) -> CoreResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray3<f64>>)> {
    let out = shooting_grid(py, sw, &q, &u, h, method, steer::segment)?;
    Ok(segment_arrays(py, &out.iter().collect::<Vec<_>>()))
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
    let out = shooting_grid(py, sw, &q, &u, h, method, steer::segment2)?;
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
    let (winv, m, params) = (winv2(&winv)?, method.build()?, sw.inner.params);
    if !jacobian {
        let out = crate::interruptible(py, move || {
            oddswim_core::steer::extremal_ends(&params, &ys, h, winv, m)
        })?;
        let ends = Array2::from_shape_fn((out.len(), 10), |(k, i)| out[k][i]);
        return Ok((ends.into_pyarray(py), None));
    }
    let out = crate::interruptible(py, move || {
        oddswim_core::steer::extremal_flows(&params, &ys, h, winv, m)
    })?;
    let ends = Array2::from_shape_fn((out.len(), 10), |(k, i)| out[k].0[i]);
    let phi = Array3::from_shape_fn((out.len(), 10, 10), |(k, i, j)| out[k].1[i][j]);
    Ok((ends.into_pyarray(py), Some(phi.into_pyarray(py))))
}

/// A 2 x 2 weight inverse.
fn winv2(w: &PyReadonlyArray2<'_, f64>) -> CoreResult<[[f64; 2]; 2]> {
    let w = w.as_array();
    if w.shape() != [2, 2] {
        return Err(oddswim_core::Error::BadLength {
            what: "W^-1 entries",
            got: w.len(),
            expected: 4,
        }
        .into());
    }
    Ok([[w[(0, 0)], w[(0, 1)]], [w[(1, 0)], w[(1, 1)]]])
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
    let winv = winv2(&winv)?;
    let (m, params) = (method.build()?, sw.inner.params);
    let (q, p) = crate::interruptible(py, move || {
        oddswim_core::steer::extremal(&params, q0, p0, t_end, winv, m)
    })?;
    Ok((q.to_vec().into_pyarray(py), p.to_vec().into_pyarray(py)))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate_piecewise, m)?)?;
    m.add_function(wrap_pyfunction!(steer_segments, m)?)?;
    m.add_function(wrap_pyfunction!(extremal, m)?)?;
    m.add_function(wrap_pyfunction!(steer_segments_hessians, m)?)?;
    m.add_function(wrap_pyfunction!(extremal_flows, m)?)?;
    m.add_function(wrap_pyfunction!(growth_vector, m)?)?;
    m.add_function(wrap_pyfunction!(abnormal_basis_exact, m)?)?;
    m.add_function(wrap_pyfunction!(drift_brackets, m)?)?;
    m.add_function(wrap_pyfunction!(nilpotent_exact, m)?)?;
    m.add_function(wrap_pyfunction!(phi, m)?)?;
    m.add_function(wrap_pyfunction!(phi_exact, m)?)?;
    m.add_function(wrap_pyfunction!(reconstruction_curvature, m)?)?;
    m.add_function(wrap_pyfunction!(curvature_exact, m)?)?;
    m.add_function(wrap_pyfunction!(period_forms, m)?)?;
    m.add_function(wrap_pyfunction!(one_period, m)?)?;
    m.add_function(wrap_pyfunction!(fixed_shape_sign_change, m)?)?;
    m.add_function(wrap_pyfunction!(fixed_shape_locate, m)?)?;
    m.add_function(wrap_pyfunction!(degree_five_singular_values, m)?)?;
    Ok(())
}
