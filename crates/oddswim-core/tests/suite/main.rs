//! The core's integration tests, as one test binary: one link of the optimised core instead of
//! ten (each binary was linked with thin LTO, most of `cargo test --release`'s time), and the
//! generic code the tests instantiate is compiled once. One module per concern.

mod common;

mod centroid;
mod certify;
mod connection;
mod detl_kernel;
mod exponential;
mod family_kernel;
mod internals;
mod jacobi;
mod model;
mod properties;
mod reflection;
mod sigma;
mod simulate;
mod steer;
mod structure_cost;
mod synthesis;
