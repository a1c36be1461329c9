//! Lie brackets of equivariant fields from jets in the shape alone.
//!
//! With X = T(theta) X~(alpha) and d/dtheta T = T J on the (x, y) block, the bracket
//! [X, Y] = DY X - DX Y is again equivariant, with
//!   [X,Y]~ = X~_theta J Y~ - Y~_theta J X~ + sum_a (X~_a d_a Y~ - Y~_a d_a X~).
//! Each bracket costs one degree of the jets: degree 3 needs the fields to order 2, degree 4 to 3.

use crate::error::{Error, Result};
use crate::fields::{field_jets, FieldJet};
use crate::jet::Jet;
use crate::params::ParamsS;
use crate::scalar::Scalar;

pub fn bracket<S: Scalar, const ORD: usize, const LEN: usize>(
    x: &FieldJet<S, ORD, LEN>,
    y: &FieldJet<S, ORD, LEN>,
) -> FieldJet<S, ORD, LEN> {
    bracket_upto(x, y, ORD)
}

/// The bracket's terms of degree <= `order` (the rest are left zero). A bracket of jets exact to
/// order m is exact to order m - 1 only, so the family needs no more: its last brackets need
/// their values alone. The kept terms are those of [`bracket`], bit for bit.
pub fn bracket_upto<S: Scalar, const ORD: usize, const LEN: usize>(
    x: &FieldJet<S, ORD, LEN>,
    y: &FieldJet<S, ORD, LEN>,
    order: usize,
) -> FieldJet<S, ORD, LEN> {
    std::array::from_fn(|c| {
        let mut z = Jet::zero();
        // X_theta (J Y)_c - Y_theta (J X)_c, with J v = (-v_y, v_x, 0, 0, 0)
        match c {
            0 => {
                x[2].mul_sub_upto(&y[1], order, &mut z);
                y[2].mul_add_upto(&x[1], order, &mut z);
            }
            1 => {
                x[2].mul_add_upto(&y[0], order, &mut z);
                y[2].mul_sub_upto(&x[0], order, &mut z);
            }
            _ => {}
        }
        for a in 0..2 {
            x[3 + a].mul_add_upto(&y[c].deriv(a), order, &mut z);
            y[3 + a].mul_sub_upto(&x[c].deriv(a), order, &mut z);
        }
        z
    })
}

/// Column labels of the bracket matrix, in order.
pub const COLUMN_NAMES: [&str; 9] = [
    "f1",
    "f2",
    "[f1,f2]",
    "[f1,[f1,f2]]",
    "[f2,[f1,f2]]",
    "[f1,[f1,[f1,f2]]]",
    "[f1,[f2,[f1,f2]]]",
    "[f2,[f1,[f1,f2]]]",
    "[f2,[f2,[f1,f2]]]",
];

/// The bracket degree of family column `i`: COLUMN_NAMES (f1, f2; [f1,f2]; two of degree 3;
/// four of degree 4), then the degree-5 brackets of [`degree_five`].
pub fn column_degree(i: usize) -> u8 {
    match i {
        0 | 1 => 1,
        2 => 2,
        3 | 4 => 3,
        5..=8 => 4,
        _ => 5,
    }
}

/// Labels of the eight right-nested degree-5 brackets [f_i, c] that [`degree_five`] appends,
/// for c the degree-4 columns 5-8 in turn and i = 1, 2: columns 9-16 of the degree-5 family.
pub const DEGREE_FIVE_NAMES: [&str; 8] = [
    "[f1,[f1,[f1,[f1,f2]]]]",
    "[f2,[f1,[f1,[f1,f2]]]]",
    "[f1,[f1,[f2,[f1,f2]]]]",
    "[f2,[f1,[f2,[f1,f2]]]]",
    "[f1,[f2,[f1,[f1,f2]]]]",
    "[f2,[f2,[f1,[f1,f2]]]]",
    "[f1,[f2,[f2,[f1,f2]]]]",
    "[f2,[f2,[f2,[f1,f2]]]]",
];

/// The degree-4 family's jets (9 columns) followed by the eight degree-5 brackets of
/// [`DEGREE_FIVE_NAMES`], each computed to the order it is exact to (needs ORD >= 4 for values).
pub fn degree_five<S: Scalar, const ORD: usize, const LEN: usize>(
    g: &[FieldJet<S, ORD, LEN>; 2],
) -> Result<Vec<FieldJet<S, ORD, LEN>>> {
    if ORD < 4 {
        return Err(Error::Numerical(format!(
            "degree-5 brackets need jets of order 4, have {ORD}"
        )));
    }
    let mut cols = family_jets(g, 4)?;
    for c in 5..9 {
        for gi in g {
            let b = bracket_upto(gi, &cols[c], ORD - 4);
            cols.push(b);
        }
    }
    Ok(cols)
}

/// Number of columns of the family up to `degree` (2: 3 columns, 3: 5, 4: 9).
pub fn family_size(degree: usize) -> Result<usize> {
    match degree {
        2 => Ok(3),
        3 => Ok(5),
        4 => Ok(9),
        _ => Err(Error::InvalidParameter {
            name: "degree",
            requirement: "2, 3 or 4",
            value: degree.to_string(),
        }),
    }
}

/// The bracket family as jets: f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]], then the four
/// degree-4 brackets of COLUMN_NAMES. A degree-d column is exact to order ORD + 1 - d, and its
/// terms above that order are zero.
pub fn family_jets<S: Scalar, const ORD: usize, const LEN: usize>(
    g: &[FieldJet<S, ORD, LEN>; 2],
    degree: usize,
) -> Result<Vec<FieldJet<S, ORD, LEN>>> {
    let n = family_size(degree)?;
    if ORD + 1 < degree {
        return Err(Error::Numerical(format!(
            "degree-{degree} brackets need jets of order {}, have {ORD}",
            degree - 1
        )));
    }
    // A degree-d bracket is exact to order ORD + 1 - d: its terms above are not computed.
    let exact = |d: usize| (ORD + 1).saturating_sub(d);
    let mut cols = Vec::with_capacity(n);
    cols.extend([g[0].clone(), g[1].clone()]);
    let b12 = bracket_upto(&g[0], &g[1], exact(2));
    cols.push(b12.clone());
    if n >= 5 {
        let b112 = bracket_upto(&g[0], &b12, exact(3));
        let b212 = bracket_upto(&g[1], &b12, exact(3));
        if n == 9 {
            cols.push(b112.clone());
            cols.push(b212.clone());
            cols.push(bracket_upto(&g[0], &b112, exact(4)));
            cols.push(bracket_upto(&g[0], &b212, exact(4)));
            cols.push(bracket_upto(&g[1], &b112, exact(4)));
            cols.push(bracket_upto(&g[1], &b212, exact(4)));
        } else {
            cols.push(b112);
            cols.push(b212);
        }
    }
    Ok(cols)
}

/// The bracket family at theta = 0 as values (needs ORD >= degree - 1).
pub fn family_from_jets<S: Scalar, const ORD: usize, const LEN: usize>(
    g: &[FieldJet<S, ORD, LEN>; 2],
    degree: usize,
) -> Result<Vec<[S; 5]>> {
    Ok(family_jets(g, degree)?
        .into_iter()
        .map(|f| std::array::from_fn(|c| f[c].c[0].clone()))
        .collect())
}

/// The bracket family at theta = 0, from exact jets of the lowest order the degree needs.
pub fn family<S: Scalar>(p: &ParamsS<S>, alpha: &[S; 2], degree: usize) -> Result<Vec<[S; 5]>> {
    match family_size(degree)? {
        3 => family_from_jets(&field_jets::<S, 1, 3>(p, alpha)?, degree),
        5 => family_from_jets(&field_jets::<S, 2, 6>(p, alpha)?, degree),
        _ => family_from_jets(&field_jets::<S, 3, 10>(p, alpha)?, degree),
    }
}
