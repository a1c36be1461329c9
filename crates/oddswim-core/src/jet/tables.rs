//! The compile-time tables of a jet's layout: the monomials' exponents in graded order, their
//! degrees, and the index tables of products and derivatives, so that the arithmetic in
//! `jet` is loops over precomputed triples.

pub const NONE: u16 = u16::MAX;

pub const fn binomial(n: usize, k: usize) -> usize {
    let mut r = 1usize;
    let mut i = 0usize;
    while i < k {
        r = r * (n - i) / (i + 1);
        i += 1;
    }
    r
}

/// Exponent vectors in graded order: degree by degree, and within a degree in base-(ORD+1)
/// counting order of the exponent vector.
pub const fn exponents<const NV: usize, const LEN: usize>(ord: usize) -> [[u8; NV]; LEN] {
    // Every vector of total degree <= ord in increasing code order: an odometer that, when a
    // digit pushes the sum past ord, clears it and carries (every code it skips is infeasible).
    let mut all = [[0u8; NV]; LEN];
    let mut e = [0u8; NV];
    let mut n = 0usize;
    loop {
        all[n] = e;
        n += 1;
        if n == LEN {
            break;
        }
        let mut v = 0;
        loop {
            e[v] += 1;
            let mut sum = 0usize;
            let mut w = 0;
            while w < NV {
                sum += e[w] as usize;
                w += 1;
            }
            if sum <= ord {
                break;
            }
            e[v] = 0;
            v += 1;
        }
    }
    // A stable counting sort by degree.
    let mut out = [[0u8; NV]; LEN];
    let mut idx = 0usize;
    let mut d = 0usize;
    while d <= ord {
        let mut i = 0;
        while i < LEN {
            let mut sum = 0usize;
            let mut w = 0;
            while w < NV {
                sum += all[i][w] as usize;
                w += 1;
            }
            if sum == d {
                out[idx] = all[i];
                idx += 1;
            }
            i += 1;
        }
        d += 1;
    }
    out
}

/// Position of exponent vector `e` in `table`, by binary search: the table is sorted by
/// (total degree, base-(ORD+1) code), so the search costs log(LEN) comparisons instead of LEN
/// (which keeps the compile-time tables of jets in 8-10 variables cheap to build).
const fn index_of<const NV: usize, const LEN: usize>(
    table: &[[u8; NV]; LEN],
    e: &[u16; NV],
    ord: usize,
) -> u16 {
    let key = sort_key(e, ord);
    let (mut lo, mut hi) = (0usize, LEN);
    while lo < hi {
        let mid = (lo + hi) / 2;
        let mut m = [0u16; NV];
        let mut v = 0;
        while v < NV {
            m[v] = table[mid][v] as u16;
            v += 1;
        }
        let k = sort_key(&m, ord);
        if k == key {
            return mid as u16;
        } else if k < key {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    NONE
}

/// (degree, code) packed into one integer; exponents above ORD have no index (they are
/// beyond the truncation), and get a key no table entry has.
const fn sort_key<const NV: usize>(e: &[u16; NV], ord: usize) -> u128 {
    let base = (ord + 1) as u128;
    let (mut deg, mut code, mut scale) = (0u128, 0u128, 1u128);
    let mut v = 0;
    while v < NV {
        if e[v] as usize > ord {
            return u128::MAX;
        }
        deg += e[v] as u128;
        code += e[v] as u128 * scale;
        scale *= base;
        v += 1;
    }
    deg * scale + code
}

pub const fn degrees<const NV: usize, const LEN: usize>(table: &[[u8; NV]; LEN]) -> [u8; LEN] {
    let mut out = [0u8; LEN];
    let mut i = 0;
    while i < LEN {
        let mut v = 0;
        while v < NV {
            out[i] += table[i][v];
            v += 1;
        }
        i += 1;
    }
    out
}

/// The index of the monomial with exponents `e` in the layout of NV variables up to `ord`.
pub const fn monomial_index<const NV: usize, const LEN: usize>(e: [u8; NV], ord: usize) -> usize {
    let table = exponents::<NV, LEN>(ord);
    let mut wide = [0u16; NV];
    let mut v = 0;
    while v < NV {
        wide[v] = e[v] as u16;
        v += 1;
    }
    let k = index_of(&table, &wide, ord);
    assert!(k != NONE, "monomial_index: the degree is above the order");
    k as usize
}

/// Where each monomial of a jet in NV variables sits in the layout of MV variables of the
/// same order, variable v becoming variable `vars[v]`: the table of `Jet::embed`. Evaluated
/// at compile time where it is a constant, so that bad `vars` fail the build.
pub const fn embedding<const NV: usize, const LEN: usize, const MV: usize, const MLEN: usize>(
    ord: usize,
    vars: [usize; NV],
) -> [usize; LEN] {
    let mut v = 0;
    while v < NV {
        assert!(vars[v] < MV, "embedding: a variable beyond MV");
        let mut w = 0;
        while w < v {
            assert!(
                vars[w] != vars[v],
                "embedding: the variables must be distinct"
            );
            w += 1;
        }
        v += 1;
    }
    let from = exponents::<NV, LEN>(ord);
    let mut out = [0usize; LEN];
    let mut m = 0;
    while m < LEN {
        let mut e = [0u8; MV];
        let mut v = 0;
        while v < NV {
            e[vars[v]] = from[m][v];
            v += 1;
        }
        out[m] = monomial_index::<MV, MLEN>(e, ord);
        m += 1;
    }
    out
}

/// The index of the product of monomials i and j (NONE beyond the order).
const fn product_index<const NV: usize, const LEN: usize>(
    table: &[[u8; NV]; LEN],
    i: usize,
    j: usize,
    ord: usize,
) -> u16 {
    let mut e = [0u16; NV];
    let mut v = 0;
    while v < NV {
        e[v] = table[i][v] as u16 + table[j][v] as u16;
        v += 1;
    }
    index_of(table, &e, ord)
}

/// The product table in a form that loops fast: see [`product_triples`].
pub struct Triples {
    pub list: [(u16, u16, u16); MAX_TRIPLES],
    pub starts: [usize; 16],
    pub skip_constant: [usize; 16],
}

/// Capacity of the product-triple table (8 variables at order 2 need 153; 10 at order 3, 1771).
const MAX_TRIPLES: usize = 4096;

/// Every product of monomials that stays within the order, as (i, j, index of the product),
/// sorted by the degree of the product; `starts[d]..starts[d + 1]` are those of degree d.
/// Degrees above 14 are not supported (far beyond any use here).
pub const fn product_triples<const NV: usize, const LEN: usize>(
    table: &[[u8; NV]; LEN],
    ord: usize,
) -> Triples {
    let deg = degrees(table);
    let mut out = [(0u16, 0u16, 0u16); MAX_TRIPLES];
    let mut starts = [0usize; 16];
    let mut n = 0;
    let mut d = 0;
    while d <= ord {
        starts[d] = n;
        let mut i = 0;
        while i < LEN {
            let mut j = 0;
            while j < LEN {
                // Only pairs whose degrees add up to d need the (binary) search.
                let k = if deg[i] as usize + deg[j] as usize == d {
                    product_index(table, i, j, ord)
                } else {
                    NONE
                };
                if k != NONE {
                    assert!(
                        n < MAX_TRIPLES,
                        "too many monomial products for the triple table"
                    );
                    out[n] = (i as u16, j as u16, k);
                    n += 1;
                }
                j += 1;
            }
            i += 1;
        }
        d += 1;
    }
    starts[ord + 1] = n;
    // Within a degree the triples with i = 0 (the constant monomial) come first, one per
    // monomial of that degree.
    let mut skip_constant = [0usize; 16];
    let mut m = 0;
    while m < LEN {
        skip_constant[deg[m] as usize] += 1;
        m += 1;
    }
    Triples {
        list: out,
        starts,
        skip_constant,
    }
}

/// For each variable v and monomial m: the index of m + e_v (or NONE) and the exponent factor.
pub const fn derivative_table<const NV: usize, const LEN: usize>(
    table: &[[u8; NV]; LEN],
    ord: usize,
) -> [[(u16, u8); LEN]; NV] {
    let mut out = [[(NONE, 0u8); LEN]; NV];
    let mut v = 0;
    while v < NV {
        let mut m = 0;
        while m < LEN {
            let mut e = [0u16; NV];
            let mut w = 0;
            while w < NV {
                e[w] = table[m][w] as u16;
                w += 1;
            }
            e[v] += 1;
            out[v][m] = (index_of(table, &e, ord), table[m][v] + 1);
            m += 1;
        }
        v += 1;
    }
    out
}
