//! The det L kernel for grids: W shapes at once, on the f64 field kernel (`field_kernel`).
//!
//! `detl::det_l_generic` is the reference. On top of the fields' series solve this takes the
//! brackets to order 1 with the products written out, and the 5 x 5 determinant pivots lane by
//! lane, by blends. So there are no branches, and each operation runs on W lanes, which the
//! compiler turns into AVX2 or AVX-512 instructions. `multiversion` picks the widest at run
//! time. Every lane does the same IEEE operations in the same order, so a point's value does
//! not depend on its lane, the instruction set or the number of threads.

use crate::field_kernel::lanes::{trig, Lanes, Mat5, Vec5, LANES_AVX2, LANES_AVX512};
use crate::field_kernel::series::{field_series, ldl, minus_resistance, stiffness_column};
use crate::field_kernel::KernelParams;

/// A field as an order-2 jet: coefficients of 1, x, y, x^2, xy, y^2, each a 5-vector.
type Order2Jet<const W: usize> = [Vec5<W>; 6];
/// An order-1 jet: 1, x, y.
type Order1Jet<const W: usize> = [Vec5<W>; 3];

/// Component c of a field and its two shape derivatives, as order-1 jets.
#[inline(always)]
fn component_jets<const W: usize>(f: &Order2Jet<W>, c: usize) -> [[Lanes<W>; 3]; 3] {
    [
        [f[0][c], f[1][c], f[2][c]],
        [f[1][c], f[3][c] * 2.0, f[4][c]],
        [f[2][c], f[4][c], f[5][c] * 2.0],
    ]
}

#[inline(always)]
fn product_order1<const W: usize>(p: [Lanes<W>; 3], q: [Lanes<W>; 3]) -> [Lanes<W>; 3] {
    [
        p[0] * q[0],
        p[0] * q[1] + p[1] * q[0],
        p[0] * q[2] + p[2] * q[0],
    ]
}

/// [X, Y] at theta = 0 to order 1 (`brackets::bracket` on these jets):
/// X_theta J Y - Y_theta J X + sum_a (X_a d_a Y - Y_a d_a X), J v = (-v_y, v_x, 0, 0, 0).
#[inline(always)]
fn bracket_order1<const W: usize>(x: &Order2Jet<W>, y: &Order2Jet<W>) -> Order1Jet<W> {
    let mut xs = [[[Lanes::ZERO; 3]; 3]; 5];
    let mut ys = [[[Lanes::ZERO; 3]; 3]; 5];
    for c in 0..5 {
        xs[c] = component_jets(x, c);
        ys[c] = component_jets(y, c);
    }
    let mut z: Order1Jet<W> = [[Lanes::ZERO; 5]; 3];
    for c in 0..5 {
        let mut t = [Lanes::ZERO; 3];
        let mut acc = |s: f64, p: [Lanes<W>; 3], q: [Lanes<W>; 3]| {
            let m = product_order1(p, q);
            for i in 0..3 {
                t[i] = t[i] + m[i] * s;
            }
        };
        match c {
            0 => {
                acc(-1.0, xs[2][0], ys[1][0]);
                acc(1.0, ys[2][0], xs[1][0]);
            }
            1 => {
                acc(1.0, xs[2][0], ys[0][0]);
                acc(-1.0, ys[2][0], xs[0][0]);
            }
            _ => {}
        }
        for a in 0..2 {
            acc(1.0, xs[3 + a][0], ys[c][1 + a]);
            acc(-1.0, ys[3 + a][0], xs[c][1 + a]);
        }
        for i in 0..3 {
            z[i][c] = t[i];
        }
    }
    z
}

/// [X, Y] at theta = 0 as a value, from order-1 jets.
#[inline(always)]
fn bracket_value<const W: usize>(x: &Order1Jet<W>, y: &Order1Jet<W>) -> Vec5<W> {
    let mut z = [Lanes::ZERO; 5];
    for c in 0..5 {
        let mut t = match c {
            0 => y[0][2] * x[0][1] - x[0][2] * y[0][1],
            1 => x[0][2] * y[0][0] - y[0][2] * x[0][0],
            _ => Lanes::ZERO,
        };
        for a in 0..2 {
            t = t + x[0][3 + a] * y[1 + a][c] - y[0][3 + a] * x[1 + a][c];
        }
        z[c] = t;
    }
    z
}

/// det of a 5 x 5 by Gaussian elimination with partial pivoting, lane by lane: the pivot
/// search is a run of compare-and-swap, which compiles to blends rather than branches.
/// (The Laplace expansion, division-free, lost up to 3x more digits at the straight shape.)
#[inline(always)]
fn det5<const W: usize>(m: &[Vec5<W>; 5]) -> Lanes<W> {
    let mut a = *m;
    let mut sign = Lanes::splat(1.0);
    let mut det = Lanes::splat(1.0);
    for j in 0..5 {
        for i in j + 1..5 {
            // Lanes where row i has the larger entry in column j swap rows i and j.
            let swap: [bool; W] = std::array::from_fn(|l| a[i][j].0[l].abs() > a[j][j].0[l].abs());
            for c in j..5 {
                let (x, y) = (a[j][c], a[i][c]);
                a[j][c] = Lanes(std::array::from_fn(
                    |l| if swap[l] { y.0[l] } else { x.0[l] },
                ));
                a[i][c] = Lanes(std::array::from_fn(
                    |l| if swap[l] { x.0[l] } else { y.0[l] },
                ));
            }
            sign = Lanes(std::array::from_fn(|l| {
                if swap[l] {
                    -sign.0[l]
                } else {
                    sign.0[l]
                }
            }));
        }
        let piv = a[j][j];
        det = det * piv;
        // A zero pivot means a zero column below the diagonal: det is 0, and no NaN is made.
        let inv = Lanes(piv.0.map(|v| if v == 0.0 { 0.0 } else { 1.0 / v }));
        for i in j + 1..5 {
            let f = a[i][j] * inv;
            for c in j + 1..5 {
                a[i][c] = a[i][c] - f * a[j][c];
            }
        }
    }
    det * sign
}

/// The columns of L at W shapes (alpha_m1 = a[i], alpha_p1 = b), given their `angle_trig`.
#[inline(always)]
fn columns<const W: usize>(
    p: &KernelParams,
    a: &[[f64; 4]; W],
    b: &[f64; 4],
    am: &mut [Mat5<W>; 5],
) -> [Vec5<W>; 5] {
    let col = |t: usize| Lanes(std::array::from_fn(|i| a[i][t]));
    let ta = trig::<W, 3>(col(0), col(1), col(2), col(3));
    let s = |t: usize| Lanes::splat(b[t]);
    let tb = trig::<W, 3>(s(0), s(1), s(2), s(3));
    minus_resistance(p.nu, &ta, &tb, am);
    let (l, inv) = ldl(&am[0]);
    let k = p.stiffness;
    let g1: Order2Jet<W> = field_series(am, &l, &inv, &stiffness_column(&k, 0));
    let g2: Order2Jet<W> = field_series(am, &l, &inv, &stiffness_column(&k, 1));
    let b12 = bracket_order1(&g1, &g2);
    let first = |f: &Order2Jet<W>| -> Order1Jet<W> { [f[0], f[1], f[2]] };
    let b112 = bracket_value(&first(&g1), &b12);
    let b212 = bracket_value(&first(&g2), &b12);
    [g1[0], g2[0], b12[0], b112, b212]
}

/// det L along one grid row: the shapes (a_j, b) for the `angle_trig` values `a` of the
/// columns, into `out` (same length). The last partial block repeats its last shape.
#[multiversion::multiversion(targets("x86_64+avx512f+avx512dq+avx512vl", "x86_64+avx2+fma"))]
pub fn det_l_row(p: &KernelParams, a: &[[f64; 4]], b: &[f64; 4], out: &mut [f64]) {
    // The working set of a block lives in L1, not in registers; with AVX2's 16 registers of 4
    // lanes, blocks of 4 measured 1.22x faster than blocks of 8 (149 against 182 ms for the
    // 1024^2 map on an AMD EPYC). The lane count does not change any value.
    if multiversion::target::selected_target!().supports_feature_str("avx512f") {
        row_in_blocks::<LANES_AVX512>(p, a, b, out)
    } else {
        row_in_blocks::<LANES_AVX2>(p, a, b, out)
    }
}

#[inline(always)]
pub fn row_in_blocks<const W: usize>(
    p: &KernelParams,
    a: &[[f64; 4]],
    b: &[f64; 4],
    out: &mut [f64],
) {
    // A's jet, cleared once per row rather than once per block (the clearing was 8 % of a
    // profile); `minus_resistance` overwrites all of it.
    let mut am = [[[Lanes::ZERO; 5]; 5]; 5];
    for (ac, oc) in a.chunks(W).zip(out.chunks_mut(W)) {
        let block: [[f64; 4]; W] = std::array::from_fn(|i| ac[i.min(ac.len() - 1)]);
        let v = det5(&columns(p, &block, b, &mut am)).0;
        oc.copy_from_slice(&v[..oc.len()]);
    }
}
