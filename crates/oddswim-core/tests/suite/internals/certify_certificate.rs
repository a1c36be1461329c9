//! Tests of `certify::certificate`, moved out of the crate so that `cargo test` compiles the engine once.

use num_rational::BigRational;
use num_traits::One;
use oddswim_core::certify::certificate::*;
use oddswim_core::certify::cover::Cell;
use oddswim_core::certify::symmetry::Symmetry;
use oddswim_core::certify::DET_L;
use oddswim_core::interval::Iv;

fn decided(level: u8, i: u64, j: u64) -> BoxVerdict {
    BoxVerdict {
        cell: Cell { level, i, j },
        columns: DET_L,
        enclosure: Iv::new(1.0, 2.0),
        decided: true,
    }
}

#[test]
fn coverage_is_exact_area_without_overlap() {
    // The four level-1 boxes tile the torus; three leave a gap of 1/4; a child of one of
    // them, or a duplicate, overlaps. Areas are exact rationals (expected by hand).
    let four: Vec<_> = [(0, 0), (1, 0), (0, 1), (1, 1)]
        .iter()
        .map(|&(i, j)| decided(1, i, j))
        .collect();
    let c = Certificate::from_boxes(four.clone(), Symmetry::None);
    assert!(c.certified && c.certified_area.is_one());
    let c = Certificate::from_boxes(four[..3].to_vec(), Symmetry::None);
    assert!(!c.certified);
    assert_eq!(c.certified_area, BigRational::new(3.into(), 4.into()));
    // A level-2 tiling of the first quadrant in place of its level-1 box: still exact.
    let mut fine = four[1..].to_vec();
    fine.extend(
        [(0, 0), (1, 0), (0, 1), (1, 1)]
            .iter()
            .map(|&(i, j)| decided(2, i, j)),
    );
    assert!(Certificate::from_boxes(fine, Symmetry::None).certified);
    let mut nested = four.clone();
    nested.push(decided(2, 3, 3));
    let c = Certificate::from_boxes(nested, Symmetry::None);
    assert!(!c.certified && !overlaps(&c.boxes).is_empty());
    let mut twice = four.clone();
    twice.push(decided(1, 0, 0));
    assert!(!Certificate::from_boxes(twice, Symmetry::None).certified);
    // An undecided box covers area but certifies none.
    let mut open = four;
    open[2].decided = false;
    let c = Certificate::from_boxes(open, Symmetry::None);
    assert!(!c.certified);
    assert_eq!(c.certified_area, BigRational::new(3.into(), 4.into()));
}
