//! Model parameters in the non-dimensional units of Appendix A: xi = 1, L0 = L = 1, so the drag
//! ratio nu = eta/xi is the only hydrodynamic parameter; k is the stiffness, ko the odd modulus.

use crate::error::{check_finite, Error, Result};
use crate::scalar::Scalar;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// Validated f64 parameters: nu > 0, k > 0, ko finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    nu: f64,
    k: f64,
    ko: f64,
}

impl Params {
    pub fn new(nu: f64, k: f64, ko: f64) -> Result<Params> {
        check_finite("nu", nu)?;
        check_finite("k", k)?;
        check_finite("ko", ko)?;
        if nu <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "nu",
                requirement: "positive (the drag ratio eta/xi)",
                value: nu.to_string(),
            });
        }
        if k <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "k",
                requirement: "positive (the joint stiffness)",
                value: k.to_string(),
            });
        }
        Ok(Params { nu, k, ko })
    }

    pub fn nu(&self) -> f64 {
        self.nu
    }
    pub fn k(&self) -> f64 {
        self.k
    }
    pub fn ko(&self) -> f64 {
        self.ko
    }
    /// chi = ko / k.
    pub fn chi(&self) -> f64 {
        self.ko / self.k
    }

    pub fn to_scalar<S: Scalar + FromF64>(&self) -> ParamsS<S> {
        ParamsS {
            nu: S::from_f64_exact(self.nu),
            k: S::from_f64_exact(self.k),
            ko: S::from_f64_exact(self.ko),
        }
    }
}

/// Parameters in any scalar type. For the rational path build it with [`ParamsS::rational`].
#[derive(Clone, Debug, PartialEq)]
pub struct ParamsS<S> {
    pub nu: S,
    pub k: S,
    pub ko: S,
}

impl ParamsS<BigRational> {
    pub fn rational(nu: BigRational, k: BigRational, ko: BigRational) -> Result<Self> {
        if !nu.is_positive() {
            return Err(Error::InvalidParameter {
                name: "nu",
                requirement: "positive (the drag ratio eta/xi)",
                value: nu.to_string(),
            });
        }
        if !k.is_positive() {
            return Err(Error::InvalidParameter {
                name: "k",
                requirement: "positive (the joint stiffness)",
                value: k.to_string(),
            });
        }
        Ok(ParamsS { nu, k, ko })
    }
}

impl<S: Scalar> ParamsS<S> {
    /// The stiffness tensor K = [[k, ko], [-ko, k]] of eq. (law).
    pub fn stiffness(&self) -> [[S; 2]; 2] {
        [
            [self.k.clone(), self.ko.clone()],
            [-self.ko.clone(), self.k.clone()],
        ]
    }
}

/// Exact conversion of an f64 into the scalar type (every f64 is a dyadic rational).
pub trait FromF64: Sized {
    fn from_f64_exact(x: f64) -> Self;
}

impl FromF64 for f64 {
    fn from_f64_exact(x: f64) -> f64 {
        x
    }
}

impl FromF64 for crate::dd::DD {
    fn from_f64_exact(x: f64) -> Self {
        crate::dd::DD::from_f64(x)
    }
}

impl FromF64 for BigRational {
    fn from_f64_exact(x: f64) -> Self {
        BigRational::from_float(x).unwrap_or_else(<BigRational as Zero>::zero)
    }
}
