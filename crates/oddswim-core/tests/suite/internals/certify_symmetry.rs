//! Tests of `certify::symmetry`, moved out of the crate so that `cargo test` compiles the engine once.

use num_traits::One;
use oddswim_core::certify::cover::union_area;
use oddswim_core::certify::cover::Cell;
use oddswim_core::certify::symmetry::*;

#[test]
fn symmetry_keeps_a_fundamental_domain() {
    // Counted by hand: at level L the reflection keeps the half alpha_-1 >= 0, 4^L / 2
    // cells; the quarter |alpha_+1| <= alpha_-1 keeps, in column m of that half, the
    // 2 (m + 1) cells whose interiors meet it: 2 at level 1, 2 + 4 = 6 at level 2,
    // 2 + 4 + 6 + 8 = 20 at level 3. The root (level 0) is always kept.
    let cells = |l: u8| {
        let n = 1u64 << l;
        (0..n).flat_map(move |i| (0..n).map(move |j| Cell { level: l, i, j }))
    };
    let kept = |s: Symmetry, l: u8| cells(l).filter(|c| s.needs(c)).count();
    for (l, half, quarter) in [(0, 1, 1), (1, 2, 2), (2, 8, 6), (3, 32, 20)] {
        assert_eq!(kept(Symmetry::None, l), 1 << (2 * l));
        assert_eq!(kept(Symmetry::Reflection, l), half);
        assert_eq!(kept(Symmetry::ReflectionAndSwap, l), quarter);
    }
    // The images of the kept cells cover the torus exactly, at every level; one kept
    // cell fewer does not.
    for s in [Symmetry::Reflection, Symmetry::ReflectionAndSwap] {
        for l in 1..7 {
            let mine: Vec<Cell> = cells(l).filter(|c| s.needs(c)).collect();
            let all = |v: &[Cell]| union_area(v.iter().flat_map(|&c| s.images(c)));
            assert!(all(&mine).is_one(), "{s:?} at level {l}");
            assert!(!all(&mine[1..]).is_one(), "{s:?} at level {l}");
        }
    }
    // Images by hand, level 2 (cells 0-3): (1, 0) -> mirror (2, 3), swap (0, 1), both (3, 2).
    let c = Cell {
        level: 2,
        i: 1,
        j: 0,
    };
    let at = |i, j| Cell { level: 2, i, j };
    assert_eq!(
        Symmetry::ReflectionAndSwap.images(c),
        vec![c, at(2, 3), at(0, 1), at(3, 2)]
    );
    for name in Symmetry::NAMES {
        assert_eq!(Symmetry::named(name).map(|s| s.name()).ok(), Some(name));
    }
    assert!(Symmetry::named("swap").is_err());
}
