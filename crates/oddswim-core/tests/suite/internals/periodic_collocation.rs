//! Tests of `periodic::collocation`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::periodic::collocation::*;

#[test]
fn differentiation_matrix_is_exact_on_the_band() {
    // d/dt of cos(m w t + 0.3) for every m the interpolant holds, against the derivative
    // by hand: -m w sin(m w t + 0.3).
    let grid = Grid::new(17, 1.7);
    for m in 0..=grid.half() {
        let x: Vec<f64> = (0..17)
            .map(|j| (m as f64 * 1.7 * grid.time(j) + 0.3).cos())
            .collect();
        for j in 0..17 {
            let dx: f64 = (0..17).map(|k| grid.derivative(j, k) * x[k]).sum();
            let exact = -(m as f64) * 1.7 * (m as f64 * 1.7 * grid.time(j) + 0.3).sin();
            assert!((dx - exact).abs() < 1e-12, "m {m} j {j}: {dx} vs {exact}");
        }
    }
}

#[test]
fn dft_inverts_series_at() {
    let grid = Grid::new(9, 2.0);
    let x: Vec<C64> = (0..9)
        .map(|j| C64::new((j as f64 * 0.7).sin(), j as f64 * 0.1))
        .collect();
    let c = grid.dft(&x);
    for j in 0..9 {
        assert!((series_at(&c, 2.0, grid.time(j)) - x[j]).norm() < 1e-14);
    }
}
