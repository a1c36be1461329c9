//! Double-double arithmetic: an unevaluated sum hi + lo of two f64, about 32 significant digits.
//!
//! Error-free transformations (Knuth's two-sum, and the product through a fused multiply-add)
//! carry the rounding error of each f64 operation into the low word.

use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DD {
    pub hi: f64,
    pub lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// pi/2 as a double-double (hi, lo): 1.57079632679489661923132169163975144...
const HALF_PI: DD = DD {
    hi: std::f64::consts::FRAC_PI_2,
    lo: 6.123_233_995_736_766e-17,
};

impl DD {
    pub const ZERO: DD = DD { hi: 0.0, lo: 0.0 };
    pub const ONE: DD = DD { hi: 1.0, lo: 0.0 };

    #[inline]
    pub const fn from_f64(x: f64) -> DD {
        DD { hi: x, lo: 0.0 }
    }

    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    #[inline]
    pub fn abs(self) -> DD {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }

    pub fn is_finite(self) -> bool {
        self.hi.is_finite() && self.lo.is_finite()
    }

    /// Scale by a power of two: exact.
    #[inline]
    fn ldexp(self, s: f64) -> DD {
        DD {
            hi: self.hi * s,
            lo: self.lo * s,
        }
    }

    /// sin and cos by reduction modulo pi/2 and a Taylor series on |r| <= pi/8 after halving,
    /// then the double-angle formulas. Accurate to a few units of 1e-32 for |x| below 1e4.
    pub fn sin_cos(self) -> (DD, DD) {
        let n = (self.to_f64() / HALF_PI.hi).round();
        let r = self - HALF_PI * DD::from_f64(n);
        // Halve twice so the series converges fast, then undo with double-angle steps.
        let h = r.ldexp(0.25);
        let h2 = h * h;
        let (mut s, mut c) = (DD::ZERO, DD::ZERO);
        // Horner evaluation of the odd and even Taylor series, 11 terms each: |h| <= pi/16, so
        // the first term left out is below 1e-40 of the sum. Multiplying by the reciprocals
        // instead of dividing by (k + 1)(k + 2) halves the cost.
        let recip = series_reciprocals();
        let mut k = 21usize;
        loop {
            // s <- h^1/1! ... using s = h * (1 - h2/(2*3) (1 - h2/(4*5) (...)))
            s = DD::ONE - h2 * s * recip[k];
            if k == 1 {
                break;
            }
            k -= 2;
        }
        let mut sin_h = h * s;
        for k in (0..=20).rev().step_by(2) {
            c = DD::ONE - h2 * c * recip[k];
        }
        let mut cos_h = c;
        for _ in 0..2 {
            let s2 = (sin_h * cos_h).ldexp(2.0);
            let c2 = cos_h * cos_h - sin_h * sin_h;
            sin_h = s2;
            cos_h = c2;
        }
        let (s, c) = (sin_h, cos_h);
        match (n as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        }
    }
}

/// 1 / ((k + 1)(k + 2)) in double-double, k = 0..=21: the ratios of the sine and cosine
/// series' terms.
fn series_reciprocals() -> &'static [DD; 22] {
    static TABLE: std::sync::OnceLock<[DD; 22]> = std::sync::OnceLock::new();
    TABLE
        .get_or_init(|| std::array::from_fn(|k| DD::ONE / DD::from_f64(((k + 1) * (k + 2)) as f64)))
}

impl fmt::Display for DD {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:e}{:+e}", self.hi, self.lo)
    }
}

impl PartialOrd for DD {
    fn partial_cmp(&self, other: &DD) -> Option<Ordering> {
        match self.hi.partial_cmp(&other.hi) {
            Some(Ordering::Equal) => self.lo.partial_cmp(&other.lo),
            o => o,
        }
    }
}

impl Neg for DD {
    type Output = DD;
    #[inline]
    fn neg(self) -> DD {
        DD {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Add for DD {
    type Output = DD;
    #[inline]
    fn add(self, b: DD) -> DD {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        DD { hi, lo }
    }
}

impl Sub for DD {
    type Output = DD;
    #[inline]
    fn sub(self, b: DD) -> DD {
        self + (-b)
    }
}

impl Mul for DD {
    type Output = DD;
    #[inline]
    fn mul(self, b: DD) -> DD {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        DD { hi, lo }
    }
}

impl Div for DD {
    type Output = DD;
    #[inline]
    fn div(self, b: DD) -> DD {
        // Three steps of long division, each exact up to the next remainder.
        let q1 = self.hi / b.hi;
        let r = self - b * DD::from_f64(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * DD::from_f64(q2);
        let q3 = r.hi / b.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        DD { hi, lo } + DD::from_f64(q3)
    }
}

impl AddAssign for DD {
    fn add_assign(&mut self, b: DD) {
        *self = *self + b;
    }
}
impl SubAssign for DD {
    fn sub_assign(&mut self, b: DD) {
        *self = *self - b;
    }
}
impl MulAssign for DD {
    fn mul_assign(&mut self, b: DD) {
        *self = *self * b;
    }
}
