//! The det L kernel for grids: W shapes at once, laid out structure-of-arrays, in f64.
//!
//! `detl::det_l_generic` is the reference; this computes the same quantity, using structure
//! the generic code cannot see:
//! - R_loc is a part in alpha_-1 plus a part in alpha_+1, so its jets have no mixed term, and on
//!   a grid its sines and cosines are one per grid line, not one per point;
//! - A0 = -R_loc(alpha) is symmetric positive definite, so LDL^T needs no pivoting;
//! - the 5 x 5 determinant pivots lane by lane, by blends.
//!
//! So there are no branches, and each operation runs on W lanes, which the compiler
//! turns into AVX2 or AVX-512 instructions. `multiversion` picks the widest at run time.
//! Every lane does the same IEEE operations in the same order, so a point's value does not
//! depend on its lane, the instruction set or the number of threads.

use std::ops::{Add, Mul, Neg, Sub};

/// Shapes per block of the grid kernel: one AVX-512 register where the CPU has AVX-512, one
/// AVX2 register otherwise (`det_l_row` picks at run time). The code is generic in the lane
/// count W; the ODE right-hand sides and the bracket family use W = 1.
pub const LANES_AVX512: usize = 8;
pub const LANES_AVX2: usize = 4;

#[derive(Clone, Copy, Debug)]
pub(crate) struct L<const W: usize>(pub(crate) [f64; W]);

impl<const W: usize> L<W> {
    pub(crate) const Z: Self = L([0.0; W]);
    #[inline(always)]
    pub(crate) fn splat(x: f64) -> Self {
        L([x; W])
    }
    #[inline(always)]
    fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        L(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
}

impl<const W: usize> Add for L<W> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
}
impl<const W: usize> Sub for L<W> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
}
impl<const W: usize> Mul for L<W> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
}
impl<const W: usize> Mul<f64> for L<W> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        self * L::splat(o)
    }
}
impl<const W: usize> Neg for L<W> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        L(self.0.map(|a| -a))
    }
}

/// A function of one angle as a jet in its offset d: coefficients of 1, d, ..., d^(T-1).
pub(crate) type Tri<const W: usize, const T: usize> = [L<W>; T];

/// sin, cos, sin 2x, cos 2x of the angles x + d, as jets of T terms in d (T <= 4). Each
/// coefficient is the derivative's sign pattern times 2^m / m! (exact for m <= 2).
#[inline(always)]
pub(crate) fn trig<const W: usize, const T: usize>(
    s: L<W>,
    c: L<W>,
    s2: L<W>,
    c2: L<W>,
) -> [Tri<W, T>; 4] {
    const FACTORIAL: [f64; 4] = [1.0, 1.0, 2.0, 6.0];
    // The m-th derivatives of sin and cos cycle through (s, c, -s, -c) and (c, -s, -c, s).
    let series = |v: [L<W>; 4], two: f64| -> Tri<W, T> {
        std::array::from_fn(|m| {
            let f = two.powi(m as i32) / FACTORIAL[m];
            if f == 1.0 {
                v[m % 4]
            } else {
                v[m % 4] * f
            }
        })
    };
    [
        series([s, c, -s, -c], 1.0),
        series([c, -s, -c, s], 1.0),
        series([s2, c2, -s2, -c2], 2.0),
        series([c2, -s2, -c2, s2], 2.0),
    ]
}

#[inline(always)]
fn lin<const W: usize, const T: usize>(terms: &[(f64, &Tri<W, T>)]) -> Tri<W, T> {
    let mut t = [L::Z; T];
    for (w, f) in terms {
        for m in 0..T {
            t[m] = t[m] + f[m] * *w;
        }
    }
    t
}

pub(crate) type M5<const W: usize> = [[L<W>; 5]; 5];
pub(crate) type V5<const W: usize> = [L<W>; 5];

/// A = -R_loc as A0 + Ax x + Ay y + Axx x^2 + Ayy y^2 + ..., to x^(T-1) and y^(T-1), in that
/// order (P = 2T - 1 parts), with x, y the offsets of alpha_-1 and alpha_+1 (the closed form
/// of `resistance::r_loc_of`, collected the same way), with rows and columns permuted into the
/// elimination order.
#[inline(always)]
pub(crate) fn minus_r<const W: usize, const T: usize, const P: usize>(
    nu: f64,
    ta: &[Tri<W, T>; 4],
    tb: &[Tri<W, T>; 4],
    out: &mut [M5<W>; P],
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
    let e = |c: f64, a: Tri<W, T>, b: Tri<W, T>| (c, a, b);
    let none = [L::Z; T];
    let r = [
        [
            e(-(nu + 2.0), lin(&[(hm, c2a)]), lin(&[(hm, c2b)])),
            e(0.0, lin(&[(hm, s2a)]), lin(&[(hm, s2b)])),
            e(
                0.0,
                lin(&[(-hn, sa), (-qm, s2a)]),
                lin(&[(hn, sb), (qm, s2b)]),
            ),
            e(0.0, lin(&[(-hn, sa)]), none),
            e(0.0, none, lin(&[(hn, sb)])),
        ],
        [
            e(0.0, none, none), // symmetric: filled below
            e(-(2.0 * nu + 1.0), lin(&[(-hm, c2a)]), lin(&[(-hm, c2b)])),
            e(
                0.0,
                lin(&[(hn, ca), (qm, c2a)]),
                lin(&[(-hn, cb), (-qm, c2b)]),
            ),
            e(0.0, lin(&[(hn, ca)]), none),
            e(0.0, none, lin(&[(-hn, cb)])),
        ],
        [
            e(0.0, none, none),
            e(0.0, none, none),
            e(
                -(nu + 0.25),
                lin(&[(-hn, ca), (-em, c2a)]),
                lin(&[(-hn, cb), (-em, c2b)]),
            ),
            e(-nu / 3.0, lin(&[(-nu / 4.0, ca)]), none),
            e(-nu / 3.0, none, lin(&[(-nu / 4.0, cb)])),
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
            let v = -(L::splat(*c) + a[0] + b[0]);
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
pub(crate) fn ldl<const W: usize>(a: &M5<W>) -> (M5<W>, V5<W>) {
    let mut l = [[L::Z; 5]; 5];
    let mut d = [L::Z; 5];
    let mut inv = [L::Z; 5];
    for j in 0..5 {
        let mut dj = a[j][j];
        for k in 0..j {
            dj = dj - l[j][k] * l[j][k] * d[k];
        }
        d[j] = dj;
        inv[j] = L::splat(1.0).map2(dj, |o, v| o / v);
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
fn solve<const W: usize>(l: &M5<W>, inv: &V5<W>, y: &mut V5<W>) {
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
fn matvec_sub<const W: usize>(m: &M5<W>, v: &V5<W>, r: &mut V5<W>, on: &[[bool; 5]; 5]) {
    for i in 0..5 {
        for j in 0..5 {
            if on[i][j] {
                r[i] = r[i] - m[i][j] * v[j];
            }
        }
    }
}

/// A field as an order-2 jet: coefficients of 1, x, y, x^2, xy, y^2, each a 5-vector.
type F6<const W: usize> = [V5<W>; 6];
/// An order-1 jet: 1, x, y.
type F3<const W: usize> = [V5<W>; 3];

/// The order of elimination: the shape rows first, whose pivots nu/3 are exact.
const ORDER: [usize; 5] = [3, 4, 0, 1, 2];
/// POSITION[ORDER[p]] = p.
const POSITION: [usize; 5] = [2, 3, 4, 0, 1];

/// The series solve, coefficient by coefficient (graded: 1, x, y, x^2, xy, y^2, x^3, x^2 y,
/// x y^2, y^3): the terms A_hi g that feed coefficient m, as (part of A in `minus_r`'s order,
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

/// g = A^{-1} rhs degree by degree: A0 g_d = -(A_hi g)_d. A (from `minus_r`, enough parts for
/// the order) and rhs are in the elimination order; g comes out in the model's. Only the first
/// C coefficients (1: the value, 3: order 1, 6: order 2, 10: order 3) are computed.
#[inline(always)]
pub(crate) fn field<const W: usize, const C: usize>(
    a: &[M5<W>],
    l: &M5<W>,
    inv: &V5<W>,
    rhs: &V5<W>,
) -> [V5<W>; C] {
    let mut p: [V5<W>; C] = [*rhs; C];
    solve(l, inv, &mut p[0]);
    for &(m, terms, n) in &STEPS[..C - 1] {
        let mut r = [L::Z; 5];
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

/// Component c of a field and its two shape derivatives, as order-1 jets.
#[inline(always)]
fn comp<const W: usize>(f: &F6<W>, c: usize) -> [[L<W>; 3]; 3] {
    [
        [f[0][c], f[1][c], f[2][c]],
        [f[1][c], f[3][c] * 2.0, f[4][c]],
        [f[2][c], f[4][c], f[5][c] * 2.0],
    ]
}

#[inline(always)]
fn mul1<const W: usize>(p: [L<W>; 3], q: [L<W>; 3]) -> [L<W>; 3] {
    [
        p[0] * q[0],
        p[0] * q[1] + p[1] * q[0],
        p[0] * q[2] + p[2] * q[0],
    ]
}

/// [X, Y] at theta = 0 to order 1 (`brackets::bracket` on these jets):
/// X_theta J Y - Y_theta J X + sum_a (X_a d_a Y - Y_a d_a X), J v = (-v_y, v_x, 0, 0, 0).
#[inline(always)]
fn bracket1<const W: usize>(x: &F6<W>, y: &F6<W>) -> F3<W> {
    let mut xs = [[[L::Z; 3]; 3]; 5];
    let mut ys = [[[L::Z; 3]; 3]; 5];
    for c in 0..5 {
        xs[c] = comp(x, c);
        ys[c] = comp(y, c);
    }
    let mut z: F3<W> = [[L::Z; 5]; 3];
    for c in 0..5 {
        let mut t = [L::Z; 3];
        let mut acc = |s: f64, p: [L<W>; 3], q: [L<W>; 3]| {
            let m = mul1(p, q);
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
fn bracket0<const W: usize>(x: &F3<W>, y: &F3<W>) -> V5<W> {
    let mut z = [L::Z; 5];
    for c in 0..5 {
        let mut t = match c {
            0 => y[0][2] * x[0][1] - x[0][2] * y[0][1],
            1 => x[0][2] * y[0][0] - y[0][2] * x[0][0],
            _ => L::Z,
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
fn det5<const W: usize>(m: &[V5<W>; 5]) -> L<W> {
    let mut a = *m;
    let mut sign = L::splat(1.0);
    let mut det = L::splat(1.0);
    for j in 0..5 {
        for i in j + 1..5 {
            // Lanes where row i has the larger entry in column j swap rows i and j.
            let swap: [bool; W] = std::array::from_fn(|l| a[i][j].0[l].abs() > a[j][j].0[l].abs());
            for c in j..5 {
                let (x, y) = (a[j][c], a[i][c]);
                a[j][c] = L(std::array::from_fn(
                    |l| if swap[l] { y.0[l] } else { x.0[l] },
                ));
                a[i][c] = L(std::array::from_fn(
                    |l| if swap[l] { x.0[l] } else { y.0[l] },
                ));
            }
            sign = L(std::array::from_fn(|l| {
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
        let inv = L(piv.0.map(|v| if v == 0.0 { 0.0 } else { 1.0 / v }));
        for i in j + 1..5 {
            let f = a[i][j] * inv;
            for c in j + 1..5 {
                a[i][c] = a[i][c] - f * a[j][c];
            }
        }
    }
    det * sign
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

/// The columns of L at W shapes (alpha_m1 = a[i], alpha_p1 = b), given their `angle_trig`.
#[inline(always)]
fn columns<const W: usize>(
    p: &KernelParams,
    a: &[[f64; 4]; W],
    b: &[f64; 4],
    am: &mut [M5<W>; 5],
) -> [V5<W>; 5] {
    let col = |t: usize| L(std::array::from_fn(|i| a[i][t]));
    let ta = trig::<W, 3>(col(0), col(1), col(2), col(3));
    let s = |t: usize| L::splat(b[t]);
    let tb = trig::<W, 3>(s(0), s(1), s(2), s(3));
    minus_r(p.nu, &ta, &tb, am);
    let (l, inv) = ldl(&am[0]);
    let k = p.stiffness;
    // B K's column c, (0, 0, 0, k_0c, k_1c), in the elimination order.
    let rhs = |c: usize| ORDER.map(|i| if i >= 3 { L::splat(k[i - 3][c]) } else { L::Z });
    let g1: F6<W> = field(am, &l, &inv, &rhs(0));
    let g2: F6<W> = field(am, &l, &inv, &rhs(1));
    let b12 = bracket1(&g1, &g2);
    let first = |f: &F6<W>| -> F3<W> { [f[0], f[1], f[2]] };
    let b112 = bracket0(&first(&g1), &b12);
    let b212 = bracket0(&first(&g2), &b12);
    [g1[0], g2[0], b12[0], b112, b212]
}

/// Jets of g1 and g2 about one shape (theta = 0), their first C graded coefficients in plain
/// f64 (1, x, y, x^2, ...), from R's jet to T terms per angle (P = 2T - 1 parts of A).
#[inline(always)]
pub(crate) fn fields_at<const T: usize, const P: usize, const C: usize>(
    p: &KernelParams,
    alpha: [f64; 2],
) -> [[[f64; 5]; C]; 2] {
    let [ta, tb] = alpha.map(|a| {
        // One sincos per angle, and the double angle from it (to a few ulps): on a grid the
        // trig is per line and costs nothing, but two sincos per angle were 12 % of a profile
        // of steady_cycle.
        let (s, c) = a.sin_cos();
        let t = [s, c, 2.0 * s * c, (c - s) * (c + s)].map(L::<1>::splat);
        trig::<1, T>(t[0], t[1], t[2], t[3])
    });
    let mut am = [[[L::Z; 5]; 5]; P];
    minus_r(p.nu, &ta, &tb, &mut am);
    let (l, inv) = ldl(&am[0]);
    let k = p.stiffness;
    std::array::from_fn(|c| {
        // B K's column c, (0, 0, 0, k_0c, k_1c), in the elimination order.
        let rhs = ORDER.map(|i| if i >= 3 { L::splat(k[i - 3][c]) } else { L::Z });
        let g: [V5<1>; C] = field(&am, &l, &inv, &rhs);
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
fn row_in_blocks<const W: usize>(p: &KernelParams, a: &[[f64; 4]], b: &[f64; 4], out: &mut [f64]) {
    // A's jet, cleared once per row rather than once per block (the clearing was 8 % of a
    // profile); `minus_r` overwrites all of it.
    let mut am = [[[L::Z; 5]; 5]; 5];
    for (ac, oc) in a.chunks(W).zip(out.chunks_mut(W)) {
        let block: [[f64; 4]; W] = std::array::from_fn(|i| ac[i.min(ac.len() - 1)]);
        let v = det5(&columns(p, &block, b, &mut am)).0;
        oc.copy_from_slice(&v[..oc.len()]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every lane does the same operations, so the block width cannot change a value: the
    /// widths of the AVX2 and AVX-512 paths, one lane, and the run-time dispatch (whatever this
    /// CPU has) agree bit for bit (on rows whose
    /// length is a multiple of neither, so that partial blocks are compared too).
    #[test]
    fn the_block_width_changes_no_value() {
        let p = KernelParams::of(
            &crate::params::Params::new(1.7, 0.8, 0.25)
                .expect("valid")
                .to_scalar::<f64>(),
        );
        let a: Vec<[f64; 4]> = (0..13)
            .map(|i| angle_trig(-3.0 + 0.47 * i as f64))
            .collect();
        let b = angle_trig(0.9);
        let row = |w: usize| {
            let mut out = vec![0.0; a.len()];
            match w {
                1 => row_in_blocks::<1>(&p, &a, &b, &mut out),
                LANES_AVX2 => row_in_blocks::<LANES_AVX2>(&p, &a, &b, &mut out),
                _ => row_in_blocks::<LANES_AVX512>(&p, &a, &b, &mut out),
            }
            out.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        };
        assert_eq!(row(1), row(LANES_AVX2));
        assert_eq!(row(1), row(LANES_AVX512));
        let mut dispatched = vec![0.0; a.len()];
        det_l_row(&p, &a, &b, &mut dispatched);
        // The instruction set does not change a value either (no fused operations).
        let bits: Vec<u64> = dispatched.iter().map(|v| v.to_bits()).collect();
        assert_eq!(bits, row(1));
    }
}
