//! Rigorous enclosures of the bracket family's 5 x 5 minors over a box of the torus, at one nu
//! or over a slab of nu: the generic jets, fields, brackets and determinants evaluated on
//! Taylor models ([`crate::taylor_model`]). The search and the checker both use these.

use crate::brackets::{degree_five, family_from_jets};
use crate::centroid::{field_jets_in, Frame};
use crate::error::Result;
use crate::interval::Iv;
use crate::linalg::{det, det_expanded};
use crate::params::ParamsS;
use crate::taylor_model::{Coefficient, Tm};
use num_rational::BigRational;

/// Enclosures of exact rational parameters (from [`ParamsS::rational`], which validates them).
pub fn enclose(p: &ParamsS<BigRational>) -> ParamsS<Iv> {
    ParamsS {
        nu: Iv::from_rational(&p.nu),
        k: Iv::from_rational(&p.k),
        ko: Iv::from_rational(&p.ko),
    }
}

/// The centre of the box x (exact f64) and half-widths rounded up, so that x lies within.
pub fn centre_radius(x: &[Iv; 2]) -> ([f64; 2], [f64; 2]) {
    let [(c0, r0), (c1, r1)] = x.map(|v| midpoint_radius(&v));
    ([c0, c1], [r0, r1])
}

fn midpoint_radius(v: &Iv) -> (f64, f64) {
    let c = v.mid();
    let r = (Iv::point(v.sup()) - Iv::point(c))
        .sup()
        .max((Iv::point(c) - Iv::point(v.inf())).sup());
    (c, r)
}

/// Whether the parameters hold a range of nu (a slab), not one value: wider than the few ulps
/// of a rational's enclosure. On a slab nu is a third variable of the Taylor models: as an
/// interval constant its dependency would swamp the enclosures.
// `!(r <= ..)` is meant: a NaN radius (an unbounded nu) must count as a slab, never a point.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn is_slab(p: &ParamsS<Iv>) -> bool {
    let (c, r) = midpoint_radius(&p.nu);
    !(r <= 8.0 * f64::EPSILON * c.abs())
}

/// Whether nu = 1 lies in the enclosure of nu (a slab, or one nu).
pub fn holds_isotropic(p: &ParamsS<Iv>) -> bool {
    p.nu.inf() <= 1.0 && 1.0 <= p.nu.sup()
}

/// The slab's parameters: nu the hull of the enclosures of its ends.
pub fn enclose_slab(
    lo: &BigRational,
    hi: &BigRational,
    k: &BigRational,
    ko: &BigRational,
) -> ParamsS<Iv> {
    ParamsS {
        nu: Iv::from_rational(lo).hull(Iv::from_rational(hi)),
        k: Iv::from_rational(k),
        ko: Iv::from_rational(ko),
    }
}

/// How the Taylor models round (see [`crate::taylor_model`]). Both are rigorous.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arithmetic {
    /// Float coefficients, with a bound of their rounding swept into the remainder: what the
    /// search uses.
    Fast,
    /// Interval coefficients, every operation rounded outwards by inari: what a check uses by
    /// default, so that the proof does not rest on the fast kind's error analysis.
    Reference,
}

/// The bracket degree a minor needs: 3 for det L's columns, 4 up to column 8, 5 beyond.
pub fn degree_of(columns: &[u8; 5]) -> u8 {
    columns
        .iter()
        .map(|&c| crate::brackets::column_degree(c as usize))
        .fold(3, u8::max)
}

/// A rigorous enclosure, over the box x, of the 5 x 5 minor of the bracket family with these
/// columns (0-4 are det L's, 5-8 the degree-4 brackets in `brackets::COLUMN_NAMES` order, 9-16
/// the degree-5 ones of `brackets::DEGREE_FIVE_NAMES`), with the fields written in `frame`:
/// the generic fields, brackets and determinant evaluated on Taylor models in the offset from
/// the box centre. An evaluation that fails (a singular resistance matrix over the box)
/// encloses nothing: the whole line.
pub fn minor_enclosure(
    p: &ParamsS<Iv>,
    x: &[Iv; 2],
    columns: &[u8; 5],
    arithmetic: Arithmetic,
    frame: Frame,
) -> Iv {
    let degree = degree_of(columns) as usize;
    on_large_stack(|| match arithmetic {
        Arithmetic::Fast => {
            Family::<f64>::over(p, x, degree, frame).map_or(Iv::ENTIRE, |f| f.minor(columns))
        }
        Arithmetic::Reference => {
            Family::<Iv>::over(p, x, degree, frame).map_or(Iv::ENTIRE, |f| f.minor(columns))
        }
    })
}

/// Run f with at least 16 MB of stack: the models over a slab of nu (84 interval coefficients
/// each, held by value in arrays of jets) need more than the 2 MB of a default thread, such
/// as a rayon worker's or a caller's. stacker grows the stack in place when it runs short.
pub fn on_large_stack<T>(f: impl FnOnce() -> T) -> T {
    stacker::maybe_grow(16 << 20, 64 << 20, f)
}

/// The Taylor models' degree over the box x, by its half-width (see [`Family`]): 6, 4 or 3.
pub fn model_degree(x: &[Iv; 2]) -> usize {
    let (_, rad) = centre_radius(x);
    let r = rad[0].max(rad[1]);
    if r > 0.03 {
        6
    } else if r > 0.006 {
        4
    } else {
        3
    }
}

/// The bracket family as Taylor models over a box. Their degree follows the box: the
/// remainder of degree N falls like rad^(N+1), so wide boxes need a higher N to be decided at
/// all, and small ones are decided at a lower N, which costs less (measured on nu = 2: degree
/// 6 decides det L on boxes of half-width 0.05, degree 4 up to 0.03, degree 3 up to 0.01;
/// degree 4 on the level-8 boxes saved a level of refinement near Sigma).
pub enum Family<C> {
    Degree6(Vec<[Tm<C, 2, 6, 28>; 5]>),
    Degree4(Vec<[Tm<C, 2, 4, 15>; 5]>),
    Degree3(Vec<[Tm<C, 2, 3, 10>; 5]>),
    /// Over a slab of nu: models in (alpha_-1, alpha_+1, nu).
    Slab6(Vec<[Tm<C, 3, 6, 84>; 5]>),
    Slab4(Vec<[Tm<C, 3, 4, 35>; 5]>),
    Slab3(Vec<[Tm<C, 3, 3, 20>; 5]>),
}

impl<C: Coefficient> Family<C> {
    /// The family up to `degree` (3, 4 or 5) over the box x (times the slab of nu, if p has
    /// one), in the frame's coordinates.
    pub fn over(p: &ParamsS<Iv>, x: &[Iv; 2], degree: usize, frame: Frame) -> Result<Family<C>> {
        Ok(match (is_slab(p), model_degree(x)) {
            (true, 6) => Family::Slab6(family_models(p, x, degree, frame)?),
            (true, 4) => Family::Slab4(family_models(p, x, degree, frame)?),
            (true, _) => Family::Slab3(family_models(p, x, degree, frame)?),
            (false, 6) => Family::Degree6(family_models(p, x, degree, frame)?),
            (false, 4) => Family::Degree4(family_models(p, x, degree, frame)?),
            (false, _) => Family::Degree3(family_models(p, x, degree, frame)?),
        })
    }

    /// The enclosure of one of its minors (columns out of range give the whole line).
    pub fn minor(&self, columns: &[u8; 5]) -> Iv {
        match self {
            Family::Degree6(f) => minor_of(f, columns),
            Family::Degree4(f) => minor_of(f, columns),
            Family::Degree3(f) => minor_of(f, columns),
            Family::Slab6(f) => minor_of(f, columns),
            Family::Slab4(f) => minor_of(f, columns),
            Family::Slab3(f) => minor_of(f, columns),
        }
    }
}

/// The family as Taylor models of degree N in NV variables (2, or 3 with nu), from jets of
/// the order the bracket degree needs.
fn family_models<C: Coefficient, const NV: usize, const N: usize, const L: usize>(
    p: &ParamsS<Iv>,
    x: &[Iv; 2],
    degree: usize,
    frame: Frame,
) -> Result<Vec<[Tm<C, NV, N, L>; 5]>> {
    let (c, rad) = centre_radius(x);
    let alpha = [Tm::variable(0, c[0], rad[0]), Tm::variable(1, c[1], rad[1])];
    let nu = if NV >= 3 {
        let (m, r) = midpoint_radius(&p.nu);
        Tm::variable(2, m, r)
    } else {
        Tm::constant(p.nu)
    };
    let pm = ParamsS {
        nu,
        k: Tm::constant(p.k),
        ko: Tm::constant(p.ko),
    };
    match degree {
        3 => family_from_jets(
            &field_jets_in::<Tm<C, NV, N, L>, 2, 6>(frame, &pm, &alpha)?,
            3,
        ),
        4 => family_from_jets(
            &field_jets_in::<Tm<C, NV, N, L>, 3, 10>(frame, &pm, &alpha)?,
            4,
        ),
        _ => Ok(values(degree_five(&field_jets_in::<
            Tm<C, NV, N, L>,
            4,
            15,
        >(frame, &pm, &alpha)?)?)),
    }
}

fn minor_of<C: Coefficient, const NV: usize, const N: usize, const L: usize>(
    family: &[[Tm<C, NV, N, L>; 5]],
    columns: &[u8; 5],
) -> Iv {
    match columns
        .iter()
        .map(|&c| family.get(c as usize))
        .collect::<Option<Vec<_>>>()
    {
        Some(cols) => {
            // Elimination divides by pivots, which fails where a pivot's model is not
            // invertible over the box; the expansion never divides. Both are rigorous, so the
            // value lies in their intersection (an empty one would be a bug: claim nothing).
            let a: [[Tm<C, NV, N, L>; 5]; 5] = std::array::from_fn(|r| cols[r].clone());
            let eliminated = det(a.clone()).bound();
            let expanded = det_expanded(&a).bound();
            eliminated.intersect(expanded).unwrap_or(Iv::ENTIRE)
        }
        None => Iv::ENTIRE,
    }
}

/// The columns' values at theta = 0.
pub(super) fn values<S: crate::scalar::Scalar, const ORD: usize, const LEN: usize>(
    cols: Vec<crate::fields::FieldJet<S, ORD, LEN>>,
) -> Vec<[S; 5]> {
    cols.into_iter()
        .map(|f| std::array::from_fn(|c| f[c].c[0].clone()))
        .collect()
}
