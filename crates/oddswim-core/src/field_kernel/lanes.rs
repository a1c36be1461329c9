//! Lanes of f64: the one number type of the f64 field kernel. W shapes at once, laid out
//! structure-of-arrays; every lane does the same IEEE operations in the same order, so a
//! shape's value does not depend on its lane, the lane count or the instruction set.

use std::ops::{Add, Mul, Neg, Sub};

/// Shapes per block of the grid kernel: one AVX-512 register where the CPU has AVX-512, one
/// AVX2 register otherwise (`det_l_row` picks at run time). The code is generic in the lane
/// count W; the ODE right-hand sides and the bracket family use W = 1.
pub const LANES_AVX512: usize = 8;
pub const LANES_AVX2: usize = 4;

/// W values, one per shape (lane).
#[derive(Clone, Copy, Debug)]
pub struct Lanes<const W: usize>(pub [f64; W]);

impl<const W: usize> Lanes<W> {
    pub const ZERO: Self = Lanes([0.0; W]);
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Lanes([x; W])
    }
    #[inline(always)]
    pub fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Lanes(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
}

impl<const W: usize> Add for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
}
impl<const W: usize> Sub for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
}
impl<const W: usize> Mul for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
}
impl<const W: usize> Mul<f64> for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        self * Lanes::splat(o)
    }
}
impl<const W: usize> Neg for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Lanes(self.0.map(|a| -a))
    }
}

/// A function of one angle as a jet in its offset d: coefficients of 1, d, ..., d^(T-1).
pub type AngleJet<const W: usize, const T: usize> = [Lanes<W>; T];

/// sin, cos, sin 2x, cos 2x of the angles x + d, as jets of T terms in d (T <= 4). Each
/// coefficient is the derivative's sign pattern times 2^m / m! (exact for m <= 2).
#[inline(always)]
pub fn trig<const W: usize, const T: usize>(
    s: Lanes<W>,
    c: Lanes<W>,
    s2: Lanes<W>,
    c2: Lanes<W>,
) -> [AngleJet<W, T>; 4] {
    const FACTORIAL: [f64; 4] = [1.0, 1.0, 2.0, 6.0];
    // The m-th derivatives of sin and cos cycle through (s, c, -s, -c) and (c, -s, -c, s).
    let series = |v: [Lanes<W>; 4], two: f64| -> AngleJet<W, T> {
        std::array::from_fn(|m| {
            let f = two.powi(m as i32) / FACTORIAL[m];
            if f == 1.0 {
                v[m % 4]
            } else {
                v[m % 4] * f
            }
        })
    };
    [
        series([s, c, -s, -c], 1.0),
        series([c, -s, -c, s], 1.0),
        series([s2, c2, -s2, -c2], 2.0),
        series([c2, -s2, -c2, s2], 2.0),
    ]
}

#[inline(always)]
pub fn combine<const W: usize, const T: usize>(terms: &[(f64, &AngleJet<W, T>)]) -> AngleJet<W, T> {
    let mut t = [Lanes::ZERO; T];
    for (w, f) in terms {
        for m in 0..T {
            t[m] = t[m] + f[m] * *w;
        }
    }
    t
}

pub type Mat5<const W: usize> = [[Lanes<W>; 5]; 5];
pub type Vec5<const W: usize> = [Lanes<W>; 5];
