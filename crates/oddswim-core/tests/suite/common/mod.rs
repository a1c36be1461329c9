#![allow(dead_code)]
//! Shared helpers for the integration tests.

use num_bigint::BigInt;
use num_rational::BigRational;

/// A tiny deterministic generator (xorshift64*), so tests are reproducible without a dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (v >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

pub fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

pub fn rel_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Eq. (detL) of the paper with xi = 1, eta = nu, in exact rationals.
pub fn det_l_paper_formula(nu: &BigRational, k: &BigRational, ko: &BigRational) -> BigRational {
    let one = q(1, 1);
    let pow = |x: &BigRational, n: u32| (0..n).fold(q(1, 1), |acc, _| acc * x);
    let num = q(26_873_856, 1)
        * pow(&(nu - &one), 2)
        * (q(19, 1) * nu + q(45, 1))
        * (q(11, 1) * nu * nu - q(14, 1) * nu + q(11, 1))
        * pow(&(k * k + ko * ko), 5);
    num / (q(625, 1) * pow(nu, 12))
}
