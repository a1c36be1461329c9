//! The components of Sigma and how each winds on the torus, proved from the cover of
//! [`super::structure`] (issue 24, item 3).
//!
//! On a box where d(det L)/d alpha_g keeps one sign, Sigma is a graph over the other
//! coordinate, so each of its arcs in the box ends at two distinct points of the box's
//! boundary and the box holds (boundary zeros) / 2 arcs. The boundary zeros are counted
//! exactly: det L's sign is enclosed at every corner of every box Sigma may meet (a corner
//! whose enclosure holds 0 stops the proof), and along each edge det L is monotone (the edges
//! along alpha_g by the box's own derivative, the others by an enclosure of the derivative
//! along them, or has no zero at all), so an edge piece between two neighbouring corners holds
//! a zero exactly when their signs differ. A box with two zeros holds one arc joining them; with
//! more, the pairing is not settled and the proof stops. Every zero must be the end of exactly
//! two arcs, one on each side of its edge; the arcs joined at their ends are then Sigma, and
//! its components are the cycles. The winding of a cycle is the sum of the steps between the
//! zeros it passes, an exact multiple of the torus' sides.

use super::cover::{grid_point, Cell};
use super::enclosure::Arithmetic;
use super::structure::{Structure, Verdict};
use crate::centroid::Frame;
use crate::error::Result;
use crate::interval::Iv;
use crate::params::ParamsS;
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// What the cover proves about Sigma's components, or why it proves nothing.
#[derive(Clone, Debug, PartialEq)]
pub struct Topology {
    /// The number of components, when proved.
    pub components: Option<usize>,
    /// Per component, its winding (p, q) on the torus: p turns along alpha_-1, q along
    /// alpha_+1 (each up to the sign of the direction it is run in).
    pub windings: Vec<(i64, i64)>,
    /// The arcs, one per box Sigma crosses.
    pub arcs: usize,
    /// Why the components are not proved (None when they are).
    pub failure: Option<String>,
}

impl Topology {
    fn failed(why: String) -> Topology {
        Topology {
            components: None,
            windings: Vec::new(),
            arcs: 0,
            failure: Some(why),
        }
    }
}

/// A point of the finest grid, in units of 2 pi / 2^deepest from (-pi, -pi), taken mod 2^deepest.
type Vertex = (u64, u64);

/// The candidate boxes of the whole torus (the cover's boxes that Sigma may meet, with their
/// images under its symmetry), each with the coordinate along which det L is monotone on it.
fn candidates(s: &Structure) -> std::result::Result<Vec<(Cell, u8)>, String> {
    let mut out: BTreeMap<Cell, u8> = BTreeMap::new();
    for b in &s.boxes {
        let g = match b.verdict {
            Verdict::Regular(_) => continue,
            Verdict::Smooth { gradient } | Verdict::SmoothOnly { gradient } => gradient,
            Verdict::Undecided => {
                return Err(format!(
                    "box {:?} is undecided: Sigma is not proved smooth",
                    b.cell
                ))
            }
        };
        // The images in the order of Symmetry::images: the cell, its mirror alpha -> -alpha
        // (the same derivative), the swap and the mirrored swap (the other one).
        for (k, c) in s.symmetry.images(b.cell).into_iter().enumerate() {
            out.entry(c).or_insert(if k < 2 { g } else { 1 - g });
        }
    }
    Ok(out.into_iter().collect())
}

/// Components of Sigma from a cover with `smooth` true; the cover's boxes and images must tile
/// the torus (`covered`).
pub fn topology(p: &ParamsS<Iv>, s: &Structure, arithmetic: Arithmetic) -> Result<Topology> {
    if !(s.covered && s.smooth) {
        return Ok(Topology::failed(
            "the cover does not prove Sigma smooth on the whole torus".into(),
        ));
    }
    let boxes = match candidates(s) {
        Ok(b) => b,
        Err(why) => return Ok(Topology::failed(why)),
    };
    let deepest = boxes.iter().map(|(c, _)| c.level).max().unwrap_or(0);
    if deepest < 3 {
        return Ok(Topology::failed(
            "the cover is too coarse (level < 3)".into(),
        ));
    }
    let n = 1u64 << deepest;
    let corners = |c: &Cell| {
        let side = 1u64 << (deepest - c.level);
        let (i, j) = (c.i * side, c.j * side);
        [(i, j), (i + side, j), (i + side, j + side), (i, j + side)]
    };
    // Every corner of every candidate, and det L's sign there.
    let vertices: BTreeSet<Vertex> = boxes
        .iter()
        .flat_map(|(c, _)| corners(c).map(|(i, j)| (i % n, j % n)))
        .collect();
    let list: Vec<Vertex> = vertices.iter().copied().collect();
    let signs = crate::cancel::par_map(list.len(), |m| {
        crate::cancel::check()?;
        let (i, j) = list[m];
        let x = [grid_point(i, deepest), grid_point(j, deepest)];
        let d = super::minor_enclosure(p, &x, &super::DET_L, arithmetic, Frame::Body);
        Ok(if d.inf() > 0.0 {
            1i8
        } else if d.sup() < 0.0 {
            -1
        } else {
            0
        })
    })?;
    let sign: HashMap<Vertex, i8> = list.iter().copied().zip(signs).collect();
    if let Some(v) = list.iter().find(|v| sign[v] == 0) {
        return Ok(Topology::failed(format!(
            "det L's sign at the grid point {v:?} (level {deepest}) is not decided"
        )));
    }
    // The vertices on each line of the grid: rows[j] holds the i of (i, j), cols[i] the j.
    let mut rows: HashMap<u64, BTreeSet<u64>> = HashMap::new();
    let mut cols: HashMap<u64, BTreeSet<u64>> = HashMap::new();
    for &(i, j) in &vertices {
        rows.entry(j).or_default().insert(i);
        cols.entry(i).or_default().insert(j);
    }
    // The edges that det L's derivative along them must certify (those not along the box's
    // own monotone coordinate), enclosed as thin boxes.
    let cross: Vec<(usize, usize)> = (0..boxes.len()).flat_map(|b| [(b, 0), (b, 1)]).collect();
    let edge_ok = crate::cancel::par_map(cross.len(), |m| {
        crate::cancel::check()?;
        let (b, far) = cross[m];
        let (cell, g) = boxes[b];
        let [sa, sb] = cell.sides();
        // The edge's fixed coordinate enclosed from its grid point; g = 0 (monotone along
        // alpha_-1) leaves the left and right edges, along alpha_+1, to certify.
        let [c0, _, c2, _] = corners(&cell);
        let at = |v: u64| grid_point(v, deepest);
        let x = match (g, far) {
            (0, 0) => [at(c0.0), sb],
            (0, _) => [at(c2.0), sb],
            (_, 0) => [sa, at(c0.1)],
            _ => [sa, at(c2.1)],
        };
        Ok(super::structure::edge_is_monotone_or_zero_free(
            p,
            &x,
            1 - g as usize,
            arithmetic,
        ))
    })?;
    if let Some(m) = edge_ok.iter().position(|ok| !ok) {
        let (b, far) = cross[m];
        return Ok(Topology::failed(format!(
            "an edge of box {:?} (side {far}) is neither monotone nor free of Sigma",
            boxes[b].0
        )));
    }
    // Walk each box's boundary counterclockwise through every vertex on it; a sign change
    // between neighbours is a zero, named by its piece of edge (the two vertices, sorted).
    type Zero = (Vertex, Vertex);
    let mut arcs: Vec<[Zero; 2]> = Vec::new();
    let mut ends: HashMap<Zero, Vec<usize>> = HashMap::new();
    for (cell, _) in &boxes {
        let [c0, c1, c2, c3] = corners(cell);
        let mut walk: Vec<(u64, u64)> = Vec::new();
        let along = |line: &BTreeSet<u64>, from: u64, to: u64| -> Vec<u64> {
            // Positions in [from, to] (unwrapped) whose value mod n is on the line.
            let mut v: Vec<u64> = line
                .iter()
                .flat_map(|&q| [q, q + n])
                .filter(|&q| from <= q && q <= to)
                .collect();
            v.sort_unstable();
            v.dedup();
            v
        };
        let empty = BTreeSet::new();
        let row = |j: u64| rows.get(&(j % n)).unwrap_or(&empty);
        let col = |i: u64| cols.get(&(i % n)).unwrap_or(&empty);
        // bottom: c0 -> c1, right: c1 -> c2, top: c2 -> c3, left: c3 -> c0
        walk.extend(along(row(c0.1), c0.0, c1.0).into_iter().map(|i| (i, c0.1)));
        walk.extend(
            along(col(c1.0), c1.1, c2.1)
                .into_iter()
                .skip(1)
                .map(|j| (c1.0, j)),
        );
        let mut top = along(row(c2.1), c3.0, c2.0);
        top.reverse();
        walk.extend(top.into_iter().skip(1).map(|i| (i, c2.1)));
        let mut left = along(col(c3.0), c0.1, c3.1);
        left.reverse();
        walk.extend(left.into_iter().skip(1).map(|j| (c3.0, j)));
        // walk ends at c0 again: close the loop on it.
        let wrap = |(i, j): (u64, u64)| (i % n, j % n);
        let mut zeros: Vec<Zero> = Vec::new();
        for w in walk.windows(2) {
            let (u, v) = (wrap(w[0]), wrap(w[1]));
            // Every point of the walk is a corner whose sign was enclosed; a miss is a bug,
            // reported, never a panic.
            let (Some(su), Some(sv)) = (sign.get(&u), sign.get(&v)) else {
                return Ok(Topology::failed(format!("no sign at {u:?} or {v:?}")));
            };
            if su != sv {
                zeros.push(if u < v { (u, v) } else { (v, u) });
            }
        }
        match zeros.len() {
            0 => {}
            2 => {
                let k = arcs.len();
                for z in &zeros {
                    ends.entry(*z).or_default().push(k);
                }
                arcs.push([zeros[0], zeros[1]]);
            }
            z => {
                return Ok(Topology::failed(format!(
                    "box {cell:?} has {z} zeros on its boundary: its arcs are not paired"
                )))
            }
        }
    }
    if let Some((z, a)) = ends.iter().find(|(_, a)| a.len() != 2) {
        return Ok(Topology::failed(format!(
            "the zero on the edge piece {z:?} ends {} arcs, not 2",
            a.len()
        )));
    }
    // Follow each cycle, adding the steps between its zeros (each under half a side).
    let mid = |z: &Zero| {
        // Twice the piece's midpoint, across the seam of the torus where the piece wraps.
        let twice = |a: u64, b: u64| {
            if a.abs_diff(b) > n / 2 {
                a.max(b) + a.min(b) + n
            } else {
                a + b
            }
        };
        let (u, v) = *z;
        (twice(u.0, v.0), twice(u.1, v.1))
    };
    let step = |from: &Zero, to: &Zero| -> (i64, i64) {
        let (a, b) = (mid(from), mid(to));
        let fold = |d: i64| {
            let m = 2 * n as i64;
            let d = d.rem_euclid(m);
            if d > m / 2 {
                d - m
            } else {
                d
            }
        };
        (fold(b.0 as i64 - a.0 as i64), fold(b.1 as i64 - a.1 as i64))
    };
    let mut seen = vec![false; arcs.len()];
    let mut windings = Vec::new();
    for start in 0..arcs.len() {
        if seen[start] {
            continue;
        }
        let (mut arc, mut at) = (start, arcs[start][0]);
        let mut total = (0i64, 0i64);
        loop {
            seen[arc] = true;
            let next_zero = if arcs[arc][0] == at {
                arcs[arc][1]
            } else {
                arcs[arc][0]
            };
            let (dx, dy) = step(&at, &next_zero);
            total = (total.0 + dx, total.1 + dy);
            at = next_zero;
            let Some(pair) = ends.get(&at) else {
                return Ok(Topology::failed(format!("the zero {at:?} ends no arc")));
            };
            arc = if pair[0] == arc { pair[1] } else { pair[0] };
            if arc == start {
                break;
            }
        }
        // Twice the midpoints: a turn of the torus is 2 n.
        let m = 2 * n as i64;
        if total.0 % m != 0 || total.1 % m != 0 {
            return Ok(Topology::failed(format!(
                "a cycle does not close on the torus (step sum {total:?} of {m})"
            )));
        }
        windings.push((total.0 / m, total.1 / m));
    }
    Ok(Topology {
        components: Some(windings.len()),
        windings,
        arcs: arcs.len(),
        failure: None,
    })
}
