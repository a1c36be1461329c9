//! The tests that were unit tests inside the core's modules: here, the engine is compiled once
//! for `cargo test` (the library has `test = false`), not once more with `cfg(test)`.

#![allow(clippy::needless_range_loop)] // index loops mirror the formulas, as in the library

mod certify_certificate;
mod certify_cover;
mod certify_structure;
mod certify_symmetry;
mod certify_topology;
mod dd;
mod detl_kernel;
mod family_kernel;
mod interval;
mod jet;
mod linalg;
mod ode;
mod periodic;
mod periodic_collocation;
mod structure;
mod svd;
mod taylor_model;
