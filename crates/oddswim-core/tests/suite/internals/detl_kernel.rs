//! Tests of `detl_kernel`, moved out of the crate so that `cargo test` compiles the engine once.

use oddswim_core::detl_kernel::*;
use oddswim_core::field_kernel::angle_trig;
use oddswim_core::field_kernel::lanes::{LANES_AVX2, LANES_AVX512};
use oddswim_core::field_kernel::KernelParams;

/// Every lane does the same operations, so the block width cannot change a value: the
/// widths of the AVX2 and AVX-512 paths, one lane, and the run-time dispatch (whatever this
/// CPU has) agree bit for bit (on rows whose
/// length is a multiple of neither, so that partial blocks are compared too).
#[test]
fn the_block_width_changes_no_value() {
    let p = KernelParams::of(
        &oddswim_core::params::Params::new(1.7, 0.8, 0.25)
            .expect("valid")
            .to_scalar::<f64>(),
    );
    let a: Vec<[f64; 4]> = (0..13)
        .map(|i| angle_trig(-3.0 + 0.47 * i as f64))
        .collect();
    let b = angle_trig(0.9);
    let row = |w: usize| {
        let mut out = vec![0.0_f64; a.len()];
        match w {
            1 => row_in_blocks::<1>(&p, &a, &b, &mut out),
            LANES_AVX2 => row_in_blocks::<LANES_AVX2>(&p, &a, &b, &mut out),
            _ => row_in_blocks::<LANES_AVX512>(&p, &a, &b, &mut out),
        }
        out.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(row(1), row(LANES_AVX2));
    assert_eq!(row(1), row(LANES_AVX512));
    let mut dispatched = vec![0.0_f64; a.len()];
    det_l_row(&p, &a, &b, &mut dispatched);
    // The instruction set does not change a value either (no fused operations).
    let bits: Vec<u64> = dispatched.iter().map(|v| v.to_bits()).collect();
    assert_eq!(bits, row(1));
}
