//! The bracket structure (Sections 3 and 5, Appendix B): growth vectors, the abnormal basis,
//! the drift brackets, the nilpotent approximation, and Sigma at the reflection-fixed shapes.

use crate::args::{fixed, frac, parse_rational, rational_params, Frac};
use crate::errors::{py_failure, CoreResult};
use crate::swimmer::PySwimmer;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use oddswim_core::structure::{self, PolyField};
use oddswim_core::Scalar;
use pyo3::prelude::*;
use pyo3::types::PyDict;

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
    let free = [a?, b?, c?, d?, e?];
    let det0 = structure::det_at_origin(&free);
    // Ranks of {f1, f2}, with [f1, f2], with the degree-3 pair: the growth vector at y = 0.
    let growth = [2, 3, 5].map(|n| structure::rank_at_origin(&free[..n]));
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
        "growth_at_origin",
        growth.into_pyobject(py).map_err(py_failure)?.into_any(),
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
    let r = |name, s| parse_rational(name, s);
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

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(growth_vector, m)?)?;
    m.add_function(wrap_pyfunction!(abnormal_basis_exact, m)?)?;
    m.add_function(wrap_pyfunction!(drift_brackets, m)?)?;
    m.add_function(wrap_pyfunction!(nilpotent_exact, m)?)?;
    m.add_function(wrap_pyfunction!(fixed_shape_sign_change, m)?)?;
    m.add_function(wrap_pyfunction!(fixed_shape_locate, m)?)?;
    m.add_function(wrap_pyfunction!(degree_five_singular_values, m)?)?;
    Ok(())
}
