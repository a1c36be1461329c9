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
}

/// Elimination with partial pivoting in place. A zero pivot stops it, except in the last column,
/// where nothing divides by the pivot: `det` needs that, since at a point of Sigma the value of
/// det L may round to exactly zero while its jet (gradient) does not.
fn eliminate<S: Scalar, const N: usize>(
    a: &mut [[S; N]; N],
    perm: &mut [usize; N],
) -> Option<usize> {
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
        if pivot.is_zero() || !pivot.magnitude().is_finite() {
            return None;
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
    Some(flips)
}

impl<S: Scalar, const N: usize> SmallLu<S, N> {
    pub fn new(mut a: [[S; N]; N]) -> Result<Self> {
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        match eliminate(&mut a, &mut perm) {
            Some(_) if N == 0 || !a[N - 1][N - 1].is_zero() => {
                let inv_pivot = std::array::from_fn(|i| S::one() / a[i][i].clone());
                Ok(SmallLu {
                    lu: a,
                    perm,
                    inv_pivot,
                })
            }
            _ => Err(Error::Singular("small LU")),
        }
    }

    pub fn solve(&self, b: &[S; N]) -> [S; N] {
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

/// Determinant of an N x N matrix given by rows (zero when elimination finds no pivot).
pub fn det<S: Scalar, const N: usize>(mut a: [[S; N]; N]) -> S {
    let mut perm: [usize; N] = std::array::from_fn(|i| i);
    match eliminate(&mut a, &mut perm) {
        Some(flips) => {
            let d = (0..N).fold(S::one(), |d, i| d * a[i][i].clone());
            if flips % 2 == 1 {
                -d
            } else {
                d
            }
        }
        None => S::zero(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    #[test]
    fn rational_determinant_is_exact() {
        // det [[2,1,0],[1,3,1],[0,1,4]] = 2(12-1) - 1(4-0) = 18 by cofactor expansion.
        let q = |n: i64| BigRational::from_integer(n.into());
        let a = [[q(2), q(1), q(0)], [q(1), q(3), q(1)], [q(0), q(1), q(4)]];
        assert_eq!(det(a), q(18));
    }

    #[test]
    fn solve_needs_pivoting() -> Result<()> {
        // A zero leading entry forces a row swap; the solution of [[0,1],[1,0]] x = (2,3) is (3,2).
        let lu = SmallLu::new([[0.0, 1.0], [1.0, 0.0]])?;
        assert_eq!(lu.solve(&[2.0, 3.0]), [3.0, 2.0]);
        assert_eq!(det([[0.0, 1.0], [1.0, 0.0]]), -1.0);
        Ok(())
    }

    #[test]
    fn singular_is_an_error() {
        assert!(SmallLu::new([[1.0, 2.0], [2.0, 4.0]]).is_err());
    }
}
