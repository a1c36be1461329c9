//! Dyadic cells of the torus [-pi, pi]^2, and the exact area of a set of them.

use super::MAX_LEVEL;
use crate::error::{Error, Result};
use crate::interval::Iv;
use inari::Interval;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use std::collections::HashSet;

/// A dyadic box of the torus: side 2 pi / 2^level, numbered (i, j) from (-pi, -pi) in
/// (alpha_-1, alpha_+1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cell {
    pub level: u8,
    pub i: u64,
    pub j: u64,
}

impl Cell {
    pub fn new(level: u8, i: u64, j: u64) -> Result<Cell> {
        if level > MAX_LEVEL {
            return Err(Error::InvalidParameter {
                name: "level",
                requirement: "at most 30",
                value: level.to_string(),
            });
        }
        let n = 1u64 << level;
        for (name, v) in [("i", i), ("j", j)] {
            if v >= n {
                return Err(Error::InvalidParameter {
                    name,
                    requirement: "below 2^level",
                    value: format!("{v} at level {level}"),
                });
            }
        }
        Ok(Cell { level, i, j })
    }

    /// Enclosures of the two sides [-pi + 2 pi i / 2^level, -pi + 2 pi (i + 1) / 2^level].
    pub fn sides(&self) -> [Iv; 2] {
        let at = |n: u64| grid_point(n, self.level);
        [
            at(self.i).hull(at(self.i + 1)),
            at(self.j).hull(at(self.j + 1)),
        ]
    }

    pub fn children(&self) -> [Cell; 4] {
        let (l, i, j) = (self.level + 1, 2 * self.i, 2 * self.j);
        [
            Cell { level: l, i, j },
            Cell {
                level: l,
                i: i + 1,
                j,
            },
            Cell {
                level: l,
                i,
                j: j + 1,
            },
            Cell {
                level: l,
                i: i + 1,
                j: j + 1,
            },
        ]
    }

    pub fn parent(&self) -> Option<Cell> {
        (self.level > 0).then(|| Cell {
            level: self.level - 1,
            i: self.i / 2,
            j: self.j / 2,
        })
    }

    /// The area as a fraction of the torus, 4^-level.
    pub fn area(&self) -> BigRational {
        BigRational::new(
            BigInt::one(),
            BigInt::from(1u8) << (2 * self.level as usize),
        )
    }
}

/// An enclosure of the grid line -pi + 2 pi n / 2^level (a side of the cells of that level).
pub fn grid_point(n: u64, level: u8) -> Iv {
    Iv(Interval::TAU) * Iv::point(n as f64 * (-(level as f64)).exp2()) - Iv(Interval::PI)
}

/// The area of the union of dyadic cells, as a fraction of the torus, exactly: cells inside
/// another of the set, and repeats, are left out, and the rest have disjoint interiors.
pub fn union_area(cells: impl IntoIterator<Item = Cell>) -> BigRational {
    let set: HashSet<Cell> = cells.into_iter().collect();
    let deepest = set.iter().map(|c| c.level).max().unwrap_or(0);
    // In cells of the deepest level: at most 4^30 per cell, so fewer than 2^64 cells cannot
    // overflow the sum.
    let mut count = 0u128;
    for c in &set {
        let mut up = c.parent();
        let inside = std::iter::from_fn(|| {
            let p = up?;
            up = p.parent();
            Some(p)
        })
        .any(|p| set.contains(&p));
        if !inside {
            count += 1u128 << (2 * (deepest - c.level) as u32);
        }
    }
    BigRational::new(BigInt::from(count), BigInt::one() << (2 * deepest as usize))
}
