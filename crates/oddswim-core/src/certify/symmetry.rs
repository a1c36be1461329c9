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
