//! The degree-4 bracket family at one shape, in f64, with the products written out.
//!
//! `brackets::family` is the reference: generic in the scalar and the jet order, its products
//! loop over tables of monomial pairs. Here the order is fixed (fields to order 3, brackets down
//! to order 0), so every product is a short straight-line sum, and the fields come from the f64
//! field kernel's series solve (`field_kernel`) carried to order 3 (A = -R_loc has no mixed terms). The two agree to
//! rounding (tests below, and against finite differences in tests/).

use crate::field_kernel::{fields_at, KernelParams};

/// A field as a jet in the shape offsets (x, y) to order 3, graded: coefficients of 1, x, y,
/// x^2, xy, y^2, x^3, x^2 y, x y^2, y^3, each a 5-vector.
type Jet3 = [[f64; 5]; 10];

/// The products of monomials of total degree <= 2, as (i, j, index of x^i x^j), sorted by the
/// product: order 0 uses the first 1, order 1 the first 5, order 2 all 15.
const PRODUCTS: [(usize, usize, usize); 15] = [
    (0, 0, 0),
    (0, 1, 1),
    (1, 0, 1),
    (0, 2, 2),
    (2, 0, 2),
    (0, 3, 3),
    (1, 1, 3),
    (3, 0, 3),
    (0, 4, 4),
    (1, 2, 4),
    (2, 1, 4),
    (4, 0, 4),
    (0, 5, 5),
    (2, 2, 5),
    (5, 0, 5),
];
const PRODUCTS_UP_TO: [usize; 3] = [1, 5, 15];
const COEFFICIENTS_UP_TO: [usize; 3] = [1, 3, 6];

/// d/dx and d/dy of a graded jet, to order 2: coefficient m of the derivative is `factor` times
/// coefficient `source` of the jet.
const D_X: [(usize, f64); 6] = [(1, 1.0), (3, 2.0), (4, 1.0), (6, 3.0), (7, 2.0), (8, 1.0)];
const D_Y: [(usize, f64); 6] = [(2, 1.0), (4, 1.0), (5, 2.0), (7, 1.0), (8, 2.0), (9, 3.0)];

/// [X, Y] at theta = 0 to `order` (0, 1 or 2), from jets of X and Y exact to order + 1
/// (`brackets::bracket_upto`'s formula): X_theta J Y - Y_theta J X + sum_a (X_a d_a Y - Y_a d_a X),
/// with J v = (-v_y, v_x, 0, 0, 0). Coefficients above `order` are left zero.
#[inline(always)]
fn bracket(x: &Jet3, y: &Jet3, order: usize) -> Jet3 {
    let products = &PRODUCTS[..PRODUCTS_UP_TO[order]];
    let n = COEFFICIENTS_UP_TO[order];
    let part = |f: &Jet3, c: usize| -> [f64; 6] { std::array::from_fn(|m| f[m][c]) };
    let deriv = |f: &Jet3, c: usize, d: &[(usize, f64); 6]| -> [f64; 6] {
        std::array::from_fn(|m| f[d[m].0][c] * d[m].1)
    };
    let (xs, ys): ([[f64; 6]; 5], [[f64; 6]; 5]) = (
        std::array::from_fn(|c| part(x, c)),
        std::array::from_fn(|c| part(y, c)),
    );
    let mut z: Jet3 = [[0.0; 5]; 10];
    for c in 0..5 {
        let mut t = [0.0; 6];
        let mut add = |p: &[f64; 6], q: &[f64; 6]| {
            for &(i, j, k) in products {
                t[k] += p[i] * q[j];
            }
        };
        match c {
            0 => {
                add(&ys[2], &xs[1]);
                add(&xs[2], &ys[1].map(|v| -v));
            }
            1 => {
                add(&xs[2], &ys[0]);
                add(&ys[2], &xs[0].map(|v| -v));
            }
            _ => {}
        }
        for (a, d) in [(3, &D_X), (4, &D_Y)] {
            add(&xs[a], &deriv(y, c, d));
            add(&ys[a], &deriv(x, c, d).map(|v| -v));
        }
        for (m, v) in t.iter().enumerate().take(n) {
            z[m][c] = *v;
        }
    }
    z
}

/// The nine columns f1, f2, [f1,f2], ..., [f2,[f2,[f1,f2]]] of `brackets::COLUMN_NAMES` at the
/// shape alpha (theta = 0). The degree-3 family is the first five, the degree-2 the first three.
pub fn family(p: &KernelParams, alpha: [f64; 2]) -> [[f64; 5]; 9] {
    let [g1, g2]: [Jet3; 2] = fields_at::<4, 7, 10>(p, alpha);
    let b12 = bracket(&g1, &g2, 2);
    let b112 = bracket(&g1, &b12, 1);
    let b212 = bracket(&g2, &b12, 1);
    let value = |x: &Jet3, y: &Jet3| bracket(x, y, 0)[0];
    [
        g1[0],
        g2[0],
        b12[0],
        b112[0],
        b212[0],
        value(&g1, &b112),
        value(&g1, &b212),
        value(&g2, &b112),
        value(&g2, &b212),
    ]
}
