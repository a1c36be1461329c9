//! The rigorous enclosures behind the certificate, against independent values: double-double
//! evaluations of det L and of the degree-4 minors at points inside each box, for both kinds of
//! Taylor-model arithmetic. Deliberately narrow enclosures (the same pipeline with the outward
//! rounding dropped, or with the fast kind's rounding bound left out) must be caught.

use num_rational::BigRational;
use oddswim_core::brackets::family;
use oddswim_core::centroid::Frame;
use oddswim_core::certify::{
    enclose, minor_enclosure, verify, Arithmetic, Cell, Claim, Family, Options, Symmetry, DET_L,
    MAX_LEVEL,
};
use oddswim_core::interval::Iv;
use oddswim_core::linalg::det;
use oddswim_core::taylor_model::Coefficient;
use oddswim_core::{Params, ParamsS, Scalar, DD};
use proptest::prelude::*;
use std::ops::{Add, Div, Mul, Neg, Sub};

fn rational_params(nu: i64, k: i64) -> ParamsS<Iv> {
    let q = |n: i64| BigRational::from_integer(n.into());
    enclose(&ParamsS::rational(q(nu), q(k), q(0)).expect("valid parameters"))
}

/// A minor of the degree-4 family at one point, in double-double (the independent value).
fn minor_dd(nu: f64, alpha: [f64; 2], columns: &[u8; 5]) -> DD {
    let p = Params::new(nu, 1.0, 0.0).expect("valid").to_scalar::<DD>();
    let a = [DD::from_f64(alpha[0]), DD::from_f64(alpha[1])];
    let cols = family(&p, &a, 4).expect("finite family");
    det(std::array::from_fn(|r| cols[columns[r] as usize]))
}

/// The DD value lies in the enclosure. DD carries about 1e-30 relative error, far below the
/// enclosures' widths; `slack` allows that much and nothing more.
fn contains(e: &Iv, v: DD) -> bool {
    let slack = 1e-28 * v.hi.abs();
    e.inf() <= v.hi + v.lo + slack && v.hi + v.lo - slack <= e.sup()
}

/// Points of the box x: its corners, centre, and `n` more from the unit-square samples `u`.
fn points(x: &[Iv; 2], u: &[(f64, f64)]) -> Vec<[f64; 2]> {
    let (lo, hi) = ([x[0].inf(), x[1].inf()], [x[0].sup(), x[1].sup()]);
    // Corners rounded inwards: the enclosure of the box may be an ulp wider than the box.
    let mut out = vec![[x[0].mid(), x[1].mid()]];
    for (s, t) in u {
        out.push([lo[0] + s * (hi[0] - lo[0]), lo[1] + t * (hi[1] - lo[1])]);
    }
    out.into_iter()
        .map(|[a, b]| [a.clamp(lo[0], hi[0]), b.clamp(lo[1], hi[1])])
        .collect()
}

/// The enclosures of both arithmetics, fast first.
fn both(p: &ParamsS<Iv>, x: &[Iv; 2], columns: &[u8; 5]) -> [Iv; 2] {
    [Arithmetic::Fast, Arithmetic::Reference]
        .map(|a| minor_enclosure(p, x, columns, a, Frame::Body))
}

fn boxed(centre: [f64; 2], half: f64) -> [Iv; 2] {
    [
        Iv::new(centre[0] - half, centre[0] + half),
        Iv::new(centre[1] - half, centre[1] + half),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    /// det L over random boxes anywhere on the torus, of half-widths 1e-7 to 0.03: 10 points each.
    #[test]
    fn det_l_enclosures_contain_double_double_values(
        a in -3.2f64..3.2, b in -3.2f64..3.2, log_half in -7.0f64..-1.5,
        u in proptest::collection::vec((0.0f64..=1.0, 0.0f64..=1.0), 9),
    ) {
        let p = rational_params(2, 1);
        let x = boxed([a, b], 10f64.powf(log_half));
        for e in both(&p, &x, &DET_L) {
            for pt in points(&x, &u) {
                let v = minor_dd(2.0, pt, &DET_L);
                prop_assert!(contains(&e, v), "det L({pt:?}) = {v:?} outside {e:?}");
            }
        }
    }

    /// A degree-4 minor over random boxes (the ones the certifier uses near Sigma).
    #[test]
    fn degree_4_minor_enclosures_contain_double_double_values(
        a in -3.2f64..3.2, b in -3.2f64..3.2, log_half in -7.0f64..-2.0, pick in 0usize..125,
        u in proptest::collection::vec((0.0f64..=1.0, 0.0f64..=1.0), 9),
    ) {
        let p = rational_params(2, 1);
        let x = boxed([a, b], 10f64.powf(log_half));
        let columns = five_subsets()[pick];
        for e in both(&p, &x, &columns) {
            for pt in points(&x, &u) {
                let v = minor_dd(2.0, pt, &columns);
                prop_assert!(contains(&e, v), "minor {columns:?} at {pt:?} = {v:?} outside {e:?}");
            }
        }
    }
}

/// Every 5-subset of the 9 columns but det L's.
fn five_subsets() -> Vec<[u8; 5]> {
    oddswim_core::certify::five_subsets()
        .filter(|s| *s != DET_L)
        .collect()
}

/// Points of Sigma (det L = 0), found by bisection along short segments where det L changes
/// sign, and boxes of several sizes centred on them: they straddle Sigma.
#[test]
fn enclosures_of_boxes_straddling_sigma_contain_double_double_values() {
    let params = Params::new(2.0, 1.0, 0.0).expect("valid");
    let p = rational_params(2, 1);
    let mut on_sigma = Vec::new();
    let n = 48;
    for i in 0..n {
        let b = -3.1 + 6.2 * i as f64 / n as f64;
        for j in 0..n {
            let a0 = -3.1 + 6.2 * j as f64 / n as f64;
            let a1 = a0 + 6.2 / n as f64;
            let d0 = oddswim_core::detl::det_l(&params, [a0, b]).expect("finite");
            let d1 = oddswim_core::detl::det_l(&params, [a1, b]).expect("finite");
            if d0.signum() != d1.signum() {
                let s = oddswim_core::sigma::bisect(&params, [a0, b], [a1, b], 1e-14)
                    .expect("a sign change");
                on_sigma.push(s.alpha);
            }
        }
    }
    assert!(
        on_sigma.len() >= 40,
        "only {} points of Sigma",
        on_sigma.len()
    );
    let u: Vec<(f64, f64)> = (0..8)
        .map(|k| ((k as f64 * 0.618).fract(), (k as f64 * 0.382 + 0.1).fract()))
        .collect();
    let mut checked = 0;
    for (n, c) in on_sigma.iter().take(60).enumerate() {
        let x = boxed(*c, [1e-6, 1e-4, 3e-3][n % 3]);
        let columns = five_subsets()[n % 125];
        for (e, m) in both(&p, &x, &DET_L).into_iter().zip(both(&p, &x, &columns)) {
            assert!(
                e.contains_zero(),
                "det L excludes 0 on a box around Sigma at {c:?}: {e:?}"
            );
            for pt in points(&x, &u) {
                let v = minor_dd(2.0, pt, &DET_L);
                assert!(contains(&e, v), "det L({pt:?}) = {v:?} outside {e:?}");
                let v = minor_dd(2.0, pt, &columns);
                assert!(
                    contains(&m, v),
                    "minor {columns:?}({pt:?}) = {v:?} outside {m:?}"
                );
                checked += 2;
            }
        }
    }
    assert!(checked >= 2000);
}

/// The same pipeline with the rounding dropped: "intervals" whose ends are computed in
/// round-to-nearest. At a point they collapse to the f64 value, which the double-double value
/// differs from: the containment test must catch that.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Unrounded(f64, f64);

impl Add for Unrounded {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Unrounded(self.0 + o.0, self.1 + o.1)
    }
}
impl Sub for Unrounded {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Unrounded(self.0 - o.1, self.1 - o.0)
    }
}
impl Neg for Unrounded {
    type Output = Self;
    fn neg(self) -> Self {
        Unrounded(-self.1, -self.0)
    }
}
impl Mul for Unrounded {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let p = [self.0 * o.0, self.0 * o.1, self.1 * o.0, self.1 * o.1];
        Unrounded(
            p.iter().copied().fold(f64::INFINITY, f64::min),
            p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    }
}
impl Div for Unrounded {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        self * Unrounded(1.0 / o.1, 1.0 / o.0)
    }
}
impl Scalar for Unrounded {
    fn zero() -> Self {
        Unrounded(0.0, 0.0)
    }
    fn one() -> Self {
        Unrounded(1.0, 1.0)
    }
    fn from_i64(n: i64) -> Self {
        Unrounded(n as f64, n as f64)
    }
    fn to_f64(&self) -> f64 {
        0.5 * (self.0 + self.1)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0 && self.1 == 0.0
    }
    fn sin_cos(&self) -> oddswim_core::Result<(Self, Self)> {
        let (s, c) = self.to_f64().sin_cos();
        Ok((Unrounded(s, s), Unrounded(c, c)))
    }
    fn magnitude(&self) -> f64 {
        self.0.abs().max(self.1.abs())
    }
    const PRECONDITION: bool = true;
    fn lift(x: f64) -> Self {
        Unrounded(x, x)
    }
    fn indeterminate() -> Self {
        Unrounded(f64::NEG_INFINITY, f64::INFINITY)
    }
}

#[test]
fn an_enclosure_without_rounding_is_caught() {
    let p = Params::new(2.0, 1.0, 0.0).expect("valid");
    let pu = ParamsS {
        nu: Unrounded(2.0, 2.0),
        k: Unrounded(1.0, 1.0),
        ko: Unrounded(0.0, 0.0),
    };
    let pr = rational_params(2, 1);
    let (mut caught, mut rigorous_ok) = (0, 0);
    let total = 200;
    for n in 0..total {
        let alpha = [-3.0 + 0.0301 * n as f64, 2.9 - 0.0287 * n as f64];
        let v = minor_dd(2.0, alpha, &DET_L);
        let d = oddswim_core::detl::det_l_generic(
            &pu,
            &[Unrounded(alpha[0], alpha[0]), Unrounded(alpha[1], alpha[1])],
        )
        .expect("finite");
        if !contains(&Iv::new(d.0, d.1), v) {
            caught += 1;
        }
        let x = [Iv::point(alpha[0]), Iv::point(alpha[1])];
        if both(&pr, &x, &DET_L).iter().all(|e| contains(e, v)) {
            rigorous_ok += 1;
        }
        let _ = &p;
    }
    assert_eq!(
        rigorous_ok, total,
        "the rigorous enclosure must hold everywhere"
    );
    assert!(
        caught > total / 2,
        "only {caught} of {total} unrounded enclosures were caught"
    );
}

#[test]
fn at_nu_one_nothing_is_certified() {
    // nu = 1 (isotropic drag): det L vanishes identically, and so must every minor the
    // certifier could use. A certificate here would be wrong. The search says so at once
    // (the reason names the isotropic drag), and the enclosures themselves, box by box,
    // decide nothing there either: the shortcut is not what keeps the answer right.
    let p = rational_params(1, 1);
    let options = Options {
        start_level: 2,
        max_level: 3,
        minors: 3,
        symmetry: Symmetry::None,
        degree: 5,
        ..oddswim_core::certify::Options::default()
    };
    let cert = oddswim_core::certify::certify(&p, &options, &|_| {}).expect("runs");
    assert!(!cert.certified);
    assert_eq!(cert.stopped, Some(oddswim_core::certify::Stop::Isotropic));
    assert!(cert.stopped.unwrap().to_string().contains("isotropic"));
    assert!(
        cert.certified_area == BigRational::from_integer(0.into()),
        "{}",
        cert.certified_area
    );
    assert_eq!(cert.boxes.len(), 16);
    assert_eq!(cert.undecided().count(), cert.boxes.len());
    for level in [2u8, 3] {
        let n = 1u64 << level;
        for i in 0..n {
            for j in 0..n {
                let cell = oddswim_core::certify::Cell { level, i, j };
                let v = oddswim_core::certify::decide(&p, cell, &options);
                assert!(!v.decided, "{cell:?} decided at nu = 1: {:?}", v.enclosure);
            }
        }
    }
}

#[test]
fn near_nu_one_the_search_stops_once_a_level_decides_nothing() {
    // The mechanics of the two early stops, on a small search: at start level 2 (boxes of
    // side pi/2) no enclosure decides anything, and the search stops there, not certified,
    // instead of splitting every box to the depth limit. With the option off it goes on; a
    // budget of boxes stops it too.
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let p = oddswim_core::certify::enclose(
        &ParamsS::rational(q(257, 256), q(1, 1), q(0, 1)).expect("valid"),
    );
    let options = Options {
        start_level: 2,
        max_level: 4,
        ..oddswim_core::certify::Options::default()
    };
    let cert = oddswim_core::certify::certify(&p, &options, &|_| {}).expect("runs");
    assert!(!cert.certified);
    assert_eq!(
        cert.stopped,
        Some(oddswim_core::certify::Stop::LevelDecidedNothing {
            level: 2,
            boxes: 16
        })
    );
    // The 16 boxes' children, not evaluated, are undecided: the boxes still tile the torus.
    assert_eq!(cert.boxes.len(), 64);
    assert_eq!(
        oddswim_core::certify::union_area(cert.boxes.iter().map(|b| b.cell)),
        q(1, 1)
    );
    let on = Options {
        stop_when_a_level_decides_nothing: false,
        ..options
    };
    let full = oddswim_core::certify::certify(&p, &on, &|_| {}).expect("runs");
    assert!(full.stopped.is_none() && !full.certified);
    assert_eq!(full.boxes.len(), 256);
    let budget = Options {
        max_boxes: Some(20),
        stop_when_a_level_decides_nothing: false,
        ..options
    };
    let cut = oddswim_core::certify::certify(&p, &budget, &|_| {}).expect("runs");
    assert!(matches!(
        cut.stopped,
        Some(oddswim_core::certify::Stop::Budget { boxes }) if boxes >= 20
    ));
    assert!(!cut.certified);
    assert!(Options {
        max_boxes: Some(0),
        ..options
    }
    .validate()
    .is_err());
}

#[test]
fn the_verifier_rejects_wrong_signs_gaps_and_overlaps() {
    let p = rational_params(2, 1);
    // A box far from Sigma where det L is positive, found by the f64 value at its centre.
    let params = Params::new(2.0, 1.0, 0.0).expect("valid");
    let cell = (0..64u64)
        .map(|i| Cell::new(6, i, 40).expect("valid"))
        .find(|c| {
            let x = c.sides();
            let d = oddswim_core::detl::det_l(&params, [x[0].mid(), x[1].mid()]).expect("finite");
            let e = minor_enclosure(&p, &x, &DET_L, Arithmetic::Reference, Frame::Body);
            d > 0.0 && e.inf() > 0.0
        })
        .expect("a box with det L > 0");
    let right = Claim {
        cell,
        columns: DET_L,
        sign: 1,
    };
    let checked = verify(
        &p,
        &[right],
        Arithmetic::Reference,
        Symmetry::None,
        Frame::Body,
    )
    .expect("runs");
    assert!(checked.boxes[0].decided);
    assert!(!checked.certified, "one box is not the torus");
    let wrong = Claim { sign: -1, ..right };
    assert!(
        !verify(&p, &[wrong], Arithmetic::Fast, Symmetry::None, Frame::Body)
            .expect("runs")
            .boxes[0]
            .decided
    );
    let twice = verify(
        &p,
        &[right, right],
        Arithmetic::Fast,
        Symmetry::None,
        Frame::Body,
    )
    .expect("runs");
    assert_eq!(oddswim_core::certify::overlaps(&twice.boxes), vec![(0, 1)]);
    let parent = Claim {
        cell: cell.parent().expect("level 6"),
        ..right
    };
    let nested = verify(
        &p,
        &[parent, right],
        Arithmetic::Reference,
        Symmetry::None,
        Frame::Body,
    )
    .expect("runs");
    assert_eq!(oddswim_core::certify::overlaps(&nested.boxes).len(), 1);
    assert!(Cell::new(MAX_LEVEL + 1, 0, 0).is_err());
    assert!(Cell::new(3, 8, 0).is_err());
}

/// The fast arithmetic with its rounding left out: float coefficients that the Taylor models
/// take as exact, and interval constants (sin and cos at the centre, 1/a, the parameters)
/// rounded to their midpoints. At a point the enclosure collapses to the f64 value. (Dropping
/// the swept bound alone is not caught at points: the widths of the interval constants,
/// amplified by the elimination, happen to cover the coefficients' rounding there.)
#[derive(Clone, Copy, Debug, PartialEq)]
struct Unswept(f64);

macro_rules! unswept_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Unswept {
            type Output = Self;
            fn $f(self, o: Self) -> Self {
                Unswept(self.0 $op o.0)
            }
        }
    };
}
unswept_op!(Add, add, +);
unswept_op!(Sub, sub, -);
unswept_op!(Mul, mul, *);
unswept_op!(Div, div, /);
impl Neg for Unswept {
    type Output = Self;
    fn neg(self) -> Self {
        Unswept(-self.0)
    }
}
impl Scalar for Unswept {
    fn zero() -> Self {
        Unswept(0.0)
    }
    fn one() -> Self {
        Unswept(1.0)
    }
    fn from_i64(n: i64) -> Self {
        Unswept(n as f64)
    }
    fn to_f64(&self) -> f64 {
        self.0
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
    fn sin_cos(&self) -> oddswim_core::Result<(Self, Self)> {
        let (s, c) = self.0.sin_cos();
        Ok((Unswept(s), Unswept(c)))
    }
    fn lift(x: f64) -> Self {
        Unswept(x)
    }
    fn indeterminate() -> Self {
        Unswept(f64::NAN)
    }
}
impl Coefficient for Unswept {
    const SWEEPS_ROUNDING: bool = false;
    fn to_iv(self) -> Iv {
        Iv::point(self.0)
    }
    fn split(v: Iv) -> (Self, Iv) {
        (Unswept(v.mid()), Iv::zero())
    }
    fn mag(self) -> f64 {
        self.0.abs()
    }
    fn degree_sums<const NV: usize, const N: usize, const L: usize>(
        p: &oddswim_core::jet::Jet<Self, NV, N, L>,
    ) -> [f64; 32] {
        let mut sums = [0.0; 32];
        for (m, &d) in oddswim_core::jet::Jet::<Self, NV, N, L>::DEGREE
            .iter()
            .enumerate()
        {
            sums[d as usize] += p.c[m].0.abs();
        }
        sums
    }
}

#[test]
fn a_fast_enclosure_without_its_rounding_bound_is_caught() {
    let pr = rational_params(2, 1);
    let (mut caught, mut fast_ok) = (0, 0);
    let total = 200;
    for n in 0..total {
        let alpha = [-3.0 + 0.0301 * n as f64, 2.9 - 0.0287 * n as f64];
        let v = minor_dd(2.0, alpha, &DET_L);
        let x = [Iv::point(alpha[0]), Iv::point(alpha[1])];
        // Caught: the value is missed, or the elimination and the expansion of the
        // determinant disagree (their intersection is empty, and the certifier then claims
        // nothing: the whole line).
        let unswept = Family::<Unswept>::over(&pr, &x, 3, Frame::Body)
            .map_or(Iv::ENTIRE, |f| f.minor(&DET_L));
        if !unswept.is_bounded() || !contains(&unswept, v) {
            caught += 1;
        }
        let fast = minor_enclosure(&pr, &x, &DET_L, Arithmetic::Fast, Frame::Body);
        if fast.is_bounded() && contains(&fast, v) {
            fast_ok += 1;
        }
    }
    assert_eq!(fast_ok, total, "the fast enclosure must hold everywhere");
    assert!(
        caught > total / 2,
        "only {caught} of {total} enclosures without the rounding bound were caught"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// Over a slab of nu (a third variable of the Taylor models) the enclosures of det L and of
    /// a degree-4 minor contain the double-double values at random (alpha, nu) of the box.
    #[test]
    fn slab_enclosures_contain_double_double_values(
        a in -3.2f64..3.2, b in -3.2f64..3.2, log_half in -4.0f64..-1.5,
        nu_lo in 1.05f64..9.0, rel in 0.001f64..0.08, pick in 0usize..125,
        u in proptest::collection::vec((0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0), 6),
    ) {
        let nu_hi = nu_lo * (1.0 + rel);
        let q = |x: f64| BigRational::from_float(x).expect("finite");
        let p = oddswim_core::certify::enclose_slab(&q(nu_lo), &q(nu_hi), &q(1.0), &q(0.0));
        prop_assert!(oddswim_core::certify::is_slab(&p));
        let x = boxed([a, b], 10f64.powf(log_half));
        let columns = five_subsets()[pick];
        for cols in [DET_L, columns] {
            for e in both(&p, &x, &cols) {
                for &(s, t, w) in &u {
                    let pt = [
                        x[0].inf() + s * (x[0].sup() - x[0].inf()),
                        x[1].inf() + t * (x[1].sup() - x[1].inf()),
                    ];
                    let pt = [pt[0].clamp(x[0].inf(), x[0].sup()), pt[1].clamp(x[1].inf(), x[1].sup())];
                    let nu = (nu_lo + w * (nu_hi - nu_lo)).clamp(nu_lo, nu_hi);
                    let v = minor_dd(nu, pt, &cols);
                    prop_assert!(contains(&e, v), "{cols:?} at {pt:?}, nu {nu} = {v:?} outside {e:?}");
                }
            }
        }
    }
}

#[test]
fn a_range_through_nu_one_is_not_certified() {
    // det L and every minor vanish at nu = 1, which [1, 9/8] contains: no slab holding it may
    // certify, however often it is halved.
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let options = oddswim_core::certify::RangeOptions {
        boxes: Options {
            start_level: 2,
            max_level: 3,
            minors: 2,
            symmetry: Symmetry::None,
            degree: 4,
            ..oddswim_core::certify::Options::default()
        },
        halvings: 2,
    };
    let run = |lo: BigRational, hi: BigRational| {
        oddswim_core::certify::certify_range(&lo, &hi, &q(1, 1), &q(0, 1), &options, &|_| {})
    };
    // A range that holds nu = 1 is refused at once, with the reason: halving never helps.
    for (lo, hi) in [(q(1, 1), q(9, 8)), (q(1, 2), q(2, 1)), (q(7, 8), q(1, 1))] {
        let e = run(lo, hi)
            .expect_err("a range through nu = 1 is refused")
            .to_string();
        assert!(
            e.contains("nu = 1") && e.contains("vanish identically"),
            "{e}"
        );
    }
    // The enclosures over the slab [1, 9/8] decide no box either, however fine.
    let p = oddswim_core::certify::enclose_slab(&q(1, 1), &q(9, 8), &q(1, 1), &q(0, 1));
    assert!(oddswim_core::certify::holds_isotropic(&p));
    for (level, i, j) in [(3u8, 2u64, 5u64), (5, 7, 20), (7, 100, 3)] {
        let cell = oddswim_core::certify::Cell { level, i, j };
        assert!(!oddswim_core::certify::decide(&p, cell, &options.boxes).decided);
    }
    // An empty list of slabs, or a degenerate range, tiles nothing.
    assert!(!oddswim_core::certify::tiles(&[], &q(2, 1), &q(2, 1)));
    assert!(!oddswim_core::certify::tiles(&[], &q(2, 1), &q(3, 1)));
    // Bad ranges are errors, not verdicts.
    assert!(run(q(2, 1), q(2, 1)).is_err());
    assert!(run(q(0, 1), q(2, 1)).is_err());
}

/// The claims a certificate's boxes make, every `step`-th one.
fn claims_of(cert: &oddswim_core::certify::Certificate, step: usize) -> Vec<Claim> {
    cert.boxes
        .iter()
        .step_by(step)
        .map(|b| Claim {
            cell: b.cell,
            columns: b.columns,
            sign: b.sign(),
        })
        .collect()
}

#[test]
fn a_thin_slab_certifies_and_its_claims_fail_on_a_wider_one() {
    // nu in [2, 2 + 1/256], over the quarter of the torus (its images cover the rest), checked
    // again box by box (a sample, in the reference arithmetic); the same claims over [2, 3]
    // must not all hold (det L changes sign across the slab near Sigma, which moves with nu).
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let (lo, hi) = (q(2, 1), q(513, 256));
    let mut options = oddswim_core::certify::RangeOptions::default();
    options.boxes.symmetry = Symmetry::ReflectionAndSwap;
    let range =
        oddswim_core::certify::certify_range(&lo, &hi, &q(1, 1), &q(0, 1), &options, &|_| {})
            .expect("runs");
    assert!(range.certified, "[2, 2 + 1/256] not certified");
    assert_eq!(range.slabs.len(), 1);
    let claims = claims_of(&range.slabs[0].certificate, 40);
    let p = oddswim_core::certify::enclose_slab(&lo, &hi, &q(1, 1), &q(0, 1));
    let again = verify(
        &p,
        &claims,
        Arithmetic::Reference,
        Symmetry::ReflectionAndSwap,
        Frame::Body,
    )
    .expect("runs");
    assert_eq!(again.undecided().count(), 0);
    let wide = oddswim_core::certify::enclose_slab(&lo, &q(3, 1), &q(1, 1), &q(0, 1));
    let all = claims_of(&range.slabs[0].certificate, 1);
    let widened = verify(
        &wide,
        &all,
        Arithmetic::Fast,
        Symmetry::ReflectionAndSwap,
        Frame::Body,
    )
    .expect("runs");
    assert!(widened.undecided().count() > 0);
}

/// The initial slabs of a range tile it exactly, and follow the width rule
/// min(nu / 32, |nu - 1| / 16, 1/8) on a grid of 1/64: counted by hand, [4, 10] is 48 slabs
/// of 1/8, and [1.1, 1.2] starts with slabs of 1/64 (|nu - 1| / 16 < 1/64 there).
#[test]
fn range_cuts_tile_and_follow_the_width_rule() {
    use oddswim_core::certify::range_cuts;
    let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    for (lo, hi, count, widest) in [
        (r(4, 1), r(10, 1), 48, r(1, 8)),
        (r(11, 10), r(6, 5), 7, r(1, 64)),
    ] {
        let cuts = range_cuts(&lo, &hi, Frame::Body).expect("lo < hi");
        assert_eq!(cuts.len(), count, "[{lo}, {hi}]");
        assert_eq!(cuts[0].0, lo);
        assert_eq!(cuts[cuts.len() - 1].1, hi);
        for w in cuts.windows(2) {
            assert_eq!(w[0].1, w[1].0);
        }
        assert!(cuts.iter().all(|(a, b)| a < b && b - a <= widest));
    }
    assert!(range_cuts(&r(2, 1), &r(2, 1), Frame::Body).is_err());
    // Ranges below 1 are cut too; one that holds 1 is refused before any slab.
    assert!(range_cuts(&r(1, 2), &r(3, 4), Frame::Body).is_ok());
    for (lo, hi) in [(r(1, 2), r(2, 1)), (r(1, 1), r(2, 1)), (r(1, 2), r(1, 1))] {
        assert!(range_cuts(&lo, &hi, Frame::Body).is_err(), "[{lo}, {hi}]");
    }
    // The scaled centroid frame has a limit at nu = 1: a range from 1 is cut, by
    // min(nu / 32, 1/8) alone (by hand: 1/32, then 3/64 twice, the last cut at 11/10).
    let cuts = range_cuts(&r(1, 1), &r(11, 10), Frame::CentroidScaled).expect("from 1");
    let ends: Vec<_> = cuts.iter().map(|c| c.1.clone()).collect();
    assert_eq!(ends, vec![r(33, 32), r(69, 64), r(11, 10)]);
}

/// The symmetries a certificate may use hold for the model, at the level of what the proof
/// needs: the rank of the degree-4 family, seen through its singular values, is the same at
/// alpha, at -alpha and at the swapped shape (alpha_+1, alpha_-1). Both maps act on the family
/// by orthogonal matrices (signs and a permutation) on either side, so the singular values
/// agree to round-off; odd moduli included (the swap exchanges K for its transpose).
#[test]
fn the_family_has_the_same_singular_values_at_the_images_of_a_shape() {
    let mut rng = 0x2545_f491_4f6c_dd1du64;
    let mut uniform = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
    };
    for (nu, ko) in [(2.0, 0.0), (2.0, 0.6), (7.5, -1.3), (1.2, 0.2)] {
        let p = Params::new(nu, 1.0, ko).expect("valid").to_scalar::<f64>();
        let sv = |a: [f64; 2]| {
            let cols = family(&p, &a, 4).expect("finite family");
            oddswim_core::svd::singular_values(&cols).expect("finite")
        };
        for _ in 0..20 {
            let a = [uniform(), uniform()];
            let s = sv(a);
            for image in [[-a[0], -a[1]], [a[1], a[0]], [-a[1], -a[0]]] {
                let t = sv(image);
                for (x, y) in s.iter().zip(&t) {
                    assert!(
                        (x - y).abs() <= 1e-11 * s[0],
                        "nu {nu}, ko {ko}, alpha {a:?} -> {image:?}: {s:?} against {t:?}"
                    );
                }
            }
        }
    }
}

/// det L itself keeps its value under both maps (the signs of the column maps multiply to 1).
#[test]
fn det_l_keeps_its_value_under_both_maps() {
    let p = Params::new(2.0, 1.0, 0.6).expect("valid");
    for a in [[0.3, -1.1], [2.0, 0.5], [-2.9, 1.7]] {
        let d = oddswim_core::detl::det_l(&p, a).expect("finite");
        for image in [[-a[0], -a[1]], [a[1], a[0]]] {
            let e = oddswim_core::detl::det_l(&p, image).expect("finite");
            assert!((d - e).abs() <= 1e-12 * d.abs(), "{a:?}: {d} against {e}");
        }
    }
}

#[test]
fn a_symmetric_certificate_covers_the_torus_with_a_quarter_of_the_boxes() {
    // nu = 2 over a quarter of the torus: it must certify, its boxes must lie in the quarter
    // |alpha_+1| <= alpha_-1 (up to the boxes that straddle its edges) and fill about a quarter
    // of the torus, their images must cover the rest, and the check must accept the claims with
    // the symmetry and reject them without it. (Without the symmetry the same search needs about
    // four times the boxes: 4690 against about 1200, docs/certificate.md.)
    let p = rational_params(2, 1);
    let quarter = Options {
        max_level: 10,
        symmetry: Symmetry::ReflectionAndSwap,
        ..Options::default()
    };
    let part = oddswim_core::certify::certify(&p, &quarter, &|_| {}).expect("runs");
    assert!(part.certified);
    assert!(part.certified_area == BigRational::from_integer(1.into()));
    // The cell (i, j) of level l is (2i - n, 2i + 2 - n) x (2j - n, 2j + 2 - n) in units of
    // pi / n, n = 2^l: its centre in those units is (2i + 1 - n, 2j + 1 - n), its half-side 1.
    let mut area = 0.0;
    for b in &part.boxes {
        let n = (1u64 << b.cell.level) as f64;
        let (m1, p1) = (
            2.0 * b.cell.i as f64 + 1.0 - n,
            2.0 * b.cell.j as f64 + 1.0 - n,
        );
        assert!(p1.abs() <= m1 + 2.0, "{:?} is outside the quarter", b.cell);
        area += 1.0 / (n * n);
    }
    assert!(
        (0.25..0.3).contains(&area),
        "the boxes fill {area} of the torus"
    );
    let claims = claims_of(&part, 1);
    let again = verify(
        &p,
        &claims,
        Arithmetic::Fast,
        Symmetry::ReflectionAndSwap,
        Frame::Body,
    )
    .expect("runs");
    assert!(again.certified);
    let plain = verify(&p, &claims, Arithmetic::Fast, Symmetry::None, Frame::Body).expect("runs");
    assert!(!plain.certified && plain.undecided().count() == 0);
    let half = verify(
        &p,
        &claims,
        Arithmetic::Fast,
        Symmetry::Reflection,
        Frame::Body,
    )
    .expect("runs");
    assert!(!half.certified, "the swap's images are needed");
    // One box fewer leaves a gap that its images do not fill.
    let short = verify(
        &p,
        &claims[1..],
        Arithmetic::Fast,
        Symmetry::ReflectionAndSwap,
        Frame::Body,
    )
    .expect("runs");
    assert!(!short.certified);
}

/// A minor of the degree-5 family (17 columns) at one point, in double-double.
fn minor5_dd(nu: f64, alpha: [f64; 2], columns: &[u8; 5]) -> DD {
    let p = Params::new(nu, 1.0, 0.0).expect("valid").to_scalar::<DD>();
    let a = [DD::from_f64(alpha[0]), DD::from_f64(alpha[1])];
    let g = oddswim_core::fields::field_jets::<DD, 4, 15>(&p, &a).expect("finite jets");
    let cols = oddswim_core::brackets::degree_five(&g).expect("order 4");
    let m: [[DD; 5]; 5] =
        std::array::from_fn(|r| std::array::from_fn(|c| cols[columns[r] as usize][c].c[0]));
    det(m)
}

/// Degree-5 minors over boxes near the reflection-fixed shape (pi, 0), where the certifier
/// needs them, and elsewhere, at nu = 2 and over a thin slab of nu around nu* = 1.19845: the
/// enclosures of both arithmetics contain the double-double values at points of the box
/// (and, for the slab, at nu of the slab).
#[test]
fn degree_5_minor_enclosures_contain_double_double_values() {
    let pi = std::f64::consts::PI;
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let slab =
        oddswim_core::certify::enclose_slab(&q(1227, 1024), &q(1228, 1024), &q(1, 1), &q(0, 1));
    let u = [(0.1, 0.9), (0.7, 0.3), (1.0, 0.0), (0.0, 1.0), (0.5, 0.2)];
    let mut checked = 0;
    for (centre, half) in [
        ([pi - 1e-3, 2e-3], 3e-3),
        ([0.4, -2.2], 1e-2),
        ([pi, 0.0], 1e-4),
    ] {
        let x = boxed(centre, half);
        for columns in [[0u8, 1, 4, 8, 16], [0, 1, 2, 4, 16], [1, 3, 9, 12, 15]] {
            for (p, nus) in [
                (rational_params(2, 1), vec![2.0]),
                (
                    slab.clone(),
                    vec![1227.0 / 1024.0, 1227.5 / 1024.0, 1228.0 / 1024.0],
                ),
            ] {
                for e in both(&p, &x, &columns) {
                    assert!(e.is_bounded(), "{columns:?} over {x:?}: {e:?}");
                    for &nu in &nus {
                        for pt in points(&x, &u) {
                            let v = minor5_dd(nu, pt, &columns);
                            assert!(
                                contains(&e, v),
                                "{columns:?} at {pt:?}, nu {nu}: {v:?} outside {e:?}"
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(checked, 3 * 3 * 2 * 6 * 4);
}

/// Around nu* Sigma passes through the shapes fixed by alpha -> -alpha, the degree-4 family
/// has rank 4 there, and no degree-4 certificate exists. With degree 5 allowed the same slab
/// certifies, searched at degree 5 only after failing at degree 4, and the boxes that need
/// degree 5 are those next to the fixed shapes.
#[test]
fn the_slab_through_nu_star_needs_degree_5() {
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let (lo, hi) = (q(1227, 1024), q(1228, 1024));
    let run = |degree| {
        let options = oddswim_core::certify::RangeOptions {
            boxes: Options {
                max_level: 10,
                symmetry: Symmetry::ReflectionAndSwap,
                degree,
                ..Options::default()
            },
            halvings: 0,
        };
        oddswim_core::certify::certify_range(&lo, &hi, &q(1, 1), &q(0, 1), &options, &|_| {})
            .expect("runs")
    };
    let four = run(4);
    assert!(!four.certified);
    let five = run(5);
    assert!(five.certified);
    let cert = &five.slabs[0].certificate;
    assert_eq!(cert.step(), 5);
    let pi = std::f64::consts::PI;
    for b in cert
        .boxes
        .iter()
        .filter(|b| oddswim_core::certify::degree_of(&b.columns) == 5)
    {
        let x = b.cell.sides();
        let far = (x[0].mid() - pi).abs().max(x[1].mid().abs());
        assert!(far < 0.1, "a degree-5 box away from (pi, 0): {x:?}");
    }
}

/// The degree-5 columns the certifier encloses, from jets, against nested finite differences
/// of the fields through the resistance matrix (an independent method): to 1e-6 of the
/// column's size, at shapes near the fixed shape (pi, 0) and elsewhere.
#[test]
fn degree_5_brackets_agree_with_finite_differences() {
    let p = Params::new(1.2, 1.0, 0.6).expect("valid");
    for a in [[3.1, 0.02], [0.4, -2.2], [-1.3, 0.9]] {
        let g = oddswim_core::fields::field_jets::<f64, 4, 15>(&p.to_scalar::<f64>(), &a)
            .expect("finite jets");
        let jets = oddswim_core::brackets::degree_five(&g).expect("order 4");
        let fd = oddswim_core::fd::degree_five_fd(&p, [0.0, 0.0, 0.0, a[0], a[1]], 8, 2e-2)
            .expect("finite");
        for (n, col) in fd.iter().enumerate() {
            let jet: [f64; 5] = std::array::from_fn(|c| jets[9 + n][c].c[0]);
            let size = jet.iter().map(|v| v * v).sum::<f64>().sqrt();
            for c in 0..5 {
                assert!(
                    (jet[c] - col[c]).abs() <= 1e-6 * size,
                    "column {} at {a:?}: {jet:?} against {col:?}",
                    9 + n
                );
            }
        }
    }
}

/// At nu = 1 the body frame's family is singular on every box, and the scaled centroid frame's
/// limit has rank 5 on the whole torus: a certificate in that frame, which the checker
/// re-verifies in the reference arithmetic, and which fails once a claim's sign is flipped.
#[test]
fn at_nu_1_the_scaled_frame_certifies_and_the_body_frame_cannot() {
    use oddswim_core::certify::{certify, enclose};
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let p = enclose(&ParamsS::rational(q(1, 1), q(1, 1), q(0, 1)).expect("valid"));
    let options = Options {
        symmetry: Symmetry::ReflectionAndSwap,
        max_level: 10,
        frame: Frame::CentroidScaled,
        ..Options::default()
    };
    let c = certify(&p, &options, &|_| {}).expect("runs");
    assert!(c.certified && c.stopped.is_none(), "{:?}", c.stopped);
    assert_eq!((c.step(), c.frame), (4, Frame::CentroidScaled));
    let claims: Vec<Claim> = c
        .boxes
        .iter()
        .map(|b| Claim {
            cell: b.cell,
            columns: b.columns,
            sign: b.sign(),
        })
        .collect();
    let symmetry = Symmetry::ReflectionAndSwap;
    let again = verify(
        &p,
        &claims,
        Arithmetic::Reference,
        symmetry,
        Frame::CentroidScaled,
    );
    assert!(again.expect("runs").certified);
    // The same claims read in the body frame: every minor vanishes at nu = 1, no box holds.
    let body = verify(&p, &claims[..64], Arithmetic::Fast, symmetry, Frame::Body).expect("runs");
    assert_eq!(body.undecided_indices().len(), 64);
    let mut flipped = claims.clone();
    flipped[7].sign = -flipped[7].sign;
    let bad = verify(
        &p,
        &flipped,
        Arithmetic::Fast,
        symmetry,
        Frame::CentroidScaled,
    );
    assert_eq!(bad.expect("runs").undecided_indices(), vec![7]);
}
