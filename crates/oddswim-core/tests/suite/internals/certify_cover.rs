//! Tests of `certify::cover`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use oddswim_core::certify::cover::*;

#[test]
fn union_area_is_exact_with_repeats_and_nesting() {
    // A level-1 cell, its own child, a repeat of it and a level-3 cell elsewhere:
    // 1/4 + 1/64 (by hand).
    let cells = [
        Cell {
            level: 1,
            i: 0,
            j: 0,
        },
        Cell {
            level: 2,
            i: 1,
            j: 1,
        },
        Cell {
            level: 1,
            i: 0,
            j: 0,
        },
        Cell {
            level: 3,
            i: 7,
            j: 7,
        },
    ];
    assert_eq!(union_area(cells), BigRational::new(17.into(), 64.into()));
    assert_eq!(union_area([]), BigRational::new(0.into(), 1.into()));
}

#[test]
fn cell_sides_enclose_the_dyadic_box() {
    // Level 2, i = 1: [-pi + pi/2, 0] exactly; the enclosure must contain both ends.
    let x = Cell::new(2, 1, 3).expect("valid").sides();
    let pi = std::f64::consts::PI;
    assert!(x[0].inf() <= -pi / 2.0 && x[0].sup() >= 0.0 && x[0].sup() < 1e-15);
    assert!(x[1].inf() <= pi / 2.0 && x[1].sup() >= pi);
    assert_eq!(
        Cell::new(3, 5, 6).expect("valid").children()[3].parent(),
        Cell::new(3, 5, 6).ok()
    );
}
