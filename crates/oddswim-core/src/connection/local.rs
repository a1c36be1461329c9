//! A and its first derivatives at one shape, generic in the scalar: exact over the rationals at
//! shapes whose sines and cosines are rational, since R_loc is a polynomial in them.

use crate::cost::Curvature;
use crate::error::{check_finite, Error, Result};
use crate::jet::Jet;
use crate::linalg::SmallLu;
use crate::resistance::r_loc_trig;
use crate::scalar::Scalar;
use std::array::from_fn;

type J1<S> = Jet<S, 2, 1, 3>;

/// The connection at one shape with its derivatives: `a[r][c]` = A_rc, r in (x, y, theta), c in
/// (alpha_-1, alpha_+1); `da[j][r][c]` = d A_rc / d alpha_j.
#[derive(Clone, Debug, PartialEq)]
pub struct ConnectionJet<S> {
    pub a: [[S; 2]; 3],
    pub da: [[[S; 2]; 3]; 2],
}

impl<S: Scalar> ConnectionJet<S> {
    /// D = dA + [A_1, A_2], dA = d_{alpha_-1} A_2 - d_{alpha_+1} A_1.
    pub fn curvature(&self) -> Curvature<S> {
        let d_a = from_fn(|r| self.da[0][r][1].clone() - self.da[1][r][0].clone());
        let col = |c: usize| from_fn(|r| self.a[r][c].clone());
        Curvature::new(d_a, col(0), col(1))
    }
}

/// [sin, cos, sin 2, cos 2] of the angle variable v as order-1 jets, from its sine and cosine.
fn trig_jets<S: Scalar>(v: usize, s: S, c: S) -> [J1<S>; 4] {
    let two = S::from_i64(2);
    let s2 = two.clone() * s.clone() * c.clone();
    let c2 = c.clone() * c.clone() - s.clone() * s.clone();
    let jet = |value: S, slope: S| {
        let mut j = J1::constant(value);
        j.c[1 + v] = slope;
        j
    };
    [
        jet(s.clone(), c.clone()),
        jet(c, -s),
        jet(s2.clone(), two.clone() * c2.clone()),
        jet(c2, -(two * s2)),
    ]
}

/// The rigid block's factorisation and A's columns, -R_rr^-1 R_rs, from R's values.
fn rigid_solve<S: Scalar, const ORD: usize, const LEN: usize>(
    r: &[[Jet<S, 2, ORD, LEN>; 5]; 5],
) -> Result<(SmallLu<S, 3>, [[S; 3]; 2])> {
    let rigid: [[S; 3]; 3] = from_fn(|i| from_fn(|k| r[i][k].c[0].clone()));
    let lu = SmallLu::new(rigid).map_err(|_| {
        Error::Numerical(
            "the rigid block of the resistance matrix is singular (nu outside the model's range)"
                .into(),
        )
    })?;
    let cols = from_fn(|c| lu.solve(&from_fn(|i| -r[i][3 + c].c[0].clone())));
    Ok((lu, cols))
}

fn rows_of<S: Clone>(cols: &[[S; 3]; 2]) -> [[S; 2]; 3] {
    from_fn(|row| from_fn(|c| cols[c][row].clone()))
}

/// A and dA at the shape with sines and cosines `trig` = [[s_-1, c_-1], [s_+1, c_+1]]:
/// A = -R_rr^{-1} R_rs and d_j A = -R_rr^{-1} (d_j R_rr A + d_j R_rs), from R_loc's order-1 jet.
pub fn connection_trig<S: Scalar>(nu: &S, trig: [[S; 2]; 2]) -> Result<ConnectionJet<S>> {
    let [[sa, ca], [sb, cb]] = trig;
    let r = r_loc_trig(nu, trig_jets(0, sa, ca), trig_jets(1, sb, cb));
    let (lu, cols) = rigid_solve(&r)?;
    let dcols: [[[S; 3]; 2]; 2] = from_fn(|j| {
        from_fn(|c| {
            let rhs = from_fn(|i| {
                let mut v = r[i][3 + c].c[1 + j].clone();
                for k in 0..3 {
                    v = v + r[i][k].c[1 + j].clone() * cols[c][k].clone();
                }
                -v
            });
            lu.solve(&rhs)
        })
    });
    Ok(ConnectionJet {
        a: rows_of(&cols),
        da: from_fn(|j| rows_of(&dcols[j])),
    })
}

/// A alone at a shape in f64, without its derivatives: what the rotator's right-hand side needs.
pub fn connection_value(nu: f64, alpha: [f64; 2]) -> Result<[[f64; 2]; 3]> {
    let [ta, tb] = alpha.map(|a| {
        let (s, c) = a.sin_cos();
        [s, c, 2.0 * s * c, c * c - s * s].map(Jet::<f64, 2, 0, 1>::constant)
    });
    let a = rows_of(&rigid_solve(&r_loc_trig(&nu, ta, tb))?.1);
    if a.iter().flatten().all(|v| v.is_finite()) {
        Ok(a)
    } else {
        Err(Error::Numerical(format!(
            "the connection at alpha = ({:?}, {:?}) is not finite",
            alpha[0], alpha[1]
        )))
    }
}

/// [`connection_trig`] in f64 at the shape alpha, with an error for a non-finite input or result.
pub fn connection_f64(nu: f64, alpha: [f64; 2]) -> Result<ConnectionJet<f64>> {
    check_finite("alpha_m1", alpha[0])?;
    check_finite("alpha_p1", alpha[1])?;
    let [(sa, ca), (sb, cb)] = alpha.map(f64::sin_cos);
    finite(connection_trig(&nu, [[sa, ca], [sb, cb]])?, alpha)
}

pub(crate) fn finite(c: ConnectionJet<f64>, alpha: [f64; 2]) -> Result<ConnectionJet<f64>> {
    if c.a
        .iter()
        .flatten()
        .chain(c.da.iter().flatten().flatten())
        .all(|v| v.is_finite())
    {
        Ok(c)
    } else {
        Err(Error::Numerical(format!(
            "the connection at alpha = ({:?}, {:?}) is not finite",
            alpha[0], alpha[1]
        )))
    }
}

/// The connection of the frame at the links' centroid, with the central link's axes: the
/// centroid sits at b = (e_+1 - e_-1)/6 from the central link's centre (equal links), so its
/// velocity is xi_xy + thetadot J b + (d b / d alpha) alphadot. Exact with `connection_trig`.
pub fn centroid_connection<S: Scalar>(c: &ConnectionJet<S>, trig: &[[S; 2]; 2]) -> [[S; 2]; 2] {
    let six = S::from_i64(6);
    let [[sa, ca], [sb, cb]] = trig.clone();
    let b = [
        (cb.clone() - ca.clone()) / six.clone(),
        (sb.clone() - sa.clone()) / six.clone(),
    ];
    // d b / d alpha_-1 = (sin, -cos)_-1 / 6, d b / d alpha_+1 = (-sin, cos)_+1 / 6.
    let db = [
        [sa / six.clone(), -sb / six.clone()],
        [-ca / six.clone(), cb / six],
    ];
    from_fn(|row| {
        from_fn(|j| {
            let jb = if row == 0 {
                -b[1].clone()
            } else {
                b[0].clone()
            };
            c.a[row][j].clone() + c.a[2][j].clone() * jb + db[row][j].clone()
        })
    })
}
