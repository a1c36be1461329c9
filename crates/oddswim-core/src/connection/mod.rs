//! The local connection of the swimmer's SE(2) bundle over the shape torus, its curvature, and
//! the reduced orientation model at nu = 1.
//!
//! The rigid motion is kinematic: zero net force and torque, R_rr xi + R_rs alphadot = 0, give
//! the body velocity xi = (xdot, ydot, thetadot) in the central link's frame as
//! xi = A(alpha) alphadot, A = -R_rr^{-1} R_rs. This is the sign of docs/connection.md;
//! geometric-mechanics texts write xi = -A alphadot. A does not involve K: the odd elasticity
//! enters only through the shape equation.
//!
//! `cost::reconstruction_curvature` computes the same curvature the other way, as G_r S^{-1}
//! from the control fields; the two are tested against each other.

pub mod grid;
pub mod local;
pub mod rotator;

pub use grid::{connection_grid, connection_points, ConnectionGrid};
pub use local::{
    centroid_connection, connection_f64, connection_trig, connection_value, ConnectionJet,
};
pub use rotator::{rotator, RotatorTrajectory};
