//! Errors a user can reach: every one names the offending value.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    #[error("{name} must be {requirement}, got {value}")]
    InvalidParameter {
        name: &'static str,
        requirement: &'static str,
        value: String,
    },
    #[error("{what} has {got} entries, expected {expected}")]
    BadLength {
        what: &'static str,
        got: usize,
        expected: usize,
    },
    #[error("{0} is empty")]
    Empty(&'static str),
    #[error("the exact rational path only evaluates sine and cosine at 0, got {0}")]
    NotExactlyRepresentable(String),
    #[error("matrix is singular to working precision ({0})")]
    Singular(&'static str),
    #[error("{0}")]
    Numerical(String),
    #[error("interrupted")]
    Interrupted,
    #[error("{0}")]
    OutOfRange(String),
}

pub type Result<T> = std::result::Result<T, Error>;

/// Reject NaN and infinities, naming the value.
pub fn check_finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            requirement: "a finite number",
            value: value.to_string(),
        })
    }
}

/// Reject anything but a positive finite number, naming the value.
pub fn check_positive(name: &'static str, value: f64) -> Result<f64> {
    check_finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            requirement: "positive",
            value: value.to_string(),
        })
    }
}

/// Reject a buffer or list whose length is not the one expected, naming it.
pub fn check_length(what: &'static str, got: usize, expected: usize) -> Result<()> {
    if got == expected {
        Ok(())
    } else {
        Err(Error::BadLength {
            what,
            got,
            expected,
        })
    }
}

/// Reject anything but a non-negative finite number, naming the value.
pub fn check_non_negative(name: &'static str, value: f64) -> Result<f64> {
    check_finite(name, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            requirement: "non-negative",
            value: value.to_string(),
        })
    }
}
