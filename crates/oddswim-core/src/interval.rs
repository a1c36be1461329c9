//! Outward-rounded intervals as a [`Scalar`]. With them the generic jets, fields, brackets and
//! determinants give rigorous enclosures over boxes of shapes, with no second implementation of
//! the model.
//!
//! The arithmetic (+, -, *, /, and the rounding) is inari's. Sine and cosine, which inari has
//! only with GMP, are enclosed here by Taylor polynomials with a Lagrange remainder, evaluated
//! in inari's arithmetic: nothing in this file rounds by hand.

use crate::error::Result;
use crate::scalar::Scalar;
use inari::{const_interval, Interval};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, ToPrimitive};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A closed interval of reals (never empty in this crate: division by an interval holding 0
/// gives the whole line, not inari's empty set for [0, 0]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iv(pub Interval);

const ONE: Interval = const_interval!(1.0, 1.0);
const UNIT: Interval = const_interval!(-1.0, 1.0);
/// Terms of the Taylor polynomials of sin and cos on [-pi/4, pi/4] (a little more after
/// rounding): the remainder is below 0.8^21 / 21! < 1e-21.
const TAYLOR_TERMS: usize = 10;

impl Iv {
    pub const ENTIRE: Iv = Iv(Interval::ENTIRE);

    /// The single point x (every f64 is exact).
    pub fn point(x: f64) -> Iv {
        Iv::new(x, x)
    }

    /// [lo, hi]; the whole line unless lo <= hi are both non-NaN.
    pub fn new(lo: f64, hi: f64) -> Iv {
        Iv(Interval::try_from((lo, hi)).unwrap_or(Interval::ENTIRE))
    }

    pub fn inf(&self) -> f64 {
        self.0.inf()
    }
    pub fn sup(&self) -> f64 {
        self.0.sup()
    }
    pub fn mid(&self) -> f64 {
        self.0.mid()
    }
    /// The largest |x| over the interval.
    pub fn mag(&self) -> f64 {
        self.0.mag()
    }
    pub fn contains_zero(&self) -> bool {
        self.0.contains(0.0)
    }
    pub fn is_bounded(&self) -> bool {
        self.inf().is_finite() && self.sup().is_finite()
    }
    pub fn hull(self, other: Iv) -> Iv {
        Iv(self.0.convex_hull(other.0))
    }
    /// The common part of two enclosures of one value; None if they are disjoint.
    pub fn intersect(self, other: Iv) -> Option<Iv> {
        let i = self.0.intersection(other.0);
        (!i.is_empty()).then_some(Iv(i))
    }
    /// An enclosure of the rational q (its numerator and denominator rounded outwards).
    pub fn from_rational(q: &BigRational) -> Iv {
        Iv(enclose_integer(q.numer()).0) / Iv(enclose_integer(q.denom()).0)
    }
}

/// An integer as an interval: exact when it is an f64, else the two neighbours of the nearest.
fn enclose_integer(n: &BigInt) -> Iv {
    match n.to_f64() {
        Some(f) if f.is_finite() => {
            if BigInt::from_f64(f).as_ref() == Some(n) {
                Iv::point(f)
            } else {
                Iv::new(f.next_down(), f.next_up())
            }
        }
        _ => Iv::ENTIRE,
    }
}

/// sin and cos of the thin interval y, |y| <= 0.8, by Taylor polynomials at 0 plus the Lagrange
/// remainder |y|^(2N+1) / (2N+1)! (sin) and |y|^(2N) / (2N)! (cos).
fn taylor_sin_cos(y: Interval) -> (Interval, Interval) {
    let y2 = y * y;
    let (mut sin, mut cos) = (y, ONE);
    let (mut ts, mut tc) = (y, ONE);
    let mut y_pow = ONE;
    let mut factorial = ONE;
    for j in 0..TAYLOR_TERMS {
        let n = (2 * j) as f64;
        if j + 1 < TAYLOR_TERMS {
            ts = -(ts * y2) / Iv::point((n + 2.0) * (n + 3.0)).0;
            tc = -(tc * y2) / Iv::point((n + 1.0) * (n + 2.0)).0;
            sin += ts;
            cos += tc;
        }
        y_pow *= y2;
        factorial *= Iv::point((n + 1.0) * (n + 2.0)).0;
    }
    // y_pow = y^(2N) and factorial = (2N)!: the remainders of cos (degree 2N) and sin (2N + 1).
    let rc = Iv::point(y_pow.mag()).0 / factorial;
    let rs = rc * Iv::point(y.mag()).0 / Iv::point((2 * TAYLOR_TERMS + 1) as f64).0;
    let bound = |r: Interval| Iv::new(-r.sup(), r.sup()).0;
    (sin + bound(rs), cos + bound(rc))
}

/// Rigorous sin and cos over x: the point m = mid(x) by Taylor after reduction by pi/2, then
/// the addition formula with t = x - m, using cos t in [1 - t^2/2, 1] and sin t / t in
/// [1 - t^2/6, 1], which hold for every real t.
// `!(a <= b)` is meant: it is also true for NaN, which must take the safe branch.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn sin_cos_interval(x: Interval) -> (Interval, Interval) {
    if !(x.wid() <= 1.0) {
        return (UNIT, UNIT);
    }
    let m = x.mid();
    let quarters = (m / std::f64::consts::FRAC_PI_2).round();
    if !(quarters.abs() < 1e6) {
        return (UNIT, UNIT);
    }
    let y = Iv::point(m).0 - Interval::FRAC_PI_2 * Iv::point(quarters).0;
    if !(y.mag() <= 0.8) {
        return (UNIT, UNIT);
    }
    let (sy, cy) = taylor_sin_cos(y);
    // m = y + quarters pi/2: rotate (sin y, cos y) by that many quarter turns.
    let (s, c) = match (quarters as i64).rem_euclid(4) {
        0 => (sy, cy),
        1 => (cy, -sy),
        2 => (-sy, -cy),
        _ => (-cy, sy),
    };
    let t = x - Iv::point(m).0;
    let t2 = Iv::point(t.mag()).0 * Iv::point(t.mag()).0;
    let cos_t = (ONE - t2 / Iv::point(2.0).0).convex_hull(ONE);
    let sin_t = t * (ONE - t2 / Iv::point(6.0).0).convex_hull(ONE);
    (
        (s * cos_t + c * sin_t).intersection(UNIT),
        (c * cos_t - s * sin_t).intersection(UNIT),
    )
}

impl Add for Iv {
    type Output = Iv;
    #[inline]
    fn add(self, o: Iv) -> Iv {
        Iv(self.0 + o.0)
    }
}
impl Sub for Iv {
    type Output = Iv;
    #[inline]
    fn sub(self, o: Iv) -> Iv {
        Iv(self.0 - o.0)
    }
}
impl Mul for Iv {
    type Output = Iv;
    #[inline]
    fn mul(self, o: Iv) -> Iv {
        Iv(self.0 * o.0)
    }
}
impl Div for Iv {
    type Output = Iv;
    /// A divisor holding 0 gives the whole line (inari gives the empty set for [0, 0], which
    /// would make every later test pass vacuously).
    #[inline]
    fn div(self, o: Iv) -> Iv {
        if o.0.contains(0.0) || o.0.is_empty() {
            Iv::ENTIRE
        } else {
            Iv(self.0 / o.0)
        }
    }
}
impl Neg for Iv {
    type Output = Iv;
    #[inline]
    fn neg(self) -> Iv {
        Iv(-self.0)
    }
}

impl Scalar for Iv {
    #[inline]
    fn zero() -> Iv {
        Iv::point(0.0)
    }
    #[inline]
    fn one() -> Iv {
        Iv(ONE)
    }
    fn from_i64(n: i64) -> Iv {
        enclose_integer(&BigInt::from(n))
    }
    fn to_f64(&self) -> f64 {
        self.mid()
    }
    /// Only the point 0: an interval that merely holds 0 is not known to be zero.
    fn is_zero(&self) -> bool {
        self.inf() == 0.0 && self.sup() == 0.0
    }
    fn sin_cos(&self) -> Result<(Iv, Iv)> {
        let (s, c) = sin_cos_interval(self.0);
        Ok((Iv(s), Iv(c)))
    }
    /// The largest |x|: a pivot is chosen by it, and only the point 0 has magnitude 0.
    fn magnitude(&self) -> f64 {
        self.mag()
    }
    const PRECONDITION: bool = true;
    fn lift(x: f64) -> Iv {
        Iv::point(x)
    }
    fn indeterminate() -> Iv {
        Iv::ENTIRE
    }
}
