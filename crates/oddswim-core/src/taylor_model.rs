//! Taylor models: a polynomial in normalised offsets s in [-1, 1]^NV from a box centre (the
//! box is c + r s, with per-variable half-widths r) plus an interval remainder, valid for every
//! s. Normalising lets one bound |s^k| <= 1 serve boxes of any aspect, such as a small box of
//! shapes times a wide slab of drag ratios.
//!
//! Plain interval evaluation of the bracket family over a box loses the correlation between
//! its many uses of alpha: measured, a box of width 1e-8 already gave det L a relative width of
//! 1e-2, and boxes wider than 1e-5 gave the whole line. A Taylor model carries the dependence
//! on s exactly up to degree N, so that only the remainder and the rounding are intervals. It is
//! a [`Scalar`], so the same generic jets, fields and brackets run on it.
//!
//! Two kinds of coefficient ([`Coefficient`]):
//! - [`Iv`], the reference: every coefficient is an inari interval, so each coefficient
//!   operation is rounded outwards by the library itself.
//! - `f64`, the fast kind: coefficients are floats computed in round-to-nearest, and a bound of
//!   their rounding errors is swept into the remainder (the scheme of COSY's floating-point
//!   Taylor models). The bounds rest on three textbook facts about IEEE round-to-nearest with
//!   unit roundoff u = 2^-53 (Higham, *Accuracy and Stability of Numerical Algorithms*,
//!   2nd ed., Thm 2.2, eq. (2.5) and eq. (3.4)); every bound is a sum or product of
//!   nonnegative floats, evaluated in f64 with each operation rounded up (`add_up`, `mul_up`):
//!   1. a computed sum or difference c = fl(a + b) is off by at most u |c| (sums are exact in
//!      the subnormal range);
//!   2. a computed product is off by at most u |ab| + eta / 2, eta = 2^-1074, and an inner
//!      product of n terms by at most gamma_n sum |a_i b_i| + n eta, gamma_n = n u / (1 - n u);
//!   3. a computed sum s of n <= 2^12 nonnegative floats satisfies exact <= s (1 + 2^-40).
//!
//! Either way, products move their terms of degree > N into the remainder with a bound by
//! degree, and 1/x and sin/cos use their Taylor polynomials with a Lagrange remainder.

use crate::error::Result;
use crate::interval::Iv;
use crate::jet::Jet;
use crate::scalar::Scalar;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The coefficients of a Taylor model, and who accounts for their rounding.
pub trait Coefficient: Scalar + Copy {
    /// Round-to-nearest coefficients whose rounding errors the model bounds in its remainder.
    const SWEEPS_ROUNDING: bool;
    /// The coefficient as an interval (exact for a float).
    fn to_iv(self) -> Iv;
    /// v = c + r: a coefficient and the interval left over for the remainder.
    fn split(v: Iv) -> (Self, Iv);
    /// An upper bound of |c|.
    fn mag(self) -> f64;
    /// Upper bounds, for d = 0..=N, of the sum of |coefficients| of degree d.
    fn degree_sums<const NV: usize, const N: usize, const L: usize>(
        p: &Jet<Self, NV, N, L>,
    ) -> [f64; 32];
}

impl Coefficient for Iv {
    const SWEEPS_ROUNDING: bool = false;
    fn to_iv(self) -> Iv {
        self
    }
    fn split(v: Iv) -> (Iv, Iv) {
        (v, Iv::zero())
    }
    fn mag(self) -> f64 {
        Iv::mag(&self)
    }
    fn degree_sums<const NV: usize, const N: usize, const L: usize>(
        p: &Jet<Iv, NV, N, L>,
    ) -> [f64; 32] {
        let mut sums = [Iv::zero(); 32];
        for (m, &d) in Jet::<Iv, NV, N, L>::DEGREE.iter().enumerate() {
            let c = p.c[m];
            if !c.is_zero() {
                sums[d as usize] = sums[d as usize] + Iv::point(c.mag());
            }
        }
        sums.map(|s| s.sup())
    }
}

/// Fact 3: 1 + 2^-40 bounds the relative error of a computed sum of at most 2^12 nonnegative
/// floats, since (1 - u)^-(n - 1) <= 1 + 2 n u.
const SUM_UP: f64 = 1.0 + 1.0 / 1_099_511_627_776.0;
/// The unit roundoff u = 2^-53.
const U: f64 = 1.0 / 9_007_199_254_740_992.0;
/// eta = 2^-1074, the smallest subnormal: the absolute error of a product that underflows.
const ETA: f64 = f64::from_bits(1);

impl Coefficient for f64 {
    const SWEEPS_ROUNDING: bool = true;
    fn to_iv(self) -> Iv {
        Iv::point(self)
    }
    fn split(v: Iv) -> (f64, Iv) {
        if !v.is_bounded() {
            return (0.0, v);
        }
        let m = v.mid();
        (m, v - Iv::point(m))
    }
    fn mag(self) -> f64 {
        self.abs()
    }
    fn degree_sums<const NV: usize, const N: usize, const L: usize>(
        p: &Jet<f64, NV, N, L>,
    ) -> [f64; 32] {
        // The layout is graded, so each degree's coefficients are one run: summed in a local,
        // not scattered into the array by a table (a sixth of the search's time).
        let degree = &Jet::<f64, NV, N, L>::DEGREE;
        let mut sums = [0.0f64; 32];
        let mut m = 0;
        for (d, sum) in sums.iter_mut().enumerate().take(N + 1) {
            let mut s = 0.0;
            while m < L && degree[m] as usize == d {
                s += p.c[m].abs();
                m += 1;
            }
            // A NaN coefficient makes its sum NaN, which inari turns into the whole line.
            *sum = mul_up(s, SUM_UP);
        }
        sums
    }
}

/// A Taylor model of degree N in NV normalised offsets; L = binomial(NV + N, N).
#[derive(Clone, Debug, PartialEq)]
pub struct Tm<C, const NV: usize, const N: usize, const L: usize> {
    pub poly: Jet<C, NV, N, L>,
    pub rem: Iv,
}

fn symmetric(b: f64) -> Iv {
    Iv::new(-b, b)
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Tm<C, NV, N, L> {
    pub fn constant(value: Iv) -> Self {
        let (c, rem) = C::split(value);
        Tm {
            poly: Jet::constant(c),
            rem,
        }
    }

    /// centre + radius s_v, s_v in [-1, 1]: the box [centre - radius, centre + radius].
    pub fn variable(v: usize, centre: f64, radius: f64) -> Self {
        let mut poly = Jet::constant(C::lift(centre));
        if N >= 1 && v < NV {
            poly.c[1 + v] = C::lift(radius);
        }
        Tm {
            poly,
            rem: Iv::zero(),
        }
    }

    /// Upper bounds of |degree-d part| over the box, d = 0..=N: since |s^k| <= 1, the sums
    /// of |coefficients| by degree.
    fn graded_bounds(&self) -> [f64; 32] {
        C::degree_sums(&self.poly)
    }

    /// An enclosure of the polynomial part over the box.
    fn poly_bound(&self) -> Iv {
        self.poly_bound_from(&self.graded_bounds())
    }

    fn poly_bound_from(&self, g: &[f64; 32]) -> Iv {
        let spread = if C::SWEEPS_ROUNDING {
            (1..=N).fold(0.0, |a, d| add_up(a, g[d]))
        } else {
            (1..=N).fold(Iv::zero(), |a, d| a + Iv::point(g[d])).sup()
        };
        self.poly.c[0].to_iv() + symmetric(spread)
    }

    /// A model that does not depend on s: its polynomial is its constant term.
    fn is_constant(&self) -> bool {
        self.poly.c[1..].iter().all(|c| c.is_zero())
    }

    fn poly_is_zero(&self) -> bool {
        self.poly.c.iter().all(|c| c.is_zero())
    }

    /// An enclosure of the model over its box.
    pub fn bound(&self) -> Iv {
        self.poly_bound() + self.rem
    }

    /// sum |c_k|, computed in f64 and rounded up (fact 3): bounds the polynomial's |values|.
    fn coefficient_sum(&self) -> f64 {
        let s: f64 = self.poly.c.iter().map(|c| c.mag()).sum();
        mul_up(s, SUM_UP)
    }

    /// The model minus its constant term (a model that vanishes at the centre, up to rem).
    fn without_constant(&self) -> Self {
        let mut t = self.clone();
        t.poly.c[0] = C::zero();
        t
    }

    fn whole_line() -> Self {
        Tm {
            poly: Jet::zero(),
            rem: Iv::ENTIRE,
        }
    }

    /// sum_k coeffs[k] t^k for k = 0..=N over a model t with no constant term, plus
    /// [-tail, tail]: the caller's bound of the series beyond degree N.
    fn series(t: &Self, coeffs: &[Iv], tail: f64) -> Self {
        let mut out = Self::constant(coeffs[0]);
        let mut power = Self::constant(Iv::one());
        for c in coeffs.iter().skip(1) {
            power = power * t.clone();
            out = out + power.scale(*c);
        }
        out.rem = out.rem + symmetric(tail);
        out
    }

    /// s times the model. For float coefficients the polynomial is multiplied by mid(s), and
    /// s - mid(s) and the rounding (fact 2, coefficient by coefficient) go to the remainder.
    fn scale(&self, s: Iv) -> Self {
        if !s.is_bounded() {
            return Self::whole_line();
        }
        let (m, off) = C::split(s);
        let poly = self.poly.scale(&m);
        let mut rem = self.rem * s;
        if !off.is_zero() {
            rem = rem + self.poly_bound() * off;
        }
        if C::SWEEPS_ROUNDING && !m.is_zero() && !self.poly_is_zero() {
            // L eta is exact.
            let e = add_up(
                mul_up(mul_up(self.coefficient_sum(), U), m.mag()),
                L as f64 * ETA,
            );
            rem = rem + symmetric(e);
        }
        Tm { poly, rem }
    }

    /// The value of a constant model, as one interval.
    fn constant_value(&self) -> Iv {
        self.poly.c[0].to_iv() + self.rem
    }

    /// A bound of what the product of polynomials with graded bounds gp and gq leaves out of
    /// its truncation, sum over d + e > N of gp[d] gq[e], and (float coefficients) of its
    /// rounding: fact 2 with n <= L terms per coefficient, gamma_L <= 2 L u, and
    /// sum_k sum |a_i b_j| <= (sum_d gp[d]) (sum_d gq[d]).
    fn product_sweep(gp: &[f64; 32], gq: &[f64; 32]) -> f64 {
        if C::SWEEPS_ROUNDING {
            // Every term is >= 0, so each operation rounded up bounds the exact value: the same
            // bound as the interval code below, at a fraction of its cost (a fifth of the
            // search's time went to inari's general products here).
            let (mut dropped, mut suffix) = (0.0, 0.0);
            for d in 1..=N {
                suffix = add_up(suffix, gq[N + 1 - d]);
                dropped = add_up(dropped, mul_up(gp[d], suffix));
            }
            let norm = |g: &[f64; 32]| (0..=N).fold(0.0, |a, d| add_up(a, g[d]));
            // 2 L u and 2 L^2 eta are exact: small integers times powers of two.
            let two_l = 2.0 * L as f64;
            let e = add_up(
                mul_up(mul_up(two_l * U, norm(gp)), norm(gq)),
                two_l * L as f64 * ETA,
            );
            return add_up(dropped, e);
        }
        let mut dropped = Iv::zero();
        let mut suffix = Iv::zero();
        for d in 1..=N {
            suffix = suffix + Iv::point(gq[N + 1 - d]);
            dropped = dropped + Iv::point(gp[d]) * suffix;
        }
        dropped.sup()
    }
}

/// Upper bounds of a + b and a b for floats a, b >= 0 (or +inf, or NaN, which propagates): the
/// round-to-nearest result is one of the two floats around the exact value, so the next float
/// up is at or above it, underflow and overflow included. A zero operand is exact.
#[inline]
pub fn add_up(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        a + b
    } else {
        (a + b).next_up()
    }
}

#[inline]
pub fn mul_up(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        0.0
    } else {
        (a * b).next_up()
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

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Add for Tm<C, NV, N, L> {
    type Output = Self;
    fn add(mut self, o: Self) -> Self {
        self.add_assign_model(&o);
        self
    }
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Tm<C, NV, N, L> {
    /// self += o, in place: a model is too large to copy in the jets' inner loops.
    fn add_assign_model(&mut self, o: &Self) {
        let exact = self.poly_is_zero() || o.poly_is_zero();
        for (a, b) in self.poly.c.iter_mut().zip(&o.poly.c) {
            *a = *a + *b;
        }
        self.rem = self.rem + o.rem;
        // x + 0 is exact; otherwise every coefficient may have rounded (fact 1).
        if C::SWEEPS_ROUNDING && !exact {
            self.rem = self.rem + symmetric(mul_up(self.coefficient_sum(), U));
        }
    }

    /// (P + Rp)(Q + Rq) = [PQ]_N + (the terms of PQ above degree N) + P Rq + Q Rp + Rp Rq.
    fn mul_model(&self, o: &Self) -> Self {
        // A constant factor (the model's many parameters and zeros) only scales.
        if self.is_constant() {
            return o.scale(self.constant_value());
        }
        if o.is_constant() {
            return self.scale(o.constant_value());
        }
        let poly = self.poly.mul_jet(&o.poly);
        let (gp, gq) = (self.graded_bounds(), o.graded_bounds());
        let sweep = Self::product_sweep(&gp, &gq);
        let rem = if C::SWEEPS_ROUNDING {
            // In magnitudes, every operation rounded up: |P Rq| <= |P| |Rq| and so on. The
            // float kind's remainders are near-symmetric, so little is lost, and inari's
            // general products (a seventh of the search's time) are saved.
            let (rp, rq) = (self.rem.mag(), o.rem.mag());
            let (mp, mq) = (
                self.poly_bound_from(&gp).mag(),
                o.poly_bound_from(&gq).mag(),
            );
            let cross = add_up(add_up(mul_up(mp, rq), mul_up(mq, rp)), mul_up(rp, rq));
            symmetric(add_up(sweep, cross))
        } else {
            let (bp, bq) = (self.poly_bound_from(&gp), o.poly_bound_from(&gq));
            let mut rem = symmetric(sweep);
            if !o.rem.is_zero() {
                rem = rem + bp * o.rem;
            }
            if !self.rem.is_zero() {
                rem = rem + bq * self.rem + self.rem * o.rem;
            }
            rem
        };
        Tm { poly, rem }
    }
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Sub for Tm<C, NV, N, L> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Neg for Tm<C, NV, N, L> {
    type Output = Self;
    fn neg(self) -> Self {
        Tm {
            poly: -self.poly,
            rem: -self.rem,
        }
    }
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Mul for Tm<C, NV, N, L> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        self.mul_model(&o)
    }
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Div for Tm<C, NV, N, L> {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // a / b = a * (1 / b)
    fn div(self, o: Self) -> Self {
        self * o.recip()
    }
}

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Tm<C, NV, N, L> {
    /// 1/(a + t) = (1/a) sum_k (-t/a)^k, whose tail beyond degree N is bounded by
    /// B^(N+1) / (1 - B) for B = max |t/a| < 1.
    // `!(b < 0.5)` is meant: it also rejects NaN.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn recip(&self) -> Self {
        let inv_a = Iv::one() / self.poly.c[0].to_iv();
        if !inv_a.is_bounded() {
            return Self::whole_line();
        }
        let u = self.without_constant().scale(inv_a);
        let b = u.bound().mag();
        if !(b < 0.5) {
            return Self::whole_line();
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
        let (sa, ca) = match self.poly.c[0].to_iv().sin_cos() {
            Ok(v) => v,
            Err(_) => return (Self::whole_line(), Self::whole_line()),
        };
        let t = self.without_constant();
        let b = t.bound().mag();
        if !b.is_finite() {
            return (Self::whole_line(), Self::whole_line());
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

impl<C: Coefficient, const NV: usize, const N: usize, const L: usize> Scalar for Tm<C, NV, N, L> {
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
        self.poly.c[0].to_f64()
    }
    fn is_zero(&self) -> bool {
        self.rem.is_zero() && self.poly_is_zero()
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
        Self::whole_line()
    }
    fn mul_add_assign(acc: &mut Self, a: &Self, b: &Self) {
        acc.add_assign_model(&a.mul_model(b));
    }
    fn mul_sub_assign(acc: &mut Self, a: &Self, b: &Self) {
        acc.add_assign_model(&-a.mul_model(b));
    }
}
