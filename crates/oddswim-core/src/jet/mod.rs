//! Truncated multivariate Taylor polynomials ("jets").
//!
//! `Jet<S, NV, ORD, LEN>` holds the coefficients of every monomial in `NV` variables of total
//! degree <= `ORD`, in graded order (all degree-0, then degree-1, ...), inline in `[S; LEN]`.
//! `LEN` must equal binomial(NV + ORD, NV); this is checked at compile time, since stable Rust
//! cannot yet compute an array length from two other const parameters.
//!
//! Derivatives lower the order by one: after `deriv` the top-degree coefficients are zero and
//! no longer meaningful. Callers that nest brackets keep track of how many degrees stay valid.

use crate::error::Result;
use crate::scalar::Scalar;
use std::ops::{Add, Mul, Neg, Sub};

pub mod tables;

use tables::{binomial, degrees, derivative_table, exponents, product_triples, Triples, NONE};

#[derive(Clone, Debug, PartialEq)]
pub struct Jet<S, const NV: usize, const ORD: usize, const LEN: usize> {
    pub c: [S; LEN],
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Jet<S, NV, ORD, LEN> {
    const LEN_OK: () = assert!(
        LEN == binomial(NV + ORD, NV),
        "LEN must be binomial(NV+ORD, NV)"
    );
    pub const EXPONENTS: [[u8; NV]; LEN] = exponents::<NV, LEN>(ORD);
    pub const DEGREE: [u8; LEN] = degrees(&Self::EXPONENTS);
    // A reference, so the table is promoted to read-only data instead of copied at every use.
    const TRIPLES: &'static Triples = &product_triples(&Self::EXPONENTS, ORD);
    const DERIV: [[(u16, u8); LEN]; NV] = derivative_table(&Self::EXPONENTS, ORD);

    #[inline]
    pub fn constant(value: S) -> Self {
        #[allow(clippy::let_unit_value)]
        let () = Self::LEN_OK;
        let mut c: [S; LEN] = S::zeros();
        c[0] = value;
        Jet { c }
    }

    #[inline]
    pub fn zero() -> Self {
        Self::constant(S::zero())
    }

    /// The variable x_v expanded about `at`: at + (x_v - at).
    pub fn variable(v: usize, at: S) -> Self {
        let mut j = Self::constant(at);
        if ORD >= 1 && v < NV {
            // Degree-1 monomials sit right after the constant, in base-counting order: e_0, e_1, ...
            j.c[1 + v] = S::one();
        }
        j
    }

    #[inline]
    pub fn value(&self) -> &S {
        &self.c[0]
    }

    pub fn scale(&self, s: &S) -> Self {
        Jet {
            c: std::array::from_fn(|i| self.c[i].clone() * s.clone()),
        }
    }

    /// Truncated Cauchy product.
    pub fn mul_jet(&self, other: &Self) -> Self {
        let mut out = Self::zero();
        self.mul_add_into(other, &mut out);
        out
    }

    /// Add self * other into acc (saves the temporary of `acc + self * other`).
    #[inline]
    pub fn mul_add_into(&self, other: &Self, acc: &mut Self) {
        self.mul_add_upto(other, ORD, acc);
    }

    /// Subtract self * other from acc.
    #[inline]
    pub fn mul_sub_into(&self, other: &Self, acc: &mut Self) {
        self.mul_sub_upto(other, ORD, acc);
    }

    /// Add the terms of self * other of degree <= `order` into acc. The triples are sorted by
    /// degree, so these are a prefix of the full product's, in the same order: each kept
    /// coefficient is the full product's, bit for bit.
    #[inline]
    pub fn mul_add_upto(&self, other: &Self, order: usize, acc: &mut Self) {
        let t = Self::TRIPLES;
        for &(i, j, k) in &t.list[..t.starts[order.min(ORD) + 1]] {
            let (i, j, k) = (i as usize, j as usize, k as usize);
            S::mul_add_assign(&mut acc.c[k], &self.c[i], &other.c[j]);
        }
    }

    /// Subtract the terms of self * other of degree <= `order` from acc.
    #[inline]
    pub fn mul_sub_upto(&self, other: &Self, order: usize, acc: &mut Self) {
        let t = Self::TRIPLES;
        for &(i, j, k) in &t.list[..t.starts[order.min(ORD) + 1]] {
            let (i, j, k) = (i as usize, j as usize, k as usize);
            S::mul_sub_assign(&mut acc.c[k], &self.c[i], &other.c[j]);
        }
    }

    /// Add only the degree-d part of self * other into acc, for a `self` whose value is zero:
    /// the products with its constant term (the first of each degree's triples, one per
    /// monomial of degree d) are skipped.
    #[inline]
    pub fn mul_add_degree_into(&self, other: &Self, d: usize, acc: &mut Self) {
        debug_assert!(self.c[0].is_zero());
        let t = Self::TRIPLES;
        for &(i, j, k) in &t.list[t.starts[d] + t.skip_constant[d]..t.starts[d + 1]] {
            let (i, j, k) = (i as usize, j as usize, k as usize);
            S::mul_add_assign(&mut acc.c[k], &self.c[i], &other.c[j]);
        }
    }

    /// Partial derivative in variable v. The top-degree coefficients become zero.
    pub fn deriv(&self, v: usize) -> Self {
        let mut out = Self::zero();
        for m in 0..LEN {
            let (src, f) = Self::DERIV[v][m];
            if src != NONE {
                out.c[m] = self.c[src as usize].clone() * S::from_i64(f as i64);
            }
        }
        out
    }

    /// sin and cos of this jet: with a = value and l = self - a,
    /// sin(a + l) = sin a cos l + cos a sin l, and the series of sin l and cos l stop at l^ORD.
    pub fn sin_cos(&self) -> Result<(Self, Self)> {
        let (sa, ca) = self.c[0].sin_cos()?;
        let mut l = self.clone();
        l.c[0] = S::zero();
        let mut sin_l = Self::zero();
        let mut cos_l = Self::constant(S::one());
        let mut power = Self::constant(S::one());
        let mut factorial = 1i64;
        for n in 1..=ORD {
            power = power.mul_jet(&l);
            factorial *= n as i64;
            let term = power.scale(&(S::one() / S::from_i64(factorial)));
            match n % 4 {
                1 => sin_l = sin_l + term,
                2 => cos_l = cos_l - term,
                3 => sin_l = sin_l - term,
                _ => cos_l = cos_l + term,
            }
        }
        let sin = sin_l.scale(&ca) + cos_l.scale(&sa);
        let cos = cos_l.scale(&ca) - sin_l.scale(&sa);
        Ok((sin, cos))
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Jet<S, NV, ORD, LEN> {
    /// 1 / self = (1/a) sum_n (-h/a)^n with a = value, h = self - a; needs a != 0.
    pub fn recip(&self) -> Self {
        let inv_a = S::one() / self.c[0].clone();
        let mut h = self.scale(&(-inv_a.clone()));
        h.c[0] = S::zero();
        let mut sum = Self::constant(S::one());
        let mut power = Self::constant(S::one());
        for _ in 0..ORD {
            power = power.mul_jet(&h);
            sum = sum + power.clone();
        }
        sum.scale(&inv_a)
    }

    /// The highest total degree with a non-zero coefficient (None for the zero jet).
    pub fn max_degree(&self) -> Option<usize> {
        (0..LEN)
            .filter(|&m| !self.c[m].is_zero())
            .map(|m| Self::DEGREE[m] as usize)
            .max()
    }

    /// This polynomial with every variable v replaced by the jet `args[v]`, truncated at ORD.
    /// The arguments need zero values (a composition of jets about the same base point), so
    /// that no degree is lost to the truncation.
    pub fn compose(&self, args: &[Self; NV]) -> Self {
        debug_assert!(args.iter().all(|a| a.c[0].is_zero()));
        // powers[v][e] = args[v]^e, for e = 0..=ORD.
        let powers: Vec<Vec<Self>> = args
            .iter()
            .map(|a| {
                let mut p = vec![Self::constant(S::one())];
                for e in 1..=ORD {
                    let next = p[e - 1].mul_jet(a);
                    p.push(next);
                }
                p
            })
            .collect();
        let mut out = Self::zero();
        for m in 0..LEN {
            if self.c[m].is_zero() {
                continue;
            }
            let mut term = Self::constant(self.c[m].clone());
            for (v, &e) in Self::EXPONENTS[m].iter().enumerate() {
                if e > 0 {
                    term = term.mul_jet(&powers[v][e as usize]);
                }
            }
            out = out + term;
        }
        out
    }

    /// This jet as one in MV variables, through a table of [`tables::embedding`]: exact, and
    /// much cheaper than computing in MV variables what depends on NV of them only.
    pub fn embed<const MV: usize, const MLEN: usize>(
        &self,
        table: &[usize; LEN],
    ) -> Jet<S, MV, ORD, MLEN> {
        let mut out = Jet::<S, MV, ORD, MLEN>::zero();
        for (m, &to) in table.iter().enumerate() {
            out.c[to] = self.c[m].clone();
        }
        out
    }

    /// The gradient: coefficients of the degree-1 monomials.
    pub fn gradient(&self) -> [S; NV] {
        std::array::from_fn(|v| {
            if ORD >= 1 {
                self.c[1 + v].clone()
            } else {
                S::zero()
            }
        })
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Mul for Jet<S, NV, ORD, LEN> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        self.mul_jet(&o)
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> std::ops::Div
    for Jet<S, NV, ORD, LEN>
{
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        self.mul_jet(&o.recip())
    }
}

/// Jets are scalars themselves, so the generic elimination differentiates determinants.
/// A jet is "zero" for pivoting when its value is: only then can it not be inverted.
impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Scalar
    for Jet<S, NV, ORD, LEN>
{
    fn zero() -> Self {
        Jet::constant(S::zero())
    }
    fn one() -> Self {
        Jet::constant(S::one())
    }
    fn from_i64(n: i64) -> Self {
        Jet::constant(S::from_i64(n))
    }
    fn to_f64(&self) -> f64 {
        self.c[0].to_f64()
    }
    fn is_zero(&self) -> bool {
        self.c[0].is_zero()
    }
    fn sin_cos(&self) -> Result<(Self, Self)> {
        Jet::sin_cos(self)
    }
    fn magnitude(&self) -> f64 {
        self.c[0].magnitude()
    }
    const PRECONDITION: bool = S::PRECONDITION;
    fn lift(x: f64) -> Self {
        Jet::constant(S::lift(x))
    }
    /// Every coefficient indeterminate: a jet whose value alone were unknown would claim a
    /// known (zero) gradient.
    fn indeterminate() -> Self {
        Jet {
            c: std::array::from_fn(|_| S::indeterminate()),
        }
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Add for Jet<S, NV, ORD, LEN> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut c = self.c;
        for (a, b) in c.iter_mut().zip(o.c) {
            *a = a.clone() + b;
        }
        Jet { c }
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Sub for Jet<S, NV, ORD, LEN> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut c = self.c;
        for (a, b) in c.iter_mut().zip(o.c) {
            *a = a.clone() - b;
        }
        Jet { c }
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Neg for Jet<S, NV, ORD, LEN> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Jet {
            c: self.c.map(|a| -a),
        }
    }
}

impl<S: Scalar, const NV: usize, const ORD: usize, const LEN: usize> Mul for &Jet<S, NV, ORD, LEN> {
    type Output = Jet<S, NV, ORD, LEN>;
    #[inline]
    fn mul(self, o: Self) -> Jet<S, NV, ORD, LEN> {
        self.mul_jet(o)
    }
}
