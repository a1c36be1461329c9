//! Tests of `linalg`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use oddswim_core::error::Result;
use oddswim_core::linalg::*;

#[test]
fn rational_determinant_is_exact() {
    // det [[2,1,0],[1,3,1],[0,1,4]] = 2(12-1) - 1(4-0) = 18 by cofactor expansion.
    let q = |n: i64| BigRational::from_integer(n.into());
    let a = [[q(2), q(1), q(0)], [q(1), q(3), q(1)], [q(0), q(1), q(4)]];
    assert_eq!(det(a.clone()), q(18));
    assert_eq!(det_expanded(&a), q(18));
    // A 4 x 4 with a zero leading entry: 38 by the Leibniz sum over the 24 permutations.
    let b = [
        [q(0), q(1), q(2), q(3)],
        [q(1), q(1), q(0), q(2)],
        [q(4), q(0), q(3), q(1)],
        [q(2), q(2), q(1), q(1)],
    ];
    assert_eq!(det_expanded(&b), q(38));
    assert_eq!(det(b), q(38));
}

#[test]
fn solve_needs_pivoting() -> Result<()> {
    // A zero leading entry forces a row swap; the solution of [[0,1],[1,0]] x = (2,3) is (3,2).
    let lu = SmallLu::new([[0.0, 1.0], [1.0, 0.0]])?;
    assert_eq!(lu.solve(&[2.0, 3.0]), [3.0, 2.0]);
    assert_eq!(det([[0.0, 1.0], [1.0, 0.0]]), -1.0);
    Ok(())
}

#[test]
fn singular_is_an_error() {
    assert!(SmallLu::new([[1.0, 2.0], [2.0, 4.0]]).is_err());
}
