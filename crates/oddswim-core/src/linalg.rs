//! Gaussian elimination on small dense matrices in any scalar type. The jets need a 5x5 solve in
//! f64, double-double and exact rationals alike, which nalgebra's LU cannot give for rationals.

use crate::error::{Error, Result};
use crate::scalar::Scalar;

/// LU factorisation with partial pivoting of an N x N matrix, kept for repeated solves.
#[derive(Clone, Debug)]
pub struct SmallLu<S, const N: usize> {
    lu: [[S; N]; N],
    perm: [usize; N],
    /// 1 / pivot, so that every solve multiplies instead of dividing.
    inv_pivot: [S; N],
    /// For enclosure types: the preconditioner Y the factorised matrix was multiplied by.
    pre: Option<[[f64; N]; N]>,
}

/// For enclosure types ([`Scalar::PRECONDITION`]): an approximate inverse Y of the midpoint
/// matrix. Y A is then close to the identity, and elimination on it does not inflate the widths
/// (without it, one 5 x 5 interval solve widened thin inputs by 1e4, and the jets compound it).
fn preconditioner<S: Scalar, const N: usize>(a: &[[S; N]; N]) -> Option<[[f64; N]; N]> {
    if !S::PRECONDITION {
        return None;
    }
    let lu = SmallLu::<f64, N>::new(std::array::from_fn(|r| {
        std::array::from_fn(|c| a[r][c].to_f64())
    }))
    .ok()?;
    let mut y = [[0.0; N]; N];
    for c in 0..N {
        let mut e = [0.0; N];
        e[c] = 1.0;
        for (r, v) in lu.solve(&e).into_iter().enumerate() {
            y[r][c] = v;
        }
    }
    y.iter().flatten().all(|v| v.is_finite()).then_some(y)
}

/// Y v in the scalar type (Y's entries are exact f64).
fn apply<S: Scalar, const N: usize>(y: &[[f64; N]; N], v: &[S; N]) -> [S; N] {
    std::array::from_fn(|r| (0..N).fold(S::zero(), |acc, c| acc + S::lift(y[r][c]) * v[c].clone()))
}

/// Y A in the scalar type.
fn apply_rows<S: Scalar, const N: usize>(y: &[[f64; N]; N], a: &[[S; N]; N]) -> [[S; N]; N] {
    let cols: [[S; N]; N] =
        std::array::from_fn(|c| apply(y, &std::array::from_fn(|r| a[r][c].clone())));
    std::array::from_fn(|r| std::array::from_fn(|c| cols[c][r].clone()))
}

/// Why elimination stopped early.
enum Stop {
    /// A column with no non-zero pivot: the matrix is singular.
    ZeroPivot,
    /// A pivot that is not a finite number (overflow, or an unbounded interval).
    NonFinitePivot,
}

/// Elimination with partial pivoting in place. A zero pivot stops it, except in the last column,
/// where nothing divides by the pivot: `det` needs that, since at a point of Sigma the value of
/// det L may round to exactly zero while its jet (gradient) does not.
fn eliminate<S: Scalar, const N: usize>(
    a: &mut [[S; N]; N],
    perm: &mut [usize; N],
) -> std::result::Result<usize, Stop> {
    let mut flips = 0;
    for col in 0..N {
        let best = (col..N)
            .max_by(|&x, &y| a[x][col].magnitude().total_cmp(&a[y][col].magnitude()))
            .unwrap_or(col);
        if best != col {
            a.swap(best, col);
            perm.swap(best, col);
            flips += 1;
        }
        if col + 1 == N {
            break;
        }
        let pivot = a[col][col].clone();
        if pivot.is_zero() {
            return Err(Stop::ZeroPivot);
        }
        if !pivot.magnitude().is_finite() {
            return Err(Stop::NonFinitePivot);
        }
        for r in col + 1..N {
            let factor = a[r][col].clone() / pivot.clone();
            a[r][col] = factor.clone();
            for c in col + 1..N {
                let v = a[col][c].clone();
                a[r][c] = a[r][c].clone() - factor.clone() * v;
            }
        }
    }
    Ok(flips)
}

impl<S: Scalar, const N: usize> SmallLu<S, N> {
    pub fn new(mut a: [[S; N]; N]) -> Result<Self> {
        let pre = preconditioner(&a);
        if let Some(y) = &pre {
            a = apply_rows(y, &a);
        }
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        match eliminate(&mut a, &mut perm) {
            Ok(_) if N == 0 || !a[N - 1][N - 1].is_zero() => {
                let inv_pivot = std::array::from_fn(|i| S::one() / a[i][i].clone());
                Ok(SmallLu {
                    lu: a,
                    perm,
                    inv_pivot,
                    pre,
                })
            }
            _ => Err(Error::Singular("small LU")),
        }
    }

    pub fn solve(&self, b: &[S; N]) -> [S; N] {
        let pre;
        let b = match &self.pre {
            Some(y) => {
                pre = apply(y, b);
                &pre
            }
            None => b,
        };
        let mut x: [S; N] = std::array::from_fn(|i| b[self.perm[i]].clone());
        for r in 1..N {
            for c in 0..r {
                let v = self.lu[r][c].clone() * x[c].clone();
                x[r] = x[r].clone() - v;
            }
        }
        for r in (0..N).rev() {
            for c in r + 1..N {
                let v = self.lu[r][c].clone() * x[c].clone();
                x[r] = x[r].clone() - v;
            }
            x[r] = x[r].clone() * self.inv_pivot[r].clone();
        }
        x
    }
}

/// Determinant of an N x N matrix given by rows: zero when elimination finds no non-zero pivot,
/// [`Scalar::indeterminate`] when a pivot is not finite (never a made-up zero, which an
/// interval enclosure would then wrongly claim).
pub fn det<S: Scalar, const N: usize>(a: [[S; N]; N]) -> S {
    match preconditioner(&a) {
        // det A = det(Y A) / det Y, with det Y enclosed from Y's exact entries.
        Some(y) => {
            let lifted: [[S; N]; N] =
                std::array::from_fn(|r| std::array::from_fn(|c| S::lift(y[r][c])));
            det_unconditioned(apply_rows(&y, &a)) / det_unconditioned(lifted)
        }
        None => det_unconditioned(a),
    }
}

/// Determinant by Laplace expansion, with no division: the minors of the first k rows on
/// every k-subset of columns, built up row by row (N 2^(N-1) products). For Taylor models,
/// where elimination must divide by pivots whose models may not be invertible over a box.
pub fn det_expanded<S: Scalar, const N: usize>(a: &[[S; N]; N]) -> S {
    const { assert!(N <= 12, "det_expanded: at most 12 x 12") };
    let full = (1usize << N) - 1;
    // minors[mask]: the minor on rows 0..popcount(mask) and the columns in mask.
    let mut minors: Vec<S> = vec![S::zero(); 1 << N];
    minors[0] = S::one();
    for mask in 1..=full {
        let k = mask.count_ones() as usize - 1;
        let mut acc = S::zero();
        for (j, c) in (0..N).filter(|c| mask & (1 << c) != 0).enumerate() {
            let term = a[k][c].clone() * minors[mask & !(1 << c)].clone();
            acc = if (k + j).is_multiple_of(2) {
                acc + term
            } else {
                acc - term
            };
        }
        minors[mask] = acc;
    }
    minors[full].clone()
}

fn det_unconditioned<S: Scalar, const N: usize>(mut a: [[S; N]; N]) -> S {
    let mut perm: [usize; N] = std::array::from_fn(|i| i);
    match eliminate(&mut a, &mut perm) {
        Ok(flips) => {
            let d = (0..N).fold(S::one(), |d, i| d * a[i][i].clone());
            if flips % 2 == 1 {
                -d
            } else {
                d
            }
        }
        Err(Stop::ZeroPivot) => S::zero(),
        Err(Stop::NonFinitePivot) => S::indeterminate(),
    }
}

/// Scales every nonzero row of `a` to unit length. The factors are positive, so the sign of
/// the determinant is kept.
pub fn unit_rows(a: &mut nalgebra::Matrix5<f64>) {
    for r in 0..5 {
        let n = a.row(r).norm();
        if n > 0.0 {
            a.row_mut(r).scale_mut(1.0 / n);
        }
    }
}

/// Scales every nonzero column of `a` to unit length, keeping the sign of the determinant.
pub fn unit_columns(a: &mut nalgebra::Matrix5<f64>) {
    for c in 0..5 {
        let n = a.column(c).norm();
        if n > 0.0 {
            a.column_mut(c).scale_mut(1.0 / n);
        }
    }
}

/// The determinant of an equilibrated matrix, and whether it is finite and above rounding
/// (1e-12), so that its sign can be trusted.
pub fn signed_determinant(a: &nalgebra::Matrix5<f64>) -> (f64, bool) {
    let d = a.determinant();
    (d, d.is_finite() && d.abs() > 1e-12)
}
