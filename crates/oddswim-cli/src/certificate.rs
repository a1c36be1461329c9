//! The certificate file: JSON written after a search and read back by `certify --check`. The
//! format lives here only; the Python package reads and writes it through these functions.

use num_rational::BigRational;
use oddswim_core::certify::{self, Cell, Certificate, Claim, Symmetry};
use oddswim_core::interval::Iv;
use oddswim_core::ParamsS;
use serde_json::{json, Value};

pub const FORMAT: &str = "oddswim-certificate/1";

/// The exact parameters of a certificate, as the strings they were given in.
#[derive(Clone, Debug, PartialEq)]
pub struct Exact {
    pub nu: String,
    pub k: String,
    pub ko: String,
}

impl Exact {
    pub fn params(&self) -> Result<ParamsS<BigRational>, String> {
        let q = |name: &str, s: &str| -> Result<BigRational, String> {
            parse_rational(s).ok_or_else(|| {
                format!("{name} must be a rational number like 2, 3/5 or 1.1, got {s:?}")
            })
        };
        ParamsS::rational(q("nu", &self.nu)?, q("k", &self.k)?, q("ko", &self.ko)?)
            .map_err(|e| e.to_string())
    }
}

/// A rational from "3/5", "-2" or a terminating decimal "1.1" (read exactly as 11/10).
pub fn parse_rational(s: &str) -> Option<BigRational> {
    let s = s.trim();
    if let Ok(q) = s.parse::<BigRational>() {
        return Some(q);
    }
    let (int, frac) = s.split_once('.')?;
    if frac.is_empty() || !frac.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    let digits = format!("{int}{frac}");
    let num: num_bigint::BigInt = digits.parse().ok()?;
    let den = num_bigint::BigInt::from(10u8).pow(frac.len() as u32);
    Some(BigRational::new(num, den))
}

/// The names of columns 0-16: the degree-4 family, then the degree-5 brackets.
fn columns_legend() -> Vec<&'static str> {
    let b = &oddswim_core::brackets::COLUMN_NAMES;
    b.iter()
        .chain(&oddswim_core::brackets::DEGREE_FIVE_NAMES)
        .copied()
        .collect()
}

fn boxes_json(cert: &Certificate) -> Vec<Value> {
    cert.boxes
        .iter()
        .map(|b| {
            json!({
                "level": b.cell.level,
                "i": b.cell.i,
                "j": b.cell.j,
                "columns": b.columns,
                "sign": b.sign(),
                "enclosure": [b.enclosure.inf(), b.enclosure.sup()],
            })
        })
        .collect()
}

pub fn to_json(cert: &Certificate, exact: &Exact, seconds: f64) -> Value {
    let boxes = boxes_json(cert);
    json!({
        "format": FORMAT,
        "claim": "the bracket family up to degree \"step\" has rank 5 at every shape of the \
                  torus [-pi, pi]^2: on each box det L (columns 0-4), or the named 5 x 5 minor \
                  of the family (columns_legend), keeps the given sign; the boxes and their \
                  images under \"symmetry\" cover the torus, and the rank is the same at an \
                  image",
        "step": cert.step(),
        "nu": exact.nu,
        "k": exact.k,
        "ko": exact.ko,
        "symmetry": cert.symmetry.name(),
        "certified": cert.certified,
        "certified_area": cert.certified_area.to_string(),
        "boxes_total": cert.boxes.len(),
        "undecided": cert.undecided().count(),
        "deepest_level": cert.deepest_level(),
        "seconds": seconds,
        "columns_legend": columns_legend(),
        "boxes": boxes,
    })
}

/// The symmetries a file's covering uses; files without the field (the first ones) used none.
fn symmetry_of(v: &Value) -> Result<Symmetry, String> {
    match &v["symmetry"] {
        Value::Null => Ok(Symmetry::None),
        Value::String(s) => Symmetry::named(s).map_err(|e| e.to_string()),
        other => Err(format!("\"symmetry\" must be a string, got {other}")),
    }
}

/// The parameters, symmetry and claims of a certificate file (its enclosures are ignored: the
/// check recomputes them).
pub fn from_json(text: &str) -> Result<(Exact, Symmetry, Vec<Claim>), String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not a certificate: {e}"))?;
    if v["format"] != FORMAT {
        return Err(format!(
            "not an oddswim certificate (format {}, expected {FORMAT:?})",
            v["format"]
        ));
    }
    let text_field = |name: &str| -> Result<String, String> {
        v[name]
            .as_str()
            .map(str::to_string)
            .ok_or_else(|| format!("the certificate has no {name:?} string"))
    };
    let exact = Exact {
        nu: text_field("nu")?,
        k: text_field("k")?,
        ko: text_field("ko")?,
    };
    Ok((exact, symmetry_of(&v)?, claims_of(&v)?))
}

fn claims_of(v: &Value) -> Result<Vec<Claim>, String> {
    let boxes = v["boxes"]
        .as_array()
        .ok_or("the certificate has no \"boxes\" list")?;
    if boxes.is_empty() {
        return Err("the \"boxes\" list is empty: it proves nothing".into());
    }
    boxes
        .iter()
        .enumerate()
        .map(|(n, b)| claim(b).map_err(|e| format!("box {n}: {e}")))
        .collect()
}

pub const RANGE_FORMAT: &str = "oddswim-certificate-range/1";

/// Whether the file's format is that of a range certificate.
pub fn is_range(text: &str) -> bool {
    serde_json::from_str::<Value>(text).is_ok_and(|v| v["format"] == RANGE_FORMAT)
}

/// A certificate over a range of nu: its slabs, each with the boxes of the torus. `nu_max` is
/// the end the slabs reach, `requested` the end asked for: they differ in the file a run
/// rewrites after each slab, which certifies (and checks as) [nu, nu_max] while it runs.
pub fn range_to_json(
    range: &certify::RangeCertificate,
    exact: &Exact,
    nu_max: &str,
    requested: &str,
    seconds: f64,
) -> Value {
    let slabs: Vec<Value> = range
        .slabs
        .iter()
        .map(|s| {
            json!({
                "nu_lo": s.lo.to_string(),
                "nu_hi": s.hi.to_string(),
                "certified": s.certificate.certified,
                "step": s.certificate.step(),
                "boxes_total": s.certificate.boxes.len(),
                "undecided": s.certificate.undecided().count(),
                "boxes": boxes_json(&s.certificate),
            })
        })
        .collect();
    json!({
        "format": RANGE_FORMAT,
        "claim": "for every nu in [nu, nu_max], the bracket family up to degree \"step\" \
                  (a slab's own \"step\" on that slab) has rank 5 at every shape of the torus: \
                  on each slab of nu and each box, det L or the named minor keeps the given \
                  sign; the boxes and their images under \"symmetry\" cover the torus",
        "step": range.step(),
        "nu": exact.nu,
        "nu_max": nu_max,
        "requested_nu_max": requested,
        "complete": nu_max == requested,
        "k": exact.k,
        "ko": exact.ko,
        "symmetry": range.symmetry.name(),
        "certified": range.certified,
        "seconds": seconds,
        "columns_legend": columns_legend(),
        "slabs": slabs,
    })
}

/// Re-verify a range file: every slab's boxes with nu the slab, and the slabs must tile
/// [nu, nu_max]. Returns the range's ends as given and the re-checked slabs. The reference
/// arithmetic is the proof's; the fast one (about 5 times faster over slabs) re-checks the
/// claims under the fast arithmetic's error analysis.
pub fn check_range(
    text: &str,
    arithmetic: certify::Arithmetic,
) -> Result<(String, String, certify::RangeCertificate), String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not a certificate: {e}"))?;
    if v["format"] != RANGE_FORMAT {
        return Err(format!("not a range certificate (format {})", v["format"]));
    }
    let field = |v: &Value, name: &str| -> Result<String, String> {
        v[name]
            .as_str()
            .map(str::to_string)
            .ok_or_else(|| format!("the certificate has no {name:?} string"))
    };
    let rational = |v: &Value, name: &str| -> Result<BigRational, String> {
        let s = field(v, name)?;
        parse_rational(&s).ok_or_else(|| format!("{name} must be a rational number, got {s:?}"))
    };
    let (lo, hi) = (rational(&v, "nu")?, rational(&v, "nu_max")?);
    if hi <= lo {
        return Err(format!(
            "the range [{lo}, {hi}] is empty or a point: a range certificate needs nu < nu_max"
        ));
    }
    let (k, ko) = (rational(&v, "k")?, rational(&v, "ko")?);
    ParamsS::rational(lo.clone(), k.clone(), ko.clone()).map_err(|e| e.to_string())?;
    let symmetry = symmetry_of(&v)?;
    let list = v["slabs"]
        .as_array()
        .ok_or("the certificate has no \"slabs\" list")?;
    if list.is_empty() {
        return Err("the certificate's \"slabs\" list is empty: it proves nothing".into());
    }
    let mut slabs = Vec::new();
    for (n, s) in list.iter().enumerate() {
        let (a, b) = (rational(s, "nu_lo")?, rational(s, "nu_hi")?);
        if b <= a || a < lo || b > hi {
            return Err(format!(
                "slab {n}: [{a}, {b}] is not a slab of [{lo}, {hi}]"
            ));
        }
        let claims = claims_of(s).map_err(|e| format!("slab {n}: {e}"))?;
        let p = certify::enclose_slab(&a, &b, &k, &ko);
        let certificate =
            certify::verify(&p, &claims, arithmetic, symmetry).map_err(|e| e.to_string())?;
        slabs.push(certify::Slab {
            lo: a,
            hi: b,
            certificate,
        });
    }
    let certified =
        slabs.iter().all(|s| s.certificate.certified) && certify::tiles(&slabs, &lo, &hi);
    Ok((
        field(&v, "nu")?,
        field(&v, "nu_max")?,
        certify::RangeCertificate {
            slabs,
            certified,
            symmetry,
        },
    ))
}

fn claim(b: &Value) -> Result<Claim, String> {
    let int = |name: &str| b[name].as_u64().ok_or(format!("no integer {name:?}"));
    let level = u8::try_from(int("level")?).map_err(|_| "level out of range".to_string())?;
    let cell = Cell::new(level, int("i")?, int("j")?).map_err(|e| e.to_string())?;
    let cols = b["columns"].as_array().ok_or("no \"columns\" list")?;
    let cols: Vec<u8> = cols
        .iter()
        .map(|c| c.as_u64().and_then(|c| u8::try_from(c).ok()))
        .collect::<Option<_>>()
        .filter(|c: &Vec<u8>| c.iter().all(|&c| c <= 16))
        .ok_or("columns must be integers 0-16")?;
    let columns: [u8; 5] = cols
        .try_into()
        .map_err(|_| "columns must list 5 integers".to_string())?;
    let sign = b["sign"].as_i64().ok_or("no integer \"sign\"")?;
    if !(-1..=1).contains(&sign) {
        return Err(format!("sign must be -1, 0 or 1, got {sign}"));
    }
    Ok(Claim {
        cell,
        columns,
        sign: sign as i8,
    })
}

/// What a check needs from a certificate file: its parameters as given, their enclosures,
/// and its claims. Errors of the file's contents come out here, before any enclosure is made.
pub fn parse(text: &str) -> Result<(Exact, ParamsS<Iv>, Symmetry, Vec<Claim>), String> {
    let (exact, symmetry, claims) = from_json(text)?;
    let p = certify::enclose(&exact.params()?);
    Ok((exact, p, symmetry, claims))
}

/// Re-verify a certificate file: every box must re-verify, the boxes must not overlap, and
/// they must cover the torus. The failed boxes are `undecided_indices()` of the result.
pub fn check(text: &str, arithmetic: certify::Arithmetic) -> Result<(Exact, Certificate), String> {
    let (exact, p, symmetry, claims) = parse(text)?;
    let cert = certify::verify(&p, &claims, arithmetic, symmetry).map_err(|e| e.to_string())?;
    Ok((exact, cert))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rationals_and_decimals_are_exact() {
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        assert_eq!(parse_rational("1.1"), Some(q(11, 10)));
        assert_eq!(parse_rational(" -0.25 "), Some(q(-1, 4)));
        assert_eq!(parse_rational("3/5"), Some(q(3, 5)));
        assert_eq!(parse_rational("2"), Some(q(2, 1)));
        for bad in ["1.", "1.x", "abc", "1/0x", ""] {
            assert_eq!(parse_rational(bad), None, "{bad:?}");
        }
    }

    #[test]
    fn a_certificate_round_trips_through_json() {
        let exact = Exact {
            nu: "2".into(),
            k: "1".into(),
            ko: "0".into(),
        };
        let p = certify::enclose(&exact.params().expect("valid"));
        let options = certify::Options {
            start_level: 1,
            max_level: 1,
            minors: 0,
            symmetry: Symmetry::None,
            degree: 4,
            ..certify::Options::default()
        };
        let cert = certify::certify(&p, &options, &|_| {}).expect("runs");
        let text = to_json(&cert, &exact, 0.0).to_string();
        let (back, symmetry, claims) = from_json(&text).expect("parses");
        assert_eq!((back, symmetry), (exact.clone(), Symmetry::None));
        assert_eq!(claims.len(), 4);
        for (c, b) in claims.iter().zip(&cert.boxes) {
            assert_eq!((c.cell, c.columns, c.sign), (b.cell, b.columns, b.sign()));
        }
        assert!(from_json("{}").is_err());
        assert!(Exact {
            nu: "0".into(),
            ..exact
        }
        .params()
        .is_err());
    }
}
