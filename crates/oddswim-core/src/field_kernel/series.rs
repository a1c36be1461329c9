//! The fields g = (-R)^{-1} B K as jets in the shape offsets, by a series solve: -R_loc's jet
//! (a part in alpha_-1 plus a part in alpha_+1, no mixed terms), its LDL^T at the centre, then
//! one triangular solve per coefficient. `fields::field_jets` is the reference.

use super::lanes::{combine, trig, AngleJet, Lanes, Mat5, Vec5};

/// A = -R_loc as A0 + Ax x + Ay y + Axx x^2 + Ayy y^2 + ..., to x^(T-1) and y^(T-1), in that
/// order (P = 2T - 1 parts), with x, y the offsets of alpha_-1 and alpha_+1 (the closed form
/// of `resistance::r_loc_of`, collected the same way), with rows and columns permuted into the
/// elimination order.
#[inline(always)]
pub fn minus_resistance<const W: usize, const T: usize, const P: usize>(
    nu: f64,
    ta: &[AngleJet<W, T>; 4],
    tb: &[AngleJet<W, T>; 4],
    out: &mut [Mat5<W>; P],
) {
    const { assert!(P == 2 * T - 1) };
    let (hm, hn, qm, em) = (
        (nu - 1.0) / 2.0,
        nu / 2.0,
        (nu - 1.0) / 4.0,
        (nu - 1.0) / 8.0,
    );
    let [sa, ca, s2a, c2a] = ta;
    let [sb, cb, s2b, c2b] = tb;
    // Each entry of R: a constant, its alpha_-1 part, its alpha_+1 part.
    let e = |c: f64, a: AngleJet<W, T>, b: AngleJet<W, T>| (c, a, b);
    let none = [Lanes::ZERO; T];
    let r = [
        [
            e(-(nu + 2.0), combine(&[(hm, c2a)]), combine(&[(hm, c2b)])),
            e(0.0, combine(&[(hm, s2a)]), combine(&[(hm, s2b)])),
            e(
                0.0,
                combine(&[(-hn, sa), (-qm, s2a)]),
                combine(&[(hn, sb), (qm, s2b)]),
            ),
            e(0.0, combine(&[(-hn, sa)]), none),
            e(0.0, none, combine(&[(hn, sb)])),
        ],
        [
            e(0.0, none, none), // symmetric: filled below
            e(
                -(2.0 * nu + 1.0),
                combine(&[(-hm, c2a)]),
                combine(&[(-hm, c2b)]),
            ),
            e(
                0.0,
                combine(&[(hn, ca), (qm, c2a)]),
                combine(&[(-hn, cb), (-qm, c2b)]),
            ),
            e(0.0, combine(&[(hn, ca)]), none),
            e(0.0, none, combine(&[(-hn, cb)])),
        ],
        [
            e(0.0, none, none),
            e(0.0, none, none),
            e(
                -(nu + 0.25),
                combine(&[(-hn, ca), (-em, c2a)]),
                combine(&[(-hn, cb), (-em, c2b)]),
            ),
            e(-nu / 3.0, combine(&[(-nu / 4.0, ca)]), none),
            e(-nu / 3.0, none, combine(&[(-nu / 4.0, cb)])),
        ],
        [
            e(0.0, none, none),
            e(0.0, none, none),
            e(0.0, none, none),
            e(-nu / 3.0, none, none),
            e(0.0, none, none),
        ],
        [
            e(0.0, none, none),
            e(0.0, none, none),
            e(0.0, none, none),
            e(0.0, none, none),
            e(-nu / 3.0, none, none),
        ],
    ];
    // Rows and columns go straight to their place in the elimination order; every entry of
    // `out` is written, so a caller may reuse it without clearing it.
    for i in 0..5 {
        for j in i..5 {
            let (c, a, b) = &r[i][j];
            // A = -R: the value, then x^m (part 2m - 1) and y^m (part 2m).
            let (pi, pj) = (POSITION[i], POSITION[j]);
            let v = -(Lanes::splat(*c) + a[0] + b[0]);
            out[0][pi][pj] = v;
            out[0][pj][pi] = v;
            for m in 1..T {
                for (o, v) in [(2 * m - 1, -a[m]), (2 * m, -b[m])] {
                    out[o][pi][pj] = v;
                    out[o][pj][pi] = v;
                }
            }
        }
    }
}

/// LDL^T of a symmetric positive definite A0: unit lower L and 1/D.
#[inline(always)]
pub fn ldl<const W: usize>(a: &Mat5<W>) -> (Mat5<W>, Vec5<W>) {
    let mut l = [[Lanes::ZERO; 5]; 5];
    let mut d = [Lanes::ZERO; 5];
    let mut inv = [Lanes::ZERO; 5];
    for j in 0..5 {
        let mut dj = a[j][j];
        for k in 0..j {
            dj = dj - l[j][k] * l[j][k] * d[k];
        }
        d[j] = dj;
        inv[j] = Lanes::splat(1.0).map2(dj, |o, v| o / v);
        for i in j + 1..5 {
            let mut v = a[i][j];
            for k in 0..j {
                v = v - l[i][k] * l[j][k] * d[k];
            }
            l[i][j] = v * inv[j];
        }
    }
    (l, inv)
}

/// r <- A0^{-1} r, in place.
#[inline(always)]
fn solve<const W: usize>(l: &Mat5<W>, inv: &Vec5<W>, y: &mut Vec5<W>) {
    for i in 0..5 {
        for k in 0..i {
            y[i] = y[i] - l[i][k] * y[k];
        }
    }
    for i in 0..5 {
        y[i] = y[i] * inv[i];
    }
    for i in (0..5).rev() {
        for k in i + 1..5 {
            y[i] = y[i] - l[k][i] * y[k];
        }
    }
}

/// Where the alpha_-1 (or alpha_+1) part of A can be non-zero, in the elimination order: the
/// rows and columns of the rigid body and of that joint, except its own diagonal entry nu/3.
const fn pattern(joint: usize) -> [[bool; 5]; 5] {
    let mut m = [[false; 5]; 5];
    let mut i = 0;
    while i < 5 {
        let mut j = 0;
        while j < 5 {
            let (oi, oj) = (ORDER[i], ORDER[j]);
            let (on_i, on_j) = (oi < 3 || oi == joint, oj < 3 || oj == joint);
            m[i][j] = on_i && on_j && !(oi == joint && oj == joint);
            j += 1;
        }
        i += 1;
    }
    m
}
const PATTERN_X: [[bool; 5]; 5] = pattern(3);
const PATTERN_Y: [[bool; 5]; 5] = pattern(4);

/// r <- r - m v, over the entries `on` allows (a constant, so the rest compile away).
#[inline(always)]
fn matvec_sub<const W: usize>(m: &Mat5<W>, v: &Vec5<W>, r: &mut Vec5<W>, on: &[[bool; 5]; 5]) {
    for i in 0..5 {
        for j in 0..5 {
            if on[i][j] {
                r[i] = r[i] - m[i][j] * v[j];
            }
        }
    }
}

/// The order of elimination: the shape rows first, whose pivots nu/3 are exact.
const ORDER: [usize; 5] = [3, 4, 0, 1, 2];
/// POSITION[ORDER[p]] = p.
const POSITION: [usize; 5] = [2, 3, 4, 0, 1];

/// The series solve, coefficient by coefficient (graded: 1, x, y, x^2, xy, y^2, x^3, x^2 y,
/// x y^2, y^3): the terms A_hi g that feed coefficient m, as (part of A in `minus_resistance`'s order,
/// coefficient of g it multiplies), and how many of them there are. A's jet has no mixed terms.
type Step = (usize, [(usize, usize); 3], usize);
const STEPS: [Step; 9] = [
    (1, [(1, 0), (0, 0), (0, 0)], 1),
    (2, [(2, 0), (0, 0), (0, 0)], 1),
    (3, [(1, 1), (3, 0), (0, 0)], 2),
    (4, [(1, 2), (2, 1), (0, 0)], 2),
    (5, [(2, 2), (4, 0), (0, 0)], 2),
    (6, [(1, 3), (3, 1), (5, 0)], 3),
    (7, [(1, 4), (3, 2), (2, 3)], 3),
    (8, [(1, 5), (2, 4), (4, 1)], 3),
    (9, [(2, 5), (4, 2), (6, 0)], 3),
];

/// B K's column c, (0, 0, 0, k_0c, k_1c), in the elimination order: the right-hand side of the
/// series solve for g_(c+1).
#[inline(always)]
pub fn stiffness_column<const W: usize>(k: &[[f64; 2]; 2], c: usize) -> Vec5<W> {
    ORDER.map(|i| {
        if i >= 3 {
            Lanes::splat(k[i - 3][c])
        } else {
            Lanes::ZERO
        }
    })
}

/// g = A^{-1} rhs degree by degree: A0 g_d = -(A_hi g)_d. A (from `minus_resistance`, enough parts for
/// the order) and rhs are in the elimination order; g comes out in the model's. Only the first
/// C coefficients (1: the value, 3: order 1, 6: order 2, 10: order 3) are computed.
#[inline(always)]
pub fn field_series<const W: usize, const C: usize>(
    a: &[Mat5<W>],
    l: &Mat5<W>,
    inv: &Vec5<W>,
    rhs: &Vec5<W>,
) -> [Vec5<W>; C] {
    let mut p: [Vec5<W>; C] = [*rhs; C];
    solve(l, inv, &mut p[0]);
    for &(m, terms, n) in &STEPS[..C - 1] {
        let mut r = [Lanes::ZERO; 5];
        for &(part, c) in &terms[..n] {
            // Odd parts are powers of x (alpha_-1), even ones of y.
            let on = if part % 2 == 1 {
                &PATTERN_X
            } else {
                &PATTERN_Y
            };
            matvec_sub(&a[part], &p[c], &mut r, on);
        }
        solve(l, inv, &mut r);
        p[m] = r;
    }
    p.map(|v| std::array::from_fn(|c| v[POSITION[c]]))
}

/// sin, cos, sin 2a, cos 2a of one angle.
pub fn angle_trig(a: f64) -> [f64; 4] {
    let (s, c) = a.sin_cos();
    let (s2, c2) = (2.0 * a).sin_cos();
    [s, c, s2, c2]
}

/// The model's constants for the kernel.
#[derive(Clone, Copy, Debug)]
pub struct KernelParams {
    pub nu: f64,
    /// The stiffness matrix K = [[k, ko], [-ko, k]].
    pub stiffness: [[f64; 2]; 2],
}

impl KernelParams {
    pub fn of(p: &crate::params::ParamsS<f64>) -> KernelParams {
        KernelParams {
            nu: p.nu,
            stiffness: p.stiffness(),
        }
    }
}

/// Jets of g1 and g2 about one shape (theta = 0), their first C graded coefficients in plain
/// f64 (1, x, y, x^2, ...), from R's jet to T terms per angle (P = 2T - 1 parts of A).
#[inline(always)]
pub fn fields_at<const T: usize, const P: usize, const C: usize>(
    p: &KernelParams,
    alpha: [f64; 2],
) -> [[[f64; 5]; C]; 2] {
    let [ta, tb] = alpha.map(|a| {
        // One sincos per angle, and the double angle from it (to a few ulps): on a grid the
        // trig is per line and costs nothing, but two sincos per angle were 12 % of a profile
        // of steady_cycle.
        let (s, c) = a.sin_cos();
        let t = [s, c, 2.0 * s * c, (c - s) * (c + s)].map(Lanes::<1>::splat);
        trig::<1, T>(t[0], t[1], t[2], t[3])
    });
    let mut am = [[[Lanes::ZERO; 5]; 5]; P];
    minus_resistance(p.nu, &ta, &tb, &mut am);
    let (l, inv) = ldl(&am[0]);
    let k = p.stiffness;
    std::array::from_fn(|c| {
        let g: [Vec5<1>; C] = field_series(&am, &l, &inv, &stiffness_column(&k, c));
        g.map(|v| v.map(|e| e.0[0]))
    })
}

/// The fields g1, g2 at one shape (theta = 0), with their first derivatives in alpha_-1 and
/// alpha_+1 when `derivatives`: out[i] = [g_i, d g_i / d alpha_-1, d g_i / d alpha_+1]. The same
/// as `fields::field_jets` of order 1 (tested to 1e-13), for the ODE right-hand sides.
pub fn fields_f64(p: &KernelParams, alpha: [f64; 2], derivatives: bool) -> [[[f64; 5]; 3]; 2] {
    if derivatives {
        fields_at::<3, 5, 3>(p, alpha)
    } else {
        fields_at::<3, 5, 1>(p, alpha).map(|[g]| [g, [0.0; 5], [0.0; 5]])
    }
}
