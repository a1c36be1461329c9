//! The optimal synthesis (the paper's first open question), starting from its anchor: the
//! sub-Riemannian problem on the Cartan group, whose cut time is known.
//!
//! - `cartan`: the canonical model, its normal extremals (the pendulum and the flow), and the
//!   full Hamiltonian system it is checked against;
//! - `exponential`: the exponential map in closed form, through Jacobi's elliptic functions;
//! - `conjugate`: Jacobi fields as order-1 jets in the covector, and the first conjugate time;
//! - `maxwell`: the reflections of the pendulum, the zeros of z and V along a geodesic, which
//!   of them are Maxwell points, and the cut time.

pub mod cartan;
pub mod conjugate;
pub mod exponential;
pub mod maxwell;
