//! Taylor models: a polynomial in the offset h from a box centre, with interval coefficients,
//! plus an interval remainder, valid for every h in the box [-rad, rad]^2.
//!
//! Plain interval evaluation of the bracket family over a box loses the correlation between
//! its many uses of alpha: measured, a box of width 1e-8 already gave det L a relative width of
//! 1e-2, and boxes wider than 1e-5 gave the whole line. A Taylor model carries the dependence
//! on h exactly up to degree N, so that only the remainder and the rounding are intervals. It is
//! a [`Scalar`], so the same generic jets, fields and brackets run on it.
//!
//! Every operation is enclosed: products move their terms of degree > N into the remainder
//! with a bound by degree, 1/x and sin/cos use their Taylor polynomials with a Lagrange
//! remainder, and all arithmetic is inari's outward-rounded arithmetic.

use crate::error::Result;
use crate::interval::Iv;
use crate::jet::Jet;
use crate::scalar::Scalar;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A Taylor model of degree N in the two offsets; L = (N + 1)(N + 2) / 2.
#[derive(Clone, Debug, PartialEq)]
pub struct Tm<const N: usize, const L: usize> {
    pub poly: Jet<Iv, 2, N, L>,
    pub rem: Iv,
    /// The half-widths of the box (0 for a model that does not depend on h).
    pub rad: [f64; 2],
}

impl<const N: usize, const L: usize> Tm<N, L> {
    pub fn constant(value: Iv) -> Self {
        Tm {
            poly: Jet::constant(value),
            rem: Iv::zero(),
            rad: [0.0; 2],
        }
    }

    /// centre + h_v over the box [-rad, rad]^2.
    pub fn variable(v: usize, centre: f64, rad: [f64; 2]) -> Self {
        Tm {
            poly: Jet::variable(v, Iv::point(centre)),
            rem: Iv::zero(),
            rad,
        }
    }

    fn radius_with(&self, o: &Self) -> [f64; 2] {
        [self.rad[0].max(o.rad[0]), self.rad[1].max(o.rad[1])]
    }

    /// Upper bounds of |degree-d part| over the box, d = 0..=N: (sum of |coefficients| of
    /// degree d) rho^d, with rho the larger half-width.
    fn graded_bounds(&self, rad: &[f64; 2]) -> [f64; 32] {
        let mut sums = [Iv::zero(); 32];
        for (m, &d) in Jet::<Iv, 2, N, L>::DEGREE.iter().enumerate() {
            let c = self.poly.c[m];
            if !c.is_zero() {
                sums[d as usize] = sums[d as usize] + Iv::point(c.mag());
            }
        }
        let rho = Iv::point(rad[0].max(rad[1]));
        let mut out = [0.0; 32];
        let mut power = Iv::one();
        for d in 0..=N {
            out[d] = (sums[d] * power).sup();
            power = power * rho;
        }
        out
    }

    /// An enclosure of the polynomial part over the box: the constant plus the exact range of
    /// the linear part plus [-B, B] for the rest.
    fn poly_bound(&self, rad: &[f64; 2]) -> Iv {
        self.poly_bound_from(rad, &self.graded_bounds(rad))
    }

    fn poly_bound_from(&self, rad: &[f64; 2], g: &[f64; 32]) -> Iv {
        if N == 0 {
            return self.poly.c[0];
        }
        let linear = Iv::point(self.poly.c[1].mag()) * Iv::point(rad[0])
            + Iv::point(self.poly.c[2].mag()) * Iv::point(rad[1]);
        let higher = (2..=N).fold(Iv::zero(), |a, d| a + Iv::point(g[d]));
        let spread = (linear + higher).sup();
        self.poly.c[0] + Iv::new(-spread, spread)
    }

    /// A model built from constants only: its polynomial is its constant term.
    fn is_constant(&self) -> bool {
        self.rad == [0.0; 2]
    }

    /// An enclosure of the model over its box.
    pub fn bound(&self) -> Iv {
        self.poly_bound(&self.rad) + self.rem
    }

    /// The model minus its constant term (a model that vanishes at the centre, up to rem).
    fn without_constant(&self) -> Self {
        let mut t = self.clone();
        t.poly.c[0] = Iv::zero();
        t
    }

    fn whole_line(rad: [f64; 2]) -> Self {
        Tm {
            poly: Jet::zero(),
            rem: Iv::ENTIRE,
            rad,
        }
    }

    /// sum_k coeffs[k] t^k for k = 0..=N over a model t with no constant term, plus
    /// [-tail, tail]: the caller's bound of the series beyond degree N.
    fn series(t: &Self, coeffs: &[Iv], tail: f64) -> Self {
        let mut out = Self::constant(coeffs[0]);
        out.rad = t.rad;
        let mut power = Self::constant(Iv::one());
        for c in coeffs.iter().skip(1) {
            power = power * t.clone();
            out = out + power.scale(*c);
        }
        out.rem = out.rem + Iv::new(-tail, tail);
        out
    }

    fn scale(&self, s: Iv) -> Self {
        Tm {
            poly: self.poly.scale(&s),
            rem: self.rem * s,
            rad: self.rad,
        }
    }
}

/// Lagrange bound B^(n) / n! of a Taylor remainder of order n for |t| <= B, derivatives <= 1.
fn lagrange_tail(bound: f64, n: usize) -> f64 {
    let mut t = Iv::one();
    for k in 1..=n {
        t = t * Iv::point(bound) / Iv::point(k as f64);
    }
    t.sup()
}

impl<const N: usize, const L: usize> Add for Tm<N, L> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let rad = self.radius_with(&o);
        Tm {
            poly: self.poly + o.poly,
            rem: self.rem + o.rem,
            rad,
        }
    }
}

impl<const N: usize, const L: usize> Sub for Tm<N, L> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        let rad = self.radius_with(&o);
        Tm {
            poly: self.poly - o.poly,
            rem: self.rem - o.rem,
            rad,
        }
    }
}

impl<const N: usize, const L: usize> Neg for Tm<N, L> {
    type Output = Self;
    fn neg(self) -> Self {
        Tm {
            poly: -self.poly,
            rem: -self.rem,
            rad: self.rad,
        }
    }
}

impl<const N: usize, const L: usize> Mul for Tm<N, L> {
    type Output = Self;
    /// (P + Rp)(Q + Rq) = [PQ]_N + (the terms of PQ above degree N) + P Rq + Q Rp + Rp Rq.
    fn mul(self, o: Self) -> Self {
        // A constant factor (the model's many parameters and zeros) only scales.
        if self.is_constant() && self.rem.is_zero() {
            return o.scale(self.poly.c[0]);
        }
        if o.is_constant() && o.rem.is_zero() {
            return self.scale(o.poly.c[0]);
        }
        let rad = self.radius_with(&o);
        let poly = self.poly.mul_jet(&o.poly);
        let (gp, gq) = (self.graded_bounds(&rad), o.graded_bounds(&rad));
        let mut dropped = Iv::zero();
        for d in 1..=N {
            for e in (N + 1 - d)..=N {
                dropped = dropped + Iv::point(gp[d]) * Iv::point(gq[e]);
            }
        }
        let dropped = dropped.sup();
        let (bp, bq) = (
            self.poly_bound_from(&rad, &gp),
            o.poly_bound_from(&rad, &gq),
        );
        let rem = Iv::new(-dropped, dropped) + bp * o.rem + bq * self.rem + self.rem * o.rem;
        Tm { poly, rem, rad }
    }
}

impl<const N: usize, const L: usize> Div for Tm<N, L> {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // a / b = a * (1 / b)
    fn div(self, o: Self) -> Self {
        self * o.recip()
    }
}

impl<const N: usize, const L: usize> Tm<N, L> {
    /// 1/(a + t) = (1/a) sum_k (-t/a)^k, whose tail beyond degree N is bounded by
    /// B^(N+1) / (1 - B) for B = max |t/a| < 1.
    // `!(b < 0.5)` is meant: it also rejects NaN.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn recip(&self) -> Self {
        let a = self.poly.c[0];
        let inv_a = Iv::one() / a;
        if !inv_a.is_bounded() {
            return Self::whole_line(self.rad);
        }
        let u = self.without_constant().scale(inv_a);
        let b = u.bound().mag();
        if !(b < 0.5) {
            return Self::whole_line(self.rad);
        }
        let mut tail = Iv::one();
        for _ in 0..=N {
            tail = tail * Iv::point(b);
        }
        let tail = (tail / (Iv::one() - Iv::point(b))).sup();
        let coeffs: Vec<Iv> = (0..=N)
            .map(|k| if k % 2 == 0 { Iv::one() } else { -Iv::one() })
            .collect();
        Self::series(&u, &coeffs, tail).scale(inv_a)
    }

    /// sin and cos of a + t from those of a (interval) and the series of sin t and cos t.
    pub fn sin_cos_model(&self) -> (Self, Self) {
        let (sa, ca) = match self.poly.c[0].sin_cos() {
            Ok(v) => v,
            Err(_) => return (Self::whole_line(self.rad), Self::whole_line(self.rad)),
        };
        let t = self.without_constant();
        let b = t.bound().mag();
        if !b.is_finite() {
            return (Self::whole_line(self.rad), Self::whole_line(self.rad));
        }
        let mut fact = Iv::one();
        let mut sin_c = vec![Iv::zero()];
        let mut cos_c = vec![Iv::one()];
        for k in 1..=N {
            fact = fact * Iv::point(k as f64);
            let c = Iv::one() / fact;
            let (s, co) = match k % 4 {
                1 => (c, Iv::zero()),
                2 => (Iv::zero(), -c),
                3 => (-c, Iv::zero()),
                _ => (Iv::zero(), c),
            };
            sin_c.push(s);
            cos_c.push(co);
        }
        let tail = lagrange_tail(b, N + 1);
        let sin_t = Self::series(&t, &sin_c, tail);
        let cos_t = Self::series(&t, &cos_c, tail);
        (
            sin_t.scale(ca) + cos_t.scale(sa),
            cos_t.scale(ca) - sin_t.scale(sa),
        )
    }
}

impl<const N: usize, const L: usize> Scalar for Tm<N, L> {
    fn zero() -> Self {
        Self::constant(Iv::zero())
    }
    fn one() -> Self {
        Self::constant(Iv::one())
    }
    fn from_i64(n: i64) -> Self {
        Self::constant(Iv::from_i64(n))
    }
    fn to_f64(&self) -> f64 {
        self.poly.c[0].mid()
    }
    fn is_zero(&self) -> bool {
        self.rem.is_zero() && self.poly.c.iter().all(|c| c.is_zero())
    }
    fn sin_cos(&self) -> Result<(Self, Self)> {
        Ok(self.sin_cos_model())
    }
    /// The largest |x| over the box: only the exact zero model has magnitude 0.
    fn magnitude(&self) -> f64 {
        self.bound().mag()
    }
    const PRECONDITION: bool = true;
    fn lift(x: f64) -> Self {
        Self::constant(Iv::point(x))
    }
    fn indeterminate() -> Self {
        Self::whole_line([0.0; 2])
    }
}
