//! The structure of Sigma = {det L = 0} at one nu, proved box by box (issue 24, item 3).
//!
//! Every box of a dyadic cover of the whole torus gets one of two verdicts:
//! - det L keeps one sign on it: the box misses Sigma;
//! - a partial derivative of det L in the shape keeps one sign on it, so Sigma meets the box in
//!   a smooth curve, a graph over the other coordinate (implicit function theorem), and the
//!   growth vector is (2, 3, 4, 5) at every point of the box where det L vanishes: some minor
//!   of each order excludes 0, a 2 x 2 of (f1, f2), a 3 x 3 of (f1, f2, [f1,f2]), a 4 x 4 of
//!   the degree-3 family and a 5 x 5 of the degree-4 family. det L = 0 caps the degree-3 rank at
//!   4, so the vector is exactly (2, 3, 4, 5).
//!
//! All of these come from one evaluation of the generic fields and brackets on Taylor models
//! over the box, with field jets of order 3: the degree-3 columns are then exact to order 1, so
//! their shape derivatives are there too, and d(det L) = sum_j det(L with column j
//! differentiated). With a [`Symmetry`] the boxes cover a fundamental domain only: both maps
//! send the control system to itself up to constant invertible combinations of f1 and f2, so
//! they map Sigma to itself, multiply det L by a nonzero constant (so a nonvanishing gradient
//! stays nonvanishing) and keep the rank of every degree of the family.

use super::cover::{union_area, Cell};
use super::enclosure::{centre_radius, model_degree, on_large_stack, Arithmetic};
use super::minors::five_subsets;
use super::symmetry::Symmetry;
use crate::brackets::family_jets;
use crate::centroid::{field_jets_in, Frame};
use crate::error::{Error, Result};
use crate::interval::Iv;
use crate::jet::Jet;
use crate::linalg::det_expanded;
use crate::params::ParamsS;
use crate::taylor_model::{Coefficient, Tm};
use num_rational::BigRational;
use num_traits::One;

/// What one box shows.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// det L keeps this sign (+1 or -1) on the box: no point of Sigma.
    Regular(i8),
    /// d(det L)/d alpha_{gradient} keeps one sign, and the growth vector is (2, 3, 4, 5)
    /// wherever det L vanishes on the box.
    Smooth { gradient: u8 },
    /// A partial derivative keeps one sign (Sigma is smooth here), but some order of the growth
    /// vector was not proved.
    SmoothOnly { gradient: u8 },
    /// Neither: at the deepest level, nothing proved.
    Undecided,
}

/// A box and its verdict, with the enclosures that decided it.
#[derive(Clone, Debug)]
pub struct StructureBox {
    pub cell: Cell,
    pub verdict: Verdict,
    pub det_l: Iv,
    pub gradient: [Iv; 2],
}

/// The whole cover.
#[derive(Clone, Debug)]
pub struct Structure {
    pub boxes: Vec<StructureBox>,
    /// Every box is Regular or has a partial derivative of one sign: Sigma is a smooth embedded
    /// curve (det L and its gradient never vanish together).
    pub smooth: bool,
    /// Every box that Sigma may meet has growth (2, 3, 4, 5) proved on it.
    pub growth: bool,
    /// The boxes and their images under `symmetry` cover the torus exactly (area 1, as a
    /// fraction of it).
    pub covered: bool,
    pub symmetry: Symmetry,
}

impl Structure {
    /// The boxes that Sigma may meet (those not Regular).
    pub fn sigma_boxes(&self) -> impl Iterator<Item = &StructureBox> {
        self.boxes
            .iter()
            .filter(|b| !matches!(b.verdict, Verdict::Regular(_)))
    }

    pub fn certified(&self) -> bool {
        self.smooth && self.growth && self.covered
    }
}

/// How deep the cover may go.
#[derive(Clone, Copy, Debug)]
pub struct StructureOptions {
    pub start_level: u8,
    pub max_level: u8,
    pub arithmetic: Arithmetic,
    pub symmetry: Symmetry,
}

impl Default for StructureOptions {
    fn default() -> Self {
        StructureOptions {
            start_level: 5,
            max_level: 12,
            arithmetic: Arithmetic::Fast,
            symmetry: Symmetry::ReflectionAndSwap,
        }
    }
}

/// The enclosures of one box: det L, its two partial derivatives, and whether each order of
/// the growth vector has a minor that excludes 0.
pub struct Evaluation {
    pub det_l: Iv,
    pub gradient: [Iv; 2],
    pub growth: bool,
}

fn excludes_zero(v: &Iv) -> bool {
    !v.contains_zero()
}

/// Whether some k x k minor, rows from the 5 and the given columns (k of them), excludes 0.
fn some_minor<C: Coefficient, const N: usize, const L: usize, const K: usize>(
    m: &[[Tm<C, 2, N, L>; 5]],
    columns: &[usize; K],
) -> bool {
    subsets::<K>(5).into_iter().any(|rows| {
        let a: [[Tm<C, 2, N, L>; K]; K] =
            std::array::from_fn(|r| std::array::from_fn(|c| m[columns[c]][rows[r]].clone()));
        excludes_zero(&det_expanded(&a).bound())
    })
}

/// The k-subsets of 0..n, in lexicographic order.
pub fn subsets<const K: usize>(n: usize) -> Vec<[usize; K]> {
    let mut out = Vec::new();
    let mut s: [usize; K] = std::array::from_fn(|i| i);
    if K > n {
        return out;
    }
    loop {
        out.push(s);
        let Some(i) = (0..K).rev().find(|&i| s[i] < n - K + i) else {
            return out;
        };
        s[i] += 1;
        for j in i + 1..K {
            s[j] = s[j - 1] + 1;
        }
    }
}

/// The enclosures over the box x that `need` asks for.
pub fn evaluate_with<C: Coefficient, const N: usize, const L: usize>(
    p: &ParamsS<Iv>,
    x: &[Iv; 2],
    need: Need,
) -> Result<Evaluation> {
    let (c, rad) = centre_radius(x);
    let alpha = [Tm::variable(0, c[0], rad[0]), Tm::variable(1, c[1], rad[1])];
    let pm = ParamsS {
        nu: Tm::<C, 2, N, L>::constant(p.nu),
        k: Tm::constant(p.k),
        ko: Tm::constant(p.ko),
    };
    let jets = field_jets_in::<Tm<C, 2, N, L>, 3, 10>(Frame::Body, &pm, &alpha)?;
    // Degree-3 columns exact to order 1 (their derivatives), degree-4 ones to order 0.
    let cols = family_jets(&jets, 4)?;
    let value: Vec<[Tm<C, 2, N, L>; 5]> = cols
        .iter()
        .map(|f| std::array::from_fn(|r| f[r].c[0].clone()))
        .collect();
    // det L on order-1 jets of its columns: the value and both partial derivatives at once.
    let l: [[Jet<Tm<C, 2, N, L>, 2, 1, 3>; 5]; 5] = std::array::from_fn(|r| {
        std::array::from_fn(|col| Jet {
            c: std::array::from_fn(|m| cols[col][r].c[m].clone()),
        })
    });
    let d = det_expanded(&l);
    let det_l = d.c[0].bound();
    if excludes_zero(&det_l) && need == Need::OffSigmaNothing {
        // Off Sigma: nothing else is needed.
        return Ok(Evaluation {
            det_l,
            gradient: [Iv::ENTIRE; 2],
            growth: false,
        });
    }
    let gradient = [d.c[1].bound(), d.c[2].bound()];
    if need == Need::Gradient {
        return Ok(Evaluation {
            det_l,
            gradient,
            growth: false,
        });
    }
    let growth = some_minor(&value, &[0, 1])
        && some_minor(&value, &[0, 1, 2])
        && subsets::<4>(5).iter().any(|cs| some_minor(&value, cs))
        && five_subsets().filter(|cs| cs[4] >= 5).any(|cs| {
            let a: [[Tm<C, 2, N, L>; 5]; 5] = std::array::from_fn(|r| {
                std::array::from_fn(|col| value[cs[col] as usize][r].clone())
            });
            excludes_zero(&det_expanded(&a).bound())
        });
    Ok(Evaluation {
        det_l,
        gradient,
        growth,
    })
}

/// What an evaluation must enclose beyond det L.
#[derive(Clone, Copy, PartialEq)]
pub enum Need {
    /// The gradient and the growth, unless det L keeps one sign (then nothing else).
    OffSigmaNothing,
    /// The gradient whatever det L does, and no growth.
    Gradient,
}

/// The enclosures over a box, the Taylor models' degree following its size as in the
/// certificate's search.
fn enclosures(
    p: &ParamsS<Iv>,
    x: &[Iv; 2],
    arithmetic: Arithmetic,
    need: Need,
) -> Result<Evaluation> {
    let run = || match (arithmetic, model_degree(x)) {
        (Arithmetic::Fast, 6) => evaluate_with::<f64, 6, 28>(p, x, need),
        (Arithmetic::Fast, 4) => evaluate_with::<f64, 4, 15>(p, x, need),
        (Arithmetic::Fast, _) => evaluate_with::<f64, 3, 10>(p, x, need),
        (Arithmetic::Reference, 6) => evaluate_with::<Iv, 6, 28>(p, x, need),
        (Arithmetic::Reference, 4) => evaluate_with::<Iv, 4, 15>(p, x, need),
        (Arithmetic::Reference, _) => evaluate_with::<Iv, 3, 10>(p, x, need),
    };
    on_large_stack(run)
}

/// A box's enclosures; a failed evaluation proves nothing: whole-line enclosures.
fn evaluate(p: &ParamsS<Iv>, x: &[Iv; 2], arithmetic: Arithmetic) -> Evaluation {
    enclosures(p, x, arithmetic, Need::OffSigmaNothing).unwrap_or(Evaluation {
        det_l: Iv::ENTIRE,
        gradient: [Iv::ENTIRE; 2],
        growth: false,
    })
}

/// Whether det L has no zero on the thin box x (an edge of a box), or is monotone along it:
/// its derivative in `direction` keeps one sign. Either way an edge piece between two points
/// holds a zero exactly when det L's signs there differ.
pub(crate) fn edge_is_monotone_or_zero_free(
    p: &ParamsS<Iv>,
    x: &[Iv; 2],
    direction: usize,
    arithmetic: Arithmetic,
) -> bool {
    enclosures(p, x, arithmetic, Need::Gradient)
        .is_ok_and(|e| excludes_zero(&e.det_l) || excludes_zero(&e.gradient[direction]))
}

fn verdict(e: &Evaluation) -> Option<Verdict> {
    if excludes_zero(&e.det_l) {
        return Some(Verdict::Regular(if e.det_l.inf() > 0.0 { 1 } else { -1 }));
    }
    let gradient = (0..2).find(|&a| excludes_zero(&e.gradient[a]))? as u8;
    Some(if e.growth {
        Verdict::Smooth { gradient }
    } else {
        Verdict::SmoothOnly { gradient }
    })
}

/// Cover the torus at the parameters p (one nu) and decide every box, splitting a box that
/// shows neither verdict (or is smooth with its growth unproved) down to `max_level`. The
/// result does not depend on the thread count: each level is evaluated in parallel and kept
/// in order.
pub fn sigma_structure(p: &ParamsS<Iv>, options: &StructureOptions) -> Result<Structure> {
    let StructureOptions {
        start_level,
        max_level,
        arithmetic,
        symmetry,
    } = *options;
    if start_level > max_level || max_level > super::MAX_LEVEL {
        return Err(Error::InvalidParameter {
            name: "max_level",
            requirement: "at least start_level and at most 30",
            value: format!("{max_level} (start_level {start_level})"),
        });
    }
    if super::enclosure::is_slab(p) {
        return Err(Error::InvalidParameter {
            name: "nu",
            requirement: "one value (the structure of Sigma is proved at one nu)",
            value: format!("[{}, {}]", p.nu.inf(), p.nu.sup()),
        });
    }
    let n = 1u64 << start_level;
    let mut level: Vec<Cell> = (0..n)
        .flat_map(|i| {
            (0..n).map(move |j| Cell {
                level: start_level,
                i,
                j,
            })
        })
        .filter(|c| symmetry.needs(c))
        .collect();
    let mut boxes = Vec::new();
    while !level.is_empty() {
        let done = crate::cancel::par_map(level.len(), |m| {
            crate::cancel::check()?;
            let cell = level[m];
            let e = evaluate(p, &cell.sides(), arithmetic);
            Ok(StructureBox {
                cell,
                verdict: verdict(&e).unwrap_or(Verdict::Undecided),
                det_l: e.det_l,
                gradient: e.gradient,
            })
        })?;
        let mut next = Vec::new();
        for b in done {
            let settled = matches!(b.verdict, Verdict::Regular(_) | Verdict::Smooth { .. });
            if settled || b.cell.level >= max_level {
                boxes.push(b);
            } else {
                next.extend(b.cell.children().into_iter().filter(|c| symmetry.needs(c)));
            }
        }
        level = next;
    }
    let images = boxes.iter().flat_map(|b| symmetry.images(b.cell));
    let covered = union_area(images) == <BigRational as One>::one();
    let smooth = boxes
        .iter()
        .all(|b| !matches!(b.verdict, Verdict::Undecided));
    let growth = boxes
        .iter()
        .all(|b| matches!(b.verdict, Verdict::Regular(_) | Verdict::Smooth { .. }));
    Ok(Structure {
        boxes,
        smooth,
        growth,
        covered,
        symmetry,
    })
}
