//! oddswim-core: the geometric control of the odd-elastic Purcell three-link swimmer.
//!
//! Conventions (see README): Appendix A coordinates, non-dimensional units xi = L0 = L = 1;
//! `resistance` is Appendix A's negative-definite R; the fields are in the physical sign,
//! (f1 f2) = (-R)^{-1} B K, so that (-R) qdot = B K (u - alpha) relaxes the shape towards u.

#![allow(clippy::needless_range_loop)] // index loops mirror the formulas

pub mod brackets;
pub mod cancel;
pub mod centroid;
pub mod certify;
pub mod connection;
pub mod cost;
pub mod dd;
pub mod detl;
pub mod detl_kernel;
pub mod error;
pub mod family_kernel;
pub mod fd;
pub mod field_kernel;
pub mod fields;
pub mod gait;
pub mod interval;
pub mod jacobi;
pub mod jet;
pub mod linalg;
pub mod model;
pub mod ode;
pub mod params;
pub mod periodic;
pub mod reflection;
pub mod resistance;
pub mod scalar;
pub mod sigma;
pub mod simulate;
pub mod steer;
pub mod structure;
pub mod svd;
pub mod synthesis;
pub mod taylor_model;

pub use dd::DD;
pub use error::{Error, Result};
pub use model::{Method, Swimmer};
pub use params::{Params, ParamsS};
pub use scalar::Scalar;
