//! The exact symmetries of the rank condition, so that boxes need cover a fundamental domain.

use super::cover::Cell;
use crate::error::{Error, Result};

/// The exact symmetries of the rank condition a certificate may use, so that its boxes need
/// cover only a fundamental domain of the torus. Both maps send the control system to itself
/// (up to constant invertible combinations of f1, f2), so the rank of the bracket family at a
/// shape equals its rank at the image (docs/certificate.md, "Symmetry"):
/// - the reflection alpha -> -alpha, with (x, y, theta) -> (x, -y, -theta): f_i -> -M f_i;
/// - the swap (alpha_-1, alpha_+1) -> (alpha_+1, alpha_-1), the same swimmer read from its
///   other end (theta -> theta + pi), with f1 and f2 exchanged and K replaced by its transpose,
///   which the K-scaling lemma allows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Symmetry {
    /// Boxes cover the whole torus.
    #[default]
    None,
    /// Boxes cover alpha_-1 >= 0; their reflections cover the rest.
    Reflection,
    /// Boxes cover |alpha_+1| <= alpha_-1, a quarter; the group of both maps covers the rest.
    ReflectionAndSwap,
}

impl Symmetry {
    pub const NAMES: [&'static str; 3] = ["none", "reflection", "reflection-and-swap"];

    pub fn name(&self) -> &'static str {
        match self {
            Symmetry::None => Self::NAMES[0],
            Symmetry::Reflection => Self::NAMES[1],
            Symmetry::ReflectionAndSwap => Self::NAMES[2],
        }
    }

    pub fn named(name: &str) -> Result<Symmetry> {
        match name {
            "none" => Ok(Symmetry::None),
            "reflection" => Ok(Symmetry::Reflection),
            "reflection-and-swap" => Ok(Symmetry::ReflectionAndSwap),
            other => Err(Error::InvalidParameter {
                name: "symmetry",
                requirement: "none, reflection or reflection-and-swap",
                value: format!("{other:?}"),
            }),
        }
    }

    /// The images of a dyadic cell under the group, the cell itself first. The grid is
    /// symmetric about 0, so every image is a cell of the same level.
    pub fn images(&self, c: Cell) -> Vec<Cell> {
        let last = (1u64 << c.level) - 1;
        let cell = |i, j| Cell {
            level: c.level,
            i,
            j,
        };
        let mirrored = cell(last - c.i, last - c.j);
        match self {
            Symmetry::None => vec![c],
            Symmetry::Reflection => vec![c, mirrored],
            Symmetry::ReflectionAndSwap => {
                vec![c, mirrored, cell(c.j, c.i), cell(last - c.j, last - c.i)]
            }
        }
    }

    /// Whether the cell's interior meets the fundamental domain, so that the search needs it.
    /// In units of pi / 2^level the cell is (2i - n, 2i + 2 - n) x (2j - n, 2j + 2 - n).
    pub fn needs(&self, c: &Cell) -> bool {
        let n = 1i64 << c.level;
        let lo = |k: u64| 2 * k as i64 - n;
        let (a_hi, b_lo, b_hi) = (lo(c.i) + 2, lo(c.j), lo(c.j) + 2);
        match self {
            Symmetry::None => true,
            Symmetry::Reflection => a_hi > 0,
            Symmetry::ReflectionAndSwap => {
                let b_min = if b_lo >= 0 {
                    b_lo
                } else if b_hi <= 0 {
                    -b_hi
                } else {
                    0
                };
                b_min < a_hi
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certify::cover::union_area;
    use num_traits::One;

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
}
