//! What a certificate holds, and the exact rule that makes it a proof: decided boxes whose
//! images under the symmetry cover the torus, with no two boxes overlapping. A range
//! certificate also needs its slabs to tile the range.

use super::cover::{union_area, Cell};
use super::enclosure::degree_of;
use super::symmetry::Symmetry;
use crate::centroid::Frame;
use crate::interval::Iv;
use num_rational::BigRational;
use num_traits::One;
use std::collections::HashSet;

/// What a box was shown to satisfy.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxVerdict {
    pub cell: Cell,
    /// The minor's columns (DET_L for det L). For an undecided box, det L's.
    pub columns: [u8; 5],
    /// Its enclosure over the box.
    pub enclosure: Iv,
    /// The enclosure excludes 0.
    pub decided: bool,
}

impl BoxVerdict {
    /// +1 or -1 for a decided box, 0 otherwise.
    pub fn sign(&self) -> i8 {
        if !self.decided {
            0
        } else if self.enclosure.inf() > 0.0 {
            1
        } else {
            -1
        }
    }
}

/// Why a search stopped without a certificate before reaching its depth limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// nu = 1 lies in the parameters' enclosure.
    Isotropic,
    /// Every box of this level was evaluated and none was decided.
    LevelDecidedNothing { level: u8, boxes: usize },
    /// The budget of boxes was spent.
    Budget { boxes: usize },
}

/// Why no certificate exists at nu = 1: there the drag is isotropic, the total drag force is
/// proportional to the velocity of the links' centroid, so zero force fixes the centroid and
/// the reachable directions are the shape and the orientation alone. Every bracket then lies
/// in a 3-dimensional space: det L and every 5 x 5 minor vanish identically (eq. (detL) has
/// the factor (nu - 1)^2).
pub const ISOTROPIC_REASON: &str =
    "at nu = 1 (isotropic drag) zero total force fixes the links' centroid, so \
every bracket lies in the 3-dimensional span of the shape and orientation directions: det L \
(which has the factor (nu - 1)^2) and every 5 x 5 minor vanish identically, on every box; \
the scaled centroid frame (frame \"centroid-scaled\") divides the minors by (nu - 1)^2 and has \
a limit there";

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Isotropic => write!(f, "{ISOTROPIC_REASON}"),
            Stop::LevelDecidedNothing { level, boxes } => write!(
                f,
                "level {level} decided none of its {boxes} boxes, so the search stopped \
                 (near nu = 1 every minor is a power of nu - 1 times a finite function; \
                 search to the depth limit with --exhaustive)"
            ),
            Stop::Budget { boxes } => {
                write!(f, "the budget of {boxes} boxes was spent (--max-boxes)")
            }
        }
    }
}

/// The outcome of a search, or of re-checking one.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    /// Every box: sorted by (level, i, j) after a search, in the claims' order after a check.
    pub boxes: Vec<BoxVerdict>,
    /// The area covered by the decided boxes and their images under `symmetry`, as a fraction
    /// of the torus (4 pi^2).
    pub certified_area: BigRational,
    /// The whole torus is covered by the decided boxes and their images, and the boxes
    /// themselves do not overlap.
    pub certified: bool,
    /// The symmetries the covering uses.
    pub symmetry: Symmetry,
    /// The coordinates the minors are written in.
    pub frame: Frame,
    /// Set when the search stopped early (the boxes it did not reach are undecided, with an
    /// unbounded enclosure); None after a full search or a check.
    pub stopped: Option<Stop>,
}

impl Certificate {
    /// The certificate of these boxes, in the order given.
    pub fn from_boxes(boxes: Vec<BoxVerdict>, symmetry: Symmetry) -> Certificate {
        let certified_area = union_area(
            boxes
                .iter()
                .filter(|b| b.decided)
                .flat_map(|b| symmetry.images(b.cell)),
        );
        // An empty list covers nothing, so certifies nothing, whatever the symmetry.
        let certified = !boxes.is_empty() && certified_area.is_one() && overlaps(&boxes).is_empty();
        Certificate {
            boxes,
            certified_area,
            certified,
            symmetry,
            frame: Frame::Body,
            stopped: None,
        }
    }

    pub fn undecided(&self) -> impl Iterator<Item = &BoxVerdict> {
        self.boxes.iter().filter(|b| !b.decided)
    }

    /// Indices of the boxes not decided (after a check: the claims that fail).
    pub fn undecided_indices(&self) -> Vec<usize> {
        (0..self.boxes.len())
            .filter(|&n| !self.boxes[n].decided)
            .collect()
    }

    /// The highest bracket degree a decided box uses: the certificate proves step <= this
    /// (0 when no box is decided: nothing is proved).
    pub fn step(&self) -> u8 {
        self.boxes
            .iter()
            .filter(|b| b.decided)
            .map(|b| degree_of(&b.columns))
            .max()
            .unwrap_or(0)
    }

    /// The deepest level used (the smallest box).
    pub fn deepest_level(&self) -> u8 {
        self.boxes.iter().map(|b| b.cell.level).max().unwrap_or(0)
    }
}

/// A slab of drag ratios [lo, hi] and the certificate of the torus over all of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Slab {
    pub lo: BigRational,
    pub hi: BigRational,
    pub certificate: Certificate,
}

/// A range of nu covered by slabs, in increasing order; `certified` when every slab is and
/// they tile [lo, hi] with no gap.
#[derive(Clone, Debug, PartialEq)]
pub struct RangeCertificate {
    pub slabs: Vec<Slab>,
    pub certified: bool,
    pub symmetry: Symmetry,
    pub frame: Frame,
}

impl RangeCertificate {
    /// The highest bracket degree any slab's decided boxes use: the range proves step <= this
    /// (0 when no box is decided).
    pub fn step(&self) -> u8 {
        self.slabs
            .iter()
            .map(|s| s.certificate.step())
            .max()
            .unwrap_or(0)
    }
}

/// The slabs, in order, tile [lo, hi]: each starts where the last ended. An empty list, or a
/// degenerate range lo >= hi, tiles nothing.
pub fn tiles(slabs: &[Slab], lo: &BigRational, hi: &BigRational) -> bool {
    if slabs.is_empty() || lo >= hi {
        return false;
    }
    let mut at = lo.clone();
    for s in slabs {
        if s.lo != at || s.hi <= s.lo {
            return false;
        }
        at = s.hi.clone();
    }
    &at == hi
}

/// Pairs (box, box inside it or equal to it), by index: dyadic boxes either nest or meet in at
/// most an edge, so these are the only overlaps of positive area.
pub fn overlaps(boxes: &[BoxVerdict]) -> Vec<(usize, usize)> {
    let mut seen: std::collections::HashMap<Cell, usize> = Default::default();
    let mut out = Vec::new();
    for (n, b) in boxes.iter().enumerate() {
        if let Some(&m) = seen.get(&b.cell) {
            out.push((m, n));
        } else {
            seen.insert(b.cell, n);
        }
    }
    let cells: HashSet<Cell> = seen.keys().copied().collect();
    for (n, b) in boxes.iter().enumerate() {
        let mut up = b.cell.parent();
        while let Some(c) = up {
            if cells.contains(&c) {
                out.push((seen[&c], n));
            }
            up = c.parent();
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}
