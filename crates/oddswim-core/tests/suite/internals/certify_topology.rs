//! Tests of `certify::topology`, moved out of the crate so that `cargo test` compiles the engine once.

use super::certify_structure::at;
use oddswim_core::certify::enclosure::Arithmetic;
use oddswim_core::certify::structure::{sigma_structure, StructureOptions};
use oddswim_core::certify::topology::*;

/// The winding of a traced curve: the sum of its steps, each wrapped onto (-pi, pi].
fn winding(points: &[[f64; 2]]) -> (i64, i64) {
    let mut total = [0.0f64; 2];
    for w in points.windows(2).chain(std::iter::once(
        [points[points.len() - 1], points[0]].as_slice(),
    )) {
        for (t, k) in total.iter_mut().zip(0..2) {
            *t += oddswim_core::sigma::wrap(w[1][k] - w[0][k]);
        }
    }
    let turns = |t: f64| (t / (2.0 * std::f64::consts::PI)).round() as i64;
    (turns(total[0]), turns(total[1]))
}

#[test]
fn at_nu_2_sigma_is_smooth_with_growth_2_3_4_5_and_its_components_are_the_traced_curves() {
    let s = sigma_structure(&at(2.0), &StructureOptions::default()).expect("runs");
    assert!(s.certified() && s.sigma_boxes().count() > 0);
    let t = topology(&at(2.0), &s, Arithmetic::Fast).expect("runs");
    assert_eq!(t.failure, None);
    // The independent method: Sigma traced in f64 from a 256 x 256 grid of det L.
    let p = oddswim_core::params::Params::new(2.0, 1.0, 0.0).expect("valid");
    let traced = oddswim_core::sigma::trace(&p, 256, &|_, _| {}).expect("traces");
    assert_eq!(t.components, Some(traced.curves.len()));
    // The same windings, each up to the direction of travel.
    let norm = |(p, q): (i64, i64)| if (p, q) < (0, 0) { (-p, -q) } else { (p, q) };
    let mut mine: Vec<(i64, i64)> = t.windings.iter().map(|&w| norm(w)).collect();
    let mut theirs: Vec<(i64, i64)> = traced
        .curves
        .iter()
        .map(|c| norm(winding(&c.points)))
        .collect();
    mine.sort();
    theirs.sort();
    eprintln!("nu = 2: {} arcs, windings {mine:?}", t.arcs);
    assert_eq!(mine, theirs);
}
