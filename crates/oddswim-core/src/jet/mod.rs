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

mod tables;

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

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    type J23 = Jet<f64, 2, 3, 10>;
    type J32 = Jet<f64, 3, 2, 10>;

    /// Position of an exponent vector in the layout (out of range, so indexing fails, if absent).
    fn index(e: [u8; 2]) -> usize {
        J23::EXPONENTS
            .iter()
            .position(|&f| f == e)
            .unwrap_or(usize::MAX)
    }

    #[test]
    fn layout_is_graded() {
        assert_eq!(J23::EXPONENTS[0], [0, 0]);
        assert_eq!(J23::EXPONENTS[1], [1, 0]);
        assert_eq!(J23::EXPONENTS[2], [0, 1]);
        assert_eq!(J23::DEGREE, [0, 1, 1, 2, 2, 2, 3, 3, 3, 3]);
        assert_eq!(J32::DEGREE, [0, 1, 1, 1, 2, 2, 2, 2, 2, 2]);
    }

    #[test]
    fn product_of_polynomials_matches_hand_expansion() {
        // (1 + x + 2y)(3 - y + x y) = 3 + 3x + 5y + x y... truncated at degree 3:
        // 3 + 3x + 6y - y - xy + x y + x^2 y + 2 x y^2 - 2 y^2
        let x = J23::variable(0, 0.0);
        let y = J23::variable(1, 0.0);
        let one = J23::constant(1.0);
        let a = one.clone() + x.clone() + y.scale(&2.0);
        let b = J23::constant(3.0) - y.clone() + &x * &y;
        let p = &a * &b;
        let get = |e: [u8; 2]| p.c[index(e)];
        assert_eq!(get([0, 0]), 3.0);
        assert_eq!(get([1, 0]), 3.0);
        assert_eq!(get([0, 1]), 5.0);
        assert_eq!(get([1, 1]), 0.0);
        assert_eq!(get([0, 2]), -2.0);
        assert_eq!(get([2, 1]), 1.0);
        assert_eq!(get([1, 2]), 2.0);
    }

    #[test]
    fn sin_cos_are_exact_taylor_coefficients_in_rationals() -> Result<()> {
        type JQ = Jet<BigRational, 1, 5, 6>;
        let two = <BigRational as Scalar>::from_i64(2);
        let x = JQ::variable(0, <BigRational as Scalar>::zero()).scale(&two);
        let (s, c) = x.sin_cos()?;
        // sin 2x = 2x - 8x^3/6 + 32x^5/120, cos 2x = 1 - 2x^2 + 16 x^4/24.
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        assert_eq!(
            s.c.to_vec(),
            vec![q(0, 1), q(2, 1), q(0, 1), q(-4, 3), q(0, 1), q(4, 15)]
        );
        assert_eq!(
            c.c.to_vec(),
            vec![q(1, 1), q(0, 1), q(-2, 1), q(0, 1), q(2, 3), q(0, 1)]
        );
        Ok(())
    }

    #[test]
    fn sin_cos_jet_matches_finite_differences_off_zero() -> Result<()> {
        let a = 0.7;
        let x = J23::variable(0, a) + J23::variable(1, 0.0).scale(&2.0);
        let (s, _) = x.sin_cos()?;
        // d/dy sin(x + 2y) = 2 cos(a); d^2/dx dy = -2 sin(a): coefficient of xy is -2 sin a.
        assert!((s.c[2] - 2.0 * a.cos()).abs() < 1e-15);
        assert!((s.c[4] + 2.0 * a.sin()).abs() < 1e-15);
        // x^3 coefficient of sin: -cos(a)/6
        assert!((s.c[index([3, 0])] + a.cos() / 6.0).abs() < 1e-15);
        Ok(())
    }

    #[test]
    fn reciprocal_times_self_is_one() {
        let x = J23::variable(0, 0.3);
        let y = J23::variable(1, -0.2);
        let p = J23::constant(2.0) + &x * &y + y.clone();
        let one = &p * &p.recip();
        assert!((one.c[0] - 1.0).abs() < 1e-15);
        assert!(one.c[1..].iter().all(|v| v.abs() < 1e-14), "{:?}", one.c);
    }

    #[test]
    fn derivative_lowers_degree() {
        let x = J23::variable(0, 0.0);
        let y = J23::variable(1, 0.0);
        let p = &(&x * &x) * &y; // x^2 y
        let d = p.deriv(0); // 2 x y
        assert_eq!(d.c[index([1, 1])], 2.0);
        assert_eq!(d.c.iter().filter(|v| **v != 0.0).count(), 1);
    }
}
