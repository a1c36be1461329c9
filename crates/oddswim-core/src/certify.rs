//! A computer-assisted proof that the distribution span(f1, f2) is bracket-generating, of step
//! at most 4 (at most 5 with `Options::degree` 5, as near nu* = 1.19845), at every shape of the
//! torus [-pi, pi]^2.
//!
//! The torus is covered by dyadic boxes. On each box a rigorous enclosure excludes 0 either from
//! det L (the degree-3 family has rank 5 on the whole box) or from a 5 x 5 minor of the degree-4
//! family (rank 5 there, on Sigma or not). Enclosures are the generic jets, fields, brackets
//! and determinants evaluated on Taylor models over the box ([`crate::taylor_model`]). Over a
//! slab of drag ratios nu is a third variable of the models, and [`certify_range`] covers a
//! range of nu by slabs.
//!
//! By the K-scaling lemma, (f1 f2) = (-R)^{-1} B K with K constant and invertible: the span, and
//! so the whole bracket filtration, does not depend on k or k_o. A certificate at one nu holds
//! for every chi at that nu.

use crate::brackets::{degree_five, family, family_from_jets};
use crate::error::{Error, Result};
use crate::fields::field_jets;
use crate::interval::Iv;
use crate::linalg::{det, det_expanded};
use crate::params::ParamsS;
use crate::taylor_model::{Coefficient, Tm};
use inari::Interval;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive};
use std::collections::HashSet;

/// The columns of det L within the degree-4 family (f1, f2, [f1,f2] and the degree-3 pair).
pub const DET_L: [u8; 5] = [0, 1, 2, 3, 4];
/// From this level on (half-width pi / 128), a box that det L does not decide tries minors.
pub const MINORS_FROM_LEVEL: u8 = 7;
/// The deepest level a certificate may use (boxes of side 2 pi / 2^30).
pub const MAX_LEVEL: u8 = 30;

/// A dyadic box of the torus: side 2 pi / 2^level, numbered (i, j) from (-pi, -pi) in
/// (alpha_-1, alpha_+1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cell {
    pub level: u8,
    pub i: u64,
    pub j: u64,
}

impl Cell {
    pub fn new(level: u8, i: u64, j: u64) -> Result<Cell> {
        if level > MAX_LEVEL {
            return Err(Error::InvalidParameter {
                name: "level",
                requirement: "at most 30",
                value: level.to_string(),
            });
        }
        let n = 1u64 << level;
        for (name, v) in [("i", i), ("j", j)] {
            if v >= n {
                return Err(Error::InvalidParameter {
                    name,
                    requirement: "below 2^level",
                    value: format!("{v} at level {level}"),
                });
            }
        }
        Ok(Cell { level, i, j })
    }

    /// Enclosures of the two sides [-pi + 2 pi i / 2^level, -pi + 2 pi (i + 1) / 2^level].
    pub fn sides(&self) -> [Iv; 2] {
        let scale = (-(self.level as f64)).exp2();
        let at = |n: u64| Iv(Interval::TAU) * Iv::point(n as f64 * scale) - Iv(Interval::PI);
        [
            at(self.i).hull(at(self.i + 1)),
            at(self.j).hull(at(self.j + 1)),
        ]
    }

    pub fn children(&self) -> [Cell; 4] {
        let (l, i, j) = (self.level + 1, 2 * self.i, 2 * self.j);
        [
            Cell { level: l, i, j },
            Cell {
                level: l,
                i: i + 1,
                j,
            },
            Cell {
                level: l,
                i,
                j: j + 1,
            },
            Cell {
                level: l,
                i: i + 1,
                j: j + 1,
            },
        ]
    }

    pub fn parent(&self) -> Option<Cell> {
        (self.level > 0).then(|| Cell {
            level: self.level - 1,
            i: self.i / 2,
            j: self.j / 2,
        })
    }

    /// The area as a fraction of the torus, 4^-level.
    pub fn area(&self) -> BigRational {
        BigRational::new(
            BigInt::one(),
            BigInt::from(1u8) << (2 * self.level as usize),
        )
    }
}

/// The exact symmetries of the rank condition a certificate may use, so that its boxes need
/// cover only a fundamental domain of the torus. Both maps send the control system to itself
/// (up to constant invertible combinations of f1, f2), so the rank of the bracket family at a
/// shape equals its rank at the image (docs/certificate.md, "Symmetry"):
/// - the reflection alpha -> -alpha, with (x, y, theta) -> (x, -y, -theta): f_i -> -M f_i;
/// - the swap (alpha_-1, alpha_+1) -> (alpha_+1, alpha_-1), the same swimmer read from its
///   other end (theta -> theta + pi), with f1 and f2 exchanged and K replaced by its transpose,
///   which the K-scaling lemma allows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Symmetry {
    /// Boxes cover the whole torus.
    #[default]
    None,
    /// Boxes cover alpha_-1 >= 0; their reflections cover the rest.
    Reflection,
    /// Boxes cover |alpha_+1| <= alpha_-1, a quarter; the group of both maps covers the rest.
    ReflectionAndSwap,
}

impl Symmetry {
    pub const NAMES: [&'static str; 3] = ["none", "reflection", "reflection-and-swap"];

    pub fn name(&self) -> &'static str {
        match self {
            Symmetry::None => Self::NAMES[0],
            Symmetry::Reflection => Self::NAMES[1],
            Symmetry::ReflectionAndSwap => Self::NAMES[2],
        }
    }

    pub fn named(name: &str) -> Result<Symmetry> {
        match name {
            "none" => Ok(Symmetry::None),
            "reflection" => Ok(Symmetry::Reflection),
            "reflection-and-swap" => Ok(Symmetry::ReflectionAndSwap),
            other => Err(Error::InvalidParameter {
                name: "symmetry",
                requirement: "none, reflection or reflection-and-swap",
                value: format!("{other:?}"),
            }),
        }
    }

    /// The images of a dyadic cell under the group, the cell itself first. The grid is
    /// symmetric about 0, so every image is a cell of the same level.
    pub fn images(&self, c: Cell) -> Vec<Cell> {
        let last = (1u64 << c.level) - 1;
        let cell = |i, j| Cell {
            level: c.level,
            i,
            j,
        };
        let mirrored = cell(last - c.i, last - c.j);
        match self {
            Symmetry::None => vec![c],
            Symmetry::Reflection => vec![c, mirrored],
            Symmetry::ReflectionAndSwap => {
                vec![c, mirrored, cell(c.j, c.i), cell(last - c.j, last - c.i)]
            }
        }
    }

    /// Whether the cell's interior meets the fundamental domain, so that the search needs it.
    /// In units of pi / 2^level the cell is (2i - n, 2i + 2 - n) x (2j - n, 2j + 2 - n).
    pub fn needs(&self, c: &Cell) -> bool {
        let n = 1i64 << c.level;
        let lo = |k: u64| 2 * k as i64 - n;
        let (a_hi, b_lo, b_hi) = (lo(c.i) + 2, lo(c.j), lo(c.j) + 2);
        match self {
            Symmetry::None => true,
            Symmetry::Reflection => a_hi > 0,
            Symmetry::ReflectionAndSwap => {
                let b_min = if b_lo >= 0 {
                    b_lo
                } else if b_hi <= 0 {
                    -b_hi
                } else {
                    0
                };
                b_min < a_hi
            }
        }
    }
}

/// The area of the union of dyadic cells, as a fraction of the torus, exactly: cells inside
/// another of the set, and repeats, are left out, and the rest have disjoint interiors.
pub fn union_area(cells: impl IntoIterator<Item = Cell>) -> BigRational {
    let set: HashSet<Cell> = cells.into_iter().collect();
    let deepest = set.iter().map(|c| c.level).max().unwrap_or(0);
    // In cells of the deepest level: at most 4^30 per cell, so fewer than 2^64 cells cannot
    // overflow the sum.
    let mut count = 0u128;
    for c in &set {
        let mut up = c.parent();
        let inside = std::iter::from_fn(|| {
            let p = up?;
            up = p.parent();
            Some(p)
        })
        .any(|p| set.contains(&p));
        if !inside {
            count += 1u128 << (2 * (deepest - c.level) as u32);
        }
    }
    BigRational::new(BigInt::from(count), BigInt::one() << (2 * deepest as usize))
}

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
/// the degree-5 ones of `brackets::DEGREE_FIVE_NAMES`):
/// the generic fields, brackets and determinant evaluated on Taylor models in the offset from
/// the box centre. An evaluation that fails (a singular resistance matrix over the box)
/// encloses nothing: the whole line.
pub fn minor_enclosure(
    p: &ParamsS<Iv>,
    x: &[Iv; 2],
    columns: &[u8; 5],
    arithmetic: Arithmetic,
) -> Iv {
    let degree = degree_of(columns) as usize;
    on_large_stack(|| match arithmetic {
        Arithmetic::Fast => {
            Family::<f64>::over(p, x, degree).map_or(Iv::ENTIRE, |f| f.minor(columns))
        }
        Arithmetic::Reference => {
            Family::<Iv>::over(p, x, degree).map_or(Iv::ENTIRE, |f| f.minor(columns))
        }
    })
}

/// Run f with at least 16 MB of stack: the models over a slab of nu (84 interval coefficients
/// each, held by value in arrays of jets) need more than the 2 MB of a default thread, such
/// as a rayon worker's or a caller's. stacker grows the stack in place when it runs short.
fn on_large_stack<T>(f: impl FnOnce() -> T) -> T {
    stacker::maybe_grow(16 << 20, 64 << 20, f)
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
    /// The family up to `degree` (3, 4 or 5) over the box x (times the slab of nu, if p has one).
    pub fn over(p: &ParamsS<Iv>, x: &[Iv; 2], degree: usize) -> Result<Family<C>> {
        let (_, rad) = centre_radius(x);
        let r = rad[0].max(rad[1]);
        Ok(if is_slab(p) {
            if r > 0.03 {
                Family::Slab6(family_models(p, x, degree)?)
            } else if r > 0.006 {
                Family::Slab4(family_models(p, x, degree)?)
            } else {
                Family::Slab3(family_models(p, x, degree)?)
            }
        } else if r > 0.03 {
            Family::Degree6(family_models(p, x, degree)?)
        } else if r > 0.006 {
            Family::Degree4(family_models(p, x, degree)?)
        } else {
            Family::Degree3(family_models(p, x, degree)?)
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
        3 => family_from_jets(&field_jets::<Tm<C, NV, N, L>, 2, 6>(&pm, &alpha)?, 3),
        4 => family_from_jets(&field_jets::<Tm<C, NV, N, L>, 3, 10>(&pm, &alpha)?, 4),
        _ => Ok(values(degree_five(&field_jets::<Tm<C, NV, N, L>, 4, 15>(
            &pm, &alpha,
        )?)?)),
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
fn values<S: crate::scalar::Scalar, const ORD: usize, const LEN: usize>(
    cols: Vec<crate::fields::FieldJet<S, ORD, LEN>>,
) -> Vec<[S; 5]> {
    cols.into_iter()
        .map(|f| std::array::from_fn(|c| f[c].c[0].clone()))
        .collect()
}

/// The minors of the family up to `degree` (4: other than det L; 5: with a degree-5 column)
/// ordered by |value| at the point alpha in f64: the candidates most likely to be bounded away
/// from 0 on a box around it.
fn best_minors(p: &ParamsS<f64>, alpha: [f64; 2], count: usize, degree: u8) -> Vec<[u8; 5]> {
    let cols = if degree >= 5 {
        field_jets::<f64, 4, 15>(p, &alpha)
            .and_then(|g| degree_five(&g))
            .map(values)
    } else {
        family(p, &alpha, 4)
    };
    let Ok(cols) = cols else {
        return Vec::new();
    };
    let mut scored: Vec<(f64, [u8; 5])> = five_subsets_of(cols.len())
        .filter(|s| degree_of(s) == degree.max(4))
        .map(|s| {
            let d: f64 = det(std::array::from_fn(|r| cols[s[r] as usize]));
            (d.abs(), s)
        })
        .filter(|(d, _)| d.is_finite() && *d > 0.0)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    scored.into_iter().take(count).map(|(_, s)| s).collect()
}

/// All 126 increasing 5-subsets of the 9 columns, in increasing bit-mask order.
pub fn five_subsets() -> impl Iterator<Item = [u8; 5]> {
    five_subsets_of(9)
}

/// All increasing 5-subsets of `n` columns (n <= 17), in increasing bit-mask order.
fn five_subsets_of(n: usize) -> impl Iterator<Item = [u8; 5]> {
    let n = n.min(17) as u8;
    (0u32..1 << n)
        .filter(|m| m.count_ones() == 5)
        .map(move |m| {
            let mut s = [0u8; 5];
            let mut n_set = 0;
            for c in 0..n {
                if m & (1 << c) != 0 {
                    s[n_set] = c;
                    n_set += 1;
                }
            }
            s
        })
}

/// What a box was shown to satisfy.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxVerdict {
    pub cell: Cell,
    /// The minor's columns (DET_L for det L). For an undecided box, det L's.
    pub columns: [u8; 5],
    /// Its enclosure over the box.
    pub enclosure: Iv,
    /// The enclosure excludes 0.
    pub decided: bool,
}

impl BoxVerdict {
    /// +1 or -1 for a decided box, 0 otherwise.
    pub fn sign(&self) -> i8 {
        if !self.decided {
            0
        } else if self.enclosure.inf() > 0.0 {
            1
        } else {
            -1
        }
    }
}

fn excludes_zero(e: &Iv) -> bool {
    e.is_bounded() && !e.contains_zero()
}

/// The verdict on one box: det L first; then, where det L changes sign in the box (Sigma
/// crosses it) or the box is small, the `minors` best degree-4 minors at its centre. A large box
/// that det L does not decide is better split: its enclosure is wide because the box is.
/// Measured on nu = 2: trying minors from level 7 on (half-width 0.025) took 12 000 boxes,
/// against 31 000 when only boxes crossed by Sigma tried them.
pub fn decide(p: &ParamsS<Iv>, cell: Cell, options: &Options) -> BoxVerdict {
    let (minors, max_level) = (options.minors, options.max_level);
    let x = cell.sides();
    let det_l = minor_enclosure(p, &x, &DET_L, Arithmetic::Fast);
    let verdict = |columns, enclosure, decided| BoxVerdict {
        cell,
        columns,
        enclosure,
        decided,
    };
    if excludes_zero(&det_l) {
        return verdict(DET_L, det_l, true);
    }
    let pf = ParamsS {
        nu: p.nu.mid(),
        k: p.k.mid(),
        ko: p.ko.mid(),
    };
    let small = cell.level >= MINORS_FROM_LEVEL || cell.level + 2 >= max_level;
    if minors > 0 && (small || sign_changes(&pf, &x)) {
        // Degree 5 only where degree 4 failed: its models cost several times more.
        for degree in 4..=options.degree {
            let found = on_large_stack(|| {
                let family = Family::<f64>::over(p, &x, degree as usize).ok()?;
                best_minors(&pf, [x[0].mid(), x[1].mid()], minors, degree)
                    .into_iter()
                    .map(|columns| (columns, family.minor(&columns)))
                    .find(|(_, e)| excludes_zero(e))
            });
            if let Some((columns, e)) = found {
                return verdict(columns, e, true);
            }
        }
    }
    verdict(DET_L, det_l, false)
}

/// Whether det L (in f64) takes both signs, or a zero, at the corners and centre of the box.
fn sign_changes(p: &ParamsS<f64>, x: &[Iv; 2]) -> bool {
    let pts = [
        [x[0].inf(), x[1].inf()],
        [x[0].sup(), x[1].inf()],
        [x[0].inf(), x[1].sup()],
        [x[0].sup(), x[1].sup()],
        [x[0].mid(), x[1].mid()],
    ];
    let signs: Vec<f64> = pts
        .iter()
        .map(|a| crate::detl::det_l_generic(p, a).map_or(0.0, f64::signum))
        .collect();
    signs.iter().any(|&s| s == 0.0 || s != signs[0])
}

/// How the search subdivides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The uniform grid the search starts from: 4^start_level boxes.
    pub start_level: u8,
    /// Boxes still undecided at this level stay undecided.
    pub max_level: u8,
    /// Degree-4 minors tried on a box where det L is not excluded from 0.
    pub minors: usize,
    /// The symmetries used: the boxes cover a fundamental domain, their images the rest.
    pub symmetry: Symmetry,
    /// The highest bracket degree whose minors may decide a box: 4, or 5 for the boxes where
    /// the degree-4 family loses rank (Sigma through the reflection-fixed shapes).
    pub degree: u8,
    /// Stop, not certified, once this many boxes have been evaluated (None: no limit).
    pub max_boxes: Option<usize>,
    /// Stop, not certified, once a whole level has decided none of its boxes: near nu = 1
    /// every minor is a power of nu - 1 times a finite function, so there the search would
    /// otherwise split every box to `max_level` (4^12 boxes). False searches to the end.
    pub stop_when_a_level_decides_nothing: bool,
}

/// Why a search stopped without a certificate before reaching its depth limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// nu = 1 lies in the parameters' enclosure.
    Isotropic,
    /// Every box of this level was evaluated and none was decided.
    LevelDecidedNothing { level: u8, boxes: usize },
    /// The budget of boxes was spent.
    Budget { boxes: usize },
}

/// Why no certificate exists at nu = 1: there the drag is isotropic, the total drag force is
/// proportional to the velocity of the links' centroid, so zero force fixes the centroid and
/// the reachable directions are the shape and the orientation alone. Every bracket then lies
/// in a 3-dimensional space: det L and every 5 x 5 minor vanish identically (eq. (detL) has
/// the factor (nu - 1)^2).
pub const ISOTROPIC_REASON: &str =
    "at nu = 1 (isotropic drag) zero total force fixes the links' centroid, so \
every bracket lies in the 3-dimensional span of the shape and orientation directions: det L \
(which has the factor (nu - 1)^2) and every 5 x 5 minor vanish identically, on every box";

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Isotropic => write!(f, "{ISOTROPIC_REASON}"),
            Stop::LevelDecidedNothing { level, boxes } => write!(
                f,
                "level {level} decided none of its {boxes} boxes, so the search stopped \
                 (near nu = 1 every minor is a power of nu - 1 times a finite function; \
                 search to the depth limit with --exhaustive)"
            ),
            Stop::Budget { boxes } => {
                write!(f, "the budget of {boxes} boxes was spent (--max-boxes)")
            }
        }
    }
}

/// Whether nu = 1 lies in the enclosure of nu (a slab, or one nu).
pub fn holds_isotropic(p: &ParamsS<Iv>) -> bool {
    p.nu.inf() <= 1.0 && 1.0 <= p.nu.sup()
}

impl Default for Options {
    fn default() -> Options {
        Options {
            start_level: 6,
            max_level: 12,
            minors: 3,
            symmetry: Symmetry::None,
            degree: 4,
            max_boxes: None,
            stop_when_a_level_decides_nothing: true,
        }
    }
}

impl Options {
    pub fn validate(&self) -> Result<()> {
        if self.start_level > self.max_level || self.max_level > MAX_LEVEL {
            return Err(Error::InvalidParameter {
                name: "max_level",
                requirement: "between start_level and 30",
                value: format!("{} (start_level {})", self.max_level, self.start_level),
            });
        }
        if self.start_level > 12 {
            return Err(Error::InvalidParameter {
                name: "start_level",
                requirement: "at most 12 (4^12 boxes)",
                value: self.start_level.to_string(),
            });
        }
        if !(4..=5).contains(&self.degree) {
            return Err(Error::InvalidParameter {
                name: "degree",
                requirement: "4 or 5",
                value: self.degree.to_string(),
            });
        }
        if self.max_boxes == Some(0) {
            return Err(Error::InvalidParameter {
                name: "max_boxes",
                requirement: "at least 1",
                value: "0".into(),
            });
        }
        if self.minors > 125 {
            return Err(Error::InvalidParameter {
                name: "minors",
                requirement: "at most 125 (the degree-4 minors other than det L)",
                value: self.minors.to_string(),
            });
        }
        Ok(())
    }
}

/// The outcome of a search, or of re-checking one.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    /// Every box: sorted by (level, i, j) after a search, in the claims' order after a check.
    pub boxes: Vec<BoxVerdict>,
    /// The area covered by the decided boxes and their images under `symmetry`, as a fraction
    /// of the torus (4 pi^2).
    pub certified_area: BigRational,
    /// The whole torus is covered by the decided boxes and their images, and the boxes
    /// themselves do not overlap.
    pub certified: bool,
    /// The symmetries the covering uses.
    pub symmetry: Symmetry,
    /// Set when the search stopped early (the boxes it did not reach are undecided, with an
    /// unbounded enclosure); None after a full search or a check.
    pub stopped: Option<Stop>,
}

impl Certificate {
    /// The certificate of these boxes, in the order given.
    fn from_boxes(boxes: Vec<BoxVerdict>, symmetry: Symmetry) -> Certificate {
        let certified_area = union_area(
            boxes
                .iter()
                .filter(|b| b.decided)
                .flat_map(|b| symmetry.images(b.cell)),
        );
        // An empty list covers nothing, so certifies nothing, whatever the symmetry.
        let certified = !boxes.is_empty() && certified_area.is_one() && overlaps(&boxes).is_empty();
        Certificate {
            boxes,
            certified_area,
            certified,
            symmetry,
            stopped: None,
        }
    }

    pub fn undecided(&self) -> impl Iterator<Item = &BoxVerdict> {
        self.boxes.iter().filter(|b| !b.decided)
    }

    /// Indices of the boxes not decided (after a check: the claims that fail).
    pub fn undecided_indices(&self) -> Vec<usize> {
        (0..self.boxes.len())
            .filter(|&n| !self.boxes[n].decided)
            .collect()
    }

    /// The highest bracket degree a decided box uses: the certificate proves step <= this
    /// (0 when no box is decided: nothing is proved).
    pub fn step(&self) -> u8 {
        self.boxes
            .iter()
            .filter(|b| b.decided)
            .map(|b| degree_of(&b.columns))
            .max()
            .unwrap_or(0)
    }

    /// The deepest level used (the smallest box).
    pub fn deepest_level(&self) -> u8 {
        self.boxes.iter().map(|b| b.cell.level).max().unwrap_or(0)
    }
}

/// Pairs (box, box inside it or equal to it), by index: dyadic boxes either nest or meet in at
/// most an edge, so these are the only overlaps of positive area.
pub fn overlaps(boxes: &[BoxVerdict]) -> Vec<(usize, usize)> {
    let mut seen: std::collections::HashMap<Cell, usize> = Default::default();
    let mut out = Vec::new();
    for (n, b) in boxes.iter().enumerate() {
        if let Some(&m) = seen.get(&b.cell) {
            out.push((m, n));
        } else {
            seen.insert(b.cell, n);
        }
    }
    let cells: HashSet<Cell> = seen.keys().copied().collect();
    for (n, b) in boxes.iter().enumerate() {
        let mut up = b.cell.parent();
        while let Some(c) = up {
            if cells.contains(&c) {
                out.push((seen[&c], n));
            }
            up = c.parent();
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// Progress of a search: boxes evaluated, and the area settled (decided, or undecided at the
/// depth limit) as a fraction of the torus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    pub boxes: usize,
    pub settled: f64,
    pub level: u8,
}

/// A search in progress: the boxes still to evaluate, level by level, and those settled.
/// [`Search::step`] evaluates a batch, so that callers can show progress and stop in between.
pub struct Search {
    params: ParamsS<Iv>,
    options: Options,
    frontier: Vec<Cell>,
    next: Vec<Cell>,
    boxes: Vec<BoxVerdict>,
    evaluated: usize,
    settled: f64,
    /// The area of the initial cells, as a fraction of the torus.
    share: f64,
    /// Boxes evaluated, and decided, at the level being searched.
    level_boxes: usize,
    level_decided: usize,
    stopped: Option<Stop>,
}

impl Search {
    pub fn new(params: ParamsS<Iv>, options: Options) -> Result<Search> {
        options.validate()?;
        let n = 1u64 << options.start_level;
        let level = options.start_level;
        // Reversed, so that popping from the end visits (level, j, i) in increasing order.
        let mut frontier: Vec<Cell> = (0..n)
            .flat_map(|j| (0..n).map(move |i| Cell { level, i, j }))
            .filter(|c| options.symmetry.needs(c))
            .collect();
        frontier.reverse();
        // Progress counts area within the cells searched, which start as frontier's.
        let share = frontier.len() as f64 * (-2.0 * level as f64).exp2();
        let mut search = Search {
            params,
            options,
            frontier,
            next: Vec::new(),
            boxes: Vec::new(),
            evaluated: 0,
            settled: 0.0,
            share,
            level_boxes: 0,
            level_decided: 0,
            stopped: None,
        };
        if holds_isotropic(&search.params) {
            search.stop(Stop::Isotropic);
        }
        Ok(search)
    }

    pub fn is_done(&self) -> bool {
        self.frontier.is_empty() && self.next.is_empty()
    }

    /// Why the search stopped early, if it did.
    pub fn stopped(&self) -> Option<Stop> {
        self.stopped
    }

    /// End the search here: the cells not yet evaluated become undecided boxes with an
    /// unbounded enclosure, so the boxes still tile the domain searched.
    fn stop(&mut self, why: Stop) {
        self.stopped = Some(why);
        let pending = self.frontier.drain(..).chain(self.next.drain(..));
        self.boxes.extend(pending.map(|cell| BoxVerdict {
            cell,
            columns: DET_L,
            enclosure: Iv::ENTIRE,
            decided: false,
        }));
        self.settled = 1.0;
    }

    pub fn progress(&self) -> Progress {
        Progress {
            boxes: self.evaluated,
            settled: self.settled,
            level: self
                .frontier
                .last()
                .or(self.next.last())
                .map_or(self.options.max_level, |c| c.level),
        }
    }

    /// Evaluate up to `batch` boxes of the current level, in parallel. Each box is decided on
    /// its own, so the result does not depend on the thread count or the batch size.
    pub fn step(&mut self, batch: usize) -> Result<Progress> {
        if self.frontier.is_empty() {
            // A level is complete: give up if it decided nothing.
            if self.options.stop_when_a_level_decides_nothing
                && self.level_boxes > 0
                && self.level_decided == 0
                && !self.next.is_empty()
            {
                let level = self.next[0].level - 1;
                let boxes = self.level_boxes;
                self.stop(Stop::LevelDecidedNothing { level, boxes });
                return Ok(self.progress());
            }
            self.level_boxes = 0;
            self.level_decided = 0;
            self.next.reverse();
            std::mem::swap(&mut self.frontier, &mut self.next);
        }
        let take = batch.max(1).min(self.frontier.len());
        let chunk: Vec<Cell> = (0..take).filter_map(|_| self.frontier.pop()).collect();
        let (p, o) = (&self.params, &self.options);
        let verdicts = crate::cancel::par_map(chunk.len(), |m| Ok(decide(p, chunk[m], o)))?;
        let area = |c: &Cell| (-2.0 * c.level as f64).exp2() / self.share;
        self.level_boxes += verdicts.len();
        self.level_decided += verdicts.iter().filter(|v| v.decided).count();
        for v in verdicts {
            if v.decided || v.cell.level >= o.max_level {
                self.settled += area(&v.cell);
                self.boxes.push(v);
            } else {
                for c in v.cell.children() {
                    if o.symmetry.needs(&c) {
                        self.next.push(c);
                    } else {
                        // Outside the fundamental domain: its images are searched instead.
                        self.settled += area(&c);
                    }
                }
            }
        }
        self.evaluated += chunk.len();
        if let Some(budget) = self.options.max_boxes {
            if self.evaluated >= budget && !self.is_done() {
                self.stop(Stop::Budget {
                    boxes: self.evaluated,
                });
            }
        }
        Ok(self.progress())
    }

    /// Whether a box has reached the depth limit undecided (the search can no longer certify).
    pub fn has_failed(&self) -> bool {
        self.boxes.iter().any(|b| !b.decided)
    }

    pub fn finish(mut self) -> Certificate {
        self.boxes.sort_by_key(|b| b.cell);
        let mut c = Certificate::from_boxes(self.boxes, self.options.symmetry);
        c.stopped = self.stopped;
        c
    }
}

/// Subdivide the torus until every box is decided or at `options.max_level`.
pub fn certify(
    p: &ParamsS<Iv>,
    options: &Options,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Certificate> {
    let mut search = Search::new(p.clone(), *options)?;
    while !search.is_done() {
        progress(search.step(1024)?);
    }
    Ok(search.finish())
}

/// A slab of drag ratios [lo, hi] and the certificate of the torus over all of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Slab {
    pub lo: BigRational,
    pub hi: BigRational,
    pub certificate: Certificate,
}

/// A range of nu covered by slabs, in increasing order; `certified` when every slab is and
/// they tile [lo, hi] with no gap.
#[derive(Clone, Debug, PartialEq)]
pub struct RangeCertificate {
    pub slabs: Vec<Slab>,
    pub certified: bool,
    pub symmetry: Symmetry,
}

/// How a range of nu is cut: slabs start at a width of min(nu / 32, |nu - 1| / 16, 1/8), at
/// least 1/64 (measured near nu = 2: slabs of width 1/16 certify, 1/8 do not), and a slab that
/// fails is halved, at most `halvings` times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeOptions {
    pub boxes: Options,
    pub halvings: u8,
}

impl Default for RangeOptions {
    fn default() -> RangeOptions {
        RangeOptions {
            boxes: Options {
                max_level: 10,
                ..Options::default()
            },
            halvings: 4,
        }
    }
}

/// Progress over a range: the slab being searched and the fraction of [lo, hi] settled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeProgress {
    pub slab: (f64, f64),
    pub settled: f64,
    pub boxes: Progress,
    /// Set once per slab searched: whether it certified, its boxes evaluated, and whether it
    /// is being halved.
    pub finished: Option<SlabOutcome>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlabOutcome {
    pub certified: bool,
    pub boxes: usize,
    pub halved: bool,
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

/// The initial slabs of [lo, hi] for [`certify_range`], in order (an error unless lo < hi and
/// 1 is outside [lo, hi]).
pub fn range_cuts(lo: &BigRational, hi: &BigRational) -> Result<Vec<(BigRational, BigRational)>> {
    if hi <= lo {
        return Err(Error::InvalidParameter {
            name: "nu_max",
            requirement: "above nu",
            value: format!("{hi} (nu {lo})"),
        });
    }
    let one = BigRational::one();
    if lo <= &one && &one <= hi {
        // Refused before any slab is searched: halving cannot help, one half always holds 1.
        return Err(Error::InvalidParameter {
            name: "nu_max",
            requirement: "a range of nu that does not hold 1: no certificate exists there, since \
                          at nu = 1 det L and every minor vanish identically",
            value: format!("{hi} (nu {lo})"),
        });
    }
    // Initial cuts: width min(nu / 32, |nu - 1| / 16, 1/8), at least 1/64, ends on a grid of
    // 1/64 (short exact numbers). Near nu = 1 every minor scales like a power of nu - 1, so the
    // width that matters there is relative to nu - 1. Measured at max_level 10: [2, 2.125]
    // and [2.125, 2.265625] fail (a box undecided at level 10, after 120-270 s each), while
    // their halves certify in about 40 s each. The cap: slabs of 1/8 certified on
    // [109/32, 4.125], while the three of 9/64 tried on [4.125, 4.546875] all failed and were
    // halved, a search lost each time.
    let mut cuts = Vec::new();
    let mut a = lo.clone();
    let grid = BigRational::new(BigInt::one(), BigInt::from(64));
    let cap = BigRational::new(BigInt::one(), BigInt::from(8));
    while &a < hi {
        let near_one = num_traits::Signed::abs(&(&a - &one)) / BigRational::from_integer(16.into());
        let wide = (&a / BigRational::from_integer(32.into()))
            .min(near_one)
            .min(cap.clone())
            .max(grid.clone());
        let step = (wide / &grid).ceil() * &grid;
        let b = (((&a + step) / &grid).floor() * &grid).min(hi.clone());
        let b = if b <= a { hi.clone() } else { b };
        cuts.push((a.clone(), b.clone()));
        a = b;
    }
    Ok(cuts)
}

/// Certify bracket generation at every nu in [lo, hi]: slabs of nu, each searched like one
/// nu but with nu a variable of the Taylor models. A slab's search stops at its first box
/// undecided at the depth limit, and the slab is halved; one that fails `halvings` times is
/// searched again with degree-5 minors if `options.boxes.degree` is 5, and kept, uncertified,
/// with its undecided boxes if it still fails.
pub fn certify_range(
    lo: &BigRational,
    hi: &BigRational,
    k: &BigRational,
    ko: &BigRational,
    options: &RangeOptions,
    progress: &(dyn Fn(RangeProgress) + Sync),
) -> Result<RangeCertificate> {
    ParamsS::rational(lo.clone(), k.clone(), ko.clone())?;
    options.boxes.validate()?;
    let width =
        |a: &BigRational, b: &BigRational| ToPrimitive::to_f64(&(b - a)).unwrap_or(f64::NAN);
    let total = width(lo, hi);
    let mut todo: Vec<(BigRational, BigRational, u8)> = range_cuts(lo, hi)?
        .into_iter()
        .map(|(a, b)| (a, b, 0))
        .collect();
    todo.reverse();
    let mut slabs = Vec::new();
    let mut settled = 0.0;
    // Degree 5 is a last resort: a slab is searched at degree 4, and at degree 5 only once it
    // has failed at degree 4 and can no longer be halved, so that step <= 4 is proved wherever
    // it holds.
    let degree4 = Options {
        degree: 4,
        ..options.boxes
    };
    while let Some((a, b, halved)) = todo.pop() {
        let last = halved >= options.halvings;
        let fallback = last && options.boxes.degree > 4;
        let p = enclose_slab(&a, &b, k, ko);
        let mut search = Search::new(p.clone(), degree4)?;
        let slab = (
            ToPrimitive::to_f64(&a).unwrap_or(f64::NAN),
            ToPrimitive::to_f64(&b).unwrap_or(f64::NAN),
        );
        // Stop at the first box undecided at the depth limit if the slab may still be halved,
        // or searched again at degree 5.
        let can_halve = !last;
        let run = |search: &mut Search, early: bool| -> Result<()> {
            while !(search.is_done() || (early && search.has_failed())) {
                let boxes = search.step(1024)?;
                progress(RangeProgress {
                    slab,
                    settled,
                    boxes,
                    finished: None,
                });
            }
            Ok(())
        };
        run(&mut search, can_halve || fallback)?;
        if fallback && search.has_failed() {
            search = Search::new(p, options.boxes)?;
            run(&mut search, false)?;
        }
        let halve = can_halve && search.has_failed();
        if !halve {
            settled += width(&a, &b) / total;
        }
        let boxes = search.progress();
        progress(RangeProgress {
            slab,
            settled,
            boxes,
            finished: Some(SlabOutcome {
                certified: search.is_done() && !search.has_failed(),
                boxes: boxes.boxes,
                halved: halve,
            }),
        });
        if halve {
            let mid = (&a + &b) / BigRational::from_integer(2.into());
            todo.push((mid.clone(), b, halved + 1));
            todo.push((a, mid, halved + 1));
            continue;
        }
        slabs.push(Slab {
            lo: a,
            hi: b,
            certificate: search.finish(),
        });
    }
    let certified = slabs.iter().all(|s| s.certificate.certified) && tiles(&slabs, lo, hi);
    Ok(RangeCertificate {
        slabs,
        certified,
        symmetry: options.boxes.symmetry,
    })
}

impl RangeCertificate {
    /// The highest bracket degree any slab's decided boxes use: the range proves step <= this
    /// (0 when no box is decided).
    pub fn step(&self) -> u8 {
        self.slabs
            .iter()
            .map(|s| s.certificate.step())
            .max()
            .unwrap_or(0)
    }
}

/// The slabs, in order, tile [lo, hi]: each starts where the last ended. An empty list, or a
/// degenerate range lo >= hi, tiles nothing.
pub fn tiles(slabs: &[Slab], lo: &BigRational, hi: &BigRational) -> bool {
    if slabs.is_empty() || lo >= hi {
        return false;
    }
    let mut at = lo.clone();
    for s in slabs {
        if s.lo != at || s.hi <= s.lo {
            return false;
        }
        at = s.hi.clone();
    }
    &at == hi
}

/// A claim to re-check: a box, the minor said to keep one sign on it, and that sign.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Claim {
    pub cell: Cell,
    pub columns: [u8; 5],
    /// +1 or -1; 0 claims nothing (an undecided box).
    pub sign: i8,
}

/// Re-verify claims independently of the search that made them: each box's minor is enclosed
/// afresh and must have the claimed sign; the boxes must not overlap and, for `certified`,
/// must cover the torus, with their images under `symmetry`.
pub fn verify(
    p: &ParamsS<Iv>,
    claims: &[Claim],
    arithmetic: Arithmetic,
    symmetry: Symmetry,
) -> Result<Certificate> {
    if claims.is_empty() {
        return Err(Error::InvalidParameter {
            name: "boxes",
            requirement: "at least one box: an empty list proves nothing",
            value: "[]".into(),
        });
    }
    let boxes = crate::cancel::par_map(claims.len(), |n| {
        let c = &claims[n];
        let enclosure = minor_enclosure(p, &c.cell.sides(), &c.columns, arithmetic);
        let holds = match c.sign {
            1 => enclosure.is_bounded() && enclosure.inf() > 0.0,
            -1 => enclosure.is_bounded() && enclosure.sup() < 0.0,
            _ => false,
        };
        Ok(BoxVerdict {
            cell: c.cell,
            columns: c.columns,
            enclosure,
            decided: holds,
        })
    })?;
    // In the claims' order, so that a failure is reported by its index in the file.
    Ok(Certificate::from_boxes(boxes, symmetry))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decided(level: u8, i: u64, j: u64) -> BoxVerdict {
        BoxVerdict {
            cell: Cell { level, i, j },
            columns: DET_L,
            enclosure: Iv::new(1.0, 2.0),
            decided: true,
        }
    }

    #[test]
    fn coverage_is_exact_area_without_overlap() {
        // The four level-1 boxes tile the torus; three leave a gap of 1/4; a child of one of
        // them, or a duplicate, overlaps. Areas are exact rationals (expected by hand).
        let four: Vec<_> = [(0, 0), (1, 0), (0, 1), (1, 1)]
            .iter()
            .map(|&(i, j)| decided(1, i, j))
            .collect();
        let c = Certificate::from_boxes(four.clone(), Symmetry::None);
        assert!(c.certified && c.certified_area.is_one());
        let c = Certificate::from_boxes(four[..3].to_vec(), Symmetry::None);
        assert!(!c.certified);
        assert_eq!(c.certified_area, BigRational::new(3.into(), 4.into()));
        // A level-2 tiling of the first quadrant in place of its level-1 box: still exact.
        let mut fine = four[1..].to_vec();
        fine.extend(
            [(0, 0), (1, 0), (0, 1), (1, 1)]
                .iter()
                .map(|&(i, j)| decided(2, i, j)),
        );
        assert!(Certificate::from_boxes(fine, Symmetry::None).certified);
        let mut nested = four.clone();
        nested.push(decided(2, 3, 3));
        let c = Certificate::from_boxes(nested, Symmetry::None);
        assert!(!c.certified && !overlaps(&c.boxes).is_empty());
        let mut twice = four.clone();
        twice.push(decided(1, 0, 0));
        assert!(!Certificate::from_boxes(twice, Symmetry::None).certified);
        // An undecided box covers area but certifies none.
        let mut open = four;
        open[2].decided = false;
        let c = Certificate::from_boxes(open, Symmetry::None);
        assert!(!c.certified);
        assert_eq!(c.certified_area, BigRational::new(3.into(), 4.into()));
    }

    #[test]
    fn symmetry_keeps_a_fundamental_domain() {
        // Counted by hand: at level L the reflection keeps the half alpha_-1 >= 0, 4^L / 2
        // cells; the quarter |alpha_+1| <= alpha_-1 keeps, in column m of that half, the
        // 2 (m + 1) cells whose interiors meet it: 2 at level 1, 2 + 4 = 6 at level 2,
        // 2 + 4 + 6 + 8 = 20 at level 3. The root (level 0) is always kept.
        let cells = |l: u8| {
            let n = 1u64 << l;
            (0..n).flat_map(move |i| (0..n).map(move |j| Cell { level: l, i, j }))
        };
        let kept = |s: Symmetry, l: u8| cells(l).filter(|c| s.needs(c)).count();
        for (l, half, quarter) in [(0, 1, 1), (1, 2, 2), (2, 8, 6), (3, 32, 20)] {
            assert_eq!(kept(Symmetry::None, l), 1 << (2 * l));
            assert_eq!(kept(Symmetry::Reflection, l), half);
            assert_eq!(kept(Symmetry::ReflectionAndSwap, l), quarter);
        }
        // The images of the kept cells cover the torus exactly, at every level; one kept
        // cell fewer does not.
        for s in [Symmetry::Reflection, Symmetry::ReflectionAndSwap] {
            for l in 1..7 {
                let mine: Vec<Cell> = cells(l).filter(|c| s.needs(c)).collect();
                let all = |v: &[Cell]| union_area(v.iter().flat_map(|&c| s.images(c)));
                assert!(all(&mine).is_one(), "{s:?} at level {l}");
                assert!(!all(&mine[1..]).is_one(), "{s:?} at level {l}");
            }
        }
        // Images by hand, level 2 (cells 0-3): (1, 0) -> mirror (2, 3), swap (0, 1), both (3, 2).
        let c = Cell {
            level: 2,
            i: 1,
            j: 0,
        };
        let at = |i, j| Cell { level: 2, i, j };
        assert_eq!(
            Symmetry::ReflectionAndSwap.images(c),
            vec![c, at(2, 3), at(0, 1), at(3, 2)]
        );
        for name in Symmetry::NAMES {
            assert_eq!(Symmetry::named(name).map(|s| s.name()).ok(), Some(name));
        }
        assert!(Symmetry::named("swap").is_err());
    }

    #[test]
    fn union_area_is_exact_with_repeats_and_nesting() {
        // A level-1 cell, its own child, a repeat of it and a level-3 cell elsewhere:
        // 1/4 + 1/64 (by hand).
        let cells = [
            Cell {
                level: 1,
                i: 0,
                j: 0,
            },
            Cell {
                level: 2,
                i: 1,
                j: 1,
            },
            Cell {
                level: 1,
                i: 0,
                j: 0,
            },
            Cell {
                level: 3,
                i: 7,
                j: 7,
            },
        ];
        assert_eq!(union_area(cells), BigRational::new(17.into(), 64.into()));
        assert_eq!(union_area([]), BigRational::new(0.into(), 1.into()));
    }

    #[test]
    fn cell_sides_enclose_the_dyadic_box() {
        // Level 2, i = 1: [-pi + pi/2, 0] exactly; the enclosure must contain both ends.
        let x = Cell::new(2, 1, 3).expect("valid").sides();
        let pi = std::f64::consts::PI;
        assert!(x[0].inf() <= -pi / 2.0 && x[0].sup() >= 0.0 && x[0].sup() < 1e-15);
        assert!(x[1].inf() <= pi / 2.0 && x[1].sup() >= pi);
        assert_eq!(
            Cell::new(3, 5, 6).expect("valid").children()[3].parent(),
            Cell::new(3, 5, 6).ok()
        );
    }
}
