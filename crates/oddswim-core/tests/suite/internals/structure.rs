//! Tests of `structure`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use oddswim_core::structure::*;

/// Constant fields with these values at the origin.
fn constant(v: [i64; 5]) -> PolyField {
    v.map(|x| Poly::constant(BigRational::from_integer(x.into())))
}

#[test]
fn rank_at_origin_is_exact() {
    // By hand: e1, 2 e1 and e1 + e2 span 2 dimensions; a row that cancels only in exact
    // arithmetic (1/3 e1 + e2, times 3, minus the rest) adds none; five unit vectors span 5.
    let third = |x: i64| BigRational::new(x.into(), 3.into());
    let mut f = constant([0; 5]);
    f[0] = Poly::constant(third(1));
    f[1] = Poly::constant(third(3));
    let rows = [
        constant([1, 0, 0, 0, 0]),
        constant([2, 0, 0, 0, 0]),
        constant([1, 1, 0, 0, 0]),
        f,
    ];
    assert_eq!(rank_at_origin(&rows[..2]), 1);
    assert_eq!(rank_at_origin(&rows[..3]), 2);
    assert_eq!(rank_at_origin(&rows), 2);
    let units: Vec<PolyField> = (0..5)
        .map(|i| constant(std::array::from_fn(|j| (i == j) as i64)))
        .collect();
    assert_eq!(rank_at_origin(&units), 5);
    assert_eq!(rank_at_origin(&units[1..]), 4);
    assert_eq!(rank_at_origin(&[]), 0);
}
