//! Which minors the search tries on a box that det L does not decide: the candidates largest at
//! the box's centre, in f64. A heuristic for speed only: the checker never uses it.

use super::enclosure::{degree_of, values};
use crate::brackets::{degree_five, family};
use crate::fields::field_jets;
use crate::linalg::det;
use crate::params::ParamsS;

/// The minors of the family up to `degree` (4: other than det L; 5: with a degree-5 column)
/// ordered by |value| at the point alpha in f64: the candidates most likely to be bounded away
/// from 0 on a box around it.
pub(super) fn best_minors(
    p: &ParamsS<f64>,
    alpha: [f64; 2],
    count: usize,
    degree: u8,
) -> Vec<[u8; 5]> {
    let cols = if degree >= 5 {
        field_jets::<f64, 4, 15>(p, &alpha)
            .and_then(|g| degree_five(&g))
            .map(values)
    } else {
        family(p, &alpha, 4)
    };
    let Ok(cols) = cols else {
        return Vec::new();
    };
    let mut scored: Vec<(f64, [u8; 5])> = five_subsets_of(cols.len())
        .filter(|s| degree_of(s) == degree.max(4))
        .map(|s| {
            let d: f64 = det(std::array::from_fn(|r| cols[s[r] as usize]));
            (d.abs(), s)
        })
        .filter(|(d, _)| d.is_finite() && *d > 0.0)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    scored.into_iter().take(count).map(|(_, s)| s).collect()
}

/// All 126 increasing 5-subsets of the 9 columns, in increasing bit-mask order.
pub fn five_subsets() -> impl Iterator<Item = [u8; 5]> {
    five_subsets_of(9)
}

/// All increasing 5-subsets of `n` columns (n <= 17), in increasing bit-mask order.
fn five_subsets_of(n: usize) -> impl Iterator<Item = [u8; 5]> {
    let n = n.min(17) as u8;
    (0u32..1 << n)
        .filter(|m| m.count_ones() == 5)
        .map(move |m| {
            let mut s = [0u8; 5];
            let mut n_set = 0;
            for c in 0..n {
                if m & (1 << c) != 0 {
                    s[n_set] = c;
                    n_set += 1;
                }
            }
            s
        })
}
