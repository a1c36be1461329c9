//! The structure of the distribution D = span{f1, f2} (Sections 3 and 5, Appendix B):
//! the growth vector at any shape, the abnormal covectors at the straight shape, the brackets
//! of the drift with the controls, and the nilpotent approximation at q_e in exact rationals.

use crate::brackets::{bracket, family};
use crate::error::{Error, Result};
use crate::fields::{field_jets, field_jets_of};
use crate::jet::Jet;
use crate::linalg::{det, SmallLu};
use crate::params::{Params, ParamsS};
use crate::scalar::Scalar;
use num_rational::BigRational;

/// Ranks of the flags D (2 columns), D + [D, D] (3), the degree-3 family (5) and the degree-4
/// family (9), each with the singular values that decide it.
#[derive(Clone, Debug, PartialEq)]
pub struct Growth {
    pub ranks: [usize; 4],
    pub singular_values: [Vec<f64>; 4],
}

/// The growth vector at the shape `alpha` (theta plays no role: every field is equivariant).
/// A singular value counts when it exceeds `rel_tol` times the largest one of its family.
pub fn growth_vector(p: &Params, alpha: [f64; 2], rel_tol: f64) -> Result<Growth> {
    crate::error::check_finite("alpha_m1", alpha[0])?;
    crate::error::check_finite("alpha_p1", alpha[1])?;
    if !(rel_tol > 0.0 && rel_tol < 1.0) {
        return Err(Error::InvalidParameter {
            name: "rel_tol",
            requirement: "in (0, 1)",
            value: rel_tol.to_string(),
        });
    }
    let cols = family(&p.to_scalar::<f64>(), &alpha, 4)?;
    crate::model::check_columns(&cols, p)?;
    let mut sv: [Vec<f64>; 4] = Default::default();
    let mut ranks = [0; 4];
    for (i, n) in [2, 3, 5, 9].into_iter().enumerate() {
        let s = crate::svd::singular_values(&cols[..n])?;
        let top = s.first().copied().unwrap_or(0.0);
        ranks[i] = s.iter().filter(|&&v| v > rel_tol * top).count();
        sv[i] = s;
    }
    Ok(Growth {
        ranks,
        singular_values: sv,
    })
}

/// The annihilator of the flag span{f1, f2, [f1,f2]} at q_e, exactly: two covectors
/// (p1, ..., p5), normalised as the paper's v1 = (p4, p5) = (0, 1) and v2 = (1, 0).
pub fn abnormal_basis_exact(p: &ParamsS<BigRational>) -> Result<[[BigRational; 5]; 2]> {
    let zero = <BigRational as Scalar>::zero();
    let one = <BigRational as Scalar>::one();
    let cols = family(p, &[zero.clone(), zero.clone()], 2)?;
    // p^T C = 0 with (p4, p5) fixed: C_top^T (p1, p2, p3) = -C_bot^T (p4, p5).
    let top_t: [[BigRational; 3]; 3] =
        std::array::from_fn(|j| std::array::from_fn(|i| cols[j][i].clone()));
    let lu = SmallLu::new(top_t).map_err(|_| {
        Error::Numerical("the flag at q_e does not fix (p1, p2, p3) from (p4, p5)".into())
    })?;
    let solve = |p4: &BigRational, p5: &BigRational| -> [BigRational; 5] {
        let rhs: [BigRational; 3] = std::array::from_fn(|j| {
            -(cols[j][3].clone() * p4.clone() + cols[j][4].clone() * p5.clone())
        });
        let x = lu.solve(&rhs);
        [
            x[0].clone(),
            x[1].clone(),
            x[2].clone(),
            p4.clone(),
            p5.clone(),
        ]
    };
    Ok([solve(&zero, &one), solve(&one, &zero)])
}

/// [f0, f1] and [f0, f2] at the shape `alpha`, with f0 = -(alpha_-1 f1 + alpha_+1 f2), from
/// order-1 jets (Theorem thm:rigidity's Leibniz step: both lie in the flag).
pub fn drift_brackets<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2]) -> Result<[[S; 5]; 2]> {
    let g = field_jets::<S, 1, 3>(p, alpha)?;
    let a = Jet::<S, 2, 1, 3>::variable(0, alpha[0].clone());
    let b = Jet::<S, 2, 1, 3>::variable(1, alpha[1].clone());
    let g0: [Jet<S, 2, 1, 3>; 5] =
        std::array::from_fn(|c| -(a.mul_jet(&g[0][c]) + b.mul_jet(&g[1][c])));
    Ok([0, 1].map(|i| {
        let br = bracket(&g0, &g[i]);
        std::array::from_fn(|c| br[c].c[0].clone())
    }))
}

/// Polynomials in the five adapted coordinates y, exact to degree 3.
pub type Poly = Jet<BigRational, 5, 3, 56>;
/// A polynomial vector field in the adapted coordinates.
pub type PolyField = [Poly; 5];

/// Bracket weights of the adapted coordinates (1, 1, 2, 3, 3).
pub const WEIGHTS: [u8; 5] = [1, 1, 2, 3, 3];

/// The weighted degree of monomial m of [`Poly`].
pub fn weight(m: usize) -> u8 {
    Poly::EXPONENTS[m]
        .iter()
        .zip(WEIGHTS)
        .map(|(&e, w)| e * w)
        .sum()
}

/// [X, Y] = DY X - DX Y for polynomial fields. Fails rather than truncate: the result is exact
/// when deg X + deg Y - 1 stays within the jets' order.
pub fn poly_bracket(x: &PolyField, y: &PolyField) -> Result<PolyField> {
    let deg = |f: &PolyField| f.iter().filter_map(|p| p.max_degree()).max();
    if let (Some(dx), Some(dy)) = (deg(x), deg(y)) {
        if dx + dy > 4 {
            return Err(Error::Numerical(format!(
                "bracket of polynomial fields of degrees {dx} and {dy} exceeds the jets' order 3"
            )));
        }
    }
    Ok(std::array::from_fn(|c| {
        let mut z = Poly::zero();
        for k in 0..5 {
            x[k].mul_add_into(&y[c].deriv(k), &mut z);
            y[k].mul_sub_into(&x[c].deriv(k), &mut z);
        }
        z
    }))
}

/// The nilpotent approximation of {f1, f2} at q_e in the linearly adapted coordinates
/// y = L^{-1} (q - q_e), L = (f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]]) at q_e.
#[derive(Clone, Debug)]
pub struct Nilpotent {
    /// L at q_e, by rows.
    pub l: [[BigRational; 5]; 5],
    /// The fields in adapted coordinates, f~_i(y) = L^{-1} f_i(q_e + L y), to degree 3.
    pub adapted: [PolyField; 2],
    /// Their homogeneous parts of degree -1: component j keeps the monomials of weight w_j - 1.
    pub hat: [PolyField; 2],
}

/// The Taylor polynomials of f1, f2 at q_e + L y, by the same jets as everywhere else: the
/// shape and theta are linear forms in y, and f = T(theta) g(alpha).
pub fn nilpotent(p: &ParamsS<BigRational>) -> Result<Nilpotent> {
    let zero = <BigRational as Scalar>::zero();
    let cols = family(p, &[zero.clone(), zero.clone()], 3)?;
    let l: [[BigRational; 5]; 5] =
        std::array::from_fn(|i| std::array::from_fn(|j| cols[j][i].clone()));
    let lu = SmallLu::new(l.clone()).map_err(|_| Error::InvalidParameter {
        name: "nu",
        requirement: "such that det L != 0 at q_e (nu != 1), for adapted coordinates to exist",
        value: p.nu.to_string(),
    })?;
    let y: [Poly; 5] = std::array::from_fn(|k| Poly::variable(k, zero.clone()));
    let linear = |row: usize| (0..5).fold(Poly::zero(), |acc, k| acc + y[k].scale(&l[row][k]));
    let (theta, a, b) = (linear(2), linear(3), linear(4));
    let g = field_jets_of(p, &a, &b)?;
    let (s, c) = theta.sin_cos()?;
    let adapted = g.map(|gi| {
        let f: PolyField = [
            c.mul_jet(&gi[0]) - s.mul_jet(&gi[1]),
            s.mul_jet(&gi[0]) + c.mul_jet(&gi[1]),
            gi[2].clone(),
            gi[3].clone(),
            gi[4].clone(),
        ];
        let mut out: PolyField = std::array::from_fn(|_| Poly::zero());
        for m in 0..Poly::EXPONENTS.len() {
            let v = lu.solve(&std::array::from_fn(|r| f[r].c[m].clone()));
            for r in 0..5 {
                out[r].c[m] = v[r].clone();
            }
        }
        out
    });
    let hat = adapted.clone().map(|f| {
        let mut h = f;
        for (j, comp) in h.iter_mut().enumerate() {
            for m in 0..comp.c.len() {
                if weight(m) + 1 != WEIGHTS[j] {
                    comp.c[m] = zero.clone();
                }
            }
        }
        h
    });
    Ok(Nilpotent { l, adapted, hat })
}

/// A right-normed bracket word over {1, 2}: [1, 2] is [f1, f2], [1, 1, 2] is [f1, [f1, f2]].
pub fn word_bracket(fields: &[PolyField; 2], word: &[usize]) -> Result<PolyField> {
    match word {
        [] => Err(Error::Numerical("empty bracket word".into())),
        [i] if *i == 1 || *i == 2 => Ok(fields[i - 1].clone()),
        [i, rest @ ..] if *i == 1 || *i == 2 => {
            poly_bracket(&fields[i - 1], &word_bracket(fields, rest)?)
        }
        _ => Err(Error::Numerical(format!(
            "bracket words use the letters 1 and 2, got {word:?}"
        ))),
    }
}

/// det of (X1(0), ..., X5(0)) for five polynomial fields: the rank condition at the origin.
pub fn det_at_origin(cols: &[PolyField; 5]) -> BigRational {
    let rows: [[BigRational; 5]; 5] =
        std::array::from_fn(|i| std::array::from_fn(|r| cols[i][r].c[0].clone()));
    det(rows)
}

/// The exact rank of the values at the origin of these polynomial fields (as vectors of Q^5), by
/// Gaussian elimination over the rationals: every zero test is exact.
pub fn rank_at_origin(cols: &[PolyField]) -> usize {
    let mut rows: Vec<Vec<BigRational>> = cols
        .iter()
        .map(|f| f.iter().map(|c| c.c[0].clone()).collect())
        .collect();
    let (mut rank, width) = (0, 5);
    for col in 0..width {
        let Some(pivot) = (rank..rows.len()).find(|&r| !Scalar::is_zero(&rows[r][col])) else {
            continue;
        };
        rows.swap(rank, pivot);
        for r in rank + 1..rows.len() {
            if !Scalar::is_zero(&rows[r][col]) {
                let f = &rows[r][col] / &rows[rank][col];
                for c in col..width {
                    let d = &f * &rows[rank][c];
                    rows[r][c] -= d;
                }
            }
        }
        rank += 1;
        if rank == rows.len() {
            break;
        }
    }
    rank
}
