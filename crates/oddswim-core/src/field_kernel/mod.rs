//! The shared f64 field kernel: the control fields g1, g2 and their jets in the shape, at W
//! shapes at once, in plain f64 with no branches, so that the compiler vectorises it.
//!
//! `fields::field_jets` (generic in the scalar and the jet order) is the reference; this
//! computes the same quantity using structure the generic code cannot see:
//! - R_loc is a part in alpha_-1 plus a part in alpha_+1, so its jets have no mixed term, and on
//!   a grid its sines and cosines are one per grid line, not one per point;
//! - A0 = -R_loc(alpha) is symmetric positive definite, so LDL^T needs no pivoting.
//!
//! Three fast paths sit on it: the det L grids (`detl_kernel`), the bracket family at one
//! shape (`family_kernel`) and the ODE right-hand sides (`simulate`).

pub mod lanes;
pub mod series;

pub use lanes::{LANES_AVX2, LANES_AVX512};
pub use series::fields_at;
pub use series::{angle_trig, fields_f64, KernelParams};
