//! The number types one implementation runs on: f64 (fast), double-double (near Sigma) and
//! `BigRational` (exact at the straight shape, where every sine and cosine is rational).

use crate::dd::DD;
use crate::error::{Error, Result};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};
use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

pub trait Scalar:
    Clone
    + Debug
    + PartialEq
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn zero() -> Self;
    fn one() -> Self;
    fn from_i64(n: i64) -> Self;
    fn to_f64(&self) -> f64;
    fn is_zero(&self) -> bool;
    /// sin and cos of this value; the rational type only accepts 0.
    fn sin_cos(&self) -> Result<(Self, Self)>;
    /// An array of zeros (f64 overrides this with a plain fill).
    fn zeros<const N: usize>() -> [Self; N] {
        std::array::from_fn(|_| Self::zero())
    }
    /// Magnitude used to choose pivots; any monotone proxy of |x| will do.
    fn magnitude(&self) -> f64 {
        self.to_f64().abs()
    }
    /// Whether the linear algebra should precondition by an f64 approximate inverse: for
    /// enclosure types, where elimination would otherwise inflate the widths.
    const PRECONDITION: bool = false;
    /// An f64 as this type, exactly. The preconditioned types and the float coefficients of
    /// Taylor models need it; the default (truncation to an i64) serves only types that never
    /// do.
    fn lift(x: f64) -> Self {
        Self::from_i64(x as i64)
    }
    /// The result of an undefined operation (a non-finite pivot): NaN, or the whole line for
    /// intervals, so that it is never mistaken for a number.
    fn indeterminate() -> Self;
    /// acc + a b and acc - a b, in place: the jets' inner loops. Types that are costly to copy
    /// (Taylor models) work from the references instead of the clones.
    #[inline]
    fn mul_add_assign(acc: &mut Self, a: &Self, b: &Self) {
        *acc = acc.clone() + a.clone() * b.clone();
    }
    #[inline]
    fn mul_sub_assign(acc: &mut Self, a: &Self, b: &Self) {
        *acc = acc.clone() - a.clone() * b.clone();
    }
}

impl Scalar for f64 {
    #[inline]
    fn zero() -> f64 {
        0.0
    }
    #[inline]
    fn one() -> f64 {
        1.0
    }
    #[inline]
    fn from_i64(n: i64) -> f64 {
        n as f64
    }
    #[inline]
    fn zeros<const N: usize>() -> [f64; N] {
        [0.0; N]
    }
    #[inline]
    fn to_f64(&self) -> f64 {
        *self
    }
    #[inline]
    fn is_zero(&self) -> bool {
        *self == 0.0
    }
    #[inline]
    fn sin_cos(&self) -> Result<(f64, f64)> {
        Ok(f64::sin_cos(*self))
    }
    fn indeterminate() -> f64 {
        f64::NAN
    }
    #[inline]
    fn lift(x: f64) -> f64 {
        x
    }
}

impl Scalar for DD {
    #[inline]
    fn zero() -> DD {
        DD::ZERO
    }
    #[inline]
    fn one() -> DD {
        DD::ONE
    }
    #[inline]
    fn from_i64(n: i64) -> DD {
        // Exact for |n| < 2^53, which covers every constant of the model.
        DD::from_f64(n as f64)
    }
    #[inline]
    fn to_f64(&self) -> f64 {
        DD::to_f64(*self)
    }
    #[inline]
    fn is_zero(&self) -> bool {
        self.hi == 0.0 && self.lo == 0.0
    }
    #[inline]
    fn sin_cos(&self) -> Result<(DD, DD)> {
        Ok(DD::sin_cos(*self))
    }
    fn indeterminate() -> DD {
        DD::from_f64(f64::NAN)
    }
    fn lift(x: f64) -> DD {
        DD::from_f64(x)
    }
}

impl Scalar for BigRational {
    fn zero() -> Self {
        <BigRational as Zero>::zero()
    }
    fn one() -> Self {
        BigRational::from_integer(BigInt::from(1))
    }
    fn from_i64(n: i64) -> Self {
        BigRational::from_integer(BigInt::from(n))
    }
    fn to_f64(&self) -> f64 {
        ToPrimitive::to_f64(self).unwrap_or(f64::NAN)
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn sin_cos(&self) -> Result<(Self, Self)> {
        if Zero::is_zero(self) {
            Ok((<Self as Scalar>::zero(), <Self as Scalar>::one()))
        } else {
            Err(Error::NotExactlyRepresentable(self.to_string()))
        }
    }
    fn magnitude(&self) -> f64 {
        // Any non-zero pivot is exact; prefer larger ones only as a tie-break.
        if Zero::is_zero(self) {
            0.0
        } else {
            ToPrimitive::to_f64(&num_traits::Signed::abs(self)).unwrap_or(f64::MAX)
        }
    }
    /// Never needed: every rational pivot is finite. Zero keeps the type total.
    fn indeterminate() -> Self {
        <Self as Scalar>::zero()
    }
}
